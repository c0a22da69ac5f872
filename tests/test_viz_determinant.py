"""dhkin.viz.determinant and dhkin.zerosets: singularity figures, zero sets, the lost motion
(dhkin.measures.lost_motion) and the paper's grid search."""

from __future__ import annotations

import base64
import json

import numpy as np
import plotly.io as pio
import pytest
import sympy as sp

import dhkin
from dhkin import measures, viz, zerosets
from dhkin.book import paper
from dhkin.singularities import analyse
from dhkin.viz.scene import curve_label

THETA = sp.symbols("theta1:7")


@pytest.fixture(scope="module")
def wam():
    robot = dhkin.load_robot("wam6")
    return robot, analyse(robot)


@pytest.fixture(scope="module")
def listing():
    robot = dhkin.load_robot("wam6_listing")
    return robot, analyse(robot)


@pytest.fixture(scope="module")
def our():
    robot = dhkin.load_robot("our")
    return robot, analyse(robot)


# ----- grid_search ----------------------------------------------------------------------


def test_grid_search_reproduces_table_4_from_the_listing(listing):
    _, result = listing
    found = paper.grid_search(result.blocks["det_J11"])
    table = sorted((float(t2), float(t3)) for t2s, t3 in paper.TABLE_4_DEG for t2 in t2s)
    assert found.shape == (22, 2)
    assert sorted(map(tuple, found.tolist())) == table


def test_grid_search_returns_degrees_and_honours_its_arguments():
    x, y = sp.symbols("theta2 theta3")
    found = paper.grid_search(sp.sin(x - y), step_deg=30.0, lower_deg=-180.0, upper_deg=180.0)
    assert found.dtype == float and found.shape[1] == 2
    assert np.allclose(np.mod(found[:, 0] - found[:, 1], 180.0), 0.0)
    assert found.min() >= -180.0 and found.max() < 180.0
    assert len(found) == 2 * 12  # the lines theta2 = theta3 and theta2 = theta3 +- 180
    # a threshold that keeps everything keeps the whole grid
    assert len(paper.grid_search(sp.sin(x), step_deg=90.0, threshold=2.0)) == 16


def test_grid_search_fixed_values_and_errors():
    x, y, z = sp.symbols("theta2 theta3 theta4")
    expression = sp.sin(x) * sp.cos(z) + 0 * y
    with pytest.raises(ValueError, match="theta4"):
        paper.grid_search(expression)
    everywhere = paper.grid_search(expression, step_deg=45.0, fixed_deg={"theta4": 90})
    assert len(everywhere) == 64  # cos(90 deg) = 0 (to 1e-16)
    with pytest.raises(ValueError, match="two different"):
        paper.grid_search(expression, variables=("theta2", "theta2"))
    with pytest.raises(ValueError, match="step_deg"):
        paper.grid_search(expression, step_deg=0)


def test_grid_search_on_the_printed_rounded_det11_does_not_give_table_4():
    found = paper.grid_search(paper.parse(paper.DET11_WAM))
    table = {(t2, t3) for t2s, t3 in paper.TABLE_4_DEG for t2 in t2s}
    assert {tuple(map(int, p)) for p in found} != table


# ----- determinant grids and zero curves --------------------------------------------------


def test_determinant_grid_matches_numpy_det(our):
    robot, result = our
    xs, ys, values = zerosets.determinant_grid(result.determinant, fixed_deg={"theta4": 30,
                                                                           "theta5": 60},
                                            step_deg=45)
    assert values.shape == (len(ys), len(xs)) == (9, 9)
    i, j = 3, 6
    q = np.deg2rad([0, xs[j], ys[i], 30, 60, 0])
    assert np.isclose(values[i, j], np.linalg.det(robot.jacobian(q)), atol=1e-14)
    with pytest.raises(ValueError, match="theta5"):
        zerosets.determinant_grid(result.determinant, fixed_deg={"theta4": 0})


def test_zero_curves_lie_on_the_zero_set(wam):
    robot, result = wam
    curves = zerosets.zero_curves(robot, result.factors, lower_deg=0.0)
    kinds = [c["kind"] for c in curves]
    assert kinds == ["shoulder", "elbow"]
    f = sp.lambdify(THETA[1:3], result.blocks["det_J11"], "numpy")
    for curve in curves:
        for line in curve["polylines"]:
            assert line.min() >= 0.0 and line.max() <= 360.0
            assert np.abs(f(*np.deg2rad(line).T)).max() < 1e-9
    elbow = curves[1]
    assert sorted(round(float(line[0, 1]), 2) for line in elbow["polylines"]) == [98.53, 278.53]
    assert "98.53" in curve_label(elbow)


