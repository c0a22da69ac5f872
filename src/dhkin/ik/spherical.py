"""The spherical-wrist closed form (Pieper): 6R arms whose axes 4, 5, 6 meet (Puma 560, WAM-6,
WAM-7 with one joint locked).

The last three axes meet in the wrist centre ``X``, which is fixed in the flange frame, so
``X`` follows from the target ``T`` alone. Its position depends only on the first three
joints. Rotation about axis 1 keeps the height along axis 1 and the distance from the
origin, which gives two equations, each linear in ``(cos q2, sin q2)``. When the first two
joints "decouple" (in DH terms: ``a1 = 0``, or ``alpha1 = 0``, or more generally the
horizontal parts of the two equations' coefficients are parallel), one combination of the
two equations leaves out ``q2`` and gives ``q3`` (two roots); the other gives ``q2`` (two
roots); ``q1`` is then an angle difference. The wrist angles follow from ``R_3^T R``,
solved as a three-axis problem (:func:`dhkin.ik.trig.three_axes`) with two roots.
2 x 2 x 2 = 8 candidates, branch ``4 i + 2 j + k`` for the roots ``i`` of q3, ``j`` of q2
and ``k`` of the wrist.

Conventions: the free chain ``P Rz(q1) C1 ... Rz(q6) C6`` of
:class:`dhkin.ik.structure.FreeChain` (``cr`` (6, 3, 3), ``ct`` (6, 3) the rotations and
translations of the ``C``), the constants of :class:`dhkin.ik.structure.SphericalWrist`;
radians, metres. Candidates are not yet checked: :mod:`dhkin.ik.finish` does that.

The kind of each root (two, double, free, none: :func:`dhkin.ik.trig.roots`) sets the
flags behind ``singular``. The kernels inline the functions of :mod:`dhkin.ik.trig` and read
:mod:`dhkin.tolerances` at compile time; numba's disk cache of this module does not see a
change there (delete ``dhkin/ik/__pycache__`` after one).
"""

from __future__ import annotations

import math

from numba import njit

from .finish import begin_pose, keep_pose, scratch
from .flags import COUNT, mark
from .trig import NO_ROOT, align, distance_roots, three_axes
from .vectors import (
    add,
    dot,
    mat_mat,
    mat_mat_t,
    mat_t_mat,
    mat_t_vec,
    mat_vec,
    matrix,
    rz_times,
    scaled,
    transpose,
    vector,
)

__all__ = ["spherical_pose", "wrist", "solve_poses"]


@njit(cache=True)
def spherical_pose(tr, tt, cr, ct, w, xf, first_axes_parallel, kappa, scale, q, ok,
                   masks):  # pragma: no cover - compiled
    """Candidates for one target (P-local rotation ``tr``, translation ``tt``, tuples).

    The wrist centre is ``X = Rz(q1) C1 Rz(q2) C2 Rz(q3) w``. With ``C1 = (R1, t1)`` and
    ``v(q3) = C2 Rz(q3) w``, the point ``Q = R1 Rz(q2) v + t1`` must have the height and the
    distance from the origin of ``X`` (rotation about axis 1 keeps both)::

        E1:  |v|^2 + 2 (R1^T t1) . Rz(q2) v + |t1|^2 = |X|^2
        E2:  (R1^T e_z) . Rz(q2) v + t1_z = X_z

    In general the horizontal parts satisfy ``a_xy = kappa b_xy``, so ``E1 - 2 kappa E2`` is
    free of q2 and gives q3; E2 gives q2. With ``first_axes_parallel`` (``b_xy = 0``, axes 1
    and 2 parallel): E2 gives q3, E1 gives q2. Then q1 is an angle difference and the wrist
    a three-axes problem. Fills ``q`` (8, 6), ``ok`` (8,) and the flag words ``masks`` (4,).
    """
    X = add(mat_vec(tr, xf), tt)
    r1, t1 = matrix(cr[0]), vector(ct[0])
    r2, t2 = matrix(cr[1]), vector(ct[1])
    a = mat_t_vec(r1, t1)
    b = r1[2]
    vc = mat_vec(r2, (w[0], w[1], 0.0))
    vs = mat_vec(r2, (-w[1], w[0], 0.0))
    v0 = add(t2, scaled(w[2], transpose(r2)[2]))
    rho2 = w[0] * w[0] + w[1] * w[1]
    if not first_axes_parallel:
        apz = a[2] - kappa * b[2]
        xk = (X[0], X[1], X[2] - kappa)
        tk = (t1[0], t1[1], t1[2] - kappa)
        a3 = 2.0 * (dot(v0, vc) + apz * vc[2])
        b3 = 2.0 * (dot(v0, vs) + apz * vs[2])
        c3 = dot(xk, xk) - dot(tk, tk) - dot(v0, v0) - rho2 - 2.0 * apz * v0[2]
        s3 = scale * scale
    else:
        a3, b3, c3, s3 = b[2] * vc[2], b[2] * vs[2], X[2] - t1[2] - b[2] * v0[2], scale
    q3a, q3b, kind3 = distance_roots(a3, b3, c3, s3)
    mark(masks, 2, kind3)
    if kind3 == NO_ROOT:
        return
    for i in range(2):
        q3 = q3a if i == 0 else q3b
        c, s = math.cos(q3), math.sin(q3)
        v = add(v0, add(scaled(c, vc), scaled(s, vs)))
        if not first_axes_parallel:
            a2, b2 = b[0] * v[0] + b[1] * v[1], b[1] * v[0] - b[0] * v[1]
            c2, s2 = X[2] - t1[2] - b[2] * v[2], scale
        else:
            a2, b2 = 2.0 * (a[0] * v[0] + a[1] * v[1]), 2.0 * (a[1] * v[0] - a[0] * v[1])
            c2 = dot(X, X) - dot(v, v) - dot(t1, t1) - 2.0 * a[2] * v[2]
            s2 = scale * scale
        q2a, q2b, kind2 = distance_roots(a2, b2, c2, s2)
        mark(masks, 1, kind2)
        if kind2 == NO_ROOT:
            continue
        for j in range(2):
            q2 = q2a if j == 0 else q2b
            c, s = math.cos(q2), math.sin(q2)
            qq = add(mat_vec(r1, (c * v[0] - s * v[1], s * v[0] + c * v[1], v[2])), t1)
            q1, kind1 = align(X[1], X[0], qq[1], qq[0], scale)
            mark(masks, 0, kind1)
            wrist(tr, q1, q2, q3, cr, 4 * i + 2 * j, q, ok, masks)


