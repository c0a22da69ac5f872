"""Which closed form fits an arm: its structure, found from the chain's frames at q = 0.

The IK solves the chain in the form ``T(q) = P Rz(q1) C1 Rz(q2) C2 ... Rz(qn) Cn``
(:func:`chain_constants`: constant 4x4 transforms, metres, from the one numeric chain of
:mod:`dhkin.model.dh`, either DH convention). Locked joints are merged into the constants
around them (:func:`free_chain`), leaving ``m`` free joints. Everything here is expressed
in *P-local* coordinates (the frame ``P``, in which axis 1 is the z axis) and computed once
per robot.

All four structures are read off the joint axes at q = 0 (:func:`frames_at_zero`): which
axes meet, which are parallel. Each gives a frozen dataclass of named constants (lengths in
metres, angles in radians) that its kernel needs:

* :class:`SphericalWrist`: axes 4, 5, 6 meet in the wrist centre X and joints 1 and 2
  decouple (6 free joints);
* :class:`OffsetWrist`: axes 4, 5, 6 meet in X and axes 2 and 3 are parallel (6 free
  joints; the industrial arms with shoulder, elbow and lateral offsets);
* :class:`ThreeParallel`: axes 2, 3, 4 parallel, axes 5 and 6 meet (6 free joints);
* :class:`Swivel`: axes 1, 2, 3 meet in the shoulder S and 5, 6, 7 in the wrist W (7).

The kernels take plain arrays and floats, so each dataclass lists its fields in the order
its kernel takes them (``kernel_arguments``): the one place where they are unpacked.

>>> from dhkin import load_robot
>>> puma = load_robot("puma560")
>>> structure = detect(free_chain(puma), swivel=False)
>>> structure.method, structure.first_axes_parallel
('spherical-wrist', False)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from ..model.dh import DHTable
from ..spatial import nearest_point_to_lines, point_in_frame, rigid_inverse, screw_z
from ..tolerances import IK_LENGTH, IK_MEET, PARALLEL, ZERO, length_tolerance

__all__ = ["NUMERIC_HINT", "chain_constants", "FreeChain", "free_chain", "frames_at_zero",
           "SphericalWrist", "OffsetWrist", "ThreeParallel", "Swivel", "find_spherical_wrist",
           "find_offset_wrist", "find_three_parallel", "find_swivel", "SIX_JOINT_FORMS",
           "detect"]


#: How the refusal of an arm with no closed form ends: what to do instead.
NUMERIC_HINT = ("; solve it numerically with method=\"numeric\" (dhkin ik --numeric), "
                "which finds solutions but may miss some")


def chain_constants(robot: DHTable) -> tuple[np.ndarray, np.ndarray]:
    """The robot as ``T(q) = P Rz(q1) C1 Rz(q2) C2 ... Rz(qn) Cn``: returns ``(P, C)``.

    ``P`` (4x4) and ``C`` (n, 4, 4) are constant transforms (metres): the base, the DH
    constants, the joint offsets and the tool, for either DH convention. Revolute joints only.

    >>> from dhkin import load_robot
    >>> first, constants = chain_constants(load_robot("ur5"))
    >>> first.shape, constants.shape
    ((4, 4), (6, 4, 4))
    """
    if robot.prismatic.any():
        joints = ", ".join(str(k + 1) for k in np.flatnonzero(robot.prismatic))
        raise ValueError(f"{robot.name}: closed-form IK covers revolute arms only "
                         f"(joint {joints} is prismatic){NUMERIC_HINT}")
    return robot.chain.constant_transforms()


@dataclass(frozen=True)
class FreeChain:
    """The chain the kernels solve: ``P' Rz(q_1) C'_1 ... Rz(q_m) C'_m`` over the free joints.

    ``joints`` (m,) int64: 0-based robot joint index of each free joint; ``constants``
    (m, 4, 4): the ``C'`` with every locked joint's ``Rz(value) C`` merged into the one
    before it (into ``P'`` for leading locked joints); ``first`` ``P'`` (4x4, world frame;
    P-local coordinates are coordinates in it) and ``first_inverse`` ``P'^-1``;
    ``rotations`` (m, 3, 3) and ``translations`` (m, 3) the parts of ``C'``, contiguous;
    ``scale`` the robot's length scale (m), against which the tolerances are relative.
    """

    joints: np.ndarray
    constants: np.ndarray
    first: np.ndarray
    first_inverse: np.ndarray
    rotations: np.ndarray
    translations: np.ndarray
    scale: float

    @property
    def m(self) -> int:
        """Number of free joints."""
        return int(self.joints.shape[0])

    def joint_number(self, k: int) -> int:
        """1-based robot joint number of the k-th (1-based) free joint."""
        return int(self.joints[k - 1]) + 1

    def kernel_arguments(self) -> tuple:
        """``(first_inverse, rotations, translations, scale)``, as the kernels take them."""
        return self.first_inverse, self.rotations, self.translations, self.scale


def free_chain(robot: DHTable, lock: dict[int, float] | None = None) -> FreeChain:
    """The :class:`FreeChain` of ``robot`` with the joints of ``lock`` (already checked:
    ``{1-based joint number: value (rad)}``) held fixed."""
    lock = lock or {}
    first, constants = chain_constants(robot)
    first = first.copy()
    merged: list[np.ndarray] = []
    for j in range(robot.n):
        if j + 1 in lock:
            block = screw_z(lock[j + 1]) @ constants[j]
            if merged:
                merged[-1] = merged[-1] @ block
            else:
                first = first @ block
        else:
            merged.append(constants[j].copy())
    c = np.array(merged)
    return FreeChain(np.array([j for j in range(robot.n) if j + 1 not in lock], dtype=np.int64),
                     c, first, np.ascontiguousarray(rigid_inverse(first)),
                     np.ascontiguousarray(c[:, :3, :3]), np.ascontiguousarray(c[:, :3, 3]),
                     float(robot.length_scale))


# ----- the geometry at q = 0 -----------------------------------------------------------------


def frames_at_zero(constants: np.ndarray) -> list[np.ndarray]:
    """The frames (4x4, P-local) just before each joint rotation at q = 0, then the flange.

    Frame ``k`` (0-based) carries joint ``k + 1``: its z axis is the joint axis and its origin
    a point on it, so ``(frame[:3, 3], frame[:3, 2])`` is the axis as (point, direction).
    """
    frame = np.eye(4)
    frames = []
    for c in constants:
        frames.append(frame.copy())
        frame = frame @ c
    frames.append(frame)
    return frames


def _axis(frame: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return frame[:3, 3], frame[:3, 2]


def _meeting_point(frame_a, frame_b, scale: float, what: str) -> np.ndarray:
    """The point where the axes (z) of two frames meet (within
    :data:`dhkin.tolerances.IK_MEET` of the length scale), or ValueError naming ``what``."""
    (p1, d1), (p2, d2) = _axis(frame_a), _axis(frame_b)
    try:
        point, miss = nearest_point_to_lines([p1, p2], [d1, d2])
    except ValueError:
        raise ValueError(f"{what}: the axes are parallel") from None
    if 2.0 * miss > length_tolerance(IK_MEET, scale):  # the point is midway between the lines
        raise ValueError(f"{what}: the axes do not meet (they pass {2.0 * miss:.3g} m apart)")
    return point


def _check_on_axis(point, frame, scale: float, what: str) -> None:
    p, d = _axis(frame)
    off = (point - p) - ((point - p) @ d) * d
    if np.linalg.norm(off) > length_tolerance(IK_MEET, scale):
        raise ValueError(f"{what}: the axis misses the point by {np.linalg.norm(off):.3g} m")


def _on_z(height: float) -> np.ndarray:
    """The homogeneous point ``(0, 0, height, 1)``."""
    return np.array([0.0, 0.0, height, 1.0])


# ----- the structures -------------------------------------------------------------------------


@dataclass(frozen=True)
class SphericalWrist:
    """Constants of a 6R arm whose axes 4, 5, 6 meet in the wrist centre X (Pieper).

    ``wrist_in_3`` (3,): X in the frame of joint 3 after its rotation, so that
    ``X = Rz(q1) C1 Rz(q2) C2 Rz(q3) wrist_in_3``; ``wrist_in_flange`` (3,): X in the flange
    frame; ``first_axes_parallel``: axes 1 and 2 are parallel (then the height equation
    gives q3 and the distance equation q2), else the horizontal parts of the two equations'
    coefficients satisfy ``a_xy = kappa b_xy`` (``kappa`` in metres) and the combination
    ``E1 - 2 kappa E2`` gives q3 (see :func:`dhkin.ik.spherical.spherical_pose`).
    """

    method: ClassVar[str] = "spherical-wrist"
    wrist_in_3: np.ndarray
    wrist_in_flange: np.ndarray
    first_axes_parallel: bool
    kappa: float

    def kernel_arguments(self) -> tuple:
        """The constants in the order the kernel takes them (the fields, in order)."""
        return self.wrist_in_3, self.wrist_in_flange, self.first_axes_parallel, self.kappa


@dataclass(frozen=True)
class OffsetWrist:
    """Constants of a 6R arm with a spherical wrist (axes 4, 5, 6 meet in X) on axes 2 and 3
    parallel, axis 1 not parallel to them: the industrial arm with a shoulder offset, an
    elbow offset and a lateral offset (KUKA, ABB, Fanuc, Staubli; the ortho-parallel class of
    Brandstoetter et al. 2014, here without the need for axis 1 to be orthogonal).

    ``wrist_in_3`` (3,) and ``wrist_in_flange`` (3,): X as in :class:`SphericalWrist`;
    ``lateral``: the height (m) of X along axis 2 in the frame before joint 2, a constant of
    the arm (the lateral offset ``b`` of OPW; X stays in the plane of the arm, which is
    perpendicular to axis 2 at that height).
    """

    method: ClassVar[str] = "offset-wrist"
    wrist_in_3: np.ndarray
    wrist_in_flange: np.ndarray
    lateral: float

    def kernel_arguments(self) -> tuple:
        """The constants in the order the kernel takes them (the fields, in order)."""
        return self.wrist_in_3, self.wrist_in_flange, self.lateral


@dataclass(frozen=True)
class ThreeParallel:
    """Constants of a 6R arm with axes 2, 3, 4 parallel and axes 5, 6 meeting (UR type).

    ``meet_in_flange`` (3,): the point Y where axes 5 and 6 meet, in the flange frame;
    ``height``: its height (m) along the parallel direction in the frame before joint 2, a
    constant of the arm; ``beta`` (2,): the constant angles (rad) of ``C2`` and ``C3`` about
    the parallel direction.
    """

    method: ClassVar[str] = "three-parallel"
    meet_in_flange: np.ndarray
    height: float
    beta: np.ndarray

    def kernel_arguments(self) -> tuple:
        """The constants in the order the kernel takes them (the fields, in order)."""
        return self.meet_in_flange, self.height, self.beta


@dataclass(frozen=True)
class Swivel:
    """Constants of a 7R arm with a spherical shoulder S (axes 1-3) and wrist W (axes 5-7).

    ``wrist_in_flange`` (3,): W in the flange frame; ``shoulder`` (3,): S, P-local;
    ``shoulder_in_4`` (3,): S in the frame before joint 4 (its z component locates the
    elbow point E, the point of axis 4 nearest S); ``wrist_in_4`` (3,): W in that frame
    before the joint-4 rotation (W is at ``Rz(q4) wrist_in_4`` there); ``wrist_on_5``: the
    height (m) of W along axis 5 in the frame before joint 5.
    """

    method: ClassVar[str] = "swivel"
    wrist_in_flange: np.ndarray
    shoulder: np.ndarray
    shoulder_in_4: np.ndarray
    wrist_in_4: np.ndarray
    wrist_on_5: float

    def kernel_arguments(self) -> tuple:
        """The constants in the order the kernel takes them (the fields, in order)."""
        return self.wrist_in_flange, self.shoulder, self.shoulder_in_4, self.wrist_in_4


def _wrist_centre(chain: FreeChain, what: str) -> tuple[np.ndarray, np.ndarray]:
    """The wrist centre X of a 6-joint free chain whose axes 4, 5, 6 meet: ``(w, xf)``, X in
    the frame of joint 3 after its rotation and in the flange frame (both (3,), metres), or
    ValueError naming ``what`` (the structure being checked)."""
    c, scale, j = chain.constants, chain.scale, chain.joint_number
    frames = frames_at_zero(c)
    x = _meeting_point(frames[3], frames[4], scale, f"{what}: axes {j(4)} and {j(5)}")
    _check_on_axis(x, frames[5], scale, f"{what}: axis {j(6)}")
    w = c[2] @ _on_z(point_in_frame(frames[3], x)[2])
    xf = rigid_inverse(c[5]) @ _on_z(point_in_frame(frames[5], x)[2])
    if np.hypot(w[0], w[1]) < length_tolerance(IK_LENGTH, scale):
        raise ValueError(f"{what}: joint {j(3)} does not move the wrist centre")
    return np.ascontiguousarray(w[:3]), np.ascontiguousarray(xf[:3])


def find_spherical_wrist(chain: FreeChain) -> SphericalWrist:
    """The :class:`SphericalWrist` constants of a 6-joint free chain, or ValueError (why)."""
    c, scale, j = chain.constants, chain.scale, chain.joint_number
    w, xf = _wrist_centre(chain, "spherical wrist")
    r1, t1 = c[0][:3, :3], c[0][:3, 3]
    a, b = r1.T @ t1, r1[2, :]
    if np.hypot(b[0], b[1]) > PARALLEL:               # axes 1 and 2 not parallel
        kappa = float(a[:2] @ b[:2] / (b[:2] @ b[:2]))
        if np.linalg.norm(a[:2] - kappa * b[:2]) > length_tolerance(IK_MEET, scale):
            raise ValueError(f"spherical wrist, but joints {j(1)} and {j(2)} do not decouple "
                             f"(axes {j(1)} and {j(2)} neither meet nor are parallel)")
        parallel = False
    elif np.hypot(a[0], a[1]) > length_tolerance(IK_LENGTH, scale):
        kappa, parallel = 0.0, True
    else:
        raise ValueError(f"spherical wrist, but axes {j(1)} and {j(2)} coincide")
    return SphericalWrist(w, xf, parallel, kappa)


def find_offset_wrist(chain: FreeChain) -> OffsetWrist:
    """The :class:`OffsetWrist` constants of a 6-joint free chain, or ValueError (why)."""
    c, scale, j = chain.constants, chain.scale, chain.joint_number
    w, xf = _wrist_centre(chain, "spherical wrist")   # the same words: reasons are merged
    if np.hypot(c[1][0, 2], c[1][1, 2]) > PARALLEL:
        raise ValueError(f"nor are axes {j(2)} and {j(3)} parallel (a spherical wrist on three "
                         "general first axes needs Pieper's quartic, not implemented)")
    if np.hypot(c[0][0, 2], c[0][1, 2]) < PARALLEL:
        raise ValueError(f"spherical wrist, but axes {j(1)}, {j(2)} and {j(3)} are parallel")
    if np.hypot(c[1][0, 3], c[1][1, 3]) < length_tolerance(IK_LENGTH, scale):
        raise ValueError(f"spherical wrist, but axes {j(2)} and {j(3)} coincide")
    lateral = float(c[1][2, 3] + w[2] * c[1][2, 2])
    return OffsetWrist(w, xf, lateral)


def find_three_parallel(chain: FreeChain) -> ThreeParallel:
    """The :class:`ThreeParallel` constants of a 6-joint free chain, or ValueError (why)."""
    c, scale, j = chain.constants, chain.scale, chain.joint_number
    frames = frames_at_zero(c)
    for k in (1, 2):
        if abs(c[k][2, 2] - 1.0) > ZERO:
            raise ValueError(f"three parallel axes: axes {j(k + 1)} and {j(k + 2)} are not "
                             "parallel with the same direction")
    if np.hypot(c[0][0, 2], c[0][1, 2]) < PARALLEL:
        raise ValueError(f"three parallel axes: axis {j(1)} is parallel to them too")
    if np.hypot(c[3][2, 0], c[3][2, 1]) < PARALLEL:
        raise ValueError(f"three parallel axes: axis {j(5)} is parallel to them too")
    y = _meeting_point(frames[4], frames[5], scale,
                       f"three parallel axes: axes {j(5)} and {j(6)}")
    height = float(point_in_frame(frames[1], y)[2])
    yf = rigid_inverse(c[5]) @ _on_z(point_in_frame(frames[5], y)[2])
    if min(np.hypot(*c[1][:2, 3]), np.hypot(*c[2][:2, 3])) < length_tolerance(IK_LENGTH, scale):
        raise ValueError("three parallel axes, but a link between them has no length")
    beta = np.array([math.atan2(c[1][1, 0], c[1][0, 0]), math.atan2(c[2][1, 0], c[2][0, 0])])
    return ThreeParallel(np.ascontiguousarray(yf[:3]), height, beta)


def find_swivel(chain: FreeChain) -> Swivel:
    """The :class:`Swivel` constants of a 7-joint free chain, or ValueError (why)."""
    c, scale = chain.constants, chain.scale
    frames = frames_at_zero(c)
    s = _meeting_point(frames[0], frames[1], scale, "swivel: shoulder axes 1 and 2")
    _check_on_axis(s, frames[2], scale, "swivel: shoulder axis 3")
    w = _meeting_point(frames[4], frames[5], scale, "swivel: wrist axes 5 and 6")
    _check_on_axis(w, frames[6], scale, "swivel: wrist axis 7")
    s3 = point_in_frame(frames[3], s)
    w5 = float(point_in_frame(frames[4], w)[2])
    c4 = c[3] @ _on_z(w5)
    wf = rigid_inverse(c[6]) @ _on_z(point_in_frame(frames[6], w)[2])
    zero = length_tolerance(IK_LENGTH, scale)
    if np.hypot(c4[0], c4[1]) < zero or np.hypot(s3[0], s3[1]) < zero:
        raise ValueError("swivel: the elbow (joint 4) does not change the shoulder-wrist "
                         "distance")
    return Swivel(np.ascontiguousarray(wf[:3]), np.ascontiguousarray(s),
                  np.ascontiguousarray(s3), np.ascontiguousarray(c4[:3]), w5)


#: The structures of 6 free joints, in the order :func:`detect` tries them, by method name.
SIX_JOINT_FORMS = {"spherical-wrist": find_spherical_wrist, "offset-wrist": find_offset_wrist,
                   "three-parallel": find_three_parallel}


def detect(chain: FreeChain, swivel: bool,
           method: str | None = None) -> SphericalWrist | OffsetWrist | ThreeParallel | Swivel:
    """The structure of a free chain: :class:`Swivel` if ``swivel`` (7 free joints), else the
    first of :class:`SphericalWrist`, :class:`OffsetWrist`, :class:`ThreeParallel` that fits
    (6 free joints), or only the one named ``method`` (a key of :data:`SIX_JOINT_FORMS`).

    Raises ValueError listing why each structure does not fit (each reason once).
    """
    if swivel:
        return find_swivel(chain)
    finds = SIX_JOINT_FORMS.values() if method is None else [SIX_JOINT_FORMS[method]]
    reasons = []
    for find in finds:
        try:
            return find(chain)
        except ValueError as error:
            reasons.append(str(error))
    raise ValueError("; ".join(dict.fromkeys(reasons)))     # each reason once, in order
