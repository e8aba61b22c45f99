"""Time a preset's training step on random data, to plan runs: ``python -m dopus_perception.training.timing``.

Runs ``--batches`` batches of the preset (its input size, sequence length, TBPTT, batch size and
precision) through :func:`train_batch` after one warm-up batch, then one validation pass over a batch of
full-length sequences, and prints seconds per batch, per epoch and per run (``max_epochs`` epochs).
"""

from __future__ import annotations

import argparse
import time

import torch

from ..models import build_model
from .presets import PRESETS, get_preset
from .train import choose_precision, train_batch


def _random_batch(batch: int, frames: int, size: int) -> tuple[torch.Tensor, torch.Tensor]:
    x = torch.rand(batch, frames, 2, size, size) * 2 - 1
    y = (torch.rand(batch, frames, 1, size, size) > 0.98).float()
    return x, y


def time_preset(model_name: str, preset_name: str, batches: int = 3, channels_last: bool = False,
                precision: str | None = None) -> dict[str, float]:
    """Seconds per training batch and per validation sequence, and the extrapolated epoch and run times."""
    preset = get_preset(preset_name, precision=precision)
    device = torch.device("cpu")
    prec = choose_precision(preset.precision, device)
    torch.manual_seed(0)
    model = build_model(model_name)
    fmt = torch.channels_last if channels_last else torch.contiguous_format
    model = model.to(memory_format=fmt)
    opt = torch.optim.Adam(model.parameters(), lr=preset.lr)
    x, y = _random_batch(preset.batch_size, preset.seq_len, preset.input_size)
    train_batch(model, x, y, opt, preset.tbptt, prec)  # warm-up
    t0 = time.perf_counter()
    for _ in range(batches):
        train_batch(model, x, y, opt, preset.tbptt, prec)
    per_batch = (time.perf_counter() - t0) / batches
    per_val_frame = _time_validation(model, preset.input_size, prec)
    n_batches = -(-(preset.sequences_per_epoch or 200) // preset.batch_size)
    per_epoch = n_batches * per_batch
    return {"seconds_per_batch": per_batch, "frames_per_second": preset.batch_size * preset.seq_len / per_batch,
            "batches_per_epoch": n_batches, "seconds_per_epoch_train": per_epoch,
            "seconds_per_val_frame": per_val_frame, "hours_per_run_max_epochs": per_epoch * preset.max_epochs / 3600}


@torch.no_grad()
def _time_validation(model: torch.nn.Module, size: int, prec) -> float:
    from .train import autocast

    model.eval()
    x = torch.rand(8, 2, size, size)
    state = None
    t0 = time.perf_counter()
    for _ in range(4):
        with autocast(prec):
            _, state = model(x, state)
    return (time.perf_counter() - t0) / 32


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--model", default="dopusnet4")
    p.add_argument("--preset", default="cpu", choices=sorted(PRESETS))
    p.add_argument("--batches", type=int, default=3)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--precision", default=None, choices=("cuda_fp16", "bf16", "fp32"))
    p.add_argument("--channels-last", action="store_true")
    args = p.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    result = time_preset(args.model, args.preset, args.batches, args.channels_last, args.precision)
    print(f"{args.model} preset {args.preset} threads {torch.get_num_threads()} precision "
          f"{args.precision or get_preset(args.preset).precision} channels_last {args.channels_last}")
    for k, v in result.items():
        print(f"  {k:28s} {v:.3f}")


if __name__ == "__main__":
    main()
