"""Redundancy resolution and numeric inverse kinematics, from the geometric Jacobian.

A task twist ``x_dot = [v; omega]`` (m/s, rad/s, base frame, the rows of
:meth:`dhkin.robot.Robot.jacobian`) is turned into joint rates ``q_dot`` (rad/s) by one of

* the pseudoinverse, ``q_dot = J^+ x_dot``: the least-norm solution (Whitney 1969);
* the weighted pseudoinverse, ``q_dot = W^-1 J^T (J W^-1 J^T)^-1 x_dot``: least
  ``q_dot^T W q_dot`` (Whitney 1969);
* damped least squares, ``q_dot = J^T (J J^T + lambda^2 I)^-1 x_dot``: least
  ``|J q_dot - x_dot|^2 + lambda^2 |q_dot|^2`` (Nakamura & Hanafusa 1986, Wampler 1986), with a
  damping that grows only near a singularity, from the smallest singular value
  (Maciejewski & Klein 1988: ``lambda^2 = (1 - (sigma_min/epsilon)^2) lambda_max^2`` below
  ``epsilon``, zero above). Then ``|q_dot| <= |x_dot| / (2 lambda)``: bounded through a
  singularity, at the price of a tracking error along the singular direction.

A redundant arm (n > 6) adds a secondary objective in the null space,
``q_dot = J^# x_dot + (I - J^# J) z`` (Liegeois 1977), which moves the joints without moving the
tool. Two objectives are provided: joint-limit avoidance, ``z = -k0 grad H`` with Liegeois'
``H(q) = 1/(2n) sum ((q_i - mid_i) / (max_i - min_i))^2``; and manipulability maximisation,
``z = +k0 grad w`` with Yoshikawa's ``w = sqrt(det(J J^T))`` (Yoshikawa 1985), whose gradient is
exact here (:func:`dhkin.measures.manipulability_gradient`, with ``dJ/dq_k`` from
:func:`dhkin.jacobian.jacobian_hessian`).

:func:`track` follows a task-space trajectory with any of these (closed-loop inverse kinematics,
Siciliano et al. 2009, section 3.7) and returns what the book plots: joint paths, joint
speeds, tracking error and the smallest singular value. :func:`numeric_ik` is the iterative
Newton-Raphson (or damped) solver that the closed-form :mod:`dhkin.ik` is compared against.

Shapes: ``q`` (n,), ``J`` (6, n), twists (6,), poses (4, 4); angles in radians, lengths in
metres. The pose error :func:`dhkin.spatial.pose_error` is ``[p_d - p; theta u]`` with
``theta u`` the rotation vector of ``R_d R^T`` (base frame), so that ``x_dot = K e`` turns
the current pose toward the desired one.

References: D. E. Whitney, "Resolved motion rate control of manipulators and human
prostheses", IEEE Trans. Man-Machine Systems 10(2), 1969; A. Liegeois, "Automatic supervisory
control of the configuration and behavior of multibody mechanisms", IEEE Trans. SMC 7(12),
1977; T. Yoshikawa, "Manipulability of robotic mechanisms", IJRR 4(2), 1985; Y. Nakamura and
H. Hanafusa, "Inverse kinematic solutions with singularity robustness for robot manipulator
control", ASME J. Dyn. Syst. Meas. Control 108, 1986; C. W. Wampler, "Manipulator inverse
kinematic solutions based on vector formulations and damped least-squares methods", IEEE
Trans. SMC 16(1), 1986; A. A. Maciejewski and C. A. Klein, "Numerical filtering for the
operation of robotic manipulators through kinematically singular configurations", J. Robotic
Systems 5(6), 1988; B. Siciliano, L. Sciavicco, L. Villani, G. Oriolo, *Robotics: Modelling,
Planning and Control*, Springer 2009, sections 3.5-3.7; J. Haviland and P. Corke,
"Manipulator differential kinematics, part II", IEEE RAM 2023 (the Jacobian derivative).
"""

from __future__ import annotations

import time
import weakref
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .ik import compiled_fk
from .ik.swivel import swivel_reference
from .jacobian import jacobian
from .kinematics import joint_axes
from .measures import manipulability_gradient
from .robot import Robot
from .spatial import nearest_point_to_lines, pose_error

