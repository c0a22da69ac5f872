"""Secondary objectives for the null space of a redundant arm.

A redundant arm (n > m) takes a joint-rate wish ``z`` (n,) in the null space,
``q_dot = J^# x_dot + (I - J^# J) z`` (Liegeois 1977), which moves the joints without
moving the tool. Two objectives are named (:data:`SECONDARY`):

* ``"joint-limits"``: ``z = -k0 grad H`` with Liegeois' joint-limit cost
  ``H(q) = 1/(2n) sum ((q_i - mid_i) / (max_i - min_i))^2`` (:func:`joint_limit_cost`,
  :func:`joint_limit_gradient`);
* ``"manipulability"``: ``z = +k0 grad w`` with Yoshikawa's ``w = sqrt(det(J J^T))``
  (Yoshikawa 1985), whose gradient is exact
  (:func:`dhkin.measures.manipulability_gradient`, with ``dJ/dq_k`` from
  :func:`dhkin.jacobian.jacobian_hessian`).

Any function ``q -> z`` works too (:func:`secondary_rates`). Angles in radians.
"""

from __future__ import annotations

import numpy as np

from ..measures import manipulability_gradient
from ..robot import Robot

__all__ = ["SECONDARY", "joint_limit_cost", "joint_limit_gradient", "secondary_rates"]

#: Named secondary objectives for the null space.
SECONDARY = ("joint-limits", "manipulability")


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


def secondary_rates(robot: Robot, q, jac, secondary, k0: float) -> np.ndarray | None:
    """The null-space wish ``z`` (n,) at ``q`` (n,), with ``jac`` the Jacobian there.

    ``secondary``: ``"joint-limits"`` (``z = -k0 grad H``), ``"manipulability"``
    (``z = k0 grad w``), a function ``q -> z`` (scaled by ``k0``), or None (returns None).
    """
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
