"""The closed-form IK as users call it: :func:`solve`, :func:`solve_batch`, the solver object
:class:`ClosedFormIK` (cached per robot by :func:`closed_form_ik`), the ways an arm is
covered (:func:`closed_forms`) and the check of a solution (:func:`pose_errors`).

Conventions: ``q`` in radians, target poses 4x4 in metres in the world frame (exactly what
:meth:`dhkin.Robot.fk` returns, base and tool included), locks
``{joint number (1-based): value (rad)}``. A solve is one call of the structure's compiled
kernel entry (``solve_poses`` of :mod:`dhkin.ik.spherical`, :mod:`~dhkin.ik.offset`,
:mod:`~dhkin.ik.parallel` or :mod:`~dhkin.ik.swivel`): per target, its pose kernel finds the
candidates and :func:`dhkin.ik.finish.keep_pose` keeps the solutions. ``method="numeric"``
runs :func:`dhkin.ik.numeric.numeric_solve` instead.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..measures import numerical_rank
from ..model.cache import per_table
from ..robot import Robot
from ..spatial import pose_deviation
from .finish import MAX_SOLUTIONS
from .flags import COUNT, is_singular
from .numeric import numeric_solve
from .offset import solve_poses as solve_offset_wrist
from .parallel import solve_poses as solve_three_parallel
from .results import IKBatch, IKResult, notes
from .spherical import solve_poses as solve_spherical_wrist
from .structure import (
    NUMERIC_HINT,
    SIX_JOINT_FORMS,
    OffsetWrist,
    SphericalWrist,
    Swivel,
    ThreeParallel,
    detect,
    free_chain,
)
from .swivel import solve_poses as solve_swivel
from .targets import check_lock, check_poses

__all__ = ["ClosedFormIK", "closed_form_ik", "solve", "solve_batch", "ClosedForm",
           "closed_forms", "LOCK_PROBE", "pose_errors", "METHODS"]

#: The values of ``method`` that :func:`solve` takes: None (the closed form that fits),
#: one closed form by name, or ``"numeric"`` (:func:`dhkin.ik.numeric.numeric_solve`).
METHODS = (None, *SIX_JOINT_FORMS, "numeric")


#: The kernel entry of each structure.
_KERNELS = {SphericalWrist: solve_spherical_wrist, OffsetWrist: solve_offset_wrist,
            ThreeParallel: solve_three_parallel, Swivel: solve_swivel}


class ClosedFormIK:
    """The closed-form IK of one robot (and lock), analysed once and reused.

    Construction checks the lock and the structure (raising ValueError with the reason when
    the arm is not covered) and precomputes the constants; :meth:`solve` and
    :meth:`solve_batch` then run the compiled kernels. Use :func:`closed_form_ik` to get a
    cached instance.

    Parameters
    ----------
    robot : Robot
        A revolute arm in either DH convention.
    lock : dict {joint number (1-based): value (rad)}, optional
        Joints held fixed; the rest must form a covered 6R arm.
    swivel : bool
        Solve a 7R arm by the swivel angle (the arm needs a spherical shoulder and wrist).
    method : str, optional
        One six-joint closed form by name (``"spherical-wrist"``, ``"offset-wrist"``,
        ``"three-parallel"``) instead of the first that fits: an arm of two forms (a Puma
        560 is also an offset-wrist arm) can be solved by either.

    Attributes: ``robot`` (the robot it was built for, or an equal table: solvers are
    cached per table), ``arm`` (the robot's name), ``lock`` (the checked dict), ``swivel``,
    ``chain`` (the :class:`~dhkin.ik.structure.FreeChain` with the locked joints merged),
    ``structure`` (its :class:`~dhkin.ik.structure.SphericalWrist`, ``ThreeParallel`` or
    ``Swivel`` constants), ``method`` (``structure.method``), ``joint_numbers`` (1-based
    numbers of the free joints) and ``names`` (the robot's joint names).
    """

    def __init__(self, robot: Robot, lock: dict | None = None, swivel: bool = False,
                 method: str | None = None):
        self.robot = robot
        self.arm = robot.name
        self.lock = check_lock(lock, robot.n, robot.name)
        self.chain = free_chain(robot, self.lock)
        self.swivel = bool(swivel)
        n, m = robot.n, self.chain.m
        if self.swivel:
            if self.lock:
                raise ValueError("give either lock or swivel, not both")
            if m != 7:
                raise ValueError(f"{robot.name} has {n} joints: the swivel angle is the "
                                 "self-motion parameter of a 7-joint arm")
            try:
                self.structure = detect(self.chain, swivel=True)
            except ValueError as error:
                raise ValueError(f"{robot.name}: no closed-form swivel IK for this arm "
                                 f"({error}){NUMERIC_HINT}") from None
        elif m == 7:
            raise ValueError(f"{robot.name} is redundant (7 joints): give lock={{joint: "
                             "value} to fix one joint, swivel=angle (rad) to choose the "
                             'self-motion, or method="numeric" for a sample of it')
        elif m != 6:
            raise ValueError(f"{robot.name}: closed-form IK needs 6 free joints, got {m} "
                             f"({n} joints, {len(self.lock)} locked){NUMERIC_HINT}")
        else:
            try:
                self.structure = detect(self.chain, False, method)
            except ValueError as error:
                hint = NUMERIC_HINT if method is None else ""
                form = "closed-form IK" if method is None else f"{method} closed form"
                raise ValueError(f"{robot.name}: no {form} for this arm ({error}){hint}"
                                 ) from None
        self.method = self.structure.method
        self.joint_numbers = tuple(int(j) + 1 for j in self.chain.joints)
        self.names = tuple(robot.joint_names)
        # the kernel's arguments, unpacked from the named constants here and only here
        fixed = np.full(n, np.nan)
        for k, v in self.lock.items():
            fixed[k - 1] = v
        limits = np.asarray(robot.limits, dtype=float)
        joints = np.ascontiguousarray(np.stack([limits[:, 0], limits[:, 1], fixed]))
        self._kernel = _KERNELS[type(self.structure)]
        self._arguments = (self.chain.kernel_arguments() + self.structure.kernel_arguments()
                           + (self.chain.joints, joints))
        self._check = robot.chain.kernel_arguments()

    def solve_batch(self, poses, swivel=None, within_limits: bool = False) -> IKBatch:
        """Solve N poses at once: ``poses`` (N, 4, 4) -> :class:`IKBatch`.

        ``swivel``: a scalar or (N,) array of swivel angles (rad), only for the swivel
        method.
        """
        poses = check_poses(poses)
        q, info, viol, state = self._arrays(poses, swivel, within_limits)
        masks = state[:, COUNT + 1:]
        singular = is_singular(masks[:, 0], masks[:, 1], masks[:, 2], masks[:, 3])
        return IKBatch(q, state[:, COUNT].copy(), singular, viol, info[:, :, :2],
                       info[:, :, 2].astype(np.int64), masks, self.method,
                       self.joint_numbers, self.names)

    def solve(self, pose, swivel=None, within_limits: bool = False) -> IKResult:
        """Every solution for one pose (4x4, metres): an :class:`IKResult`."""
        poses = check_poses(pose)
        if poses.shape[0] != 1:
            raise ValueError(f"expected one 4x4 pose, got shape {np.shape(pose)}")
        q, info, viol, state = self._arrays(poses, swivel, within_limits)
        k = int(state[0, COUNT])
        masks = state[0, COUNT + 1:].tolist()
        found = notes(masks, self.joint_numbers, self.names) if any(masks) else ()
        return IKResult(q[0, :k], bool(is_singular(*masks)), viol[0, :k], found,
                        info[0, :k, :2], info[0, :k, 2].astype(np.int64), self.method)

    def _swivels(self, count: int, swivel) -> np.ndarray | None:
        """The swivel angles (N,) for the swivel method, or None; ValueError when misused."""
        if self.swivel:
            if swivel is None:
                raise ValueError(f"{self.arm}: give the swivel angle (rad)")
            psi = np.array(np.broadcast_to(np.asarray(swivel, dtype=float), (count,)))
            if not np.all(np.isfinite(psi)):
                raise ValueError("swivel angle must be finite (rad)")
            return psi
        if swivel is not None:
            raise ValueError(f"swivel applies to 7-joint arms solved by the swivel angle; "
                             f"{self.arm} is solved by the {self.method} method")
        return None

    def _arrays(self, poses, swivel, within_limits):
        """Run the kernel: solutions (N, 8, n), info (N, 8, 3), violations, state (N, 5)."""
        count, n = poses.shape[0], len(self.names)
        psi = self._swivels(count, swivel)
        out_q = np.empty((count, MAX_SOLUTIONS, n))
        out_info = np.empty((count, MAX_SOLUTIONS, 3))
        out_viol = np.empty((count, MAX_SOLUTIONS, n), dtype=np.bool_)
        state = np.empty((count, 5), dtype=np.int64)
        targets = (poses,) if psi is None else (poses, psi)
        self._kernel(*targets, *self._arguments, bool(within_limits), *self._check, out_q,
                     out_info, out_viol, state)
        return out_q, out_info, out_viol, state


@per_table(maxsize=64)
def _solver(robot: Robot, lock: tuple, swivel: bool, method: str | None) -> ClosedFormIK:
    """The :class:`ClosedFormIK` of ``robot`` for a checked lock as sorted ``(joint, value)``
    pairs, cached by :func:`dhkin.model.cache.per_table`."""
    return ClosedFormIK(robot, dict(lock), swivel, method)


def _check_method(method, closed_only: bool = False) -> None:
    """ValueError unless ``method`` is one of :data:`METHODS` (``"numeric"`` excluded with
    ``closed_only``)."""
    allowed = METHODS[:-1] if closed_only else METHODS
    if isinstance(method, str) and method in allowed or method is None:
        return
    names = ", ".join(repr(m) for m in allowed)
    raise ValueError(f"method must be one of {names}, got {method!r}")


def closed_form_ik(robot: Robot, lock: dict | None = None, swivel: bool = False,
                   method: str | None = None) -> ClosedFormIK:
    """A cached :class:`ClosedFormIK` for ``robot`` (and ``lock``/``swivel``/``method``).

    The lock is checked here (once per call); the cache key is the table, the checked lock
    and the method. An arm that is not covered raises ValueError on every call (nothing is
    cached).
    """
    _check_method(method, closed_only=True)
    checked = check_lock(lock, robot.n, robot.name)
    return _solver(robot, tuple(sorted(checked.items())), bool(swivel), method)


def solve(robot: Robot, pose, lock: dict | None = None, swivel: float | None = None,
          within_limits: bool = False, method: str | None = None) -> IKResult:
    """Every closed-form solution ``q`` (radians) with ``robot.fk(q) = pose``, or (with
    ``method="numeric"``) the solutions a numeric search finds.

    Parameters
    ----------
    robot : Robot
    pose : array_like, shape (4, 4)
        Target flange pose in the world frame (metres), as :meth:`Robot.fk` gives it.
    lock : dict, optional
        ``{joint number (1-based): value (rad)}``: joints held fixed (a 7-joint arm with one
        locked joint becomes a 6R arm).
    swivel : float, optional
        Swivel angle (rad) of the elbow about the shoulder-wrist line, for a 7-joint arm
        (see :func:`swivel_angle`).
    within_limits : bool
        Keep only solutions inside the joint limits (after 2 pi wrapping).
    method : str, optional
        None: the closed form that fits the arm; a closed form by name (see
        :class:`ClosedFormIK`); ``"numeric"``: :func:`dhkin.ik.numeric.numeric_solve` with
        its default starts and seed, for arms with no closed form (any arm; no
        ``lock`` or ``swivel``), whose set of solutions may be incomplete.

    Returns
    -------
    IKResult
        ``solutions`` (k, n), ``singular``, ``violations`` (k, n), ``notes``, ...

    Raises ValueError for arms not covered (with the reason, and the hint to use
    ``method="numeric"``), bad locks, methods and non-rigid poses.
    """
    _check_method(method)
    if method == "numeric":
        if lock is not None or swivel is not None:
            raise ValueError('method="numeric" solves the whole arm: give no lock or swivel')
        return numeric_solve(robot, pose, within_limits=within_limits)
    solver = closed_form_ik(robot, lock, swivel is not None, method)
    return solver.solve(pose, swivel, within_limits)


def solve_batch(robot: Robot, poses, lock: dict | None = None, swivel=None,
                within_limits: bool = False, method: str | None = None) -> IKBatch:
    """:func:`solve` for N poses ``(N, 4, 4)`` at once (``swivel`` scalar or (N,)), by a
    closed form (``method`` None or a closed form's name; the numeric search is one pose at
    a time, :func:`solve`)."""
    if method == "numeric":
        raise ValueError('solve_batch is the closed form; method="numeric" solves one pose at '
                         "a time (dhkin.ik.solve)")
    solver = closed_form_ik(robot, lock, swivel is not None, method)
    return solver.solve_batch(poses, swivel, within_limits)


# ----- which arms are covered, and how -------------------------------------------------------

#: The value (rad) at which :func:`closed_forms` holds a joint to find out whether locking it
#: leaves a covered arm: a generic angle, since special ones (0, pi/2) can line two axes up.
LOCK_PROBE = 0.4


@dataclass(frozen=True)
class ClosedForm:
    """One way the closed form solves an arm: its ``method`` (``"spherical-wrist"``,
    ``"offset-wrist"``, ``"three-parallel"`` or ``"swivel"``), the 1-based joint
    ``lock_joint`` held fixed (or None) and whether the self-motion is fixed by the
    ``swivel`` angle."""

    method: str
    lock_joint: int | None = None
    swivel: bool = False

    @property
    def lock(self) -> dict[int, float] | None:
        """The lock ``{lock_joint: LOCK_PROBE}`` the form was found with, or None."""
        return None if self.lock_joint is None else {self.lock_joint: LOCK_PROBE}

    @property
    def label(self) -> str:
        """``""``, ``"lock q3"`` or ``"swivel"``: how the form reads after the arm's name."""
        if self.lock_joint is not None:
            return f"lock q{self.lock_joint}"
        return "swivel" if self.swivel else ""


def _full_rank(robot: Robot, joint: int | None) -> bool:
    """Whether the free joints (all but ``joint``) move the flange in all six directions at
    a generic configuration (rank 6, :func:`dhkin.measures.numerical_rank`)."""
    q = LOCK_PROBE * np.arange(1.0, robot.n + 1.0)
    jac = robot.jacobian(q)
    if joint is not None:
        jac = np.delete(jac, joint - 1, axis=1)
    sigma = np.linalg.svd(jac, compute_uv=False)
    return numerical_rank(sigma) == 6


def closed_forms(robot: Robot) -> tuple[ClosedForm, ...]:
    """Every way the closed form covers ``robot``, found by the structure detection.

    A 6-joint arm: itself, if one structure fits. A 7-joint arm: each joint whose locking (at
    :data:`LOCK_PROBE`) leaves a covered 6R arm, then the swivel angle if the arm has a
    spherical shoulder and wrist. A form counts only when its free joints reach a 6-D set of
    poses (full rank at a generic configuration): the WAM-7 with its elbow (joint 4) locked
    has a spherical shoulder and wrist left, which the spherical-wrist solver accepts, but
    every target of it is singular (a turn about the shoulder-wrist line remains). Other
    arms: none. The one list of covered arms: the tests and the IK benchmark run it over the
    shipped and the published arms.

    >>> from dhkin import load_robot
    >>> [form.label or form.method for form in closed_forms(load_robot("ur5"))]
    ['three-parallel']
    >>> [form.label for form in closed_forms(load_robot("wam7"))]
    ['lock q1', 'lock q2', 'lock q3', 'swivel']
    """
    if robot.n == 6:
        options = [(None, False)]
    elif robot.n == 7:
        options = [(joint, False) for joint in range(1, 8)] + [(None, True)]
    else:
        return ()
    forms = []
    for joint, swivel in options:
        lock = None if joint is None else {joint: LOCK_PROBE}
        try:
            method = closed_form_ik(robot, lock, swivel).method
        except ValueError:
            continue
        if _full_rank(robot, joint):
            forms.append(ClosedForm(method, joint, swivel))
    return tuple(forms)


# ----- the check of a solution ---------------------------------------------------------------


def pose_errors(robot: Robot, q, pose) -> tuple[np.ndarray, np.ndarray]:
    """How far ``robot.fk(q)`` is from ``pose``: the position error (m, largest coordinate)
    and the largest rotation-entry error, two arrays of shape (...).

    ``q`` (..., n) radians, ``pose`` (4, 4) or broadcastable. The IK's acceptance test
    (:data:`dhkin.tolerances.IK_POSE` on both), written as :func:`dhkin.spatial.pose_deviation`
    of :meth:`dhkin.Robot.fk`.
    """
    return pose_deviation(robot.fk(q), pose)
