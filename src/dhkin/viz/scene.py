"""What every figure shares: colours, 3D scenes in metres, slider figures, small traces.

Conventions
-----------
- Lengths are metres, in the base frame; 3D axes are labelled ``x (m)``, ``y (m)``,
  ``z (m)`` and drawn with an equal aspect (a metre is equally long on every axis).
- Colours are from the Okabe-Ito palette, which stays distinguishable under the common
  colour-vision deficiencies.
- Coordinates are stored as float32 numpy arrays: plotly >= 6 writes them as base64 typed
  arrays, which keeps the book's pages small.
- Angles on axes and sliders are degrees and say so; everything passed in is radians.
"""

from __future__ import annotations

import base64
from collections.abc import Sequence

import numpy as np
import plotly.graph_objects as go

__all__ = [
    "PALETTE", "DEFAULT_HEIGHT", "KIND_COLOURS", "DETERMINANT_COLOURSCALE", "LOST_COLOURS",
    "JOINT_COLOURS", "RUN_COLOURS", "frame_points", "cube_ranges", "scene_axes",
    "scene_layout", "plane_layout", "step_values", "slider_figure", "segment", "line_trace",
    "arc_points",
    "arrow_traces", "typed_array", "subplot_grid", "title_and_legend", "angle_label",
    "angle_text", "kind_name", "curve_label",
]

#: Okabe-Ito colours, by role.
PALETTE = {
    "link": "#0072B2",  # blue
    "z_axis": "#D55E00",  # vermillion
    "origin": "#000000",  # black
    "flange": "#E69F00",  # orange
    "accent": "#009E73",  # bluish green
    "muted": "#999999",  # grey
}

#: Default figure height in pixels; the width follows the book's text column.
DEFAULT_HEIGHT = 480

#: Colours of the singularity classes (Okabe-Ito), used for zero curves and markers.
KIND_COLOURS = {
    "elbow": "#009E73",     # bluish green
    "shoulder": "#000000",  # black
    "wrist": "#56B4E9",     # sky blue
    "other": "#999999",     # grey
}

#: Diverging, colour-blind-safe colourscale for determinants (red < 0 < blue, white at 0).
DETERMINANT_COLOURSCALE = "RdBu"

#: Colours of a lost motion: linear part, angular part.
LOST_COLOURS = {"linear": "#CC79A7", "angular": "#009E73"}  # reddish purple, bluish green

#: One colour per joint (Okabe-Ito without its yellow, which is faint on white), joints 1..7.
JOINT_COLOURS = ("#0072B2", "#D55E00", "#009E73", "#E69F00", "#CC79A7", "#56B4E9", "#000000")

#: Colours of compared runs, in order (the same order as :func:`tracking_figure`).
RUN_COLOURS = (PALETTE["link"], PALETTE["z_axis"], PALETTE["accent"], PALETTE["flange"],
               PALETTE["origin"])


def frame_points(frames: np.ndarray, flange: np.ndarray) -> np.ndarray:
    """Frame origins 0..n then the flange, shape (n+2, 3)."""
    return np.concatenate([frames[:, :3, 3], flange[None, :3, 3]], axis=0)


