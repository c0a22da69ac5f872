r"""The measure of each singularity class: how far from it, in its own unit.

Per class (``name``, unit), from the points and axes of :mod:`dhkin.singularities.geometry`:

* shoulder (``POINT_reach_from_axis_1``, m): the shoulder reach
  (:func:`~dhkin.singularities.geometry.shoulder_reach`) of the point on which the factor
  vanishes (with the wrist point: :func:`~dhkin.singularities.geometry.shoulder_point_of`,
  read at two configurations of the zero set); no measure when no such point exists;
* elbow (``POINT_from_stretch_or_fold``, m): the distance of the point from the shoulder
  axis (:func:`~dhkin.singularities.geometry.distance_from_shoulder_axis`) minus its value
  at full stretch or fold (the nearer; for a set of several variables, at the nearest
  singular configuration);
* wrist (``wrist_axes_angle``, deg): the angle between the two wrist axes that become
  parallel, as lines (0..90).

Which point a reach measure is of depends on the task rows (:func:`reach_point`): it must
be the point whose motion the rows describe. With every angular row the arm moves in, the
rank does not depend on the reference point of the linear rows (``v' = v - r x omega``),
and the wrist point (:func:`~dhkin.singularities.geometry.wrist_point`, ``POINT`` =
``wrist_point``) is where the position and the wrist parts separate. Without any angular
row the rows are the velocity of their reference point (the flange, ``POINT`` =
``flange``, or the wrist centre, ``wrist_centre``): the planar 3R arm's position task loses
rank where the tip, not the wrist point, is at full stretch or fold, and the wrist point's
measure read 0 m at 60 degrees from that set. With some angular rows but not all, the rank
mixes the point's motion with part of its rotation, and no one point's reach measures it:
no measure (:func:`no_measure_note` says why), as for a set of no class or of several
classes.

Every measure is 0 on its singularity. ``q`` is (N, n), radians.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..kinematics import joint_axes
from ..robot import Robot
from ..tolerances import ON_ARM_LINE, length_tolerance
from .compiled import CompiledSet
from .geometry import (
    ArmPoint,
    distance_from_shoulder_axis,
    line_angle,
    shoulder_point_of,
    shoulder_reach,
    wrist_point,
)
from .nearest import nearest

__all__ = ["MEASURES", "MeasurePlan", "sample_configurations", "reach_point", "plan_measure",
           "no_measure_note", "evaluate_measure"]

#: The measure of each class that has one: (name, unit); a reach measure's name is
#: ``POINT_`` and this, for the point of :func:`reach_point`.
MEASURES = {"shoulder": ("reach_from_axis_1", "m"),
            "elbow": ("from_stretch_or_fold", "m"),
            "wrist": ("wrist_axes_angle", "deg")}

#: The ``POINT`` of a reach measure's name for each reference point of the linear rows.
_POINT_NAMES = {"flange": ("the flange", "flange"),
                "wrist-center": ("the wrist centre", "wrist_centre")}

#: Two fixed generic configurations (degrees, first n used): the zero-set samples start
#: from them, and an elbow's ends are compared at them.
GENERIC_DEG = ((17.0, 43.0, -61.0, 29.0, 71.0, -37.0, 53.0),
               (-120.0, 5.0, 33.0, -80.0, 12.0, 150.0, -9.0))


@dataclass(frozen=True)
class MeasurePlan:
    """How to measure one singular set: ``name`` and ``unit`` (see :data:`MEASURES`),
    ``point`` the point of a shoulder or elbow measure, ``wrist_pair`` the two axes
    (0-based) of a wrist measure, ``ends`` the wrist point's distances (m) from the shoulder
    axis at each root of a one-variable elbow factor that depends on that joint alone."""

    kind: str
    name: str
    unit: str
    point: ArmPoint | None = None
    wrist_pair: tuple[int, int] | None = None
    ends: tuple[float, ...] | None = None


def sample_configurations(robot: Robot, compiled: CompiledSet) -> np.ndarray:
    """Configurations (2, n), radians, on the set's zero set: the nearest to each of the
    two ``GENERIC_DEG`` configurations. ValueError when the set has no real zero."""
    generic = np.radians(np.array(GENERIC_DEG)[:, :robot.n])
    points = nearest(compiled, generic)[1]
    if not np.all(np.isfinite(points)):
        raise ValueError(f"{compiled.set.label}: no real zero")
    return points


def _elbow_ends(robot: Robot, compiled: CompiledSet, point: ArmPoint) -> tuple | None:
    """The wrist point's distance from the shoulder axis at each root of a one-variable
    elbow factor, when it depends on the elbow joint alone (the same at both generic
    configurations), else None."""
    s = compiled.set
    tolerance = length_tolerance(ON_ARM_LINE, robot.length_scale)
    ends = []
    for root in s.roots:
        configurations = np.radians(np.array(GENERIC_DEG)[:, :robot.n])
        configurations[:, s.joint] = root
        values = _from_shoulder_axis(robot, configurations, point)
        if abs(values[0] - values[1]) > tolerance:
            return None
        ends.append(float(values[0]))
    return tuple(ends)


def _from_shoulder_axis(robot: Robot, q: np.ndarray, point: ArmPoint) -> np.ndarray:
    directions, points = joint_axes(robot, q)
    return distance_from_shoulder_axis(directions, points, point.position(robot, q))


def reach_point(robot: Robot, rows: tuple[int, ...], angular: tuple[int, ...],
                point: str = "flange") -> tuple[ArmPoint, str] | None:
    """The point of a reach measure (shoulder, elbow) for the task rows ``rows`` (0..5) of
    an arm that moves in the angular rows ``angular`` (those of its default task), and the
    ``POINT`` of the measure's name; None when the task has some of those angular rows but
    not all (see the module docstring). ``point`` is the reference point of the linear
    rows (``"flange"`` or ``"wrist-center"``).

    >>> from dhkin import load_robot
    >>> reach_point(load_robot("planar3r"), (0, 1, 5), (5,))[1]
    'wrist_point'
    >>> reach_point(load_robot("planar3r"), (0, 1), (5,))
    (ArmPoint(name='the flange', point='flange'), 'flange')
    """
    held = set(rows) & {3, 4, 5}
    if held >= set(angular) & {3, 4, 5}:
        return wrist_point(robot), "wrist_point"
    if not held:
        name, prefix = _POINT_NAMES[point]
        return ArmPoint(name, point), prefix
    return None


def plan_measure(robot: Robot, compiled: CompiledSet, rows: tuple[int, ...] = (0, 1, 2, 3, 4, 5),
                 angular: tuple[int, ...] = (3, 4, 5), point: str = "flange"
                 ) -> MeasurePlan | None:
    """The :class:`MeasurePlan` of a set for the task rows ``rows`` (see
    :func:`reach_point` for ``angular`` and ``point``), or None: a class without a measure
    (:func:`no_measure_note` says why), a reach measure for a task of which no point's
    reach is a measure, or a shoulder factor on which no candidate point's reach vanishes."""
    s = compiled.set
    if s.kind not in MEASURES:
        return None
    name, unit = MEASURES[s.kind]
    samples = sample_configurations(robot, compiled)
    if s.kind == "wrist":
        directions = joint_axes(robot, samples[0])[0]
        pairs = [(i, j) for i in range(robot.n - 3, robot.n) for j in range(i + 1, robot.n)]
        pair = min(pairs, key=lambda p: line_angle(directions[p[0]], directions[p[1]]))
        return MeasurePlan(s.kind, name, unit, wrist_pair=pair)
    reach = reach_point(robot, rows, angular, point)
    if reach is None:
        return None
    arm_point, prefix = reach
    name = f"{prefix}_{name}"
    if s.kind == "shoulder":
        arm_point = (shoulder_point_of(robot, samples) if prefix == "wrist_point"
                     else _vanishing(robot, samples, arm_point))
        return None if arm_point is None else MeasurePlan(s.kind, name, unit, point=arm_point)
    ends = _elbow_ends(robot, compiled, arm_point) if s.joint is not None else None
    return MeasurePlan(s.kind, name, unit, point=arm_point, ends=ends)


