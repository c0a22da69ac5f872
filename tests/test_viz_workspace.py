"""dhkin.viz.workspace: planar arms, the reachable section, the IK branch slider."""

from __future__ import annotations

import numpy as np

import dhkin
from dhkin.jacobian import reference_position
from dhkin.singularities import analyse
from dhkin.viz import ik_branches_slider_figure, planar_arm_figure, section_figure
from dhkin.zerosets import zero_curves


def test_reference_position_matches_jacobian_reference_points():
    wam = dhkin.load_robot("wam6")
    q = np.random.default_rng(1).uniform(-np.pi, np.pi, (4, 6))
    assert np.allclose(reference_position(wam, q, "flange"), wam.fk(q)[:, :3, 3])
    assert np.allclose(reference_position(wam, q, "wrist-center"), wam.frames(q)[:, 4, :3, 3])


def test_planar_arm_figure_draws_arms_circles_arrows():
    arm = dhkin.load_robot("planar2r")
    fig = planar_arm_figure(arm, {"stretched": [0.0, 0.0], "folded": [0.0, np.pi]},
                            circles={"outer": 0.9, "inner": 0.1},
                            arrows=[((0.9, 0), (0, 0.2), "lost", "#000000")])
    assert len(fig.data) == 5
    assert np.allclose(np.asarray(fig.data[0].x)[-1], 0.9)
    assert np.allclose(np.asarray(fig.data[1].x)[-1], 0.1, atol=1e-6)
    assert fig.layout.xaxis.title.text == "x (m)" and fig.layout.yaxis.scaleanchor == "x"


def test_section_figure_maps_the_elbow_lines_to_circles():
    wam = dhkin.load_robot("wam6")
    curves = [c for c in zero_curves(wam, analyse(wam).factors) if c["kind"] == "elbow"]
    fig = section_figure(wam, np.zeros(6), (2, 3), curves, count=31)
    r, z = np.asarray(fig.data[1].x, float), np.asarray(fig.data[1].y, float)
    radius = np.hypot(r, z)[np.isfinite(r)]
    assert set(np.round(radius, 4)) == {0.2485, 0.8552}
    angles = np.arctan2(z, r)[np.isfinite(r)]
    assert np.ptp(angles) > 6 and np.isfinite(r).sum() > 300  # whole circles, not end points
    reach = np.hypot(np.asarray(fig.data[0].x, float), np.asarray(fig.data[0].y, float))
    assert reach.max() <= 0.8553 and reach.min() >= 0.2484
    assert "m" in fig.layout.xaxis.title.text and fig.layout.yaxis.title.text == "z (m)"


def test_ik_branches_slider_figure_steps_and_counts():
    wam = dhkin.load_robot("wam6")
    q = np.array([[0.3, -0.4, 0.5, 0.2, 0.7, 0.1], [0.3, -0.4, 0.5, 0.2, -0.7, 0.1]])
    fig = ik_branches_slider_figure(wam, wam.fk(q), ["a", "b"], prefix="step: ")
    steps = fig.layout.sliders[0].steps
    assert len(steps) == 2 and len(fig.data) == 17
    drawn = sum(np.all(np.isfinite(np.asarray(t.x, float))) for t in fig.data[:8])
    assert drawn == len(dhkin.ik.solve(wam, wam.fk(q[0])).solutions)
    assert fig.layout.xaxis.title.text == "θ2 (deg)"


def test_null_motion_slider_keeps_the_tool_still_to_first_order():
    from dhkin.measures import lost_motion
    from dhkin.viz import null_motion_slider_figure

    wam = dhkin.load_robot("wam6")
    q = np.deg2rad([20, -50, 110, 40, 0, -30])
    null = lost_motion(wam, q)["null"]
    fig = null_motion_slider_figure(wam, q, null, [-2, -1, 0, 1, 2])
    trail = fig.data[-1]
    xyz = np.stack([np.asarray(trail.x, float), np.asarray(trail.y, float),
                    np.asarray(trail.z, float)], axis=1)
    assert np.abs(xyz - xyz[2]).max() < 1e-5  # wrist flip: the flange does not move at all
    assert fig.layout.sliders[0].active == 2


def test_duality_figure_axes_are_reciprocal():
    from dhkin.viz import duality_figure

    wam = dhkin.load_robot("wam6")
    q = np.deg2rad([10, -40, 60, 20, 50, 0])
    fig = duality_figure(wam, q, joints=(1, 2, 3))
    velocity, force = (t for t in fig.data if t.name and "ellipsoid" in t.name)
    assert velocity.scene == "scene" and force.scene == "scene2"
    texts = [a.text for a in fig.layout.annotations]
    assert texts[0].startswith("velocity ellipsoid") and "N per N m" in texts[1]
    # drawn to the same longest semi-axis, 0.3 m
    centre = wam.frames(q)[4][:3, 3]
    for trace in (velocity, force):
        xyz = np.stack([np.asarray(trace[k], float) for k in "xyz"], axis=1)
        assert np.isclose(np.nanmax(np.linalg.norm(xyz - centre, axis=1)), 0.3, atol=1e-3)
