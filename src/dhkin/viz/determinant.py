"""Figures of singularities: det J over two joint angles, its zero curves, the lost motion.

Angles on axes and sliders are degrees (labelled); functions take radians. The zero curves
and the grid values come from :mod:`dhkin.zerosets`; the factors and their kinds from
:func:`dhkin.singularities.analyse`.
"""

from __future__ import annotations

from collections.abc import Sequence

import ipywidgets as widgets
import numpy as np
import plotly.graph_objects as go
import sympy as sp
from IPython.display import display

from ..kinematics import joint_axes, reach
from ..measures import lost_motion
from ..robot import Robot
from ..tolerances import HELPER_AXIS, SAME_DEGREES
from ..zerosets import determinant_grid, zeros_along
from .arm import arm_traces
from .scene import (
    DEFAULT_HEIGHT,
    DETERMINANT_COLOURSCALE,
    KIND_COLOURS,
    LOST_COLOURS,
    PALETTE,
    angle_label,
    angle_text,
    arrow_traces,
    cube_ranges,
    curve_label,
    frame_points,
    line_trace,
    plane_layout,
    scene_layout,
    segment,
    typed_array,
)

__all__ = ["determinant_surface_figure", "determinant_map_figure",
           "determinant_slider_figure", "interactive_determinant", "lost_motion_figure",
           "determinant_slice_figure"]


def joined_polylines(polylines, z=None) -> np.ndarray:
    """Polylines (m, 2) joined with NaN rows into one (M, 2) or (M, 3) float32 array."""
    rows = []
    for line in polylines:
        line = np.asarray(line, dtype=float)
        if z is not None:
            line = np.column_stack([line, np.full(len(line), z)])
        rows += [line, np.full((1, line.shape[1]), np.nan)]
    if not rows:
        return np.zeros((0, 2 if z is None else 3), dtype=np.float32)
    return np.concatenate(rows).astype(np.float32)


