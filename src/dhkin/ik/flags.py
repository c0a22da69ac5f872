"""What a solve reports besides the solutions: per-pose flag words, filled by the kernels.

Every kernel writes, for each pose, a row of ``(N, 5)`` int64 *state*: the number of
solutions kept (column :data:`COUNT`) and four flag words, the *masks* (``state[p, 1:]``):

* ``masks[FREE]``, ``masks[DOUBLE]``, ``masks[NEAR]``: bit ``k`` set when the ``k``-th free
  joint (0-based among the joints solved for) came out as a free angle, a double root or
  a nearly free angle (the kinds of :mod:`dhkin.ik.trig`); set by :func:`mark`;
* ``masks[MISC]``: the bits :data:`DROPPED_ERROR` ... :data:`UNREACHABLE` below.

:class:`dhkin.ik.IKResult` turns them into readable notes.

>>> import numpy as np
>>> masks = np.zeros(4, dtype=np.int64)
>>> mark(masks, 4, FREE_ANGLE)            # joint 5 of the solved ones is free
>>> int(masks[FREE]), bool(is_singular(*masks))
(16, True)
"""

from __future__ import annotations

from numba import njit

from .trig import DOUBLE_ROOT, FREE_ANGLE, NEAR_FREE

__all__ = ["COUNT", "FREE", "DOUBLE", "NEAR", "MISC", "DROPPED_ERROR", "DROPPED_LIMITS",
           "SWIVEL_REFERENCE", "ELBOW_ON_LINE", "UNREACHABLE", "mark", "is_singular"]

#: Column of the state row holding the number of solutions kept.
COUNT = 0
# Indices into the masks (state[p, 1:]).
#: Bits of the joints that are free angles (a one-parameter family).
FREE = 0
#: Bits of the joints where two branches merge (a double root).
DOUBLE = 1
#: Bits of the joints that are nearly free.
NEAR = 2
#: Word of the other bits below.
MISC = 3

# Bits of masks[MISC].
#: Candidates that missed the target by more than IK_POSE were dropped.
DROPPED_ERROR = 1
#: Solutions outside the joint limits were dropped (within_limits).
DROPPED_LIMITS = 2
#: The shoulder-wrist line is along axis 1: the swivel angle is measured from the x axis.
SWIVEL_REFERENCE = 4
#: The elbow lies on the shoulder-wrist line (singular: the swivel angle does not place it).
ELBOW_ON_LINE = 8
#: The wrist centre coincides with the shoulder centre.
UNREACHABLE = 16


@njit(cache=True)
def mark(masks, slot, kind):  # pragma: no cover - compiled
    """Record the root ``kind`` of free joint ``slot`` (0-based) in ``masks`` (4,) int64."""
    if kind == FREE_ANGLE:
        masks[FREE] |= 1 << slot
    elif kind == DOUBLE_ROOT:
        masks[DOUBLE] |= 1 << slot
    elif kind == NEAR_FREE:
        masks[NEAR] |= 1 << slot


def is_singular(free, double, near, misc):
    """Whether flag words (scalars or arrays, elementwise) mark a singular target."""
    return (free | double | near | (misc & ELBOW_ON_LINE)) != 0
