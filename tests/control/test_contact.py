"""Skin geometry and the lumped soft-tissue contact model."""

from __future__ import annotations

import numpy as np
import pytest

from dopus_control.contact import TissueContact, probe_wrench
from dopus_control.path import SkinPath
from dopus_control.skin import ArmSkin, make_skin, placeholder_skin

DOWN = np.diag([1.0, -1.0, -1.0])  # tip frame with its z (the centreline) pointing down


def test_cylinder_skin_depth_and_normal() -> None:
    skin = placeholder_skin()
    top = np.array([0.3, 0.0, 0.08])
    q = skin.query(np.array([top, top - [0, 0, 0.002], [0.3, 0.04, 0.04], [0.3, 0.0, 0.09]]))
    np.testing.assert_allclose(q.depth, [0.0, 0.002, 0.0, -0.01], atol=1e-12)
    np.testing.assert_allclose(q.normal[0], [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(q.normal[2], [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(q.surface[1], top, atol=1e-12)


def test_volunteer_skin_matches_the_simulator() -> None:
    pytest.importorskip("dopus_sim")
    from dopus_sim.anatomy import make_volunteer

    vol = make_volunteer(3)
    skin = make_skin(3)
    assert skin.stiffness_n_m == pytest.approx(vol.stiffness_n_per_mm * 1e3)
    xs, ys = np.array([0.1, 0.3, 0.45, 0.55]), np.array([0.0, 0.01, -0.015, 0.005])
    points, normals = vol.skin_point_normal(xs, ys)
    q = skin.query(points)
    np.testing.assert_allclose(q.depth, 0.0, atol=2e-6)
    np.testing.assert_allclose(q.surface, points, atol=2e-6)
    np.testing.assert_allclose(q.normal, normals, atol=2e-3)
    inside = skin.query(points - 0.003 * normals)
    np.testing.assert_allclose(inside.depth, 0.003, atol=1e-4)


def test_normal_force_is_tissue_stiffness_times_indentation() -> None:
    model = TissueContact(placeholder_skin(), stiffness=300.0, damping=3.0, friction=0.1)
    tip = np.array([0.3, 0.0, 0.08 - 0.004])
    c = model.compute(tip, DOWN, np.zeros(3), np.zeros(3))
    assert c.normal_force == pytest.approx(300.0 * 0.004)
    np.testing.assert_allclose(c.force, [0, 0, 1.2], atol=1e-12)
    np.testing.assert_allclose(c.point, tip, atol=1e-12)  # the face centre is the deepest point
    wrench = probe_wrench(c, tip, DOWN)
    np.testing.assert_allclose(wrench[:3], [0, 0, 1.2], atol=1e-12)  # probe pushes along its +z
    # pulling out fast: damping may not make the tissue pull (no adhesion)
    c = model.compute(tip, DOWN, np.array([0, 0, 1.0]), np.zeros(3))
    assert c.normal_force == 0.0


def test_damping_and_friction_oppose_motion() -> None:
    model = TissueContact(placeholder_skin(), stiffness=300.0, damping=3.0, friction=0.1)
    tip = np.array([0.3, 0.0, 0.076])
    pressing = model.compute(tip, DOWN, np.array([0, 0, -0.01]), np.zeros(3))
    assert pressing.normal_force == pytest.approx(300 * 0.004 + 3.0 * 0.01)
    sliding = model.compute(tip, DOWN, np.array([0.01, 0, 0]), np.zeros(3))
    assert sliding.force[0] < 0
    assert -sliding.force[0] == pytest.approx(0.1 * sliding.normal_force, rel=0.01)


def test_tilted_face_presses_with_its_edge() -> None:
    model = TissueContact(placeholder_skin(), stiffness=300.0)
    tilt = np.radians(10.0)
    c_, s_ = np.cos(tilt), np.sin(tilt)
    across = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # array across the arm, pointing down
    rot = across @ np.array([[1, 0, 0], [0, c_, -s_], [0, s_, c_]])
    tip = np.array([0.3, 0.0, 0.078])
    c = model.compute(tip, rot, np.zeros(3), np.zeros(3))
    assert c.depth == pytest.approx(0.002 + 0.005 * s_, abs=1e-9)  # an elevational edge is deeper
    wrench = probe_wrench(c, tip, rot)
    assert abs(wrench[3]) > 1e-4  # and the off-centre load gives a moment about the lateral axis


def test_path_on_skin_follows_the_surface() -> None:
    skin = make_skin(-1)
    path = SkinPath(skin, np.array([0.3, 0.005, 0.09]), np.array([0.4, 0.005, 0.07]))
    assert path.length == pytest.approx(0.1, abs=1e-4)
    np.testing.assert_allclose(skin.query(path.points).depth, 0.0, atol=1e-12)
    rot = path.image_rotation(0.05)
    np.testing.assert_allclose(rot.T @ rot, np.eye(3), atol=1e-12)
    _, n, t = path.at(0.05)
    np.testing.assert_allclose(rot[:, 1], -n, atol=1e-12)  # depth axis into the skin
    np.testing.assert_allclose(rot[:, 2], -t, atol=1e-6)  # image normal against the travel
    assert isinstance(skin, ArmSkin)
