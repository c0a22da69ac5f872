"""The self-motion circle of a 7-joint arm with a spherical shoulder and wrist.

While the flange stays still, the shoulder-elbow-wrist triangle can only turn about the line
from the shoulder centre S to the wrist centre W, and the elbow moves on a circle about that
line. The circle is built from the swivel geometry of the closed-form IK
(:func:`dhkin.ik.swivel_points`: the same S, W and elbow point E the swivel solver uses), and
measured from the same reference direction (:func:`dhkin.ik.swivel.swivel_reference`), so
that the elbow at swivel angle ``psi`` of :func:`dhkin.ik.swivel_angle` is
``circle.points([psi])``. Metres, radians, world frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..ik import swivel_points
from ..ik.swivel import swivel_reference
from ..robot import Robot
from ..tolerances import IK_LENGTH, length_tolerance

__all__ = ["SwivelCircle", "swivel_circle"]


@dataclass(frozen=True)
class SwivelCircle:
    """The circle on which the elbow of a 7-joint arm moves while the flange stays still.

    All in metres, base (world) frame: ``shoulder`` S, where axes 1-3 meet; ``wrist`` W,
    where axes 5-7 meet; ``elbow`` E, the point of axis 4 nearest S; ``axis`` the unit vector
    u from S to W; ``centre`` C, the foot of E on the line SW; ``radius`` ``|E - C|``;
    ``reference`` r, the unit direction from which the swivel angle is measured (the part of
    axis 1 perpendicular to u, or the x axis of frame 0 when SW is along axis 1), so that the
    elbow at swivel angle psi is ``C + radius (cos psi r + sin psi u x r)``
    (see :func:`dhkin.ik.swivel_angle`).
    """

    shoulder: np.ndarray
    wrist: np.ndarray
    elbow: np.ndarray
    axis: np.ndarray
    centre: np.ndarray
    radius: float
    reference: np.ndarray

    def points(self, swivels) -> np.ndarray:
        """Elbow positions (m, 3) at the swivel angles ``swivels`` (m,) rad."""
        psi = np.asarray(swivels, dtype=float).reshape(-1, 1)
        side = np.cross(self.axis, self.reference)
        return self.centre + self.radius * (np.cos(psi) * self.reference + np.sin(psi) * side)


def swivel_circle(robot: Robot, q) -> SwivelCircle:
    """The self-motion circle of a 7-joint arm with a spherical shoulder and wrist at ``q``.

    ``q`` (7,) rad. The flange pose fixes S and W; the elbow angle (joint 4) fixes ``|SW|``;
    what is left is a turn of the shoulder-elbow-wrist triangle about the line SW, which
    moves every point of links 3 and 4 on a circle about that line. Raises ValueError when
    the arm has no spherical shoulder and wrist (axes 1-3 or 5-7 do not meet in a point), or
    when the elbow lies on SW (the circle shrinks to a point: the arm is stretched or
    folded; within :data:`dhkin.tolerances.IK_LENGTH` of the arm's length scale).

    Example::

        >>> import numpy as np
        >>> from dhkin import load_robot, ik
        >>> wam = load_robot("wam7")
        >>> q = np.array([0.3, 0.5, -0.4, 1.6, 0.2, 0.6, -0.1])
        >>> circle = swivel_circle(wam, q)
        >>> path = ik.self_motion(wam, q, [0.0, 1.0])        # swivel angles 0 and 1 rad
        >>> elbows = [swivel_circle(wam, p).elbow for p in path]
        >>> bool(np.allclose(elbows, circle.points([0.0, 1.0]), atol=1e-9))
        True
    """
    q = robot.check_q(q).astype(float)
    if robot.n != 7 or q.shape != (7,):
        raise ValueError("swivel_circle needs one configuration (7,) of a 7-joint arm")
    found = swivel_points(robot, q)
    shoulder, elbow, wrist = found.shoulder, found.elbow, found.wrist
    axis = (wrist - shoulder) / np.linalg.norm(wrist - shoulder)
    centre = shoulder + ((elbow - shoulder) @ axis) * axis
    radius = float(np.linalg.norm(elbow - centre))
    if radius < length_tolerance(IK_LENGTH, robot.length_scale):
        raise ValueError("the elbow lies on the shoulder-wrist line (arm stretched or "
                         "folded): the self-motion circle is a point")
    # measured from axis 1 (or the x axis of frame 0), as the swivel angle of the IK
    reference, _ = swivel_reference(tuple(axis), tuple(found.axis), tuple(found.fallback))
    return SwivelCircle(shoulder, wrist, elbow, axis, centre, radius, np.array(reference))
