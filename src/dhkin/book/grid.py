"""What a threshold on a grid finds: counts, the band model, and where it fails (aliasing).

The paper (section VI.A.1, Table 4) keeps the points of a 1-degree grid where
``|det J11| < 1e-6``. Near a point of the zero set, ``|det| < delta`` holds in a band of
half-width ``w = delta / |grad det|``; a grid of spacing ``h`` (radians) has ``1 / h**2``
points per unit area, so a zero curve is expected to give::

    N = (2 delta / h**2) * integral ds / |grad det|

grid points (:func:`band_model`). That *band model* assumes the grid points are spread
evenly across the band, which holds when the zero curves cross the grid rows and columns at
an angle. A zero curve **parallel to the grid rows** (an elbow line ``theta3 = const``)
breaks it: then a whole row is in the band or none is, and the count depends on how close a
row comes to the line. Shifting the grid by a fraction of a step (:func:`grid_counts`,
:func:`grid_shift_figure`) shows this *aliasing*.

Angles are degrees in the arguments and results of this module (it models a grid of
degrees); the determinant is a sympy expression in the robot's symbols, radians inside.
"""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go
import sympy as sp

from ..viz import PALETTE
from ..zerosets import expression_function, zero_curves

__all__ = ["grid_counts", "band_model", "grid_shift_figure", "elbow_line_reach", "table4_reason"]


def grid_counts(determinant, shifts_deg, *, variables=("theta2", "theta3"), shift="theta3",
                step_deg: float = 1.0, threshold: float = 1e-6) -> np.ndarray:
    """How many grid points have ``|determinant| < threshold``, for each grid shift.

    The grid is the paper's: ``0, step_deg, ...`` below 360 degrees in both ``variables``
    (a sympy expression in exactly those two symbols, radians inside). For each value ``s``
    of ``shifts_deg`` (degrees, shape (k,)) the grid of the variable named ``shift`` is moved
    to ``s, s + step_deg, ...``; the other stays. Shift 0 is :func:`dhkin.book.paper.grid_search`.

    Returns an int array of shape (k,).

    >>> x, y = sp.symbols("theta2 theta3")
    >>> grid_counts(sp.sin(y), [0.0, 0.5], step_deg=1.0, threshold=1e-3).tolist()
    [720, 0]
    """
    function = expression_function(determinant, *variables, None)
    if shift not in [str(v) for v in variables]:
        raise ValueError(f"shift must name one of {variables}, got {shift!r}")
    grid = np.arange(0.0, 360.0 - 1e-9, step_deg)
    moved_first = shift == str(variables[0])
    counts = []
    for s in np.atleast_1d(np.asarray(shifts_deg, dtype=float)):
        first = grid + s if moved_first else grid
        second = grid if moved_first else grid + s
        a, b = np.meshgrid(np.deg2rad(first), np.deg2rad(second), indexing="ij")
        values = function(a, b)
        counts.append(int(np.count_nonzero(np.abs(values) < threshold)))
    return np.asarray(counts, dtype=int)


def band_model(robot, analysis, *, step_deg: float = 1.0, threshold: float = 1e-6,
               near_theta3_deg: float | None = None, window_deg: float = 3.0,
               count: int = 1441) -> dict:
    """The band model's numbers for ``det J11`` of ``analysis`` over (theta2, theta3).

    ``analysis`` is :func:`dhkin.singularities.analyse` of ``robot`` (a decoupled arm);
    the zero set is :func:`dhkin.zerosets.zero_curves` (``count`` samples per sweep), and the
    slope ``|grad det|`` (m³ per radian) is evaluated at the middle of every segment.

    Returns a dict: ``"length_deg"`` (curve length per factor kind, degrees of arc in the
    (theta2, theta3) plane), ``"median_slope"`` (m³/rad), ``"median_half_width_deg"``
    (``delta / |grad det|`` in degrees), ``"expected"`` (the model's ``N`` for grid spacing
    ``step_deg``), ``"expected_near"`` (the part of ``N`` from within ``window_deg`` of the
    line ``theta3 = near_theta3_deg``, or None) and ``"found"`` (the grid's actual count).
    """
    theta = robot.symbols
    determinant = analysis.blocks["det_J11"]
    gradient = sp.lambdify(theta[1:3], [sp.diff(determinant, t) for t in theta[1:3]], "numpy")
    curves = zero_curves(robot, analysis.factors, lower_deg=0, count=count)
    lengths, middles, ds = {}, [], []
    for curve in curves:
        for line in curve["polylines"]:
            line = np.deg2rad(line)
            step = np.hypot(*np.diff(line, axis=0).T)
            lengths[curve["kind"]] = lengths.get(curve["kind"], 0.0) + np.degrees(step.sum())
            middles.append((line[1:] + line[:-1]) / 2)
            ds.append(step)
    middles, ds = np.concatenate(middles), np.concatenate(ds)
    slope = np.hypot(*(np.broadcast_to(g, ds.shape) for g in gradient(*middles.T)))
    h = np.deg2rad(step_deg)
    contribution = 2 * threshold / slope * ds / h**2
    near = None
    if near_theta3_deg is not None:
        close = np.abs(np.degrees(middles[:, 1]) - near_theta3_deg) < window_deg
        near = float(contribution[close].sum())
    return {
        "length_deg": lengths,
        "median_slope": float(np.median(slope)),
        "median_half_width_deg": float(np.degrees(np.median(threshold / slope))),
        "expected": float(contribution.sum()),
        "expected_near": near,
        "found": int(grid_counts(determinant, [0.0], variables=theta[1:3], step_deg=step_deg,
                                 threshold=threshold)[0]),
    }


