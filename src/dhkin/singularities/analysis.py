r"""The singularity analysis of an arm: :func:`analyse`, the pipeline from J to named factors.

For a 6-joint arm, in order:

1. J in the middle link frame, exactly (:func:`~dhkin.singularities.exact.jacobian_in_frame`);
   for a spherical wrist its blocks ``J11``, ``J22`` at the wrist centre
   (:func:`~dhkin.singularities.exact.wrist_blocks`).
2. det J (or ``det J11``, ``det J22``) by cofactors, reduced and factored in the
   trigonometric ring (:func:`~dhkin.singularities.exact.factor_polynomial`), each factor in
   canonical form.
3. Each factor solved: exactly in one variable, sampled and traced as curves in several
   (:mod:`dhkin.singularities.solve`).
4. Each factor named from the geometry at a zero (:mod:`dhkin.singularities.classify`) and
   checked by the SVD there (:mod:`dhkin.singularities.verify`).

The steps are named functions: :func:`analysis_setup` (point, snapped constants, task
rows), then det J factored (:mod:`dhkin.singularities.factored`, the home of the
wrist-block factorisation shared with the symbolic repetition), then each factor solved,
named (:func:`dhkin.singularities.naming.name_factor`) and verified. ``parameters="symbolic"``
adds det J in DH symbols after the numeric analysis
(:func:`dhkin.singularities.parameters.with_symbolic_parameters`).

A 7-joint arm goes to :func:`dhkin.singularities.redundant.analyse_redundant`. Steps 1-2
and the exact solutions are the exact part, timed apart (``seconds_exact``); the numeric
steps use random joint values from one generator seeded with ``seed``, so results are
reproducible.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..model.dh import point_name
from ..model.snap import snapped_table
from ..robot import Robot
from ..tolerances import SINGULAR_VALUE, TASK_ROW_ZERO
from .budget import Budget
from .classify import generic_wrist_pairs
from .exact import (
    TASK_ROWS,
    ExactConstants,
    canonical_form,
    exact_determinant,
    task_frame,
    task_rows,
)
from .factored import NormalisedFactor, determinant_pieces, factored_determinant
from .geometry import analysed_at
from .naming import factor_symbols, name_factor, one_variable_solutions
from .numeric import NumericAnalysis, sampled_singularities
from .parameters import PARAMETER_MODES, with_symbolic_parameters
from .redundant import analyse_redundant
from .result import Factor, SingularityAnalysis
from .solve import FactorSolver, Sampler
from .trigpoly import TrigVariables
from .verify import verify

__all__ = ["analyse", "default_task", "analysis_setup", "AnalysisSetup", "ANALYSED_POINTS",
           "METHODS", "MAX_MINORS"]

#: The methods of :func:`analyse`: exact factoring, or sampled singular configurations.
METHODS = ("exact", "numeric")

#: The reference points :func:`analyse` names in its result.
ANALYSED_POINTS = ("flange", "wrist-center")

#: The most maximal minors the exact analysis takes on (the 6x6 minors of 12 joints: 924);
#: a task matrix with more is refused at once, pointing to ``method="numeric"``.
MAX_MINORS = 1000

#: How many points of a zero set in several variables are sampled to name and check it.
ZERO_SET_SAMPLES = 6


@dataclass(frozen=True)
class AnalysisSetup:
    """What the analysis of one arm starts from: the arm (constants snapped unless
    ``exact_floats``), the reference point named in the result, the task rows (0..5) and
    the notes so far."""

    robot: Robot
    point: str
    rows: tuple[int, ...]
    notes: tuple[str, ...]


def _analysed_point(point) -> str:
    """``"flange"`` or ``"wrist-center"`` (any spelling :func:`dhkin.model.dh.point_name`
    accepts); a frame index or an unknown name is an error."""
    try:
        name = point_name(point)
    except ValueError:
        name = None
    if name not in ANALYSED_POINTS:
        raise ValueError(f"unknown point {point!r}: use 'flange' or 'wrist-center'")
    return name


def default_task(robot: Robot, seed: int = 0) -> tuple[int, ...]:
    """The rows (0..5 of ``[vx, vy, vz, wx, wy, wz]``) of the base-frame flange J that are
    not identically zero: checked at three random configurations inside the limits (a row
    that vanishes there is zero everywhere but on a set of measure zero; J is analytic).

    >>> from dhkin import load_robot
    >>> default_task(load_robot("planar2r"))
    (0, 1, 5)
    """
    sampler = Sampler(robot, seed + 1)
    size = np.zeros(6)
    for _ in range(3):
        size = np.maximum(size, np.abs(robot.jacobian(sampler.random_configuration())).max(
            axis=1))
    return tuple(int(r) for r in np.flatnonzero(size > TASK_ROW_ZERO * size.max()))


def _check_task(robot: Robot, rows: tuple[int, ...], seed: int) -> None:
    """One-line ValueError when the task rows have, at every configuration, fewer
    independent motions than ``min(rows, joints)``: the arm can never reach the task."""
    sampler = Sampler(robot, seed + 2, rows)
    rank = max(np.linalg.matrix_rank(sampler.jacobian(sampler.random_configuration()),
                                     tol=SINGULAR_VALUE) for _ in range(3))
    if rank < min(len(rows), robot.n):
        reach = ", ".join(TASK_ROWS[r] for r in default_task(robot, seed))
        raise ValueError(
            f"task {','.join(TASK_ROWS[r] for r in rows)} is wider than {robot.name} can "
            f"reach: its {len(rows)} rows have rank {rank} at every configuration "
            f"({robot.n} joint{'s' if robot.n != 1 else ''}; rows that can move: {reach})")


def _check_size(start: AnalysisSetup) -> None:
    """One-line ValueError when the task matrix has more than :data:`MAX_MINORS` maximal
    minors: the exact analysis could not finish."""
    rows, joints = len(start.rows), start.robot.n
    count = math.comb(max(rows, joints), min(rows, joints))
    if count > MAX_MINORS:
        raise ValueError(
            f"{start.robot.name}: the {rows} x {joints} task matrix has {count} maximal minors, "
            f"more than the exact analysis takes on ({MAX_MINORS}); try the sampled analysis "
            "--numeric, or a task with as many rows as joints")


def _no_wrist_centre(robot: Robot, rows: tuple[int, ...]) -> str:
    """The note when a wrist centre is asked of an arm without one, for a task whose rank
    is the same at every reference point; a one-line ValueError for a task whose rank
    depends on the point (linear rows without all three angular ones)."""
    task = ",".join(TASK_ROWS[r] for r in rows)
    if not task_frame(robot, rows)[1]:
        raise ValueError(
            f"{robot.name} has no wrist centre (its last three joint axes do not meet in one "
            f"point), and the rank of the task rows {task} depends on the reference point: "
            "analyse them at the flange (drop --point wrist-center)")
    why = ("det J is the same for every reference point" if len(rows) == 6 else
           f"the task rows {', '.join(TASK_ROWS[r] for r in rows)} (all three angular rows, "
           "or no linear one) have the same rank at every reference point")
    return (f"{robot.name} has no wrist centre: its last three joint axes do not meet in one "
            f"point, so the flange is analysed instead; {why}")


def analysis_setup(robot: Robot, point: str = "flange", seed: int = 0,
                   task: str | list | tuple | None = None,
                   exact_floats: bool = False) -> AnalysisSetup:
    """Check the arguments of :func:`analyse` and prepare the arm: the reference point (the
    flange, with a note, when a wrist centre is asked of an arm without one), the constants
    snapped to simple exact values (with a note each) unless ``exact_floats``, and the task
    rows (default :func:`default_task`), checked to be reachable."""
    notes = []
    point = _analysed_point(point)
    if robot.n < 1:
        raise ValueError(f"{robot.name} has no joints: nothing to analyse")
    if not exact_floats:
        robot, snaps = snapped_table(robot)
        notes += [snap.note() for snap in snaps]
    rows = task_rows(task) if task is not None else default_task(robot, seed)
    if point == "wrist-center" and not robot.has_spherical_wrist:
        notes.append(_no_wrist_centre(robot, rows))
        point = "flange"
    moved = analysed_at(robot, point, rows)
    if moved is not robot:
        robot = moved
        notes.append(f"the rows {', '.join(TASK_ROWS[r] for r in rows)} depend on the "
                     "reference point: they are those of J at the wrist centre (the origin "
                     f"of frame {robot.wrist_center_frame}), where the last three joints do "
                     "not move it")
    _check_task(robot, rows, seed)
    return AnalysisSetup(robot, point, rows, tuple(notes))


def _zeros_of(robot: Robot, solver: FactorSolver, solutions: dict,
              sampler: Sampler) -> list[np.ndarray]:
    """Configurations inside the limits where the factor of ``solver`` vanishes: one at its
    first exact solution (a factor in one variable), or up to :data:`ZERO_SET_SAMPLES`
    sampled points of its zero set."""
    if solutions:
        (symbol, values), = solutions.items()
        if not values:
            return []
        q = sampler.random_configuration()
        q[robot.symbols.index(symbol)] = float(values[0])
        return [q]
    samples = [solver.sample_zero(sampler) for _ in range(ZERO_SET_SAMPLES)]
    return [q for q in samples if q is not None]


def _zero_set(solver: FactorSolver, symbols, sampler: Sampler) -> dict:
    """The sampled curves of a factor in several variables in the plane of its first two
    (the others at 0), degrees: :attr:`dhkin.singularities.Factor.zero_set`."""
    x, y = symbols[0], symbols[1]
    fixed = {s: 0.0 for s in symbols[2:]}
    return {"variables": [str(x), str(y)], "fixed_deg": {str(s): 0.0 for s in fixed},
            "curves_deg": solver.curves(x, y, fixed, sampler.lower, sampler.upper)}


def _named_factor(robot: Robot, factor: NormalisedFactor, variables: TrigVariables,
                  sampler: Sampler, generic_pairs) -> tuple[Factor, float]:
    """One factor solved (exactly in one variable), named and checked by the SVD; and the
    seconds of numeric work (all but the exact solving)."""
    clock = time.perf_counter()
    expression = factor.form
    symbols = factor_symbols(robot, expression)
    solver = FactorSolver(expression, robot, variables, polynomial=factor.polynomial)
    exact_clock = time.perf_counter()
    solutions = one_variable_solutions(robot, expression, variables)
    clock += time.perf_counter() - exact_clock  # solving exactly is exact work
    samples = _zeros_of(robot, solver, solutions, sampler)
    zero_set = None if len(symbols) == 1 else _zero_set(solver, symbols, sampler)
    kind, description = name_factor(
        robot, samples, lambda: solver.sample_zero(sampler.full_turns()), generic_pairs,
        None, sampler.rows)
    verification = verify(solutions, sampler, samples)
    named = Factor(expression=expression, variables=symbols, kind=kind,
                   description=description, multiplicity=factor.multiplicity,
                   block=factor.block, solutions=solutions, zero_set=zero_set,
                   verification=verification)
    return named, time.perf_counter() - clock


def _named_factors(robot: Robot, blocks, factors: tuple[NormalisedFactor, ...],
                   variables: TrigVariables, sampler: Sampler,
                   budget: Budget) -> tuple[list[Factor], float]:
    """Every factor named, block by block (``blocks``: the names of the determinants, None
    for det J whole; the generic parallel axes drawn once per block); and the seconds of
    numeric work."""
    named, seconds = [], 0.0
    budget.stage("solving and naming the factors")
    for name in blocks:
        block = name.replace("det_", "") if name else None
        generic_pairs = generic_wrist_pairs(robot, sampler.random_configuration())
        for factor in (f for f in factors if f.block == block):
            one, spent = _named_factor(robot, factor, variables, sampler, generic_pairs)
            named.append(one)
            seconds += spent
            budget.tick(len(named), len(factors), one.kind)
    return named, seconds


def _square_analysis(start: AnalysisSetup, budget: Budget, seed: int) -> SingularityAnalysis:
    """:func:`analyse` for as many task rows as joints: det J factored (in blocks for a
    spherical wrist), each factor named and verified."""
    robot, rows, notes = start.robot, start.rows, list(start.notes)
    variables, constants = TrigVariables.of(robot), ExactConstants()
    sampler = Sampler(robot, seed, rows)
    decoupled = robot.has_spherical_wrist and len(rows) == 6
    if decoupled:
        notes.append("the last three axes meet at the wrist centre (origin of frame "
                     f"{robot.wrist_center_frame}); with it as reference point J12 = 0 "
                     "exactly, so det J = det J11 * det J22")
    budget.stage("the block determinants" if decoupled else "the determinant")
    pieces = determinant_pieces(robot, rows, variables, constants, decoupled)
    determinants = {name: exact_determinant(m, as_poly=True, check=budget.check)
                    for name, m in pieces.items()}
    budget.stage("factoring")
    factored = factored_determinant(determinants, variables, constants,
                                    lambda p: canonical_form(p, variables, constants))
    factors, check_seconds = _named_factors(robot, tuple(determinants), factored.factors,
                                            variables, sampler, budget)
    constant = sp.radsimp(sp.simplify(factored.constant))
    determinant = sp.Mul(constant, *[f.expression ** f.multiplicity for f in factors])
    if constant != 1:
        factors.insert(0, Factor(expression=constant, variables=(), kind="other",
                                 description="constant factor: never zero"))
    total = budget.seconds
    return SingularityAnalysis(robot=robot, point=start.point, determinant=determinant,
                               constant=constant, factors=factors, blocks=factored.blocks,
                               decoupled=decoupled, notes=notes, seconds=total,
                               seconds_exact=total - check_seconds,
                               task=tuple(TASK_ROWS[r] for r in rows))


def analyse(robot: Robot, point: str = "flange", progress: Callable[[str], None] | None = None,
            seed: int = 0, task: str | list | tuple | None = None,
            exact_floats: bool = False, parameters: str = "numeric",
            time_limit: float | None = None,
            method: str = "exact") -> SingularityAnalysis | NumericAnalysis:
    """Exact factored determinant of the task rows of J (or their maximal minors), verified;
    or, with ``method="numeric"``, the sampled singular configurations.

    Parameters
    ----------
    robot : Robot
        Any number of joints, revolute or prismatic, standard or modified DH.
    point : "flange" or "wrist-center"
        The reference point named in the result. det J is the same for both (see
        :mod:`dhkin.singularities.exact`); for an arm with a spherical wrist the wrist
        centre is used for the block decoupling either way. A task whose rank depends on
        the point (linear rows without all three angular ones, such as ``"position"``) is
        analysed at the wrist centre when it is asked for
        (:func:`dhkin.singularities.geometry.analysed_at`), else at the flange.
    progress : callable, optional
        Called with a short message at each step and, in the long loops, with "k of m" at
        most every :data:`~dhkin.singularities.budget.TICK_SECONDS` (the CLI prints those
        after 1 s).
    seed : int
        Seed for the random joint values used in the numeric checks.
    task : str or list of str, optional
        The rows of J analysed (:func:`~dhkin.singularities.exact.task_rows`:
        ``"vx,vy,wz"``, ``"position"``, ...). Default: the rows that are not identically
        zero (all six for a spatial arm; ``vx, vy, wz`` for a planar one). As many rows as
        joints: the determinant is factored; otherwise the maximal minors
        (:mod:`dhkin.singularities.redundant`).
    exact_floats : bool
        Keep float-like constants as written (exact rationals). By default a constant
        within a relative :data:`~dhkin.tolerances.SNAP` of a simple exact value
        (``pi/2``, ``sqrt(2)/2``, 0, ...) is snapped to it
        (:func:`dhkin.model.snap.snapped_table`) and a note names it.
    parameters : "numeric" or "symbolic"
        "symbolic" adds the determinant in DH symbols (``a2``, ``d5``, ...) as ``symbolic``
        (:func:`dhkin.singularities.parameters.symbolic_parameters`), computed after the
        numeric analysis and checked against it.
    time_limit : float, optional
        Seconds (> 0; None or ``inf``: no limit). When reached,
        :class:`~dhkin.singularities.budget.AnalysisTimeout` (a ``TimeoutError``) says
        which step was running and how far it got (:mod:`dhkin.singularities.budget`).
    method : "exact" or "numeric"
        "numeric": no exact factoring; the singular configurations found by descents of the
        smallest singular value from seeded random starts, grouped and classed by the SVD
        (:func:`dhkin.singularities.numeric.sampled_singularities`, a
        :class:`~dhkin.singularities.numeric.NumericAnalysis`; the sets may be incomplete).
        ``parameters="symbolic"`` needs the exact method.

    >>> from dhkin import load_robot
    >>> result = analyse(load_robot("our"))
    >>> [f.kind for f in result.factors]          # the constant factor first
    ['other', 'shoulder', 'wrist', 'elbow']
    >>> result.factor("elbow")[0].equation, result.factor("elbow")[0].solutions_deg
    ('sin(theta3) = 0', {'theta3': [0.0, 180.0]})
    """
    if parameters not in PARAMETER_MODES:
        raise ValueError(f"unknown parameters {parameters!r}: use 'numeric' or 'symbolic'")
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}: use 'exact' or 'numeric'")
    if method == "numeric" and parameters == "symbolic":
        raise ValueError("the numeric method and symbolic parameters do not go together "
                         "(--numeric, --symbolic-parameters): the DH-symbol form is part of "
                         "the exact analysis")
    with Budget(time_limit, progress) as budget:
        start = analysis_setup(robot, point, seed, task, exact_floats)
        if method == "numeric":
            return sampled_singularities(start.robot, start.rows, start.point, seed, budget)
        _check_size(start)
        if len(start.rows) != start.robot.n:
            analysis = analyse_redundant(start.robot, start.point, start.notes, None, seed,
                                         budget.started, start.rows, budget=budget)
        else:
            analysis = _square_analysis(start, budget, seed)
        if parameters == "symbolic":
            budget.stage("the determinant in DH symbols")
        return with_symbolic_parameters(analysis, parameters)
