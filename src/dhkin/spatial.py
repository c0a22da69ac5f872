"""Rigid-body maths on arrays: transforms, rotation logarithm, pose errors, angle wrapping,
lines, twists.

Plain numpy on plain arrays (no robot): each formula has its one home here and is used by
the DH model, kinematics, IK, redundancy resolution, singularity analysis and figures alike.

* transforms: the two screws of a DH chain, ``Z(theta, d) = Rz(theta) Tz(d)``
  (:func:`screw_z`) and ``X(a, alpha) = Tx(a) Rx(alpha)`` (:func:`screw_x`), as 4x4
  matrices and as updates of a batch of frames (:func:`frame_screw_z`,
  :func:`frame_screw_x`); :func:`homogeneous`, :func:`rigid_inverse`,
  :func:`point_in_frame`;
* errors: :func:`pose_error` (the twist from one pose to another) and
  :func:`pose_deviation` (the largest coordinate and rotation-entry differences, the check
  of every IK solution), both from :func:`rotation_vector` and plain differences;
* :func:`wrap_to_pi`, :func:`nearest_point_to_lines`, :func:`shift_reference_point`,
  :func:`sign_normalised`.

The compiled kernels keep twins of a few of these for their inner loops (numba cannot call
numpy code that allocates per step): ``dhkin._kernels`` (the frame screws on 12-tuples)
and :mod:`dhkin.ik` (``wrap_angle``, ``fk_error``, the tuple algebra of
:mod:`dhkin.ik.vectors`); each twin says whose twin it is and is tested against it.

Conventions: rotations are (..., 3, 3) arrays, poses (..., 4, 4) homogeneous transforms in
metres, angles in radians, twists ``[v; omega]`` with the linear part first (as the rows of
the geometric Jacobian). A frame as columns is the tuple ``(x, y, z, p)`` of its axes and
origin, each (..., 3), in the base frame.
"""

from __future__ import annotations

import math

import numpy as np

from .tolerances import ZERO

__all__ = [
    "screw_z",
    "screw_x",
    "frame_screw_z",
    "frame_screw_x",
    "homogeneous",
    "rigid_inverse",
    "point_in_frame",
    "rotation_vector",
    "pose_error",
    "pose_deviation",
    "wrap_to_pi",
    "nearest_point_to_lines",
    "shift_reference_point",
    "sign_normalised",
]


# ----- transforms -------------------------------------------------------------------------


def screw_z(angle: float, shift: float = 0.0) -> np.ndarray:
    """``Rz(angle) Tz(shift)`` (4x4): a turn by ``angle`` (rad) about z and a shift of
    ``shift`` (m) along it.

    >>> screw_z(np.pi / 2, 0.1).round(12).tolist()[1]
    [1.0, 0.0, 0.0, 0.0]
    """
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, shift],
                     [0.0, 0.0, 0.0, 1.0]])


def screw_x(length: float, cos_alpha: float, sin_alpha: float) -> np.ndarray:
    """``Tx(length) Rx(alpha)`` (4x4) from ``length`` (m) and the cosine and sine of
    ``alpha`` (``Tx`` and ``Rx`` commute).

    >>> screw_x(0.5, 0.0, 1.0).tolist()[2]
    [0.0, 1.0, 0.0, 0.0]
    """
    return np.array([[1.0, 0.0, 0.0, length], [0.0, cos_alpha, -sin_alpha, 0.0],
                     [0.0, sin_alpha, cos_alpha, 0.0], [0.0, 0.0, 0.0, 1.0]])


def frame_screw_z(frame: tuple, cos_theta, sin_theta, shift) -> tuple:
    """The frame ``(x, y, z, p)`` (each (..., 3)) right-multiplied by ``Rz(theta) Tz(shift)``.

    ``cos_theta`` and ``sin_theta`` are scalars or (..., 1); ``shift`` (m) a scalar or
    (..., 1). The compiled twin is ``dhkin._kernels.screw_z``.
    """
    x, y, z, p = frame
    return (cos_theta * x + sin_theta * y, cos_theta * y - sin_theta * x, z, p + shift * z)