def cube_ranges(points: np.ndarray, pad: float = 0.1) -> list[list[float]]:
    """Equal-length [lo, hi] ranges for x, y, z that hold ``points`` (..., 3), metres."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = (lo + hi) / 2
    half = max(float((hi - lo).max()) / 2, 0.05) * (1 + pad) + 0.02
    return [[float(c - half), float(c + half)] for c in centre]


def scene_axes(ranges: Sequence[Sequence[float]]) -> dict:
    """A plotly 3D scene with x, y, z labelled in metres over ``ranges`` and equal aspect."""
    axis = {"zeroline": False, "showspikes": False}
    return {
        "xaxis": {**axis, "title": {"text": "x (m)"}, "range": list(ranges[0])},
        "yaxis": {**axis, "title": {"text": "y (m)"}, "range": list(ranges[1])},
        "zaxis": {**axis, "title": {"text": "z (m)"}, "range": list(ranges[2])},
        # Equal ranges and a cubic box: one metre is as long on every axis.
        "aspectmode": "cube",
        "camera": {"eye": {"x": 1.3, "y": 1.3, "z": 0.85}},
    }


def scene_layout(ranges, height: int, title: str | None) -> dict:
    """Layout of a 3D figure: :func:`scene_axes`, a title at the top left, the legend above."""
    return {
        "scene": scene_axes(ranges),
        "height": height,
        "margin": {"l": 20, "r": 20, "t": 75 if title else 35, "b": 10},
        "title": {"text": title, "x": 0, "xanchor": "left", "y": 0.99, "yanchor": "top"}
        if title else None,
        "legend": {"orientation": "h", "x": 0, "y": 1.0, "yanchor": "bottom"},
        "uirevision": "keep",  # keep the user's camera when the slider or widgets redraw
    }


def step_values(value, decimals: int):
    """A trace attribute as JSON-ready data for a slider step (numbers rounded, NaN -> None)."""
    if value is None:
        return None
    array = np.asarray(value)
    if array.dtype.kind in "fiu":
        rounded = np.round(array.astype(float), decimals)
        return np.where(np.isnan(rounded), None, rounded).tolist()
    return array.tolist()


def slider_figure(
    states: Sequence[Sequence[go.Scatter3d]],
    labels: Sequence[str],
    *,
    layout: dict | go.Layout | None = None,
    prefix: str = "",
    active: int = 0,
    keys: Sequence[str] = ("x", "y", "z"),
    decimals: int = 4,
) -> go.Figure:
    """A figure with a plotly slider that steps through precomputed ``states``.

    ``states[k]`` is the list of traces drawn at slider position ``k``; every state has the
    same number of traces, in the same order and of the same types (trace ``i`` of a state
    replaces trace ``i`` of the figure). Only the attributes named in ``keys`` change
    between states (default: the coordinates; add e.g. ``"text"`` or ``"marker.color"``); a
    key a trace does not have (``"z"`` of a 2D trace, in a figure that mixes 2D and 3D) is
    sent as null.
    ``labels[k]`` is the text under tick ``k``; the current value is shown after ``prefix``,
    e.g. ``"theta2 (deg) = "``.

    Every state is stored in the figure, so the slider works in static HTML without a
    kernel. Each step is a plotly ``restyle`` of the traces, with numbers rounded to
    ``decimals`` places (1e-4 m = 0.1 mm by default); plotly's frame animations are not
    used, because an interrupted animation rejects a promise nobody handles (a console
    error on every drag of the slider). The page grows with ``len(states)``: keep it to
    tens of steps.

    >>> a = [go.Scatter3d(x=[0, 1], y=[0, 0], z=[0, 0])]
    >>> b = [go.Scatter3d(x=[0, 0], y=[0, 1], z=[0, 0])]
    >>> fig = slider_figure([a, b], ["a", "b"], prefix="state: ")
    >>> [step.label for step in fig.layout.sliders[0].steps]
    ['a', 'b']
    >>> fig.layout.sliders[0].steps[1].args[0]["y"]
    [[0.0, 1.0]]
    """
    if len(states) == 0 or len(states) != len(labels):
        raise ValueError(
            f"need one label per state and at least one state, got {len(states)} states "
            f"and {len(labels)} labels"
        )
    count = len(states[0])
    if any(len(state) != count for state in states):
        raise ValueError("every state must have the same number of traces")
    if not 0 <= active < len(states):
        raise ValueError(f"active must be in 0..{len(states) - 1}, got {active}")
    indices = list(range(count))
    steps = [
        {
            "label": str(label),
            "method": "restyle",
            "args": [
                {key: [step_values(trace[key] if key in trace else None, decimals)
                       for trace in state] for key in keys},
                indices,
            ],
        }
        for label, state in zip(labels, states, strict=True)
    ]
    slider = {
        "active": active,
        "steps": steps,
        "currentvalue": {"prefix": prefix, "visible": True},
        "pad": {"t": 10, "b": 10},
        "len": 1.0,
        "x": 0,
    }
    fig = go.Figure(data=list(states[active]), layout=layout)
    fig.update_layout(sliders=[slider])
    return fig


def segment(start, end) -> np.ndarray:
    """Coordinates (3 rows: start, end, gap) of one segment, float32."""
    return np.array([start, end, [np.nan] * 3], dtype=np.float32)


def line_trace(points, name, color, width=5, dash=None, text=None) -> go.Scatter3d:
    """A 3D polyline through ``points`` (k, 3) m (NaN rows break it, see :func:`segment`)
    named ``name`` in the legend, ``width`` px wide, ``dash`` a plotly dash style, and
    ``text`` optional labels (k,) shown at the points."""
    points = np.asarray(points, dtype=np.float32).reshape(-1, 3)
    return go.Scatter3d(
        x=points[:, 0], y=points[:, 1], z=points[:, 2], mode="lines+text" if text else "lines",
        name=name, line={"color": color, "width": width, "dash": dash},
        text=text, textposition="middle right", hoverinfo="skip", connectgaps=False,
    )


def arc_points(centre, start, axis, angle, radius, count=24) -> np.ndarray:
    """Points of a circular arc (metres): from direction ``start``, turning about ``axis``."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    start = np.asarray(start, dtype=float)
    start = start - axis * (start @ axis)
    start /= np.linalg.norm(start)
    other = np.cross(axis, start)
    t = np.linspace(0.0, angle, count)[:, None]
    return np.asarray(centre) + radius * (np.cos(t) * start + np.sin(t) * other)


