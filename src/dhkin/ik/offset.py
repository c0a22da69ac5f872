"""The offset spherical-wrist closed form: 6R arms whose axes 4, 5, 6 meet in a wrist centre
and whose axes 2 and 3 are parallel, with any shoulder offset (a1), elbow offset and lateral
offset (KUKA KR, ABB IRB, Fanuc, Staubli: the class of Brandstoetter, Angerer and Hofbaur
2014, "OPW", derived here for any DH table of it and without their need for axis 1 to be
orthogonal to axis 2).

The derivation, step by step, in the free chain ``T = P Rz(q1) C1 Rz(q2) C2 ... Rz(q6) C6``
(P-local coordinates: axis 1 is the z axis) with ``Ci = (Ri, ti)``:

1. **Wrist centre.** The axes 4, 5, 6 meet in ``X``, fixed in the flange frame
   (``wrist_in_flange``), so ``X = R xf + t`` follows from the target alone; it depends on
   q1, q2, q3 only: ``X = Rz(q1) C1 Rz(q2) C2 Rz(q3) w`` (``w`` = ``wrist_in_3``).
2. **q1 from the lateral offset.** Axis 3 is parallel to axis 2 (``R2 e_z = +-e_z``), so
   joints 2 and 3 move X in the plane perpendicular to axis 2 at a fixed height along it:
   in the frame before joint 2, ``X`` has the z coordinate ``h`` (``lateral``, the OPW
   ``b``). Axis 2 is ``k = R1 e_z`` before joint 1 turns, so ``(Rz(q1) k) . X = h + k . t1``,
   which is ``a cos q1 + b sin q1 = c`` with ``a = kx Xx + ky Xy``, ``b = kx Xy - ky Xx``,
   ``c = h + k . t1 - kz Xz``: two roots (the shoulder in front of and behind axis 1), a
   double root when X is at the lateral offset's distance from axis 1, a free q1 when X is
   on axis 1 with no lateral offset (the shoulder singularity).
3. **q3 by the law of cosines in the arm plane.** With q1 known, ``o = R1^T (Rz(-q1) X -
   t1)`` is X in the frame before joint 2, and ``o_xy = Rz(q2) v_xy(q3)`` with ``v(q3) = t2 +
   R2 Rz(q3) w = v0 + cos q3 vc + sin q3 vs`` (``v0 = t2 + w_z R2 e_z``, ``vc = R2 (wx, wy,
   0)``, ``vs = R2 (-wy, wx, 0)``: horizontal, of length ``rho = |w_xy|``). The rotation
   keeps lengths: ``|o_xy|^2 = |v0_xy|^2 + rho^2 + 2 cos q3 (v0 . vc) + 2 sin q3 (v0 .
   vs)``, the law of cosines of the triangle shoulder axis, elbow axis, wrist centre (the
   elbow offset is in ``w``): two roots (elbow up and down), merging when the arm is
   stretched or folded (the elbow singularity); the discriminant is Heron's
   (:func:`dhkin.ik.trig.heron`), free of cancellation.
4. **q2** turns ``v_xy(q3)`` onto ``o_xy`` (:func:`dhkin.ik.trig.align`): one angle, free
   when X is on axis 2.
5. **The wrist.** ``R_3^T R`` as a three-axis problem (:func:`dhkin.ik.spherical.wrist`):
   two roots (the wrist and its flip), a family when axes 4 and 6 line up (q5 = 0 for a
   standard wrist, the wrist singularity).

2 x 2 x 2 = 8 candidates, branch ``4 i + 2 j + k`` for the roots ``i`` of q1 (shoulder),
``j`` of q3 (elbow) and ``k`` of the wrist. Candidates are not yet checked:
:mod:`dhkin.ik.finish` does that (flipped joints, offsets and joint limits included).

Conventions: the free chain of :class:`dhkin.ik.structure.FreeChain` (``cr`` (6, 3, 3),
``ct`` (6, 3) the rotations and translations of the ``C``), the constants of
:class:`dhkin.ik.structure.OffsetWrist`; radians, metres. The kernels inline the functions
of :mod:`dhkin.ik.trig` and read :mod:`dhkin.tolerances` at compile time; numba's disk cache
of this module does not see a change there (delete ``dhkin/ik/__pycache__`` after one).

Reference: M. Brandstoetter, A. Angerer and M. Hofbaur, "An analytical solution of the
inverse kinematics problem of industrial serial manipulators with an ortho-parallel basis
and a spherical wrist", Austrian Robotics Workshop 2014.
"""

