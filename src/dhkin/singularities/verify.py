r"""The numeric check of a factor: the SVD of J where the factor vanishes.

Conventions: configurations (n,) in radians; J is the base-frame flange Jacobian
(:meth:`dhkin.robot.Robot.jacobian`), rows ``[v; omega]``. A factor passes when the
smallest singular value is below :data:`~dhkin.tolerances.SINGULAR_VALUE` at
every checked configuration.
"""

from __future__ import annotations

import math

import numpy as np

from ..spatial import sign_normalised
from ..tolerances import SINGULAR_VALUE
from .result import Verification
from .solve import Sampler

__all__ = ["verify"]


def verify(solutions: dict, sampler: Sampler, samples=None) -> Verification | None:
    """SVD check at each exact solution (twice, the other joints random), or, when there are
    no ``solutions`` (an empty dict), at the sampled zero-set points ``samples``.

    ``solutions`` is :attr:`dhkin.singularities.Factor.solutions` (one symbol). Returns None
    when there is nothing to check.

    >>> import sympy as sp
    >>> from dhkin import load_robot
    >>> our = load_robot("our")
    >>> check = verify({our.symbols[4]: [sp.Integer(0), sp.pi]}, Sampler(our))
    >>> check.checked, check.passed, check.rank_drop
    (4, True, 1)
    """
    robot = sampler.robot
    configurations = []
    if solutions:
        (symbol, values), = solutions.items()
        k = robot.symbols.index(symbol)
        for value in values:
            for _ in range(2):
                q = sampler.random_configuration()
                q[k] = float(value)
                configurations.append(q)
    elif samples:
        configurations = samples
    if not configurations:
        return None
    worst, best = 0.0, None
    for q in configurations:
        u, sigma, vt = sampler.singular_values(q)
        worst = max(worst, float(sigma[-1]))
        if best is None:
            rank_drop = int(np.sum(sigma < SINGULAR_VALUE))
            best = (rank_drop, sign_normalised(u[:, len(sigma) - 1]), sign_normalised(vt[-1]), q)
    rank_drop, lost, null, q = best
    # a wide task (fewer rows than joints) has a null space everywhere: its last right
    # singular vector is a generic null motion, not the singular one; none is reported
    wide = len(sampler.rows) < robot.n
    return Verification(checked=len(configurations), max_sigma_min=worst, rank_drop=rank_drop,
                        lost_motion=tuple(round(float(x), 12) for x in lost),
                        null_motion=None if wide else tuple(round(float(x), 12) for x in null),
                        configuration_deg=tuple(round(math.degrees(x), 9) for x in q))