__all__ = [
    "swivel_circle",
    "straight_line",
    "still_joint_direction",
    "pinv",
    "weighted_pinv",
    "damped_pinv",
    "adaptive_damping",
    "null_space_projector",
    "joint_rates",
    "resolved_rate_step",
    "joint_limit_cost",
    "joint_limit_gradient",
    "null_space_step",
    "NumericIKResult",
    "numeric_ik",
    "Tracking",
    "track",
    "DampingSweep",
    "damping_sweep",
    "METHODS",
    "SECONDARY",
]

#: Resolution methods accepted by :func:`joint_rates` and :func:`track`.
METHODS = ("pinv", "weighted", "dls", "adaptive-dls")
#: Named secondary objectives for the null space.
SECONDARY = ("joint-limits", "manipulability")


# ===== generalised inverses =================================================================


def pinv(jac, rcond: float = 1e-12) -> np.ndarray:
    """Moore-Penrose pseudoinverse ``J^+`` (n, 6) of ``J`` (6, n), by the SVD.

    Singular values below ``rcond * sigma_max`` are treated as zero.
    """
    return np.linalg.pinv(np.asarray(jac, dtype=float), rcond=rcond)


def weighted_pinv(jac, weights) -> np.ndarray:
    """Weighted pseudoinverse ``J^#_W = W^-1 J^T (J W^-1 J^T)^-1`` (n, 6).

    ``q_dot = J^#_W x_dot`` is the solution of ``J q_dot = x_dot`` with least
    ``q_dot^T W q_dot`` (Whitney 1969). ``weights``: the positive diagonal of W (n,), or W
    itself (n, n), symmetric positive definite. Needs J of full row rank.
    """
    jac = np.asarray(jac, dtype=float)
    weights = np.asarray(weights, dtype=float)
    # with W = L L^T and y = L^T q_dot: least |y| subject to (J L^-T) y = x_dot, so
    # J^#_W = L^-T (J L^-T)^+ (no squared condition number, unlike inverting J W^-1 J^T)
    if weights.ndim == 1:
        if np.any(weights <= 0):
            raise ValueError("weights must be positive")
        l_inv_t = np.diag(1.0 / np.sqrt(weights))
    else:
        l_inv_t = np.linalg.inv(np.linalg.cholesky(weights)).T
    return l_inv_t @ np.linalg.pinv(jac @ l_inv_t, rcond=1e-12)


def damped_pinv(jac, damping: float) -> np.ndarray:
    """Damped least-squares inverse ``J^T (J J^T + lambda^2 I)^-1`` (n, 6), ``lambda`` >= 0.

    Computed by the SVD as ``V diag(sigma / (sigma^2 + lambda^2)) U^T``; its norm is at most
    ``1 / (2 lambda)``.
    """
    u, sigma, vt = np.linalg.svd(np.asarray(jac, dtype=float), full_matrices=False)
    with np.errstate(divide="ignore", invalid="ignore"):
        gain = np.where(sigma > 0, sigma / (sigma ** 2 + damping ** 2), 0.0)
    return (vt.T * gain) @ u.T


def adaptive_damping(sigma_min, epsilon: float = 0.04, lambda_max: float = 0.04):
    """Damping ``lambda`` from the smallest singular value (Maciejewski & Klein 1988).

    ``lambda^2 = (1 - (sigma_min / epsilon)^2) lambda_max^2`` for ``sigma_min < epsilon``, else
    0: plain least squares away from singularities, up to ``lambda_max`` at one. ``epsilon``
    is the size of the singular region (in J's units, m for a position direction).
    """
    ratio = np.asarray(sigma_min, dtype=float) / epsilon
    return lambda_max * np.sqrt(np.clip(1.0 - ratio ** 2, 0.0, None))


def null_space_projector(jac, weights=None) -> np.ndarray:
    """``N = I - J^# J`` (n, n): ``J N = 0``, so ``q_dot = N z`` leaves the tool still.

    With ``weights``, ``J^#`` is the weighted pseudoinverse (the projector is then oblique,
    orthogonal in the W metric).
    """
    jac = np.asarray(jac, dtype=float)
    inverse = pinv(jac) if weights is None else weighted_pinv(jac, weights)
    return np.eye(jac.shape[1]) - inverse @ jac


