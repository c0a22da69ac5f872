"""Forward kinematics of DH chains: exact (sympy) and batched (numpy).

Frames are numbered 0 (the base frame, after the arm's ``base`` transform) to n (the last
link); the flange (tool point) is frame n followed by the ``tool`` transform. Every function
takes a :class:`dhkin.model.DHTable` (a :class:`dhkin.Robot` is one).

Standard DH (Spong, Siciliano) link transform, joint i::

    A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
        = [[c_t, -s_t c_a,  s_t s_a, a c_t],
           [s_t,  c_t c_a, -c_t s_a, a s_t],
           [  0,      s_a,      c_a,     d],
           [  0,        0,        0,     1]]

Modified DH (Craig): ``A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)``. The numeric
path walks both as one chain of screws (see :mod:`dhkin.model.dh`): batched numpy
(:func:`chain_walk`, the screws of :mod:`dhkin.spatial`), or compiled for one configuration
at a time (:func:`compiled_fk`, the walk of ``dhkin._kernels.chain_pose`` that also
checks every IK solution). This module is the one home of forward kinematics.

Angles are radians, lengths metres.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

import numpy as np
import sympy as sp

from ._kernels import flange_pose
from .model.dh import DHTable, NumericChain, link_transform
from .spatial import frame_screw_x, frame_screw_z, homogeneous, pose_error, wrap_to_pi
from .tolerances import OFFSETS_EXACT, OFFSETS_STEP

__all__ = [
    "link_transforms_symbolic",
    "frames_symbolic",
    "forward_kinematics_symbolic",
    "chain_walk",
    "link_frames",
    "forward_kinematics",
    "compiled_fk",
    "joint_axes",
    "locked_joint_offsets",
    "reach",
]


# ----- exact ------------------------------------------------------------------------------


def link_transforms_symbolic(table: DHTable) -> list[sp.Matrix]:
    """The exact link transforms ``A_1 ... A_n`` in the joint symbols."""
    transforms = []
    for joint, q in zip(table.joints, table.symbols, strict=True):
        theta, d = joint.dh_values(q)
        transforms.append(link_transform(joint.a, joint.alpha, d, theta, table.convention))
    return transforms


def frames_symbolic(table: DHTable) -> list[sp.Matrix]:
    """Exact poses ``T_0 ... T_n`` of frames 0..n in the base frame (no tool)."""
    frames = [table.base]
    for transform in link_transforms_symbolic(table):
        frames.append(frames[-1] * transform)
    return frames


def forward_kinematics_symbolic(table: DHTable) -> sp.Matrix:
    """Exact flange pose ``T = base A_1 ... A_n tool`` as a 4x4 sympy Matrix."""
    return frames_symbolic(table)[-1] * table.tool


# ----- batched -----------------------------------------------------------------------------


def chain_walk(chain: NumericChain, q: np.ndarray) -> Iterator[tuple[np.ndarray, ...]]:
    """Walk the chain for a flat batch ``q`` of shape (N, n) (rad, or m for prismatic).

    Yields, for each joint i = 1..n, ``(axis, origin, rotation, position)``: the joint's
    axis direction (the z axis of the frame just before ``Z_i``, negated for a flipped
    joint, so that ``+q`` turns positively about it) and a point on it, each (N, 3), and the
    pose of DH frame i, rotation (N, 3, 3) and position (N, 3), all in the base frame.
    """
    count = q.shape[0]
    base = chain.base
    columns = tuple(np.broadcast_to(base[:3, j], (count, 3)) for j in range(4))
    columns = frame_screw_x(columns, chain.x_length[0], chain.x_cos[0], chain.x_sin[0])
    for i in range(chain.n):
        _, _, z, p = columns
        sign = chain.direction[i]
        axis, origin = (z if sign > 0 else -z), p
        if chain.prismatic[i]:
            c, s = np.cos(chain.angle[i]), np.sin(chain.angle[i])
            shift = (sign * q[:, i] + chain.shift[i])[:, None]
        else:
            angle = sign * q[:, i] + chain.angle[i]
            c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
            shift = chain.shift[i]
        columns = frame_screw_z(columns, c, s, shift)
        if chain.frame_after_x:
            columns = frame_screw_x(columns, chain.x_length[i + 1], chain.x_cos[i + 1],
                                    chain.x_sin[i + 1])
            frame = columns
        else:
            frame = columns
            columns = frame_screw_x(columns, chain.x_length[i + 1], chain.x_cos[i + 1],
                                    chain.x_sin[i + 1])
        rotation = np.stack(np.broadcast_arrays(*frame[:3]), axis=-1)
        yield axis, origin, rotation, np.broadcast_to(frame[3], (count, 3))


def _flatten(table: DHTable, q) -> tuple[np.ndarray, tuple[int, ...]]:
    q = table.check_q(q)
    return q.reshape(-1, table.n), q.shape[:-1]


def link_frames(table: DHTable, q) -> np.ndarray:
    """Poses of frames 0..n for joint values ``q`` (..., n), radians; shape (..., n+1, 4, 4)."""
    flat, lead = _flatten(table, q)
    frames = [np.broadcast_to(table.chain.base, (flat.shape[0], 4, 4))]
    for _, _, rotation, position in chain_walk(table.chain, flat):
        frames.append(homogeneous(rotation, position))
    return np.stack(frames, axis=1).reshape(lead + (table.n + 1, 4, 4))


def forward_kinematics(table: DHTable, q) -> np.ndarray:
    """Flange pose ``T(q)``, shape (..., 4, 4), for ``q`` of shape (..., n) in radians.

    >>> from dhkin import load_robot
    >>> T = forward_kinematics(load_robot("wam7"), [0.0] * 7)
    >>> round(float(T[2, 3]), 6)  # the arm stands straight up
    0.91
    """
    flat, lead = _flatten(table, q)
    *_, (_, _, rotation, position) = chain_walk(table.chain, flat)
    pose = homogeneous(rotation, position) @ table.chain.tool
    return pose.reshape(lead + (4, 4))


def compiled_fk(table: DHTable) -> Callable[[np.ndarray], np.ndarray]:
    """A compiled flange-pose function ``q (n,) -> T (4, 4)`` (rad, or m for prismatic
    joints; metres).

    The compiled chain walk that checks every IK solution (``dhkin._kernels.chain_pose``);
    for one configuration at a time it is much faster than :func:`forward_kinematics` (which
    is batched numpy), and equal to it to rounding.

    >>> from dhkin import load_robot
    >>> ur5 = load_robot("ur5")
    >>> q = np.array([0.1, -0.4, 0.9, 0.2, -0.3, 0.5])
    >>> bool(np.allclose(compiled_fk(ur5)(q), forward_kinematics(ur5, q), atol=1e-12))
    True
    """
    arguments = table.chain.kernel_arguments()
    n = table.n

    def fk(q) -> np.ndarray:
        q = np.ascontiguousarray(q, dtype=float)
        if q.shape != (n,):
            raise ValueError(f"expected {n} joint values, got shape {q.shape}")
        out = np.empty((4, 4))
        flange_pose(q, *arguments, out)
        return out

    return fk


def joint_axes(table: DHTable, q) -> tuple[np.ndarray, np.ndarray]:
    """Joint axes at ``q`` (shape (..., n), radians): directions and points, each (..., n, 3).

    Axis ``i`` (0-based) is the z axis of frame ``i`` in the standard convention (joint
    ``i+1`` turns about ``z_i``) and of frame ``i+1`` in the modified one. The point is the
    origin of the chain's frame just before the joint's own motion ``Z_{i+1}``: frame
    ``i``'s origin (standard), or frame ``i+1``'s origin less ``d_{i+1}`` along the axis
    (modified). Metres, base frame.
    """
    flat, lead = _flatten(table, q)
    directions, points = [], []
    for axis, origin, _, _ in chain_walk(table.chain, flat):
        directions.append(np.broadcast_to(axis, origin.shape))
        points.append(origin)
    shape = lead + (table.n, 3)
    return (np.stack(directions, axis=1).reshape(shape),
            np.stack(points, axis=1).reshape(shape))


#: The forward-difference step (rad) of the Gauss-Newton Jacobian in
#: :func:`locked_joint_offsets`.
_DIFFERENCE_STEP = 1e-7


def locked_joint_offsets(full: DHTable, reduced: DHTable, joint: int, value: float = 0.0,
                         samples: int = 8, seed: int = 0) -> tuple[np.ndarray, float]:
    """Is ``reduced`` the arm ``full`` with joint ``joint`` (1-based) held at ``value``?

    Looks for constant joint offsets ``delta`` (radians, one per joint of ``reduced``) with
    ``reduced.fk(q + delta) == full.fk(q with value inserted at joint)`` for every ``q``,
    by Gauss-Newton on random configurations from several starting guesses. Returns
    ``(delta, residual)``; ``delta`` is wrapped into [-pi, pi) and ``residual`` is the
    largest pose error (m, rad) left over on fresh random configurations, about 1e-15 when
    the reduction is exact.
    """
    if reduced.n != full.n - 1:
        raise ValueError(f"{reduced.name} should have one joint fewer than {full.name}")
    if not 1 <= joint <= full.n:
        raise ValueError(f"joint must be 1..{full.n}")
    rng = np.random.default_rng(seed)

    def expand(q):
        return np.insert(q, joint - 1, value, axis=-1)

    def residuals(delta, qs):
        return pose_error(forward_kinematics(reduced, qs + delta),
                          forward_kinematics(full, expand(qs))).ravel()

    qs = rng.uniform(-np.pi, np.pi, (samples, reduced.n))
    best = (np.zeros(reduced.n), np.inf)
    starts = [np.zeros(reduced.n)] + [rng.uniform(-np.pi, np.pi, reduced.n) for _ in range(3)]
    for delta in starts:
        for _ in range(25):
            r = residuals(delta, qs)
            jac = np.empty((r.size, reduced.n))
            for i in range(reduced.n):
                step = np.zeros(reduced.n)
                step[i] = _DIFFERENCE_STEP
                jac[:, i] = (residuals(delta + step, qs) - r) / _DIFFERENCE_STEP
            update = np.linalg.lstsq(jac, -r, rcond=None)[0]
            delta = delta + update
            if np.linalg.norm(update) < OFFSETS_STEP:
                break
        delta = wrap_to_pi(delta)
        check = rng.uniform(-np.pi, np.pi, (samples, reduced.n))
        error = float(np.max(np.abs(residuals(delta, check))))
        if error < best[1]:
            best = (delta, error)
        if error < OFFSETS_EXACT:
            break
    return best


def reach(table: DHTable) -> float:
    """An upper bound (m) on the distance of every frame origin and the flange from frame 0.

    Sums ``sqrt(a_i**2 + d_i**2)`` over the joints (the largest ``|d|`` within the limits
    for prismatic joints) and the tool's offset. Used to size views that must hold the arm
    in every configuration.

    >>> from dhkin import load_robot
    >>> round(reach(load_robot("our")), 3)
    1.165
    """
    chain = table.chain
    total = 0.0
    lengths = chain.x_length[1:] if chain.frame_after_x else chain.x_length[:-1]
    for i in range(table.n):
        if chain.prismatic[i]:
            d = float(np.max(np.abs(chain.direction[i] * table.limits[i] + chain.shift[i])))
        else:
            d = abs(float(chain.shift[i]))
        total += float(np.hypot(lengths[i], d))
    return total + float(np.linalg.norm(chain.tool[:3, 3]))
