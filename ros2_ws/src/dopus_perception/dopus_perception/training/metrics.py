"""Per-frame segmentation scores on the vessel class and their summaries.

Dice is the paper's Eq. 4, ``2 |P ∩ Y| / (|P| + |Y|)``; IoU is ``|P ∩ Y| / |P ∪ Y|``; both on binary
masks (prediction = sigmoid > 0.5). A frame where the label and the prediction are both empty scores
``EMPTY_SCORE`` = 1.0 for both (the network correctly reports "no vessel"); an empty label with a
non-empty prediction, or the reverse, scores 0. Means and SDs are population statistics (ddof = 0),
which is what the paper's Table III prints. Histograms use the paper's ten bins (Fig. 8c):
[0, 0.1), [0.1, 0.2), ..., [0.9, 1.0].
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch

EMPTY_SCORE = 1.0
HIST_EDGES: tuple[float, ...] = tuple(round(0.1 * i, 1) for i in range(11))


def frame_scores(pred: torch.Tensor, label: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Per-frame (dice, iou), each (N,), for boolean masks ``pred`` and ``label`` shaped (N, ...)."""
    pred = pred.reshape(pred.shape[0], -1).bool()
    label = label.reshape(label.shape[0], -1).bool()
    inter = (pred & label).sum(1).double()
    p, y = pred.sum(1).double(), label.sum(1).double()
    union = p + y - inter
    empty = union == 0
    dice = torch.where(empty, torch.full_like(inter, EMPTY_SCORE), 2 * inter / (p + y).clamp_min(1))
    iou = torch.where(empty, torch.full_like(inter, EMPTY_SCORE), inter / union.clamp_min(1))
    return dice, iou


def mean_sd(values: Sequence[float] | np.ndarray) -> tuple[float, float]:
    """(mean, population SD); (nan, nan) for no values."""
    arr = np.asarray(values, dtype=float)
    if arr.size == 0:
        return float("nan"), float("nan")
    return float(arr.mean()), float(arr.std())


def histogram(values: Sequence[float] | np.ndarray) -> list[int]:
    """Counts in the ten bins [0, 0.1), ..., [0.9, 1.0] (1.0 falls in the last bin)."""
    arr = np.clip(np.asarray(values, dtype=float), 0.0, 1.0)
    index = np.minimum((arr * 10 + 1e-9).astype(int), 9)
    return np.bincount(index, minlength=10).tolist()


def summary(dice: Sequence[float] | np.ndarray, iou: Sequence[float] | np.ndarray) -> dict[str, float | int]:
    """Mean (SD) of both scores and the frame count."""
    d_mean, d_sd = mean_sd(dice)
    i_mean, i_sd = mean_sd(iou)
    return {"dice_mean": d_mean, "dice_sd": d_sd, "iou_mean": i_mean, "iou_sd": i_sd, "frames": len(dice)}
