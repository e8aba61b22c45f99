"""The volunteer's skin surface, as the robot sees it: closest point, outward normal and indentation depth.

A ``Skin`` answers ``query(points)`` for (N, 3) world points with the nearest skin point, the outward
normal there and the depth of each point below the skin (positive inside the arm). Two kinds:

- ``CylinderSkin``: a plain cylinder arm lying on the table, exact (the placeholder phantom).
- ``TubeSkin``: a tube around a straight centre-line whose radius varies with the position along the
  arm and the angle around it, sampled on a grid (a tapered, non-circular limb). ``from_surface_fn``
  builds one from any skin function that gives the surface point along a ray from the centre-line.

``make_skin(volunteer)`` picks the skin for a volunteer id: the ``dopus_sim`` anatomy when it offers a
skin function, else the cylinder (see ``volunteer_skin``); switching is that one function.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Protocol

import numpy as np


@dataclass
class SkinQuery:
    """Per query point: ``surface`` (N, 3) nearest skin point, ``normal`` (N, 3) outward, ``depth`` (N,)."""

    surface: np.ndarray
    normal: np.ndarray
    depth: np.ndarray


class Skin(Protocol):
    """Anything that can tell where the skin is."""

    axis_origin: np.ndarray
    axis_dir: np.ndarray
    length: float

    def query(self, points: np.ndarray) -> SkinQuery: ...

    def rings(self, n_along: int = 13) -> np.ndarray:
        """(n_along, n_around, 3) skin points on rings spread along the arm (collision hulls, meshes)."""
        ...


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _axis_basis(axis_dir: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors orthogonal to the axis; ``u`` points up (world +z) when the axis is horizontal."""
    up = np.array([0.0, 0.0, 1.0])
    u = up - axis_dir * float(up @ axis_dir)
    if np.linalg.norm(u) < 1e-6:
        u = np.array([1.0, 0.0, 0.0]) - axis_dir * float(axis_dir[0])
    u = _unit(u)
    return u, np.cross(axis_dir, u)


class CylinderSkin:
    """A circular cylinder of ``radius`` around the axis ``origin + t * direction``, 0 <= t <= length."""

    def __init__(self, origin: np.ndarray, direction: np.ndarray, radius: float, length: float) -> None:
        self.axis_origin = np.asarray(origin, dtype=float)
        self.axis_dir = _unit(np.asarray(direction, dtype=float))
        self.radius = float(radius)
        self.length = float(length)

    def query(self, points: np.ndarray) -> SkinQuery:
        d = np.atleast_2d(points) - self.axis_origin
        t = d @ self.axis_dir
        radial = d - t[:, None] * self.axis_dir
        r = np.sqrt(np.einsum("ij,ij->i", radial, radial))
        normal = radial / np.maximum(r, 1e-12)[:, None]
        surface = self.axis_origin + t[:, None] * self.axis_dir + self.radius * normal
        return SkinQuery(surface, normal, self.radius - r)

    def rings(self, n_along: int = 13, n_around: int = 48) -> np.ndarray:
        t = np.linspace(0.0, self.length, n_along)
        return _rings(self.axis_origin, self.axis_dir, t, np.full((n_along, n_around), self.radius))


