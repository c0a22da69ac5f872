"""Zero sets of singularity factors: values on a grid of two joint angles, the zero
curves in that plane, and the zeros met when one joint moves.

Angles: radians inside expressions; grids and curves are in degrees (as figures show them).
The factors are :class:`dhkin.singularities.Factor` objects of :func:`dhkin.singularities.analyse`.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .robot import Robot
from .singularities import FactorSolver, TrigVariables
from .tolerances import ROOT_ANGLE, SWEEP_STEP_DEG, ZERO

__all__ = ["expression_function", "determinant_grid", "wrap_polyline", "zero_curves",
           "zeros_along"]


def expression_function(expression, x, y, fixed_deg):
    """A numpy function ``f(x_rad, y_rad)`` of ``expression`` (sympy, radians inside) with
    every other symbol fixed at ``fixed_deg`` (degrees; a missing one is a ValueError); it
    broadcasts its arguments and returns floats of their shape. The one grid evaluator of
    the package: the determinant figures, the paper's grid search and its shifted grids.
    """
    expression = sp.sympify(expression)
    names = {str(x), str(y)}
    fixed = {str(k): float(v) for k, v in (fixed_deg or {}).items()}
    missing = sorted(str(s) for s in expression.free_symbols
                     if str(s) not in names and str(s) not in fixed)
    if missing:
        raise ValueError(f"give fixed_deg values (degrees) for {', '.join(missing)}")
    values = {s: np.deg2rad(fixed[str(s)]) for s in expression.free_symbols if str(s) in fixed}
    function = sp.lambdify([sp.Symbol(str(x)), sp.Symbol(str(y))], expression.subs(values),
                           "numpy")

    def evaluate(a, b):
        a, b = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
        return np.broadcast_to(np.asarray(function(a, b), dtype=float), a.shape)

    return evaluate


def determinant_grid(expression, x="theta2", y="theta3", *, fixed_deg=None,
                     step_deg: float = 5.0, lower_deg: float = -180.0,
                     span_deg: float = 360.0):
    """``expression`` evaluated on a grid of two joint angles.

    ``expression`` is a sympy expression in the joint symbols (radians inside, e.g.
    ``analyse(robot).determinant``); ``x`` and ``y`` name the two swept angles, which run
    from ``lower_deg`` to ``lower_deg + span_deg`` inclusive in steps of ``step_deg``
    (degrees); every other symbol must be given in ``fixed_deg`` (degrees).

    Returns ``(xs_deg, ys_deg, values)`` with ``values[i, j]`` at ``(xs_deg[j], ys_deg[i])``,
    shape ``(len(ys_deg), len(xs_deg))``, as plotly's surfaces and heatmaps expect.

    >>> import sympy as sp
    >>> xs, ys, z = determinant_grid(sp.Symbol("theta2"), step_deg=90)
    >>> xs.tolist(), z.shape, round(float(z[0, -1]), 6)
    ([-180.0, -90.0, 0.0, 90.0, 180.0], (5, 5), 3.141593)
    """
    count = int(round(span_deg / step_deg)) + 1
    axis = lower_deg + step_deg * np.arange(count)
    function = expression_function(expression, x, y, fixed_deg)
    grid_x, grid_y = np.meshgrid(axis, axis)
    return axis, axis.copy(), function(np.deg2rad(grid_x), np.deg2rad(grid_y))


def wrap_polyline(points: np.ndarray, lower_deg: float, span_deg: float = 360.0):
    """Map a polyline (m, 2) into [lower, lower + span) per coordinate; split at the wraps."""
    wrapped = np.mod(points - lower_deg, span_deg) + lower_deg
    jumps = np.any(np.abs(np.diff(wrapped, axis=0)) > span_deg / 2, axis=1)
    cuts = np.flatnonzero(jumps) + 1
    return [piece for piece in np.split(wrapped, cuts) if len(piece) > 1]


def zero_curves(robot: Robot, factors, x="theta2", y="theta3", *, fixed_deg=None,
                lower_deg: float = -180.0, count: int = 721) -> list[dict]:
    """The zero sets of singularity factors in the plane of two joint angles, in degrees.

    ``factors`` are :class:`dhkin.singularities.Factor` objects (e.g. ``analyse(robot).factors``);
    constants and factors in neither ``x`` nor ``y`` are skipped. A factor in one of the two
    angles gives straight lines at its exact solutions; a factor in both is traced by
    solving it for one angle while sweeping the other (``count`` samples over 360 degrees,
    both ways round, keeping from each sweep only the part of the curve it samples well:
    slopes up to 1). Other variables of a factor take the values ``fixed_deg`` (degrees).

    Returns one dict per factor: ``{"kind", "polylines", "variable", "values_deg"}``, with
    ``polylines`` a list of float arrays of shape (m, 2) (x, y in degrees), inside
    ``[lower_deg, lower_deg + 360)`` (curves are cut where they wrap round); for a factor
    in one of the two angles, ``variable`` names it and ``values_deg`` lists its lines
    (degrees, sorted), else both are None. (The figures' legend text is
    :func:`dhkin.viz.scene.curve_label`.)

    >>> from dhkin import load_robot
    >>> from dhkin.singularities import analyse
    >>> wam = load_robot("wam6")
    >>> [c["kind"] for c in zero_curves(wam, analyse(wam).factors, count=181)]
    ['shoulder', 'elbow']
    """

    names = (str(x), str(y))
    fixed = {str(k): float(v) for k, v in (fixed_deg or {}).items()}
    variables = TrigVariables.of(robot)
    result = []
    for factor in factors:
        present = {str(s) for s in factor.expression.free_symbols}
        if not present & set(names):
            continue
        if present & set(names) == set(names):
            missing = sorted(present - set(names) - set(fixed))
            if missing:
                raise ValueError(f"give fixed_deg values (degrees) for {', '.join(missing)}")
            pieces = _traced(robot, factor, variables, names, fixed, count)
            polylines = [w for piece in pieces for w in wrap_polyline(piece, lower_deg)]
            result.append({"kind": factor.kind, "polylines": polylines, "variable": None,
                           "values_deg": None})
            continue
        (name,) = present & set(names)
        if present - {name}:
            continue  # depends on another variable too: not a fixed line in this plane
        polylines, shown = _fixed_lines(factor, name, names, lower_deg)
        result.append({"kind": factor.kind, "polylines": polylines, "variable": name,
                       "values_deg": sorted(shown)})
    return result


def _traced(robot: Robot, factor, variables, names, fixed: dict, count: int) -> list:
    """The zero set of a factor in both angles ``names``: polylines (m, 2) in degrees over
    one turn, each part from the sweep that samples it well (slopes up to 1)."""
    symbols = {str(s): s for s in robot.symbols}
    lower, upper = np.full(robot.n, -np.pi), np.full(robot.n, np.pi)
    step = 360.0 / (count - 1)
    solver = FactorSolver(factor.expression, robot, variables)
    values = {symbols[k]: np.deg2rad(v) for k, v in fixed.items() if k in symbols}
    raw = solver.curves(symbols[names[0]], symbols[names[1]], values, lower, upper,
                        count=count)
    pieces = []
    for curve in raw:
        curve = np.asarray(curve, dtype=float)
        delta = np.abs(np.diff(curve, axis=0))
        sweeps_x = np.allclose(delta[:, 0], step, atol=SWEEP_STEP_DEG)
        keep = delta[:, 1] <= delta[:, 0] if sweeps_x else delta[:, 0] < delta[:, 1]
        # runs of kept segments -> polylines
        edges = np.flatnonzero(np.diff(np.concatenate([[0], keep.astype(int), [0]])))
        for start, stop in zip(edges[::2], edges[1::2], strict=True):
            pieces.append(curve[start:stop + 1])
    return pieces


def _fixed_lines(factor, name: str, names, lower_deg: float) -> tuple[list, list[float]]:
    """The lines of a factor in the one angle ``name`` at its exact solutions, across the
    plane of ``names``; and their values (degrees, inside ``[lower_deg, lower_deg + 360)``)."""
    roots = next(iter(factor.solutions.values()), [])
    polylines, shown = [], []
    line = np.array([lower_deg, lower_deg + 360.0])
    for root in roots:
        value = float(np.mod(np.degrees(float(root)) - lower_deg, 360.0) + lower_deg)
        shown.append(value)
        constant = np.full(2, value)
        polylines.append(np.column_stack([constant, line] if name == names[0]
                                         else [line, constant]))
    return polylines, shown


def zeros_along(robot: Robot, factors, variable, q) -> list[tuple[float, object]]:
    """Where each factor vanishes when only ``variable`` moves from ``q`` (radians).

    ``factors`` are :class:`dhkin.singularities.Factor` objects; constants and factors
    without ``variable`` are skipped. Returns ``(angle, factor)`` pairs, angles in radians in
    (-pi, pi], sorted, each a zero of the factor refined to machine precision.

    >>> from dhkin import load_robot
    >>> from dhkin.singularities import analyse
    >>> our = load_robot("our")
    >>> q = np.deg2rad([0, 60, 0, 30, 45, 0])
    >>> [(round(float(np.degrees(a)), 2), f.kind)
    ...  for a, f in zeros_along(our, analyse(our).factors, "theta3", q)]
    [(0.0, 'elbow'), (56.95, 'shoulder'), (143.69, 'shoulder'), (180.0, 'elbow')]
    """

    symbol = robot.symbols[robot.joint_index(variable)]
    q = np.asarray(robot.check_q(q), dtype=float)
    variables = TrigVariables.of(robot)
    found = []
    for factor in factors:
        if symbol not in factor.expression.free_symbols:
            continue
        solver = FactorSolver(factor.expression, robot, variables)
        roots = [float(a) for a in solver.roots_for(symbol, q)]
        # the half-angle substitution loses a root at pi when the degree drops; check it
        at_pi = q.copy()
        at_pi[robot.joint_index(variable)] = np.pi
        near_pi = any(abs(abs(a) - np.pi) < ROOT_ANGLE for a in roots)
        if abs(solver.value(at_pi)) < ZERO and not near_pi:
            roots.append(float(np.pi))
        found += [(a, factor) for a in roots]
    return sorted(found, key=lambda pair: pair[0])
