"""Names of the branches of a spherical-wrist arm's solutions: shoulder front or back, elbow up
or down, wrist flipped or not, read off each solution's geometry.

The closed form numbers its branches by the roots it took (``IKResult.branches``), which
follow the DH table's signs; the names here are geometric, the same for every table of one
arm (world frame, metres; ``q`` in radians):

* **shoulder** ``front`` when the wrist centre X is on the arm's forward side of axis 1,
  ``back`` otherwise: measured along ``u``, the unit vector perpendicular to axes 1 and 2
  (the direction in which the arm reaches away from axis 1), turned to point the way the
  shoulder offset goes from axis 1 to axis 2 (a1 of OPW); with no shoulder offset, the
  way X is with the same q1 and every other joint at 0 (the arm's zero pose), or, when that
  is on neither side (an arm standing straight up at zero), as ``axis 2 x axis 1`` points;
* **elbow** ``up`` when the elbow (the foot of X on axis 3) is above the line from the
  shoulder (the foot of X on axis 2) to X, along the world z axis, ``down`` below;
* **wrist** ``flip`` when joint 5 (the middle wrist joint), wrapped into [-pi, pi), is
  negative, ``no flip`` otherwise.

A tie (X on axis 1, the arm stretched, q5 = 0: the singular targets) reads as front, up, no
flip. For the 6R arms of the ``spherical-wrist`` and ``offset-wrist`` forms.

>>> from dhkin import load_robot
>>> from dhkin.ik import solve
>>> puma = load_robot("puma560")
>>> q = [0.1, 0.2, -0.3, 0.4, 0.5, 0.6]
>>> branch_labels(puma, [q])
('front, down, no flip',)
>>> len(set(branch_labels(puma, solve(puma, puma.fk(q)).solutions)))
8
"""

from __future__ import annotations

import numpy as np

from ..robot import Robot
from ..spatial import screw_z, wrap_to_pi
from ..tolerances import IK_LENGTH, length_tolerance
from .api import closed_form_ik
from .structure import chain_constants

__all__ = ["branch_labels"]


def _points(first: np.ndarray, constants: np.ndarray, wrist: np.ndarray,
            q: np.ndarray) -> tuple[np.ndarray, ...]:
    """The wrist centre, the frames before joints 2 and 3 (world, 4x4) at ``q`` (6,)."""
    frame = first @ screw_z(q[0]) @ constants[0]
    before_3 = frame @ screw_z(q[1]) @ constants[1]
    centre = (before_3 @ screw_z(q[2]) @ np.r_[wrist, 1.0])[:3]
    return centre, frame, before_3


def _foot(point: np.ndarray, frame: np.ndarray) -> np.ndarray:
    """The point of the z axis of ``frame`` nearest ``point``."""
    origin, axis = frame[:3, 3], frame[:3, 2]
    return origin + ((point - origin) @ axis) * axis


def branch_labels(robot: Robot, solutions) -> tuple[str, ...]:
    """``"front|back, up|down, flip|no flip"`` for each row of ``solutions`` (k, 6) rad of a
    spherical-wrist 6R arm (the module docstring defines the words). ValueError for other
    arms (those the closed form does not cover with the ``spherical-wrist`` or
    ``offset-wrist`` form)."""
    q = robot.check_q(solutions).reshape(-1, robot.n)
    if robot.n != 6:
        raise ValueError(f"{robot.name}: branch names are those of a 6R spherical-wrist arm")
    structure = closed_form_ik(robot).structure
    if not hasattr(structure, "wrist_in_3"):
        raise ValueError(f"{robot.name} is solved by the {structure.method} form: branch names "
                         "are those of a spherical-wrist arm")
    first, constants = chain_constants(robot)
    zero = length_tolerance(IK_LENGTH, robot.length_scale)
    labels = []
    for row in q:
        centre, before_2, before_3 = _points(first, constants, structure.wrist_in_3, row)
        reach = np.cross(before_2[:3, 2], first[:3, 2])          # axis 2 x axis 1
        reach /= np.linalg.norm(reach)
        offset = (before_2[:3, 3] - first[:3, 3]) @ reach        # the shoulder offset
        if abs(offset) <= zero:                                  # none: the zero pose
            at_zero, _, _ = _points(first, constants, structure.wrist_in_3, np.r_[row[0], 0, 0])
            offset = (at_zero - first[:3, 3]) @ reach
        front = (centre - first[:3, 3]) @ reach * (-1.0 if offset < -zero else 1.0) >= 0.0
        shoulder, elbow = _foot(centre, before_2), _foot(centre, before_3)
        line = centre - shoulder
        off = elbow - shoulder
        if line @ line > 0.0:                       # not X on axis 2
            off = off - (off @ line) / (line @ line) * line
        up = off[2] >= 0.0
        flip = wrap_to_pi(row[4]) < 0.0
        labels.append(f"{'front' if front else 'back'}, {'up' if up else 'down'}, "
                      f"{'flip' if flip else 'no flip'}")
    return tuple(labels)
