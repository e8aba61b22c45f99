"""Evaluation figure drawn with OpenCV (no matplotlib here): per-frame scores and the Fig. 8c histograms."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from .metrics import mean_sd

WHITE, BLACK, GREY = (255, 255, 255), (0, 0, 0), (200, 200, 200)
DICE_COLOUR, IOU_COLOUR = (180, 100, 30), (30, 120, 230)  # BGR: blue, orange
FONT = cv2.FONT_HERSHEY_SIMPLEX
Rect = tuple[int, int, int, int]  # x0, y0, x1, y1


def _text(img: np.ndarray, text: str, org: tuple[int, int], scale: float = 0.45, colour=BLACK) -> None:
    cv2.putText(img, text, org, FONT, scale, colour, 1, cv2.LINE_AA)


def _frame(img: np.ndarray, rect: Rect, title: str) -> None:
    """Axes box with a 0..1 vertical scale and a title."""
    x0, y0, x1, y1 = rect
    for v in (0.0, 0.25, 0.5, 0.75, 1.0):
        y = int(round(y1 - v * (y1 - y0)))
        cv2.line(img, (x0, y), (x1, y), GREY, 1)
        _text(img, f"{v:.2f}", (x0 - 40, y + 4), 0.38)
    cv2.rectangle(img, (x0, y0), (x1, y1), BLACK, 1)
    _text(img, title, (x0, y0 - 8), 0.5)


def _trace(img: np.ndarray, rect: Rect, values: Sequence[float], colour: tuple[int, int, int]) -> None:
    x0, y0, x1, y1 = rect
    if len(values) == 0:
        return
    xs = np.linspace(x0, x1, num=len(values)) if len(values) > 1 else np.array([x0])
    ys = y1 - np.clip(np.asarray(values, dtype=float), 0, 1) * (y1 - y0)
    pts = np.stack([xs, ys], axis=1).round().astype(np.int32)
    cv2.polylines(img, [pts], False, colour, 1, cv2.LINE_AA)


def _bars(img: np.ndarray, rect: Rect, counts: Sequence[int], colour: tuple[int, int, int], title: str) -> None:
    """Ten bars, heights as fractions of all frames, counts printed above."""
    x0, y0, x1, y1 = rect
    _frame(img, rect, title)
    total = max(1, sum(counts))
    width = (x1 - x0) / len(counts)
    for i, c in enumerate(counts):
        bx0, bx1 = int(x0 + i * width + 3), int(x0 + (i + 1) * width - 3)
        top = int(round(y1 - c / total * (y1 - y0)))
        cv2.rectangle(img, (bx0, top), (bx1, y1), colour, -1)
        _text(img, str(c), (bx0, max(y0 + 12, top - 4)), 0.35)
        _text(img, f"{i / 10:.1f}", (int(x0 + i * width), y1 + 16), 0.35)
    _text(img, "1.0", (x1 - 10, y1 + 16), 0.35)
    _text(img, "score bin (bar height = share of frames, label = count)", (x0, y1 + 34), 0.38)


def draw_evaluation(path: Path, dice: Sequence[float], iou: Sequence[float], hist: dict[str, Any],
                    title: str) -> Path:
    """Write the PNG: title with mean (SD), per-frame Dice/IoU trace, and the two histograms."""
    img = np.full((720, 1000, 3), 255, np.uint8)
    (dm, ds), (im, isd) = mean_sd(dice), mean_sd(iou)
    _text(img, f"{title}: {len(dice)} frames, Dice {dm:.3f} ({ds:.3f}), IoU {im:.3f} ({isd:.3f})", (20, 28), 0.55)
    trace = (60, 70, 980, 300)
    _frame(img, trace, "per-frame score (frames in file order)")
    _trace(img, trace, iou, IOU_COLOUR)
    _trace(img, trace, dice, DICE_COLOUR)
    _text(img, "Dice", (880, 62), 0.45, DICE_COLOUR)
    _text(img, "IoU", (940, 62), 0.45, IOU_COLOUR)
    _bars(img, (60, 380, 480, 660), hist["dice"], DICE_COLOUR, "Dice histogram")
    _bars(img, (560, 380, 980, 660), hist["iou"], IOU_COLOUR, "IoU histogram")
    cv2.imwrite(str(path), img)
    return path