def determinant_surface_figure(
    expression,
    x="theta2",
    y="theta3",
    *,
    fixed_deg=None,
    curves: Sequence[dict] | None = None,
    step_deg: float = 2.5,
    lower_deg: float = -180.0,
    label: str = "det J",
    unit: str = "m³",
    height: int = DEFAULT_HEIGHT + 60,
    title: str | None = None,
) -> go.Figure:
    """A 3D surface of a determinant over two joint angles, with its zero-level curves.

    The surface is ``expression`` (sympy, radians inside; see :func:`determinant_grid`) on a
    ``step_deg`` grid over ``[lower_deg, lower_deg + 360]`` for ``x`` and ``y``, coloured
    with a diverging colour-blind-safe scale (red negative, white zero, blue positive).
    Hovering shows both angles (deg) and the value (``unit``).

    The zero set is drawn twice: on the surface (black: plotly's zero contour of the sampled
    surface) and in the plane of the angles (the floor of the box). In the plane, ``curves``
    (from :func:`zero_curves`: exact, one colour per singularity class) are drawn when
    given; otherwise the surface's contour is projected there.
    """
    xs, ys, values = determinant_grid(expression, x, y, fixed_deg=fixed_deg, step_deg=step_deg,
                                      lower_deg=lower_deg)
    top = float(np.nanmax(np.abs(values))) or 1.0
    floor = -1.2 * top  # curves in the plane, just above the floor of the box (-1.25 top)
    hover = (f"{angle_text(x)} = %{{x:.1f}} deg<br>{angle_text(y)} = %{{y:.1f}} deg<br>"
             f"{label} = %{{z:.3e}} {unit}<extra></extra>")
    surface = go.Surface(
        x=xs.astype(np.float32), y=ys.astype(np.float32), z=values.astype(np.float32),
        colorscale=DETERMINANT_COLOURSCALE, cmin=-top, cmax=top, cmid=0.0, name=label,
        colorbar={"title": {"text": f"{label} ({unit})"}, "len": 0.75, "thickness": 14},
        hovertemplate=hover, showscale=True,
    )
    # The zero level on the surface: plotly's contour of the sampled surface (a line drawn
    # at height 0 as a separate trace would be half hidden by the surface itself).
    # (start = end = 0 makes plotly draw extra levels at the extremes; a tiny band does not)
    surface.contours = {"z": {"show": True, "start": -1e-9 * top, "end": 1e-9 * top,
                              "size": top,
                              "color": "#000000", "width": 4, "usecolormap": False,
                              "project": {"z": curves is None}}}
    traces = [surface]
    for curve in curves or ():
        points = joined_polylines(curve["polylines"], floor)
        traces.append(go.Scatter3d(
            x=points[:, 0], y=points[:, 1], z=points[:, 2], mode="lines",
            name=f"{label} = 0 in the plane: {curve_label(curve)}", legendgroup=curve["kind"],
            line={"color": KIND_COLOURS.get(curve["kind"], KIND_COLOURS["other"]), "width": 6},
            connectgaps=False,
            hovertemplate=f"{angle_text(x)} = %{{x:.2f}} deg<br>{angle_text(y)} = "
                          f"%{{y:.2f}} deg<br>{curve_label(curve)}<extra></extra>",
        ))
    axis = {"range": [lower_deg, lower_deg + 360.0], "dtick": 90, "showspikes": False}
    layout = {
        "scene": {
            "xaxis": {**axis, "title": {"text": angle_label(x)}},
            "yaxis": {**axis, "title": {"text": angle_label(y)}},
            "zaxis": {"range": [-1.25 * top, 1.05 * top], "title": {"text": f"{label} ({unit})"},
                      "showspikes": False, "exponentformat": "power"},
            "aspectmode": "manual", "aspectratio": {"x": 1, "y": 1, "z": 0.55},
            "camera": {"eye": {"x": 1.35, "y": -1.4, "z": 0.8}},
        },
        "height": height,
        "margin": {"l": 10, "r": 10, "t": 60 if title else 30, "b": 10},
        "title": {"text": title, "x": 0, "xanchor": "left"} if title else None,
        "legend": {"orientation": "h", "x": 0, "y": 0.0, "yanchor": "top",
                   "font": {"size": 11}},
        "uirevision": "keep",
    }
    return go.Figure(data=traces, layout=layout)


#: Marker styles for point sets in :func:`determinant_map_figure`, in order.
_POINT_STYLES = (
    {"symbol": "circle-open", "size": 11, "color": "#D55E00", "line": {"width": 2}},
    {"symbol": "x", "size": 6, "color": "#000000"},
    {"symbol": "diamond-open", "size": 9, "color": "#0072B2", "line": {"width": 2}},
)


