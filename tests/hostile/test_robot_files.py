"""Hostile robot descriptions, through every entry point (issue 24, items 7, 11, 14).

Whatever a robot file or a dict holds, loading it either works or raises one
:class:`dhkin.RobotFileError` line that names the joint and the field: never an
ExpressionError, OverflowError or TypeError, never a silently absurd arm. Lengths are
finite and within :data:`dhkin.model.robotfile.MAX_DIMENSION` metres; angles within
:data:`~dhkin.model.robotfile.MAX_ANGLE`; the degree form ``"170 deg"`` is exact.
"""

from __future__ import annotations

import copy
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import dhkin
from dhkin.cli import main
from dhkin.model.expr import ExpressionError, parse_expression

ARM = {"name": "hostile", "convention": "standard", "joints": [
    {"type": "revolute", "a": 0.5, "alpha": 0, "d": 0, "offset": 0, "limits": ["-pi", "pi"]},
    {"type": "prismatic", "a": 0, "alpha": 0, "theta": 0, "offset": 0, "limits": [0, 1]},
]}


def arm(joint: int = 0, **fields) -> dict:
    data = copy.deepcopy(ARM)
    data["joints"][joint].update(fields)
    return data


def refused(data) -> dhkin.RobotFileError:
    with pytest.raises(dhkin.RobotFileError) as caught:
        dhkin.robot_from_dict(data)
    message = str(caught.value)
    assert "\n" not in message and len(message) < 300
    return caught.value


def short(value) -> str:
    return repr(value)[:16]


# every malformed number: one RobotFileError naming the joint and the field
HUGE_OR_ODD = [10 ** 400, -10 ** 400, 2 ** 70, 1e308, -1e308, 1e300, 1.0e-101, float("nan"),
               float("inf"), "1e75*1e75", "10**400", "1e999", "(10**60)**2", "1e7",
               "sqrt(-1)", "1/0", "pi**pi", True, None, [1], {"x": 1}, "", "deg"]


@pytest.mark.parametrize("field", ["a", "d", "alpha", "offset"])
@pytest.mark.parametrize("value", HUGE_OR_ODD, ids=short)
def test_malformed_numbers_name_joint_and_field(field, value):
    error = refused(arm(0, **{field: value}) if field != "d" else arm(0, d=value))
    assert error.joint == 1 and error.field == field


@pytest.mark.parametrize("value", [10 ** 400, 1e308, "1e75*1e75", 2e6, float("nan")], ids=short)
def test_tool_and_base_numbers_are_checked(value):
    for part in ("tool", "base"):
        data = copy.deepcopy(ARM)
        data[part] = {"xyz": [value, 0, 0]}
        error = refused(data)
        assert error.field == f"{part}.xyz"


def test_lengths_beyond_the_physical_range_are_refused():
    """Item 11: 'a: 1e75*1e75' loaded and the analysis reported rows as zero."""
    error = refused(arm(0, a="1e75*1e75"))
    assert "1e+06 m" in str(error) or "1e6 m" in str(error)
    refused(arm(1, limits=[0, 2e6]))  # a prismatic limit is a length
    assert dhkin.robot_from_dict(arm(0, a=1e6)).joints[0].a == 10 ** 6  # the bound itself


def test_numpy_scalars_are_numbers():
    robot = dhkin.robot_from_dict(arm(0, a=np.float64(0.25), d=np.int64(1)))
    assert robot.joints[0].a == sp.Rational(1, 4) and robot.joints[0].d == 1


def test_degree_form_is_exact_and_works_for_every_angle():
    robot = dhkin.robot_from_dict(arm(0, alpha="90 deg", offset="-45 deg",
                                      limits=["-170 deg", "170 deg"]))
    joint = robot.joints[0]
    assert joint.alpha == sp.pi / 2 and joint.offset == -sp.pi / 4
    assert joint.limits == (-sp.Rational(17, 18) * sp.pi, sp.Rational(17, 18) * sp.pi)
    data = copy.deepcopy(ARM)
    data["tool"] = {"rpy": [0, "90 deg", 0]}
    assert dhkin.robot_from_dict(data).tool[0, 2] == 1
    assert parse_expression("90 deg", degrees=True) == sp.pi / 2
    assert parse_expression("45 + 45 deg", degrees=True) == sp.pi / 2  # the whole value


@pytest.mark.parametrize("joint, field, value", [(0, "a", "1 deg"), (0, "d", "2 deg"),
                                                 (1, "offset", "3 deg"),
                                                 (1, "limits", ["0 deg", "1 deg"])])
def test_degrees_are_refused_for_lengths(joint, field, value):
    error = refused(arm(joint, **{field: value}))
    assert error.field == field and "metres" in str(error)


def test_degree_form_outside_robot_files_is_an_expression_error():
    with pytest.raises(ExpressionError):
        parse_expression("90 deg")
    with pytest.raises(ExpressionError):
        parse_expression("90 deg deg", degrees=True)


def test_limits_in_degrees_written_as_radians_are_refused():
    """Item 14: 'limits: [-170, 170]' was read as radians (-9740 .. 9740 deg)."""
    error = refused(arm(0, limits=[-170, 170]))
    assert error.field == "limits" and "170 deg" in str(error)
    assert "Robot files" in str(error)
    dhkin.robot_from_dict(arm(0, limits=["-4*pi", "4*pi"]))  # the bound itself


def test_robot_file_errors_from_files_name_the_joint(tmp_path, capsys):
    for value in ("1.0e+308", "1.0e-101", "'1e75*1e75'", "100000000000000000000000"):
        path = tmp_path / "arm.yaml"
        path.write_text("name: t\nconvention: standard\njoints:\n"
                        f"  - {{type: revolute, a: {value}, alpha: 0, d: 0, limits: [-1, 1]}}\n")
        assert main(["show", str(path)]) == 2
        out, err = capsys.readouterr()
        assert out == "" and err.count("\n") == 1
        assert "joint 1: field 'a'" in err, err


def test_the_reference_page_example_loads(tmp_path):
    """The example of book/reference/robot-file.md is a valid robot file, as documented."""
    page = Path(__file__).resolve().parents[2] / "book" / "reference" / "robot-file.md"
    example = re.search(r"```yaml\n(.*?)```", page.read_text(), re.S).group(1)
    path = tmp_path / "example.yaml"
    path.write_text(example)
    robot = dhkin.load_robot(path)
    assert robot.n == 4 and robot.joints[0].alpha == sp.pi / 2 and robot.joints[3].flip
    assert not robot.joints[2].revolute and robot.base[0, 0] == -1
    for field in ("name", "source", "description", "convention", "joints", "tool", "base",
                  "type", "alpha", "theta", "offset", "flip", "limits", "xyz", "rpy"):
        assert f"`{field}`" in page.read_text(), field
