"""Checking what the caller asks for: target poses and joint locks.

A target is a rigid 4x4 transform (metres, world frame, as :meth:`dhkin.Robot.fk` returns
it); a lock is ``{joint number (1-based): value (rad)}``. Both are checked once per call,
here, with one-line ValueErrors.

>>> check_poses(np.eye(4)).shape
(1, 4, 4)
>>> check_lock({3: 0.25}, 7, "wam7")
{3: 0.25}
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..tolerances import IK_ORTHONORMAL, IK_RIGID, ZERO
from .vectors import cross, dot, mat_t_mat, matrix

__all__ = ["rigidity", "check_poses", "check_lock"]


@njit(cache=True)
def rigidity(poses):  # pragma: no cover - compiled
    """Largest deviations of (N, 4, 4) poses from rigid: last row, ``R^T R - I``; least det.

    NaN for all three when any entry is not finite.
    """
    bottom, gram, det = 0.0, 0.0, np.inf
    for p in range(poses.shape[0]):
        t = poses[p]
        for i in range(4):
            for j in range(4):
                if not math.isfinite(t[i, j]):
                    return np.nan, np.nan, np.nan
        bottom = max(bottom, abs(t[3, 0]), abs(t[3, 1]), abs(t[3, 2]), abs(t[3, 3] - 1.0))
        r = matrix(t)
        g = mat_t_mat(r, r)
        for i in range(3):
            for j in range(3):
                gram = max(gram, abs(g[i][j] - (1.0 if i == j else 0.0)))
        det = min(det, dot(cross(r[0], r[1]), r[2]))
    return bottom, gram, det


def check_poses(poses) -> np.ndarray:
    """Poses as a contiguous (N, 4, 4) float array (a copy), rigid, or ValueError (naming
    the first pose with NaN or inf). N may be 0.

    Rotation parts further than :data:`dhkin.tolerances.IK_RIGID` from orthonormal are
    refused; those within it (and further than ``IK_ORTHONORMAL``) are re-orthonormalised
    (the nearest rotation), so solutions reproduce that rotation. The last row must be
    ``[0, 0, 0, 1]`` within :data:`dhkin.tolerances.ZERO`.
    """
    try:
        poses = np.array(poses, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("a pose must be a 4x4 array of numbers") from None
    if poses.ndim == 2:
        poses = poses[None]
    if poses.ndim != 3 or poses.shape[1:] != (4, 4):
        raise ValueError(f"expected poses of shape (N, 4, 4), got {poses.shape}")
    if len(poses) == 0:  # an empty batch is valid
        return np.ascontiguousarray(poses)
    finite = np.isfinite(poses).all(axis=(1, 2))
    if not finite.all():
        raise ValueError(f"pose {int(np.argmin(finite))} (of {len(poses)}) contains a "
                         "non-finite number (NaN or inf)")
    bottom, deviation, det = rigidity(poses)
    if bottom > ZERO:
        raise ValueError(f"not a rigid transform: the last row must be [0, 0, 0, 1] "
                         f"(off by {bottom:.3g})")
    if deviation > IK_RIGID:
        raise ValueError(f"not a rigid transform: the rotation part is not orthonormal "
                         f"(R^T R - I off by {deviation:.3g})")
    if det < 0:
        raise ValueError("not a rigid transform: the rotation part is a reflection (det -1)")
    if deviation > IK_ORTHONORMAL:  # the nearest rotation (polar decomposition)
        u, _, vt = np.linalg.svd(poses[:, :3, :3])
        poses[:, :3, :3] = u @ vt
    poses[:, 3] = (0.0, 0.0, 0.0, 1.0)
    return poses


def check_lock(lock, n: int, name: str) -> dict[int, float]:
    """``lock`` checked for an arm ``name`` with ``n`` joints: a new dict of int joint numbers
    (1-based, 1..n) to finite angles (rad); ``{}`` for None."""
    if lock is None:
        return {}
    if not isinstance(lock, dict):
        raise ValueError("lock must be a dict {joint number (1-based): value (rad)}")
    checked = {}
    for key, value in lock.items():
        if isinstance(key, (bool, np.bool_)) or not isinstance(key, (int, np.integer)):
            raise ValueError(f"lock: joint numbers are integers (1-based), got {key!r}")
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"lock: joint {key} value must be an angle in radians, "
                             f"got {value!r}") from None
        if not math.isfinite(value):
            raise ValueError(f"lock: joint {key} value must be a finite angle (rad)")
        checked[int(key)] = value
    for key in checked:
        if not 1 <= key <= n:
            raise ValueError(f"lock: joint numbers of {name} are 1..{n} (1-based), got {key!r}")
    return checked
