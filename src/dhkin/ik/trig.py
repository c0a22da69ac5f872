"""The two equations every closed-form IK step reduces to, compiled.

1. ``a cos x + b sin x = c`` (:func:`roots`): one joint angle ``x`` (rad) from one scalar
   equation; two roots ``atan2(b, a) +- atan2(g, c)`` with ``g^2 = a^2 + b^2 - c^2``, which
   merge, vanish or become a free angle at singular targets. The kind of root found is
   reported (:data:`TWO_ROOTS` ... :data:`NO_ROOT`) so that the caller can flag the joint.
2. ``n = Rz(x) a Rz(y) b Rz(z)`` (:func:`three_axes`): three consecutive joint axes that meet
   in a point (a spherical wrist or shoulder), solved for the three angles (two triples).

Also the compiled twin of :func:`dhkin.spatial.wrap_to_pi` (:func:`wrap_angle`), and
cancellation-free forms of the discriminants (:func:`heron`, :func:`spherical_heron`) that
tell a double root from two close ones. All angles are radians; ``scale`` arguments are
the size of the coefficients (metres, or metres squared, or 1), against which the
tolerances (:data:`dhkin.tolerances.IK_SINGULAR`, ``IK_FREE``, ``IK_CLIP``, compile-time
constants of these kernels) are relative. Vectors and rotations are tuples (see
:mod:`dhkin.ik.vectors`).

>>> x1, x2, kind = roots(1.0, 0.0, 0.5, math.nan, False, 1.0)   # cos x = 1/2
>>> round(math.degrees(x1)), round(math.degrees(x2)), kind == TWO_ROOTS
(60, -60, True)
"""

from __future__ import annotations

import math

from numba import njit

from ..tolerances import IK_CLIP, IK_FREE, IK_ROUNDING, IK_SINGULAR
from .vectors import mat_mat, mat_t_mat, mat_t_vec, rz_times, transpose

__all__ = ["TWO_PI", "TWO_ROOTS", "DOUBLE_ROOT", "FREE_ANGLE", "NEAR_FREE", "NO_ROOT", "roots",
           "distance_roots", "angle_from_z", "spherical_heron", "heron", "align", "three_axes",
           "wrap_angle"]

#: A full turn (rad).
TWO_PI = 2.0 * math.pi

# Kinds of root of a cos(x) + b sin(x) = c.
#: Two distinct roots.
TWO_ROOTS = 0
#: The two roots are within IK_SINGULAR of merging.
DOUBLE_ROOT = 1
#: ``a = b = c = 0``: any x solves it (0 is returned).
FREE_ANGLE = 2
#: Two roots, but ``(a, b)`` is nearly zero: close to a free angle.
NEAR_FREE = 3
#: No real root.
NO_ROOT = 4


@njit(cache=True, inline="always")
def wrap_angle(x):  # pragma: no cover - compiled
    """``x`` (rad) wrapped into ``[-pi, pi)``: ``x - 2 pi floor((x + pi) / 2 pi)``.

    The compiled twin of :func:`dhkin.spatial.wrap_to_pi`, for scalars inside kernels: the
    same formula, operation for operation, so the two agree to the last bit (tested).

    >>> wrap_angle(1.5 * math.pi), wrap_angle(math.pi)
    (-1.5707963267948966, -3.141592653589793)
    """
    return x - TWO_PI * math.floor((x + math.pi) / TWO_PI)


@njit(cache=True)
def roots(a, b, c, g2, merge, scale):  # pragma: no cover - compiled
    """Roots of ``a cos x + b sin x = c``: ``(x1, x2, kind)``.

    The roots are ``atan2(b, a) +- atan2(g, c)`` with ``g^2 = a^2 + b^2 - c^2``; pass ``g2``
    when it is known more accurately than that difference (NaN: compute it), since near a
    double root the difference loses the digits that tell the two roots apart.

    ``kind`` is TWO_ROOTS; DOUBLE_ROOT when the roots are within IK_SINGULAR of
    merging, or (``g^2`` by difference) when ``g^2`` is within the rounding of ``c`` seen
    through the difference, ``2 |(a, b)| IK_ROUNDING scale`` (with ``merge`` they are merged
    into one, which suits equations whose residual is second order in the root, such as
    distances; orientation equations keep both);
    NEAR_FREE (two roots, but ``(a, b)`` is nearly zero: close to a family); FREE_ANGLE
    (``a = b = c = 0``: any x, x = 0 is returned); or NO_ROOT. ``scale`` is the size of the
    coefficients.
    """
    r = math.hypot(a, b)
    if r <= IK_FREE * scale:
        if abs(c) <= IK_CLIP * scale:
            return 0.0, 0.0, FREE_ANGLE
        return 0.0, 0.0, NO_ROOT
    base = math.atan2(b, a)
    floor = 0.0
    if math.isnan(g2):
        g2 = (r - c) * (r + c)
        floor = 2.0 * r * IK_ROUNDING * scale
    if g2 <= 0.0:
        if abs(c) - r > IK_CLIP * scale:
            return 0.0, 0.0, NO_ROOT
        half = 0.0 if c > 0.0 else math.pi
        return base + half, base - half, DOUBLE_ROOT
    g = math.sqrt(g2)
    if g <= IK_SINGULAR * r or g2 <= floor:
        half = (0.0 if c > 0.0 else math.pi) if merge else math.atan2(g, c)
        return base + half, base - half, DOUBLE_ROOT
    half = math.atan2(g, c)
    kind = NEAR_FREE if r <= IK_SINGULAR * scale else TWO_ROOTS
    return base + half, base - half, kind


