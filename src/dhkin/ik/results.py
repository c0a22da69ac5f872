"""What the closed-form IK returns: :class:`IKResult` (one target) and :class:`IKBatch` (N).

Joint values in radians, errors in metres (position) and rotation-matrix entries; the
flag words behind ``singular`` and ``notes`` are described in :mod:`dhkin.ik.flags`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..tolerances import IK_POSE, IK_SINGULAR
from .flags import (
    DOUBLE,
    DROPPED_ERROR,
    DROPPED_LIMITS,
    ELBOW_ON_LINE,
    FREE,
    MISC,
    NEAR,
    SWIVEL_REFERENCE,
    UNREACHABLE,
)

__all__ = ["IKResult", "IKBatch", "notes"]


@dataclass(frozen=True)
class IKResult:
    """Every closed-form solution for one target pose.

    Attributes
    ----------
    solutions : ndarray, shape (k, n)
        Joint vectors in radians, ``0 <= k <= 8``. Each angle that can be moved into its
        joint limits by a multiple of 2 pi is (the one nearest its value in [-pi, pi));
        the others are left in [-pi, pi). Locked joints keep the given value.
    singular : bool
        True when the target is (within :data:`dhkin.tolerances.IK_SINGULAR`) singular for
        this problem: a one-parameter family (then one representative per branch, free
        angle 0) or merging branches. See ``notes`` for which joint.
    violations : ndarray of bool, shape (k, n)
        ``violations[i, j]``: joint ``j + 1`` of solution ``i`` is outside its limits.
    notes : tuple of str
        What happened: singular joints, branches dropped, the swivel reference used.
    errors : ndarray, shape (k, 2)
        Position error (m) and largest rotation-matrix entry error of ``fk`` of each
        solution against the target (all below :data:`dhkin.tolerances.IK_POSE`).
    branches : ndarray of int, shape (k,)
        Branch index 0..7 of each solution (``4 i + 2 j + k`` for the root choices of the
        three two-way steps, named in each kernel's module: for ``offset-wrist`` ``i`` is the
        shoulder (front/back), ``j`` the elbow (up/down), ``k`` the wrist flip); the same
        branch varies continuously with the target away from singularities. -1 for the
        numeric search.
    method : str
        ``"spherical-wrist"``, ``"offset-wrist"``, ``"three-parallel"``, ``"swivel"`` or
        ``"numeric"``.
    """

    solutions: np.ndarray
    singular: bool
    violations: np.ndarray
    notes: tuple[str, ...] = ()
    errors: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    branches: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    method: str = ""

    def __len__(self) -> int:
        return int(self.solutions.shape[0])

    def violated_joints(self, i: int) -> list[int]:
        """1-based numbers of the joints of solution ``i`` outside their limits."""
        return [int(j) + 1 for j in np.flatnonzero(self.violations[i])]


@dataclass(frozen=True)
class IKBatch:
    """Closed-form solutions for N target poses, padded to 8 slots per pose.

    ``solutions`` (N, 8, n) radians (NaN in unused slots), ``count`` (N,) how many slots are
    used, ``singular`` (N,), ``violations`` (N, 8, n), ``errors`` (N, 8, 2), ``branches``
    (N, 8) (-1 in unused slots), ``masks`` (N, 4) the flag words. ``result(i)`` gives the
    :class:`IKResult` of pose ``i``; ``by_branch()`` rearranges the solutions by branch index.
    """

    solutions: np.ndarray
    count: np.ndarray
    singular: np.ndarray
    violations: np.ndarray
    errors: np.ndarray
    branches: np.ndarray
    masks: np.ndarray
    method: str
    joint_numbers: tuple[int, ...]
    names: tuple[str, ...]

    def __len__(self) -> int:
        return int(self.count.shape[0])

    def result(self, i: int) -> IKResult:
        """The :class:`IKResult` of target ``i`` (0-based), as :func:`dhkin.ik.solve` gives it."""
        k = int(self.count[i])
        return IKResult(self.solutions[i, :k].copy(), bool(self.singular[i]),
                        self.violations[i, :k].copy(),
                        notes(self.masks[i], self.joint_numbers, self.names),
                        self.errors[i, :k].copy(), self.branches[i, :k].copy(), self.method)

    def by_branch(self) -> np.ndarray:
        """Solutions by branch, shape (N, 8, n): NaN where a branch has no solution."""
        out = np.full(self.solutions.shape, np.nan)
        rows, slots = np.nonzero(self.branches >= 0)
        out[rows, self.branches[rows, slots]] = self.solutions[rows, slots]
        return out


def notes(masks, numbers: tuple[int, ...], names: tuple[str, ...]) -> tuple[str, ...]:
    """Readable notes from one target's flag words ``masks`` (4,) (free, double, near, misc).

    ``numbers``: the 1-based robot joint number of each free joint (bit ``k`` of a mask is
    free joint ``k``); ``names``: the robot's joint names.

    >>> notes([0, 0, 0, 0], (1, 2), ("theta1", "theta2"))
    ()
    >>> notes([2, 0, 0, 0], (1, 2), ("theta1", "theta2"))[0][:28]
    'singular: theta2 not determi'
    """
    free, double, near, misc = (int(masks[k]) for k in (FREE, DOUBLE, NEAR, MISC))
    if not (free or double or near or misc):
        return ()
    out = []

    def joints(mask):
        return ", ".join(names[numbers[k] - 1] for k in range(len(numbers)) if mask >> k & 1)

    if free:
        out.append(f"singular: {joints(free)} not determined (a one-parameter family of "
                   "solutions); each branch is represented with that angle set to 0")
    if double:
        out.append(f"singular: two branches merge in {joints(double)} (a double root)")
    if near:
        out.append(f"near-singular: {joints(near)} is nearly undetermined "
                   f"(within {IK_SINGULAR:g})")
    if misc & ELBOW_ON_LINE:
        out.append("singular: the elbow lies on the shoulder-wrist line (arm stretched or "
                   "folded), so the swivel angle does not place it")
    if misc & SWIVEL_REFERENCE:
        out.append("the shoulder-wrist line is along axis 1, so the swivel angle is measured "
                   "from the x axis of frame 0 instead of axis 1")
    if misc & UNREACHABLE:
        out.append("the wrist centre coincides with the shoulder centre")
    if misc & DROPPED_ERROR:
        out.append(f"candidates that missed the target by more than {IK_POSE:g} "
                   "were dropped")
    if misc & DROPPED_LIMITS:
        out.append("solutions outside the joint limits were dropped (within_limits)")
    return tuple(out)
