"""The robot description: datasheet numbers, URDF up to date, forward kinematics three ways."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from dopus_control import robot_description as rd
from dopus_control.dynamics import RobotModel, yaw_matrix
from dopus_control.skin import placeholder_skin
from dopus_control.world import BulletWorld

FRAMES = [f"iiwa_link_{i}" for i in range(1, 8)] + [rd.FLANGE_FRAME, rd.PROBE_LINK, rd.TIP_FRAME, rd.IMAGE_FRAME]
BASE = np.array([0.35, -0.55, 0.0])
YAW = np.radians(90.0)


def _rot(axis: tuple[int, int, int], angle: float) -> np.ndarray:
    return pin.exp3(np.array(axis, dtype=float) * angle)


def datasheet_fk(q: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Forward kinematics written from the description's constants only (base frame)."""
    pos, rot = np.array([0.0, 0.0, rd.JOINT_OFFSETS_M[0]]), np.eye(3)
    out = {}
    for i in range(7):
        rot = rot @ _rot(rd.JOINT_AXES[i], q[i])
        out[f"iiwa_link_{i + 1}"] = (pos.copy(), rot.copy())
        step = rd.JOINT_OFFSETS_M[i + 1] if i < 6 else rd.FLANGE_OFFSET_M
        pos = pos + rot @ np.array([0.0, 0.0, step])
    out[rd.FLANGE_FRAME] = (pos, rot)
    out[rd.PROBE_LINK] = (pos + rot @ np.array([0.0, 0.0, rd.HOLDER_LENGTH_M]), rot)
    tip = pos + rot @ np.array([0.0, 0.0, rd.FLANGE_TO_TIP_M])
    out[rd.TIP_FRAME] = (tip, rot)
    out[rd.IMAGE_FRAME] = (tip, rot @ rd.probe_image_transform()[:3, :3])
    return out


def test_urdf_file_is_generated_from_the_description() -> None:
    assert rd.URDF_PATH.read_text() == rd.urdf_text()


def test_kinematic_chain_and_datasheet_limits() -> None:
    assert sum(rd.JOINT_OFFSETS_M[:2]) == pytest.approx(0.36)
    assert sum(rd.JOINT_OFFSETS_M[2:4]) == pytest.approx(0.42)
    assert sum(rd.JOINT_OFFSETS_M[4:6]) == pytest.approx(0.40)
    assert rd.JOINT_OFFSETS_M[6] + rd.FLANGE_OFFSET_M == pytest.approx(0.126)
    model = RobotModel().model
    np.testing.assert_allclose(np.degrees(model.upperPositionLimit), [170, 120, 170, 120, 170, 120, 175])
    np.testing.assert_allclose(np.degrees(model.lowerPositionLimit), [-170, -120, -170, -120, -170, -120, -175])
    np.testing.assert_allclose(np.degrees(model.velocityLimit), [85, 85, 100, 75, 130, 135, 135])
    robot_mass = sum(rd.LINK_MASSES_KG)
    assert 29.0 <= robot_mass <= 31.0
    total = sum(inertia.mass for inertia in model.inertias)  # the universe body holds the base link
    assert total == pytest.approx(robot_mass + rd.HOLDER_MASS_KG + rd.PROBE_MASS_KG + 0.003)


def test_forward_kinematics_match_pinocchio_and_pybullet() -> None:
    model = RobotModel(BASE, YAW)
    world = BulletWorld(1e-3, BASE, YAW, placeholder_skin().rings())
    try:
        rng = np.random.default_rng(7)
        lo, hi = rd.joint_limits_rad()
        for _ in range(10):
            q = rng.uniform(lo, hi)
            world.reset(q)
            expected = datasheet_fk(q)
            for frame in FRAMES:
                p_ref, r_ref = expected[frame]
                p_ref, r_ref = BASE + yaw_matrix(YAW) @ p_ref, yaw_matrix(YAW) @ r_ref
                p_pin, r_pin = model.frame_pose(q, frame)
                p_bul, r_bul = world.link_pose(frame)
                np.testing.assert_allclose(p_pin, p_ref, atol=1e-6, err_msg=frame)
                np.testing.assert_allclose(p_bul, p_ref, atol=1e-6, err_msg=frame)
                np.testing.assert_allclose(r_pin, r_ref, atol=1e-6, err_msg=frame)
                np.testing.assert_allclose(r_bul, r_ref, atol=1e-6, err_msg=frame)
    finally:
        world.close()


def test_zero_configuration_tip_height() -> None:
    pos, rot = RobotModel().tip_pose(np.zeros(7))
    np.testing.assert_allclose(pos, [0, 0, 0.36 + 0.42 + 0.40 + 0.126 + rd.FLANGE_TO_TIP_M], atol=1e-12)
    np.testing.assert_allclose(rot, np.eye(3), atol=1e-12)


def test_image_frame_calibration() -> None:
    t = rd.probe_image_transform()
    r = t[:3, :3]
    np.testing.assert_allclose(t[:3, 3], 0.0)
    np.testing.assert_allclose(r[:, 0], [1, 0, 0])  # lateral: along the array (tip x)
    np.testing.assert_allclose(r[:, 1], [0, 0, 1])  # depth: along the centreline into tissue (tip z)
    np.testing.assert_allclose(r[:, 2], np.cross(r[:, 0], r[:, 1]))  # elevational = image-plane normal
    centre = rd.pixel_to_image(-0.5 + 320 / 2, -0.5, 320, 320)
    np.testing.assert_allclose(centre, [0.0, 0.0, 0.0], atol=1e-12)
    corner = rd.pixel_to_image(319.5, 319.5, 320, 320)
    np.testing.assert_allclose(corner, [rd.PROBE_FACE_LATERAL_M / 2, rd.IMAGE_DEPTH_M, 0.0])


def test_pybullet_uses_the_urdf_inertias() -> None:
    import pybullet as pb

    world = BulletWorld(1e-3, BASE, YAW, placeholder_skin().rings())
    try:
        mass, _, inertia = pb.getDynamicsInfo(world.robot, world.links["iiwa_link_2"], physicsClientId=world.cid)[:3]
        assert mass == pytest.approx(rd.LINK_MASSES_KG[2])
        length, r = rd.JOINT_OFFSETS_M[2], rd.LINK_RADII_M[2]
        assert inertia[2] == pytest.approx(0.5 * mass * r * r, rel=1e-5)
        assert inertia[0] == pytest.approx(mass * (3 * r * r + length**2) / 12, rel=1e-5)
    finally:
        world.close()


def test_robot_yaml_is_generated_from_the_config() -> None:
    from dopus_control.robot_config import YAML_PATH, config_yaml

    assert YAML_PATH.read_text() == config_yaml()