def _generalised_inverse(jac, method, weights, damping, epsilon, lambda_max):
    if method == "pinv":
        return pinv(jac)
    if method == "weighted":
        if weights is None:
            raise ValueError("method 'weighted' needs weights (n,)")
        return weighted_pinv(jac, weights)
    if method == "dls":
        return damped_pinv(jac, damping)
    if method == "adaptive-dls":
        sigma = np.linalg.svd(jac, compute_uv=False)[-1] if jac.shape[1] >= 6 else 0.0
        return damped_pinv(jac, float(adaptive_damping(sigma, epsilon, lambda_max)))
    raise ValueError(f"unknown method {method!r}; use one of {', '.join(METHODS)}")


def joint_rates(jac, twist, method: str = "pinv", secondary=None, weights=None,
                damping: float = 0.04, epsilon: float = 0.04,
                lambda_max: float = 0.04) -> np.ndarray:
    """Joint rates ``q_dot`` (n,) for a task twist (6,) and Jacobian ``J`` (6, n).

    ``q_dot = J^# twist + (I - J^# J) secondary``, with ``J^#`` chosen by ``method``:
    ``"pinv"`` (``J^+``), ``"weighted"`` (``weights``), ``"dls"`` (constant ``damping``) or
    ``"adaptive-dls"`` (see :func:`adaptive_damping`). ``secondary`` (n,) is a joint-rate
    wish projected into the null space (None: none).
    """
    jac = np.asarray(jac, dtype=float)
    twist = np.asarray(twist, dtype=float)
    if method == "weighted":
        inverse = _generalised_inverse(jac, method, weights, damping, epsilon, lambda_max)
        rates = inverse @ twist
        if secondary is not None:
            z = np.asarray(secondary, dtype=float)
            rates = rates + z - inverse @ (jac @ z)
        return rates
    # J = U S V^T; every other J^# is V diag(f(sigma)) U^T, applied without forming it
    u, sigma, vt = np.linalg.svd(jac, full_matrices=False)
    if method == "pinv":
        keep = sigma > 1e-12 * sigma[0]
        gain = np.divide(1.0, sigma, out=np.zeros_like(sigma), where=keep)
    elif method in ("dls", "adaptive-dls"):
        if method == "adaptive-dls":
            smallest = sigma[-1] if jac.shape[1] >= jac.shape[0] else 0.0
            damping = float(adaptive_damping(smallest, epsilon, lambda_max))
        denominator = sigma ** 2 + damping ** 2
        gain = np.divide(sigma, denominator, out=np.zeros_like(sigma), where=denominator > 0)
    else:
        raise ValueError(f"unknown method {method!r}; use one of {', '.join(METHODS)}")
    rates = vt.T @ (gain * (u.T @ twist))
    if secondary is not None:
        z = np.asarray(secondary, dtype=float)
        rates = rates + z - vt.T @ (gain * sigma * (vt @ z))
    return rates


# ===== secondary objectives =================================================================


def joint_limit_cost(robot: Robot, q) -> np.ndarray:
    """Liegeois' ``H(q) = 1/(2n) sum ((q_i - mid_i) / (max_i - min_i))^2``, shape (...).

    Zero with every joint at mid-range, 1/8 with every joint at a limit.
    """
    q = robot.check_q(q)
    lower, upper = robot.limits[:, 0], robot.limits[:, 1]
    return np.sum(((q - 0.5 * (lower + upper)) / (upper - lower)) ** 2, axis=-1) / (2 * robot.n)


def joint_limit_gradient(robot: Robot, q) -> np.ndarray:
    """``grad H`` of :func:`joint_limit_cost`, shape (..., n); move along ``-grad H``."""
    q = robot.check_q(q)
    lower, upper = robot.limits[:, 0], robot.limits[:, 1]
    return (q - 0.5 * (lower + upper)) / (upper - lower) ** 2 / robot.n


def _secondary(robot, q, jac, secondary, k0):
    if secondary is None:
        return None
    if callable(secondary):
        return k0 * np.asarray(secondary(q), dtype=float)
    if secondary == "joint-limits":
        return -k0 * joint_limit_gradient(robot, q)
    if secondary == "manipulability":
        return k0 * manipulability_gradient(robot, q, jac)
    raise ValueError(f"unknown secondary objective {secondary!r}; use one of "
                     f"{', '.join(SECONDARY)}, a function q -> gradient, or None")


