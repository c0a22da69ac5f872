"""Every tolerance of the package: one named constant each, with its meaning and its unit.

A comparison of a computed number with "zero" or with another number needs a tolerance, and
the same question must get the same tolerance everywhere (modern_robotics has one
``NearZero``; this module is ours). Kinds:

* **Dimensionless** tolerances compare numbers of order one: cosines and sines, entries of
  unit vectors and of rotation matrices, ratios of singular values.
* **Lengths** are never compared with a fixed number of metres: a length tolerance is
  relative, and :func:`length_tolerance` multiplies it by the arm's
  :attr:`dhkin.model.DHTable.length_scale` (the sum of its link lengths and offsets, m), so a
  desk arm of 0.3 m and a gantry of 30 m are judged alike.
* **Angles** are in radians.

Constants are grouped by the layer that uses them; a new comparison takes an existing
constant when it asks the same question, and adds one here (with its meaning) when not.
"""

from __future__ import annotations

__all__ = [
    "ZERO", "PARALLEL", "RELATIVE_RANK", "SINGULAR_VALUE", "SNAP", "ANGLE",
    "FIGURE_LENGTH", "HELPER_AXIS", "SAME_DEGREES", "JOINT_LIMIT",
    "length_tolerance",
]

# --- general ------------------------------------------------------------------------------

#: A dimensionless quantity of order one (a cosine, a component of a unit vector, a norm of
#: a cross product of unit vectors) that is below this is zero up to rounding.
ZERO = 1e-12

#: Two unit axes are parallel when ``|z_i x z_j|`` (dimensionless, the sine of their angle)
#: is below this.
PARALLEL = 1e-9

#: The numerical rank of a matrix counts the singular values above this times the largest.
RELATIVE_RANK = 1e-9

#: A matrix is singular when its smallest singular value (in the units of J: m/rad for the
#: linear rows of a unit-scale arm, 1 for the angular rows) is below this.
SINGULAR_VALUE = 1e-9

#: A float from a file is replaced by a simple exact value (``pi/2``, ``sqrt(2)/2``, 0) when
#: it is within this relative distance of it.
SNAP = 1e-9

#: Two angles (rad) are the same when they differ by less than this.
ANGLE = 1e-12

# --- figures and book (dhkin.viz, dhkin.book, dhkin.cli) ------------------------------------

#: Figures: a length below this, relative to the arm's length scale (so times
#: :attr:`dhkin.model.DHTable.length_scale`, m; see :func:`length_tolerance`), is zero: the
#: last three joint axes meet (a wrist centre) when the point nearest to all three is this
#: close to each, and a point this close to the base's z axis has no horizontal heading.
FIGURE_LENGTH = 1e-9

#: Figures: the in-plane axes of a drawn plane start from the cross product of its unit
#: normal with the base's z axis; when that product's norm (dimensionless, the sine of their
#: angle) is below this, the x axis is used instead. Well above rounding, to keep the
#: drawn axes well conditioned.
HELPER_AXIS = 1e-6

#: Figures: two angles on an axis in degrees are the same when they differ by less than
#: this (deg); e.g. a zero found at -180 deg is also marked at +180 deg.
SAME_DEGREES = 1e-9

#: A joint value is outside its limits only when it passes a limit by more than this (rad
#: for revolute joints, m for prismatic ones): values on a limit up to rounding are inside.
JOINT_LIMIT = 1e-12


def length_tolerance(relative: float, scale: float) -> float:
    """The tolerance (m) for comparing lengths of an arm whose length scale is ``scale`` (m).

    ``relative`` is one of this module's dimensionless constants.

    >>> length_tolerance(PARALLEL, 2.0)
    2e-09
    """
    return relative * scale
