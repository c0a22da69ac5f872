r"""Sampled singular sets: :func:`sampled_singularities`, the analysis without exact factoring.

``analyse(robot, method="numeric")`` (CLI ``dhkin singularities ROBOT --numeric``) for arms
whose exact analysis is too slow. Conventions: configurations (n,) in radians,
``*_deg`` fields in degrees; J the task rows (``r`` of ``vx, vy, vz, wx, wy, wz``) of the
base-frame flange Jacobian, ``r x n``; it loses rank when its smallest singular value
``sigma_min`` (of ``min(r, n)``) is zero.

The method
----------
From :data:`NUMERIC_STARTS` random configurations inside the joint limits (one generator,
seeded: the result is reproducible) :func:`descend` takes Levenberg-Marquardt steps on a
smooth system whose zeros are the rank-deficient configurations (``M(q) x = 0`` for a unit
``x``, ``M`` the task matrix turned tall; ``sigma_min`` itself is not smooth at its zero)
until its residual is below :data:`~dhkin.tolerances.DESCENT_SINGULAR`. Each end point
with ``sigma_min`` below
:data:`~dhkin.tolerances.SEARCH_SINGULAR` is a singular configuration, verified by the SVD
there; it is classed with the geometric rules of :func:`dhkin.singularities.classify.classify`
(wrist, elbow, shoulder or other, and the sentence saying why), and the configurations with
the same class and sentence form one group (:class:`SampledSet`). The lost motion (left
singular vector, task rows) and the null motion (right singular vector, joints) are those of
the group's best configuration.

This finds the singular sets that attract descents from random starts; a set of small
measure, or one reached from few starts, can be missed: the groups are a sample, not a
proof (the exact analysis is).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..robot import Robot
from ..spatial import sign_normalised
from ..tolerances import DESCENT_SINGULAR, SEARCH_SINGULAR
from .budget import Budget
from .classify import classify, generic_wrist_pairs
from .exact import TASK_ROWS
from .solve import Sampler

__all__ = ["descend", "sampled_singularities", "SampledSet", "NumericAnalysis",
           "numeric_text", "NUMERIC_STARTS", "NUMERIC_STEPS", "INCOMPLETE_NOTE"]

#: How many random starts :func:`sampled_singularities` descends from.
NUMERIC_STARTS = 48
#: The most Newton steps of one descent.
NUMERIC_STEPS = 80
#: The central-difference step (rad or m) of the derivative of the task matrix.
DESCENT_STEP = 1e-6
#: A descent stops when its Levenberg-Marquardt damping grows beyond this (it has stalled:
#: no step, however short, lowers the residual).
DESCENT_MAX_DAMPING = 1e8
#: The least Levenberg-Marquardt damping (relative to the normal matrix; not a tolerance).
DESCENT_MIN_DAMPING = 1e-12

#: The note of every numeric result.
INCOMPLETE_NOTE = ("numeric (sampled) analysis: singular configurations found by descents of "
                   "the smallest singular value from seeded random starts; each is verified "
                   "by the SVD, but a singular set can be missed (the exact analysis, without "
                   "--numeric, is complete)")


def _sigma_mins(robot: Robot, rows: list[int], q: np.ndarray) -> np.ndarray:
    """The smallest singular value of the task rows at each configuration of ``q`` (N, n)."""
    return np.linalg.svd(robot.jacobian(q)[:, rows], compute_uv=False)[:, -1]


def _short_side(jac: np.ndarray) -> np.ndarray:
    """The task matrices ``jac`` (N, r, n) turned so that they are tall, (N, m, p) with
    ``m >= p``: ``J^T`` when there are at most as many rows as joints, else ``J``. Either
    loses rank exactly when some unit ``x`` (p,) has ``M x = 0``."""
    return np.swapaxes(jac, 1, 2) if jac.shape[1] <= jac.shape[2] else jac


def descend(sampler: Sampler, starts, steps: int = 60,
            check: Callable[[], None] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Levenberg-Marquardt steps towards a rank-deficient configuration of the task rows of
    ``sampler`` from each configuration of ``starts`` (N, n), all at once, kept inside the
    joint limits. Returns ``(q, sigma_min)``, (N, n) and (N,): where each descent ended
    (below :data:`~dhkin.tolerances.DESCENT_SINGULAR`, or stalled, or after ``steps``), and
    the smallest singular value of the task rows there (the SVD).

    ``sigma_min`` itself is not smooth at its zero (it behaves like a distance, a cone), so
    the descent works on a smooth system instead: with ``M`` the task matrix turned tall
    (``J^T`` for a wide task), find ``q`` and a unit ``x`` with
    ``M(q) x = 0``; the residual ``[M(q) x; (x.x - 1)/2]`` is smooth in ``(q, x)`` and its
    norm squared is at least ``sigma_min^2`` (equal at the best ``x``). ``x`` starts as the
    singular vector of the smallest singular value; the derivative of ``M`` by central
    differences (step ``DESCENT_STEP``). ``check()`` (optional) is called before each
    step; it may raise to stop."""
    robot, rows = sampler.robot, list(sampler.rows)
    q = np.array(starts, dtype=float).reshape(-1, robot.n)
    n = robot.n
    tall = _short_side(robot.jacobian(q)[:, rows])
    x = np.linalg.svd(tall)[2][:, -1, :]                       # (N, p)
    damping = np.full(len(q), 1e-3)
    active = np.ones(len(q), dtype=bool)

    def residual(matrix, x):
        return np.concatenate([np.einsum("imp,ip->im", matrix, x),
                               0.5 * (np.einsum("ip,ip->i", x, x) - 1)[:, None]], axis=1)

    cost = np.einsum("ij,ij->i", *(2 * [residual(tall, x)]))
    for _ in range(steps):
        moving = np.flatnonzero(active)
        if not moving.size:
            break
        if check:
            check()
        here, h = q[moving], DESCENT_STEP
        shifted = np.concatenate([here[:, None, :] + h * np.eye(n),
                                  here[:, None, :] - h * np.eye(n)], axis=1).reshape(-1, n)
        around = _short_side(robot.jacobian(shifted)[:, rows]).reshape(
            len(moving), 2, n, *tall.shape[1:])
        slope = (around[:, 0] - around[:, 1]) / (2 * h)     # (k, n, m, p): dM/dq_i
        matrix, xm = tall[moving], x[moving]
        m, p = matrix.shape[1:]
        a = np.zeros((len(moving), m + 1, n + p))
        a[:, :m, :n] = np.einsum("kimp,kp->kmi", slope, xm)
        a[:, :m, n:] = matrix
        a[:, m, n:] = xm
        r = residual(matrix, xm)
        normal = np.einsum("kai,kaj->kij", a, a)
        gradient = np.einsum("kai,ka->ki", a, r)
        lift = damping[moving, None, None] * (np.eye(n + p) + np.einsum(
            "kii->ki", normal)[:, :, None] * np.eye(n + p))
        step = -np.einsum("kij,kj->ki", np.linalg.pinv(normal + lift), gradient)
        trial_q = np.clip(here + step[:, :n], sampler.lower, sampler.upper)
        trial_x = xm + step[:, n:]
        trial_tall = _short_side(robot.jacobian(trial_q)[:, rows])
        trial_cost = np.einsum("ij,ij->i", *(2 * [residual(trial_tall, trial_x)]))
        better = trial_cost < cost[moving]
        index = moving[better]
        q[index], x[index], tall[index] = trial_q[better], trial_x[better], trial_tall[better]
        cost[index] = trial_cost[better]
        damping[moving] = np.where(better, np.maximum(damping[moving] / 3, DESCENT_MIN_DAMPING),
                                   damping[moving] * 4)
        active[moving] = ((np.sqrt(cost[moving]) >= DESCENT_SINGULAR)
                          & (damping[moving] < DESCENT_MAX_DAMPING))
    return q, _sigma_mins(robot, rows, q)