def resolved_rate_step(robot: Robot, q, twist, dt: float, method: str = "pinv",
                       secondary=None, k0: float = 1.0, **options) -> tuple[np.ndarray, np.ndarray]:
    """One resolved-rate step: ``(q + q_dot dt, q_dot)`` for a task twist (6,) over ``dt`` s.

    ``secondary``: ``"joint-limits"`` (``z = -k0 grad H``), ``"manipulability"``
    (``z = k0 grad w``), a function ``q -> z`` (scaled by ``k0``), or None. ``options`` go
    to :func:`joint_rates` (weights, damping, epsilon, lambda_max).
    """
    q = robot.check_q(q).astype(float)
    jac = robot.jacobian(q)
    rates = joint_rates(jac, twist, method, _secondary(robot, q, jac, secondary, k0),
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


# ===== iterative numeric inverse kinematics ====================================================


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


def _single_kinematics(robot: Robot):
    """Fast one-configuration ``fk(q)`` and ``jacobian(q)``: compiled when possible."""
    cached = _KINEMATICS.get(robot)
    if cached is None:
        if not robot.prismatic.any():
            fk = compiled_fk(robot)

            def jac(q):
                return jacobian(robot, q[None], method="compiled")[0]
        else:
            fk, jac = robot.fk, robot.jacobian
        cached = _KINEMATICS[robot] = (fk, jac)
    return cached


_KINEMATICS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def numeric_ik(robot: Robot, pose, q0=None, method: str = "pinv", tol: float = 1e-10,
               max_iterations: int = 100, max_step: float | None = None,
               damping_error: float = 0.01, **options) -> NumericIKResult:
    """Iterative inverse kinematics from ``q0``: one solution, if it converges.

    Newton-Raphson on the pose error, ``q += J^# e(q)`` (``method`` as in :func:`joint_rates`;
    ``"pinv"`` is Newton's method, ``"dls"``/``"adaptive-dls"`` damped least squares, Wampler
    1986), with the largest joint step clipped to ``max_step`` rad if given (on random
    targets from q = 0 the plain Newton step converged more often). With a damped method the
    damping is scaled by ``min(1, |e| / damping_error)`` (as in Levenberg-Marquardt), so it
    steadies the far iterations and vanishes near the solution, where the steps become
    Newton's and converge quadratically even at a near-singular solution. Converged when the
    position is within
    ``tol`` m and every rotation-matrix entry within ``tol`` of ``pose``.
    """
    started = time.perf_counter()
    pose = np.asarray(pose, dtype=float)
    q = np.zeros(robot.n) if q0 is None else robot.check_q(q0).astype(float).copy()
    fk, jacobian = _single_kinematics(robot)
    iterations = 0
    while True:
        current = fk(q)
        position_error = float(np.abs(current[:3, 3] - pose[:3, 3]).max())
        rotation_error = float(np.abs(current[:3, :3] - pose[:3, :3]).max())
        converged = position_error <= tol and rotation_error <= tol
        if converged or iterations >= max_iterations or not np.all(np.isfinite(q)):
            break
        jac = jacobian(q)
        error = pose_error(current, pose)
        step_options = options
        if method in ("dls", "adaptive-dls"):  # damping fades with the error: Newton at the end
            fade = min(1.0, float(np.linalg.norm(error)) / damping_error)
            step_options = dict(options)
            step_options["damping"] = fade * options.get("damping", 0.04)
            step_options["lambda_max"] = fade * options.get("lambda_max", 0.04)
        dq = joint_rates(jac, error, method, **step_options)
        if max_step is not None:
            size = np.abs(dq).max()
            if size > max_step:
                dq *= max_step / size
        q = q + dq
        iterations += 1
    return NumericIKResult(q, bool(converged), iterations, position_error, rotation_error,
                           time.perf_counter() - started)


# ===== trajectory tracking ====================================================================


@dataclass(frozen=True)
class Tracking:
    """A task-space trajectory followed by a resolution method (see :func:`track`).

    ``t`` (m,) s; ``q`` (m, n) rad: the joint path; ``qdot`` (m, n) rad/s: the joint speeds
    used from each sample to the next (the last row repeats); ``position_error`` (m,) m and
    ``orientation_error`` (m,) rad: ``|p_d - p|`` and the angle of ``R_d R^T`` at each sample;
    ``sigma_min`` (m,): the smallest singular value of J; ``manipulability`` (m,); ``method``
    and ``secondary`` as given.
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


def track(robot: Robot, poses, q0, dt: float = 0.01, method: str = "pinv",
          secondary: str | Callable | None = None, k0: float = 1.0,
          gain: float | None = None, **options) -> Tracking:
    """Follow the poses ``poses`` (m, 4, 4), sampled every ``dt`` s, from joint values ``q0``.

    Closed-loop inverse kinematics (Siciliano et al. 2009, section 3.7): at sample k,

        q_dot_k = J^# (x_dot_d,k + K e_k) + (I - J^# J) z(q_k),    q_{k+1} = q_k + q_dot_k dt

    with ``x_dot_d,k`` the twist from pose k to pose k+1 over ``dt``, ``e_k`` the pose error
    (:func:`dhkin.spatial.pose_error`) at sample k, ``K = gain`` 1/s (default
    ``0.5 / dt``), ``J^#`` by
    ``method`` (:data:`METHODS`) and ``z`` the secondary objective (:data:`SECONDARY`, scaled
    by ``k0``; None for none). ``options`` go to :func:`joint_rates` (weights, damping,
    epsilon, lambda_max).
    """
    poses = np.asarray(poses, dtype=float)
    if poses.ndim != 3 or poses.shape[1:] != (4, 4):
        raise ValueError(f"poses must have shape (m, 4, 4), got {poses.shape}")
    if dt <= 0:
        raise ValueError("dt must be positive (s)")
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
        jac = robot.jacobian(q)
        sigma = np.linalg.svd(jac, compute_uv=False)
        sigma_min[k] = sigma[-1] if sigma.shape[0] >= 6 else 0.0
        manip[k] = np.prod(sigma) if sigma.shape[0] >= 6 else 0.0
        error = pose_error(robot.fk(q), poses[k])
        pos_err[k] = np.linalg.norm(error[:3])
        rot_err[k] = np.linalg.norm(error[3:])
        if k == count - 1:
            speeds[k] = speeds[k - 1] if k else 0.0
            break
        rates = joint_rates(jac, feedforward[k] + gain * error, method,
                            _secondary(robot, q, jac, secondary, k0), **options)
        speeds[k] = rates
        q = q + rates * dt
    name = secondary if secondary is None or isinstance(secondary, str) else "custom"
    return Tracking(np.arange(count) * dt, path, speeds, pos_err, rot_err, sigma_min, manip,
                    method, name)


# ===== task paths past a singularity ======================================================


def straight_line(pose, direction, before: float, after: float, count: int) -> np.ndarray:
    """Poses (count, 4, 4) along a straight line through ``pose``, orientation held fixed.

    The tool point moves from ``-before`` to ``+after`` metres along the unit vector
    ``direction`` (base frame); sample ``k`` is at ``-before + k (before + after)/(count-1)``.
    """
    pose = np.asarray(pose, dtype=float)
    direction = np.asarray(direction, dtype=float)
    direction = direction / np.linalg.norm(direction)
    s = np.linspace(-before, after, count)
    poses = np.repeat(pose[None], count, axis=0)
    poses[:, :3, 3] = pose[:3, 3] + s[:, None] * direction
    return poses


def still_joint_direction(robot: Robot, q, joint: int, reference=(0.0, 0.0, 1.0)) -> np.ndarray:
    """A tool translation (unit, base frame) along which joint ``joint`` (1-based) is still.

    With the orientation held, the joint rates of a translation ``v`` are ``J^-1 [v; 0]``
    (6-joint arm); the direction returned is perpendicular to row ``joint`` of the linear
    block of ``J^-1`` and to ``reference``. A straight tool path through ``fk(q)`` in that
    direction passes the configurations where that joint is at an extremum, so a path through
    a point near a singularity in that joint (``theta5`` small, say) passes it at its
    closest.
    """
    jac = robot.jacobian(q)
    if jac.shape != (6, 6):
        raise ValueError("still_joint_direction needs a 6-joint arm")
    row = np.linalg.inv(jac)[joint - 1, :3]
    direction = np.cross(row, np.asarray(reference, dtype=float))
    norm = np.linalg.norm(direction)
    if norm < 1e-12:
        raise ValueError("reference is parallel to the joint's rate row; pick another one")
    return direction / norm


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
    the bound ``|q_dot| <= |x_dot| / (2 lambda)`` of :func:`damped_pinv` applies to them; the
    tool error shows what the damping costs.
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


# ===== the self-motion circle of a 7-joint arm ==============================================


@dataclass(frozen=True)
class SwivelCircle:
    """The circle on which the elbow of a 7-joint arm moves while the flange stays still.

    All in metres, base (world) frame: ``shoulder`` S, where axes 1-3 meet; ``wrist`` W,
    where axes 5-7 meet; ``elbow`` E, the point of axis 4 nearest S; ``axis`` the unit vector
    u from S to W; ``centre`` C, the foot of E on the line SW; ``radius`` |E - C|;
    ``reference`` r, the unit direction from which the swivel angle is measured (the part of
    axis 1 perpendicular to u, or the x axis of frame 0 when SW is along axis 1), so that the
    elbow at swivel angle psi is ``C + radius (cos psi r + sin psi u x r)``
    (see :func:`dhkin.ik.swivel_angle`).
    """

    shoulder: np.ndarray
    wrist: np.ndarray
    elbow: np.ndarray
    axis: np.ndarray
    centre: np.ndarray
    radius: float
    reference: np.ndarray

    def points(self, swivels) -> np.ndarray:
        """Elbow positions (m, 3) at the swivel angles ``swivels`` (m,) rad."""
        psi = np.asarray(swivels, dtype=float).reshape(-1, 1)
        side = np.cross(self.axis, self.reference)
        return self.centre + self.radius * (np.cos(psi) * self.reference + np.sin(psi) * side)


def swivel_circle(robot: Robot, q) -> SwivelCircle:
    """The self-motion circle of a 7-joint arm with a spherical shoulder and wrist at ``q``.

    ``q`` (7,) rad. The flange pose fixes S and W; the elbow angle (joint 4) fixes |SW|;
    what is left is a turn of the shoulder-elbow-wrist triangle about the line SW, which
    moves every point of links 3 and 4 on a circle about that line. Raises ValueError when
    axes 1-3 or 5-7 do not meet in a point, or when the elbow lies on SW (the circle
    shrinks to a point: the arm is stretched or folded).

    Example::

        >>> import numpy as np
        >>> from dhkin import load_robot, ik
        >>> wam = load_robot("wam7")
        >>> q = np.array([0.3, 0.5, -0.4, 1.6, 0.2, 0.6, -0.1])
        >>> circle = swivel_circle(wam, q)
        >>> path = ik.self_motion(wam, q, [0.0, 1.0])        # swivel angles 0 and 1 rad
        >>> elbows = [swivel_circle(wam, p).elbow for p in path]
        >>> bool(np.allclose(elbows, circle.points([0.0, 1.0]), atol=1e-9))
        True
    """
    q = robot.check_q(q).astype(float)
    if robot.n != 7 or q.shape != (7,):
        raise ValueError("swivel_circle needs one configuration (7,) of a 7-joint arm")
    directions, origins = joint_axes(robot, q)
    scale = max(1.0, float(np.abs(origins).max()))
    shoulder, miss_s = nearest_point_to_lines(origins[:3], directions[:3])
    wrist, miss_w = nearest_point_to_lines(origins[4:], directions[4:])
    if miss_s > 1e-9 * scale or miss_w > 1e-9 * scale:
        raise ValueError("axes 1-3 or 5-7 do not meet in a point: no spherical shoulder "
                         f"and wrist (they miss by {max(miss_s, miss_w):.3g} m)")
    z4, o4 = directions[3], origins[3]
    elbow = o4 + ((shoulder - o4) @ z4) * z4
    axis = (wrist - shoulder) / np.linalg.norm(wrist - shoulder)
    centre = shoulder + ((elbow - shoulder) @ axis) * axis
    radius = float(np.linalg.norm(elbow - centre))
    if radius < 1e-9 * scale:
        raise ValueError("the elbow lies on the shoulder-wrist line (arm stretched or "
                         "folded): the self-motion circle is a point")
    # measured from axis 1 (or the x axis of frame 0), as the swivel angle of the IK
    reference, _ = swivel_reference(tuple(axis), tuple(directions[0]),
                                    tuple(robot.chain.base[:3, 0]))
    return SwivelCircle(shoulder, wrist, elbow, axis, centre, radius, np.array(reference))
