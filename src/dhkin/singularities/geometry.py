r"""The points and axes that name a singularity: the wrist point, the shoulder, the reach.

Both the classification (:mod:`dhkin.singularities.classify`: which factor is a shoulder,
an elbow) and the class measures of the distance to a singularity
(:mod:`dhkin.singularities.measure`: how far from the shoulder or elbow singularity, in
metres) speak of the same points; this module is their one home.

Conventions: joints 0-based in code, 1-based in sentences; ``directions``, ``points`` the
joint axes (..., n, 3) of :func:`dhkin.kinematics.joint_axes` (unit directions, a point on
each, metres, base frame); a point is (..., 3), metres, base frame. Lengths are compared
with :func:`dhkin.tolerances.length_tolerance` of the arm's length scale.

The rules, and why
------------------
* **The wrist point** (:func:`wrist_point`): the wrist centre (where the last three axes
  meet, :attr:`dhkin.model.DHTable.wrist_center_frame`) when there is one; otherwise the
  origin of frame ``n-2`` for 5 joints or more (on a UR-type arm the meeting point of axes 4
  and 5), of frame ``n-1`` for 3 or 4 joints (a point of the last axis), and the tool point
  for 1 or 2. For 3 or 4 joints, frame ``n-2`` would lie on the elbow's own axis (frame 2 of
  the Orion 5 is on axis 3, its elbow), at a fixed distance from the shoulder whatever the
  elbow angle, so its elbow measure would be zero everywhere: that is what the distance
  module measured before this rule was shared.
* **The shoulder reach** (:func:`shoulder_reach`): the signed distance (m) of a point from
  the plane through axis 1 spanned by the directions of axes 1 and 2 (its component along
  ``z1 x z2``), or its distance from axis 1 where axes 1 and 2 are parallel. It is zero
  exactly when turning joint 1 can be undone by the others: the point lies on axis 1, or in
  that plane (an arm with a shoulder offset). For an arm without shoulder offset it is the
  distance from axis 1.
* **The shoulder point** (:func:`shoulder_point_of`): the first of the wrist centre and the
  origins of frames ``n-2``, ``n-1``, ``n-3`` whose reach vanishes at every given singular
  configuration, or None. Which point it is differs between arms (the wrist centre of a
  spherical wrist; the meeting point of axes 5 and 6, frame ``n-1``, of a UR-type arm), so
  it is found where the factor vanishes; when none vanishes (the 60-degree wrist of the
  Jaco 2, the Panda) there is no wrist point whose reach measures that singularity. The
  distance module used to take the candidate of the smallest reach instead, and reported a
  "reach" that is not zero on the singularity for those arms.
* **The shoulder axis** (:func:`distance_from_shoulder_axis`): axis 2, or axis 1 where axes
  1 and 2 are parallel (a planar arm turns about both in one plane, and its reach is
  measured from the first), the same fallback as :func:`shoulder_point`. The elbow measure
  is the distance of the wrist point from it: on the planar 3R arm the distance from axis 2
  is the constant ``a2``, and the elbow measure was zero everywhere.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..jacobian import reference_position
from ..kinematics import joint_axes, link_transforms_symbolic
from ..robot import Robot
from ..spatial import nearest_point_to_lines
from ..tolerances import ON_ARM_LINE, PARALLEL, length_tolerance
from .exact import task_frame

__all__ = ["ArmPoint", "wrist_point", "shoulder_candidates", "shoulder_reach",
           "shoulder_point_of", "shoulder_point", "distance_from_axis",
           "distance_from_shoulder_axis", "line_angle", "tool_at_wrist_centre", "analysed_at",
           "reference_noun"]


@dataclass(frozen=True)
class ArmPoint:
    """A point of the arm: ``name`` as a sentence says it, ``point`` the reference point
    of :func:`dhkin.jacobian.reference_position` (``"wrist-center"``, ``"flange"`` or a
    frame index k: the origin of frame k)."""

    name: str
    point: str | int

    def position(self, robot: Robot, q) -> np.ndarray:
        """Its position (..., 3), m, base frame, at ``q`` (..., n), radians."""
        return reference_position(robot, q, self.point)


def _frame(k: int) -> ArmPoint:
    return ArmPoint(f"the origin of frame {k}", k)


def wrist_point(robot: Robot) -> ArmPoint:
    """The wrist point of ``robot`` (see the module docstring for the rule and why).

    >>> from dhkin import load_robot
    >>> wrist_point(load_robot("puma560")), wrist_point(load_robot("ur5")).point
    (ArmPoint(name='the wrist centre', point='wrist-center'), 4)
    >>> wrist_point(load_robot("planar3r")).point    # 3 joints: a point of the last axis
    2
    """
    if robot.wrist_center_frame is not None:
        return ArmPoint("the wrist centre", "wrist-center")
    if robot.n <= 2:
        return ArmPoint("the tool point", "flange")
    return _frame(robot.n - 2 if robot.n >= 5 else robot.n - 1)


def tool_at_wrist_centre(robot: Robot) -> Robot:
    """``robot`` with its tool point moved to the wrist centre (the origin of frame
    ``n-2``, :attr:`dhkin.model.DHTable.wrist_center_frame`), exactly: the point lies on
    the last two joint axes, so its coordinates in frame ``n`` are constants (metres). The
    linear rows of the flange J of the result are those of J at the wrist centre."""
    last_two = link_transforms_symbolic(robot)[-2:]
    transform = last_two[0] * last_two[1]
    rotation, origin = transform[:3, :3], transform[:3, 3]
    centre = (-(rotation.T * origin)).applyfunc(lambda e: sp.simplify(sp.expand_trig(e)))
    if centre.free_symbols & set(robot.symbols):  # pragma: no cover - a spherical wrist
        raise AssertionError(f"the wrist centre of {robot.name} moves in frame {robot.n}")
    tool = sp.eye(4)
    tool[:3, 3] = centre
    return Robot.of(dataclasses.replace(robot, tool=tool))


def reference_noun(robot: Robot, q, rows=(0, 1, 2)) -> str:
    """What the reference point of ``robot``'s flange J is called in a sentence about the
    task rows ``rows`` (0..5): ``"the wrist centre"`` when the task has linear rows and the
    tool point is there (as after :func:`analysed_at` moved it; checked at ``q`` (n,),
    radians), else ``"the tool"`` (angular rows move no point).

    >>> from dhkin import load_robot
    >>> puma = load_robot("puma560")    # d6 = 0: its flange is at the wrist centre
    >>> reference_noun(puma, np.zeros(6)), reference_noun(puma, np.zeros(6), rows=(3, 4, 5))
    ('the wrist centre', 'the tool')
    >>> reference_noun(load_robot("ur5"), np.zeros(6))
    'the tool'
    """
    if robot.wrist_center_frame is None or not set(rows) & {0, 1, 2}:
        return "the tool"
    centre = wrist_point(robot).position(robot, q)
    tip = reference_position(robot, q)
    near = np.linalg.norm(centre - tip) < length_tolerance(ON_ARM_LINE, robot.length_scale)
    return "the wrist centre" if near else "the tool"


def analysed_at(robot: Robot, point: str, rows: tuple[int, ...]) -> Robot:
    """The arm whose flange J has, in the task rows ``rows`` (0..5), the rank of J at
    ``point`` (``"flange"`` or ``"wrist-center"``): ``robot`` itself, or, for the wrist
    centre and a task whose rank depends on the point (linear rows without all three
    angular ones, :func:`dhkin.singularities.exact.task_frame`), :func:`tool_at_wrist_centre`
    of it. The numeric analysis and its DH-symbol repetition both go through here."""
    if point == "wrist-center" and not task_frame(robot, rows)[1]:
        return tool_at_wrist_centre(robot)
    return robot


def shoulder_candidates(robot: Robot) -> list[ArmPoint]:
    """The points tried, in order, by :func:`shoulder_point_of`: the wrist centre (if any),
    then the origins of frames ``n-2``, ``n-1``, ``n-3`` (those above frame 1)."""
    found = [ArmPoint("the wrist centre", "wrist-center")] if (
        robot.wrist_center_frame is not None) else []
    return found + [_frame(k) for k in (robot.n - 2, robot.n - 1, robot.n - 3) if k > 1]


def distance_from_axis(directions: np.ndarray, points: np.ndarray, point: np.ndarray,
                       axis: int) -> np.ndarray:
    """Distance (m), shape (...), of ``point`` (..., 3) from joint axis ``axis`` (0-based)."""
    z = directions[..., axis, :] / np.linalg.norm(directions[..., axis, :], axis=-1,
                                                  keepdims=True)
    return np.linalg.norm(np.cross(point - points[..., axis, :], z), axis=-1)


def shoulder_reach(directions: np.ndarray, points: np.ndarray, point: np.ndarray,
                   first: int = 0) -> np.ndarray:
    """The shoulder reach (m), shape (...), of ``point`` (..., 3): its signed component
    along ``z_a x z_b`` (unit) from axis ``a = first`` (0-based; ``b = a + 1``), or its
    distance from axis ``a`` where the two axes are parallel (``|z_a x z_b|`` below
    :data:`dhkin.tolerances.PARALLEL`). Zero on a shoulder singularity.

    >>> z = np.array([[0.0, 0, 1], [0, 1, 0]])       # axis 1 up, axis 2 along y: z1 x z2 = -x
    >>> shoulder_reach(z, np.zeros((2, 3)), np.array([0.3, 0.1, 0.5])).round(12).tolist()
    -0.3
    """
    z1, z2 = directions[..., first, :], directions[..., first + 1, :]
    normal = np.cross(z1, z2)
    size = np.linalg.norm(normal, axis=-1)
    offset = point - points[..., first, :]
    radial = np.linalg.norm(np.cross(offset, z1), axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        along = np.sum(offset * normal, axis=-1) / size
    return np.where(size > PARALLEL, along, radial)


def shoulder_point_of(robot: Robot, q, first: int = 0) -> ArmPoint | None:
    """The first of :func:`shoulder_candidates` whose :func:`shoulder_reach` (from axes
    ``first``, ``first + 1``) is zero, up to :data:`dhkin.tolerances.ON_ARM_LINE` times the
    length scale, at every configuration of ``q`` (..., n) (radians; singular
    configurations of one shoulder factor), or None when none is.

    >>> from dhkin import load_robot
    >>> from dhkin.singularities import distance
    >>> ur5 = load_robot("ur5")            # a shoulder singularity: the nearest to some q
    >>> shoulder = distance(ur5, np.radians([10.0, 20, 30, 40, 50, 60])).factor("shoulder")
    >>> shoulder_point_of(ur5, np.radians(shoulder[0].nearest_deg)).name
    'the origin of frame 5'
    >>> shoulder_point_of(ur5, np.radians([0.0, 0, 90, 0, 30, 0])) is None   # not singular
    True
    """
    q = robot.check_q(q)
    directions, points = joint_axes(robot, q)
    tolerance = length_tolerance(ON_ARM_LINE, robot.length_scale)
    for candidate in shoulder_candidates(robot):
        reach = shoulder_reach(directions, points, candidate.position(robot, q), first)
        if np.all(np.abs(reach) < tolerance):
            return candidate
    return None


def shoulder_point(directions: np.ndarray, points: np.ndarray, wrist: np.ndarray) -> np.ndarray:
    """Where axes 1 and 2 come closest (the middle of their common normal), or, when they
    are parallel (or there is one joint), the foot of the wrist point ``wrist`` (3,) on axis
    1; for one configuration, axes (n, 3)."""
    if len(points) > 1 and np.linalg.norm(np.cross(directions[0], directions[1])) > PARALLEL:
        try:
            return nearest_point_to_lines(points[:2], directions[:2])[0]
        except ValueError:  # nearly parallel: no well-defined nearest point
            pass
    axis = directions[0] / np.linalg.norm(directions[0])
    return points[0] + axis * float(np.dot(wrist - points[0], axis))


def distance_from_shoulder_axis(directions: np.ndarray, points: np.ndarray,
                                point: np.ndarray) -> np.ndarray:
    """Distance (m), shape (...), of ``point`` (..., 3) from the shoulder axis: axis 2, or
    axis 1 where axes 1 and 2 are parallel (see the module docstring)."""
    parallel = np.linalg.norm(np.cross(directions[..., 0, :], directions[..., 1, :]),
                              axis=-1) <= PARALLEL
    return np.where(parallel, distance_from_axis(directions, points, point, 0),
                    distance_from_axis(directions, points, point, 1))


def line_angle(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Angle between the lines of directions ``u``, ``v`` (..., 3), degrees in [0, 90].

    >>> float(line_angle(np.array([1.0, 0, 0]), np.array([-1.0, 1, 0])))
    45.0
    """
    u = u / np.linalg.norm(u, axis=-1, keepdims=True)
    v = v / np.linalg.norm(v, axis=-1, keepdims=True)
    sine = np.linalg.norm(np.cross(u, v), axis=-1)
    cosine = np.abs(np.sum(u * v, axis=-1))
    return np.degrees(np.arctan2(sine, cosine))