def determinant_map_figure(
    expression,
    x="theta2",
    y="theta3",
    *,
    fixed_deg=None,
    curves: Sequence[dict] = (),
    points: Sequence[tuple[str, np.ndarray]] = (),
    step_deg: float = 2.5,
    lower_deg: float = -180.0,
    label: str = "det J",
    unit: str = "m³",
    height: int = DEFAULT_HEIGHT + 60,
    title: str | None = None,
) -> go.Figure:
    """A map of a determinant in the plane of two joint angles (deg), with curves and points.

    The background is ``expression`` on a ``step_deg`` grid (see :func:`determinant_grid`),
    in the diverging colourscale of :func:`determinant_surface_figure`, hover showing the
    angles and the value. ``curves`` (from :func:`zero_curves`) are drawn as lines, one
    colour per singularity class; ``points`` are ``(name, array (k, 2) in degrees)`` pairs,
    drawn as markers (first: open vermillion circles, then black crosses, then open blue
    diamonds), e.g. the points a grid search keeps. Points are wrapped into the window
    ``[lower_deg, lower_deg + 360)``. Axes are in degrees with equal scales.
    """
    xs, ys, values = determinant_grid(expression, x, y, fixed_deg=fixed_deg, step_deg=step_deg,
                                      lower_deg=lower_deg)
    top = float(np.nanmax(np.abs(values))) or 1.0
    traces = [go.Heatmap(
        x=xs.astype(np.float32), y=ys.astype(np.float32), z=values.astype(np.float32),
        colorscale=DETERMINANT_COLOURSCALE, zmin=-top, zmax=top, zmid=0.0, zsmooth="best",
        colorbar={"title": {"text": f"{label} ({unit})"}, "thickness": 14, "len": 0.8},
        name=label,
        hovertemplate=f"{angle_text(x)} = %{{x:.1f}} deg<br>{angle_text(y)} = %{{y:.1f}} deg"
                      f"<br>{label} = %{{z:.3e}} {unit}<extra></extra>",
    )]
    for curve in curves:
        line = joined_polylines(curve["polylines"])
        traces.append(go.Scatter(
            x=line[:, 0], y=line[:, 1], mode="lines", name=f"{label} = 0: {curve_label(curve)}",
            line={"color": KIND_COLOURS.get(curve["kind"], KIND_COLOURS["other"]), "width": 2.5},
            connectgaps=False, hoverinfo="skip",
        ))
    for k, (name, array) in enumerate(points):
        array = np.mod(np.asarray(array, dtype=float).reshape(-1, 2) - lower_deg, 360.0)
        array = (array + lower_deg).astype(np.float32)
        style = _POINT_STYLES[k % len(_POINT_STYLES)]
        traces.append(go.Scatter(
            x=array[:, 0], y=array[:, 1], mode="markers", name=f"{name} ({len(array)})",
            marker=style,
            hovertemplate=f"{angle_text(x)} = %{{x:.0f}} deg<br>{angle_text(y)} = %{{y:.0f}}"
                          f" deg<br>{name}<extra></extra>",
        ))
    axis = {"range": [lower_deg, lower_deg + 360.0], "dtick": 45, "showgrid": False,
            "zeroline": False, "constrain": "domain"}
    layout = plane_layout({**axis, "title": {"text": angle_label(x)}},
                          {**axis, "title": {"text": angle_label(y)}, "scaleanchor": "x",
                           "scaleratio": 1}, height=height, title=title)
    return go.Figure(data=traces, layout=layout)


def determinant_slider_figure(
    expression,
    x="theta2",
    y="theta3",
    *,
    slider: str,
    values_deg,
    fixed_deg=None,
    step_deg: float = 6.0,
    lower_deg: float = -180.0,
    label: str = "det J",
    unit: str = "m³",
    height: int = DEFAULT_HEIGHT + 120,
    title: str | None = None,
) -> go.Figure:
    """:func:`determinant_surface_figure` with a kernel-free plotly slider for one more angle.

    ``slider`` names a symbol of ``expression`` (e.g. ``"theta4"``) and ``values_deg`` its
    slider positions (degrees); the other symbols besides ``x`` and ``y`` are fixed at
    ``fixed_deg`` (degrees; its value for ``slider``, default 0, picks the starting step,
    the nearest slider position). Each step
    restyles only the surface heights, stored as base64 float32 (4 bytes a number, 6 degree
    grid: 61 x 61), so every step adds about 20 kB to the page: keep steps to a dozen or
    two. The colour and height ranges are the same for every step, so a step that shrinks
    the determinant shows it flattening. The zero-level curve is plotly's contour of the
    sampled surface, drawn on the surface and projected onto the floor (the plane of the
    angles). Works in the static book (no kernel).
    """
    values = np.asarray(values_deg, dtype=float).reshape(-1)
    if values.size == 0:
        raise ValueError("values_deg is empty: give the slider positions in degrees")
    if str(slider) in (str(x), str(y)):
        raise ValueError(f"the slider angle {slider} must differ from {x} and {y}")
    fixed = {str(k): float(v) for k, v in (fixed_deg or {}).items()}
    grids = [determinant_grid(expression, x, y, fixed_deg={**fixed, str(slider): value},
                              step_deg=step_deg, lower_deg=lower_deg)[2] for value in values]
    top = max(float(np.nanmax(np.abs(g))) for g in grids) or 1.0
    active = int(np.argmin(np.abs(values - fixed.get(str(slider), 0.0))))
    fig = determinant_surface_figure(
        expression, x, y, fixed_deg={**fixed, str(slider): values[active]},
        step_deg=step_deg, lower_deg=lower_deg, label=label, unit=unit, height=height,
        title=title)
    fig.data[0].update(cmin=-top, cmax=top)
    fig.layout.scene.zaxis.range = [-1.25 * top, 1.05 * top]
    steps = [{"label": f"{value:g}", "method": "restyle",
              "args": [{"z": [typed_array(grid)]}, [0]]}
             for value, grid in zip(values, grids, strict=True)]
    fig.update_layout(sliders=[{
        "active": active, "steps": steps, "len": 1.0, "x": 0, "pad": {"t": 10, "b": 10},
        "currentvalue": {"prefix": f"{angle_text(slider)} (deg) = ", "visible": True},
    }])
    return fig


