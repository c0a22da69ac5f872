"""Iterative (numeric) inverse kinematics: Newton-Raphson or damped least squares on the
pose error, the solver that the closed-form :mod:`dhkin.ik` is compared against.

One solution per start, if it converges: the pose error ``e = [p_d - p; theta u]``
(:func:`dhkin.spatial.pose_error`) is driven to zero by ``q += J^# e``, with ``J^#`` from
:func:`dhkin.redundancy.joint_rates`; convergence is judged by
:func:`dhkin.spatial.pose_deviation` (the closed form's own check) against
:data:`dhkin.tolerances.NUMERIC_IK`. One configuration at a time, so forward kinematics and
the Jacobian are the compiled single-configuration ones (:func:`dhkin.kinematics.compiled_fk`,
:func:`dhkin.jacobian.compiled_jacobian`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..jacobian import compiled_jacobian
from ..kinematics import compiled_fk
from ..robot import Robot
from ..spatial import pose_deviation, pose_error
from ..tolerances import NUMERIC_IK
from .inverses import joint_rates

__all__ = ["NumericIKResult", "numeric_ik"]


@dataclass(frozen=True)
class NumericIKResult:
    """Outcome of :func:`numeric_ik`: ``q`` (n,) rad, whether it ``converged``, the
    ``iterations`` used, the final ``position_error`` (m, largest coordinate) and
    ``rotation_error`` (largest rotation-matrix entry), and the wall ``seconds``."""

    q: np.ndarray
    converged: bool
    iterations: int
    position_error: float
    rotation_error: float
    seconds: float


def _damped_options(method: str, options: dict, error, damping_error: float) -> dict:
    """The options of one damped step: the damping faded by ``min(1, |e| / damping_error)``
    (as in Levenberg-Marquardt); other methods keep ``options``."""
    if method not in ("dls", "adaptive-dls"):
        return options
    fade = min(1.0, float(np.linalg.norm(error)) / damping_error)
    faded = dict(options)
    faded["damping"] = fade * options.get("damping", 0.04)
    faded["lambda_max"] = fade * options.get("lambda_max", 0.04)
    return faded


def numeric_ik(robot: Robot, pose, q0=None, method: str = "pinv", tol: float = NUMERIC_IK,
               max_iterations: int = 100, max_step: float | None = None,
               damping_error: float = 0.01, **options) -> NumericIKResult:
    """Iterative inverse kinematics from ``q0``: one solution, if it converges.

    Newton-Raphson on the pose error, ``q += J^# e(q)`` (``method`` as in
    :func:`dhkin.redundancy.joint_rates`; ``"pinv"`` is Newton's method,
    ``"dls"``/``"adaptive-dls"`` damped least squares, Wampler 1986), with the largest joint
    step clipped to ``max_step`` rad if given (on random targets from q = 0 the plain Newton
    step converged more often). With a damped method the damping is scaled by
    ``min(1, |e| / damping_error)`` (as in Levenberg-Marquardt), so it steadies the far
    iterations and vanishes near the solution, where the steps become Newton's and converge
    quadratically even at a near-singular solution. Converged when the position is within
    ``tol`` m and every rotation-matrix entry within ``tol`` of ``pose``
    (:func:`dhkin.spatial.pose_deviation`).
    """
    started = time.perf_counter()
    pose = np.asarray(pose, dtype=float)
    q = np.zeros(robot.n) if q0 is None else robot.check_q(q0).astype(float).copy()
    fk, jacobian_at = compiled_fk(robot), compiled_jacobian(robot)
    iterations = 0
    while True:
        current = fk(q)
        position_error, rotation_error = (float(v) for v in pose_deviation(current, pose))
        converged = position_error <= tol and rotation_error <= tol
        if converged or iterations >= max_iterations or not np.all(np.isfinite(q)):
            break
        error = pose_error(current, pose)
        dq = joint_rates(jacobian_at(q), error, method,
                         **_damped_options(method, options, error, damping_error))
        if max_step is not None:
            size = np.abs(dq).max()
            if size > max_step:
                dq *= max_step / size
        q = q + dq
        iterations += 1
    return NumericIKResult(q, bool(converged), iterations, position_error, rotation_error,
                           time.perf_counter() - started)
