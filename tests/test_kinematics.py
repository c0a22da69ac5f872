"""dhkin.kinematics: forward kinematics, link frames, joint axes and locked-joint offsets,
against independent facts (the WAM standing up, a textbook planar arm, both conventions);
the compiled one-configuration FK against the batched one."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import dhkin
from dhkin import kinematics

SHIPPED = dhkin.shipped_robots()
ARMS = Path(__file__).resolve().parent / "data" / "arms"
RNG = np.random.default_rng(3)


@pytest.mark.parametrize("name", SHIPPED)
def test_numeric_fk_equals_symbolic(name):
    robot = dhkin.load_robot(name)
    exact = robot.fk_symbolic()
    for q in RNG.uniform(-np.pi, np.pi, (3, robot.n)):
        values = np.array(exact.subs(dict(zip(robot.symbols, q, strict=True))).evalf(),
                          dtype=float)
        np.testing.assert_allclose(robot.fk(q), values, atol=1e-12)


@pytest.mark.parametrize("name", SHIPPED)
def test_link_frames_chain_to_the_flange(name):
    robot = dhkin.load_robot(name)
    q = RNG.uniform(-np.pi, np.pi, (4, robot.n))
    frames = robot.frames(q)
    assert frames.shape == (4, robot.n + 1, 4, 4)
    np.testing.assert_allclose(frames[:, -1] @ robot.chain.tool, robot.fk(q), atol=1e-12)
    np.testing.assert_allclose(frames[:, 0], np.broadcast_to(robot.chain.base, (4, 4, 4)))


@pytest.mark.parametrize("name", SHIPPED)
def test_joint_axes_in_both_conventions(name):
    """The joint axes are the same lines whatever the convention (the flange is the same,
    and so is the motion each joint causes)."""
    robot = dhkin.load_robot(name)
    if robot.convention != "standard":
        pytest.skip("shipped as modified")
    modified = dhkin.modified_from_standard(robot)
    q = RNG.uniform(-np.pi, np.pi, robot.n)
    d1, p1 = kinematics.joint_axes(robot, q)
    d2, p2 = kinematics.joint_axes(modified, q)
    np.testing.assert_allclose(d1, d2, atol=1e-12)
    gap = p2 - p1
    along = np.sum(gap * d1, axis=1, keepdims=True) * d1
    np.testing.assert_allclose(gap - along, 0, atol=1e-12)


def test_wam7_stands_up_and_planar_arm_closed_form():
    wam = dhkin.load_robot("wam7")
    assert abs(wam.fk(np.zeros(7))[2, 3] - 0.91) < 1e-12
    planar = dhkin.robot_from_dict({"name": "2R", "convention": "standard", "joints": [
        {"type": "revolute", "a": 0.5, "alpha": 0, "d": 0, "limits": [-3, 3]},
        {"type": "revolute", "a": 0.3, "alpha": 0, "d": 0, "limits": [-3, 3]}]})
    q = np.array([0.4, -1.1])
    x = 0.5 * np.cos(q[0]) + 0.3 * np.cos(q.sum())
    y = 0.5 * np.sin(q[0]) + 0.3 * np.sin(q.sum())
    np.testing.assert_allclose(planar.fk(q)[:2, 3], [x, y], atol=1e-15)


def test_locked_joint_offsets_finds_table_2_in_the_wam7():
    wam7, wam6 = dhkin.load_robot("wam7"), dhkin.load_robot("wam6")
    delta, residual = kinematics.locked_joint_offsets(wam7, wam6, joint=3)
    assert residual < 1e-12
    assert np.all(delta >= -np.pi) and np.all(delta < np.pi)
    phi = np.arctan2(-0.55, 0.045)
    np.testing.assert_allclose(delta[:3], [0.0, phi, -phi], atol=1e-9)


@pytest.mark.parametrize("name", SHIPPED + [str(ARMS / "stanford.yaml"),
                                            str(ARMS / "adept_cobra600.yaml")])
def test_compiled_fk_matches_the_batched_fk(name):
    """Revolute and prismatic arms (Stanford, SCARA), both conventions."""
    robot = dhkin.load_robot(name)
    variants = [robot] + ([dhkin.modified_from_standard(robot)]
                          if robot.convention == "standard" else [])
    for variant in variants:
        fk = kinematics.compiled_fk(variant)
        for row in np.random.default_rng(1).uniform(-1, 1, size=(5, robot.n)):
            np.testing.assert_allclose(fk(row), variant.fk(row), atol=1e-14)
    with pytest.raises(ValueError, match="joint values"):
        kinematics.compiled_fk(robot)(np.zeros(robot.n + 1))
