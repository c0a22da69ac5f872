r"""The measure of each singularity class: how far from it, in its own unit.

Per class (``name``, unit), from the points and axes of :mod:`dhkin.singularities.geometry`:

* shoulder (``wrist_point_reach_from_axis_1``, m): the shoulder reach
  (:func:`~dhkin.singularities.geometry.shoulder_reach`) of the point on which the factor
  vanishes (:func:`~dhkin.singularities.geometry.shoulder_point_of`, read at two
  configurations of the zero set); no measure when no such point exists;
* elbow (``wrist_point_from_stretch_or_fold``, m): the distance of the wrist point
  (:func:`~dhkin.singularities.geometry.wrist_point`) from the shoulder axis
  (:func:`~dhkin.singularities.geometry.distance_from_shoulder_axis`) minus its value at
  full stretch or fold (the nearer);
* wrist (``wrist_axes_angle``, deg): the angle between the two wrist axes that become
  parallel, as lines (0..90).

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

__all__ = ["MEASURES", "MeasurePlan", "sample_configurations", "plan_measure",
           "evaluate_measure"]

#: The measure of each class that has one: (name, unit).
MEASURES = {"shoulder": ("wrist_point_reach_from_axis_1", "m"),
            "elbow": ("wrist_point_from_stretch_or_fold", "m"),
            "wrist": ("wrist_axes_angle", "deg")}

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


def plan_measure(robot: Robot, compiled: CompiledSet) -> MeasurePlan | None:
    """The :class:`MeasurePlan` of a set, or None (a class without a measure, or a
    shoulder factor on which no wrist point's reach vanishes)."""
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
    if s.kind == "shoulder":
        point = shoulder_point_of(robot, samples)
        return None if point is None else MeasurePlan(s.kind, name, unit, point=point)
    point = wrist_point(robot)
    ends = _elbow_ends(robot, compiled, point) if s.joint is not None else None
    return MeasurePlan(s.kind, name, unit, point=point, ends=ends)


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
    if s.joint is None:
        return np.abs(distance - _from_shoulder_axis(robot, np.nan_to_num(nearest_q),
                                                     plan.point))
    ends = plan.ends
    if ends is None:  # it depends on other joints too: at q with each root
        ends = []
        for root in s.roots:
            end = q.copy()
            end[:, s.joint] = root
            ends.append(_from_shoulder_axis(robot, end, plan.point))
    return np.min([np.abs(distance - end) for end in ends], axis=0)
