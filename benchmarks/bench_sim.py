"""Simulator speed: full duplex screens (render + chrome) per second on one thread.

Prints the median and p99 per-frame time and screens/s for a sweep over volunteer 0's radial artery,
and, as the in-run baseline, the cost of the screen copy + pane composition alone (a lower bound).
Run: .venv/bin/python benchmarks/bench_sim.py [--frames N]
"""

from __future__ import annotations

import argparse
import os
import time

import cv2
import numpy as np


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--volunteer", type=int, default=0)
    args = parser.parse_args()
    cv2.setNumThreads(1)
    from dopus_sim.anatomy import make_volunteer
    from dopus_sim.render import renderer_for
    from dopus_sim.screen_render import compose_panes
    from dopus_sim.sweep import SweepPlan, sweep_states

    vol = make_volunteer(args.volunteer)
    renderer = renderer_for()
    plan = SweepPlan(branch="radial", start_mm=30.0, frames=args.frames, tilt_wander_deg=8.0, seed=1)
    states = sweep_states(vol, plan)
    renderer.render(vol, (states[0].position_m, states[0].rotation), 1.0, 0.0)   # warm-up (lattices, caches)
    times, cpu = [], []
    for st in states:
        t0, c0 = time.perf_counter(), time.process_time()
        renderer.render(vol, (st.position_m, st.rotation), st.force_n, st.time_s, st.motion)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    base = []
    grey = np.zeros((733, 497), np.uint8)
    code = np.zeros((733, 497), np.uint8)
    for _ in range(50):
        t0 = time.perf_counter()
        screen = renderer.chrome.copy()
        compose_panes(screen, grey, code, renderer.lut)
        base.append(time.perf_counter() - t0)
    ms = np.array(times) * 1e3
    med, p99 = float(np.median(ms)), float(np.percentile(ms, 99))
    base_ms = float(np.median(base)) * 1e3
    print(f"full screen render (1 thread, {len(ms)} frames, grid {renderer.cfg.grid_width}x"
          f"{renderer.cfg.grid_height}): median {med:.1f} ms, p99 {p99:.1f} ms -> {1e3 / med:.1f} screens/s")
    cpu_med = float(np.median(cpu)) * 1e3
    print(f"  CPU time per frame: median {cpu_med:.1f} ms -> {1e3 / cpu_med:.1f} screens/s of CPU "
          f"(wall and CPU differ when other processes share the cores; load {os.getloadavg()[0]:.1f})")
    print(f"baseline screen copy + composition only: median {base_ms:.2f} ms; render / baseline = "
          f"{med / base_ms:.1f}x")
    print(f"target >= 25 screens/s: {'PASS' if 1e3 / med >= 25 else 'FAIL'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
