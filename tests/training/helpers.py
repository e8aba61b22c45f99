"""Helpers of the training tests: tiny volunteer files in the simulator's dataset format, tiny models."""

from __future__ import annotations

from pathlib import Path

import h5py
import numpy as np
import torch
from torch import nn


def make_volunteer(
    path: Path, vid: int, n_seq: int = 4, frames: int = 20, size: int = 48, seed: int = 0, empty_last: int = 0
) -> Path:
    """A learnable toy: a dark disk drifting across speckle, Doppler colour inside it, label = the disk.

    The last ``empty_last`` frames of each sequence show no vessel (empty label).
    """
    rng = np.random.default_rng([seed, vid])
    yy, xx = np.mgrid[:size, :size]
    bmode = rng.integers(60, 200, (n_seq, frames, size, size), dtype=np.uint8)
    doppler = np.zeros_like(bmode)
    label = np.zeros_like(bmode)
    for s in range(n_seq):
        cx, cy, r = rng.uniform(0.3 * size, 0.7 * size), rng.uniform(0.3 * size, 0.7 * size), size / 8
        for t in range(frames - empty_last):
            disk = (xx - cx - 0.2 * t) ** 2 + (yy - cy) ** 2 <= r * r
            label[s, t][disk] = 255
            bmode[s, t][disk] = 20
            doppler[s, t][disk] = 180
    path.mkdir(parents=True, exist_ok=True)
    file = path / f"volunteer_{vid:02d}.h5"  # the name ./dopus dataset writes
    with h5py.File(file, "w") as f:
        for name, data in (("bmode", bmode), ("doppler", doppler), ("label", label)):
            f.create_dataset(name, data=data)
        f.attrs["volunteer_id"] = vid
        f.attrs["seed"] = seed
        f.attrs["mm_per_px"] = 45.0 / size
        f.create_dataset("seq_branch", data=np.array([b"radial", b"ulnar"] * (n_seq // 2) + [b"radial"] * (n_seq % 2)))
    return file


class TinyRecurrent(nn.Module):
    """``forward(x, state) -> (logits, new_state)`` with a one-channel state; records what it was given."""

    recurrent = True

    def __init__(self) -> None:
        super().__init__()
        self.conv = nn.Conv2d(3, 1, 3, padding=1)
        self.seen: list[torch.Tensor | None] = []
        self.returned: list[torch.Tensor] = []

    def forward(self, x: torch.Tensor, state=None):
        self.seen.append(None if state is None else state[0])
        h = torch.zeros_like(x[:, :1]) if state is None else state[0]
        new = torch.tanh(self.conv(torch.cat([x, h], dim=1)))
        self.returned.append(new)
        return new * 3.0, (new,)


class TinyFrameNet(nn.Module):
    """Non-recurrent: ignores and returns no state."""

    recurrent = False

    def __init__(self) -> None:
        super().__init__()
        self.conv = nn.Conv2d(2, 1, 3, padding=1)
        self.seen: list[object] = []

    def forward(self, x: torch.Tensor, state=None):
        self.seen.append(state)
        return self.conv(x), None
