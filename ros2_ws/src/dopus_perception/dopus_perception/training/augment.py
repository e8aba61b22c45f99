"""Sequence augmentation of the paper's Table II: one draw of parameters per sequence, applied to every frame.

Shift ±1 % (horizontal and vertical), rotation ±15°, scale 80–120 %, horizontal flip with p = 0.5. The
same affine map warps every frame's B-mode, Doppler and label, so the sequence stays consistent in time.
The warp always starts from the stored (un-augmented) frames: a draw never builds on an earlier one.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class AugmentRanges:
    """Ranges from which :func:`draw_params` picks uniformly (Table II)."""

    shift: float = 0.01  # ± fraction of the width (x) and of the height (y)
    rotation_deg: float = 15.0  # ± degrees
    scale_min: float = 0.8
    scale_max: float = 1.2
    flip_p: float = 0.5


@dataclass(frozen=True)
class AugmentParams:
    """One draw: the parameters shared by all frames of one sequence."""

    dx: float = 0.0  # fraction of the width
    dy: float = 0.0  # fraction of the height
    angle_deg: float = 0.0  # counter-clockwise, about the image centre
    scale: float = 1.0
    flip: bool = False


PAPER_RANGES = AugmentRanges()
IDENTITY = AugmentParams()


def draw_params(rng: np.random.Generator, ranges: AugmentRanges = PAPER_RANGES) -> AugmentParams:
    """Pick one set of parameters uniformly from ``ranges``."""
    return AugmentParams(
        dx=float(rng.uniform(-ranges.shift, ranges.shift)),
        dy=float(rng.uniform(-ranges.shift, ranges.shift)),
        angle_deg=float(rng.uniform(-ranges.rotation_deg, ranges.rotation_deg)),
        scale=float(rng.uniform(ranges.scale_min, ranges.scale_max)),
        flip=bool(rng.random() < ranges.flip_p),
    )


def affine_matrix(params: AugmentParams, height: int, width: int) -> np.ndarray:
    """2×3 map (output <- input, OpenCV convention): rotate and scale about the centre, shift, then flip."""
    centre = ((width - 1) / 2.0, (height - 1) / 2.0)
    m = np.vstack([cv2.getRotationMatrix2D(centre, params.angle_deg, params.scale), [0.0, 0.0, 1.0]])
    m[0, 2] += params.dx * width
    m[1, 2] += params.dy * height
    if params.flip:
        m = np.array([[-1.0, 0.0, width - 1.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]) @ m
    return m[:2]


def warp_frames(frames: np.ndarray, matrix: np.ndarray, nearest: bool = False) -> np.ndarray:
    """Warp every (H, W) frame of a (..., H, W) uint8 stack with the same matrix; zeros outside."""
    h, w = frames.shape[-2:]
    flat = frames.reshape(-1, h, w)
    interp = cv2.INTER_NEAREST if nearest else cv2.INTER_LINEAR
    out = np.empty_like(flat)
    for i, frame in enumerate(flat):
        out[i] = cv2.warpAffine(frame, matrix, (w, h), flags=interp, borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    return out.reshape(frames.shape)


def augment_sequence(
    images: np.ndarray, label: np.ndarray, params: AugmentParams, nearest_label: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """Apply one draw to a sequence: ``images`` (C, T, H, W) uint8 (bilinear), ``label`` (T, H, W).

    A binary label is warped with nearest-neighbour sampling (stays 0/255); a soft one bilinearly.
    """
    if params == IDENTITY:
        return images, label
    matrix = affine_matrix(params, *images.shape[-2:])
    return warp_frames(images, matrix), warp_frames(label, matrix, nearest=nearest_label)
