"""The swivel closed form: 7R arms with a spherical shoulder and wrist (WAM-7), and the swivel
angle that parametrises their self-motion.

In the manner of Singh & Claassens (2010): the shoulder axes 1-3 meet in ``S``, the wrist
axes 5-7 in ``W``, and the elbow angle ``q4`` follows from ``|W - S|`` (two roots). The
remaining freedom is the self-motion: the shoulder-elbow-wrist triangle turns about the
line ``SW``. The swivel angle ``psi`` fixes it; the shoulder and wrist angles then come
from two three-axis rotation problems (two roots each). 2 x 2 x 2 = 8 candidates for each
``psi``, branch ``4 i + 2 j + k`` for the roots ``i`` of q4, ``j`` of the shoulder and ``k``
of the wrist.

The swivel angle is measured about the unit vector ``u`` from S to W, from the reference
direction ``r`` (:func:`swivel_reference`: the part of axis 1 perpendicular to ``u``, or of
the x axis of frame 0 when SW is along axis 1) to the part of ``E - S`` perpendicular to
``u``, where E is the point of axis 4 nearest S: ``psi = atan2(u . (r x e), r . e)``
(:func:`swivel_angles`). ``psi = 0`` puts the elbow in the plane of axis 1 and SW, on the
side axis 1 points to. Inside the kernel everything is P-local (axis 1 is z, the x axis of
frame 0 is x); :func:`dhkin.ik.swivel_angle` and :func:`dhkin.redundancy.swivel_circle`
call the same functions with base-frame vectors.

Conventions: the free chain ``P Rz(q1) C1 ... Rz(q7) C7`` of
:class:`dhkin.ik.structure.FreeChain`, the constants of :class:`dhkin.ik.structure.Swivel`;
radians, metres; vectors are tuples (:mod:`dhkin.ik.vectors`).

>>> ref, along = swivel_reference((1.0, 0.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0))
>>> ref, along
((0.0, 0.0, 1.0), False)
"""

from __future__ import annotations

import math

from numba import njit

from ..tolerances import IK_ALONG, IK_FREE, IK_SINGULAR
from .finish import begin_pose, keep_pose, scratch
from .flags import COUNT, ELBOW_ON_LINE, MISC, SWIVEL_REFERENCE, UNREACHABLE, mark
from .trig import NO_ROOT, heron, roots, three_axes
from .vectors import (
    add,
    cross,
    dot,
    mat_mat,
    mat_mat_t,
    mat_t_mat,
    mat_vec,
    matrix,
    rz_times,
    scaled,
    sub,
    transpose,
    unit,
    vector,
)

__all__ = ["swivel_reference", "swivel_angles", "swivel_pose", "solve_poses"]

#: In P-local coordinates: axis 1, and the x axis of frame 0 (the fallback reference).
_AXIS_1 = (0.0, 0.0, 1.0)
_X_AXIS_0 = (1.0, 0.0, 0.0)


@njit(cache=True)
def swivel_reference(u, axis, fallback):  # pragma: no cover - compiled
    """The unit direction from which the swivel angle about ``u`` is measured: ``(r, along)``.

    ``r`` is the part of ``axis`` (the unit direction of axis 1) perpendicular to the unit
    vector ``u`` (from the shoulder to the wrist centre); when ``u`` is (nearly) along axis
    1 (``|u x axis|^2`` below :data:`dhkin.tolerances.IK_ALONG`, ``along`` True) it is the
    part of ``fallback`` (the x axis of frame 0) instead. All three are 3-tuples in one
    frame; so is ``r``.
    """
    c = cross(u, axis)
    along = dot(c, c) < IK_ALONG
    ref = fallback if along else axis
    return unit(sub(ref, scaled(dot(ref, u), u))), along


@njit(cache=True)
def swivel_angles(shoulder, elbows, wrists, axis, fallback, out):  # pragma: no cover
    """Fill ``out`` (N,) with the swivel angles (rad) of N arm configurations.

    ``shoulder`` (3,) S, ``elbows`` (N, 3) E (the point of axis 4 nearest S) and ``wrists``
    (N, 3) W, metres; ``axis`` (3,) the direction of axis 1 and ``fallback`` (3,) the x axis
    of frame 0 (see :func:`swivel_reference`), all in one frame.
    """
    s, a, f = vector(shoulder), vector(axis), vector(fallback)
    for i in range(elbows.shape[0]):
        u = unit(sub(vector(wrists[i]), s))
        ref, _ = swivel_reference(u, a, f)
        e = sub(vector(elbows[i]), s)
        e = sub(e, scaled(dot(e, u), u))
        out[i] = math.atan2(dot(u, cross(ref, e)), dot(ref, e))