def elbow_line_reach(robot) -> dict:
    """Distances (m) from the shoulder to the wrist centre when the elbow factor vanishes.

    For a 6-joint arm of the WAM's kind (upper arm ``a2``, forearm ``(a3, d4)``), the elbow
    singularity puts the forearm in line with the upper arm: stretched,
    ``|SW| = a2 + sqrt(a3² + d4²)``, or folded, ``|SW| = |a2 - sqrt(a3² + d4²)|``. Returns
    ``{"a2", "forearm", "stretched", "folded"}`` in metres.
    """
    a2 = float(robot.joints[1].a)
    forearm = float(np.hypot(float(robot.joints[2].a), float(robot.joints[3].d)))
    return {"a2": a2, "forearm": forearm, "stretched": a2 + forearm,
            "folded": abs(a2 - forearm)}


def grid_shift_figure(counts: dict, shifts_deg, *, line_deg: float | None = None,
                      step_deg: float = 1.0, height: int = 420,
                      title: str | None = None) -> go.Figure:
    """Grid points kept against the grid's shift in theta3, one line per arm, log scale.

    ``counts`` maps a label to the counts of :func:`grid_counts` over ``shifts_deg``
    (degrees, shape (k,)); a count of 0 is drawn at 0.5 (marked in the hover text) so the
    log axis can show it. ``line_deg`` (degrees) marks the shift that puts a grid row exactly
    on the line ``theta3 = line_deg``.
    """
    shifts = np.asarray(shifts_deg, dtype=float)
    colours = [PALETTE["link"], PALETTE["flange"], PALETTE["accent"], PALETTE["z_axis"]]
    traces = []
    for k, (label, values) in enumerate(counts.items()):
        values = np.asarray(values, dtype=float)
        traces.append(go.Scatter(
            x=shifts.astype(np.float32), y=np.where(values > 0, values, 0.5).astype(np.float32),
            customdata=values.astype(np.int32), mode="lines+markers", name=label,
            marker={"size": 4}, line={"color": colours[k % 4], "width": 2},
            hovertemplate="shift %{x:.3f} deg<br>%{customdata} points kept"
                          f"<extra>{label}</extra>"))
    shapes = []
    if line_deg is not None:
        on_row = (line_deg % step_deg)
        shapes.append({"type": "line", "x0": on_row, "x1": on_row, "yref": "paper", "y0": 0,
                       "y1": 1, "line": {"color": PALETTE["muted"], "dash": "dot"}})
    layout = {
        "xaxis": {"title": {"text": "shift of the θ3 grid (deg)"}, "range": [0, step_deg]},
        "yaxis": {"title": {"text": "grid points with |det J11| < 10⁻⁶"}, "type": "log"},
        "height": height, "shapes": shapes, "plot_bgcolor": "white",
        "margin": {"l": 70, "r": 10, "t": 60 if title else 30, "b": 50},
        "title": {"text": title, "x": 0, "xanchor": "left"} if title else None,
        "legend": {"orientation": "h", "x": 0, "y": -0.18, "yanchor": "top"},
    }
    return go.Figure(data=traces, layout=layout)


def table4_reason(robot, analysis, found_deg, *, short: bool = False) -> str:
    """Why the paper's grid search keeps the points it keeps (Markdown, numbers computed).

    ``robot`` and ``analysis`` are the listing's arm and its :func:`analyse` result;
    ``found_deg`` the kept points (degrees, shape (k, 2), from
    :func:`dhkin.book.paper.grid_search`). The one explanation the book gives for Table 4,
    on every page that needs it: the points lie along the listing's *folded* elbow line,
    where the wrist centre is so close to the shoulder that the shoulder factor is small
    too, so ``|det J11|``, a product of the two, is small along the whole line.
    """
    elbow = next(f for f in analysis.factors if f.kind == "elbow")
    theta3 = robot.symbols[2]
    lines = sorted(float(v) % 360 for v in elbow.solutions_deg[str(theta3)])
    found = np.asarray(found_deg, dtype=float)
    near = min(lines, key=lambda v: np.abs(found[:, 1] - v).max())
    reach = elbow_line_reach(robot)
    spread = np.abs(found[:, 1] - near).max()
    theta2 = found[:, 0]
    text = (f"the {len(found)} points run from $\\theta_2 = {theta2.min():g}°$ to "
            f"${theta2.max():g}°$, all within ${spread:.1f}°$ of the elbow line "
            f"$\\theta_3 = {near:.2f}°$, where the listing's arm is folded back: the wrist "
            f"centre is only ${100 * reach['folded']:.1f}$ cm from the shoulder")
    if short:
        return (text + ", so the shoulder factor is small too and $|\\det J_{11}|$ is small "
                "along the whole line")
    return (text[0].upper() + text[1:] + " ($|a_2 - \\sqrt{a_3^2 + d_4^2}| = "
            f"{reach['a2']:.4f} - {reach['forearm']:.4f}$ m). Its distance from axis 1, the "
            "shoulder factor, is then tiny as well, so $|\\det J_{11}|$, the product of the two "
            "factors, is small along the whole line, and the threshold catches it there. How "
            "many of those points a grid keeps depends on how close its rows come to the line.")
