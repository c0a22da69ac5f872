"""How far from singular? Batch measures of the geometric Jacobian.

Every function takes the Jacobians ``J`` of shape ``(..., 6, n)`` (as returned by
:meth:`dhkin.robot.Robot.jacobian`), or a robot and joint values ``q`` of shape
``(..., n)`` in radians, and returns one number per configuration, shape ``(...)``.

Units: J mixes metres (rows 0-2) and plain numbers (rows 3-5), so the singular values and
Yoshikawa's manipulability depend on the unit of length; they are reported for metres.
They measure distance to a singularity within one arm, not across arms of other sizes.
"""

from __future__ import annotations

import numpy as np

from .jacobian import jacobian, jacobian_hessian, reference_position
from .kinematics import forward_kinematics
from .model.dh import DHTable
from .spatial import shift_reference_point, sign_normalised
from .tolerances import PSEUDOINVERSE_CUTOFF, RELATIVE_RANK

__all__ = ["checked_q", "numerical_rank", "singular_values", "smallest_singular_value",
           "condition_number", "manipulability", "manipulability_gradient", "velocity_ellipsoid",
           "lost_motion"]


def checked_q(robot: DHTable, q, argument: str = "q") -> np.ndarray:
    """Joint values ``q`` of ``robot`` as a float array of shape ``(..., n)`` (radians,
    metres for prismatic joints) whose entries are all finite.

    Raises one ValueError that names ``argument``: for text or objects that are not numbers,
    a wrong shape (with the shape), or NaN/inf (with the row, for two or more dimensions,
    and the joint).

    >>> from dhkin import load_robot
    >>> checked_q(load_robot("planar2r"), [[0, 1], [0, float("nan")]], "path")
    Traceback (most recent call last):
    ...
    ValueError: path row 1, joint 2 (theta2) is nan: joint values must be finite (not NaN or inf)
    """
    try:
        values = np.asarray(q, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{argument} must be an array of numbers (joint values), got "
                         f"{type(q).__name__}") from None
    try:
        values = robot.check_q(values)
    except ValueError as error:
        raise ValueError(f"{argument}: {error}") from None
    bad = np.argwhere(~np.isfinite(values))
    if len(bad):
        index = tuple(int(i) for i in bad[0])
        row = "" if values.ndim == 1 else \
            f" row {index[0] if values.ndim == 2 else index[:-1]},"
        joint = index[-1]
        raise ValueError(f"{argument}{row} joint {joint + 1} ({robot.joint_names[joint]}) is "
                         f"{values[index]}: joint values must be finite (not NaN or inf)")
    return values


def numerical_rank(sigma) -> int:
    """The numerical rank of a matrix from its singular values ``sigma`` (largest first):
    how many exceed :data:`dhkin.tolerances.RELATIVE_RANK` times the largest.

    >>> numerical_rank(np.array([2.0, 1.0, 1e-12]))
    2
    """
    return int(np.sum(sigma > RELATIVE_RANK * sigma[0]))


