"""Compiled scalar loops over the one chain form (:class:`dhkin.model.NumericChain`).

numba is a required dependency of dhkin. Functions are compiled on first use and cached on
disk (``cache=True``: next to this file, or in numba's user cache when the package folder
is read-only), so later processes load them in a fraction of a second.

A frame is a 12-tuple ``(x, y, z, p)`` of its axes and origin (base frame), kept in
registers. :func:`screw_z` and :func:`screw_x` right-multiply it by ``Rz(theta) Tz(d)`` and
``Tx(a) Rx(alpha)``: the compiled twins of :func:`dhkin.spatial.frame_screw_z` and
:func:`dhkin.spatial.frame_screw_x`, the column updates of the numpy walk
:func:`dhkin.kinematics.chain_walk` (numba needs its own versions on tuples, which stay in
registers). :func:`jacobian_loop` (behind :func:`dhkin.jacobian.jacobian_compiled`),
:func:`chain_pose` (the flange pose of one configuration, used to check every IK solution)
and :func:`flange_pose` (the same as a 4x4 array, behind
:func:`dhkin.kinematics.compiled_fk`) are built from them.

Most of the time of a plain loop goes to ``sin`` and ``cos`` (libm: about 30 ns a pair on
this machine, against about 6 ns for the rest of one joint's update), so the loop works in
blocks: it first fills the sines and cosines of a block of configurations with
:func:`sincos`, a branch-free polynomial that the compiler vectorizes, then walks the chain.
``sincos`` is fdlibm's: Cody-Waite reduction by pi/2 in two parts and the minimax kernels
``__kernel_sin``/``__kernel_cos``; it is within 1 ulp of libm for ``|x| <= 1e5`` rad, and
larger angles go to libm.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["sincos", "screw_z", "screw_x", "frame_of", "point_in", "chain_pose", "flange_pose",
           "jacobian_loop"]

# fdlibm (k_sin.c, k_cos.c, e_rem_pio2.c) coefficients
_S1, _S2, _S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
_S4, _S5, _S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
_C1, _C2, _C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
_C4, _C5, _C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11
_PIO2_HI, _PIO2_LO = 1.57079632673412561417e00, 6.07710050650619224932e-11
_INV_PIO2 = 6.36619772367581382433e-01
_REDUCTION_LIMIT = 1.0e5


@njit(cache=True, nogil=True)
def sincos(x, s, c):  # pragma: no cover - compiled
    """Fill ``s`` and ``c`` with sin(x) and cos(x) (radians), elementwise, 1-D arrays."""
    for i in range(x.shape[0]):
        xi = x[i]
        k = np.floor(xi * _INV_PIO2 + 0.5)
        r = (xi - k * _PIO2_HI) - k * _PIO2_LO
        z = r * r
        sr = r + r * z * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))))
        cr = 1.0 - 0.5 * z + z * z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
        quadrant = int(k) & 3
        odd = quadrant & 1
        sine = cr if odd else sr
        cosine = sr if odd else cr
        s[i] = -sine if quadrant >= 2 else sine
        c[i] = -cosine if (quadrant == 1 or quadrant == 2) else cosine
    for i in range(x.shape[0]):
        if abs(x[i]) > _REDUCTION_LIMIT or x[i] != x[i]:
            s[i] = np.sin(x[i])
            c[i] = np.cos(x[i])


_BLOCK = 256


@njit(cache=True, nogil=True, inline="always")
def screw_z(f, c, s, shift):  # pragma: no cover - compiled
    """The frame ``f`` (12-tuple) times ``Rz(theta) Tz(shift)``, with ``c, s`` of theta."""
    xx, xy, xz, yx, yy, yz, zx, zy, zz, px, py, pz = f
    return (c * xx + s * yx, c * xy + s * yy, c * xz + s * yz,
            c * yx - s * xx, c * yy - s * xy, c * yz - s * xz,
            zx, zy, zz, px + shift * zx, py + shift * zy, pz + shift * zz)


@njit(cache=True, nogil=True, inline="always")
def screw_x(f, length, ca, sa):  # pragma: no cover - compiled
    """The frame ``f`` (12-tuple) times ``Tx(length) Rx(alpha)``, with ``ca, sa`` of alpha."""
    xx, xy, xz, yx, yy, yz, zx, zy, zz, px, py, pz = f
    return (xx, xy, xz,
            ca * yx + sa * zx, ca * yy + sa * zy, ca * yz + sa * zz,
            ca * zx - sa * yx, ca * zy - sa * yy, ca * zz - sa * yz,
            px + length * xx, py + length * xy, pz + length * xz)


@njit(cache=True, nogil=True, inline="always")
def frame_of(transform):  # pragma: no cover - compiled
    """A 4x4 array as a frame 12-tuple."""
    return (transform[0, 0], transform[1, 0], transform[2, 0],
            transform[0, 1], transform[1, 1], transform[2, 1],
            transform[0, 2], transform[1, 2], transform[2, 2],
            transform[0, 3], transform[1, 3], transform[2, 3])


@njit(cache=True, nogil=True, inline="always")
def point_in(f, t):  # pragma: no cover - compiled
    """The point ``p + R t`` of the frame ``f`` for ``t`` (3,) in frame coordinates."""
    xx, xy, xz, yx, yy, yz, zx, zy, zz, px, py, pz = f
    return (px + xx * t[0] + yx * t[1] + zx * t[2],
            py + xy * t[0] + yy * t[1] + zy * t[2],
            pz + xz * t[0] + yz * t[1] + zz * t[2])


@njit(cache=True, nogil=True, inline="always")  # inlined: no call per candidate
def chain_pose(q, angle, shift, prismatic, direction, x_length, x_cos, x_sin, base,
               tool):  # pragma: no cover - compiled
    """The flange frame (12-tuple, tool included) of one configuration ``q`` (n,)."""
    f = screw_x(frame_of(base), x_length[0], x_cos[0], x_sin[0])
    for i in range(q.shape[0]):
        value = direction[i] * q[i]
        if prismatic[i]:
            f = screw_z(f, math.cos(angle[i]), math.sin(angle[i]), shift[i] + value)
        else:
            f = screw_z(f, math.cos(value + angle[i]), math.sin(value + angle[i]), shift[i])
        f = screw_x(f, x_length[i + 1], x_cos[i + 1], x_sin[i + 1])
    xx, xy, xz, yx, yy, yz, zx, zy, zz, px, py, pz = f
    tx, ty, tz = point_in(f, tool[:3, 3])
    return (xx * tool[0, 0] + yx * tool[1, 0] + zx * tool[2, 0],
            xy * tool[0, 0] + yy * tool[1, 0] + zy * tool[2, 0],
            xz * tool[0, 0] + yz * tool[1, 0] + zz * tool[2, 0],
            xx * tool[0, 1] + yx * tool[1, 1] + zx * tool[2, 1],
            xy * tool[0, 1] + yy * tool[1, 1] + zy * tool[2, 1],
            xz * tool[0, 1] + yz * tool[1, 1] + zz * tool[2, 1],
            xx * tool[0, 2] + yx * tool[1, 2] + zx * tool[2, 2],
            xy * tool[0, 2] + yy * tool[1, 2] + zy * tool[2, 2],
            xz * tool[0, 2] + yz * tool[1, 2] + zz * tool[2, 2],
            tx, ty, tz)


@njit(cache=True)
def flange_pose(q, angle, shift, prismatic, direction, x_length, x_cos, x_sin, base, tool,
                out):  # pragma: no cover - compiled
    """Fill ``out`` (4, 4) with the flange pose at ``q`` (n,): :func:`chain_pose` as a matrix."""
    xx, xy, xz, yx, yy, yz, zx, zy, zz, px, py, pz = chain_pose(
        q, angle, shift, prismatic, direction, x_length, x_cos, x_sin, base, tool)
    out[0, 0], out[0, 1], out[0, 2], out[0, 3] = xx, yx, zx, px
    out[1, 0], out[1, 1], out[1, 2], out[1, 3] = xy, yy, zy, py
    out[2, 0], out[2, 1], out[2, 2], out[2, 3] = xz, yz, zz, pz
    out[3, 0], out[3, 1], out[3, 2], out[3, 3] = 0.0, 0.0, 0.0, 1.0


@njit(cache=True, nogil=True)
def jacobian_loop(q, angle, shift, prismatic, direction, x_length, x_cos, x_sin,
                  frame_after_x, base, k, t, m, out):  # pragma: no cover - compiled
    """Fill ``out`` (N, 6, n) with the geometric Jacobians at the point ``o_k + R_k t`` of
    DH frame ``k``; columns of joints after ``m`` are zero."""
    count, n = q.shape
    axes = np.empty((n, 3))
    origins = np.empty((n, 3))
    angles = np.empty(_BLOCK * n)
    sines = np.empty(_BLOCK * n)
    cosines = np.empty(_BLOCK * n)
    start_frame = screw_x(frame_of(base), x_length[0], x_cos[0], x_sin[0])
    base_tip = point_in(frame_of(base), t)
    for start in range(0, count, _BLOCK):
        stop = min(start + _BLOCK, count)
        size = (stop - start) * n
        for row in range(start, stop):
            for i in range(n):
                if prismatic[i]:
                    angles[(row - start) * n + i] = angle[i]
                else:
                    angles[(row - start) * n + i] = direction[i] * q[row, i] + angle[i]
        sincos(angles[:size], sines[:size], cosines[:size])
        for row in range(start, stop):
            first = (row - start) * n
            f = start_frame
            tipx, tipy, tipz = base_tip
            for i in range(n):
                sign = direction[i]
                axes[i, 0], axes[i, 1], axes[i, 2] = sign * f[6], sign * f[7], sign * f[8]
                origins[i, 0], origins[i, 1], origins[i, 2] = f[9], f[10], f[11]
                along = shift[i] + sign * q[row, i] if prismatic[i] else shift[i]
                f = screw_z(f, cosines[first + i], sines[first + i], along)
                if frame_after_x:
                    f = screw_x(f, x_length[i + 1], x_cos[i + 1], x_sin[i + 1])
                    if i + 1 == k:
                        tipx, tipy, tipz = point_in(f, t)
                else:
                    if i + 1 == k:
                        tipx, tipy, tipz = point_in(f, t)
                    f = screw_x(f, x_length[i + 1], x_cos[i + 1], x_sin[i + 1])
            for i in range(n):
                if i >= m:
                    for r in range(6):
                        out[row, r, i] = 0.0
                    continue
                ex, ey, ez = axes[i, 0], axes[i, 1], axes[i, 2]
                if prismatic[i]:
                    out[row, 0, i], out[row, 1, i], out[row, 2, i] = ex, ey, ez
                    out[row, 3, i], out[row, 4, i], out[row, 5, i] = 0.0, 0.0, 0.0
                else:
                    rx = tipx - origins[i, 0]
                    ry = tipy - origins[i, 1]
                    rz = tipz - origins[i, 2]
                    out[row, 0, i] = ey * rz - ez * ry
                    out[row, 1, i] = ez * rx - ex * rz
                    out[row, 2, i] = ex * ry - ey * rx
                    out[row, 3, i], out[row, 4, i], out[row, 5, i] = ex, ey, ez
    return out
