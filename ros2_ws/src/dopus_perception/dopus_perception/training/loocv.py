"""Leave-one-volunteer-out cross-validation and the paper's Table III for the virtual volunteers.

For every model and every fold K (volunteers 0–6), train with K held out (``OUT/<model>/fold_K``) and
evaluate ``best.pt`` on volunteer K alone. A fold whose ``evaluation.json`` exists is skipped, and an
interrupted fold resumes from its ``last.pt``, so rerunning the same command finishes the table. With
``jobs > 1`` folds run in separate processes, each with ``cores // jobs`` torch threads.
"""

from __future__ import annotations

import functools
import json
import os
import sys
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import torch

from dopus_common.progress import Progress

from ..models import build_model, count_parameters, model_spec
from .data import LOOCV_VOLUNTEERS, DataError, find_volunteer_files
from .evaluate import evaluate
from .metrics import mean_sd
from .presets import Preset, preset_from_dict
from .train import TrainError, TrainJob, train


def fold_dir(out: Path, model: str, fold: int) -> Path:
    return Path(out) / model / f"fold_{fold}"


def fold_result(out: Path, model: str, fold: int, preset: str) -> dict[str, Any] | None:
    """The finished fold's evaluation, or None; a fold finished under another preset is an error."""
    path = fold_dir(out, model, fold) / "evaluation.json"
    if not path.exists():
        return None
    result = json.loads(path.read_text())
    if result.get("trained_preset") != preset:
        raise TrainError(f"{path} was made with preset {result.get('trained_preset')!r}, not {preset!r}: "
                         "use another --out")
    return result


def run_fold(model: str, fold: int, preset: dict[str, Any], data: str, out: str, threads: int, device: str,
             command: str, quiet: bool) -> dict[str, Any]:
    """Train (resuming) and evaluate one fold; runs in a worker process when folds go in parallel."""
    if threads > 0:
        torch.set_num_threads(threads)
    d = fold_dir(Path(out), model, fold)
    job = TrainJob(model=model, fold=fold, data=Path(data), out=d, preset=preset_from_dict(preset), resume=True,
                   device=device, quiet=quiet, command=command)
    train(job)
    result = evaluate(data, d, checkpoint=d / "best.pt", volunteers=[fold], device=device, quiet=True)
    return {"model": model, "fold": fold, "dice": result["dice_mean"], "iou": result["iou_mean"]}


def available_cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def run_loocv(
    models: Sequence[str],
    preset: Preset,
    data: str | Path,
    out: str | Path,
    jobs: int = 1,
    folds: Sequence[int] = LOOCV_VOLUNTEERS,
    device: str = "auto",
    command: str | None = None,
    threads: int = 0,
) -> dict[str, Any]:
    """Run every unfinished fold, then write ``table3.md`` and ``table3.json`` in ``out``.

    ``threads`` per fold defaults to ``cores // jobs``.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    command = command or " ".join(sys.argv)
    for m in models:
        model_spec(m)  # fail early on an unknown name
    files = find_volunteer_files(data)
    missing = [k for k in folds if k not in files]
    if missing:
        raise DataError(f"no file for held-out volunteer(s) {missing} in {data} (have {sorted(files)})")
    # fold-major: an interrupted run leaves whole columns (every model on the same volunteers)
    todo = [(m, k) for k in folds for m in models if fold_result(out, m, k, preset.name) is None]
    jobs = max(1, min(jobs, len(todo) or 1))
    threads = threads or max(1, available_cores() // jobs)
    args = [(m, k, preset.to_dict(), str(data), str(out), threads, device, command, jobs > 1) for m, k in todo]
    write_table = functools.partial(_write_table, out, models, folds, preset.name, command)
    with Progress(len(todo), f"loocv {preset.name}") as bar:
        if jobs == 1:
            for a in args:
                r = run_fold(*a)
                bar.update(1, last=f"{r['model']}/{r['fold']}", dice=r["dice"])
                write_table()
        else:
            with ProcessPoolExecutor(jobs, mp_context=get_context("spawn")) as pool:
                futures = [pool.submit(run_fold, *a) for a in args]
                for fut in as_completed(futures):
                    r = fut.result()
                    bar.update(1, last=f"{r['model']}/{r['fold']}", dice=r["dice"])
                    write_table()
    return write_table()


def _write_table(out: Path, models: Sequence[str], folds: Sequence[int], preset: str,
                 command: str) -> dict[str, Any]:
    """``table3.json`` and ``table3.md`` of the folds finished so far (rewritten after every fold)."""
    table = build_table(out, models, folds, preset)
    table["command"] = command
    (out / "table3.json").write_text(json.dumps(table, indent=2))
    (out / "table3.md").write_text(table_markdown(table))
    return table


def build_table(out: Path, models: Sequence[str], folds: Sequence[int], preset: str) -> dict[str, Any]:
    """Table III rows: display name, encoders, parameter count, Dice per held-out volunteer, mean (SD)."""
    rows = []
    for m in models:
        spec = model_spec(m)
        dice: dict[str, float | None] = {}
        for k in folds:
            result = fold_result(out, m, k, preset)
            dice[str(k)] = None if result is None else result["dice_mean"]
        done = [v for v in dice.values() if v is not None]
        mean, sd = mean_sd(done)
        rows.append({
            "model": m, "network": spec.display, "top_encoder": spec.top_encoder,
            "bottom_encoder": spec.bottom_encoder, "parameters": count_parameters(build_model(m)),
            "paper_parameters_m": spec.paper_params, "dice": dice, "dice_mean": mean, "dice_sd": sd,
            "folds_done": len(done),
        })
    return {"preset": preset, "folds": list(folds), "rows": rows}


def _cell(value: float | None) -> str:
    return "–" if value is None else f"{value:.2f}"


def table_markdown(table: dict[str, Any]) -> str:
    """The table as GitHub markdown, with the command that made it."""
    folds = table["folds"]
    head = ["Network", "Top encoder", "Bottom encoder", "# Parameters", *map(str, folds), "Dice mean (SD)"]
    lines = [
        f"Table III on the virtual volunteers (preset `{table['preset']}`): per-frame Dice (Eq. 4) on the held-out "
        "volunteer of each fold, mean (population SD) over the folds.",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "|".join(["---"] * 4 + ["---:"] * (len(folds) + 1)) + "|",
    ]
    for r in table["rows"]:
        mean = "–" if not r["folds_done"] else f"{r['dice_mean']:.2f} ({r['dice_sd']:.2f})"
        cells = [r["network"], r["top_encoder"], r["bottom_encoder"], f"{r['parameters'] / 1e6:.1f} M",
                 *(_cell(r["dice"][str(k)]) for k in folds), mean]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", f"Made with: `{table.get('command', '')}`", ""]
    return "\n".join(lines)
