"""Cartesian impedance control (paper Eq. 3) with a nullspace posture task, and the joint-limit shield.

Control law at the ``probe_tip`` frame, all vectors in the world frame:

    F   = F_d + K e + D de + Lambda(q) a_d
    tau = J^T F + C(q, v) v + g(q) + (I - J^T Jbar^T) (K_n (q_rest - q) - D_n v)

with ``e`` the pose error (position; rotation vector of R_d R^T), ``de = twist_d - twist``,
``F_d`` the desired force along the probe centreline (tip z), ``K`` diagonal in the tool frame
(z = centreline). ``M e''`` of Eq. 3 is realised with the robot's own Cartesian inertia
``Lambda = (J M^-1 J^T)^-1`` (no inertia shaping, which would need a force sensor in the loop): the
measured acceleration cancels and the desired acceleration ``a_d`` is fed forward. Damping comes
from the stiffness by double diagonalisation of (Lambda, K) in the tool frame, so every coupled
mode is critically damped (a per-axis ``2 sqrt(K_i Lambda_ii)`` over-damps the light coupled wrist
modes at a 1 ms step until they chatter).
``Jbar = M^-1 J^T Lambda`` is the dynamically consistent inverse, so the posture task does not
disturb the tip.

``JointShield`` filters the torque so the joints stay inside their limits at any command: it
converts the torque into the joint acceleration it would cause, clips each joint's acceleration (a
bound on speeding up; braking is free) so that its velocity stays inside a band (the speed limit,
shrinking to the braking curve near a position limit), converts back, and keeps within the rated
torques by scaling down the accelerations of the joints that were not clipped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from dopus_control.dynamics import Kinematics
from dopus_control.vec import block_rot


@dataclass
class Gains:
    """Diagonal stiffness in the tool frame (x, y lateral/elevational, z centreline) and the force term."""

    k_lin: np.ndarray  # (3,) N/m
    k_rot: np.ndarray  # (3,) N m/rad
    force_n: float = 0.0  # desired force along the tool z (into the tissue)

    def __post_init__(self) -> None:
        self.k6 = np.concatenate((self.k_lin, self.k_rot))

    def blend(self, other: Gains, a: float) -> Gains:
        return Gains(
            (1 - a) * self.k_lin + a * other.k_lin, (1 - a) * self.k_rot + a * other.k_rot,
            (1 - a) * self.force_n + a * other.force_n,
        )


@dataclass
class Target:
    """Desired tip pose, twist and acceleration (world); ``accel`` None means zero."""

    pos: np.ndarray
    rot: np.ndarray
    twist: np.ndarray
    accel: np.ndarray | None = None

    @staticmethod
    def hold(pos: np.ndarray, rot: np.ndarray) -> Target:
        return Target(np.array(pos, dtype=float), np.array(rot, dtype=float), np.zeros(6))


def pose_error(target: Target, kin: Kinematics) -> np.ndarray:
    """(6,) [position error, rotation vector taking the current to the desired orientation] (world)."""
    return np.concatenate((target.pos - kin.pos, pin.log3(target.rot @ kin.rot.T)))


class OperationalSpace:
    """Cartesian inertia (also in the tool frame, and its square root), the dynamically consistent
    nullspace projector, and per-gains damping matrices.

    These change with the configuration only, slowly next to the control period, so ``RobotSim``
    refreshes them at a lower rate than the control law.
    """

    def __init__(self, kin: Kinematics) -> None:
        m_inv = np.linalg.inv(kin.mass)
        lam_inv = kin.jac @ m_inv @ kin.jac.T
        self.lam = np.linalg.inv(lam_inv + 1e-6 * np.eye(6))
        jbar = m_inv @ kin.jac.T @ self.lam
        self.null_t = np.eye(7) - kin.jac.T @ jbar.T
        self.m_inv = m_inv
        r6 = block_rot(kin.rot)
        lam_tool = r6.T @ self.lam @ r6
        w, u = np.linalg.eigh(lam_tool)
        self._sqrt = (u * np.sqrt(w)) @ u.T  # Lambda_tool^(1/2)
        self._inv_sqrt = (u / np.sqrt(w)) @ u.T
        self._damping: dict[int, np.ndarray] = {}

    def damping(self, gains: Gains, zeta: float) -> np.ndarray:
        """Tool-frame damping that makes every mode of (Lambda, K) critically damped (times ``zeta``):
        D = 2 zeta L sqrt(L^-1 K L^-1) L with L = Lambda^(1/2) (double diagonalisation)."""
        d = self._damping.get(id(gains))
        if d is None:
            scaled = self._inv_sqrt @ np.diag(gains.k6) @ self._inv_sqrt
            w, u = np.linalg.eigh(scaled)
            d = 2.0 * zeta * self._sqrt @ ((u * np.sqrt(np.maximum(w, 0.0))) @ u.T) @ self._sqrt
            self._damping[id(gains)] = d
        return d


class CartesianImpedance:
    """Eq. 3 with a posture task; see the module docstring."""

    def __init__(self, damping_ratio: float = 1.0, k_null: float = 10.0, d_null: float = 3.0) -> None:
        self.zeta = damping_ratio
        self.k_null = k_null
        self.d_null = d_null
        self.q_rest: np.ndarray | None = None
        self._r6 = np.zeros((6, 6))

    def wrench(self, kin: Kinematics, target: Target, gains: Gains, ops: OperationalSpace) -> np.ndarray:
        """The commanded Cartesian wrench F (world) of Eq. 3."""
        r6 = block_rot(kin.rot, self._r6)
        d_tool = ops.damping(gains, self.zeta)
        f_tool = gains.k6 * (pose_error(target, kin) @ r6) + d_tool @ ((target.twist - kin.twist) @ r6)
        f_tool[2] += gains.force_n
        wrench = r6 @ f_tool
        return wrench if target.accel is None else wrench + ops.lam @ target.accel

    def torque(self, kin: Kinematics, q: np.ndarray, v: np.ndarray, wrench: np.ndarray,
               ops: OperationalSpace) -> np.ndarray:
        """Joint torque for a Cartesian wrench, with gravity/Coriolis compensation and the posture task."""
        tau = kin.jac.T @ wrench + kin.nle
        if self.q_rest is not None:
            tau += ops.null_t @ (self.k_null * (self.q_rest - q) - self.d_null * v)
        return tau


class JointShield:
    """Keeps joint positions and speeds inside their limits whatever torque comes in."""

    def __init__(
        self, lower: np.ndarray, upper: np.ndarray, speed: np.ndarray, torque: np.ndarray,
        margin: float = np.radians(3.0), speed_fraction: float = 0.9, brake_acc: float = 5.0,
        horizon: float = 0.01, max_acc: float = 10.0,
    ) -> None:
        self.lo = np.asarray(lower) + margin
        self.hi = np.asarray(upper) - margin
        self.v_max = speed_fraction * np.asarray(speed)
        self.tau_max = np.asarray(torque)
        self.brake_acc = brake_acc
        self.horizon = horizon
        self.max_acc = max_acc
        self.active = np.zeros(len(self.lo), dtype=bool)
        self._mid = 0.5 * (self.lo + self.hi)
        self._free_half = 0.5 * (self.hi - self.lo) - self.v_max**2 / (2 * brake_acc)

    def velocity_band(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Allowed (min, max) joint velocity at ``q``: the speed limit, or the braking curve near a limit,
        or a return speed once past the soft limit."""
        room_hi, room_lo = self.hi - q, q - self.lo
        v_hi = np.where(room_hi > 0, np.sqrt(2 * self.brake_acc * np.maximum(room_hi, 0)), room_hi / self.horizon)
        v_lo = np.where(room_lo > 0, -np.sqrt(2 * self.brake_acc * np.maximum(room_lo, 0)), -room_lo / self.horizon)
        return np.maximum(v_lo, -self.v_max), np.minimum(v_hi, self.v_max)

    def filter(self, q: np.ndarray, v: np.ndarray, tau: np.ndarray, kin: Kinematics,
               m_inv: np.ndarray) -> np.ndarray:
        acc = m_inv @ (tau - kin.nle)
        if not self._may_leave_band(q, v, acc):
            self.active[:] = False
            return np.minimum(np.maximum(tau, -self.tau_max), self.tau_max)
        v_lo, v_hi = self.velocity_band(q)
        # speeding up is bounded by max_acc; braking is not
        acc_lo = np.maximum((v_lo - v) / self.horizon, np.where(v <= 0.0, -self.max_acc, -np.inf))
        acc_hi = np.maximum(np.minimum((v_hi - v) / self.horizon, np.where(v >= 0.0, self.max_acc, np.inf)), acc_lo)
        clipped = np.minimum(np.maximum(acc, acc_lo), acc_hi)
        self.active = clipped != acc
        if not self.active.any():
            return np.minimum(np.maximum(tau, -self.tau_max), self.tau_max)
        return self._feasible(kin, np.where(self.active, clipped, 0.0), np.where(self.active, 0.0, clipped))

    def _feasible(self, kin: Kinematics, acc_fixed: np.ndarray, acc_free: np.ndarray) -> np.ndarray:
        """Torque for the clipped accelerations of the joints at their band, with the other joints'
        accelerations scaled down as far as needed to stay within the rated torques."""
        tau0 = kin.mass @ acc_fixed + kin.nle
        tau1 = kin.mass @ acc_free
        with np.errstate(divide="ignore", invalid="ignore"):
            room = np.where(tau1 > 0, (self.tau_max - tau0) / tau1, (-self.tau_max - tau0) / tau1)
        room = room[np.abs(tau1) > 1e-12]
        alpha = float(np.clip(room.min(), 0.0, 1.0)) if room.size else 1.0
        return np.minimum(np.maximum(tau0 + alpha * tau1, -self.tau_max), self.tau_max)

    def _may_leave_band(self, q: np.ndarray, v: np.ndarray, acc: np.ndarray) -> bool:
        """Cheap test: False when every joint is far enough from its limits to brake from full speed
        and stays below the speed limit over the horizon (the band is then the plain speed limit)."""
        far = (np.abs(q - self._mid) < self._free_half).all()
        calm = (np.abs(acc) < self.max_acc).all() and (np.abs(v + acc * self.horizon) < self.v_max).all()
        # (|acc| < max_acc also covers the speeding-up bound)
        return not (far and calm)