def frame_screw_x(frame: tuple, length: float, cos_alpha: float, sin_alpha: float) -> tuple:
    """The frame ``(x, y, z, p)`` (each (..., 3)) right-multiplied by ``Tx(length) Rx(alpha)``
    (the frame itself when that is the identity). The compiled twin is
    ``dhkin._kernels.screw_x``.

    >>> frame = tuple(np.eye(4)[:3, k] for k in range(4))
    >>> [v.tolist() for v in frame_screw_x(frame, 1.0, 0.0, 1.0)]
    [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]]
    """
    x, y, z, p = frame
    if length == 0.0 and cos_alpha == 1.0 and sin_alpha == 0.0:
        return frame
    return (x, cos_alpha * y + sin_alpha * z, cos_alpha * z - sin_alpha * y, p + length * x)


def homogeneous(rotation, position) -> np.ndarray:
    """Poses (..., 4, 4) from rotations (..., 3, 3) and positions (..., 3) (m).

    >>> homogeneous(np.eye(3), [1.0, 2.0, 3.0])[:3, 3].tolist()
    [1.0, 2.0, 3.0]
    """
    rotation, position = np.asarray(rotation, dtype=float), np.asarray(position, dtype=float)
    out = np.zeros(rotation.shape[:-2] + (4, 4))
    out[..., :3, :3] = rotation
    out[..., :3, 3] = position
    out[..., 3, 3] = 1.0
    return out


def rigid_inverse(transform) -> np.ndarray:
    """The inverse ``[R^T, -R^T p; 0, 1]`` of one rigid transform (4x4).

    >>> pose = screw_z(0.3, 0.2) @ screw_x(0.5, 0.0, 1.0)
    >>> bool(np.allclose(rigid_inverse(pose) @ pose, np.eye(4), atol=1e-15))
    True
    """
    transform = np.asarray(transform, dtype=float)
    out = np.eye(4)
    out[:3, :3] = transform[:3, :3].T
    out[:3, 3] = -transform[:3, :3].T @ transform[:3, 3]
    return out


def point_in_frame(frame, point) -> np.ndarray:
    """Coordinates (3,) in the frame ``frame`` (4x4) of the point ``point`` (3,), both in one
    outer frame: ``R^T (point - p)``.

    >>> point_in_frame(screw_z(np.pi / 2, 1.0), [1.0, 0.0, 1.0]).round(12).tolist()
    [0.0, -1.0, 0.0]
    """
    frame = np.asarray(frame, dtype=float)
    return frame[:3, :3].T @ (np.asarray(point, dtype=float) - frame[:3, 3])


# ----- rotations and pose errors -----------------------------------------------------------


def rotation_vector(rotation) -> np.ndarray:
    """The rotation vector ``theta u`` (rad) of rotation matrices (..., 3, 3): shape (..., 3).

    The logarithm of SO(3), with ``0 <= theta <= pi``. Near 0 it is the skew part of ``R``
    (``theta / sin(theta)`` scaled); near pi, where the skew part vanishes and carries no
    axis, the axis comes from the symmetric part ``(R + R^T)/2 - cos(theta) I = (1 - cos
    theta) u u^T``. A half turn about z:

    >>> np.round(rotation_vector([[-1, 0, 0], [0, -1, 0], [0, 0, 1]]), 6)
    array([0.      , 0.      , 3.141593])
    >>> np.round(rotation_vector([[0, -1, 0], [1, 0, 0], [0, 0, 1]]), 6)
    array([0.      , 0.      , 1.570796])
    """
    r = np.asarray(rotation, dtype=float)
    if r.shape == (3, 3):
        return _rotation_vector_one(r)
    skew = 0.5 * np.stack([r[..., 2, 1] - r[..., 1, 2], r[..., 0, 2] - r[..., 2, 0],
                           r[..., 1, 0] - r[..., 0, 1]], axis=-1)
    sin = np.linalg.norm(skew, axis=-1)
    cos = np.clip(0.5 * (np.trace(r, axis1=-2, axis2=-1) - 1.0), -1.0, 1.0)
    theta = np.arctan2(sin, cos)
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(sin > ZERO, theta / np.where(sin > 0, sin, 1.0), 1.0)
    out = skew * scale[..., None]
    near_pi = cos < -0.99
    if np.any(near_pi):
        rs = r[near_pi]
        sym = 0.5 * (rs + np.swapaxes(rs, -1, -2)) - cos[near_pi][:, None, None] * np.eye(3)
        column = np.argmax(np.diagonal(sym, axis1=-2, axis2=-1), axis=-1)
        axis = sym[np.arange(rs.shape[0]), :, column]
        axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
        sign = np.sign(np.sum(axis * skew[near_pi], axis=-1))
        sign[sign == 0] = 1.0
        out[near_pi] = axis * (sign * theta[near_pi])[:, None]
    return out


