"""KUKA LBR iiwa 14 R820 + probe holder + linear probe: the numbers and the URDF written from them.

Kinematics (zero configuration, arm straight up, every joint frame aligned with the base):
base -> A2 0.36 m, A2 -> A4 0.42 m, A4 -> A6 0.40 m, A6 -> flange 0.126 m, axes z, y, z, -y, z, y, z.
Joint limits and speeds are the datasheet's; torques the iiwa 14's rated maximum. Link masses sum to
30 kg (datasheet 29.5 kg); each link's inertia is that of a solid cylinder of the link's length and
radius, centred between its joints.

The probe (a 12L3-like linear array, 51.3 mm aperture) sits in a holder on the flange; its face
centre is the frame ``probe_tip`` (z along the probe centreline, out of the face into tissue, x along
the array). The calibrated image frame ``image`` shares its origin: x lateral along the face, y depth
along the centreline into tissue, z elevational (the image-plane normal). A pixel (col, row) of a
W x H image maps to ``pixel_to_image`` in that frame.

``write_urdf()`` regenerates ``description/iiwa14_probe.urdf``; a test checks the file is current.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

JOINT_NAMES = tuple(f"iiwa_joint_{i}" for i in range(1, 8))
JOINT_LIMITS_DEG = (170.0, 120.0, 170.0, 120.0, 170.0, 120.0, 175.0)
JOINT_SPEED_DEG_S = (85.0, 85.0, 100.0, 75.0, 130.0, 135.0, 135.0)
JOINT_TORQUE_NM = (320.0, 320.0, 176.0, 176.0, 110.0, 40.0, 40.0)
JOINT_AXES = ((0, 0, 1), (0, 1, 0), (0, 0, 1), (0, -1, 0), (0, 0, 1), (0, 1, 0), (0, 0, 1))
# z offset of joint i (A1..A7) in its parent link frame, then the flange's in link_7
JOINT_OFFSETS_M = (0.1575, 0.2025, 0.2045, 0.2155, 0.1845, 0.2155, 0.081)
FLANGE_OFFSET_M = 0.045
LINK_MASSES_KG = (6.4, 5.8, 5.8, 4.0, 3.5, 2.2, 1.9, 0.4)  # link_0 (base) .. link_7
LINK_RADII_M = (0.11, 0.075, 0.075, 0.068, 0.068, 0.06, 0.055, 0.045)

HOLDER_MASS_KG = 0.15
HOLDER_LENGTH_M = 0.04
HOLDER_RADIUS_M = 0.035
PROBE_MASS_KG = 0.18
PROBE_BODY_M = (0.062, 0.022, 0.12)  # lateral, elevational, along the centreline
PROBE_FACE_LATERAL_M = 0.0513
PROBE_FACE_ELEVATION_M = 0.010
IMAGE_DEPTH_M = 0.045
FLANGE_TO_TIP_M = HOLDER_LENGTH_M + PROBE_BODY_M[2]

BASE_LINK = "iiwa_link_0"
FLANGE_FRAME = "iiwa_flange"
PROBE_LINK = "probe"
TIP_FRAME = "probe_tip"
IMAGE_FRAME = "image"

URDF_PATH = Path(__file__).resolve().parent / "description" / "iiwa14_probe.urdf"

# tip -> image rotation: image x = tip x, image y = tip z, image z = -tip y (Rx(+90 deg))
_R_TIP_IMAGE = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def joint_limits_rad() -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) joint position limits in rad."""
    hi = np.radians(np.array(JOINT_LIMITS_DEG))
    return -hi, hi


def joint_speed_limits() -> np.ndarray:
    """Datasheet maximum joint speeds in rad/s."""
    return np.radians(np.array(JOINT_SPEED_DEG_S))


def joint_torque_limits() -> np.ndarray:
    return np.array(JOINT_TORQUE_NM)


def probe_image_transform() -> np.ndarray:
    """4x4 homogeneous transform of the image frame in the ``probe_tip`` frame (tip -> image plane)."""
    t = np.eye(4)
    t[:3, :3] = _R_TIP_IMAGE
    return t


def pixel_to_image(col: float, row: float, width_px: int, height_px: int) -> np.ndarray:
    """Point (m) in the image frame of pixel centre (col, row) of a W x H image of the full field of view."""
    x = ((col + 0.5) / width_px - 0.5) * PROBE_FACE_LATERAL_M
    y = (row + 0.5) / height_px * IMAGE_DEPTH_M
    return np.array([x, y, 0.0])


# ---- URDF writing -----------------------------------------------------------------------------


@dataclass(frozen=True)
class _Body:
    mass: float
    com_z: float
    ixx: float
    iyy: float
    izz: float


def _cylinder(mass: float, radius: float, length: float, com_z: float) -> _Body:
    ixx = mass * (3 * radius**2 + length**2) / 12.0
    return _Body(mass, com_z, ixx, ixx, 0.5 * mass * radius**2)


