"""Redundancy resolution and numeric inverse kinematics, from the geometric Jacobian.

A task twist ``x_dot = [v; omega]`` (m/s, rad/s, base frame, the rows of
:meth:`dhkin.robot.Robot.jacobian`) is turned into joint rates ``q_dot`` (rad/s); a redundant
arm (n > 6) adds a secondary objective in the null space, which moves the joints without
moving the tool. One module per concept:

* :mod:`dhkin.inverses` (a module of its own, below :mod:`dhkin.ik`, which uses it too):
  the generalised inverses (pseudoinverse, weighted pseudoinverse, damped least squares
  with a constant or an adaptive damping) and the joint rates they give
  (:func:`joint_rates`);
* :mod:`~dhkin.redundancy.objectives`: the null-space objectives (joint-limit avoidance,
  manipulability);
* :mod:`~dhkin.redundancy.tracking`: resolved-rate steps and the closed-loop tracking of a
  task-space trajectory (:func:`track`, :func:`damping_sweep`);
* :mod:`dhkin.ik.numeric`: the iterative IK :func:`numeric_ik` that the closed-form
  :mod:`dhkin.ik` is compared against (its home is the IK, whose ``method="numeric"``
  restarts it from many configurations);
* :mod:`~dhkin.redundancy.swivel`: the self-motion circle of a 7-joint arm
  (:func:`swivel_circle`).

Every public name is importable from ``dhkin.redundancy`` itself (those of
:mod:`dhkin.inverses` and :func:`numeric_ik` too). The book's example
trajectories are built by :mod:`dhkin.book.trajectories`.

Shapes: ``q`` (n,), ``J`` (6, n), twists (6,), poses (4, 4); angles in radians, lengths in
metres.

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

from ..ik.numeric import NumericIKResult, numeric_ik
from ..inverses import (
    METHODS,
    adaptive_damping,
    damped_pinv,
    joint_rates,
    null_space_projector,
    pinv,
    task_sigma_min,
    weighted_pinv,
)
from .objectives import SECONDARY, joint_limit_cost, joint_limit_gradient, secondary_rates
from .swivel import SwivelCircle, swivel_circle
from .tracking import (
    DampingSweep,
    Tracking,
    damping_sweep,
    null_space_step,
    resolved_rate_step,
    track,
)

__all__ = [
    "swivel_circle",
    "SwivelCircle",
    "pinv",
    "weighted_pinv",
    "damped_pinv",
    "task_sigma_min",
    "adaptive_damping",
    "null_space_projector",
    "joint_rates",
    "resolved_rate_step",
    "joint_limit_cost",
    "joint_limit_gradient",
    "secondary_rates",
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
