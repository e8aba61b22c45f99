"""Synthetic sweeps over a straight cylinder (a vessel of known geometry) for the compounding tests."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dopus_common.transforms import axis_angle_matrix
from dopus_mapping.compounding import ImagePose, VoxelVolume, image_mm_per_px, pixel_to_world


@dataclass
class Cylinder:
    """Infinite cylinder: axis through ``point`` along unit ``direction``, radius in mm."""

    point: np.ndarray
    direction: np.ndarray
    radius: float

    def radial_distance(self, pts: np.ndarray) -> np.ndarray:
        rel = pts - self.point
        along = rel @ self.direction
        return np.linalg.norm(rel - along[:, None] * self.direction, axis=1)

    def along(self, pts: np.ndarray) -> np.ndarray:
        return (pts - self.point) @ self.direction


def sweep_poses(cyl: Cylinder, n: int, step_mm: float, depth_mm: float = 10.0, yaw_deg: float = 0.0,
                tilt_deg: float = 0.0) -> list[ImagePose]:
    """Image poses along the cylinder: plane across the axis, the vessel ``depth_mm`` below the probe face.

    ``tilt_deg`` turns the plane out of plane about its lateral axis (the vessel is then cut obliquely).
    """
    d = cyl.direction / np.linalg.norm(cyl.direction)
    down = np.array([0.0, 0.0, -1.0])
    lateral = np.cross(down, d)
    lateral /= np.linalg.norm(lateral)
    rot = np.column_stack([lateral, down, np.cross(lateral, down)])
    rot = axis_angle_matrix(d, np.radians(yaw_deg)) @ rot
    rot = axis_angle_matrix(rot[:, 0], np.radians(tilt_deg)) @ rot
    poses = []
    for k in range(n):
        centre = cyl.point + d * (k * step_mm)
        poses.append(ImagePose(centre - rot[:, 1] * depth_mm, rot))
    return poses


def cylinder_mask(cyl: Cylinder, pose: ImagePose, shape: tuple[int, int] = (320, 320)) -> np.ndarray:
    """The (H, W) uint8 mask (255 = vessel) of the cylinder's cut by the image plane at ``pose``."""
    h, w = shape
    v, u = np.mgrid[0:h, 0:w]
    pts = pixel_to_world(u.ravel(), v.ravel(), shape, pose, image_mm_per_px(shape))
    return np.where(cyl.radial_distance(pts) <= cyl.radius, 255, 0).astype(np.uint8).reshape(shape)


def analytic_volume(cyl: Cylinder, length_mm: float, voxel_mm: float) -> VoxelVolume:
    """The cylinder between along = 0 and along = length_mm voxelised on the lattice (voxel centres inside)."""
    ends = np.array([cyl.point, cyl.point + cyl.direction * length_mm])
    vol = VoxelVolume.from_box(voxel_mm, ends.min(axis=0) - cyl.radius - 1, ends.max(axis=0) + cyl.radius + 1)
    idx = np.argwhere(np.ones(vol.shape, dtype=bool))
    pts = (idx + vol.offset) * voxel_mm
    inside = (cyl.radial_distance(pts) <= cyl.radius) & (cyl.along(pts) >= 0) & (cyl.along(pts) <= length_mm)
    vol.data[tuple(idx[inside].T)] = 255
    return vol