def _jacobians(robot_or_jacobian, q=None, point="flange") -> np.ndarray:
    if isinstance(robot_or_jacobian, DHTable):
        if q is None:
            raise ValueError("give joint values q (radians) with a robot")
        return jacobian(robot_or_jacobian, checked_q(robot_or_jacobian, q), point=point)
    try:
        jac = np.asarray(robot_or_jacobian, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("expected Jacobians: arrays of numbers of shape (..., 6, n)") from None
    if jac.ndim < 2 or jac.shape[-2] != 6:
        raise ValueError(f"expected Jacobians of shape (..., 6, n), got {jac.shape}")
    if not np.all(np.isfinite(jac)):
        raise ValueError(f"a Jacobian (shape {jac.shape}) contains NaN or inf")
    return jac


def singular_values(robot_or_jacobian, q=None, point="flange") -> np.ndarray:
    """Singular values of J, largest first, shape ``(..., min(6, n))``."""
    return np.linalg.svd(_jacobians(robot_or_jacobian, q, point), compute_uv=False)


def smallest_singular_value(robot_or_jacobian, q=None, point="flange") -> np.ndarray:
    """``sigma_min(J)``, shape ``(...)``: zero exactly at a singularity (for n >= 6).

    >>> from dhkin import load_robot
    >>> float(smallest_singular_value(load_robot("our"), [0.0] * 6)) < 1e-12  # theta3 = 0
    True
    """
    return singular_values(robot_or_jacobian, q, point)[..., -1]


def condition_number(robot_or_jacobian, q=None, point="flange") -> np.ndarray:
    """``sigma_max / sigma_min``, shape ``(...)``; ``inf`` at a singularity."""
    sigma = singular_values(robot_or_jacobian, q, point)
    with np.errstate(divide="ignore"):
        return np.where(sigma[..., -1] > 0, sigma[..., 0] / sigma[..., -1], np.inf)


def manipulability(robot_or_jacobian, q=None, point="flange") -> np.ndarray:
    """Yoshikawa's measure ``sqrt(det(J J^T))``, shape ``(...)`` (Yoshikawa 1985).

    Computed as the product of the singular values, which equals ``sqrt(det(J J^T))`` for
    ``n >= 6`` and is more accurate near zero; ``|det J|`` for a 6-joint arm.
    """
    sigma = singular_values(robot_or_jacobian, q, point)
    if sigma.shape[-1] < 6:
        return np.zeros(sigma.shape[:-1])  # J J^T (6x6) has rank n < 6: determinant zero
    return np.prod(sigma, axis=-1)


def velocity_ellipsoid(jacobian, part: str = "linear") -> tuple[np.ndarray, np.ndarray]:
    """The manipulability ellipsoid: the tool velocities reachable with ``|qdot| <= 1``.

    ``{J_part qdot : |qdot| <= 1}`` is an ellipsoid whose semi-axes are the left singular
    vectors of ``J_part`` scaled by its singular values (Yoshikawa 1985). ``part`` is
    ``"linear"`` (rows 0-2, m/s per rad/s) or ``"angular"`` (rows 3-5, rad/s per rad/s).

    Returns ``(radii, directions)``: radii shape ``(..., 3)`` largest first; directions
    shape ``(..., 3, 3)`` with the unit axis ``k`` in column ``k``. A radius of zero is a
    direction the tool cannot move in: the singular direction.
    """
    jac = _jacobians(jacobian)
    rows = {"linear": slice(0, 3), "angular": slice(3, 6)}[part]
    u, sigma, _ = np.linalg.svd(jac[..., rows, :])
    radii = np.zeros(sigma.shape[:-1] + (3,))
    radii[..., : sigma.shape[-1]] = sigma[..., :3]
    return radii, u


def lost_motion(robot: DHTable, q, point="flange") -> dict:
    """The SVD of J at ``q`` (shape (n,), radians) and the motion the tool cannot make.

    ``point`` is the reference point of the end effector's velocity: ``"flange"``,
    ``"wrist-center"``, or a frame index k meaning *the point of the end effector that is at
    the origin of frame k now* (unlike ``robot.jacobian(q, point=k)``, which is the Jacobian
    of link k itself). det J and the rank do not depend on this choice; the split of the
    lost motion into a linear and an angular part does.

    Returns a dict: ``"point"`` (3,) m, base frame; ``"jacobian"`` (6, n) for that point;
    ``"sigma"`` the singular values, largest first; ``"rank"`` (numerical, singular values
    above :data:`dhkin.tolerances.RELATIVE_RANK` times the largest); ``"lost"`` =
    ``[v; omega]``, the left singular vector of the smallest singular value (unit length;
    sign such that its largest entry is positive): the twist of the end effector the joints
    cannot produce; ``"null"``, the right singular vector (joint rates that move nothing to
    first order, when singular).

    >>> from dhkin import load_robot
    >>> info = lost_motion(load_robot("our"), [0.0] * 6)      # theta3 = 0: stretched elbow
    >>> info["rank"], bool(info["sigma"][-1] < 1e-12)
    (5, True)
    """
    q = checked_q(robot, q)
    if q.ndim != 1:
        raise ValueError(f"lost_motion takes one configuration of shape ({robot.n},)")
    target = reference_position(robot, q, point)
    jac = shift_reference_point(jacobian(robot, q), target - forward_kinematics(robot, q)[:3, 3])
    u, sigma, vt = np.linalg.svd(jac)
    rank = numerical_rank(sigma)
    lost, null = sign_normalised(u[:, -1]), sign_normalised(vt[-1])
    return {"point": target, "jacobian": jac, "sigma": sigma, "rank": rank, "lost": lost,
            "null": null}


def manipulability_gradient(robot: DHTable, q, jac=None) -> np.ndarray:
    """``grad w`` of Yoshikawa's ``w = sqrt(det(J J^T))`` at ``q`` (n,): shape (n,).

    ``dw/dq_k = w trace(J^+ dJ/dq_k)`` (exact, from :func:`jacobian_hessian`); needs J of full
    row rank (w > 0). Move along ``+grad w`` to get away from singularities. ``jac`` may
    pass J at ``q`` when it is already known.
    """
    q = checked_q(robot, q)
    jac = jacobian(robot, q) if jac is None else np.asarray(jac, dtype=float)
    w = float(manipulability(jac))
    hess = jacobian_hessian(robot, q, jac)
    return w * np.einsum("ij,kji->k", np.linalg.pinv(jac, rcond=PSEUDOINVERSE_CUTOFF), hess)