def arrow_traces(start, vector, name, colour, width=8, size=None):
    """An arrow (line + cone head) from ``start`` along ``vector`` (m)."""
    start = np.asarray(start, dtype=float)
    vector = np.asarray(vector, dtype=float)
    end = start + vector
    length = float(np.linalg.norm(vector))
    head = 0.25 * length if size is None else size
    line = line_trace(np.vstack([start, end]), name, colour, width)
    line.legendgroup = name
    cone = go.Cone(
        x=[end[0]], y=[end[1]], z=[end[2]],
        u=[vector[0] / max(length, 1e-12)], v=[vector[1] / max(length, 1e-12)],
        w=[vector[2] / max(length, 1e-12)], anchor="tip", sizemode="absolute", sizeref=head,
        colorscale=[[0, colour], [1, colour]], showscale=False, name=name, legendgroup=name,
        showlegend=False, hoverinfo="skip",
    )
    return [line, cone]


def typed_array(values) -> dict:
    """A float32 array as plotly's base64 typed-array spec (what plotly.py writes itself)."""

    array = np.ascontiguousarray(values, dtype=np.float32)
    return {"dtype": "f4", "bdata": base64.b64encode(array.tobytes()).decode("ascii"),
            "shape": ", ".join(str(k) for k in array.shape)}


def subplot_grid(count: int, cols: int = 2) -> tuple[int, int]:
    """Rows and columns of a grid of ``count`` subplots, ``cols`` wide."""
    return -(-count // cols), cols


def title_and_legend(title: str | None, height: int, legend_px: int = 55) -> dict:
    """Layout for a title at the top, a horizontal legend under it, then the plots.

    Both are placed in pixels from the top of the figure (container coordinates), so they
    never overlap, whatever the height; ``legend_px`` is the room left for the legend.
    """
    below = 40 if title else 8
    return {
        "title": {"text": title, "x": 0, "xanchor": "left", "y": 1 - 8 / height,
                  "yanchor": "top"} if title else None,
        "legend": {"orientation": "h", "x": 0, "xanchor": "left", "y": 1 - below / height,
                   "yanchor": "top", "yref": "container", "font": {"size": 11}},
        "margin": {"t": below + legend_px + 30},
    }


def angle_label(name: str) -> str:
    """``"theta3"`` -> ``"θ<sub>3</sub> (deg)"`` for plotly axis titles."""
    name = str(name)
    if name.startswith("theta"):
        return f"θ<sub>{name[5:]}</sub> (deg)"
    return f"{name} (deg)"


def angle_text(name: str) -> str:
    """``"theta3"`` -> ``"θ3"`` for hover text."""
    name = str(name)
    return f"θ{name[5:]}" if name.startswith("theta") else name


def kind_name(kind: str) -> str:
    """``"elbow"`` -> ``"elbow singularity"`` (the legend name of a class)."""
    return {"elbow": "elbow singularity", "shoulder": "shoulder singularity",
            "wrist": "wrist singularity"}.get(kind, kind)


def curve_label(curve: dict) -> str:
    """The legend text of a zero curve of :func:`dhkin.zerosets.zero_curves`: its class,
    and for lines of one angle their values (degrees).

    >>> curve_label({"kind": "elbow", "variable": "theta3", "values_deg": [0.0, 180.0]})
    'elbow singularity: θ3 = 0.00, 180.00 deg'
    """
    if curve.get("variable") is None:
        return kind_name(curve["kind"])
    values = ", ".join(f"{v:.2f}" for v in curve["values_deg"])
    return f"{kind_name(curve['kind'])}: {angle_text(curve['variable'])} = {values} deg"


def plane_layout(xaxis: dict, yaxis: dict, *, height: int, title: str | None,
                 left: int = 60, legend_y: float = -0.12) -> dict:
    """Layout of a 2D plot: the given axes, a title at the top left, a horizontal legend
    under the plot, a white background; ``left`` is the left margin in pixels."""
    return {
        "xaxis": xaxis,
        "yaxis": yaxis,
        "height": height,
        "margin": {"l": left, "r": 10, "t": 60 if title else 30, "b": 50},
        "title": {"text": title, "x": 0, "xanchor": "left"} if title else None,
        "legend": {"orientation": "h", "x": 0, "y": legend_y, "yanchor": "top",
                   "font": {"size": 11}},
        "plot_bgcolor": "white",
    }