def _vanishing(robot: Robot, samples: np.ndarray, arm_point: ArmPoint) -> ArmPoint | None:
    """``arm_point`` when its shoulder reach vanishes at every sample, else None."""
    directions, points = joint_axes(robot, samples)
    reach = shoulder_reach(directions, points, arm_point.position(robot, samples))
    tolerance = length_tolerance(ON_ARM_LINE, robot.length_scale)
    return arm_point if np.all(np.abs(reach) < tolerance) else None


def no_measure_note(robot: Robot, compiled: CompiledSet, rows: tuple[int, ...],
                    angular: tuple[int, ...]) -> str:
    """Why a set has no measure (its :func:`plan_measure` is None), as a sentence."""
    kind = compiled.set.kind
    if "+" in kind:
        return f"no class measure: the condition joins the classes {kind.replace('+', ', ')}"
    if kind not in MEASURES:
        return f"no class measure: the set is of no named class ({kind})"
    if reach_point(robot, rows, angular) is None:
        return ("no reach measure: the task has some of the angular rows but not all, "
                "so no one point's reach measures where it loses rank")
    return "no shoulder measure: no candidate point's shoulder reach vanishes on the set"


def evaluate_measure(robot: Robot, plan: MeasurePlan, compiled: CompiledSet, q: np.ndarray,
                     nearest_q: np.ndarray, axes=None) -> np.ndarray:
    """The measure (N,) of ``plan`` at ``q`` (N, n), whose nearest singular configurations
    are ``nearest_q`` (N, n). ``axes`` is ``joint_axes(robot, q)`` when already known."""
    directions, points = joint_axes(robot, q) if axes is None else axes
    if plan.kind == "wrist":
        i, j = plan.wrist_pair
        return line_angle(directions[:, i], directions[:, j])
    here = plan.point.position(robot, q)
    if plan.kind == "shoulder":
        return np.abs(shoulder_reach(directions, points, here))
    distance = distance_from_shoulder_axis(directions, points, here)
    s = compiled.set
    if s.joint is None:  # NaN where no nearest point was found
        found = np.all(np.isfinite(nearest_q), axis=1)
        at_nearest = np.full(len(q), np.nan)
        at_nearest[found] = _from_shoulder_axis(robot, nearest_q[found], plan.point)
        return np.abs(distance - at_nearest)
    ends = plan.ends
    if ends is None:  # it depends on other joints too: at q with each root
        ends = []
        for root in s.roots:
            end = q.copy()
            end[:, s.joint] = root
            ends.append(_from_shoulder_axis(robot, end, plan.point))
    return np.min([np.abs(distance - end) for end in ends], axis=0)