def interactive_determinant(
    expression,
    x="theta2",
    y="theta3",
    *,
    fixed_deg=None,
    step_deg: float = 5.0,
    slider_step_deg: float = 5.0,
    label: str = "det J",
    unit: str = "m³",
    height: int = DEFAULT_HEIGHT + 60,
):
    """Live ipywidgets sliders for the other angles of a determinant, redrawing its surface.

    One slider (degrees, -180..180, steps of ``slider_step_deg``) for every symbol of
    ``expression`` other than ``x`` and ``y``, starting at ``fixed_deg`` (degrees, default
    0). Each change redraws :func:`determinant_surface_figure` (plotly's zero contour).
    Needs a running kernel (Jupyter, Binder, Colab); the static book shows the saved state
    only (use :func:`determinant_slider_figure` there). Returns an ``ipywidgets.VBox`` of the
    sliders and an ``Output``; ``box.values_deg()`` gives the current slider values.
    """

    fixed = {str(k): float(v) for k, v in (fixed_deg or {}).items()}
    names = sorted((str(s) for s in sp.sympify(expression).free_symbols
                    if str(s) not in (str(x), str(y))), key=lambda n: (len(n), n))
    sliders = {
        name: widgets.FloatSlider(
            value=fixed.get(name, 0.0), min=-180.0, max=180.0, step=slider_step_deg,
            description=f"{angle_text(name)} (deg)", continuous_update=False,
            readout_format=".0f", style={"description_width": "6em"},
            layout={"width": "100%"})
        for name in names
    }
    out = widgets.Output()

    def values_deg() -> dict:
        return {name: float(s.value) for name, s in sliders.items()}

    def redraw(_change=None) -> None:
        shown = ", ".join(f"{angle_text(k)} = {v:g} deg" for k, v in values_deg().items())
        fig = determinant_surface_figure(expression, x, y, fixed_deg=values_deg(),
                                         step_deg=step_deg, label=label, unit=unit,
                                         height=height, title=shown or None)
        with out:
            out.clear_output(wait=True)
            display(fig)

    for s in sliders.values():
        s.observe(redraw, names="value")
    redraw()
    box = widgets.VBox([*sliders.values(), out])
    box.values_deg = values_deg
    return box


def _plane_trace(plane: tuple, half_width: float) -> go.Mesh3d:
    """A translucent square of the plane ``(point, normal)`` (m), ``2 * half_width`` m wide
    and centred on the point."""
    centre, normal = (np.asarray(p, dtype=float) for p in plane)
    normal = normal / np.linalg.norm(normal)
    e1 = np.cross(normal, [0.0, 0.0, 1.0])
    if np.linalg.norm(e1) < HELPER_AXIS:
        e1 = np.cross(normal, [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal, e1)
    corners = np.array([centre + half_width * (a * e1 + b * e2)
                        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))], dtype=np.float32)
    return go.Mesh3d(
        x=corners[:, 0], y=corners[:, 1], z=corners[:, 2], i=[0, 0], j=[1, 2], k=[2, 3],
        color=PALETTE["muted"], opacity=0.25, name="plane", showlegend=True,
        hoverinfo="skip", flatshading=True,
    )


