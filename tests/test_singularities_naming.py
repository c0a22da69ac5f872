"""dhkin.singularities.naming: one rule names a factor from its zeros, for the 6-joint
analysis and for the redundant one (they used to word a zero outside the joint limits
differently, and the redundant one left a factor without real zeros undescribed)."""

from __future__ import annotations

import numpy as np
import sympy as sp

import dhkin
from dhkin.singularities import analyse
from dhkin.singularities.naming import NO_REAL_ZERO, name_factor, one_variable_solutions
from dhkin.singularities.trigpoly import TrigVariables

OUTSIDE = "; no zero inside the joint limits (named at a zero outside them: "

#: The elbow limited to 10..170 deg: its singularities (theta2 = 0, 180 deg) lie outside.
LIMITED = """name: {name}
convention: standard
joints:
  - {{type: revolute, a: 0.5, alpha: 0, d: 0, offset: 0, limits: [-pi, pi]}}
  - {{type: revolute, a: 0.4, alpha: 0, d: 0, offset: 0, limits: [pi/18, 17*pi/18]}}
{third}"""
THIRD = "  - {type: revolute, a: 0, alpha: 0, d: 0, offset: 0, limits: [-pi, pi]}\n"


def _arm(tmp_path, name, third=""):
    path = tmp_path / f"{name}.yaml"
    path.write_text(LIMITED.format(name=name, third=third))
    return dhkin.load_robot(path)


def test_a_zero_outside_the_limits_is_worded_alike_square_and_redundant(tmp_path):
    # square: det of (vx, vy) of a 2R arm is a1 a2 s2
    square = analyse(_arm(tmp_path, "two"), task="vx,vy")
    (elbow,) = [f for f in square.factors if f.variables]
    # redundant: (vx, vy) of a 3R arm without a last link; s2 divides every non-zero minor
    redundant = analyse(_arm(tmp_path, "three", THIRD), task="vx,vy")
    assert redundant.minors is not None
    (common,) = redundant.factors
    for factor in (elbow, common):
        assert factor.kind == "elbow"
        assert OUTSIDE in factor.description and factor.description.endswith(" deg)")
    assert elbow.solutions_deg == {"theta2": []}


def test_no_real_zero_is_described():
    robot = dhkin.load_robot("our")
    kind, description = name_factor(robot, [], lambda: None, set(), None, tuple(range(6)))
    assert (kind, description) == ("other", NO_REAL_ZERO)


def test_several_kinds_on_one_zero_set_are_listed():
    robot = dhkin.load_robot("our")
    elbow = np.deg2rad([0, 30, 0, 10, 40, 0])      # theta3 = 0: stretched out
    wrist = np.deg2rad([0, 30, 50, 10, 0, 0])      # theta5 = 0
    kind, description = name_factor(robot, [elbow, wrist, wrist], lambda: None, set(), None,
                                    tuple(range(6)))
    assert kind == "elbow"
    assert description.startswith("several kinds on this zero set (elbow at 1, wrist at 2 of "
                                   "the 3 sampled points)")


def test_one_variable_solutions_only_for_one_variable():
    robot = dhkin.load_robot("our")
    t2, t3 = robot.symbols[1:3]
    variables = TrigVariables.of(robot)
    assert one_variable_solutions(robot, sp.sin(t2 + t3), variables) == {}
    assert one_variable_solutions(robot, sp.sin(t3), variables) == {t3: [0, sp.pi]}
