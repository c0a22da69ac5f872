r"""Where a factor of det J vanishes: exact one-variable solutions, numeric roots and curves.

Conventions: joint values in radians (metres for a prismatic joint), joint vectors ``q`` of
shape (n,) in the order of ``robot.symbols``; only the sampled curves of
:meth:`FactorSolver.curves` are in degrees (they go into the JSON and the figures).

* A factor in **one** variable is solved exactly (:func:`exact_solutions`): a revolute
  ``A cos x + B sin x + C`` as ``x = phi +- acos(-C / R)`` with ``R = sqrt(A^2 + B^2)``,
  ``phi = atan2(B, A)``; a higher degree through the half-angle polynomial in
  ``t = tan(x/2)`` (roots ``x = 2 atan t``, and ``x = pi`` when the degree drops). Every
  solution is listed once per turn inside the joint limits.
* A factor in **several** variables has a zero set of curves and surfaces. The
  :class:`FactorSolver` solves it numerically for one variable given the others: the
  half-angle coefficients are compiled once, their polynomial roots found with
  ``numpy.roots`` and refined by Newton steps on the factor itself. From that it samples
  points of the zero set (:meth:`FactorSolver.sample_zero`, :func:`common_zero`) and traces
  its curves in the plane of two joints (:meth:`FactorSolver.curves`).
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from ..model.dh import Joint
from ..robot import Robot
from ..spatial import wrap_to_pi
from ..tolerances import (
    ANGLE,
    FACTOR_ZERO,
    HALF_ANGLE_ZERO,
    NEWTON_STEP,
    REAL_ROOT,
    ZERO,
    length_tolerance,
)
from .trigpoly import TrigVariables, half_angle_polynomial

__all__ = ["Sampler", "exact_solutions", "FactorSolver", "common_zero"]


class Sampler:
    """Random joint values inside the limits, from one seeded generator, and the SVD of J.

    Every random choice of the analysis goes through one ``Sampler``, so that a seed fixes
    the result.

    >>> from dhkin import load_robot
    >>> sampler = Sampler(load_robot("our"), seed=0)
    >>> sampler.random_configuration().shape
    (6,)
    """

    def __init__(self, robot: Robot, seed: int = 0, rows: tuple[int, ...] | None = None):
        self.robot = robot
        self.rows = tuple(range(6)) if rows is None else tuple(rows)
        self.rng = np.random.default_rng(seed)
        self.lower = robot.limits[:, 0]
        self.upper = robot.limits[:, 1]

    def random_configuration(self) -> np.ndarray:
        """Joint values (n,), uniform inside the limits."""
        return self.rng.uniform(self.lower, self.upper)

    def full_turns(self) -> Sampler:
        """A sampler (same robot, rows and generator) whose revolute joints range over one
        whole turn ``[-pi, pi]``: to find a factor's zeros outside the joint limits, so that
        it can still be named by its geometry."""
        wide = Sampler(self.robot, 0, self.rows)
        wide.rng = self.rng
        revolute = ~self.robot.prismatic
        wide.lower = np.where(revolute, -np.pi, self.lower)
        wide.upper = np.where(revolute, np.pi, self.upper)
        return wide

    def jacobian(self, q) -> np.ndarray:
        """The task rows ``rows`` (0..5 of ``[v; omega]``) of the base-frame flange J at
        ``q``, shape (len(rows), n)."""
        return self.robot.jacobian(q)[list(self.rows)]

    def singular_values(self, q):
        """``u, sigma, vt`` of the task rows of the base-frame flange J at ``q`` (full SVD;
        ``min(len(rows), n)`` singular values)."""
        return np.linalg.svd(self.jacobian(q), compute_uv=True)


def exact_solutions(expression: sp.Expr, symbol: sp.Symbol, joint: Joint,
                    variables: TrigVariables, scale: float = 1.0) -> list[sp.Expr]:
    """Exact solutions of a one-variable factor inside the joint limits (radians, or metres
    for a prismatic joint), sorted.

    A solution counts as inside when it is within :data:`~dhkin.tolerances.ANGLE` (rad) of
    a limit, or, for a prismatic joint, within ``length_tolerance(ZERO, scale)`` (m;
    ``scale`` the arm's :attr:`~dhkin.model.DHTable.length_scale`). A range of exactly one
    turn has its two ends at one pose: a solution there is listed once, at the lower end.

    >>> from dhkin import load_robot
    >>> our = load_robot("our")
    >>> theta3 = our.symbols[2]
    >>> exact_solutions(sp.sin(theta3), theta3, our.joints[2], TrigVariables.of(our))
    [0, pi]
    """
    lower, upper = (float(x) for x in joint.limits)
    if not joint.revolute:
        roots = [r for r in sp.Poly(expression, symbol).real_roots()]
        slack = length_tolerance(ZERO, scale)
        return sorted({r for r in roots if lower - slack <= float(r) <= upper + slack},
                      key=float)
    index = variables.angles.index(symbol)
    c, s = variables.cosines[index], variables.sines[index]
    polynomial_cs = sp.expand(sp.expand_trig(expression).subs(
        {sp.cos(symbol): c, sp.sin(symbol): s}))
    linear = sp.Poly(polynomial_cs, c, s)
    base_angles = []
    if linear.total_degree() == 1:
        # A cos x + B sin x + C = R cos(x - phi) + C with R = sqrt(A^2 + B^2)
        a_, b_ = linear.coeff_monomial(c), linear.coeff_monomial(s)
        c_ = linear.coeff_monomial(1)
        radius = sp.sqrt(a_ ** 2 + b_ ** 2)
        phi = sp.atan2(b_, a_)
        ratio = sp.radsimp(-c_ / radius)
        if abs(float(ratio)) <= 1:
            spread = sp.acos(ratio)
            base_angles = [phi - spread, phi + spread] if spread != 0 else [phi]
    else:
        t = sp.Symbol("t")
        numerator, degree = half_angle_polynomial(polynomial_cs, c, s, t)
        poly = sp.Poly(numerator, t)
        base_angles = [2 * sp.atan(root) for root in poly.real_roots()]
        if poly.degree() < 2 * degree:
            base_angles.append(sp.pi)
    solutions = []
    for angle in base_angles:
        angle = sp.simplify(angle)
        # any representative of the angle modulo 2 pi will do: every turn inside the
        # limits is listed from it
        value = float(wrap_to_pi(float(angle)))
        angle = sp.simplify(angle + 2 * sp.pi * round((value - float(angle)) / (2 * math.pi)))
        turns_low = math.ceil((lower - ANGLE - value) / (2 * math.pi))
        turns_high = math.floor((upper + ANGLE - value) / (2 * math.pi))
        for turns in range(turns_low, turns_high + 1):
            solutions.append(sp.simplify(angle + 2 * sp.pi * turns))
    solutions = sorted(set(solutions), key=float)
    # a range of exactly one turn: its two ends are one and the same pose; report it once
    if len(solutions) > 1 and abs((upper - lower) - 2 * math.pi) < ANGLE:
        if abs(float(solutions[0]) - lower) < ANGLE and abs(float(solutions[-1]) - upper) < ANGLE:
            solutions = solutions[1:]
    return solutions


class FactorSolver:
    """Numeric zero set of one factor of det J: solve it for one joint given the others.

    ``expression`` is a factor in the joint symbols ``robot.symbols`` (``theta_k`` as
    cos/sin, ``d_k`` plainly), e.g. :attr:`dhkin.singularities.Factor.expression`.
    ``variables`` defaults to ``TrigVariables.of(robot)``. Building compiles (lambdify) the
    factor, its partial derivatives and, per revolute joint in it, the coefficients of its
    half-angle polynomial in ``t = tan(theta/2)`` as functions of all joint values.
    ``polynomial``, optional, is the same function as a polynomial in ``c_k, s_k`` (as
    :func:`~dhkin.singularities.exact.factor_polynomial` gives it, constants restored); with
    it the half-angle polynomials and derivatives come from it directly (much faster for
    long factors than expanding the Fourier form).

    >>> from dhkin import load_robot
    >>> our = load_robot("our")
    >>> theta2, theta3 = our.symbols[1:3]
    >>> solver = FactorSolver(sp.cos(theta2) + sp.cos(theta2 + theta3), our)
    >>> q = np.zeros(6)
    >>> [round(float(np.degrees(r)), 6) for r in solver.roots_for(theta3, q)]
    [180.0]
    >>> solver.value(q)
    2.0
    """

    def __init__(self, expression: sp.Expr, robot: Robot,
                 variables: TrigVariables | None = None, polynomial: sp.Expr | None = None):
        variables = variables or TrigVariables.of(robot)
        self.expression = expression
        self.robot = robot
        self.variables = variables
        self.symbols = list(robot.symbols)
        self.derivatives = {}
        self.half_angle = {}
        if polynomial is not None:  # the same function in c_k, s_k: no trig, no lambdify
            self._from_polynomial(sp.expand(polynomial))
            return
        self.function = sp.lambdify(self.symbols, expression, "numpy")
        trig = None  # the sines and cosines of single angles, expanded once for all joints
        for symbol in sorted(expression.free_symbols & set(self.symbols), key=self.symbols.index):
            k = self.symbols.index(symbol)
            c, s = variables.cosines[k], variables.sines[k]
            self.derivatives[symbol] = sp.lambdify(self.symbols, sp.diff(expression, symbol),
                                                   "numpy")
            if robot.joints[k].revolute:
                trig = sp.expand(sp.expand_trig(expression)) if trig is None else trig
                cs = sp.expand(trig.subs({sp.cos(symbol): c, sp.sin(symbol): s}))
                t = sp.Symbol("t")
                numerator, degree = half_angle_polynomial(cs, c, s, t)
                coefficients = sp.Poly(numerator, t).all_coeffs()
                # pad to the formal degree 2D: missing top coefficients are roots at pi
                coefficients = [sp.Integer(0)] * (2 * degree + 1 - len(coefficients)) + \
                    coefficients
                self.half_angle[symbol] = sp.lambdify(self.symbols, coefficients, "numpy")

    def _from_polynomial(self, polynomial: sp.Expr) -> None:
        """The value, derivatives and half-angle coefficients evaluated term by term from the
        polynomial's monomials (arrays of exponents and float coefficients)."""
        variables = self.variables
        gens = []
        for g in variables.generators(polynomial):  # both c_k and s_k of every joint in it
            k = (variables.cosines.index(g) if g in variables.cosines else
                 variables.sines.index(g) if g in variables.sines else None)
            pair = [g] if k is None else [variables.cosines[k], variables.sines[k]]
            gens += [p for p in pair if p not in gens]
        if not gens:
            value = float(polynomial)
            self.function = lambda *q: value
            return
        # each generator as (joint, 0 cos / 1 sin / 2 the joint value itself)
        where = []
        for g in gens:
            if g in variables.cosines:
                where.append((variables.cosines.index(g), 0))
            elif g in variables.sines:
                where.append((variables.sines.index(g), 1))
            else:
                where.append((variables.angles.index(g), 2))
        joints = np.array([w[0] for w in where])
        kinds = np.array([w[1] for w in where])

        def base(q):
            q = np.asarray(q, dtype=float)[joints]
            return np.where(kinds == 0, np.cos(q), np.where(kinds == 1, np.sin(q), q))

        def evaluator(poly: sp.Poly):
            terms = poly.terms()
            exponents = np.array([m for m, _ in terms], dtype=float).reshape(len(terms), -1)
            coefficients = np.array([float(c) for _, c in terms])
            return lambda *q: float(coefficients @ np.prod(base(q) ** exponents, axis=1))

        poly = sp.Poly(polynomial, *gens)
        self.function = evaluator(poly)
        for symbol in sorted(self.expression.free_symbols & set(self.symbols),
                             key=self.symbols.index):
            k = self.symbols.index(symbol)
            if not self.robot.joints[k].revolute:
                self.derivatives[symbol] = evaluator(poly.diff(symbol))
                continue
            c, s = variables.cosines[k], variables.sines[k]
            ic = gens.index(c) if c in gens else None
            is_ = gens.index(s) if s in gens else None
            # d/dtheta p(c, s) = -s dp/dc + c dp/ds
            slope = sp.Poly(0, *gens)
            if ic is not None:
                slope -= sp.Poly(s, *gens) * poly.diff(c)
            if is_ is not None:
                slope += sp.Poly(c, *gens) * poly.diff(s)
            self.derivatives[symbol] = evaluator(slope)
            self.half_angle[symbol] = self._half_angle(poly, ic, is_, base)

    @staticmethod
    def _half_angle(poly: sp.Poly, ic, is_, base):
        """The half-angle coefficients (highest power of ``t`` first, formal degree 2D) of
        ``poly`` in the joint of generators ``ic``, ``is_``, as a function of the joints."""
        terms = poly.terms()
        exponents = np.array([m for m, _ in terms], dtype=float).reshape(len(terms), -1)
        coefficients = np.array([float(c) for _, c in terms])
        a = exponents[:, ic].astype(int) if ic is not None else np.zeros(len(terms), int)
        b = exponents[:, is_].astype(int) if is_ is not None else np.zeros(len(terms), int)
        degree = int(max((a + b).max(), 0))
        rows = []
        for ai, bi in zip(a, b, strict=True):
            # (1 - t^2)^a (2t)^b (1 + t^2)^(D - a - b), lowest power first
            row = np.polynomial.polynomial.polypow([1, 0, -1], ai)
            row = np.polynomial.polynomial.polymul(row, np.polynomial.polynomial.polypow(
                [0, 2], bi))
            row = np.polynomial.polynomial.polymul(row, np.polynomial.polynomial.polypow(
                [1, 0, 1], degree - ai - bi))
            full = np.zeros(2 * degree + 1)
            full[:len(row)] = row
            rows.append(full[::-1])
        matrix = np.array(rows).reshape(len(terms), 2 * degree + 1)
        others = exponents.copy()
        for i in (ic, is_):
            if i is not None:
                others[:, i] = 0
        return lambda *q: (coefficients * np.prod(base(q) ** others, axis=1)) @ matrix

    def value(self, q) -> float:
        """The factor's value at joint values ``q`` (n,)."""
        return float(self.function(*q))

    def roots_for(self, symbol: sp.Symbol, q) -> list[float]:
        """All solutions for revolute ``symbol`` (radians, in [-pi, pi]) with the other joints
        at ``q`` (n,); each refined by Newton steps until the factor is below
        :data:`~dhkin.tolerances.FACTOR_ZERO`.

        The IEEE remainder (``math.remainder``) brings a root into [-pi, pi]: it keeps a root
        at pi at +pi, which joint limits ending at pi include.
        """
        k = self.symbols.index(symbol)
        coefficients = np.array(self.half_angle[symbol](*q), dtype=float).ravel()
        scale = np.max(np.abs(coefficients)) if coefficients.size else 0.0
        if scale == 0:
            return []
        trimmed = np.trim_zeros(np.where(np.abs(coefficients) < HALF_ANGLE_ZERO * scale, 0,
                                         coefficients), "f")
        angles = []
        if trimmed.size < coefficients.size:
            angles.append(math.pi)
        if trimmed.size > 1:
            for root in np.roots(trimmed):
                if abs(root.imag) < REAL_ROOT * max(1.0, abs(root)):
                    angles.append(2 * math.atan(root.real))
        refined = []
        for angle in angles:
            point = np.array(q, dtype=float)
            point[k] = angle
            for _ in range(8):
                slope = float(self.derivatives[symbol](*point))
                if slope == 0:
                    break
                step = self.value(point) / slope
                point[k] -= step
                if abs(step) < NEWTON_STEP:
                    break
            if abs(self.value(point)) < FACTOR_ZERO:
                refined.append(math.remainder(point[k], 2 * math.pi))
        return sorted(set(np.round(refined, 15)))

    def sample_zero(self, sampler: Sampler, tries: int = 200) -> np.ndarray | None:
        """A configuration (n,) on the factor's zero set, the other joints random within the
        limits; None if ``tries`` attempts find none."""
        free = [s for s in self.half_angle]
        if not free:
            return None
        for attempt in range(tries):
            q = sampler.random_configuration()
            symbol = free[attempt % len(free)]
            k = self.symbols.index(symbol)
            roots = [r for r in self.roots_for(symbol, q)
                     if sampler.lower[k] <= r <= sampler.upper[k]]
            if roots:
                q[k] = roots[sampler.rng.integers(len(roots))]
                return q
        return None

    def curves(self, x: sp.Symbol, y: sp.Symbol, fixed: dict, lower, upper,
               count: int = 241) -> list[list]:
        """Polylines of the zero set in the (x, y) plane: lists of ``[x, y]`` in degrees.

        Sweeps each of ``x`` and ``y`` over ``count`` values between its ``lower`` and
        ``upper`` (arrays (n,), radians) and solves for the other; roots are joined into
        branches when they move less than 0.2 rad per step. ``fixed`` maps the other
        symbols to values (radians; missing ones are 0).
        """
        polylines = []
        for sweep, solve in ((x, y), (y, x)):
            ks, kv = self.symbols.index(sweep), self.symbols.index(solve)
            q = np.zeros(len(self.symbols))
            for symbol, value in fixed.items():
                q[self.symbols.index(symbol)] = value
            branches: list[list] = []
            open_branches: list[list] = []
            for value in np.linspace(lower[ks], upper[ks], count):
                q[ks] = value
                roots = [r for r in self.roots_for(solve, q) if lower[kv] <= r <= upper[kv]]
                next_open = []
                for root in roots:
                    point = (value, root) if sweep == x else (root, value)
                    best = None
                    for branch in open_branches:
                        last = branch[-1]
                        jump = abs(root - (last[1] if sweep == x else last[0]))
                        if jump < 0.2 and (best is None or jump < best[0]):
                            best = (jump, branch)
                    if best is not None and best[1] not in next_open:
                        best[1].append(point)
                        next_open.append(best[1])
                    else:
                        branch = [point]
                        branches.append(branch)
                        next_open.append(branch)
                open_branches = next_open
            polylines += [[[round(math.degrees(a), 6), round(math.degrees(b), 6)]
                           for a, b in branch] for branch in branches if len(branch) > 1]
        return polylines


def common_zero(solvers: list[FactorSolver], sampler: Sampler,
                tries: int = 200) -> np.ndarray | None:
    """A configuration (n,) where all the given factors vanish (other joints random), or None.

    Each factor, fewest variables first, is solved for one of its joints not yet used.
    """
    robot = sampler.robot
    for _ in range(tries):
        q = sampler.random_configuration()
        used: set[int] = set()
        ok = True
        for solver in sorted(solvers, key=lambda f: len(f.half_angle)):
            free = [v for v in solver.half_angle if robot.symbols.index(v) not in used]
            if not free:
                ok = abs(solver.value(q)) < FACTOR_ZERO
                if not ok:
                    break
                continue
            symbol = free[sampler.rng.integers(len(free))]
            k = robot.symbols.index(symbol)
            roots = [r for r in solver.roots_for(symbol, q)
                     if sampler.lower[k] <= r <= sampler.upper[k]]
            if not roots:
                ok = False
                break
            q[k] = roots[sampler.rng.integers(len(roots))]
            used.add(k)
        if ok and all(abs(f.value(q)) < FACTOR_ZERO for f in solvers):
            return q
    return None