@dataclass(frozen=True)
class SampledSet:
    """One group of sampled singular configurations with the same class and sentence.

    ``configurations_deg`` (degrees; metres for prismatic joints) and ``sigma_min`` (one
    each, the SVD check), best first; ``rank_drop`` (singular values below
    :data:`~dhkin.tolerances.SEARCH_SINGULAR`), ``lost_motion`` (unit, in the task rows)
    and ``null_motion`` (unit, one entry per joint; None for a task with fewer rows than
    joints, which has null motions everywhere) at the best configuration;
    ``null_joints`` the joints (1-based) taking part in the null motion.
    """

    kind: str
    description: str
    configurations_deg: tuple[tuple[float, ...], ...]
    sigma_min: tuple[float, ...]
    rank_drop: int
    lost_motion: tuple[float, ...]
    null_motion: tuple[float, ...] | None
    null_joints: tuple[int, ...]

    def to_json(self) -> dict:
        """The JSON form (plain numbers, lists and strings)."""
        return {"kind": self.kind, "description": self.description,
                "count": len(self.configurations_deg),
                "max_sigma_min": max(self.sigma_min), "rank_drop": self.rank_drop,
                "lost_motion": list(self.lost_motion),
                "null_motion": None if self.null_motion is None else list(self.null_motion),
                "null_joints": list(self.null_joints),
                "configurations_deg": [list(q) for q in self.configurations_deg],
                "sigma_min": list(self.sigma_min)}