def _rotation_vector_one(r: np.ndarray) -> np.ndarray:
    """:func:`rotation_vector` of one (3, 3) rotation, in scalar arithmetic (fast)."""
    x, y, z = (0.5 * (r[2, 1] - r[1, 2]), 0.5 * (r[0, 2] - r[2, 0]), 0.5 * (r[1, 0] - r[0, 1]))
    sin = math.sqrt(x * x + y * y + z * z)
    cos = min(1.0, max(-1.0, 0.5 * (r[0, 0] + r[1, 1] + r[2, 2] - 1.0)))
    theta = math.atan2(sin, cos)
    if cos >= -0.99:
        scale = theta / sin if sin > ZERO else 1.0
        return np.array([x * scale, y * scale, z * scale])
    return rotation_vector(r[None])[0]


def pose_error(current, target) -> np.ndarray:
    """``[p_t - p_c; theta u]`` (m; rad), shape (..., 6): the base-frame twist (for 1 s) that
    carries the pose ``current`` to ``target`` (both (..., 4, 4)); ``theta u`` is the rotation
    vector of ``R_t R_c^T`` (:func:`rotation_vector`, so a half turn reads pi, not 0).

    >>> half_turn = np.diag([-1.0, -1.0, 1.0, 1.0])
    >>> np.round(pose_error(np.eye(4), half_turn), 6)
    array([0.      , 0.      , 0.      , 0.      , 0.      , 3.141593])
    """
    current, target = np.asarray(current, dtype=float), np.asarray(target, dtype=float)
    if current.shape == target.shape == (4, 4):
        out = np.empty(6)
        out[:3] = target[:3, 3] - current[:3, 3]
        out[3:] = _rotation_vector_one(target[:3, :3] @ current[:3, :3].T)
        return out
    rotation = target[..., :3, :3] @ np.swapaxes(current[..., :3, :3], -1, -2)
    position = target[..., :3, 3] - current[..., :3, 3]
    position, orientation = np.broadcast_arrays(position, rotation_vector(rotation))
    return np.concatenate([position, orientation], axis=-1)


def pose_deviation(current, target) -> tuple[np.ndarray, np.ndarray]:
    """How far the poses ``current`` are from ``target`` (both (..., 4, 4), broadcast):
    ``(position, rotation)``, each of shape (...).

    ``position`` is the largest coordinate difference of the origins (m), ``rotation`` the
    largest difference of the rotation-matrix entries (dimensionless). The closed-form IK
    accepts a solution when both are within :data:`dhkin.tolerances.IK_POSE` (its compiled
    twin is :func:`dhkin.ik.finish.fk_error`), and :func:`dhkin.ik.numeric.numeric_ik` stops
    on them.

    >>> shifted = np.eye(4); shifted[1, 3] = -0.25
    >>> [float(v) for v in pose_deviation(shifted, np.eye(4))]
    [0.25, 0.0]
    """
    diff = np.asarray(current, dtype=float) - np.asarray(target, dtype=float)
    return (np.abs(diff[..., :3, 3]).max(axis=-1),
            np.abs(diff[..., :3, :3]).max(axis=(-1, -2)))


