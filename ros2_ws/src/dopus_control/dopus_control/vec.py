"""Small-vector helpers for the 1 kHz loop (``np.cross`` and ``np.linalg.norm`` cost tens of µs there)."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b for 3-vectors."""
    return pin.skew(a) @ b


def norm(a: np.ndarray) -> float:
    return math.sqrt(float(a @ a))


def unit(a: np.ndarray) -> np.ndarray:
    return a / math.sqrt(float(a @ a))


def block_rot(rot: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """The 6x6 block-diagonal [[R, 0], [0, R]]."""
    r6 = np.zeros((6, 6)) if out is None else out
    r6[:3, :3] = rot
    r6[3:, 3:] = rot
    return r6