def test_zero_curves_cover_the_curve_once(wam):
    """Both sweeps are kept only where they sample well, so the length is counted once."""
    robot, result = wam
    (shoulder,) = [c for c in zerosets.zero_curves(robot, result.factors, count=1441)
                   if c["kind"] == "shoulder"]
    length = sum(np.linalg.norm(np.diff(p, axis=0), axis=1).sum() for p in shoulder["polylines"])
    # the same curves, as graphs theta2(theta3) traced densely by hand
    t3 = np.linspace(-np.pi, np.pi, 200001)
    a2 = float(sp.sqrt(sp.Rational(12181, 40000)))
    a, b = a2 - 0.045 * np.cos(t3) + 0.3 * np.sin(t3), 0.045 * np.sin(t3) + 0.3 * np.cos(t3)
    t2 = np.unwrap(np.arctan2(a, b))  # a cos t2 - ... = 0  <=>  tan t2 = a / b
    exact = 2 * np.degrees(np.hypot(np.diff(t2), np.diff(t3)).sum())
    assert abs(length - exact) < 0.01 * exact


def test_zero_curves_skip_factors_outside_the_plane(our):
    robot, result = our
    curves = zerosets.zero_curves(robot, result.factors, fixed_deg={"theta4": 0})
    assert sorted(c["kind"] for c in curves) == ["elbow", "shoulder"]
    with pytest.raises(ValueError, match="theta4"):
        zerosets.zero_curves(robot, result.factors)


# ----- figures ----------------------------------------------------------------------------


def _html_size(fig) -> int:
    return len(pio.to_html(fig, include_plotlyjs=False, full_html=False))


def test_surface_figure(wam):
    robot, result = wam
    curves = zerosets.zero_curves(robot, result.factors)
    fig = viz.determinant_surface_figure(result.blocks["det_J11"], curves=curves,
                                           label="det J11")
    surface = fig.data[0]
    assert surface.type == "surface" and surface.colorscale[0][1] != surface.colorscale[-1][1]
    assert surface.cmin == -surface.cmax
    assert "deg" in surface.hovertemplate and "m³" in surface.hovertemplate
    assert surface.contours.z.show
    assert fig.layout.scene.xaxis.title.text == "θ<sub>2</sub> (deg)"
    assert fig.layout.scene.zaxis.title.text == "det J11 (m³)"
    assert [t.legendgroup for t in fig.data[1:]] == ["shoulder", "elbow"]
    spec = json.loads(pio.to_json(fig))
    assert "bdata" in json.dumps(spec["data"][0]["z"])  # typed array, not a list
    assert _html_size(fig) < 250_000


def test_map_figure_points_and_curves(listing):
    robot, result = listing
    found = paper.grid_search(result.blocks["det_J11"])
    curves = zerosets.zero_curves(robot, result.factors, lower_deg=0.0)
    fig = viz.determinant_map_figure(result.blocks["det_J11"], curves=curves,
                                       points=[("grid", found), ("shifted", found - 360)],
                                       lower_deg=0.0)
    assert [t.type for t in fig.data] == ["heatmap", "scatter", "scatter", "scatter", "scatter"]
    for trace in fig.data[-2:]:
        assert np.allclose(np.asarray(trace.x), found[:, 0])  # wrapped into the window
    assert fig.data[-1].name == "shifted (22)"
    assert fig.layout.yaxis.scaleanchor == "x"
    assert fig.layout.xaxis.title.text.endswith("(deg)")


def _decode(spec) -> np.ndarray:
    shape = tuple(int(k) for k in spec["shape"].split(","))
    return np.frombuffer(base64.b64decode(spec["bdata"]), dtype=np.float32).reshape(shape)


def test_slider_figure_steps_are_the_determinant(our):
    robot, result = our
    values = [-90, 0, 90]
    fig = viz.determinant_slider_figure(result.determinant, slider="theta4",
                                          values_deg=values, fixed_deg={"theta5": 60},
                                          step_deg=30)
    slider = fig.layout.sliders[0]
    assert slider.active == 1 and slider.currentvalue.prefix == "θ4 (deg) = "
    assert [s.label for s in slider.steps] == ["-90", "0", "90"]
    xs = np.asarray(fig.data[0].x, dtype=float)
    for value, step in zip(values, slider.steps, strict=True):
        assert step.method == "restyle" and list(step.args[1]) == [0]
        z = _decode(step.args[0]["z"][0])
        q = np.deg2rad([0, xs[4], xs[7], value, 60, 0])
        assert np.isclose(z[7, 4], np.linalg.det(robot.jacobian(q)), atol=1e-7)
    assert fig.data[0].cmax == pytest.approx(-fig.data[0].cmin)
    json.dumps(fig.to_plotly_json(), default=str)
    with pytest.raises(ValueError, match="empty"):
        viz.determinant_slider_figure(result.determinant, slider="theta4", values_deg=[])
    with pytest.raises(ValueError, match="differ"):
        viz.determinant_slider_figure(result.determinant, slider="theta2", values_deg=[0])


