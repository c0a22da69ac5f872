"""The self-motion of a 7-joint arm with a spherical shoulder and wrist: the points that
describe it (:func:`swivel_points`), the swivel angle (:func:`swivel_angle`) and the joint
paths of a self-motion (:func:`self_motion`).

The one home of the arm's swivel geometry: the shoulder centre ``S`` where axes 1-3 meet,
the wrist centre ``W`` where axes 5-7 meet and the elbow point ``E``, the point of axis 4
nearest ``S``, all taken from the constants the swivel solver itself found
(:class:`dhkin.ik.structure.Swivel`), so that the angle measured here is the angle the
solver takes. :func:`dhkin.redundancy.swivel_circle` builds the elbow's circle from the same
points.

Conventions: ``q`` (..., 7) in radians; points in metres, in the world frame of
:meth:`dhkin.Robot.fk`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..kinematics import joint_axes
from ..robot import Robot
from ..spatial import wrap_to_pi
from ..tolerances import IK_BRANCH
from .api import closed_form_ik, solve, solve_batch
from .swivel import swivel_angles

__all__ = ["SwivelPoints", "swivel_points", "swivel_angle", "self_motion"]


@dataclass(frozen=True)
class SwivelPoints:
    """The points of a 7-joint arm's swivel geometry at some configurations (see
    :func:`swivel_points`), metres, world frame.

    ``shoulder`` (3,) S, where axes 1-3 meet (fixed: it lies on axis 1); ``elbow`` (..., 3)
    E, the point of axis 4 nearest S; ``wrist`` (..., 3) W, where axes 5-7 meet; ``axis``
    (3,) the unit direction of axis 1 and ``fallback`` (3,) the x axis of frame 0, from
    which the swivel angle is measured (:func:`dhkin.ik.swivel.swivel_reference`).
    """

    shoulder: np.ndarray
    elbow: np.ndarray
    wrist: np.ndarray
    axis: np.ndarray
    fallback: np.ndarray


def swivel_points(robot: Robot, q) -> SwivelPoints:
    """S, E and W of a 7-joint arm at ``q`` (..., 7) rad, from the swivel solver's constants.

    S is fixed in frame ``P`` (axis 1 is its z axis); E lies on axis 4 at the height of S
    along it, and W on axis 5 at its constant height (:class:`dhkin.ik.structure.Swivel`),
    with the axes at ``q`` from :func:`dhkin.kinematics.joint_axes`. Raises ValueError when
    the arm has no spherical shoulder and wrist.

    >>> from dhkin import load_robot
    >>> points = swivel_points(load_robot("wam7"), np.zeros(7))   # standing straight up
    >>> points.shoulder.round(12).tolist(), points.wrist.round(12).tolist()
    ([0.0, 0.0, 0.0], [0.0, 0.0, 0.85])
    """
    structure = closed_form_ik(robot, None, True).structure
    first = robot.chain.constant_transforms()[0]          # P: axis 1 is its z axis
    directions, points = joint_axes(robot, q)             # (..., 7, 3), world frame
    return SwivelPoints(
        shoulder=first[:3, :3] @ structure.shoulder + first[:3, 3],
        elbow=points[..., 3, :] + directions[..., 3, :] * structure.shoulder_in_4[2],
        wrist=points[..., 4, :] + directions[..., 4, :] * structure.wrist_on_5,
        axis=np.ascontiguousarray(first[:3, 2]), fallback=np.ascontiguousarray(first[:3, 0]))


def swivel_angle(robot: Robot, q) -> np.ndarray:
    """Swivel angle ``psi`` (rad) of a 7-joint arm at joint values ``q`` (..., 7), shape (...).

    With S, E and W of :func:`swivel_points`, ``psi`` is the angle, about the unit vector
    ``u`` from S to W, from the reference direction ``r`` (the component of axis 1
    perpendicular to ``u``; the x axis of frame 0 when SW is along axis 1:
    :func:`dhkin.ik.swivel.swivel_reference`) to the component of ``E - S`` perpendicular to
    ``u``: ``psi = atan2(u . (r x e), r . e)``. ``psi = 0`` puts the elbow in the plane of
    axis 1 and SW, on the side axis 1 points to.

    The arm's self-motion at a fixed flange pose is exactly a change of ``psi``:
    ``solve(robot, robot.fk(q), swivel=swivel_angle(robot, q))`` contains ``q``.

    >>> from dhkin import load_robot
    >>> wam = load_robot("wam7")
    >>> q = np.array([0.3, 0.5, -0.4, 1.6, 0.2, 0.6, -0.1])
    >>> psi = float(swivel_angle(wam, q))
    >>> result = solve(wam, wam.fk(q), swivel=psi)
    >>> bool(np.any(np.all(np.abs(result.solutions - q) < 1e-9, axis=1)))
    True
    """
    points = swivel_points(robot, q)
    lead = points.elbow.shape[:-1]
    elbows = np.ascontiguousarray(points.elbow.reshape(-1, 3))
    wrists = np.ascontiguousarray(points.wrist.reshape(-1, 3))
    psi = np.empty(elbows.shape[0])
    swivel_angles(points.shoulder, elbows, wrists, points.axis, points.fallback, psi)
    return psi.reshape(lead)


def self_motion(robot: Robot, q, swivels) -> np.ndarray:
    """Joint paths of the self-motion through ``q`` of a 7-joint arm: shape (m, 7), radians.

    The flange stays at ``robot.fk(q)`` while the swivel angle takes the values ``swivels``
    (m,) rad; the branch is the one containing ``q`` (a solution within
    :data:`dhkin.tolerances.IK_BRANCH` of it). Rows are NaN where that branch has no
    solution (or at a singular swivel angle).
    """
    q = robot.check_q(q).astype(float)
    pose = robot.fk(q)
    own = solve(robot, pose, swivel=float(swivel_angle(robot, q)))
    diff = np.abs(wrap_to_pi(own.solutions - q)).max(axis=1)
    if not len(own) or diff.min() > IK_BRANCH:
        raise ValueError("q is not on a regular branch of its own self-motion (singular?)")
    branch = own.branches[int(np.argmin(diff))]
    swivels = np.asarray(swivels, dtype=float).reshape(-1)
    batch = solve_batch(robot, np.broadcast_to(pose, (swivels.shape[0], 4, 4)), swivel=swivels)
    return batch.by_branch()[:, branch]
