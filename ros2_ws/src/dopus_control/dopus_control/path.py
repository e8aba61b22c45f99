"""A sweep path on the skin: points, outward normals and the probe's nominal orientation along it.

The straight segment between the start and end points is sampled every millimetre and each sample
is projected onto the skin; the path is that polyline, parametrised by arc length ``s``. The nominal
probe orientation at ``s`` is normal to the skin with the image plane across the path, in the
image-frame convention of ``robot_description`` and with ``dopus_sim.probe``'s handedness:
image y (depth, the beam) = inward normal, image z (the image plane's normal) = minus the direction of
travel, image x (lateral) = y x z = travel x beam, which is ``dopus_sim``'s ``lateral`` axis (its
``elevation`` axis is -z). A tilt ``a`` (the fan motion's out-of-plane angle) rotates that frame by
``a`` about its lateral x axis: a positive tilt turns the beam towards +z, i.e. back against the
direction of travel - towards the heart on a sweep from the axilla to the wrist, as in ``dopus_sim``.
"""

from __future__ import annotations

import numpy as np

from dopus_control.robot_description import probe_image_transform
from dopus_control.skin import ArmSkin
from dopus_control.vec import cross, unit

R_TIP_IMAGE = probe_image_transform()[:3, :3]


def rot_x(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def project_to_skin(skin: ArmSkin, point: np.ndarray, iters: int = 3) -> tuple[np.ndarray, np.ndarray, float]:
    """(surface point, outward normal, distance from ``point`` to it) for one world point."""
    p = np.asarray(point, dtype=float)
    q = skin.query(p)
    for _ in range(iters - 1):
        q = skin.query(q.surface[0])
    return q.surface[0], q.normal[0], float(np.linalg.norm(q.surface[0] - p))


def image_frame(normal: np.ndarray, tangent: np.ndarray) -> np.ndarray:
    """Nominal image-frame rotation for an outward skin normal and a travel direction (see above)."""
    y = -unit(normal)
    z = -unit(tangent - y * float(tangent @ y))
    return np.column_stack((cross(y, z), y, z))


class SkinPath:
    """The path from ``start`` to ``end`` (world points near the skin) on the skin surface."""

    def __init__(self, skin: ArmSkin, start: np.ndarray, end: np.ndarray, step: float = 1e-3) -> None:
        start, end = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
        n = max(2, int(np.ceil(np.linalg.norm(end - start) / step)) + 1)
        line = start + np.linspace(0.0, 1.0, n)[:, None] * (end - start)
        q = skin.query(line)
        for _ in range(2):
            q = skin.query(q.surface)
        self.points = q.surface
        self.normals = q.normal
        seg = np.linalg.norm(np.diff(self.points, axis=0), axis=1)
        self.s = np.concatenate([[0.0], np.cumsum(seg)])
        self.length = float(self.s[-1])
        tangents = np.gradient(self.points, self.s, axis=0)
        self.tangents = tangents / np.linalg.norm(tangents, axis=1, keepdims=True)
        self.frames = np.array([image_frame(n, t) for n, t in zip(self.normals, self.tangents, strict=True)])
        self._dpoints = np.diff(self.points, axis=0)
        self._dframes = np.diff(self.frames, axis=0)

    def _interp(self, s: float) -> tuple[int, float]:
        s = min(max(s, 0.0), self.length)
        i = min(int(np.searchsorted(self.s, s, side="right")) - 1, len(self.s) - 2)
        return i, (s - self.s[i]) / (self.s[i + 1] - self.s[i])

    def at(self, s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(skin point, outward normal, unit tangent) at arc length ``s`` (clamped to the path)."""
        i, a = self._interp(s)
        p = (1 - a) * self.points[i] + a * self.points[i + 1]
        n = (1 - a) * self.normals[i] + a * self.normals[i + 1]
        t = (1 - a) * self.tangents[i] + a * self.tangents[i + 1]
        return p, unit(n), unit(t)

    def image_rotation(self, s: float, tilt: float = 0.0) -> np.ndarray:
        """Image-frame rotation at ``s`` tilted by ``tilt`` rad about its lateral axis."""
        _, n, t = self.at(s)
        return image_frame(n, t) @ rot_x(tilt)

    def frame_at(self, s: float) -> tuple[np.ndarray, np.ndarray]:
        """(skin point, nominal image rotation) at ``s``, both interpolated between the 1 mm samples
        (the interpolated rotation is orthonormal to ~1e-8 for the small angles between samples)."""
        i, a = self._interp(s)
        return self.points[i] + a * self._dpoints[i], self.frames[i] + a * self._dframes[i]

    def tip_rotation(self, s: float, tilt: float = 0.0) -> np.ndarray:
        """The ``probe_tip`` frame rotation that puts the image frame at ``image_rotation(s, tilt)``."""
        return self.image_rotation(s, tilt) @ R_TIP_IMAGE.T

    def closest(self, point: np.ndarray) -> tuple[float, float]:
        """(arc length of the nearest path point, its distance) for a world point, on the polyline."""
        d = self.points[1:] - self.points[:-1]
        rel = np.asarray(point) - self.points[:-1]
        a = np.clip(np.einsum("ij,ij->i", rel, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)
        dist = np.linalg.norm(rel - a[:, None] * d, axis=1)
        i = int(np.argmin(dist))
        return float(self.s[i] + a[i] * (self.s[i + 1] - self.s[i])), float(dist[i])