def test_slider_figure_page_weight(our):
    _, result = our
    fig = viz.determinant_slider_figure(result.determinant, slider="theta4",
                                          values_deg=np.arange(-180, 181, 30),
                                          fixed_deg={"theta5": 90})
    assert _html_size(fig) < 400_000


def test_lost_motion_at_the_wrist_centre_is_a_translation(wam):
    robot, result = wam
    (elbow,) = result.factor("elbow")
    q = np.deg2rad(elbow.verification.configuration_deg)
    info = measures.lost_motion(robot, q, point="wrist-center")
    assert info["rank"] == 5 and info["sigma"][-1] < 1e-12
    assert np.allclose(info["lost"][3:], 0, atol=1e-9)
    assert np.allclose(info["lost"] @ info["jacobian"], 0, atol=1e-12)
    assert np.allclose(info["jacobian"] @ info["null"], 0, atol=1e-12)
    # the same as robot.jacobian at the wrist centre
    assert np.allclose(info["jacobian"], robot.jacobian(q, point="wrist-center"), atol=1e-12)


def test_lost_motion_frame_point_is_the_end_effector_point(our):
    robot, _ = our
    q = np.deg2rad([10, 20, 30, 40, 50, 60])
    info = measures.lost_motion(robot, q, point=5)
    assert np.allclose(info["point"], robot.frames(q)[5][:3, 3])
    assert np.isclose(np.linalg.det(info["jacobian"]), np.linalg.det(robot.jacobian(q)))
    assert info["rank"] == 6
    with pytest.raises(ValueError, match="outside"):
        measures.lost_motion(robot, q, point=9)


def test_lost_motion_figure(our):
    robot, result = our
    (shoulder,) = result.factor("shoulder")
    q = np.deg2rad(shoulder.verification.configuration_deg)
    fig = viz.lost_motion_figure(robot, q, point=5, axes=(1, 2),
                                   marks={"origin of frame 5": robot.frames(q)[5][:3, 3]},
                                   plane=(np.zeros(3), [0, 1, 0]))
    names = [t.name for t in fig.data]
    assert names[:4] == ["links", "z axes", "frame origins", "flange"]
    assert "axis of joint 1" in names and "lost linear velocity v" in names
    assert "plane" in names and "origin of frame 5" in names
    assert "rank 5 of 6" in fig.layout.title.text
    assert fig.layout.scene.xaxis.title.text == "x (m)"
    cones = [t for t in fig.data if t.type == "cone"]
    assert cones and all(t.anchor == "tip" for t in cones)


def test_zeros_along_and_slice_figure(our):
    robot, result = our
    q = np.deg2rad([0, 60, 0, 30, 45, 0])
    zeros = zerosets.zeros_along(robot, result.factors, "theta3", q)
    kinds = [f.kind for _, f in zeros]
    assert kinds.count("elbow") == 2 and "shoulder" in kinds
    f = sp.lambdify(THETA, result.determinant, "numpy")
    for angle, _ in zeros:
        x = q.copy()
        x[2] = angle
        assert abs(f(*x)) < 1e-12
    fig = viz.determinant_slice_figure(robot, result, "theta3", [np.degrees(q)])
    marks = {t.name: np.asarray(t.x) for t in fig.data if t.mode == "markers"}
    assert sorted(np.round(marks["zero of the elbow factor"], 6)) == [-180.0, 0.0, 180.0]
    assert fig.layout.xaxis.title.text == "θ<sub>3</sub> (deg)"


def test_interactive_determinant_builds_sliders(our):
    pytest.importorskip("ipywidgets")
    _, result = our
    box = viz.interactive_determinant(result.determinant, fixed_deg={"theta5": 45},
                                        step_deg=30)
    sliders = box.children[:-1]
    assert [s.description for s in sliders] == ["θ4 (deg)", "θ5 (deg)"]
    assert box.values_deg() == {"theta4": 0.0, "theta5": 45.0}
    sliders[0].value = 30.0  # redraws without error
    assert box.values_deg()["theta4"] == 30.0
