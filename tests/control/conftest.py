"""Fixtures of the robot tests: a simulated robot, optionally already in steady contact on the phantom."""

from __future__ import annotations

from collections.abc import Callable, Iterator

import pytest

from dopus_common.config import from_dict
from dopus_control.robot_config import RobotConfig
from dopus_control.robot_sim import RobotSim, SweepStateId


def in_contact(sim: RobotSim, t_max: float = 6.0) -> RobotSim:
    """Start the configured sweep and step until it moves (approach done, force settled)."""
    reply = sim.start_sweep()
    assert reply.accepted, reply.message
    assert sim.run_until(sim.t + t_max, lambda s: s.status().state == SweepStateId.MOVING)
    return sim


@pytest.fixture
def make_sim() -> Iterator[Callable[..., RobotSim]]:
    """``make_sim(contact=False, **config)`` builds a RobotSim (closed after the test); with ``contact``
    it has started the configured sweep and is moving in steady contact."""
    sims: list[RobotSim] = []

    def _make(contact: bool = False, **overrides) -> RobotSim:
        sim = RobotSim(from_dict(RobotConfig, overrides))
        sims.append(sim)
        return in_contact(sim) if contact else sim

    yield _make
    for sim in sims:
        sim.close()
