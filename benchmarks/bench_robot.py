"""Robot simulation speed: real-time factor of a 100 mm sweep in sim-time mode (goal >= 5x).

For each of ``--runs`` runs: a fresh ``RobotSim`` (1 kHz control and physics) sweeps 100 mm of the
phantom at 10 mm/s (approach, settle, sweep: ~12 s of simulated time) as fast as it can. Prints the
median (and worst) real-time factor, the median and p99 wall time per 1 ms control step, and, as the
in-run baseline, PyBullet stepping the same world with constant torques (physics alone), so the
controller's share is visible on a loaded machine. Wall and CPU time are both reported: on a shared
machine the wall clock includes waiting for a core.

Run: .venv/bin/python benchmarks/bench_robot.py [--runs 3] [--volunteer ID]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np


def sweep_run(volunteer: int) -> tuple[float, float, list[float]]:
    """(real-time factor by wall clock, by CPU time, per-step wall times in s) of one 100 mm sweep."""
    from dopus_common.config import from_dict
    from dopus_control.robot_config import RobotConfig
    from dopus_control.robot_sim import RobotSim, SweepStateId

    sim = RobotSim(from_dict(RobotConfig, volunteer=volunteer))
    try:
        reply = sim.start_sweep()
        assert reply.accepted, reply.message
        steps: list[float] = []
        wall0, cpu0 = time.perf_counter(), time.process_time()
        while sim.status().state != SweepStateId.DONE and sim.t < 60.0:
            for _ in range(100):
                t0 = time.perf_counter()
                sim.step()
                steps.append(time.perf_counter() - t0)
        wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
        return sim.t / wall, sim.t / cpu, steps
    finally:
        sim.close()


def physics_only(n: int = 5000) -> float:
    """Median wall time (s) of one PyBullet step of the same world with constant torques."""
    from dopus_control.robot_sim import RobotSim

    sim = RobotSim()
    try:
        tau = sim.kin.nle.copy()
        times = []
        for _ in range(n):
            t0 = time.perf_counter()
            sim.world.read()
            sim.world.step(tau)
            times.append(time.perf_counter() - t0)
        return statistics.median(times)
    finally:
        sim.close()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--volunteer", type=int, default=-1, help="dopus_sim volunteer (-1: phantom)")
    args = parser.parse_args()
    rtf, rtf_cpu, steps = [], [], []
    base = []
    for _ in range(args.runs):  # interleaved, so machine load hits both alike
        r, rc, s = sweep_run(args.volunteer)
        rtf.append(r)
        rtf_cpu.append(rc)
        steps += s
        base.append(physics_only())
    step_us = np.array(steps) * 1e6
    base_us = statistics.median(base) * 1e6
    med_us = float(np.median(step_us))
    print(f"100 mm sweep, {args.runs} runs, 1 kHz: real-time factor median {statistics.median(rtf):.2f}x "
          f"(worst {min(rtf):.2f}x; by CPU time {statistics.median(rtf_cpu):.2f}x) - goal >= 5x")
    print(f"control step: median {med_us:.0f} us, p99 {np.percentile(step_us, 99):.0f} us")
    print(f"baseline, PyBullet step alone (same world, constant torques): median {base_us:.0f} us; "
          f"full step / physics = {med_us / base_us:.1f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
