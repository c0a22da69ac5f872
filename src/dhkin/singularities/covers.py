r"""The sets of factors that cover every minor: enumerated, shown empty, or singular alone.

Conventions: factors are canonical forms (:func:`~dhkin.singularities.exact.canonical_form`,
largest coefficient +1) in the joint symbols; ``holders[f]`` the minors (indices) that ``f``
divides; configurations (n,) in radians.

The mathematics
---------------
A task matrix that is not square loses rank exactly where all its maximal minors vanish.
Each non-zero minor is a constant times a product of factors, so it vanishes exactly where
one of its factors does: the singular set is the union, over the *covers* (sets of factors
with a factor of every non-zero minor; :func:`minimal_covers` lists the minimal ones), of
the common zeros of the cover's factors. The singular set is empty, and the task rows never
lose rank, exactly when every minimal cover has no common zero; :func:`empty_reason` proves
that for one cover by one of three exact arguments (or gives up):

* a factor in one joint has no exact solution inside its limits;
* a factor in revolute joints is ``c0 + sum a_i cos(...) + b_i sin(...)`` with
  ``|c0| > sum |a_i| + |b_i|``, so it never vanishes;
* two factors in the same one joint have no common exact solution.

When a minor is a non-zero constant there is no cover at all. A factor of a cover may also
vanish with every minor on its own zero set (or on a component of it) although it is not
a factor of every minor, for example when the factorisation leaves a product such as
``sin(theta2 + theta3) * (a2 c2 + ...)`` whole: :func:`singular_alone` checks that
numerically on sampled points of the factor's zero set.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..robot import Robot
from ..tolerances import ANGLE, SEARCH_SINGULAR
from .solve import FactorSolver, Sampler

__all__ = ["minimal_covers", "empty_reason", "never_zero", "singular_alone", "MAX_COVERS",
           "ALONE_SAMPLES"]

#: The most minimal covers :func:`minimal_covers` lists (beyond: the list is incomplete).
MAX_COVERS = 400
#: How many points of a factor's zero set :func:`singular_alone` samples.
ALONE_SAMPLES = 6


def minimal_covers(holders: dict[sp.Expr, frozenset[int]], alive: list[int],
                   limit: int = MAX_COVERS) -> tuple[list[frozenset], bool]:
    """The minimal sets of factors (keys of ``holders``) that have a factor of every minor
    in ``alive``, and whether the list is complete (at most ``limit`` of them, and at most
    ``50 * limit`` branches searched). No cover at all when some minor in ``alive`` has no
    factor (it is a non-zero constant).

    >>> a, b, c = sp.symbols("a b c")
    >>> covers, complete = minimal_covers({a: frozenset({0, 1}), b: frozenset({1}),
    ...                                    c: frozenset({2})}, [0, 1, 2])
    >>> sorted(sorted(map(str, cover)) for cover in covers), complete
    ([['a', 'c']], True)
    """
    order = {f: i for i, f in enumerate(holders)}  # a fixed order, cheap to compare
    factors_of = {k: [f for f, minors in holders.items() if k in minors] for k in alive}
    found: set[frozenset] = set()
    budget = [50 * limit]

    def extend(chosen: frozenset) -> bool:
        budget[0] -= 1
        if budget[0] < 0 or len(found) > limit:
            return False
        open_minors = [k for k in alive if not any(k in holders[f] for f in chosen)]
        if not open_minors:
            found.add(chosen)
            return True
        k = min(open_minors, key=lambda m: len(factors_of[m]))
        return all(extend(chosen | {f}) for f in factors_of[k])

    complete = extend(frozenset())
    minimal = [c for c in found if not any(other < c for other in found)]
    return sorted(minimal, key=lambda c: (len(c), sorted(order[f] for f in c))), \
        complete and len(found) <= limit


def never_zero(form: sp.Expr) -> bool:
    """``|constant term| > sum of |coefficients|`` of a Fourier form (a sum of numbers times
    cosines and sines of angle sums), so that it never vanishes; False for any other form.

    >>> theta = sp.Symbol("theta1")
    >>> never_zero(2 + sp.cos(theta)), never_zero(1 + sp.cos(theta))
    (True, False)
    """
    constant, bound = 0.0, 0.0
    for term, coefficient in sp.expand(form).as_coefficients_dict().items():
        if term == 1:
            constant += float(coefficient)
        elif term.func in (sp.cos, sp.sin) and coefficient.is_number:
            bound += abs(float(coefficient))
        else:
            return False
    return abs(constant) > bound


def empty_reason(robot: Robot, cover, solutions: dict, never: dict) -> str | None:
    """Why the factors of ``cover`` have no common zero inside the joint limits (see the
    module docstring), or None when no exact argument applies. ``solutions[f]`` is
    :func:`~dhkin.singularities.naming.one_variable_solutions` of each factor (``{}`` for
    one in several joints), ``never[f]`` :func:`never_zero` of it."""
    by_joint: dict[sp.Symbol, list] = {}
    for form in cover:
        if solutions[form]:
            ((symbol, values),) = solutions[form].items()
            if not values:
                return f"{sp.sstr(form)} has no zero in the joint range"
            by_joint.setdefault(symbol, []).append((form, [float(v) for v in values]))
        elif never[form]:
            return f"{sp.sstr(form)} is never zero (its constant outweighs its other terms)"
    for symbol, listed in by_joint.items():
        common = listed[0][1]
        for _, values in listed[1:]:
            common = [v for v in common if any(abs(v - w) < ANGLE for w in values)]
        if len(listed) > 1 and not common:
            return (" and ".join(f"{sp.sstr(f)} = 0" for f, _ in listed)
                    + f" have no common solution for {symbol}")
    return None


def singular_alone(solver: FactorSolver, sampler: Sampler,
                   samples: int = ALONE_SAMPLES) -> tuple[list[np.ndarray], int]:
    """The sampled points of the zero set of ``solver``'s factor (inside the limits) where
    the task rows of ``sampler`` lose rank (smallest singular value below
    :data:`~dhkin.tolerances.SEARCH_SINGULAR`), and how many points were sampled."""
    points = [solver.sample_zero(sampler, tries=20) for _ in range(samples)]
    points = [q for q in points if q is not None]
    singular = [q for q in points if np.linalg.svd(sampler.jacobian(q),
                                                   compute_uv=False)[-1] < SEARCH_SINGULAR]
    return singular, len(points)