@njit(cache=True)
def swivel_pose(tr, tt, cr, ct, wf, s0, s3, c4, psi, scale, q, ok,
                masks):  # pragma: no cover - compiled
    """Candidates for one target (P-local ``tr``, ``tt``) and swivel angle ``psi`` (rad).

    ``s0`` (P-local) is the shoulder centre S, ``s3`` the same point in the frame before
    joint 4, ``c4`` the wrist centre W in that frame before the joint-4 rotation (so W is at
    ``Rz(q4) c4`` there), ``wf`` the wrist centre in flange coordinates. ``|W - S|`` gives q4;
    the triangle S, E, W is then placed by ``psi`` about SW, which fixes the frame before
    joint 4; the shoulder and wrist angles are two three-axes problems. Fills ``q`` (8, 7),
    ``ok`` (8,) and the flag words ``masks`` (4,).
    """
    sw = sub(add(mat_vec(tr, wf), tt), s0)
    d2 = dot(sw, sw)
    if d2 <= (IK_FREE * scale) ** 2:
        masks[MISC] |= UNREACHABLE
        return
    # |Rz(q4) c4 - s3| = |W - S|: a planar triangle across axis 4, sides |c4_xy|, |s3_xy|, rho
    dz = c4[2] - s3[2]
    d = math.sqrt(d2)
    rho = math.sqrt(max((d - abs(dz)) * (d + abs(dz)), 0.0))
    nc, ns = math.hypot(c4[0], c4[1]), math.hypot(s3[0], s3[1])
    q4a, q4b, kind4 = roots(2.0 * (s3[0] * c4[0] + s3[1] * c4[1]),
                            2.0 * (s3[1] * c4[0] - s3[0] * c4[1]),
                            dot(c4, c4) + dot(s3, s3) - 2.0 * s3[2] * c4[2] - d2,
                            heron(rho, nc, ns) if d >= abs(dz) else math.nan, True,
                            scale * scale)
    mark(masks, 3, kind4)
    if kind4 == NO_ROOT:
        return
    u = scaled(1.0 / d, sw)
    ref, along = swivel_reference(u, _AXIS_1, _X_AXIS_0)
    if along:
        masks[MISC] |= SWIVEL_REFERENCE
    vw = add(scaled(math.cos(psi), ref), scaled(math.sin(psi), cross(u, ref)))
    world = transpose((u, vw, cross(u, vw)))           # columns u, v, t
    es = (-s3[0], -s3[1], 0.0)                         # E - S, E = (0, 0, s3_z)
    r1, r2, r3, r4 = matrix(cr[0]), matrix(cr[1]), matrix(cr[2]), matrix(cr[3])
    r5, r6, r7 = matrix(cr[4]), matrix(cr[5]), matrix(cr[6])
    for i in range(2):
        q4 = q4a if i == 0 else q4b
        c, s = math.cos(q4), math.sin(q4)
        u3 = unit(sub((c * c4[0] - s * c4[1], s * c4[0] + c * c4[1], c4[2]), s3))
        ep = sub(es, scaled(dot(es, u3), u3))
        ne = math.sqrt(dot(ep, ep))
        if ne <= IK_SINGULAR * scale:
            masks[MISC] |= ELBOW_ON_LINE
        if ne <= IK_FREE * scale:               # elbow on the line SW: any normal
            ep = cross(u3, (0.0, 0.0, 1.0))
            if dot(ep, ep) < IK_ALONG:
                ep = cross(u3, (1.0, 0.0, 0.0))
        v3 = unit(ep)
        local = (u3, v3, cross(u3, v3))                # rows: transpose of the columns
        f4 = mat_mat(world, local)                     # frame before joint 4 (P-local)
        sa, sb, kind_s = three_axes(mat_mat_t(f4, r3), r1, r2)
        mark(masks, 0, kind_s)
        f5 = mat_mat(f4, rz_times(q4, r4))             # frame before joint 5
        wa, wb, kind_w = three_axes(mat_mat_t(mat_t_mat(f5, tr), r7), r5, r6)
        mark(masks, 4, kind_w)
        if kind_s == NO_ROOT or kind_w == NO_ROOT:
            continue
        for j in range(2):
            sh = sa if j == 0 else sb
            for k in range(2):
                wr = wa if k == 0 else wb
                idx = 4 * i + 2 * j + k
                q[idx, 0], q[idx, 1], q[idx, 2] = sh[0], sh[1], sh[2]
                q[idx, 3] = q4
                q[idx, 4], q[idx, 5], q[idx, 6] = wr[0], wr[1], wr[2]
                ok[idx] = True


@njit(cache=True)
def solve_poses(poses, psi, pinv, cr, ct, scale, wf, s0, s3, c4, moving, joints, within, angle,
                shift, prismatic, direction, x_length, x_cos, x_sin, base, tool, out_q, out_info,
                out_viol, state):  # pragma: no cover - compiled
    """Solve every target of ``poses`` (N, 4, 4), world frame: this structure's kernel entry.

    The arguments: the targets; the free chain
    (:meth:`~dhkin.ik.structure.FreeChain.kernel_arguments`); the constants of
    :class:`~dhkin.ik.structure.Swivel`; then those of
    :func:`~dhkin.ik.finish.keep_pose` and the outputs (see
    :meth:`dhkin.ik.api.ClosedFormIK.solve_batch`).
    """
    candidates, ok, qf = scratch(cr.shape[0], joints)
    for p in range(poses.shape[0]):
        target, masks, tr, tt = begin_pose(poses, p, pinv, ok, state)
        swivel_pose(tr, tt, cr, ct, wf, s0, s3, c4, psi[p], scale, candidates, ok,
                    masks)
        state[p, COUNT] = keep_pose(target, candidates, ok, moving, joints, within, angle, shift,
                                    prismatic, direction, x_length, x_cos, x_sin, base, tool, qf,
                                    out_q[p], out_info[p], out_viol[p], masks)
