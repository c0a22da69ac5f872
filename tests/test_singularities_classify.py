"""dhkin.singularities.classify: naming a singular configuration from the geometry."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp

import dhkin
from dhkin.singularities import KINDS, FactorSolver
from dhkin.singularities.classify import (
    Classification,
    classify,
    generic_wrist_pairs,
    parallel_pairs,
)
from dhkin.singularities.geometry import (
    distance_from_shoulder_axis,
    shoulder_reach,
    wrist_point,
)
from dhkin.singularities.proximity import distance_model

OUR = dhkin.load_robot("our")
WAM = dhkin.load_robot("wam6")


def named(robot, q_deg):
    generic = generic_wrist_pairs(robot, np.full(robot.n, 0.3))
    return classify(robot, np.deg2rad(q_deg), generic)


def test_the_rules_on_known_configurations():
    wrist = named(OUR, [10, 20, 30, 40, 0, 60])            # theta5 = 0: axes 4, 6 parallel
    assert wrist.kind == "wrist" and "joints 4 and 6" in wrist.description
    assert named(WAM, [10, 20, 30, 40, 0, 60]).description.startswith(
        "the axes of joints 4 and 6 are collinear")         # spherical wrist: in line
    elbow = named(OUR, [10, 20, 0, 40, 50, 60])            # theta3 = 0: stretched out
    assert elbow.kind == "elbow" and "stretched out" in elbow.description
    # the WAM's wrist centre on axis 1: a2 c2 - a3 c23 + d4 s23 = 0, solved for theta3
    theta2, theta3 = WAM.symbols[1:3]
    shoulder_factor = (sp.sqrt(sp.Rational(304525, 1000000)) * sp.cos(theta2)
                       - sp.Rational(45, 1000) * sp.cos(theta2 + theta3)
                       + sp.Rational(3, 10) * sp.sin(theta2 + theta3))
    q = np.deg2rad([10, 70, 0, 40, 50, 60])
    q[2] = FactorSolver(shoulder_factor, WAM).roots_for(theta3, q)[0]
    q = np.degrees(q)
    assert dhkin.measures.smallest_singular_value(WAM, np.deg2rad(q)) < 1e-9
    shoulder = named(WAM, q)
    assert shoulder.kind == "shoulder" and "axis of joint 1" in shoulder.description
    assert 1 in shoulder.null_joints
    assert {wrist.kind, elbow.kind, shoulder.kind} <= set(KINDS)
    assert isinstance(wrist, Classification)


def test_a_sub_arm_of_a_redundant_arm():
    wam7 = dhkin.load_robot("wam7")
    generic = generic_wrist_pairs(wam7, np.full(7, 0.3))
    q = np.deg2rad([10, 20, 30, 40, 50, 0, 60])                # theta6 = 0
    assert classify(wam7, q, generic, [0, 1, 3, 4, 5, 6]).kind == "wrist"


def test_parallel_pairs():
    directions = np.array([[0, 0, 1.0], [0, 1.0, 0], [0, 0, -1.0], [1e-9, 0, 1.0]])
    assert parallel_pairs(directions, [0, 1, 2, 3]) == {(0, 2), (0, 3), (2, 3)}
    assert generic_wrist_pairs(OUR, np.full(6, 0.3)) == set()


def scaled(robot, factor):
    """The same arm with every length times ``factor`` (angles unchanged)."""
    joints = tuple(dataclasses.replace(j, a=j.a * factor, d=j.d * factor) for j in robot.joints)
    base, tool = robot.base.copy(), robot.tool.copy()
    base[:3, 3] *= factor
    tool[:3, 3] *= factor
    return dataclasses.replace(robot, joints=joints, base=base, tool=tool)


def shoulder_configuration():
    theta2, theta3 = WAM.symbols[1:3]
    shoulder_factor = (sp.sqrt(sp.Rational(304525, 1000000)) * sp.cos(theta2)
                       - sp.Rational(45, 1000) * sp.cos(theta2 + theta3)
                       + sp.Rational(3, 10) * sp.sin(theta2 + theta3))
    q = np.deg2rad([10, 70, 0, 40, 50, 60])
    q[2] = FactorSolver(shoulder_factor, WAM).roots_for(theta3, q)[0] + 1e-12  # a float root
    return q


def test_lengths_are_compared_relative_to_the_arm():
    """The same WAM, 10^8 times larger, at a root 1e-12 rad off: its wrist centre is on axis
    1 up to about 1e-12 times its size, far above the old absolute 1e-9 m, so the sentence
    fell back to "the wrist has reached a plane"; relative to the length scale it is the
    same sentence at every size."""
    q = np.degrees(shoulder_configuration())
    for factor in (1, 1e8, 1e-4):
        arm = scaled(WAM, factor)
        assert arm.length_scale == pytest.approx(WAM.length_scale * factor)
        shoulder = named(arm, q)
        assert shoulder.kind == "shoulder", factor
        assert shoulder.description.startswith("the wrist centre lies on the axis of joint 1")


@pytest.mark.parametrize("name, point", [
    ("planar2r", "flange"), ("planar3r", 2), ("tests/data/arms/rawr_orion5.yaml", 3),
    ("tests/data/arms/kuka_youbot_arm.yaml", 3), ("ur5", 4), ("puma560", "wrist-center"),
    ("wam7", "wrist-center")])
def test_one_wrist_point_for_the_classes_and_the_measures(name, point):
    """The classification's wrist point (its sentences) and the elbow measure's point are
    one rule: :func:`dhkin.singularities.geometry.wrist_point`."""
    robot = dhkin.load_robot(name)
    assert wrist_point(robot).point == point
    plans = [p for p in distance_model(robot).plans if p is not None and p.kind == "elbow"] if (
        robot.n >= 3) else []
    assert all(p.point == wrist_point(robot) for p in plans)


def test_shoulder_reach_is_the_distance_from_the_shoulder_plane():
    z = np.array([[0.0, 0, 1], [0, 1, 0], [0, 1, 0]])
    points = np.zeros((3, 3))
    assert shoulder_reach(z, points, np.array([0.3, 0.1, 0.5])) == pytest.approx(-0.3)  # along -x
    assert shoulder_reach(z, points, np.array([0.0, 0.7, 0.5])) == pytest.approx(0.0)
    parallel = np.array([[0.0, 0, 1], [0, 0, 1], [0, 0, 1]])   # a planar arm: from axis 1
    assert shoulder_reach(parallel, points, np.array([0.3, 0.4, 0.5])) == pytest.approx(0.5)
    assert distance_from_shoulder_axis(parallel, points + [[0, 0, 0], [1, 0, 0], [0, 0, 0]],
                                       np.array([0.3, 0.4, 0.0])) == pytest.approx(0.5)
