"""The joint shield keeps positions and speeds inside the datasheet limits whatever it is told."""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest

from dopus_control import robot_description as rd
from dopus_control.impedance import JointShield, OperationalSpace

LO, HI = rd.joint_limits_rad()
SPEED = rd.joint_speed_limits()


def _run(sim, steps: int, torque_fn) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Step the bare world with shielded torques; return (min q, max q, max |v|). Collisions with the
    table and arm are switched off: flailing into them would be a (correct) impulse, not a limit test."""
    for link in range(-1, pb.getNumJoints(sim.world.robot, physicsClientId=sim.world.cid)):
        pb.setCollisionFilterGroupMask(sim.world.robot, link, 0, 0, physicsClientId=sim.world.cid)
    shield = JointShield(LO, HI, SPEED, rd.joint_torque_limits(), margin=np.radians(3.0))
    q_min, q_max, v_max = sim.q.copy(), sim.q.copy(), np.zeros(7)
    for _ in range(steps):
        q, v = sim.world.read()
        kin = sim.model.update(q, v)
        ops = OperationalSpace(kin)
        sim.world.step(shield.filter(q, v, torque_fn(q, v, kin, ops), kin, ops.m_inv))
        q_min, q_max, v_max = np.minimum(q_min, q), np.maximum(q_max, q), np.maximum(v_max, np.abs(v))
    return q_min, q_max, v_max


def _inside(q_min: np.ndarray, q_max: np.ndarray, v_max: np.ndarray) -> None:
    margin = np.radians(1.0)  # PyBullet's own joint stops (at the hard limits) are never touched
    assert (q_max < HI - margin).all() and (q_min > LO + margin).all()
    assert (v_max <= SPEED * 1.001).all()


@pytest.mark.parametrize("joint", range(7))
def test_full_torque_on_one_joint_stops_before_its_limit(make_sim, joint: int) -> None:
    sim = make_sim()
    hold_q = sim.q.copy()
    up = HI[joint] - hold_q[joint] < hold_q[joint] - LO[joint]  # drive towards the nearer limit

    def torque(q, v, kin, ops):
        m = np.diag(kin.mass)
        tau = kin.nle + m * (900.0 * (hold_q - q) - 60.0 * v)  # the others held in place (30 rad/s PD)
        tau[joint] = rd.JOINT_TORQUE_NM[joint] * (1 if up else -1)  # this one driven at its rated torque
        return tau

    q_min, q_max, v_max = _run(sim, 2500, torque)
    _inside(q_min, q_max, v_max)
    reached = q_max[joint] > HI[joint] - np.radians(4.0) if up else q_min[joint] < LO[joint] + np.radians(4.0)
    assert reached  # it did run into its (soft) limit
    assert v_max[joint] > 0.5 * SPEED[joint]


def test_a_far_cartesian_target_saturates_but_stays_inside(make_sim) -> None:
    sim = make_sim()
    target = sim.kin.pos + np.array([0.5, 0.5, 0.4])
    gains = sim._gains[1]

    def torque(q, v, kin, ops):
        from dopus_control.impedance import Target

        w = sim.ctrl.wrench(kin, Target.hold(target, kin.rot.T), gains, ops)
        return sim.ctrl.torque(kin, q, v, w, ops)

    q_min, q_max, v_max = _run(sim, 2500, torque)
    _inside(q_min, q_max, v_max)
    assert v_max.max() > 0.5  # it did move fast (rad/s)