# ----- angles, lines, twists --------------------------------------------------------------


def wrap_to_pi(angle):
    """Angles (rad, any shape) wrapped into ``[-pi, pi)``: ``x - 2 pi floor((x + pi) / 2 pi)``.

    The difference of two angles wrapped this way is their signed distance on the circle.

    >>> float(wrap_to_pi(3 * np.pi / 2)), float(wrap_to_pi(np.pi))
    (-1.5707963267948966, -3.141592653589793)
    """
    angle = np.asarray(angle, dtype=float)
    return angle - 2.0 * np.pi * np.floor((angle + np.pi) / (2.0 * np.pi))


def nearest_point_to_lines(points, directions) -> tuple[np.ndarray, float]:
    """The point nearest (least squares) to the lines ``points[i] + t directions[i]``.

    ``points`` and ``directions`` are (k, 3) (metres; directions of any non-zero length).
    Minimising ``sum |(I - u_i u_i^T)(x - o_i)|^2`` gives the normal equations
    ``sum (I - u_i u_i^T) x = sum (I - u_i u_i^T) o_i``. Returns the point and its largest
    distance from the lines (m): 0 when the lines meet. Raises ValueError when the lines
    are all parallel (no unique point).

    >>> point, miss = nearest_point_to_lines([[0, 0, 0], [1, 0, 0]], [[1, 0, 0], [0, 1, 0]])
    >>> np.round(point, 12).tolist(), round(miss, 12)
    ([1.0, 0.0, 0.0], 0.0)
    """
    points = np.asarray(points, dtype=float)
    directions = np.asarray(directions, dtype=float)
    directions = directions / np.linalg.norm(directions, axis=-1, keepdims=True)
    projectors = np.eye(3) - directions[:, :, None] * directions[:, None, :]
    system = projectors.sum(axis=0)
    sigma = np.linalg.svd(system, compute_uv=False)
    if not sigma[-1] > ZERO * sigma[0]:     # condition number over 1 / ZERO
        raise ValueError("the lines are parallel: no single nearest point")
    point = np.linalg.solve(system, np.einsum("kij,kj->i", projectors, points))
    miss = np.linalg.norm(np.einsum("kij,kj->ki", projectors, point - points), axis=-1)
    return point, float(miss.max())


def shift_reference_point(jacobian, offset) -> np.ndarray:
    """The Jacobian (or twist) of the same body for a reference point moved by ``offset``.

    A rigid body with angular velocity ``omega`` moves the point ``p + r`` at
    ``v' = v + omega x r``; the angular rows are unchanged. ``jacobian`` is (..., 6, n)
    (or a twist (..., 6, 1)), ``offset`` the vector ``r`` (..., 3) from the old point to the
    new one, metres, base frame. Returns a new array.

    >>> twist = np.array([[0.0], [0.0], [0.0], [0.0], [0.0], [1.0]])   # turning about z
    >>> shift_reference_point(twist, [1.0, 0.0, 0.0])[:3, 0].tolist()
    [0.0, 1.0, 0.0]
    """
    jac = np.array(jacobian, dtype=float)
    r = np.asarray(offset, dtype=float)
    omega = np.swapaxes(jac[..., 3:, :], -1, -2)
    jac[..., :3, :] += np.swapaxes(np.cross(omega, r[..., None, :]), -1, -2)
    return jac


def sign_normalised(vector) -> np.ndarray:
    """A singular vector with the sign fixed: its entry of largest magnitude is positive.

    Singular vectors are defined up to sign; fixing it this way makes results and printed
    lost motions reproducible. ``vector`` (..., k).

    >>> sign_normalised([0.1, -0.9, 0.3]).tolist()
    [-0.1, 0.9, -0.3]
    """
    v = np.asarray(vector, dtype=float)
    index = np.argmax(np.abs(v), axis=-1)
    largest = np.take_along_axis(v, index[..., None], axis=-1)
    sign = np.where(largest < 0, -1.0, 1.0)
    return v * sign