def _box(mass: float, size: tuple[float, float, float], com_z: float) -> _Body:
    x, y, z = size
    return _Body(mass, com_z, mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12)


def _inertial(b: _Body) -> str:
    return (
        f'    <inertial>\n      <origin xyz="0 0 {b.com_z:.6g}" rpy="0 0 0"/>\n      <mass value="{b.mass:.6g}"/>\n'
        f'      <inertia ixx="{b.ixx:.6g}" ixy="0" ixz="0" iyy="{b.iyy:.6g}" iyz="0" izz="{b.izz:.6g}"/>\n'
        "    </inertial>\n"
    )


def _geometry(shape: str, com_z: float) -> str:
    out = ""
    for tag in ("visual", "collision"):
        out += f'    <{tag}>\n      <origin xyz="0 0 {com_z:.6g}" rpy="0 0 0"/>\n'
        out += f"      <geometry>{shape}</geometry>\n    </{tag}>\n"
    return out


def _link(name: str, body: _Body | None = None, shape: str = "") -> str:
    inner = _inertial(body or _Body(1e-3, 0.0, 1e-7, 1e-7, 1e-7))
    if shape and body is not None:
        inner += _geometry(shape, body.com_z)
    return f'  <link name="{name}">\n{inner}  </link>\n'


def _joint(name: str, parent: str, child: str, z: float, index: int | None = None, rpy: str = "0 0 0") -> str:
    head = f'  <joint name="{name}" type="{"fixed" if index is None else "revolute"}">\n'
    body = f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    body += f'    <origin xyz="0 0 {z:.6g}" rpy="{rpy}"/>\n'
    if index is not None:
        lim = math.radians(JOINT_LIMITS_DEG[index])
        speed = math.radians(JOINT_SPEED_DEG_S[index])
        body += '    <axis xyz="{} {} {}"/>\n'.format(*JOINT_AXES[index])
        body += (f'    <limit lower="{-lim:.9f}" upper="{lim:.9f}" effort="{JOINT_TORQUE_NM[index]:g}" '
                 f'velocity="{speed:.9f}"/>\n')
        body += '    <dynamics damping="0" friction="0"/>\n'
    return head + body + "  </joint>\n"


def _arm_links() -> str:
    lengths = (*JOINT_OFFSETS_M[1:], FLANGE_OFFSET_M)
    out = ""
    base_len = JOINT_OFFSETS_M[0]
    base = _cylinder(LINK_MASSES_KG[0], LINK_RADII_M[0], base_len, base_len / 2)
    out += _link(BASE_LINK, base, f'<cylinder radius="{LINK_RADII_M[0]}" length="{base_len}"/>')
    for i, length in enumerate(lengths, start=1):
        r = LINK_RADII_M[i]
        body = _cylinder(LINK_MASSES_KG[i], r, length, length / 2)
        out += _link(f"iiwa_link_{i}", body, f'<cylinder radius="{r}" length="{length}"/>')
        out += _joint(JOINT_NAMES[i - 1], f"iiwa_link_{i - 1}", f"iiwa_link_{i}", JOINT_OFFSETS_M[i - 1], i - 1)
    return out


def _tool_links() -> str:
    holder = _cylinder(HOLDER_MASS_KG, HOLDER_RADIUS_M, HOLDER_LENGTH_M, HOLDER_LENGTH_M / 2)
    probe = _box(PROBE_MASS_KG, PROBE_BODY_M, PROBE_BODY_M[2] / 2)
    box = '<box size="{} {} {}"/>'.format(*PROBE_BODY_M)
    out = _link(FLANGE_FRAME)
    out += _joint("iiwa_flange_joint", "iiwa_link_7", FLANGE_FRAME, FLANGE_OFFSET_M)
    out += _link("probe_holder", holder, f'<cylinder radius="{HOLDER_RADIUS_M}" length="{HOLDER_LENGTH_M}"/>')
    out += _joint("probe_holder_joint", FLANGE_FRAME, "probe_holder", 0.0)
    out += _link(PROBE_LINK, probe, box)
    out += _joint("probe_joint", "probe_holder", PROBE_LINK, HOLDER_LENGTH_M)
    out += _link(TIP_FRAME)
    out += _joint("probe_tip_joint", PROBE_LINK, TIP_FRAME, PROBE_BODY_M[2])
    out += _link(IMAGE_FRAME)
    out += _joint("image_joint", TIP_FRAME, IMAGE_FRAME, 0.0, rpy=f"{math.pi / 2:.12f} 0 0")
    return out


def urdf_text() -> str:
    """The URDF of the iiwa 14 with the probe, as written by this module."""
    head = (
        '<?xml version="1.0"?>\n<!-- Generated by dopus_control.robot_description.write_urdf(); do not edit. -->\n'
        '<robot name="iiwa14_probe">\n'
    )
    return head + _arm_links() + _tool_links() + "</robot>\n"


def write_urdf(path: Path = URDF_PATH) -> Path:
    path.write_text(urdf_text())
    return path


if __name__ == "__main__":
    print(write_urdf())
