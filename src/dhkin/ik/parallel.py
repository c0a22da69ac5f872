"""The three-parallel closed form: 6R arms with axes 2, 3, 4 parallel and axes 5, 6 meeting
(UR5, OUR).

The UR solution (Hawkins 2013), written for any DH table with this structure. The point
``Y`` where axes 5 and 6 meet is fixed in the flange frame, and its height along the
parallel direction is a constant of the arm: that gives ``q1`` (two roots). The component of
axis 6 along the parallel direction gives ``q5`` (two roots), the parallel direction seen
from the flange gives ``q6``, and what is left is a planar 2R arm for ``q2, q3`` (two roots),
with ``q4`` closing the angle sum. 2 x 2 x 2 = 8 candidates, branch ``4 i + 2 j + k`` for
the roots ``i`` of q1, ``j`` of q5 and ``k`` of q3.

Conventions: the free chain ``P Rz(q1) C1 ... Rz(q6) C6`` of
:class:`dhkin.ik.structure.FreeChain` (``cr`` (6, 3, 3), ``ct`` (6, 3)), the constants of
:class:`dhkin.ik.structure.ThreeParallel`; radians, metres. Candidates are not yet
checked: :mod:`dhkin.ik.finish` does that.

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
from .trig import NO_ROOT, align, angle_from_z, distance_roots, heron, roots, spherical_heron
from .vectors import (
    EYE,
    add,
    dot,
    mat_mat,
    mat_mat_t,
    mat_t_mat,
    mat_t_vec,
    mat_vec,
    matrix,
    rz_times,
    sub,
    transpose,
    vector,
)

__all__ = ["parallel_pose", "solve_poses"]


@njit(cache=True)
def parallel_pose(tr, tt, cr, ct, yf, h, beta, scale, q, ok, masks):  # pragma: no cover
    """Candidates for one target (P-local rotation ``tr``, translation ``tt``, tuples).

    ``yf``: the point Y where axes 5 and 6 meet, in flange coordinates; ``h``: its height
    along the parallel direction in the frame before joint 2; ``beta``: the constant angles
    of ``C2`` and ``C3`` about the parallel direction. Fills ``q`` (8, 6), ``ok`` (8,) and
    the flag words ``masks`` (4,).
    """
    Y = add(mat_vec(tr, yf), tt)
    r1, t1 = matrix(cr[0]), vector(ct[0])
    r4, r5, r6 = matrix(cr[3]), matrix(cr[4]), matrix(cr[5])
    t4, t5, t6 = vector(ct[3]), vector(ct[4]), vector(ct[5])
    k = transpose(r1)[2]                              # axis 2 seen before joint 1 turns
    q1a, q1b, kind1 = distance_roots(k[0] * Y[0] + k[1] * Y[1], k[0] * Y[1] - k[1] * Y[0],
                                     h + dot(k, t1) - k[2] * Y[2], scale)
    mark(masks, 0, kind1)
    if kind1 == NO_ROOT:
        return
    g = r4[2]                                         # C4r^T e_z
    u = transpose(r5)[2]                              # C5r e_z
    l1x, l1y = ct[1][0], ct[1][1]
    cb, sb = math.cos(beta[0]), math.sin(beta[0])
    l2x, l2y = cb * ct[2][0] - sb * ct[2][1], sb * ct[2][0] + cb * ct[2][1]
    # the flange frame moved back to frame 6 (before C6): rotation and origin, P-local
    rot6 = mat_mat_t(tr, r6)
    p6 = sub(tt, mat_vec(rot6, t6))
    for i in range(2):
        q1 = q1a if i == 0 else q1b
        f1 = rz_times(q1, r1)                         # rotation of the frame before joint 2
        qr = mat_t_mat(f1, rot6)                      # Rz(phi) C4r Rz(q5) C5r Rz(q6)
        n6 = transpose(qr)[2]                         # axis 6, frame 2 up to Rz(phi)
        g2 = spherical_heron(angle_from_z(n6), angle_from_z(g), angle_from_z(u))
        q5a, q5b, kind5 = roots(g[0] * u[0] + g[1] * u[1], g[1] * u[0] - g[0] * u[1],
                                n6[2] - g[2] * u[2], g2, False, 1.0)
        mark(masks, 4, kind5)
        if kind5 == NO_ROOT:
            continue
        c1, s1 = math.cos(q1), math.sin(q1)
        o1 = (c1 * t1[0] - s1 * t1[1], s1 * t1[0] + c1 * t1[1], t1[2])   # origin, frame 2
        for j in range(2):
            q5 = q5a if j == 0 else q5b
            c5, s5 = math.cos(q5), math.sin(q5)
            v = mat_t_vec(r5, (c5 * g[0] + s5 * g[1], -s5 * g[0] + c5 * g[1], g[2]))
            q6, kind6 = align(v[1], v[0], qr[2][1], qr[2][0], 1.0)
            mark(masks, 5, kind6)
            r56 = mat_mat(r5, rz_times(q6, EYE))      # C5r Rz(q6)
            r45 = mat_mat(r4, rz_times(q5, EYE))      # C4r Rz(q5)
            tail = mat_mat(r45, r56)
            m = mat_mat_t(qr, tail)                   # Rz(phi)
            phi = math.atan2(m[1][0], m[0][0])
            rot5 = mat_mat_t(rot6, r56)               # frame before joint 6
            p5 = sub(p6, mat_vec(rot5, t5))
            rot4 = mat_mat_t(rot5, r45)               # frame before joint 5
            p4 = sub(p5, mat_vec(rot4, t4))
            o = mat_t_vec(f1, sub(p4, o1))            # origin of the planar part, frame 2
            ro, n1, n2 = math.hypot(o[0], o[1]), math.hypot(l1x, l1y), math.hypot(l2x, l2y)
            q3a, q3b, kind3 = roots(2.0 * (l1x * l2x + l1y * l2y),
                                    2.0 * (l1y * l2x - l1x * l2y),
                                    ro * ro - n1 * n1 - n2 * n2, heron(ro, n1, n2), True,
                                    scale * scale)
            mark(masks, 2, kind3)
            if kind3 == NO_ROOT:
                continue
            for kk in range(2):
                q3 = q3a if kk == 0 else q3b
                c3, s3 = math.cos(q3), math.sin(q3)
                q2, kind2 = align(o[1], o[0], l1y + s3 * l2x + c3 * l2y,
                                  l1x + c3 * l2x - s3 * l2y, scale)
                mark(masks, 1, kind2)
                idx = 4 * i + 2 * j + kk
                q[idx, 0], q[idx, 1], q[idx, 2] = q1, q2, q3
                q[idx, 3] = phi - q2 - q3 - beta[0] - beta[1]
                q[idx, 4], q[idx, 5] = q5, q6
                ok[idx] = True


@njit(cache=True)
def solve_poses(poses, pinv, cr, ct, scale, yf, h, beta, moving, joints, within, angle, shift,
                prismatic, direction, x_length, x_cos, x_sin, base, tool, out_q, out_info, out_viol,
                state):  # pragma: no cover - compiled
    """Solve every target of ``poses`` (N, 4, 4), world frame: this structure's kernel entry.

    The arguments: the targets; the free chain
    (:meth:`~dhkin.ik.structure.FreeChain.kernel_arguments`); the constants of
    :class:`~dhkin.ik.structure.ThreeParallel`; then those of
    :func:`~dhkin.ik.finish.keep_pose` and the outputs (see
    :meth:`dhkin.ik.api.ClosedFormIK.solve_batch`).
    """
    candidates, ok, qf = scratch(cr.shape[0], joints)
    for p in range(poses.shape[0]):
        target, masks, tr, tt = begin_pose(poses, p, pinv, ok, state)
        parallel_pose(tr, tt, cr, ct, yf, h, beta, scale, candidates, ok, masks)
        state[p, COUNT] = keep_pose(target, candidates, ok, moving, joints, within, angle, shift,
                                    prismatic, direction, x_length, x_cos, x_sin, base, tool, qf,
                                    out_q[p], out_info[p], out_viol[p], masks)