def lost_motion_figure(
    robot: Robot,
    q,
    *,
    point="flange",
    axes: Sequence[int] = (),
    marks: dict | None = None,
    plane: tuple | None = None,
    scale: float | None = None,
    height: int = DEFAULT_HEIGHT + 80,
    title: str | None = None,
) -> go.Figure:
    """The arm at ``q`` (radians) with the motion its end effector has lost, as arrows.

    From :func:`lost_motion`: at the reference ``point`` (see there) the linear part ``v`` of
    the lost twist is drawn as a reddish-purple arrow and the angular part ``omega`` as a
    green arrow (the axis of the lost rotation, through the point). Both are parts of one
    unit vector ``[v; omega]``, drawn ``scale`` metres long per unit (default 35 % of
    :func:`reach`), so their lengths compare: a pure translation shows no green arrow.

    ``axes`` are joint numbers (1..n) whose axes are drawn as long dashed lines; ``marks``
    maps names to points (3,) m drawn as crosses; ``plane`` = ``(point, normal)`` draws a
    translucent square of that plane around the arm. The title gives the smallest
    singular value and the numerical rank.
    """

    q = robot.check_q(q)
    info = lost_motion(robot, q, point)
    size = reach(robot)
    scale = 0.35 * size if scale is None else float(scale)
    traces = arm_traces(robot, q)
    directions, origins = joint_axes(robot, q)
    axis_colours = [PALETTE["z_axis"], PALETTE["link"], PALETTE["muted"]]
    for k, joint in enumerate(axes):
        i = robot.joint_index(joint)
        z, o = directions[i], origins[i]
        traces.append(line_trace(segment(o - 0.6 * size * z, o + 0.6 * size * z),
                            f"axis of joint {i + 1}", axis_colours[k % 3], 5, "dash"))
    if plane is not None:
        traces.append(_plane_trace(plane, 0.8 * size))
    named = {"reference point": info["point"], **(marks or {})}
    for k, (name, where) in enumerate(named.items()):
        where = np.asarray(where, dtype=np.float32)
        traces.append(go.Scatter3d(
            x=[where[0]], y=[where[1]], z=[where[2]], mode="markers", name=name,
            marker={"size": 6, "symbol": "x" if k else "circle-open",
                    "color": PALETTE["origin"] if k else LOST_COLOURS["linear"]},
            hovertemplate=f"{name}<br>x=%{{x:.3f}} m<br>y=%{{y:.3f}} m<br>z=%{{z:.3f}} m"
                          "<extra></extra>",
        ))
    v, w = info["lost"][:3], info["lost"][3:]
    ends = [info["point"]]
    if np.linalg.norm(v) > 1e-3:
        traces += arrow_traces(info["point"], scale * v, "lost linear velocity v",
                         LOST_COLOURS["linear"], size=0.08 * size)
        ends.append(info["point"] + scale * v)
    if np.linalg.norm(w) > 1e-3:
        traces += arrow_traces(info["point"], scale * w, "lost angular velocity ω (axis)",
                         LOST_COLOURS["angular"], size=0.08 * size)
        ends.append(info["point"] + scale * w)
    points = np.vstack([frame_points(robot.frames(q), robot.fk(q)), *ends])
    if title is None:
        title = (f"{robot.name}: σ<sub>min</sub> = {info['sigma'][-1]:.1e}, "
                 f"rank {info['rank']} of {min(info['jacobian'].shape)}")
    layout = scene_layout(cube_ranges(points), height, title)
    # many legend entries: below the scene, so that they do not squeeze it
    layout["legend"] = {"orientation": "h", "x": 0, "y": 0.0, "yanchor": "top",
                        "font": {"size": 11}}
    layout["margin"] = {"l": 10, "r": 10, "t": 40, "b": 70}
    layout["scene"]["camera"] = {"eye": {"x": 1.45, "y": 1.45, "z": 0.8}}
    return go.Figure(data=traces, layout=layout)


