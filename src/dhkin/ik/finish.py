"""From candidates to solutions, shared by every structure: full joint vectors, wrapping,
joint limits, the forward-kinematics check and duplicates. Compiled.

A structure's kernel (:mod:`dhkin.ik.spherical`, :mod:`~dhkin.ik.parallel`,
:mod:`~dhkin.ik.swivel`) leaves up to 8 candidate vectors of the free joints per target.
:func:`keep_pose` turns each into a full joint vector (locked joints from the lock),
wraps it to [-pi, pi) (:func:`dhkin.ik.trig.wrap_angle`) and then by 2 pi into its limits
where that is possible (:func:`shift_into_limits`), checks it by forward kinematics of the
robot's own chain (``dhkin._kernels.chain_pose``, the same walk as the rest of dhkin,
not the IK form), drops it above :data:`dhkin.tolerances.IK_POSE` or when it repeats a kept
solution (within :data:`dhkin.tolerances.IK_SAME`, modulo 2 pi), and with ``within`` drops it
when it violates a limit.

Conventions: radians, metres; the check chain is
:meth:`dhkin.model.NumericChain.kernel_arguments` ``(angle, shift, prismatic, direction,
x_length, x_cos, x_sin, base, tool)``; ``joints`` (3, n) stacks the lower limits, upper limits and
locked values (NaN for free joints).

>>> shift_into_limits(3.0, 0.0, 7.0), shift_into_limits(-3.0, 0.0, 7.0)
(3.0, 3.2831853071795862)
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .._kernels import chain_pose
from ..tolerances import IK_POSE, IK_SAME
from .flags import DROPPED_ERROR, DROPPED_LIMITS, MISC
from .trig import TWO_PI, wrap_angle
from .vectors import rigid_product

__all__ = ["MAX_SOLUTIONS", "LOWER", "UPPER", "FIXED", "shift_into_limits", "fk_error",
           "scratch", "begin_pose", "keep_pose"]

#: Candidates per target: three two-way choices.
MAX_SOLUTIONS = 8
#: Rows of the ``joints`` (3, n) array.
LOWER, UPPER, FIXED = 0, 1, 2


@njit(cache=True, inline="always")
def shift_into_limits(x, lower, upper):  # pragma: no cover - compiled
    """``x`` (rad) moved by the multiple of 2 pi nearest 0 that puts it in ``[lower, upper]``,
    or ``x`` unchanged when no multiple does."""
    lo = math.ceil((lower - x) / TWO_PI)
    hi = math.floor((upper - x) / TWO_PI)
    if lo <= hi:
        x += TWO_PI * min(max(0.0, lo), hi)
    return x


@njit(cache=True, inline="always")  # inlined: a call passing 9 arrays costs ~40 ns here
def fk_error(target, q, angle, shift, prismatic, direction, x_length, x_cos, x_sin, base,
             tool):  # pragma: no cover - compiled
    """Largest position error (m) and rotation-entry error of the flange pose at ``q`` (n,)
    against ``target`` (4x4); the chain is given by its kernel arguments.

    The compiled twin of :func:`dhkin.spatial.pose_deviation` of
    :func:`dhkin.kinematics.compiled_fk` (tested to agree), on the frame tuple of
    ``dhkin._kernels.chain_pose`` without building the 4x4 pose."""
    xx, xy, xz, yx, yy, yz, zx, zy, zz, px, py, pz = chain_pose(
        q, angle, shift, prismatic, direction, x_length, x_cos, x_sin, base, tool)
    position = max(abs(px - target[0, 3]), abs(py - target[1, 3]), abs(pz - target[2, 3]))
    rotation = max(abs(xx - target[0, 0]), abs(yx - target[0, 1]), abs(zx - target[0, 2]),
                   abs(xy - target[1, 0]), abs(yy - target[1, 1]), abs(zy - target[1, 2]),
                   abs(xz - target[2, 0]), abs(yz - target[2, 1]), abs(zz - target[2, 2]))
    return position, rotation


@njit(cache=True, inline="always")
def scratch(free: int, joints):  # pragma: no cover - compiled
    """Work arrays of a kernel entry: candidates (8, free), their ``ok`` flags (8,), and a
    full joint vector (n,) for ``joints`` (3, n)."""
    return (np.empty((MAX_SOLUTIONS, free)), np.empty(MAX_SOLUTIONS, dtype=np.bool_),
            np.empty(joints.shape[1]))


@njit(cache=True, inline="always")
def begin_pose(poses, p, pinv, ok, state):  # pragma: no cover - compiled
    """Start target ``p``: clear its ``ok`` flags and ``state`` row; return the target
    (4, 4), its flag words ``state[p, 1:]`` and ``P^-1 T`` as (rotation, translation)."""
    ok[:] = False
    state[p, :] = 0
    tr, tt = rigid_product(pinv, poses[p])
    return poses[p], state[p, 1:], tr, tt


@njit(cache=True, inline="always")  # inlined into each kernel entry: no per-target call
def keep_pose(target, candidates, ok, moving, joints, within, angle, shift,
              prismatic, direction, x_length, x_cos, x_sin, base, tool, qf, kept_q, info, viol,
              masks):  # pragma: no cover - compiled
    """Keep the valid candidates of one target (4x4, world frame), in branch order; returns
    how many.

    ``candidates`` (8, m) rad and ``ok`` (8,) from a structure's pose kernel; ``moving``
    (m,) the 0-based joint index of each free joint; ``joints`` (3, n) the lower limits,
    upper limits and locked values (rows ``LOWER``, ``UPPER``, ``FIXED``); ``within``: drop
    solutions outside the limits; ``qf`` (n,) scratch. Fills ``kept_q`` (8, n) rad (NaN
    when unused), ``info`` (8, 3) position error, rotation error, branch (-1 when unused),
    ``viol`` (8, n), and sets the dropped bits of the flag words ``masks`` (4,).
    """
    lower, upper, fixed = joints[LOWER], joints[UPPER], joints[FIXED]
    n = lower.shape[0]
    count = 0
    for b in range(MAX_SOLUTIONS):
        if not ok[b]:
            continue
        for j in range(n):
            qf[j] = fixed[j]
        for k in range(moving.shape[0]):
            qf[moving[k]] = wrap_angle(candidates[b, k])
        perr, rerr = fk_error(target, qf, angle, shift, prismatic, direction, x_length, x_cos,
                              x_sin, base, tool)
        if not (perr <= IK_POSE and rerr <= IK_POSE):
            masks[MISC] |= DROPPED_ERROR
            continue
        for k in range(moving.shape[0]):
            j = moving[k]
            qf[j] = shift_into_limits(qf[j], lower[j], upper[j])
        same = False
        for other in range(count):
            largest = 0.0
            for j in range(n):
                largest = max(largest, abs(wrap_angle(qf[j] - kept_q[other, j])))
            if largest < IK_SAME:
                same = True
                break
        if same:
            continue
        violated = False
        for j in range(n):
            viol[count, j] = not (lower[j] <= qf[j] <= upper[j])
            violated = violated or viol[count, j]
        if within and violated:
            viol[count, :] = False
            masks[MISC] |= DROPPED_LIMITS
            continue
        for j in range(n):
            kept_q[count, j] = qf[j]
        info[count, 0], info[count, 1], info[count, 2] = perr, rerr, b
        count += 1
    for b in range(count, MAX_SOLUTIONS):
        kept_q[b, :] = np.nan
        info[b, 0], info[b, 1], info[b, 2] = np.nan, np.nan, -1.0
        viol[b, :] = False
    return count