@dataclass(frozen=True)
class NumericAnalysis:
    """The result of :func:`sampled_singularities`: the arm, the reference point and task
    rows, the seed, how many descents ran and how many ended singular, the groups
    (:class:`SampledSet`, most configurations first), the notes and the seconds taken."""

    robot: Robot
    point: str
    task: tuple[str, ...]
    seed: int
    descents: int
    singular: int
    sets: tuple[SampledSet, ...]
    notes: tuple[str, ...]
    seconds: float
    method: str = "numeric"

    def to_json(self) -> dict:
        """The JSON form: ``method`` is ``"numeric"``; ``sets`` the groups; ``complete``
        is false (a sampled set may be missed)."""
        return {"method": self.method, "complete": False, "robot": self.robot.name,
                "joints": self.robot.n, "point": self.point, "task": list(self.task),
                "seed": self.seed, "descents": self.descents, "singular": self.singular,
                "sets": [s.to_json() for s in self.sets], "notes": list(self.notes),
                "seconds": self.seconds}


def _joint_values(robot: Robot, q) -> tuple[float, ...]:
    """``q`` (n,) for the JSON and the text: degrees for revolute joints, metres for
    prismatic ones, rounded to 9 decimals."""
    return tuple(round(float(x) if prismatic else math.degrees(x), 9)
                 for x, prismatic in zip(q, robot.prismatic, strict=True))


def _grouped(robot: Robot, sampler: Sampler, found: list) -> tuple[SampledSet, ...]:
    """The singular end points ``found`` (``(q, sigma)``) classed and grouped."""
    generic = generic_wrist_pairs(robot, sampler.random_configuration())
    groups: dict[tuple[str, str], list] = {}
    for q, sigma in sorted(found, key=lambda item: item[1]):
        named = classify(robot, q, generic, None, sampler.rows)
        groups.setdefault((named.kind, named.description), []).append((q, sigma, named))
    sets = []
    for (kind, description), members in groups.items():
        q, _, named = members[0]
        u, sigma, vt = sampler.singular_values(q)
        sets.append(SampledSet(
            kind=kind, description=description,
            configurations_deg=tuple(_joint_values(robot, m[0]) for m in members),
            sigma_min=tuple(m[1] for m in members),
            rank_drop=int(np.sum(sigma < SEARCH_SINGULAR)),
            lost_motion=tuple(round(float(x), 12) for x in sign_normalised(u[:, len(sigma) - 1])),
            # a wide task has generic null motions: the last one is not the singular one
            null_motion=(None if len(sampler.rows) < robot.n else
                         tuple(round(float(x), 12) for x in sign_normalised(vt[-1]))),
            null_joints=named.null_joints))
    return tuple(sorted(sets, key=lambda s: (-len(s.configurations_deg), s.kind)))


def sampled_singularities(robot: Robot, rows: tuple[int, ...], point: str = "flange",
                          seed: int = 0, budget: Budget | None = None,
                          starts: int = NUMERIC_STARTS) -> NumericAnalysis:
    """The sampled singular sets of the task rows ``rows`` (0..5) of ``robot`` (see the
    module docstring): ``starts`` descents, seeded by ``seed``, within ``budget`` (its time
    limit is checked at each step of the descents; default: no limit)."""
    budget = Budget() if budget is None else budget
    sampler = Sampler(robot, seed, rows)
    budget.stage(f"{starts} descents of the smallest singular value")
    ends, sigmas = descend(sampler, [sampler.random_configuration() for _ in range(starts)],
                           NUMERIC_STEPS, budget.check)
    found = [(q, float(sigma)) for q, sigma in zip(ends, sigmas, strict=True)
             if sigma < SEARCH_SINGULAR]
    budget.stage("classing the singular configurations")
    sets = _grouped(robot, sampler, found)
    notes = [INCOMPLETE_NOTE]
    if not found:
        notes.append(f"none of the {starts} descents reached a singular configuration: the "
                     "task rows may never lose rank, or only on a set the descents missed")
    return NumericAnalysis(robot=robot, point=point, task=tuple(TASK_ROWS[r] for r in rows),
                           seed=seed, descents=starts, singular=len(found), sets=sets,
                           notes=tuple(notes), seconds=budget.seconds)


def numeric_text(result: NumericAnalysis) -> str:
    """The text report of a :class:`NumericAnalysis` (degrees)."""
    robot = result.robot
    lines = [f"Sampled singularities of {robot.name} ({robot.n} joints; task "
             f"{', '.join(result.task)}; seed {result.seed})", ""]
    lines += [f"note: {note}" for note in result.notes]
    lines += ["", f"{result.singular} of {result.descents} descents reached a singular "
              f"configuration (sigma_min < {SEARCH_SINGULAR:g}); {len(result.sets)} "
              f"group{'s' if len(result.sets) != 1 else ''}:"]
    for k, group in enumerate(result.sets, 1):
        best = ", ".join(f"{x:.2f}" for x in group.configurations_deg[0])
        lines += [f"  {k}. {group.kind}: {group.description}",
                  f"     {len(group.configurations_deg)} configurations, sigma_min at most "
                  f"{max(group.sigma_min):.1e}, rank drop {group.rank_drop}",
                  f"     e.g. q = ({best}) deg" + (" (m for prismatic joints)"
                                                   if robot.prismatic.any() else "")]
    return "\n".join(lines) + f"\n\n({result.seconds:.2f} s)"
