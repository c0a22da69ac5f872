r"""Naming a singularity from the geometry of the arm: wrist, elbow, shoulder or other.

Conventions: joints are 0-based in code and 1-based in the sentences; configurations ``q``
(n,) in radians; axes and points in the base frame, metres (:func:`dhkin.kinematics.joint_axes`).

Classes (``kind``), decided from the geometry at a point of each factor's zero set
---------------------------------------------------------------------------------------
At a configuration ``q*`` where the factor vanishes (other joints random, so that only that
factor vanishes), let ``n`` be the null vector of ``J(q*)`` (the joint motion that moves
nothing) and ``S`` the joints that take part in it (``|n_i|`` above
:data:`dhkin.tolerances.NULL_MOTION_PART`, ``n`` scaled to largest entry 1). In order:

1. ``wrist``: two of the axes of the last three joints, not parallel in general
   (:func:`generic_wrist_pairs`), are parallel at ``q*`` (collinear for a spherical wrist).
2. ``elbow``, by the geometry: the lost linear motion of the wrist point ``W`` is along the
   line from the shoulder point (where axes 1 and 2 come closest) to ``W`` (``|SW|`` at an
   extremum), or three consecutive parallel axes of the arm lie in one plane, as in a
   planar arm stretched out or folded back.
3. ``shoulder``: joint 1 takes part (``1 in S``): the wrist point has reached the first axis,
   or a plane through it, where turning joint 1 can be undone by the others.
4. ``elbow``: joints between the first and the wrist take part (``S`` meets ``2..n-3``)
   but joint 1 does not: the arm is stretched out or folded back (for a spherical wrist:
   the columns of joints 2 and 3 in ``J11`` are parallel).
5. ``other``: anything else, and constant factors.

For a redundant arm the rules run on a 6-joint sub-arm (``columns``: one joint locked).

The wrist point, the shoulder point and the shoulder reach are those of
:mod:`dhkin.singularities.geometry`, shared with the class measures of the distance to a
singularity. Lengths (m) are compared with
:func:`dhkin.tolerances.length_tolerance` of the arm's length scale; axes are parallel at
the singular configuration below :data:`dhkin.tolerances.PARALLEL_AT_SINGULARITY`.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from ..jacobian import reference_position
from ..kinematics import joint_axes
from ..robot import Robot
from ..spatial import shift_reference_point
from ..tolerances import (
    NULL_MOTION_PART,
    ON_ARM_LINE,
    PARALLEL,
    PARALLEL_AT_SINGULARITY,
    ZERO,
    length_tolerance,
)
from .geometry import reference_noun, shoulder_point, shoulder_point_of, wrist_point

__all__ = ["KINDS", "Classification", "parallel_pairs", "generic_wrist_pairs", "classify"]

#: The classes a factor of det J (or of the minors) is named by: a wrist, elbow or shoulder
#: singularity (by the geometry of the joint axes at its zeros), or other.
KINDS = ("wrist", "elbow", "shoulder", "other")


@dataclass(frozen=True)
class Classification:
    """The kind of a singular configuration, a sentence saying why, and the joints (1-based)
    that take part in the null motion."""

    kind: str
    description: str
    null_joints: tuple[int, ...]


def parallel_pairs(directions, joints) -> set[tuple[int, int]]:
    """Pairs ``(i, j)``, ``i < j`` from ``joints`` (0-based), whose axis directions
    (``directions`` (n, 3), unit) are parallel (``|z_i x z_j|`` below
    :data:`dhkin.tolerances.PARALLEL_AT_SINGULARITY`).

    >>> parallel_pairs(np.array([[0, 0, 1.0], [1.0, 0, 0], [0, 0, -1.0]]), [0, 1, 2])
    {(0, 2)}
    """
    pairs = set()
    for i, j in itertools.combinations(joints, 2):
        if np.linalg.norm(np.cross(directions[i], directions[j])) < PARALLEL_AT_SINGULARITY:
            pairs.add((i, j))
    return pairs


def generic_wrist_pairs(robot: Robot, q) -> set[tuple[int, int]]:
    """The parallel pairs among the last three axes at a generic (random) configuration
    ``q``: those are parallel by design, and do not make a wrist singularity."""
    return parallel_pairs(joint_axes(robot, q)[0], list(range(max(robot.n - 3, 0), robot.n)))


def classify(robot: Robot, q, generic_pairs, columns: list[int] | None = None,
             rows: tuple[int, ...] | None = None) -> Classification:
    """Kind and a sentence for the singular configuration ``q`` (see the module docstring).

    ``columns`` (0-based joints) selects a sub-arm of a redundant arm (the others locked,
    as many joints as task rows); by default all joints. ``rows`` are the task rows (0..5 of
    ``[v; omega]``, default all six). ``generic_pairs`` from :func:`generic_wrist_pairs`.

    >>> from dhkin import load_robot
    >>> our = load_robot("our")
    >>> generic = generic_wrist_pairs(our, np.full(6, 0.3))
    >>> classify(our, np.deg2rad([10, 20, 30, 40, 0, 60]), generic).kind   # theta5 = 0
    'wrist'
    """
    columns = list(range(robot.n)) if columns is None else list(columns)
    rows = list(range(6)) if rows is None else list(rows)
    count = len(columns)
    directions, points = joint_axes(robot, q)
    wrist_joints, arm_joints = _wrist_and_arm(robot, columns)
    new_pairs = parallel_pairs(directions, wrist_joints) - generic_pairs
    _, _, vt = np.linalg.svd(robot.jacobian(q)[np.ix_(rows, columns)])
    null = vt[-1] / np.max(np.abs(vt[-1]))
    taking_part = [columns[i] for i in range(count) if abs(null[i]) > NULL_MOTION_PART]
    null_joints = tuple(i + 1 for i in taking_part)
    first = columns[0]
    noun = reference_noun(robot, q, rows)
    if count == 1:  # a one-joint sub-arm (a 1x1 minor): its column vanishes
        return Classification("other", f"joint {first + 1} alone cannot move {noun} in the "
                              "task direction there (its column of the task rows vanishes)",
                              null_joints)
    if new_pairs:
        i, j = sorted(new_pairs)[0]
        collinear = np.linalg.norm(np.cross(directions[i], points[j] - points[i])) < (
            length_tolerance(PARALLEL_AT_SINGULARITY, robot.length_scale))
        if collinear:
            text = (f"the axes of joints {i + 1} and {j + 1} are collinear: turning one can be "
                    "undone by turning the other, so the wrist loses a rotation")
        else:
            family = [k + 1 for k in columns
                      if np.linalg.norm(np.cross(directions[k], directions[i]))
                      < PARALLEL_AT_SINGULARITY]
            text = (f"the axes of joints {i + 1} and {j + 1} are parallel, so joints "
                    f"{', '.join(map(str, family))} all turn about parallel axes; parallel "
                    f"axes give only three independent motions (two translations and a "
                    f"rotation), so one of these {len(family)} joints is redundant and one "
                    "motion of the tool, mixing rotation and translation, is lost")
        return Classification("wrist", text, null_joints)
    stretched = _stretched(robot, q, directions, points, columns, rows)
    if stretched:
        return Classification("elbow", stretched, null_joints)
    if first in taking_part:
        where = _shoulder_place(robot, q, directions, points, first)
        text = (where + f": the motion that joint {first + 1} gives {noun} can be produced "
                f"by the other joints too, so one direction of motion of {noun} is lost")
        return Classification("shoulder", text, null_joints)
    if any(i in arm_joints for i in taking_part):
        arm = [str(i + 1) for i in taking_part if i in arm_joints]
        wrist = [str(i + 1) for i in taking_part if i in wrist_joints]
        joints = "joint" if len(wrist) == 1 else "joints"
        helpers = f" (with {joints} {', '.join(wrist)} of the wrist compensating)" if wrist else ""
        text = (f"the arm is stretched out or folded back: joint{'s' if len(arm) > 1 else ''} "
                f"{' and '.join(arm)}{helpers} can move without moving {noun}, and {noun} "
                "cannot move along the line of the arm")
        return Classification("elbow", text, null_joints)
    return Classification("other", "a rank loss that none of the wrist, shoulder or elbow "
                          "rules name", null_joints)


def _wrist_and_arm(robot: Robot, columns: list[int]) -> tuple[list[int], list[int]]:
    """The wrist joints (0-based) of the sub-arm ``columns`` and the joints between the
    first and the wrist. A sub-arm of more than three joints has its last three as the
    wrist; a smaller one (a task of at most three rows) only those of the arm's last three
    joints (none for the shoulder and elbow joints of a position task at the wrist centre,
    which must not be named after a wrist)."""
    if len(columns) > 3:
        return columns[-3:], columns[1:len(columns) - 3]
    wrist = [c for c in columns if c >= robot.n - 3]
    return wrist, [c for c in columns[1:] if c not in wrist]


def _stretched(robot: Robot, q, directions, points, columns, rows) -> str | None:
    """The elbow rules: the arm stretched out or folded back (None if not).

    (a) The lost linear motion of the wrist point ``W`` is along the line from the shoulder
    point ``S`` (where axes 1 and 2 come closest) to ``W``: ``|SW|`` is at an extremum.
    (b) Three consecutive parallel axes of the arm lie in one plane, as in a planar arm
    stretched out or folded back.
    """
    point = wrist_point(robot)
    name, wrist = point.name, point.position(robot, q)
    shoulder = shoulder_point(directions, points, wrist)
    tip = reference_position(robot, q)
    length = length_tolerance(ON_ARM_LINE, robot.length_scale)
    jac = shift_reference_point(robot.jacobian(q)[:, columns], wrist - tip)[rows]  # J at W
    u, sigma, _ = np.linalg.svd(jac)
    lost_task = np.zeros(6)
    lost_task[rows] = u[:, len(sigma) - 1]
    lost = lost_task[:3]
    line = wrist - shoulder
    if np.linalg.norm(lost) > 0.5 and np.linalg.norm(line) > length:
        if np.linalg.norm(np.cross(lost, line)) / (np.linalg.norm(lost) *
                                                    np.linalg.norm(line)) < (
                PARALLEL_AT_SINGULARITY):
            return (f"the arm is stretched out or folded back: {name} is as far from the "
                    "shoulder as it can get, or as near, so it cannot move along the line from "
                    "the shoulder to the wrist")
    arm = columns[1:len(columns) - 1] if len(columns) > 4 else columns[1:]
    for i, j, k in zip(arm, arm[1:], arm[2:], strict=False):
        if (np.linalg.norm(np.cross(directions[i], directions[j])) < PARALLEL
                and np.linalg.norm(np.cross(directions[j], directions[k])) < PARALLEL):
            normal = np.cross(directions[i], points[j] - points[i])
            if np.linalg.norm(normal) < length_tolerance(ZERO, robot.length_scale):
                continue
            if abs(np.dot(normal, points[k] - points[i])) / np.linalg.norm(normal) < length:
                return (f"the arm is stretched out or folded back: the parallel axes of joints "
                        f"{i + 1}, {j + 1} and {k + 1} lie in one plane, so the planar chain "
                        "they form cannot move its end along its own line")
    return None


def _shoulder_place(robot: Robot, q, directions, points, first: int = 0) -> str:
    """Which point of the arm has reached the first axis, or the plane through it parallel
    to the next axis (:func:`dhkin.singularities.geometry.shoulder_point_of`)."""
    a, b = first + 1, first + 2
    point = shoulder_point_of(robot, q, first)
    if point is None:
        return f"the wrist has reached a plane through the axis of joint {a}"
    position = point.position(robot, q)
    distance = np.linalg.norm(np.cross(directions[first], position - points[first]))
    if distance < length_tolerance(ON_ARM_LINE, robot.length_scale):
        return f"{point.name} lies on the axis of joint {a}"
    return (f"{point.name} lies in the plane through the axis of joint {a} parallel to the "
            f"axis of joint {b} ({distance:.4g} m from axis {a})")