class TubeSkin:
    """Radius ``radii[i, j]`` at ``t[i]`` along the axis and angle ``2 pi j / n`` around it (from ``u``)."""

    def __init__(self, origin: np.ndarray, direction: np.ndarray, t: np.ndarray, radii: np.ndarray) -> None:
        self.axis_origin = np.asarray(origin, dtype=float)
        self.axis_dir = _unit(np.asarray(direction, dtype=float))
        self.t = np.asarray(t, dtype=float)
        self.radii = np.asarray(radii, dtype=float)
        self.length = float(self.t[-1])
        self._u, self._v = _axis_basis(self.axis_dir)
        self._dt = float(self.t[1] - self.t[0])
        self._dth = 2 * np.pi / self.radii.shape[1]

    @classmethod
    def from_surface_fn(
        cls, origin: np.ndarray, direction: np.ndarray, length: float,
        radius_fn: Callable[[np.ndarray, np.ndarray], np.ndarray], step: float = 0.002, n_around: int = 72,
    ) -> TubeSkin:
        """Sample ``radius_fn(t, theta)`` (arrays of equal shape, metres and rad) on a grid."""
        t = np.arange(0.0, length + 0.5 * step, step)
        th = np.arange(n_around) * 2 * np.pi / n_around
        tt, hh = np.meshgrid(t, th, indexing="ij")
        return cls(origin, direction, t, np.asarray(radius_fn(tt, hh), dtype=float))

    def _radius(self, t: np.ndarray, th: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Bilinear radius and its derivatives d/dt, d/dtheta."""
        fi = np.clip(t / self._dt, 0.0, len(self.t) - 1.000001)
        fj = np.mod(th, 2 * np.pi) / self._dth
        i, j = fi.astype(int), fj.astype(int)
        a, b = fi - i, fj - j
        j1 = (j + 1) % self.radii.shape[1]
        r00, r01 = self.radii[i, j], self.radii[i, j1]
        r10, r11 = self.radii[i + 1, j], self.radii[i + 1, j1]
        r = (1 - a) * ((1 - b) * r00 + b * r01) + a * ((1 - b) * r10 + b * r11)
        dr_dt = ((1 - b) * (r10 - r00) + b * (r11 - r01)) / self._dt
        dr_dth = ((1 - a) * (r01 - r00) + a * (r11 - r10)) / self._dth
        return r, dr_dt, dr_dth

    def query(self, points: np.ndarray) -> SkinQuery:
        d = np.atleast_2d(points) - self.axis_origin
        t = d @ self.axis_dir
        x, y = d @ self._u, d @ self._v
        th = np.arctan2(y, x)
        rho = np.hypot(x, y)
        r, dr_dt, dr_dth = self._radius(t, th)
        e_r = np.outer(np.cos(th), self._u) + np.outer(np.sin(th), self._v)
        e_th = np.outer(-np.sin(th), self._u) + np.outer(np.cos(th), self._v)
        normal = _unit(e_r - (dr_dth / np.maximum(r, 1e-9))[:, None] * e_th - dr_dt[:, None] * self.axis_dir)
        surface = self.axis_origin + t[:, None] * self.axis_dir + r[:, None] * e_r
        depth = (r - rho) * np.einsum("ij,ij->i", normal, e_r)
        return SkinQuery(surface, normal, depth)

    def rings(self, n_along: int = 13) -> np.ndarray:
        idx = np.linspace(0, len(self.t) - 1, min(n_along, len(self.t))).astype(int)
        return _rings(self.axis_origin, self.axis_dir, self.t[idx], self.radii[idx])


def _rings(origin: np.ndarray, axis: np.ndarray, t: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Points of radius ``radii[i, j]`` at ``t[i]`` along the axis and angle 2 pi j / n around it."""
    u, v = _axis_basis(axis)
    th = np.arange(radii.shape[1]) * 2 * np.pi / radii.shape[1]
    ring = np.cos(th)[:, None] * u + np.sin(th)[:, None] * v
    return origin + t[:, None, None] * axis + radii[:, :, None] * ring


# ---- volunteers -----------------------------------------------------------------------------------

PLACEHOLDER_RADIUS_M = 0.04
PLACEHOLDER_LENGTH_M = 0.60


def placeholder_skin(table_height: float = 0.0) -> CylinderSkin:
    """A 40 mm-radius arm, 0.6 m long from the axilla (x = 0) along world +x, lying on the table at y = 0."""
    origin = np.array([0.0, 0.0, table_height + PLACEHOLDER_RADIUS_M])
    return CylinderSkin(origin, np.array([1.0, 0.0, 0.0]), PLACEHOLDER_RADIUS_M, PLACEHOLDER_LENGTH_M)


def volunteer_skin(volunteer: object) -> Skin | None:
    """Adapter from a ``dopus_sim`` volunteer to a ``Skin``, or None when it offers no usable skin.

    Accepted: an object with ``skin_radius(t, theta)`` plus ``axis_origin``, ``axis_dir``, ``length``
    (a tube parametrisation), or a ``skin`` attribute/method returning such an object or a ``Skin``.
    """
    skin = getattr(volunteer, "skin", None)
    skin = skin() if callable(skin) else skin
    for candidate in (skin, volunteer):
        if candidate is None:
            continue
        if hasattr(candidate, "query") and hasattr(candidate, "axis_dir"):
            return candidate  # already a Skin
        if all(hasattr(candidate, a) for a in ("skin_radius", "axis_origin", "axis_dir", "length")):
            return TubeSkin.from_surface_fn(
                np.asarray(candidate.axis_origin), np.asarray(candidate.axis_dir), float(candidate.length),
                candidate.skin_radius,
            )
    return None


def make_skin(volunteer: int | None = None) -> Skin:
    """The skin of volunteer ``volunteer`` from ``dopus_sim.anatomy``; the placeholder cylinder when None
    (or negative) or when the simulator's anatomy is not installed. Raises ValueError when the anatomy
    exists but gives no skin the adapter understands."""
    if volunteer is None or volunteer < 0:
        return placeholder_skin()
    try:
        from dopus_sim.anatomy import make_volunteer  # type: ignore[import-not-found]
    except ImportError:
        return placeholder_skin()
    skin = volunteer_skin(make_volunteer(volunteer))
    if skin is None:
        raise ValueError(f"dopus_sim volunteer {volunteer} offers no skin surface this adapter understands")
    return skin
