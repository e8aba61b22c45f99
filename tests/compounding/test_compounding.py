"""Compounding core: calibration, known-cylinder sweeps, hole filling, growth, pose matching."""

from __future__ import annotations

import numpy as np
import pytest

from dopus_mapping.compounding import (
    Compounder,
    CompoundingConfig,
    ImagePose,
    PoseBuffer,
    VoxelVolume,
    close_in_slabs,
    closing,
    image_mm_per_px,
    interpolate_pose,
    pixel_to_image_mm,
    pixel_to_world,
    surface_mask,
)
from dopus_mapping.surface_distance import surface_distances, volume_dice
from tests.compounding.synthetic import Cylinder, analytic_volume, cylinder_mask, sweep_poses

SHAPE = (160, 160)  # small masks keep the tests fast (0.32 x 0.28 mm pixels)


def _compound(cyl: Cylinder, poses: list[ImagePose], cfg: CompoundingConfig | None = None,
              skip: set[int] = frozenset(), shape=SHAPE) -> Compounder:
    comp = Compounder(cfg or CompoundingConfig())
    for k, pose in enumerate(poses):
        if k not in skip:
            comp.add_slice(cylinder_mask(cyl, pose, shape), pose)
    comp.finalize()
    return comp


def _cylinder(direction=(1.0, 0.0, 0.0), radius=1.5) -> Cylinder:
    d = np.asarray(direction, dtype=float)
    return Cylinder(np.array([3.0, -2.0, 5.0]), d / np.linalg.norm(d), radius)


def test_pixel_calibration_maps_the_top_centre_to_the_probe_face():
    h, w = 320, 320
    sx, sy = image_mm_per_px((h, w))
    assert sx == pytest.approx(51.3 / 320) and sy == pytest.approx(45 / 320)
    x, y = pixel_to_image_mm(np.array([0, w - 1, w / 2 - 0.5]), np.array([0, h - 1, -0.5]), (h, w))
    assert x == pytest.approx([-51.3 / 2 + sx / 2, 51.3 / 2 - sx / 2, 0.0])
    assert y == pytest.approx([sy / 2, 45 - sy / 2, 0.0])
    rot = np.column_stack([[0, 1, 0], [0, 0, -1], [-1, 0, 0]]).astype(float)
    pose = ImagePose(np.array([10.0, 20.0, 30.0]), rot)
    world = pixel_to_world(np.array([w / 2 - 0.5]), np.array([h - 0.5]), (h, w), pose)
    assert world[0] == pytest.approx([10.0, 20.0, 30.0 - 45.0])  # straight down the beam, full depth


def test_pose_from_metres_and_interpolation():
    rot = np.eye(3)
    a = ImagePose.from_metres(np.array([0.1, 0.0, 0.0]), rot)
    assert a.position == pytest.approx([100.0, 0.0, 0.0])
    c, s = np.cos(np.radians(20)), np.sin(np.radians(20))
    b = ImagePose(np.array([110.0, 0.0, 0.0]), np.array([[1, 0, 0], [0, c, -s], [0, s, c]]))
    mid = interpolate_pose(a, b, 0.5)
    assert mid.position == pytest.approx([105.0, 0.0, 0.0])
    c10, s10 = np.cos(np.radians(10)), np.sin(np.radians(10))
    assert mid.rotation == pytest.approx(np.array([[1, 0, 0], [0, c10, -s10], [0, s10, c10]]), abs=1e-9)


@pytest.mark.parametrize("direction,yaw,tilt", [((1, 0, 0), 0.0, 0.0), ((1, 0.3, 0.1), 25.0, 10.0)],
                         ids=["straight", "oblique"])
def test_cylinder_sweep_matches_the_analytic_cylinder(direction, yaw, tilt):
    cyl = _cylinder(direction)
    n, step = 16, 1.0  # 1 mm apart: 10 mm/s at 10 fps
    comp = _compound(cyl, sweep_poses(cyl, n, step, yaw_deg=yaw, tilt_deg=tilt))
    ref = analytic_volume(cyl, (n - 1) * step, comp.cfg.voxel_mm)
    dice = volume_dice(comp.volume, ref)
    dist = surface_distances(comp.volume, ref)
    assert dice >= 0.8, dice
    assert dist.mean_mm < 0.5 and dist.max_mm < 0.75, dist.summary()
    # analytic check: predicted surface voxels (away from the end caps) lie on the cylinder's wall
    pts = comp.points_mm(surface_only=True)
    along = cyl.along(pts)
    wall = pts[(along > 1.0) & (along < (n - 1) * step - 1.0)]
    offset = np.abs(cyl.radial_distance(wall) - cyl.radius)
    assert offset.mean() < 0.5 and offset.max() < 0.5


def test_hole_filling_bridges_a_missing_slice():
    cyl = _cylinder()
    poses = sweep_poses(cyl, 12, 1.0)
    missing = {5}  # a 2 mm gap between slices 4 and 6
    ref = analytic_volume(cyl, 11.0, 0.2)
    in_gap = ref.points_mm()
    in_gap = in_gap[(cyl.along(in_gap) > 4.2) & (cyl.along(in_gap) < 5.8)]

    def gap_coverage(comp: Compounder) -> float:
        idx = comp.volume.lattice_index(in_gap)
        inside = comp.volume.contains(idx)
        local = idx[inside] - comp.volume.offset
        return float(np.count_nonzero(comp.volume.data[tuple(local.T)])) / len(in_gap)

    filled = _compound(cyl, poses, skip=missing)
    unfilled = _compound(cyl, poses, CompoundingConfig(interpolate=False, closing_radius=0), skip=missing)
    assert gap_coverage(filled) > 0.95
    assert gap_coverage(unfilled) < 0.3
    assert volume_dice(filled.volume, ref) > volume_dice(unfilled.volume, ref)