from __future__ import annotations

import math

from numba import njit

from .finish import begin_pose, keep_pose, scratch
from .flags import COUNT, mark
from .spherical import wrist
from .trig import NO_ROOT, align, distance_roots, heron, roots
from .vectors import add, dot, mat_t_vec, mat_vec, matrix, scaled, sub, transpose, vector

__all__ = ["offset_pose", "solve_poses"]


@njit(cache=True)
def offset_pose(tr, tt, cr, ct, w, xf, lateral, scale, q, ok, masks):  # pragma: no cover
    """Candidates for one target (P-local rotation ``tr``, translation ``tt``, tuples): the
    steps 1-5 of the module docstring. Fills ``q`` (8, 6), ``ok`` (8,) and the flag words
    ``masks`` (4,)."""
    X = add(mat_vec(tr, xf), tt)                              # 1. the wrist centre
    r1, t1 = matrix(cr[0]), vector(ct[0])
    r2, t2 = matrix(cr[1]), vector(ct[1])
    k = transpose(r1)[2]                                      # axis 2 before joint 1 turns
    q1a, q1b, kind1 = distance_roots(k[0] * X[0] + k[1] * X[1], k[0] * X[1] - k[1] * X[0],
                                     lateral + dot(k, t1) - k[2] * X[2], scale)   # 2. q1
    mark(masks, 0, kind1)
    if kind1 == NO_ROOT:
        return
    vc = mat_vec(r2, (w[0], w[1], 0.0))
    vs = mat_vec(r2, (-w[1], w[0], 0.0))
    v0 = add(t2, scaled(w[2], transpose(r2)[2]))
    n1, rho = math.hypot(v0[0], v0[1]), math.hypot(w[0], w[1])
    a3 = 2.0 * (v0[0] * vc[0] + v0[1] * vc[1])
    b3 = 2.0 * (v0[0] * vs[0] + v0[1] * vs[1])
    for i in range(2):
        q1 = q1a if i == 0 else q1b
        c, s = math.cos(q1), math.sin(q1)
        o = mat_t_vec(r1, sub((c * X[0] + s * X[1], c * X[1] - s * X[0], X[2]), t1))
        ro = math.hypot(o[0], o[1])
        q3a, q3b, kind3 = roots(a3, b3, ro * ro - n1 * n1 - rho * rho, heron(ro, n1, rho),
                                True, scale * scale)          # 3. q3, the law of cosines
        mark(masks, 2, kind3)
        if kind3 == NO_ROOT:
            continue
        for j in range(2):
            q3 = q3a if j == 0 else q3b
            c3, s3 = math.cos(q3), math.sin(q3)
            v = add(v0, add(scaled(c3, vc), scaled(s3, vs)))
            q2, kind2 = align(o[1], o[0], v[1], v[0], scale)  # 4. q2
            mark(masks, 1, kind2)
            wrist(tr, q1, q2, q3, cr, 4 * i + 2 * j, q, ok, masks)   # 5. the wrist


@njit(cache=True)
def solve_poses(poses, pinv, cr, ct, scale, w, xf, lateral, moving, joints, within, angle,
                shift, prismatic, direction, x_length, x_cos, x_sin, base, tool, out_q, out_info,
                out_viol, state):  # pragma: no cover - compiled
    """Solve every target of ``poses`` (N, 4, 4), world frame: this structure's kernel entry.

    The arguments: the targets; the free chain
    (:meth:`~dhkin.ik.structure.FreeChain.kernel_arguments`); the constants of
    :class:`~dhkin.ik.structure.OffsetWrist`; then those of
    :func:`~dhkin.ik.finish.keep_pose` and the outputs (see
    :meth:`dhkin.ik.api.ClosedFormIK.solve_batch`).
    """
    candidates, ok, qf = scratch(cr.shape[0], joints)
    for p in range(poses.shape[0]):
        target, masks, tr, tt = begin_pose(poses, p, pinv, ok, state)
        offset_pose(tr, tt, cr, ct, w, xf, lateral, scale, candidates, ok, masks)
        state[p, COUNT] = keep_pose(target, candidates, ok, moving, joints, within, angle, shift,
                                    prismatic, direction, x_length, x_cos, x_sin, base, tool, qf,
                                    out_q[p], out_info[p], out_viol[p], masks)
