"""Compiled 3-vector and 3x3 rotation algebra on tuples, for the IK kernels.

A vector is a 3-tuple of floats and a matrix a 3-tuple of rows (nested tuples), so that the
kernels keep everything on the stack: no small-array allocations in the inner loops. These
are the compiled twins that the kernels need of plain numpy algebra (``@``, ``np.cross``)
and of :mod:`dhkin.spatial` (``rz_times`` is the rotation part of
:func:`dhkin.spatial.screw_z` applied on the left, ``rigid_product`` the product of two
transforms); numpy code stays in :mod:`dhkin.spatial`, and the twins are tested against
numpy (``tests/test_ik_parts.py``). Every function is a numba ``njit`` function and so is
callable from Python too:

>>> cross((1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
(0.0, 0.0, 1.0)
>>> mat_vec(rz_times(0.5 * math.pi, EYE), (1.0, 0.0, 0.0))[1]
1.0

Units are whatever the caller's are (metres for points, none for rotations).
"""

from __future__ import annotations

import math

from numba import njit

__all__ = ["EYE", "vector", "matrix", "add", "sub", "scaled", "dot", "cross", "unit",
           "transpose", "mat_vec", "mat_t_vec", "mat_mat", "mat_t_mat", "mat_mat_t",
           "rz_times", "rigid_product"]

#: The identity rotation as nested tuples.
EYE = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


@njit(cache=True)
def vector(a):  # pragma: no cover - compiled
    """The first three entries of an array ``a`` as a tuple."""
    return (a[0], a[1], a[2])


@njit(cache=True)
def matrix(a):  # pragma: no cover - compiled
    """The top-left 3x3 block of a 2-D array ``a`` as nested tuples (rows)."""
    return ((a[0, 0], a[0, 1], a[0, 2]), (a[1, 0], a[1, 1], a[1, 2]), (a[2, 0], a[2, 1], a[2, 2]))


@njit(cache=True)
def add(u, v):  # pragma: no cover - compiled
    """``u + v``."""
    return (u[0] + v[0], u[1] + v[1], u[2] + v[2])


@njit(cache=True)
def sub(u, v):  # pragma: no cover - compiled
    """``u - v``."""
    return (u[0] - v[0], u[1] - v[1], u[2] - v[2])


@njit(cache=True)
def scaled(k, u):  # pragma: no cover - compiled
    """``k u`` for a scalar ``k``."""
    return (k * u[0], k * u[1], k * u[2])


@njit(cache=True)
def dot(u, v):  # pragma: no cover - compiled
    """``u . v``."""
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


@njit(cache=True)
def cross(u, v):  # pragma: no cover - compiled
    """``u x v``."""
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


@njit(cache=True)
def unit(u):  # pragma: no cover - compiled
    """``u / |u|`` (no check for zero)."""
    return scaled(1.0 / math.sqrt(dot(u, u)), u)


@njit(cache=True)
def transpose(a):  # pragma: no cover - compiled
    """``a^T``; row ``k`` of the result is column ``k`` of ``a``."""
    return ((a[0][0], a[1][0], a[2][0]), (a[0][1], a[1][1], a[2][1]),
            (a[0][2], a[1][2], a[2][2]))


@njit(cache=True)
def mat_vec(a, v):  # pragma: no cover - compiled
    """``a v``."""
    return (dot(a[0], v), dot(a[1], v), dot(a[2], v))


@njit(cache=True)
def mat_t_vec(a, v):  # pragma: no cover - compiled
    """``a^T v``."""
    return mat_vec(transpose(a), v)


@njit(cache=True)
def mat_mat(a, b):  # pragma: no cover - compiled
    """``a b``."""
    bt = transpose(b)
    return (mat_vec(bt, a[0]), mat_vec(bt, a[1]), mat_vec(bt, a[2]))


@njit(cache=True)
def mat_t_mat(a, b):  # pragma: no cover - compiled
    """``a^T b``."""
    return mat_mat(transpose(a), b)


@njit(cache=True)
def mat_mat_t(a, b):  # pragma: no cover - compiled
    """``a b^T``."""
    return mat_mat(a, transpose(b))


@njit(cache=True)
def rz_times(x, m):  # pragma: no cover - compiled
    """``Rz(x) m``: the rotation by ``x`` (rad) about z applied to the matrix ``m``."""
    c, s = math.cos(x), math.sin(x)
    return (sub(scaled(c, m[0]), scaled(s, m[1])), add(scaled(s, m[0]), scaled(c, m[1])), m[2])


@njit(cache=True)
def rigid_product(a, b):  # pragma: no cover - compiled
    """Rotation (nested tuple) and translation (tuple) of ``a @ b`` for 4x4 rigid arrays."""
    ra = matrix(a)
    rotation = mat_mat(ra, matrix(b))
    translation = add(mat_vec(ra, (b[0, 3], b[1, 3], b[2, 3])), (a[0, 3], a[1, 3], a[2, 3]))
    return rotation, translation
