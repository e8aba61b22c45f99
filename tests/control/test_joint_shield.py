"""The joint shield keeps positions and speeds inside the datasheet limits whatever the torque."""

from __future__ import annotations

import numpy as np
from dopus_control import robot_description as rd
from dopus_control.impedance import JointShield, OperationalSpace


def test_huge_torques_never_leave_the_limits(make_sim) -> None:
    sim = make_sim()
    lo, hi = rd.joint_limits_rad()
    speed = rd.joint_speed_limits()
    shield = JointShield(lo, hi, speed, rd.joint_torque_limits(), margin=np.radians(3.0))
    push = np.array([1, -1, 1, 1, -1, 1, -1]) * rd.joint_torque_limits()  # drive every joint at full torque
    q_min, q_max, v_max = sim.q.copy(), sim.q.copy(), np.zeros(7)
    for i in range(3000):
        q, v = sim.world.read()
        kin = sim.model.update(q, v)
        tau = shield.filter(q, v, push * (1 if i < 1500 else -1) + kin.nle, kin, OperationalSpace(kin).m_inv)
        sim.world.step(tau)
        q_min, q_max, v_max = np.minimum(q_min, q), np.maximum(q_max, q), np.maximum(v_max, np.abs(v))
    margin = np.radians(1.0)
    assert (q_max < hi - margin).all() and (q_min > lo + margin).all()  # PyBullet's own stops never touched
    assert (v_max <= speed * 1.001).all()
    assert ((q_max > hi - np.radians(6.0)) | (q_min < lo + np.radians(6.0))).all()  # it did go to the limits
