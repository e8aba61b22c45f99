"""Compounding speed: synthetic sweeps over a straight vessel of known geometry (0.2 mm voxels).

Each case compounds the 320 x 320 masks of an r = 1.5 mm cylinder cut by image planes ``step`` mm
apart (yawed and tilted by 5 deg, so every cut is oblique) with the default ``CompoundingConfig``
(shape-based hole filling between slices, a closing as final pass). Optional cases put the vessel
diagonally through the lattice or add false-positive blobs to every mask. Per case it prints the
total compounding time (the median of ``--repeats`` runs), the final pass, the per-frame
``add_slice`` time (median and p99), the time of ``write_results`` (NRRD, mesh, surface distance) and
the volume Dice against the compounded clean masks. Baseline, measured in the same run: the same
sweep without hole filling (``interpolate = false``), i.e. the pixel-to-voxel scatter alone.

Run: .venv/bin/python benchmarks/bench_compounding.py [--cases 500x0.2 ...] [--repeats 3] [--size 320]
"""

from __future__ import annotations

import argparse
import shlex
import sys
import tempfile
from dataclasses import dataclass

import cv2
import numpy as np

from dopus_common.transforms import axis_angle_matrix
from dopus_mapping.compounding import Compounder, CompoundingConfig, ImagePose, image_mm_per_px, pixel_to_world
from dopus_mapping.results import write_results


@dataclass(frozen=True)
class Case:
    frames: int
    step_mm: float
    diagonal: bool = False
    blobs: int = 0          # false-positive blobs per mask (r = 6 px, anywhere in the image)

    def describe(self) -> str:
        extra = (", diagonal" if self.diagonal else "") + (f", {self.blobs} FP blobs/frame" if self.blobs else "")
        return f"{self.frames} frames x {self.step_mm} mm ({(self.frames - 1) * self.step_mm:.0f} mm{extra})"


CASES = {
    "100x1.0": Case(100, 1.0),
    "500x0.2": Case(500, 0.2),
    "500x0.2-fp3": Case(500, 0.2, blobs=3),
    "500x1.0-diag": Case(500, 1.0, diagonal=True),
}


@dataclass(frozen=True)
class Vessel:
    """A straight cylinder: axis through ``point`` (mm) along the unit ``direction``, ``radius`` mm."""

    point: np.ndarray
    direction: np.ndarray
    radius: float

    def inside(self, pts: np.ndarray) -> np.ndarray:
        rel = pts - self.point
        radial = rel - np.outer(rel @ self.direction, self.direction)
        return np.linalg.norm(radial, axis=1) <= self.radius


def make_vessel(diagonal: bool) -> Vessel:
    direction = np.array([1.0, 0.15, 0.05]) if diagonal else np.array([1.0, 0.0, 0.0])
    return Vessel(np.array([300.0, 0.0, 60.0]), direction / np.linalg.norm(direction), 1.5)


def sweep_poses(vessel: Vessel, frames: int, step_mm: float, depth_mm: float = 10.0, yaw_deg: float = 5.0,
                tilt_deg: float = 5.0) -> list[ImagePose]:
    """Image planes across the vessel, ``step_mm`` apart, the axis ``depth_mm`` below the probe face."""
    beam = np.array([0.0, 0.0, -1.0])
    lateral = np.cross(beam, vessel.direction)
    lateral /= np.linalg.norm(lateral)
    rot = np.column_stack([lateral, beam, np.cross(lateral, beam)])
    rot = axis_angle_matrix(rot[:, 1], np.radians(yaw_deg)) @ rot     # turn about the beam
    rot = axis_angle_matrix(rot[:, 0], np.radians(tilt_deg)) @ rot    # tilt out of plane
    centres = vessel.point + np.outer(np.arange(frames) * step_mm, vessel.direction)
    return [ImagePose(c - rot[:, 1] * depth_mm, rot) for c in centres]


def vessel_mask(vessel: Vessel, pose: ImagePose, size: int) -> np.ndarray:
    """The (size, size) uint8 mask (255 = vessel) of the plane's cut through the vessel."""
    v, u = np.mgrid[0:size, 0:size]
    shape = (size, size)
    pts = pixel_to_world(u.ravel(), v.ravel(), shape, pose, image_mm_per_px(shape))
    return np.where(vessel.inside(pts), 255, 0).astype(np.uint8).reshape(shape)


def with_blobs(mask: np.ndarray, rng: np.random.Generator, count: int) -> np.ndarray:
    out = mask.copy()
    for _ in range(count):
        centre = (int(rng.integers(0, mask.shape[1])), int(rng.integers(0, mask.shape[0])))
        cv2.circle(out, centre, 6, 255, -1)
    return out


def compound(masks: list[np.ndarray], poses: list[ImagePose], cfg: CompoundingConfig) -> tuple[Compounder, list[float]]:
    """A finalised Compounder of the sweep and the per-frame add_slice times (s)."""
    comp = Compounder(cfg)
    per_frame = []
    for mask, pose in zip(masks, poses, strict=True):
        before = comp.time_s
        comp.add_slice(mask, pose)
        per_frame.append(comp.time_s - before)
    comp.finalize()
    return comp, per_frame


def median_run(masks: list[np.ndarray], poses: list[ImagePose], cfg: CompoundingConfig,
               repeats: int) -> tuple[Compounder, list[float]]:
    """The run with the median total time out of ``repeats``."""
    runs = sorted((compound(masks, poses, cfg) for _ in range(repeats)), key=lambda r: r[0].time_s)
    return runs[len(runs) // 2]


def run_case(case: Case, size: int, repeats: int) -> None:
    vessel = make_vessel(case.diagonal)
    poses = sweep_poses(vessel, case.frames, case.step_mm)
    labels = [vessel_mask(vessel, p, size) for p in poses]
    rng = np.random.default_rng(0)
    masks = [with_blobs(m, rng, case.blobs) for m in labels] if case.blobs else labels
    comp, per_frame = median_run(masks, poses, CompoundingConfig(), repeats)
    base, _ = median_run(masks, poses, CompoundingConfig(interpolate=False), repeats)
    label, _ = compound(labels, poses, CompoundingConfig())
    with tempfile.TemporaryDirectory() as out:
        summary = write_results(out, comp, label)
    ms = np.array(per_frame) * 1e3
    print(f"{case.describe()}: compounding {comp.time_s:.3f} s (final pass {comp.final_time_s * 1e3:.0f} ms); "
          f"per frame median {np.median(ms):.2f} ms, p99 {np.percentile(ms, 99):.1f} ms; "
          f"write_results {summary['write_time_s']:.2f} s; volume Dice {summary['volume_dice']:.3f}")
    print(f"  baseline without hole filling: {base.time_s:.3f} s; with / without = "
          f"{comp.time_s / max(base.time_s, 1e-9):.1f}x")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases", nargs="+", choices=sorted(CASES), default=list(CASES))
    parser.add_argument("--repeats", type=int, default=3, help="runs per case; the median one is reported")
    parser.add_argument("--size", type=int, default=320, help="mask size (px, square)")
    args = parser.parse_args()
    for name in args.cases:
        run_case(CASES[name], args.size, max(1, args.repeats))
    print(f"command: {shlex.join(['python', *sys.argv])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
