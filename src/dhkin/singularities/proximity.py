r"""How far a configuration (or a path) is from each singularity, in joint degrees.

Thresholds on ``det J``, ``sigma_min`` or the manipulability are unitless and differ from
arm to arm. With the exact factors of :func:`dhkin.singularities.analyse`, the distance to
each singularity can be measured where it means something: in the joint space.

Conventions
-----------
``q`` has shape ``(..., n)`` in radians (revolute joints only). The distance from ``q`` to
the zero set ``Z = {q* : f(q*) = 0}`` of a factor ``f`` is

    ``D(q) = min over q* in Z of |wrap(q* - q)|``,

the Euclidean norm in joint space, every joint weighted equally, each difference wrapped
to ``[-pi, pi)`` (joint limits ignored; ``nearest_within_limits`` says whether the nearest
point respects them), reported in degrees. For a condition of a redundant arm (several
factors vanishing together) ``Z`` is the common zero set.

The pipeline, one module per step
---------------------------------
1. :mod:`~dhkin.singularities.compiled`: the singular sets of the analysis, compiled into
   numpy functions (values, gradients, Hessians).
2. :mod:`~dhkin.singularities.nearest`: the nearest point of each set, exact for a
   one-variable factor, by projection and Newton's method on the Lagrange conditions
   otherwise; a point counts when ``|f(q*)|`` is below
   :data:`dhkin.tolerances.ON_ZERO_SET`, and ``sigma_min(J(q*))`` is reported (about 1e-16
   at a true singularity).
3. :mod:`~dhkin.singularities.measure`: the measure of each class (shoulder reach and
   elbow stretch in metres, the wrist axes' angle in degrees), 0 on the singularity.
4. This module: :func:`distance` and :func:`path_distances`, which return frozen records
   with ``to_json()`` (the JSON of ``dhkin distance ROBOT --json``; ``inf`` and NaN as
   null).

The compiled sets and measure plans of an arm (:func:`distance_model`) are built once per
table object (:func:`dhkin.model.cache.per_table`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..kinematics import joint_axes
from ..measures import checked_q
from ..model.cache import per_table
from ..robot import Robot
from ..spatial import wrap_to_pi
from ..tolerances import ANGLE
from .analysis import analyse, default_task
from .compiled import CompiledSet, compile_set, singular_sets
from .exact import TASK_ROWS, task_rows
from .measure import MeasurePlan, evaluate_measure, no_measure_note, plan_measure
from .nearest import nearest

__all__ = ["JSON_KEYS", "Measure", "FactorDistance", "DistanceResult", "PathFactorDistance",
           "PathDistanceResult", "DistanceModel", "distance_model", "distance",
           "path_distances"]

#: What each key of the JSON of ``dhkin distance ROBOT --at ... --json`` and ``--path FILE
#: --json`` means (``a.b``: key ``b`` of the object under ``a``; ``a[]``: each entry of the
#: list ``a``), in order; the book's command-line page shows this table. A value of one
#: configuration is a number; along a path, a list with one entry per row.
JSON_KEYS = {
    "robot, task": "the arm's name and the task rows of J (of vx, vy, vz, wx, wy, wz)",
    "rows": "--path only: the number of configurations (rows of the path file)",
    "factors[]": "one entry per singular set: a non-constant factor of det J, or a "
                 "condition (several factors vanishing together) of a task that is not "
                 "square, in the order of dhkin singularities",
    "factors[].expression, equation": "the factor or condition as dhkin singularities prints "
                                      "it; the set as an equation ('expression = 0', or the "
                                      "condition itself)",
    "factors[].kind": "its class (shoulder, elbow, wrist, other; a condition's classes "
                      "joined by +)",
    "factors[].joint_distance_deg": "--at only: the distance to the nearest point of the "
                                    "set, degrees: the Euclidean norm of the wrapped joint "
                                    "differences, every joint weighted equally, limits "
                                    "ignored; null where no point of the set was found",
    "factors[].nearest_deg": "the nearest singular configuration, degrees in [-180, 180), "
                             "one per joint (null entries where none was found)",
    "factors[].nearest_within_limits": "whether that configuration is within the joint "
                                       "limits (false where none was found)",
    "factors[].measure": "the class measure, or null: name, value and unit (m for a reach "
                         "measure, the point's distance in metres; deg for the wrist axes' "
                         "angle), 0 on the singularity",
    "factors[].measure_note": "null, or when measure is null, why there is none",
    "factors[].residual": "the largest |f| of the set's factors at the nearest point "
                          "(dimensionless, the factors' own scale; --path: at the closest "
                          "row); null where no point was found",
    "factors[].sigma_min_nearest": "the smallest singular value of the task rows of J at "
                                   "the nearest point (the units of J: m/rad for the v "
                                   "rows, 1 for the omega rows; --path: at the closest "
                                   "row); null where no point was found",
    "factors[].profile_deg": "--path only: joint_distance_deg of each row, degrees",
    "factors[].closest": "--path only: row (from 0) and joint_distance_deg (degrees) of "
                         "the closest approach",
    "sigma_min": "the smallest singular value of the task rows of J at the given "
                 "configuration(s) (the units of J, as sigma_min_nearest)",
    "notes": "when the task has no singular set, the analysis' reasons (else empty)",
}


def _configurations(robot: Robot, q, argument: str) -> np.ndarray:
    """``q`` checked (:func:`dhkin.measures.checked_q`: numbers, shape (..., n), finite); a
    ``"path"`` must also be (N, n) with at least one row. One ValueError naming ``argument``."""
    q = checked_q(robot, q, argument)
    if argument == "path" and q.ndim != 2:
        raise ValueError(f"path must have shape (N, {robot.n}), one configuration per row; "
                         f"got shape {q.shape}")
    if argument == "path" and len(q) == 0:
        raise ValueError(f"path has no rows (shape {q.shape})")
    return q


def _json(value):
    """numpy arrays and scalars as JSON values (``inf`` and NaN as None)."""
    if isinstance(value, np.ndarray):
        return _json(value.tolist())
    if isinstance(value, list):
        return [_json(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return float(value) if np.isfinite(value) else None
    if isinstance(value, np.bool_):
        return bool(value)
    return value


@dataclass(frozen=True)
class Measure:
    """The measure of a singularity's class (:mod:`dhkin.singularities.measure`):
    ``name``, ``value`` (shape of the configurations' leading dimensions) and ``unit``
    (``"m"`` or ``"deg"``)."""

    name: str
    value: np.ndarray
    unit: str

    def to_json(self) -> dict:
        """``{"name", "value", "unit"}``, the value as a number or nested lists."""
        return {"name": self.name, "value": _json(self.value), "unit": self.unit}


@dataclass(frozen=True)
class FactorDistance:
    """The distance from configurations ``q`` (..., n) to one singular set.

    ``expression`` the factor (or condition) as ``dhkin singularities`` prints it,
    ``equation`` the set as an equation (``expression = 0``, or the condition itself),
    ``kind`` its class; ``joint_distance_deg`` (...), degrees; ``nearest_deg`` (..., n) the nearest
    singular configuration, degrees in [-180, 180); ``nearest_within_limits`` (...) bool;
    ``measure`` the class measure or None, and then ``measure_note`` why (else None); with
    the check, ``residual`` (...) the largest
    ``|f|`` at the nearest point and ``sigma_min_nearest`` (...) sigma_min of J there (else
    None).
    """

    expression: str
    equation: str
    kind: str
    joint_distance_deg: np.ndarray
    nearest_deg: np.ndarray
    nearest_within_limits: np.ndarray
    measure: Measure | None
    residual: np.ndarray | None = None
    sigma_min_nearest: np.ndarray | None = None
    measure_note: str | None = None

    def to_json(self) -> dict:
        """The fields as JSON values, in this order (the checks only when made)."""
        data = {"expression": self.expression, "equation": self.equation, "kind": self.kind,
                "joint_distance_deg": _json(self.joint_distance_deg),
                "nearest_deg": _json(self.nearest_deg),
                "nearest_within_limits": _json(self.nearest_within_limits),
                "measure": None if self.measure is None else self.measure.to_json(),
                "measure_note": self.measure_note}
        if self.residual is not None:
            data["residual"] = _json(self.residual)
            data["sigma_min_nearest"] = _json(self.sigma_min_nearest)
        return data


class _ByKind:
    """``factor(kind)`` for the results below: the entries of one kind."""

    factors: tuple

    def factor(self, kind: str) -> list:
        """The entries (of ``factors``) of one kind: ``"wrist"``, ``"elbow"``, ...."""
        return [f for f in self.factors if f.kind == kind]


@dataclass(frozen=True)
class DistanceResult(_ByKind):
    """What :func:`distance` returns: ``robot`` (its name), one :class:`FactorDistance` per
    singular set (``factors``, in the order of :func:`dhkin.singularities.analyse`),
    ``sigma_min`` (...), that of the task rows of J at ``q``, the task rows (``task``) and,
    when there is no singular set, the analysis' notes saying why (``notes``)."""

    robot: str
    factors: tuple[FactorDistance, ...]
    sigma_min: np.ndarray
    task: tuple[str, ...] = TASK_ROWS
    notes: tuple[str, ...] = ()


    def to_json(self) -> dict:
        """The JSON of ``dhkin distance ROBOT --at ... --json``."""
        return {"robot": self.robot, "task": list(self.task),
                "factors": [f.to_json() for f in self.factors],
                "sigma_min": _json(self.sigma_min), "notes": list(self.notes)}


@dataclass(frozen=True)
class PathFactorDistance:
    """The distance along a path (N rows) to one singular set: ``profile_deg`` (N,)
    degrees, the row of closest approach (``closest_row``, from 0, at
    ``closest_deg`` degrees), ``nearest_deg`` (N, n), ``nearest_within_limits`` (N,),
    ``measure`` (values (N,)) or None and ``measure_note``, and the checks at the closest
    row only: ``residual`` and ``sigma_min_nearest`` (see :class:`FactorDistance`)."""

    expression: str
    equation: str
    kind: str
    nearest_deg: np.ndarray
    nearest_within_limits: np.ndarray
    measure: Measure | None
    profile_deg: np.ndarray
    closest_row: int
    closest_deg: float
    residual: float
    sigma_min_nearest: float
    measure_note: str | None = None

    def to_json(self) -> dict:
        """The fields as JSON values; ``closest`` as ``{"row", "joint_distance_deg"}``."""
        return {"expression": self.expression, "equation": self.equation, "kind": self.kind,
                "nearest_deg": _json(self.nearest_deg),
                "nearest_within_limits": _json(self.nearest_within_limits),
                "measure": None if self.measure is None else self.measure.to_json(),
                "measure_note": self.measure_note,
                "profile_deg": _json(self.profile_deg),
                "closest": {"row": self.closest_row,
                            "joint_distance_deg": _json(self.closest_deg)},
                "residual": _json(self.residual),
                "sigma_min_nearest": _json(self.sigma_min_nearest)}


@dataclass(frozen=True)
class PathDistanceResult(_ByKind):
    """What :func:`path_distances` returns: ``robot`` (its name), ``rows`` (N), one
    :class:`PathFactorDistance` per singular set, ``sigma_min`` (N,), and ``task`` and
    ``notes`` as in :class:`DistanceResult`."""

    robot: str
    rows: int
    factors: tuple[PathFactorDistance, ...]
    sigma_min: np.ndarray
    task: tuple[str, ...] = TASK_ROWS
    notes: tuple[str, ...] = ()


    def to_json(self) -> dict:
        """The JSON of ``dhkin distance ROBOT --path FILE --json``."""
        return {"robot": self.robot, "rows": self.rows, "task": list(self.task),
                "factors": [f.to_json() for f in self.factors],
                "sigma_min": _json(self.sigma_min), "notes": list(self.notes)}


@dataclass(frozen=True)
class DistanceModel:
    """The singular sets of one arm, compiled (``sets``), with the measure plan of each
    (``plans``, None for a set without a measure, and then ``notes_of_plans`` why), and the
    ``analysis`` they come from (its task rows, 0..5: ``rows``)."""

    robot: Robot
    analysis: object
    sets: tuple[CompiledSet, ...]
    plans: tuple[MeasurePlan | None, ...]
    notes_of_plans: tuple[str | None, ...] = ()

    @property
    def rows(self) -> list[int]:
        """The task rows of the analysis (0..5 of ``[v; omega]``)."""
        return [TASK_ROWS.index(name) for name in self.analysis.task]

    def sigma_min(self, q: np.ndarray) -> np.ndarray:
        """The smallest singular value (...) of the task rows of the flange J at ``q``."""
        jac = self.robot.jacobian(q)[..., self.rows, :]
        return np.linalg.svd(jac, compute_uv=False)[..., -1]

    @property
    def notes(self) -> tuple[str, ...]:
        """The analysis' notes when it found no singular set (they say why), else ()."""
        return () if self.sets else tuple(self.analysis.notes)


@per_table(maxsize=8)
def distance_model(robot: Robot, rows: tuple[int, ...] | None = None) -> DistanceModel:
    """The :class:`DistanceModel` of ``robot`` (its analysis of the task rows ``rows``,
    0..5, default :func:`dhkin.singularities.default_task`; compiled sets and measure
    plans), built once per table and task (:func:`dhkin.model.cache.per_table`: the same
    arm loaded twice shares it)."""
    if not all(j.revolute for j in robot.joints):
        raise ValueError(f"{robot.name} has a prismatic joint: the distance in joint "
                         "degrees covers arms with revolute joints only")
    analysis = analyse(robot, task=None if rows is None else [TASK_ROWS[r] for r in rows])
    sets = tuple(compile_set(robot, s) for s in singular_sets(robot, analysis))
    task = tuple(TASK_ROWS.index(name) for name in analysis.task)
    angular = tuple(r for r in default_task(robot) if r >= 3)
    plans = tuple(plan_measure(robot, c, task, angular, analysis.point) for c in sets)
    notes = tuple(None if plan is not None else no_measure_note(robot, c, task, angular)
                  for c, plan in zip(sets, plans, strict=True))
    return DistanceModel(robot, analysis, sets, plans, notes)


def within_limits(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Whether each configuration of ``q`` (..., n), radians, is within the joint limits,
    compared on the circle (a joint value counts in if some turn of it does, up to
    :data:`dhkin.tolerances.ANGLE`): shape (...)."""
    lower, upper = robot.limits[:, 0], robot.limits[:, 1]
    shifted = lower + np.mod(q - lower, 2 * np.pi)
    return np.all(shifted <= upper + ANGLE, axis=-1)


def _checks(model: DistanceModel, compiled: CompiledSet, nearest_q: np.ndarray):
    """The largest ``|f|`` (N,) and sigma_min of the task rows of J (N,) at the nearest
    points (N, n); NaN (JSON null) for a row without a nearest point (NaN), which is not
    checked at any other point."""
    found = np.all(np.isfinite(nearest_q), axis=1)
    residual, sigma = np.full(len(nearest_q), np.nan), np.full(len(nearest_q), np.nan)
    if found.any():
        residual[found] = np.max(np.abs(compiled.values(nearest_q[found])), axis=1)
        sigma[found] = model.sigma_min(nearest_q[found])
    return residual, sigma


def _factor_distance(model: DistanceModel, index: int, flat: np.ndarray, axes, lead,
                     check: bool) -> FactorDistance:
    """The :class:`FactorDistance` of set ``index`` for the flat batch ``flat`` (N, n),
    reshaped to the leading shape ``lead``."""
    robot, compiled, plan = model.robot, model.sets[index], model.plans[index]
    gap, nearest_q = nearest(compiled, flat)
    measure = None if plan is None else Measure(
        plan.name, np.asarray(evaluate_measure(robot, plan, compiled, flat, nearest_q,
                                               axes)).reshape(lead), plan.unit)
    residual = sigma = None
    if check:
        residual, sigma = (x.reshape(lead) for x in _checks(model, compiled, nearest_q))
    return FactorDistance(compiled.set.label, compiled.set.equation, compiled.set.kind,
                          np.degrees(gap).reshape(lead),
                          np.degrees(wrap_to_pi(nearest_q)).reshape(lead + (robot.n,)),
                          within_limits(robot, nearest_q).reshape(lead), measure,
                          residual, sigma, model.notes_of_plans[index])


def distance(robot: Robot, q, check: bool = True,
             task: str | list | tuple | None = None) -> DistanceResult:
    """Distance from ``q`` (shape ``(..., n)``, radians) to each singularity of ``robot``.

    One :class:`FactorDistance` per non-constant factor of
    :func:`dhkin.singularities.analyse` of the task rows ``task`` (as there; default the
    rows that are not identically zero), and per condition of a redundant arm, in the order
    listed there, with the ``residual`` and ``sigma_min_nearest`` checks when ``check``.
    See the module docstring.

    >>> from dhkin import load_robot
    >>> result = distance(load_robot("our"), np.radians([0, -60, 30, 10, 20, 0]))
    >>> wrist = result.factor("wrist")[0]
    >>> wrist.expression, round(float(wrist.joint_distance_deg), 9)
    ('sin(theta5)', 20.0)
    >>> round(float(wrist.measure.value), 9), wrist.measure.unit
    (20.0, 'deg')
    """
    model = distance_model(robot, None if task is None else task_rows(task))
    q = _configurations(robot, q, "q")
    lead = q.shape[:-1]
    flat = q.reshape(-1, robot.n)
    axes = joint_axes(robot, flat)
    factors = tuple(_factor_distance(model, index, flat, axes, lead, check)
                    for index in range(len(model.sets)))
    sigma = model.sigma_min(flat).reshape(lead)
    return DistanceResult(robot.name, factors, sigma, model.analysis.task, model.notes)


def path_distances(robot: Robot, path,
                   task: str | list | tuple | None = None) -> PathDistanceResult:
    """:func:`distance` along a path (N, n) (radians) for the task rows ``task``, with for
    each singularity the profile (N,) and the row of closest approach; the checks are made
    at that row only.

    >>> from dhkin import load_robot
    >>> path = np.radians([[0, -60, 30, 10, 20, 0], [0, -60, 30, 10, 2, 0]])
    >>> wrist = path_distances(load_robot("our"), path).factor("wrist")[0]
    >>> wrist.closest_row, round(wrist.closest_deg, 9), wrist.profile_deg.round(9).tolist()
    (1, 2.0, [20.0, 2.0])
    """
    path = _configurations(robot, path, "path")
    result = distance(robot, path, check=False, task=task)
    model = distance_model(robot, None if task is None else task_rows(task))
    entries = []
    for compiled, entry in zip(model.sets, result.factors, strict=True):
        profile = entry.joint_distance_deg
        row = int(np.argmin(profile))
        residual, sigma = _checks(model, compiled, nearest(compiled, path[row][None])[1])
        entries.append(PathFactorDistance(
            entry.expression, entry.equation, entry.kind, entry.nearest_deg,
            entry.nearest_within_limits, entry.measure, profile, row, float(profile[row]),
            float(residual[0]), float(sigma[0]), entry.measure_note))
    return PathDistanceResult(robot.name, len(path), tuple(entries), result.sigma_min,
                              result.task, result.notes)
