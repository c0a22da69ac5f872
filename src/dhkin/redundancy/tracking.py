"""Resolved-rate motion: single steps, and task-space trajectories followed by closed-loop
inverse kinematics.

:func:`resolved_rate_step` turns one task twist into a joint step; :func:`null_space_step`
takes a finite step of self-motion; :func:`track` follows a trajectory of poses with any
resolution method and returns what the book plots (joint paths, joint speeds, tracking error,
the smallest singular value); :func:`damping_sweep` runs one path with several constant
dampings. Closed-loop inverse kinematics as in Siciliano et al. 2009, section 3.7.

Shapes: ``q`` (n,), poses (m, 4, 4); angles in radians, lengths in metres, times in seconds.
The pose error :func:`dhkin.spatial.pose_error` is ``[p_d - p; theta u]`` with ``theta u``
the rotation vector of ``R_d R^T`` (base frame), so that ``x_dot = K e`` turns the current
pose toward the desired one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..inverses import joint_rates, null_space_projector, pinv, task_sigma_min
from ..jacobian import compiled_jacobian
from ..kinematics import compiled_fk
from ..measures import manipulability
from ..robot import Robot
from ..spatial import pose_error
from .objectives import secondary_rates

__all__ = ["resolved_rate_step", "null_space_step", "Tracking", "track", "DampingSweep",
           "damping_sweep"]


def resolved_rate_step(robot: Robot, q, twist, dt: float, method: str = "pinv",
                       secondary=None, k0: float = 1.0, **options) -> tuple[np.ndarray, np.ndarray]:
    """One resolved-rate step: ``(q + q_dot dt, q_dot)`` for a task twist (6,) over ``dt`` s.

    ``secondary``: ``"joint-limits"`` (``z = -k0 grad H``), ``"manipulability"``
    (``z = k0 grad w``), a function ``q -> z`` (scaled by ``k0``), or None
    (:func:`dhkin.redundancy.secondary_rates`). ``options`` go to
    :func:`dhkin.redundancy.joint_rates` (weights, damping, epsilon, lambda_max).
    """
    q = robot.check_q(q).astype(float)
    jac = robot.jacobian(q)
    rates = joint_rates(jac, twist, method, secondary_rates(robot, q, jac, secondary, k0),
                        **options)
    return q + rates * dt, rates


def null_space_step(robot: Robot, q, z, step: float, correct: bool = True,
                    iterations: int = 3) -> np.ndarray:
    """Move ``q`` by ``step`` (rad) along the null-space direction ``N z / |N z|``.

    A first-order step moves the tool by ``O(step^2)``; with ``correct`` (the default) a few
    Newton steps ``q += J^+ e`` then pull the tool back onto its pose (to rounding), so that
    the step is a finite piece of self-motion. Returns the new q (n,).
    """
    q = robot.check_q(q).astype(float)
    target = robot.fk(q)
    direction = null_space_projector(robot.jacobian(q)) @ np.asarray(z, dtype=float)
    norm = np.linalg.norm(direction)
    if norm == 0:
        return q.copy()
    moved = q + step * direction / norm
    if correct:
        for _ in range(iterations):
            moved = moved + pinv(robot.jacobian(moved)) @ pose_error(robot.fk(moved), target)
    return moved


@dataclass(frozen=True)
class Tracking:
    """A task-space trajectory followed by a resolution method (see :func:`track`).

    ``t`` (m,) s; ``q`` (m, n) rad: the joint path; ``qdot`` (m, n) rad/s: the joint speeds
    used from each sample to the next (the last row repeats); ``position_error`` (m,) m and
    ``orientation_error`` (m,) rad: ``|p_d - p|`` and the angle of ``R_d R^T`` at each sample;
    ``sigma_min`` (m,): the smallest singular value of the task
    (:func:`dhkin.redundancy.task_sigma_min`: zero for fewer than 6 joints);
    ``manipulability`` (m,) (:func:`dhkin.measures.manipulability`); ``method`` and
    ``secondary`` as given.
    """

    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    position_error: np.ndarray
    orientation_error: np.ndarray
    sigma_min: np.ndarray
    manipulability: np.ndarray
    method: str
    secondary: str | None


def _check_poses(poses, dt: float) -> np.ndarray:
    poses = np.asarray(poses, dtype=float)
    if poses.ndim != 3 or poses.shape[1:] != (4, 4):
        raise ValueError(f"poses must have shape (m, 4, 4), got {poses.shape}")
    if dt <= 0:
        raise ValueError("dt must be positive (s)")
    return poses


def track(robot: Robot, poses, q0, dt: float = 0.01, method: str = "pinv",
          secondary: str | Callable | None = None, k0: float = 1.0,
          gain: float | None = None, **options) -> Tracking:
    """Follow the poses ``poses`` (m, 4, 4), sampled every ``dt`` s, from joint values ``q0``.

    Closed-loop inverse kinematics (Siciliano et al. 2009, section 3.7): at sample k,

        q_dot_k = J^# (x_dot_d,k + K e_k) + (I - J^# J) z(q_k),    q_{k+1} = q_k + q_dot_k dt

    with ``x_dot_d,k`` the twist from pose k to pose k+1 over ``dt``, ``e_k`` the pose error
    (:func:`dhkin.spatial.pose_error`) at sample k, ``K = gain`` 1/s (default
    ``0.5 / dt``), ``J^#`` by ``method`` (:data:`dhkin.redundancy.METHODS`) and ``z`` the
    secondary objective (:data:`dhkin.redundancy.SECONDARY`, scaled by ``k0``; None for
    none). ``options`` go to :func:`dhkin.redundancy.joint_rates` (weights, damping,
    epsilon, lambda_max). One sample at a time, so the pose and the Jacobian are the compiled
    one-configuration ones (:func:`dhkin.kinematics.compiled_fk`,
    :func:`dhkin.jacobian.compiled_jacobian`).
    """
    poses = _check_poses(poses, dt)
    fk, jacobian_at = compiled_fk(robot), compiled_jacobian(robot)
    gain = 0.5 / dt if gain is None else float(gain)
    count = poses.shape[0]
    q = robot.check_q(q0).astype(float).copy()
    path = np.empty((count, robot.n))
    speeds = np.zeros((count, robot.n))
    pos_err, rot_err = np.empty(count), np.empty(count)
    sigma_min, manip = np.empty(count), np.empty(count)
    feedforward = np.zeros((count, 6))
    if count > 1:
        feedforward[:-1] = pose_error(poses[:-1], poses[1:]) / dt
    for k in range(count):
        path[k] = q
        jac = jacobian_at(q)
        sigma_min[k] = task_sigma_min(np.linalg.svd(jac, compute_uv=False), jac.shape[0])
        manip[k] = manipulability(jac)
        error = pose_error(fk(q), poses[k])
        pos_err[k] = np.linalg.norm(error[:3])
        rot_err[k] = np.linalg.norm(error[3:])
        if k == count - 1:
            speeds[k] = speeds[k - 1] if k else 0.0
            break
        rates = joint_rates(jac, feedforward[k] + gain * error, method,
                            secondary_rates(robot, q, jac, secondary, k0), **options)
        speeds[k] = rates
        q = q + rates * dt
    name = secondary if secondary is None or isinstance(secondary, str) else "custom"
    return Tracking(np.arange(count) * dt, path, speeds, pos_err, rot_err, sigma_min, manip,
                    method, name)


@dataclass(frozen=True)
class DampingSweep:
    """A path followed open loop with constant damping, once per damping (see
    :func:`damping_sweep`).

    ``dampings`` (k,) the damping values lambda (> 0; SI units of J); ``peak_speed`` (k,)
    rad/s: the largest joint-rate norm ``|q_dot|`` along the path; ``peak_joint_speed`` (k,)
    rad/s: the largest ``|q_dot_i|``; ``position_error`` (k,) m: the largest distance of the
    tool point from the path. ``undamped_peak_speed`` (rad/s) and ``undamped_position_error``
    (m): the same for the undamped pseudoinverse (lambda = 0).
    """

    dampings: np.ndarray
    peak_speed: np.ndarray
    peak_joint_speed: np.ndarray
    position_error: np.ndarray
    undamped_peak_speed: float
    undamped_position_error: float


def damping_sweep(robot: Robot, poses, q0, dampings, dt: float = 0.01) -> DampingSweep:
    """Follow ``poses`` from ``q0`` open loop (``gain=0``) by damped least squares, once for
    each constant damping in ``dampings`` and once undamped (lambda = 0).

    Open loop, so the joint rates are the damped inverse applied to the path's own twist and
    the bound ``|q_dot| <= |x_dot| / (2 lambda)`` of :func:`dhkin.redundancy.damped_pinv`
    applies to them; the tool error shows what the damping costs.
    """
    dampings = np.asarray(dampings, dtype=float).reshape(-1)
    if dampings.size == 0 or np.any(dampings <= 0):
        raise ValueError("dampings must be positive")
    peaks, joint_peaks, errors = [], [], []
    for lam in np.concatenate([[0.0], dampings]):
        run = track(robot, poses, q0, dt=dt, method="dls", damping=float(lam), gain=0.0)
        peaks.append(np.linalg.norm(run.qdot, axis=1).max())
        joint_peaks.append(np.abs(run.qdot).max())
        errors.append(run.position_error.max())
    return DampingSweep(dampings, np.array(peaks[1:]), np.array(joint_peaks[1:]),
                        np.array(errors[1:]), float(peaks[0]), float(errors[0]))
