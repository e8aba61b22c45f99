"""Compounding time of synthetic sweeps (320x320 masks, 0.2 mm voxels, r = 1.5 mm vessel)."""
import sys
import tempfile
import time

sys.path.insert(0, "ros2_ws/src/dopus_mapping")
import cv2
import numpy as np

from dopus_mapping.compounding import Compounder
from dopus_mapping.results import write_results
from tests.compounding.synthetic import Cylinder, cylinder_mask, sweep_poses


def case(n, step, diagonal, noise):
    d = np.array([1.0, 0.15, 0.05]) if diagonal else np.array([1.0, 0.0, 0.0]); d /= np.linalg.norm(d)
    cyl = Cylinder(np.array([300.0, 0.0, 60.0]), d, 1.5)
    poses = sweep_poses(cyl, n, step, yaw_deg=5, tilt_deg=5)
    rng = np.random.default_rng(0)
    masks = []
    for p in poses:
        m = cylinder_mask(cyl, p, (320, 320))
        for _ in range(noise):  # false-positive blobs anywhere in the image
            cv2.circle(m, (int(rng.integers(0, 320)), int(rng.integers(0, 320))), 6, 255, -1)
        masks.append(m)
    runs = []
    for _ in range(3):
        c = Compounder(); per = []
        for m, p in zip(masks, poses):
            t = time.perf_counter(); c.add_slice(m, p); per.append(time.perf_counter() - t)
        c.finalize()
        runs.append((c.time_s, c.final_time_s, np.median(per) * 1e3, np.percentile(per, 99) * 1e3, c))
    runs.sort(key=lambda r: r[0])
    tot, fin, med, p99, c = runs[1]
    label = Compounder()
    for p in poses: label.add_slice(cylinder_mask(cyl, p, (320, 320)), p)
    with tempfile.TemporaryDirectory() as out:
        t = time.perf_counter(); s = write_results(out, c, label); wt = time.perf_counter() - t
    print(f"{n} frames x {step} mm ({(n-1)*step:.0f} mm{', diagonal' if diagonal else ''}{f', {noise} FP blobs/frame' if noise else ''}): "
          f"compounding {tot:.3f} s (final pass {fin*1e3:.0f} ms; per frame median {med:.2f} ms, p99 {p99:.1f} ms); "
          f"write_results {wt:.2f} s; volume Dice {s['volume_dice']:.3f}")

case(100, 1.0, False, 0)
case(500, 0.2, False, 0)
case(500, 0.2, False, 3)
case(500, 1.0, True, 0)