@njit(cache=True)
def wrist(tr, q1, q2, q3, cr, slot, q, ok, masks):  # pragma: no cover - compiled
    """The wrist of a spherical-wrist arm once q1, q2, q3 are known: candidates ``slot`` and
    ``slot + 1`` of ``q`` (8, 6), ``ok`` (8,) and the wrist's flag in ``masks`` (4,).

    With the frame before joint 4, ``F4 = Rz(q1) C1r Rz(q2) C2r Rz(q3) C3r`` (rotations), the
    target rotation ``R`` gives ``F4^T R C6r^T = Rz(q4) C4r Rz(q5) C5r Rz(q6)``: a three-axis
    problem (:func:`dhkin.ik.trig.three_axes`), two triples ``(q4, q5, q6)``.
    """
    r1, r2, r3 = matrix(cr[0]), matrix(cr[1]), matrix(cr[2])
    f4 = rz_times(q1, mat_mat(r1, rz_times(q2, mat_mat(r2, rz_times(q3, r3)))))
    n = mat_mat_t(mat_t_mat(f4, tr), matrix(cr[5]))
    wa, wb, kind = three_axes(n, matrix(cr[3]), matrix(cr[4]))
    mark(masks, 3, kind)
    if kind == NO_ROOT:
        return
    for k in range(2):
        wr = wa if k == 0 else wb
        q[slot + k, 0], q[slot + k, 1], q[slot + k, 2] = q1, q2, q3
        q[slot + k, 3], q[slot + k, 4], q[slot + k, 5] = wr[0], wr[1], wr[2]
        ok[slot + k] = True


@njit(cache=True)
def solve_poses(poses, pinv, cr, ct, scale, w, xf, first_axes_parallel, kappa, moving, joints,
                within, angle, shift, prismatic, direction, x_length, x_cos, x_sin, base,
                tool, out_q, out_info, out_viol, state):  # pragma: no cover - compiled
    """Solve every target of ``poses`` (N, 4, 4), world frame: this structure's kernel entry.

    The arguments: the targets; the free chain
    (:meth:`~dhkin.ik.structure.FreeChain.kernel_arguments`); the constants of
    :class:`~dhkin.ik.structure.SphericalWrist`; then those of
    :func:`~dhkin.ik.finish.keep_pose` and the outputs (see
    :meth:`dhkin.ik.api.ClosedFormIK.solve_batch`).
    """
    candidates, ok, qf = scratch(cr.shape[0], joints)
    for p in range(poses.shape[0]):
        target, masks, tr, tt = begin_pose(poses, p, pinv, ok, state)
        spherical_pose(tr, tt, cr, ct, w, xf, first_axes_parallel, kappa, scale, candidates,
                       ok, masks)
        state[p, COUNT] = keep_pose(target, candidates, ok, moving, joints, within, angle, shift,
                                    prismatic, direction, x_length, x_cos, x_sin, base, tool, qf,
                                    out_q[p], out_info[p], out_viol[p], masks)