@njit(cache=True)
def distance_roots(a, b, c, scale):  # pragma: no cover - compiled
    """:func:`roots` of a distance-type equation (discriminant by difference, merged)."""
    return roots(a, b, c, math.nan, True, scale)


@njit(cache=True)
def angle_from_z(v):  # pragma: no cover - compiled
    """Angle (rad) between the vector ``v`` and the z axis, accurate near 0 and pi."""
    return math.atan2(math.hypot(v[0], v[1]), v[2])


@njit(cache=True)
def spherical_heron(x, y, z):  # pragma: no cover - compiled
    """``4 sin s sin(s-x) sin(s-y) sin(s-z)``, ``s = (x+y+z)/2``: for a spherical triangle with
    sides x, y, z this is ``sin^2 y sin^2 z - (cos x - cos y cos z)^2``, without cancellation.
    """
    s = 0.5 * (x + y + z)
    return 4.0 * math.sin(s) * math.sin(s - x) * math.sin(s - y) * math.sin(s - z)


@njit(cache=True)
def heron(x, y, z):  # pragma: no cover - compiled
    """``(x+y+z)(-x+y+z)(x-y+z)(x+y-z) = (2 y z)^2 - (x^2 - y^2 - z^2)^2``, without cancellation."""
    return (x + y + z) * (-x + y + z) * (x - y + z) * (x + y - z)


@njit(cache=True)
def align(py, px, vy, vx, scale):  # pragma: no cover - compiled
    """Angle x with ``Rz(x) (vx, vy) = (px, py)`` (same length assumed): ``(x, kind)``.

    The kind is FREE_ANGLE when ``(px, py)`` is zero (any x; 0 is returned), NEAR_FREE when it
    is nearly zero, else TWO_ROOTS (meaning: determined).
    """
    rp = math.hypot(px, py)
    if rp <= IK_FREE * scale:
        return 0.0, FREE_ANGLE
    x = math.atan2(py, px) - math.atan2(vy, vx)
    return x, (NEAR_FREE if rp <= IK_SINGULAR * scale else TWO_ROOTS)


@njit(cache=True)
def three_axes(n, a, b):  # pragma: no cover - compiled
    """Solve ``n = Rz(x) a Rz(y) b Rz(z)`` (rotations) for ``(x, y, z)``: two triples and a kind.

    Three consecutive joint axes that meet in a point (a spherical wrist or shoulder) with
    fixed rotations ``a``, ``b`` between them. The z component of
    ``a^T Rz(x)^T n e_z = Rz(y) b e_z`` gives ``x`` (two roots; the kind is returned); the
    x, y components give ``y``; the rest of the rotation gives ``z``.
    """
    m = transpose(n)[2]                  # n e_z
    k = transpose(a)[2]                  # a e_z
    u = transpose(b)[2]                  # b e_z
    g2 = spherical_heron(angle_from_z(u), angle_from_z(m), angle_from_z(k))
    x1, x2, kind = roots(m[0] * k[0] + m[1] * k[1], m[1] * k[0] - m[0] * k[1],
                         u[2] - m[2] * k[2], g2, False, 1.0)
    out1 = (0.0, 0.0, 0.0)
    out2 = (0.0, 0.0, 0.0)
    if kind == NO_ROOT:
        return out1, out2, kind
    for i in range(2):
        x = x1 if i == 0 else x2
        c, s = math.cos(x), math.sin(x)
        r = mat_t_vec(a, (c * m[0] + s * m[1], -s * m[0] + c * m[1], m[2]))
        y = math.atan2(r[1], r[0]) - math.atan2(u[1], u[0])
        rest = mat_t_mat(mat_mat(rz_times(x, a), rz_times(y, b)), n)
        z = math.atan2(rest[1][0], rest[0][0])
        if i == 0:
            out1 = (x, y, z)
        else:
            out2 = (x, y, z)
    return out1, out2, kind
