"""Figures of what a singularity means: planar arms and their reach, the reachable set of a
point in the arm plane with the singular sets mapped into it, and the inverse-kinematics
branches of a moving target.

- :func:`planar_arm_figure` draws planar arms (joint axes along z) seen from above, with reach
  circles and arrows (lost motions, forces) in the plane.
- :func:`section_figure` draws, in the plane of the base z axis and a horizontal direction,
  the points a reference point reaches when two joints sweep, and the images of singular
  curves of those joints (given in degrees, e.g. by :func:`dhkin.zerosets.zero_curves`).
- :func:`null_motion_slider_figure` moves an arm along a direction in joint space (the null
  motion of a singular configuration) with a kernel-free slider, and traces the tool point.
- :func:`duality_figure` draws the velocity and the force ellipsoid of one configuration side
  by side: the same axes, reciprocal lengths.
- :func:`ik_branches_slider_figure` moves a target pose with a kernel-free slider and shows
  every closed-form solution (:func:`dhkin.ik.solve_batch`) as an arm and as a point in the
  plane of two joints.

Joint values are radians; degrees appear only on labelled axes and sliders; lengths in metres.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import plotly.graph_objects as go

from ..ik import solve_batch
from ..jacobian import reference_position
from ..measures import velocity_ellipsoid
from ..robot import Robot
from ..statics import force_ellipsoid
from ..tolerances import FIGURE_LENGTH, length_tolerance
from .arm import arm_traces
from .motion import ellipsoid_wireframe
from .scene import (
    DEFAULT_HEIGHT,
    JOINT_COLOURS,
    PALETTE,
    cube_ranges,
    curve_label,
    frame_points,
    scene_axes,
    scene_layout,
    slider_figure,
)

__all__ = ["planar_arm_figure", "section_figure", "ik_branches_slider_figure",
           "null_motion_slider_figure", "duality_figure"]


def densified(line: np.ndarray, step_deg: float = 2.0) -> np.ndarray:
    """A polyline (m, 2) in degrees with points added so that no step exceeds ``step_deg``.

    A straight zero line (e.g. an elbow line ``theta3 = const``) comes as its two end points;
    its image in Cartesian space is a curve, so it needs the points in between.

    >>> densified(np.array([[-180.0, 98.5], [180.0, 98.5]])).shape
    (181, 2)
    """
    lengths = np.linalg.norm(np.diff(line, axis=0), axis=1)
    along = np.concatenate([[0.0], np.cumsum(lengths)])
    count = max(int(np.ceil(along[-1] / step_deg)) + 1, len(line))
    at = np.linspace(0.0, along[-1], count)
    return np.stack([np.interp(at, along, line[:, 0]), np.interp(at, along, line[:, 1])], axis=1)


def planar_arm_figure(
    robot: Robot,
    configurations: dict,
    *,
    circles: dict | None = None,
    arrows: Sequence[tuple] = (),
    height: int = DEFAULT_HEIGHT,
    title: str | None = None,
) -> go.Figure:
    """Planar arms seen from above: ``configurations`` maps a name to ``q`` (n,), radians.

    Each arm is drawn through its frame origins and flange (x, y in metres). ``circles`` maps
    a name to a radius (m) about the base origin (reach circles, dashed). ``arrows`` are
    ``(start (2,), vector (2,), name, colour)`` in metres, drawn as a segment with an arrow
    head. Equal aspect: a metre is as long on both axes.

    >>> from dhkin import load_robot
    >>> fig = planar_arm_figure(load_robot("planar2r"), {"stretched": [0.0, 0.0]},
    ...                         circles={"a1 + a2": 0.9})
    >>> [t.name for t in fig.data]
    ['stretched', 'a1 + a2 = 0.9 m']
    """
    fig = go.Figure()
    colours = [PALETTE["link"], PALETTE["z_axis"], PALETTE["accent"], PALETTE["flange"]]
    for k, (name, q) in enumerate(configurations.items()):
        q = robot.check_q(q)
        pts = frame_points(robot.frames(q), robot.fk(q)).astype(np.float32)
        fig.add_trace(go.Scatter(
            x=pts[:, 0], y=pts[:, 1], mode="lines+markers", name=name,
            line={"color": colours[k % len(colours)], "width": 5},
            marker={"size": 9, "color": colours[k % len(colours)]},
            hovertemplate="x=%{x:.3f} m<br>y=%{y:.3f} m<extra>" + name + "</extra>"))
    angle = np.linspace(0, 2 * np.pi, 181)
    for name, radius in (circles or {}).items():
        fig.add_trace(go.Scatter(
            x=(radius * np.cos(angle)).astype(np.float32),
            y=(radius * np.sin(angle)).astype(np.float32), mode="lines",
            name=f"{name} = {radius:.3g} m", line={"color": PALETTE["muted"], "dash": "dash"},
            hoverinfo="skip"))
    for start, vector, name, colour in arrows:
        start, vector = np.asarray(start, float), np.asarray(vector, float)
        fig.add_trace(go.Scatter(
            x=np.float32([start[0], start[0] + vector[0]]),
            y=np.float32([start[1], start[1] + vector[1]]), mode="lines+markers", name=name,
            line={"color": colour, "width": 4},
            marker={"symbol": "arrow", "angleref": "previous", "size": [0, 14],
                    "color": colour}))
    fig.update_layout(
        height=height, plot_bgcolor="white",
        title={"text": title, "x": 0} if title else None,
        xaxis={"title": {"text": "x (m)"}, "showgrid": True, "gridcolor": "#eeeeee",
               "zeroline": False},
        yaxis={"title": {"text": "y (m)"}, "showgrid": True, "gridcolor": "#eeeeee",
               "zeroline": False, "scaleanchor": "x", "scaleratio": 1},
        legend={"orientation": "h", "y": -0.15})
    return fig


def section_figure(
    robot: Robot,
    q0,
    joints: tuple[int, int],
    curves: Sequence[dict] = (),
    *,
    point: str | int = "wrist-center",
    count: int = 121,
    colours: dict | None = None,
    height: int = DEFAULT_HEIGHT + 40,
    title: str | None = None,
) -> go.Figure:
    """The reachable set of a point when two joints sweep, and singular curves mapped into it.

    Joints ``joints`` (1-based) sweep a full turn each on a ``count x count`` grid, the others
    stay at ``q0`` (radians). The point (``point`` as in
    :func:`dhkin.jacobian.reference_position`) is drawn in the vertical plane through the base
    z axis and its position at ``q0``: horizontal coordinate ``r`` (m, signed, along that
    plane), vertical ``z`` (m). ``curves`` are dicts
    ``{"kind", "label", "polylines"}`` with polylines ``(m, 2)`` in **degrees** of the two
    joints (what :func:`dhkin.zerosets.zero_curves` returns); each is mapped through the
    forward kinematics and drawn as a line. ``colours`` maps a kind to a colour.

    >>> from dhkin import load_robot
    >>> fig = section_figure(load_robot("wam6"), np.zeros(6), (2, 3), count=11)
    >>> fig.data[0].name
    'reachable (joints 2, 3 sweep)'
    """
    q0 = robot.check_q(q0)
    i, j = (robot.joint_index(k) for k in joints)
    base = reference_position(robot, q0, point)
    heading = np.array([base[0], base[1], 0.0])
    flat = np.linalg.norm(heading) <= length_tolerance(FIGURE_LENGTH, robot.length_scale)
    heading = np.array([1.0, 0.0, 0.0]) if flat else heading / np.linalg.norm(heading)
    grid = np.linspace(-np.pi, np.pi, count)
    q = np.repeat(q0[None, :], count * count, axis=0)
    q[:, i], q[:, j] = np.repeat(grid, count), np.tile(grid, count)
    pts = reference_position(robot, q, point)
    fig = go.Figure(go.Scattergl(
        x=(pts @ heading).astype(np.float32), y=pts[:, 2].astype(np.float32), mode="markers",
        name=f"reachable (joints {joints[0]}, {joints[1]} sweep)",
        marker={"size": 3, "color": "#c9d9e8"}, hoverinfo="skip"))
    colours = colours or {}
    for curve in curves:
        xs, ys = [], []
        for line in curve["polylines"]:
            line = densified(np.asarray(line, dtype=float))
            qc = np.repeat(q0[None, :], len(line), axis=0)
            qc[:, i], qc[:, j] = np.deg2rad(line[:, 0]), np.deg2rad(line[:, 1])
            image = reference_position(robot, qc, point)
            xs += list(image @ heading) + [np.nan]
            ys += list(image[:, 2]) + [np.nan]
        fig.add_trace(go.Scatter(
            x=np.float32(xs), y=np.float32(ys), mode="lines+markers",
            name=f"image of {curve_label(curve)}",
            line={"color": colours.get(curve["kind"], PALETTE["origin"]), "width": 3},
            marker={"size": 4},
            hovertemplate="r=%{x:.3f} m<br>z=%{y:.3f} m<extra>" + curve["kind"] + "</extra>"))
    fig.update_layout(
        height=height, plot_bgcolor="white",
        title={"text": title, "x": 0} if title else None,
        xaxis={"title": {"text": "r (m), horizontal in the arm plane"}, "showgrid": True,
               "gridcolor": "#eeeeee"},
        yaxis={"title": {"text": "z (m)"}, "showgrid": True, "gridcolor": "#eeeeee",
               "scaleanchor": "x", "scaleratio": 1},
        legend={"orientation": "h", "y": -0.18})
    return fig


def ik_branches_slider_figure(
    robot: Robot,
    poses,
    labels: Sequence[str],
    *,
    joints: tuple[int, int] = (2, 3),
    prefix: str = "",
    height: int = DEFAULT_HEIGHT + 120,
    title: str | None = None,
) -> go.Figure:
    """Every closed-form IK solution of a moving target, as arms and as joint-space points.

    ``poses`` (N, 4, 4) are target flange poses (metres), one per slider step, labelled by
    ``labels``. Left: the arm of each of the 8 branches (:attr:`dhkin.ik.IKResult.branches`;
    a branch with no solution at a step is not drawn) and the target. Right: each branch as
    a point in the plane of ``joints`` (degrees). Kernel-free (:func:`slider_figure`).

    >>> from dhkin import load_robot
    >>> wam = load_robot("wam6")
    >>> T = wam.fk(np.array([[0.3, -0.4, 0.5, 0.2, 0.7, 0.1]]))
    >>> fig = ik_branches_slider_figure(wam, T, ["a"])
    >>> len(fig.data)
    17
    """
    poses = np.asarray(poses, dtype=float)
    by_branch = solve_batch(robot, poses).by_branch()  # (N, 8, n)
    i, j = (robot.joint_index(k) for k in joints)
    states = []
    everything = [poses[:, :3, 3]]
    for step in range(len(poses)):
        arms, dots = [], []
        for branch in range(8):
            q = by_branch[step, branch]
            colour = JOINT_COLOURS[branch % len(JOINT_COLOURS)]
            if np.all(np.isfinite(q)):
                pts = frame_points(robot.frames(q), robot.fk(q))
                everything.append(pts)
                dot = np.degrees([q[i], q[j]])
            else:
                pts = np.full((robot.n + 2, 3), np.nan)
                dot = np.full(2, np.nan)
            name = f"branch {branch}"
            arms.append(go.Scatter3d(
                x=pts[:, 0].astype(np.float32), y=pts[:, 1].astype(np.float32),
                z=pts[:, 2].astype(np.float32), mode="lines", name=name, legendgroup=name,
                line={"color": colour, "width": 5}, scene="scene"))
            dots.append(go.Scatter(
                x=np.float32(dot[:1]), y=np.float32(dot[1:]), mode="markers", name=name,
                legendgroup=name, showlegend=False, marker={"size": 11, "color": colour},
                xaxis="x", yaxis="y",
                hovertemplate=f"θ{joints[0]}=%{{x:.1f}}°<br>θ{joints[1]}=%{{y:.1f}}°"
                              f"<extra>{name}</extra>"))
        target = poses[step, :3, 3]
        marker = go.Scatter3d(x=np.float32(target[:1]), y=np.float32(target[1:2]),
                              z=np.float32(target[2:]), mode="markers", name="target",
                              marker={"size": 6, "color": PALETTE["origin"], "symbol": "x"},
                              scene="scene")
        states.append(arms + dots + [marker])
    scene = scene_axes(cube_ranges(np.concatenate([p.reshape(-1, 3) for p in everything])))
    scene["domain"] = {"x": [0.0, 0.55], "y": [0.0, 1.0]}
    layout = {
        "scene": scene, "height": height,
        "xaxis": {"domain": [0.65, 1.0], "range": [-180, 180], "dtick": 90,
                  "title": {"text": f"θ{joints[0]} (deg)"}},
        "yaxis": {"range": [-180, 180], "dtick": 90, "title": {"text": f"θ{joints[1]} (deg)"}},
        "margin": {"l": 20, "r": 20, "t": 75 if title else 35, "b": 10},
        "title": {"text": title, "x": 0, "y": 0.99, "yanchor": "top"} if title else None,
        "legend": {"orientation": "h", "x": 0, "y": 1.0, "yanchor": "bottom"},
        "uirevision": "keep",
    }
    return slider_figure(states, labels, layout=layout, prefix=prefix, decimals=3)


def null_motion_slider_figure(
    robot: Robot,
    q,
    direction,
    amounts_deg,
    *,
    point: str | int = "flange",
    height: int = DEFAULT_HEIGHT + 90,
    title: str | None = None,
) -> go.Figure:
    """``robot`` at ``q + t * direction`` with a slider over ``t`` (``amounts_deg``, degrees).

    ``q`` (n,) radians; ``direction`` (n,) joint rates, normalised here to unit length (the
    null vector of J at a singular ``q``). ``t`` is the joint-space distance moved, shown in
    degrees on the slider. The path of the reference point ``point`` (as in
    :func:`dhkin.jacobian.reference_position`) over all the steps is drawn too: along a null
    motion it stays put to first order. Kernel-free (:func:`slider_figure`).

    >>> from dhkin import load_robot
    >>> wam = load_robot("wam6")
    >>> fig = null_motion_slider_figure(wam, np.zeros(6), [0, 0, 0, 1, 0, -1], [-10, 0, 10])
    >>> len(fig.layout.sliders[0].steps), fig.data[-1].name
    (3, 'path of the point')
    """
    q = robot.check_q(q)
    direction = np.asarray(direction, dtype=float)
    direction = direction / np.linalg.norm(direction)
    amounts = np.asarray(amounts_deg, dtype=float).reshape(-1)
    path_q = q[None, :] + np.deg2rad(amounts)[:, None] * direction[None, :]
    frames, flanges = robot.frames(path_q), robot.fk(path_q)
    path = reference_position(robot, path_q, point).astype(np.float32)
    trail = go.Scatter3d(x=path[:, 0], y=path[:, 1], z=path[:, 2], mode="lines+markers",
                         name="path of the point", line={"color": PALETTE["z_axis"], "width": 4},
                         marker={"size": 3, "color": PALETTE["z_axis"]})
    states = [arm_traces(robot, path_q[k], frames=frames[k], flange=flanges[k]) + [trail]
              for k in range(len(amounts))]
    points = np.concatenate([frames[:, :, :3, 3].reshape(-1, 3), flanges[:, :3, 3]])
    active = int(np.argmin(np.abs(amounts)))
    return slider_figure(states, [f"{v:g}" for v in amounts],
                         layout=scene_layout(cube_ranges(points), height, title),
                         prefix="along the null motion (deg) = ", active=active)


def duality_figure(
    robot: Robot,
    q,
    *,
    joints: Sequence[int] | None = None,
    part: str = "linear",
    point: str | int = "wrist-center",
    length: float = 0.3,
    height: int = DEFAULT_HEIGHT,
    title: str | None = None,
) -> go.Figure:
    """The velocity ellipsoid (left) and the force ellipsoid (right) of ``robot`` at ``q``.

    Both from the Jacobian at ``point`` (as in :func:`dhkin.jacobian.reference_position`),
    restricted to the columns of ``joints`` (1-based; default all) and to the rows of
    ``part`` (``"linear"``: m/s per rad/s and N per N m; ``"angular"``: rad/s per rad/s and
    N m per N m). Each ellipsoid is
    drawn at the point, scaled so that its longest semi-axis is ``length`` metres on the
    page (an infinite axis, at a singularity, is drawn ``length`` long and the others
    collapse to zero); the subplot titles give the true semi-axes. The axes of the two are
    the same directions (the left singular vectors), their lengths reciprocal: ``sigma_i``
    and ``1 / sigma_i``.

    >>> from dhkin import load_robot
    >>> fig = duality_figure(load_robot("wam6"), np.deg2rad([0, -40, 60, 0, 50, 0]))
    >>> [t.name for t in fig.data if t.name and "ellipsoid" in t.name]
    ['velocity ellipsoid', 'force ellipsoid']
    """
    q = robot.check_q(q)
    columns = [robot.joint_index(k) for k in (joints or range(1, robot.n + 1))]
    centre = reference_position(robot, q, point)
    jac = robot.jacobian(q, point=point)[:, columns]
    v_radii, axes = velocity_ellipsoid(jac, part)
    f_radii, _ = force_ellipsoid(jac, part)
    drawn = {"velocity ellipsoid": (v_radii, "scene", PALETTE["link"]),
             "force ellipsoid": (f_radii, "scene2", PALETTE["z_axis"])}
    frames, flange = robot.frames(q), robot.fk(q)
    data, labels = [], []
    for name, (radii, scene, colour) in drawn.items():
        finite = np.where(np.isfinite(radii), radii, 0.0)
        biggest = radii.max()
        scaled = length * (finite / biggest if np.isfinite(biggest) else np.isinf(radii))
        for trace in arm_traces(robot, q, frames=frames, flange=flange)[:1]:
            trace.update(scene=scene, showlegend=False)
            data.append(trace)
        wire = ellipsoid_wireframe(centre, scaled, axes)
        data.append(go.Scatter3d(x=wire[:, 0], y=wire[:, 1], z=wire[:, 2], mode="lines",
                                 name=name, line={"color": colour, "width": 4}, scene=scene))
        unit = "m/s" if part == "linear" else "rad/s"
        if name == "force ellipsoid":
            unit = "N per N m" if part == "linear" else "N m per N m"
        labels.append(f"{name}: semi-axes " + ", ".join(f"{r:.3g}" for r in radii) + f" {unit}")
    points = np.concatenate([frame_points(frames, flange), centre[None] + length,
                             centre[None] - length])
    ranges = cube_ranges(points)
    left, right = scene_axes(ranges), scene_axes(ranges)
    left["domain"], right["domain"] = {"x": [0, 0.49]}, {"x": [0.51, 1.0]}
    annotations = [{"text": text, "x": x, "y": 1.0, "xref": "paper", "yref": "paper",
                    "showarrow": False, "xanchor": "center", "font": {"size": 11}}
                   for text, x in zip(labels, (0.25, 0.75), strict=True)]
    fig = go.Figure(data=data)
    fig.update_layout(scene=left, scene2=right, height=height, annotations=annotations,
                      margin={"l": 10, "r": 10, "t": 80 if title else 45, "b": 10},
                      title={"text": title, "x": 0} if title else None,
                      legend={"orientation": "h", "y": -0.05})
    return fig
