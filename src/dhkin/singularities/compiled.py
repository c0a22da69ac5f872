r"""The singular sets of an arm, compiled into numpy functions of the joint values.

The distance to a singularity (:mod:`dhkin.singularities.proximity`) works on the zero set
of each non-constant factor of det J (and of each condition of a redundant arm: several
factors vanishing together). This module turns the exact analysis into those sets and
compiles each: its values, their gradients and (for one factor) the Hessian, as numpy
functions of ``q`` (N, n), radians.

* :func:`singular_sets`: the sets of an analysis, in the order it lists them, with the exact
  roots (radians, whole circle) of each one-variable factor.
* :func:`compile_set`: a :class:`CompiledSet`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..robot import Robot
from .solve import exact_solutions
from .trigpoly import TrigVariables

__all__ = ["SingularSet", "CompiledSet", "singular_sets", "compile_set"]


@dataclass(frozen=True)
class SingularSet:
    """The zero set of one factor (or of a condition: several factors at once).

    ``expressions`` the factor(s) in the joint symbols; ``label`` the expression (or
    condition) as ``dhkin singularities`` prints it; ``kind`` its class (``"shoulder"``,
    ``"elbow"``, ``"wrist"``, ``"other"``, or the kinds of a condition joined by ``+``);
    ``joint`` (0-based) and ``roots`` (radians, whole circle) for a one-variable factor.
    """

    expressions: tuple[sp.Expr, ...]
    label: str
    kind: str
    joint: int | None = None
    roots: tuple[float, ...] = ()

    @property
    def equation(self) -> str:
        """The set as an equation: ``label = 0`` for one factor, the label itself for a
        condition (it already reads ``f1 = 0 and f2 = 0``)."""
        return self.label if len(self.expressions) > 1 else f"{self.label} = 0"


def _one_variable(robot: Robot, expressions, variables) -> tuple[int | None, tuple]:
    """The joint (0-based) and its exact roots on the whole circle (radians) when the set is
    one factor in one joint, else ``(None, ())``."""
    symbols = list(robot.symbols)
    free = set().union(*(e.free_symbols for e in expressions)) & set(symbols)
    if len(expressions) != 1 or len(free) != 1:
        return None, ()
    (symbol,) = free
    joint = symbols.index(symbol)
    whole = dataclasses.replace(robot.joints[joint], limits=(-sp.pi, sp.pi))
    roots = tuple(float(r) for r in exact_solutions(expressions[0], symbol, whole, variables))
    return joint, roots


def singular_sets(robot: Robot, analysis) -> list[SingularSet]:
    """The singular sets of ``analysis`` (:func:`dhkin.singularities.analyse` of ``robot``):
    one per non-constant factor, then one per condition of a redundant arm."""
    variables = TrigVariables.of(robot)
    found = []
    for factor in analysis.factors:
        if factor.variables:
            expressions = (factor.expression,)
            found.append(SingularSet(expressions, sp.sstr(factor.expression), factor.kind,
                                     *_one_variable(robot, expressions, variables)))
    for condition in analysis.conditions or ():
        expressions = tuple(condition.factors)
        found.append(SingularSet(expressions, condition.condition,
                                 "+".join(sorted(set(condition.kinds))),
                                 *_one_variable(robot, expressions, variables)))
    return found


def first_degree(expression: sp.Expr, symbol: sp.Symbol) -> bool:
    """Whether ``expression`` is ``A cos(symbol) + B sin(symbol) + C`` (A, B, C free of it)."""
    c, s = sp.Symbol("_c"), sp.Symbol("_s")
    expanded = sp.expand(sp.expand_trig(expression)).subs({sp.cos(symbol): c,
                                                           sp.sin(symbol): s})
    if expanded.has(symbol):
        return False
    return sp.Poly(expanded, c, s).total_degree() <= 1


def _columns(outputs, count: int) -> np.ndarray:
    """The outputs of a lambdified list (scalars or (N,) arrays) as one (N, m) array."""
    values = np.empty((count, len(outputs)))
    for i, v in enumerate(outputs):
        values[:, i] = v
    return values


@dataclass(frozen=True)
class CompiledSet:
    """One :class:`SingularSet` with its numpy functions; every ``q`` is (N, n), radians.

    ``linear`` the joints (0-based) in which the first factor is of first degree
    (``A c_k + B s_k + C``); ``present`` the joints any factor has.
    """

    set: SingularSet
    functions: tuple[Callable, ...]
    combined: Callable
    second: Callable | None
    present: tuple[int, ...]
    linear: tuple[int, ...]

    def values(self, q: np.ndarray) -> np.ndarray:
        """The factor values at ``q``: shape (N, m)."""
        columns = q.T
        return np.stack([np.broadcast_to(np.asarray(f(*columns), dtype=float), q.shape[:1])
                         for f in self.functions], axis=-1)

    def first_values(self, q: np.ndarray) -> np.ndarray:
        """The first factor's values at ``q``: shape (N,)."""
        return np.broadcast_to(np.asarray(self.functions[0](*q.T), dtype=float), q.shape[:1])

    def values_and_gradients(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Values (N, m) and gradients (N, m, n) at ``q``, from one compiled function
        (common subexpressions shared)."""
        rows = self.combined(*q.T)
        out = np.empty((q.shape[0], len(rows), q.shape[1] + 1))
        for i, row in enumerate(rows):
            for k, value in enumerate(row):
                out[:, i, k] = value
        return out[:, :, 0], out[:, :, 1:]

    def with_hessian(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For one factor: its value (N,), gradient (N, k) and Hessian (N, k, k) in the
        ``k`` joints of :attr:`present`, at ``q``."""
        k = len(self.present)
        values = _columns(self.second(*q.T), q.shape[0])
        return values[:, 0], values[:, 1:1 + k], values[:, 1 + k:].reshape(-1, k, k)


def compile_set(robot: Robot, singular: SingularSet) -> CompiledSet:
    """The numpy functions of ``singular`` (the joint symbols of ``robot`` in order)."""
    symbols = list(robot.symbols)
    expressions = singular.expressions
    functions = tuple(sp.lambdify(symbols, e, "numpy") for e in expressions)
    combined = sp.lambdify(symbols, [[e] + [sp.diff(e, x) for x in symbols]
                                     for e in expressions], "numpy", cse=True)
    present = [x for x in symbols if any(e.has(x) for e in expressions)]
    second = None
    if len(expressions) == 1:
        (e,) = expressions
        second = sp.lambdify(symbols, [e] + [sp.diff(e, x) for x in present]
                             + [sp.diff(e, x, y) for x in present for y in present],
                             "numpy", cse=True)
    linear = tuple(k for k, x in enumerate(symbols)
                   if expressions[0].has(x) and first_degree(expressions[0], x))
    return CompiledSet(singular, functions, combined, second,
                       tuple(symbols.index(x) for x in present), linear)
