"""Line plots drawn with OpenCV (no plotting dependency): stacked panels sharing the time axis."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

WHITE, BLACK, GREY, SHADE = (255, 255, 255), (0, 0, 0), (200, 200, 200), (235, 225, 215)
COLOURS = ((200, 80, 0), (0, 130, 230), (60, 160, 60), (40, 40, 200))  # BGR
FONT = cv2.FONT_HERSHEY_SIMPLEX


@dataclass
class Series:
    label: str
    x: np.ndarray
    y: np.ndarray
    dashed: bool = False


@dataclass
class Panel:
    title: str
    y_label: str
    series: list[Series] = field(default_factory=list)
    shade: tuple[np.ndarray, np.ndarray, str] | None = None  # (x, bool mask, label): shaded spans


def _nice_ticks(lo: float, hi: float, n: int = 5) -> np.ndarray:
    span = max(hi - lo, 1e-12)
    step = 10 ** math.floor(math.log10(span / n))
    for m in (1, 2, 5, 10):
        if span / (m * step) <= n:
            step *= m
            break
    return np.arange(math.ceil(lo / step) * step, hi + 0.5 * step, step)


def _limits(values: list[np.ndarray]) -> tuple[float, float]:
    v = np.concatenate([a[np.isfinite(a)] for a in values]) if values else np.zeros(1)
    lo, hi = (float(v.min()), float(v.max())) if v.size else (0.0, 1.0)
    pad = 0.08 * (hi - lo) if hi > lo else max(abs(hi), 1.0) * 0.1
    return lo - pad, hi + pad


def _polyline(img: np.ndarray, pts: np.ndarray, colour: tuple[int, int, int], dashed: bool) -> None:
    good = np.isfinite(pts).all(axis=1)
    runs = np.split(np.arange(len(pts)), np.where(np.diff(good.astype(int)) != 0)[0] + 1)
    for run in runs:
        if run.size < 2 or not good[run[0]]:
            continue
        seg = np.round(pts[run]).astype(np.int32)
        if dashed:
            for i in range(0, len(seg) - 1, 8):
                cv2.polylines(img, [seg[i:i + 4]], False, colour, 1, cv2.LINE_AA)
        else:
            cv2.polylines(img, [seg], False, colour, 2, cv2.LINE_AA)


def _shade(img: np.ndarray, shade: tuple[np.ndarray, np.ndarray, str], box: tuple[int, int, int, int],
           x_lim: tuple[float, float]) -> None:
    x0, y0, w, h = box
    xs, mask, label = np.asarray(shade[0], float), np.asarray(shade[1], bool), shade[2]
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    for a, b in zip(edges[::2], edges[1::2], strict=True):
        pa = int(x0 + (xs[a] - x_lim[0]) / (x_lim[1] - x_lim[0]) * w)
        pb = int(x0 + (xs[b - 1] - x_lim[0]) / (x_lim[1] - x_lim[0]) * w)
        cv2.rectangle(img, (pa, y0), (pb, y0 + h), SHADE, -1)
    cv2.putText(img, f"shaded: {label}", (x0 + 6, y0 + 14), FONT, 0.4, BLACK, 1, cv2.LINE_AA)


def _draw_panel(img: np.ndarray, panel: Panel, box: tuple[int, int, int, int], x_lim: tuple[float, float],
                x_label: str | None) -> None:
    x0, y0, w, h = box
    y_lim = _limits([s.y for s in panel.series])
    def to_px(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        px = x0 + (x - x_lim[0]) / (x_lim[1] - x_lim[0]) * w
        py = y0 + h - (y - y_lim[0]) / (y_lim[1] - y_lim[0]) * h
        return np.column_stack([px, py])
    if panel.shade is not None:
        _shade(img, panel.shade, box, x_lim)
    for ty in _nice_ticks(*y_lim):
        py = int(round(y0 + h - (ty - y_lim[0]) / (y_lim[1] - y_lim[0]) * h))
        cv2.line(img, (x0, py), (x0 + w, py), GREY, 1)
        cv2.putText(img, f"{ty:g}", (x0 - 58, py + 5), FONT, 0.42, BLACK, 1, cv2.LINE_AA)
    for tx in _nice_ticks(*x_lim, n=10):
        px = int(round(x0 + (tx - x_lim[0]) / (x_lim[1] - x_lim[0]) * w))
        cv2.line(img, (px, y0), (px, y0 + h), GREY, 1)
        if x_label is not None:
            cv2.putText(img, f"{tx:g}", (px - 8, y0 + h + 18), FONT, 0.42, BLACK, 1, cv2.LINE_AA)
    cv2.rectangle(img, (x0, y0), (x0 + w, y0 + h), BLACK, 1)
    cv2.putText(img, f"{panel.title} ({panel.y_label})", (x0, y0 - 8), FONT, 0.5, BLACK, 1, cv2.LINE_AA)
    lx = x0 + w
    for i, s in reversed(list(enumerate(panel.series))):  # legend above the box, right-aligned
        colour = COLOURS[i % len(COLOURS)]
        _polyline(img, to_px(np.asarray(s.x, float), np.asarray(s.y, float)), colour, s.dashed)
        (tw, _), _ = cv2.getTextSize(s.label, FONT, 0.42, 1)
        lx -= tw + 40
        cv2.line(img, (lx, y0 - 12), (lx + 24, y0 - 12), colour, 2)
        cv2.putText(img, s.label, (lx + 30, y0 - 8), FONT, 0.42, BLACK, 1, cv2.LINE_AA)
    if x_label is not None:
        cv2.putText(img, x_label, (x0 + w // 2 - 30, y0 + h + 38), FONT, 0.5, BLACK, 1, cv2.LINE_AA)


def draw_panels(panels: list[Panel], path: Path, title: str, width: int = 1000, panel_h: int = 170) -> Path:
    """Stack ``panels`` (shared x axis) into one PNG at ``path``."""
    top, gap, left, right = 50, 45, 80, 30
    height = top + len(panels) * (panel_h + gap) + 20
    img = np.full((height, width, 3), WHITE, np.uint8)
    cv2.putText(img, title, (left, 28), FONT, 0.6, BLACK, 1, cv2.LINE_AA)
    xs = [np.asarray(s.x, float) for p in panels for s in p.series]
    x_lim = (min(float(x.min()) for x in xs), max(float(x.max()) for x in xs))
    for i, panel in enumerate(panels):
        box = (left, top + i * (panel_h + gap) + 10, width - left - right, panel_h)
        _draw_panel(img, panel, box, x_lim, "time (s, simulated)" if i == len(panels) - 1 else "")
    path = Path(path)
    cv2.imwrite(str(path), img, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    return path
