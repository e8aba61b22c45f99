"""Probe-skin contact: soft tissue as a lumped Kelvin-Voigt element under the probe face.

PyBullet's rigid contact cannot give a tissue of 125-500 N/m, so the probe face does not collide
rigidly with the arm. Instead, every physics step, this model reads the probe's simulated pose and
velocity, finds how deep the face is pressed into the undeformed skin and returns the reaction
force, which the world applies to the probe link (``applyExternalForce``) before stepping:

- the face (51.3 x 10 mm) is sampled at its centre, array ends and elevational edges; the
  indentation ``delta`` is the deepest sample's depth below the skin (``Skin.query``);
- normal force ``F_n = max(0, k * delta + k3 * max(0, delta - delta_lin)^3 + d * d(delta)/dt)`` (no
  adhesion): tissue stiffness ``k`` (300-500 N/m, the 125-500 N/m range the paper cites) for the first
  ``delta_lin`` (5 mm) of indentation, then stiffening as the tissue is squeezed against bone (``k3``:
  10 N at about 12 mm on a 300 N/m arm); damping ``d``; ``d(delta)/dt`` is the normal velocity of the
  face at the contact point (rigid-body velocity, not a finite difference);
- it acts along the depth-weighted mean skin normal at the centre of pressure (depth-weighted mean
  of the samples in contact), so a tilted face feels the torque of its deeper edge;
- gel-lubricated friction: regularised Coulomb ``-mu F_n v_t / sqrt(|v_t|^2 + v0^2)``.

The wrench the robot "measures" is exactly this force as PyBullet integrated it (see
``RobotSim``): the probe on the skin, expressed in the ``probe_tip`` frame, torque about the tip.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dopus_control.robot_description import PROBE_FACE_ELEVATION_M, PROBE_FACE_LATERAL_M
from dopus_control.skin import ArmSkin
from dopus_control.vec import cross

FRICTION_V0 = 1e-3  # m/s, regularisation speed of the Coulomb friction


def face_samples() -> np.ndarray:
    """(5, 3) points on the probe face in the ``probe_tip`` frame: the centre, the two ends of the
    array (x, lateral) and the two elevational edges (y) - where a flat face meets a limb first."""
    a, e = 0.5 * PROBE_FACE_LATERAL_M, 0.5 * PROBE_FACE_ELEVATION_M
    return np.array([[0.0, 0.0, 0.0], [-a, 0.0, 0.0], [a, 0.0, 0.0], [0.0, -e, 0.0], [0.0, e, 0.0]])


@dataclass
class Contact:
    """One step's contact: force on the probe (world), where it acts, and the normal load."""

    force: np.ndarray  # (3,) N, exerted by the tissue on the probe
    point: np.ndarray  # (3,) centre of pressure, world
    normal: np.ndarray  # (3,) outward skin normal, world
    depth: float  # m, indentation of the deepest face sample (<= 0: not touching)
    normal_force: float  # N, >= 0

    @property
    def in_contact(self) -> bool:
        return self.normal_force > 0.0


NO_CONTACT = Contact(np.zeros(3), np.zeros(3), np.array([0.0, 0.0, 1.0]), -1.0, 0.0)


class TissueContact:
    """The lumped tissue model; see the module docstring."""

    def __init__(
        self, skin: ArmSkin, stiffness: float = 300.0, damping: float = 3.0, friction: float = 0.1,
        linear_depth: float = 0.005, stiffening: float = 2e7, samples: np.ndarray | None = None,
    ) -> None:
        self.skin = skin
        self.stiffness = float(stiffness)
        self.linear_depth = float(linear_depth)
        self.stiffening = float(stiffening)
        self.damping = float(damping)
        self.friction = float(friction)
        self.samples = face_samples() if samples is None else np.asarray(samples, dtype=float)

    def compute(self, tip_pos: np.ndarray, tip_rot: np.ndarray, v_tip: np.ndarray, w_tip: np.ndarray) -> Contact:
        """Contact of the face at the tip pose (world) moving with linear ``v_tip`` and angular ``w_tip``.

        Plain-float arithmetic on purpose: it runs every physics step on five points."""
        pts = (tip_pos + self.samples @ tip_rot.T).tolist()
        hits = [self.skin.depth_normal(*p) for p in pts]
        deepest = max(h[0] for h in hits)
        if deepest <= 0.0:
            return Contact(NO_CONTACT.force, tip_pos, np.array(hits[0][1:]), deepest, 0.0)
        point, normal = _weighted_centre(pts, hits)
        tx, ty, tz = tip_pos.tolist()
        rx, ry, rz = point[0] - tx, point[1] - ty, point[2] - tz
        (vx, vy, vz), (wx, wy, wz) = v_tip.tolist(), w_tip.tolist()
        vx, vy, vz = vx + wy * rz - wz * ry, vy + wz * rx - wx * rz, vz + wx * ry - wy * rx
        nx, ny, nz = normal
        v_n = vx * nx + vy * ny + vz * nz
        f_n = max(0.0, self.elastic_force(deepest) - self.damping * v_n)
        tx, ty, tz = vx - v_n * nx, vy - v_n * ny, vz - v_n * nz
        fr = -self.friction * f_n / math.sqrt(tx * tx + ty * ty + tz * tz + FRICTION_V0**2)
        force = np.array((f_n * nx + fr * tx, f_n * ny + fr * ty, f_n * nz + fr * tz))
        return Contact(force, np.array(point), np.array(normal), deepest, f_n)

    def elastic_force(self, depth: float) -> float:
        """Static normal force (N) at an indentation ``depth`` (m) >= 0."""
        beyond = depth - self.linear_depth
        return self.stiffness * depth + (self.stiffening * beyond**3 if beyond > 0.0 else 0.0)


def _weighted_centre(pts: list[list[float]], hits: list[tuple[float, float, float, float]]
                     ) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """Depth-weighted centre of pressure and unit mean normal of the samples in contact."""
    w = px = py = pz = nx = ny = nz = 0.0
    for (x, y, z), (d, a, b, c) in zip(pts, hits, strict=True):
        if d > 0.0:
            w += d
            px, py, pz, nx, ny, nz = px + d * x, py + d * y, pz + d * z, nx + d * a, ny + d * b, nz + d * c
    n = math.sqrt(nx * nx + ny * ny + nz * nz)
    return (px / w, py / w, pz / w), (nx / n, ny / n, nz / n)


def probe_wrench(contact: Contact, tip_pos: np.ndarray, tip_rot: np.ndarray) -> np.ndarray:
    """(6,) wrench of the probe on the skin [force, torque about the tip], in the ``probe_tip`` frame."""
    f = -contact.force
    torque = cross(contact.point - tip_pos, f)
    return np.concatenate([tip_rot.T @ f, tip_rot.T @ torque])