def test_slices_farther_apart_than_max_gap_are_not_bridged():
    cyl = _cylinder()
    poses = sweep_poses(cyl, 2, 6.0)
    comp = _compound(cyl, poses, CompoundingConfig(max_gap_mm=5.0))
    pts = comp.volume.points_mm()
    assert not np.any((cyl.along(pts) > 1.0) & (cyl.along(pts) < 5.0))
    comp = _compound(cyl, poses, CompoundingConfig(max_gap_mm=10.0))
    pts = comp.volume.points_mm()
    assert np.any((cyl.along(pts) > 2.9) & (cyl.along(pts) < 3.1))


def _disc(shape, centre_mm: tuple[float, float], radius_mm: float) -> np.ndarray:
    v, u = np.mgrid[0:shape[0], 0:shape[1]]
    x, y = pixel_to_image_mm(u, v, shape)
    inside = (x - centre_mm[0]) ** 2 + (y - centre_mm[1]) ** 2 <= radius_mm ** 2
    return np.where(inside, 255, 0).astype(np.uint8)


def test_shape_based_interpolation_follows_a_moving_vessel():
    # the vessel moves 1.5 mm sideways between two slices 1 mm apart: halfway it is halfway across
    rot = np.column_stack([[0, 1, 0], [0, 0, -1], [-1, 0, 0]]).astype(float)  # lateral = +y, depth = -z
    comp = Compounder()
    comp.add_slice(_disc(SHAPE, (0.0, 10.0), 1.2), ImagePose(np.zeros(3), rot))
    comp.add_slice(_disc(SHAPE, (1.5, 10.0), 1.2), ImagePose(np.array([1.0, 0.0, 0.0]), rot))
    pts = comp.volume.points_mm()
    middle = pts[np.abs(pts[:, 0] - 0.4) < 0.05]
    assert len(middle) > 0
    assert middle[:, 1].mean() == pytest.approx(0.4 * 1.5, abs=0.15)
    assert middle[:, 2].mean() == pytest.approx(-10.0, abs=0.15)


def test_label_at_pane_resolution_gives_the_same_volume():
    cyl = _cylinder()
    poses = sweep_poses(cyl, 8, 1.0)
    fine = _compound(cyl, poses, shape=(733, 497))
    coarse = _compound(cyl, poses, shape=SHAPE)
    assert volume_dice(fine.volume, coarse.volume) > 0.85


def test_volume_grows_and_keeps_its_voxels():
    vol = VoxelVolume(0.5)
    vol.grow_to(np.array([0, 0, 0]), np.array([3, 3, 3]), margin=1, max_voxels=10**6)
    vol.set_indices(np.array([[1, 2, 3]]))
    vol.grow_to(np.array([-10, 0, 0]), np.array([3, 8, 3]), margin=2, max_voxels=10**6)
    assert vol.count == 1
    assert vol.points_mm()[0] == pytest.approx([0.5, 1.0, 1.5])
    with pytest.raises(MemoryError):
        vol.grow_to(np.array([0, 0, 0]), np.array([10**4, 10**4, 10**4]), 0, max_voxels=10**6)


def test_fixed_box_without_growth_drops_outside_samples():
    cyl = _cylinder()
    cfg = CompoundingConfig(bbox_mm=[0.0, -5.0, 0.0, 5.0, 1.0, 10.0], grow=False)
    comp = _compound(cyl, sweep_poses(cyl, 10, 1.0), cfg)
    assert comp.dropped_samples > 0
    assert comp.volume.points_mm()[:, 0].max() <= 5.0 + 0.2


def test_closing_fills_a_pinhole_and_surface_mask_is_the_shell():
    vol = np.zeros((9, 9, 9), dtype=bool)
    vol[2:7, 2:7, 2:7] = True
    vol[4, 4, 2] = False  # a pinhole in the face
    assert closing(vol, 1)[4, 4, 2]
    solid = np.zeros((9, 9, 9), dtype=bool)
    solid[2:7, 2:7, 2:7] = True
    shell = surface_mask(solid)
    assert shell.sum() == 5 ** 3 - 3 ** 3 and not shell[4, 4, 4]


def test_closing_in_slabs_equals_closing_at_once():
    rng = np.random.default_rng(5)
    vol = rng.random((150, 30, 40)) > 0.8
    vol[:, :3] = False  # margins on some sides, none on others
    data = np.where(vol, 255, 0).astype(np.uint8)
    close_in_slabs(data, 2, slab=16)
    assert np.array_equal(data > 0, closing(vol, 2))


def test_pose_buffer_nearest_within_tolerance():
    buf = PoseBuffer(size=3)
    for k in range(5):
        buf.add(k * 100, ImagePose(np.array([float(k), 0, 0]), np.eye(3)))
    assert len(buf) == 3
    assert buf.nearest(260, tolerance_ns=50).position[0] == 3.0
    assert buf.nearest(340, tolerance_ns=50).position[0] == 3.0
    assert buf.nearest(100, tolerance_ns=50) is None  # fell out of the buffer
    assert buf.nearest(600, tolerance_ns=50) is None
    buf.add(50, ImagePose(np.zeros(3), np.eye(3)))  # out of order: ignored
    assert buf.newest_ns == 400


def test_bad_mask_is_rejected():
    with pytest.raises(ValueError):
        Compounder().add_slice(np.zeros((4, 4, 3), np.uint8), ImagePose(np.zeros(3), np.eye(3)))