def determinant_slice_figure(
    robot: Robot,
    analysis,
    variable="theta3",
    configurations_deg: Sequence = (),
    *,
    count: int = 721,
    label: str = "det J",
    unit: str = "m³",
    height: int = DEFAULT_HEIGHT,
    title: str | None = None,
) -> go.Figure:
    """det J along one joint angle, for several configurations, with each zero named.

    For each configuration in ``configurations_deg`` (degrees, shape (n,); its value of
    ``variable`` is ignored) the determinant ``analysis.determinant`` (from
    :func:`dhkin.singularities.analyse`) is drawn against ``variable`` over -180..180 deg,
    and every zero crossing is marked in the colour of the factor that vanishes there
    (see :func:`zeros_along`, :data:`KIND_COLOURS`); hovering a mark names the factor.
    This is the paper's Figure 9 with its crossings explained.
    """

    index = robot.joint_index(variable)
    symbol = robot.symbols[index]
    function = sp.lambdify(robot.symbols, analysis.determinant, "numpy")
    grid = np.linspace(-np.pi, np.pi, count)
    line_colours = [PALETTE["link"], PALETTE["flange"], PALETTE["muted"], PALETTE["z_axis"]]
    dashes = ["solid", "dash", "dot", "dashdot"]
    traces, marks = [], {}
    for k, config in enumerate(configurations_deg):
        q = np.deg2rad(np.asarray(config, dtype=float))
        rows = np.repeat(q[None, :], count, axis=0)
        rows[:, index] = grid
        values = np.broadcast_to(function(*rows.T), grid.shape)
        shown = ", ".join(f"{angle_text(s)} = {v:g}" for s, v in zip(robot.symbols, config,
                                                                       strict=True)
                          if s != symbol and s in analysis.determinant.free_symbols)
        traces.append(go.Scatter(
            x=np.degrees(grid).astype(np.float32), y=values.astype(np.float32), mode="lines",
            name=shown + " (deg)", line={"color": line_colours[k % 4], "dash": dashes[k % 4],
                                         "width": 2.5},
            hovertemplate=f"{angle_text(variable)} = %{{x:.1f}} deg<br>{label} = %{{y:.3e}} "
                          f"{unit}<extra>{shown}</extra>",
        ))
        for angle, factor in zeros_along(robot, analysis.factors, variable, q):
            degrees = float(np.degrees(angle))
            marks.setdefault(factor.kind, []).append(degrees)
            if abs(abs(degrees) - 180.0) < SAME_DEGREES:  # -180 and 180 are the same configuration
                marks[factor.kind].append(-degrees)
    for kind, angles in marks.items():
        angles = np.asarray(angles, dtype=np.float32)
        traces.append(go.Scatter(
            x=angles, y=np.zeros_like(angles), mode="markers",
            name=f"zero of the {kind} factor",
            marker={"color": KIND_COLOURS.get(kind, KIND_COLOURS["other"]), "size": 10,
                    "symbol": {"elbow": "circle", "shoulder": "x", "wrist": "diamond"}
                    .get(kind, "square"), "line": {"width": 1, "color": "white"}},
            hovertemplate=f"{angle_text(variable)} = %{{x:.2f}} deg<br>{kind} factor = 0"
                          "<extra></extra>",
        ))
    layout = plane_layout({"title": {"text": angle_label(variable)}, "range": [-180, 180],
                           "dtick": 45, "zeroline": False},
                          {"title": {"text": f"{label} ({unit})"}, "zeroline": True,
                           "zerolinecolor": "#444444", "exponentformat": "power"},
                          height=height, title=title, left=70, legend_y=-0.15)
    return go.Figure(data=traces, layout=layout)
