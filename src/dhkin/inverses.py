"""Generalised inverses of the Jacobian, and the joint rates they give for a task twist.

A task twist ``x_dot`` (m/s, rad/s, base frame: the rows of the Jacobian ``J``, m x n) is
turned into joint rates ``q_dot`` (rad/s) by one of

* the pseudoinverse, ``q_dot = J^+ x_dot``: the least-norm solution (Whitney 1969);
* the weighted pseudoinverse, ``q_dot = W^-1 J^T (J W^-1 J^T)^-1 x_dot``: least
  ``q_dot^T W q_dot`` (Whitney 1969);
* damped least squares, ``q_dot = J^T (J J^T + lambda^2 I)^-1 x_dot``: least
  ``|J q_dot - x_dot|^2 + lambda^2 |q_dot|^2`` (Nakamura & Hanafusa 1986, Wampler 1986), with
  a constant damping or one that grows only near a singularity (Maciejewski & Klein 1988,
  :func:`adaptive_damping` of :func:`task_sigma_min`). Then ``|q_dot| <= |x_dot| / (2
  lambda)``: bounded through a singularity, at the price of a tracking error along the
  singular direction.

A redundant arm adds a wish ``z`` in the null space, ``q_dot = J^# x_dot + (I - J^# J) z``
(Liegeois 1977), which moves the joints without moving the tool (:func:`joint_rates`,
:func:`null_space_projector`).

Shapes: ``J`` (m, n), usually (6, n) from :meth:`dhkin.Robot.jacobian`; twists (m,); joint
rates (n,).
"""

from __future__ import annotations

import numpy as np

from .tolerances import PINV_RCOND

__all__ = ["METHODS", "pinv", "weighted_pinv", "damped_pinv", "task_sigma_min",
           "adaptive_damping", "null_space_projector", "joint_rates"]

#: Resolution methods accepted by :func:`joint_rates` (and :func:`dhkin.redundancy.track`).
METHODS = ("pinv", "weighted", "dls", "adaptive-dls")


def pinv(jac, rcond: float = PINV_RCOND) -> np.ndarray:
    """Moore-Penrose pseudoinverse ``J^+`` (n, m) of ``J`` (m, n), by the SVD.

    Singular values below ``rcond * sigma_max`` are treated as zero.
    """
    return np.linalg.pinv(np.asarray(jac, dtype=float), rcond=rcond)


def weighted_pinv(jac, weights) -> np.ndarray:
    """Weighted pseudoinverse ``J^#_W = W^-1 J^T (J W^-1 J^T)^-1`` (n, m).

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
    return l_inv_t @ np.linalg.pinv(jac @ l_inv_t, rcond=PINV_RCOND)


def damped_pinv(jac, damping: float) -> np.ndarray:
    """Damped least-squares inverse ``J^T (J J^T + lambda^2 I)^-1`` (n, m), ``lambda`` >= 0.

    Computed by the SVD as ``V diag(sigma / (sigma^2 + lambda^2)) U^T``; its norm is at most
    ``1 / (2 lambda)``.
    """
    u, sigma, vt = np.linalg.svd(np.asarray(jac, dtype=float), full_matrices=False)
    with np.errstate(divide="ignore", invalid="ignore"):
        gain = np.where(sigma > 0, sigma / (sigma ** 2 + damping ** 2), 0.0)
    return (vt.T * gain) @ u.T


def task_sigma_min(sigma, rows: int) -> float:
    """``sigma_m``: the smallest of the ``m = rows`` singular values of the task Jacobian.

    ``sigma`` are the singular values of J (m, n), largest first (``min(m, n)`` of them, as
    ``np.linalg.svd`` gives them). The rule decides how close the arm is to losing a task
    direction, which is what the adaptive damping answers to: a task of m rows has m
    singular values, and when the arm has fewer joints than rows (n < m) the last m - n are
    zero whatever the configuration, since J J^T (m x m) has rank at most n. So:

    * a 7-joint arm on the 6-row twist: ``sigma_6``;
    * a 6-joint arm on the 3-row position task: ``sigma_3`` (the arm is redundant for it);
    * a 2-joint planar arm: ``sigma_2`` on its 2-row planar position task, but 0 on the
      6-row twist (it can never move in all six directions: always damped there).

    Counting the rows of the task, not a fixed 6, is what makes the planar and the position
    tasks work; the same rule gives the ``sigma_min`` that :func:`dhkin.redundancy.track`
    reports (and Yoshikawa's measure, the product of the m values, is zero for n < m too).

    >>> task_sigma_min([2.0, 0.5], rows=2), task_sigma_min([2.0, 0.5], rows=6)
    (0.5, 0.0)
    """
    sigma = np.asarray(sigma, dtype=float)
    return float(sigma[-1]) if sigma.shape[-1] >= rows else 0.0


def adaptive_damping(sigma_min, epsilon: float = 0.04, lambda_max: float = 0.04):
    """Damping ``lambda`` from the smallest singular value (Maciejewski & Klein 1988).

    ``lambda^2 = (1 - (sigma_min / epsilon)^2) lambda_max^2`` for ``sigma_min < epsilon``, else
    0: plain least squares away from singularities, up to ``lambda_max`` at one. ``epsilon``
    is the size of the singular region (in J's units, m for a position direction);
    ``sigma_min`` is the task's (:func:`task_sigma_min`).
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


def joint_rates(jac, twist, method: str = "pinv", secondary=None, weights=None,
                damping: float = 0.04, epsilon: float = 0.04,
                lambda_max: float = 0.04) -> np.ndarray:
    """Joint rates ``q_dot`` (n,) for a task twist (m,) and Jacobian ``J`` (m, n).

    ``q_dot = J^# twist + (I - J^# J) secondary``, with ``J^#`` chosen by ``method``:
    ``"pinv"`` (``J^+``), ``"weighted"`` (``weights``: :func:`weighted_pinv`), ``"dls"``
    (constant ``damping``) or ``"adaptive-dls"`` (:func:`adaptive_damping` of
    :func:`task_sigma_min`, with ``epsilon`` and ``lambda_max``). ``secondary`` (n,) is a
    joint-rate wish projected into the null space (None: none).
    """
    jac = np.asarray(jac, dtype=float)
    twist = np.asarray(twist, dtype=float)
    if method == "weighted":
        if weights is None:
            raise ValueError("method 'weighted' needs weights (n,)")
        inverse = weighted_pinv(jac, weights)
        rates = inverse @ twist
        if secondary is not None:
            z = np.asarray(secondary, dtype=float)
            rates = rates + z - inverse @ (jac @ z)
        return rates
    # J = U S V^T; every other J^# is V diag(f(sigma)) U^T, applied without forming it
    u, sigma, vt = np.linalg.svd(jac, full_matrices=False)
    if method == "pinv":
        keep = sigma > PINV_RCOND * sigma[0]
        gain = np.divide(1.0, sigma, out=np.zeros_like(sigma), where=keep)
    elif method in ("dls", "adaptive-dls"):
        if method == "adaptive-dls":
            damping = float(adaptive_damping(task_sigma_min(sigma, jac.shape[0]), epsilon,
                                             lambda_max))
        denominator = sigma ** 2 + damping ** 2
        gain = np.divide(sigma, denominator, out=np.zeros_like(sigma), where=denominator > 0)
    else:
        raise ValueError(f"unknown method {method!r}; use one of {', '.join(METHODS)}")
    rates = vt.T @ (gain * (u.T @ twist))
    if secondary is not None:
        z = np.asarray(secondary, dtype=float)
        rates = rates + z - vt.T @ (gain * sigma * (vt @ z))
    return rates
