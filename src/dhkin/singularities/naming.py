r"""Naming a factor from its zeros: the one rule for 6-joint arms and for redundant ones.

A factor of det J (or of the minors of a redundant arm) is named by the geometry of the arm
at configurations where it vanishes (:func:`~dhkin.singularities.classify.classify`):

* at the zeros found inside the joint limits (the first one's class and sentence; when
  several sampled zeros of one zero set have different classes, the description says so);
* when it has none inside the limits, at a zero over whole turns of the revolute joints,
  and the description says where (degrees);
* ``"other"`` when it has no real zero at all.

Conventions: configurations ``q`` (n,) in radians; ``columns`` the joints of a sub-arm
(0-based) for a redundant arm, None for all; ``rows`` the task rows (0..5).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import sympy as sp

from ..robot import Robot
from .classify import classify
from .solve import exact_solutions
from .trigpoly import TrigVariables

__all__ = ["factor_symbols", "one_variable_solutions", "name_factor", "degrees",
           "NO_REAL_ZERO"]

#: The description of a factor with no real zero, inside the joint limits or outside.
NO_REAL_ZERO = "no real solution inside the joint limits"


def degrees(q) -> tuple[float, ...]:
    """Joint values ``q`` (n,) in degrees, rounded to 9 decimals (as the JSON shows them)."""
    return tuple(round(math.degrees(x), 9) for x in q)


def factor_symbols(robot: Robot, expression: sp.Expr) -> tuple[sp.Symbol, ...]:
    """The joint symbols of ``robot`` in ``expression``, in joint order."""
    return tuple(s for s in robot.symbols if s in expression.free_symbols)


def one_variable_solutions(robot: Robot, expression: sp.Expr,
                           variables: TrigVariables) -> dict[sp.Symbol, list[sp.Expr]]:
    """``{symbol: exact solutions inside the limits}`` for a factor in one joint variable
    (:func:`~dhkin.singularities.solve.exact_solutions`: radians, or metres), ``{}`` for a
    factor in several.

    >>> from dhkin import load_robot
    >>> our = load_robot("our")
    >>> one_variable_solutions(our, sp.sin(our.symbols[4]), TrigVariables.of(our))
    {theta5: [0, pi]}
    """
    symbols = factor_symbols(robot, expression)
    if len(symbols) != 1:
        return {}
    k = robot.symbols.index(symbols[0])
    return {symbols[0]: exact_solutions(expression, symbols[0], robot.joints[k], variables,
                                        scale=robot.length_scale)}


def _outside_text(description: str, q) -> str:
    shown = ", ".join(f"{x:.2f}" for x in degrees(q))
    return (f"{description}; no zero inside the joint limits (named at a zero outside them: "
            f"{shown} deg)")


def name_factor(robot: Robot, samples: list, outside: Callable[[], np.ndarray | None],
                generic_pairs, columns: list[int] | None,
                rows: tuple[int, ...]) -> tuple[str, str]:
    """``(kind, description)`` of a factor from its zeros ``samples`` inside the joint limits
    (configurations (n,), rad), or, when there are none, from the zero ``outside()`` finds
    over whole turns (called only then; None when there is none).

    The 6-joint analysis and the redundant one used to word the zero outside the limits
    differently, and the redundant one left a factor without any real zero undescribed
    (an empty sentence); this is the one rule for both, with the place of the zero outside
    the limits, which the reader needs to judge it.
    """
    if samples:
        named = classify(robot, samples[0], generic_pairs, columns, rows)
        kind, description = named.kind, named.description
        if len(samples) > 1:  # one zero set may hold several kinds: name every sample
            kinds = [classify(robot, q, generic_pairs, columns, rows).kind for q in samples]
            counts = {k: kinds.count(k) for k in dict.fromkeys(kinds)}
            if len(counts) > 1:
                listed = ", ".join(f"{k} at {m}" for k, m in counts.items())
                description = (f"several kinds on this zero set ({listed} of the "
                               f"{len(samples)} sampled points); at the first: "
                               + description)
        return kind, description
    witness = outside()
    if witness is None:
        return "other", NO_REAL_ZERO
    named = classify(robot, witness, generic_pairs, columns, rows)
    return named.kind, _outside_text(named.description, witness)
