"""Issue 24, item 3: a bounded exact analysis (time limit, progress) and the sampled one
(``--numeric``). No timing is asserted beyond "returns well within 30 s"."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
import yaml

import dhkin
from dhkin.cli import main
from dhkin.robot import robot_from_dict
from dhkin.singularities import AnalysisTimeout, NumericAnalysis, analyse
from dhkin.singularities.budget import Budget, checked_time_limit
from dhkin.tolerances import SEARCH_SINGULAR

ARMS = Path(__file__).resolve().parent / "data" / "arms"


def random_arm(joints: int, seed: int = 8) -> dict:
    """A revolute arm of random geometry (no twist a multiple of pi/2)."""
    rng = np.random.default_rng(seed)
    return {"name": f"random {joints}R", "convention": "standard", "joints": [
        {"type": "revolute", "a": round(float(rng.uniform(0.05, 0.5)), 3),
         "alpha": round(float(rng.uniform(0.2, 1.3)), 3),
         "d": round(float(rng.uniform(0.05, 0.5)), 3), "offset": 0, "limits": ["-pi", "pi"]}
        for _ in range(joints)]}


@pytest.fixture
def arm_file(tmp_path):
    def write(joints: int) -> str:
        path = tmp_path / f"random{joints}.yaml"
        path.write_text(yaml.safe_dump(random_arm(joints)))
        return str(path)
    return write


def run(capsys, *argv):
    try:
        code = main(list(argv))
    except SystemExit as stop:  # argparse's one-line errors
        code = stop.code
    out, err = capsys.readouterr()
    return code, out, err


# ----- the time limit -----------------------------------------------------------------------


def test_time_limit_stops_an_eight_joint_arm():
    robot = robot_from_dict(random_arm(8))
    started = time.perf_counter()
    with pytest.raises(AnalysisTimeout) as caught:
        analyse(robot, time_limit=1)
    assert time.perf_counter() - started < 30
    message = str(caught.value)
    assert "\n" not in message and "time limit of 1 s reached during" in message
    assert "--numeric" in message and caught.value.stage
    assert isinstance(caught.value, TimeoutError)


def test_cli_time_limit_ends_in_one_line(capsys, arm_file):
    code, out, err = run(capsys, "singularities", arm_file(8), "--time-limit", "1")
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("dhkin singularities: error: random 8R: ")
    assert "time limit of 1 s" in err and "--numeric" in err


def test_too_many_minors_refused_at_once(capsys, arm_file):
    started = time.perf_counter()
    code, out, err = run(capsys, "singularities", arm_file(40))
    assert time.perf_counter() - started < 30
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "3838380 maximal minors" in err and "--numeric" in err


def test_a_timer_of_the_caller_survives(monkeypatch):
    import signal
    fired = []
    previous = signal.signal(signal.SIGALRM, lambda *_: fired.append(1))
    try:
        signal.setitimer(signal.ITIMER_REAL, 100)
        analyse(dhkin.load_robot("planar2r"), time_limit=50)
        left, _ = signal.setitimer(signal.ITIMER_REAL, 0)
        assert 0 < left <= 100 and signal.getsignal(signal.SIGALRM) is not None
        assert not fired
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@pytest.mark.parametrize("value", ["0", "-1", "nan", "NaN", "abc", "", "-inf", "0x10"])
def test_hostile_time_limits(capsys, value):
    code, out, err = run(capsys, "singularities", "planar2r", f"--time-limit={value}")
    assert code == 2 and out == "" and err.count("\n") == 1
    assert "time limit" in err


@pytest.mark.parametrize("value", ["inf", "1e308", "30"])
def test_large_time_limits_are_no_limit(capsys, value):
    code, out, _ = run(capsys, "singularities", "planar2r", "--time-limit", value)
    assert code == 0 and "Singularities of" in out


@pytest.mark.parametrize("value", [0, -2.0, float("nan"), "x", [1]])
def test_api_time_limit_checked(value):
    with pytest.raises(ValueError, match="time limit"):
        analyse(dhkin.load_robot("planar2r"), time_limit=value)
    with pytest.raises(ValueError, match="time limit"):
        checked_time_limit(value)


# ----- progress -----------------------------------------------------------------------------


def test_progress_lines_on_stderr(capsys):
    code, out, err = run(capsys, "singularities", "planar3r", "--task", "vx,vy",
                         "--progress")
    assert code == 0 and "Singularities of" in out
    lines = err.splitlines()
    assert lines and all(line.startswith("... ") for line in lines)
    assert "... the 3 maximal minors" in lines
    assert "... factoring the minors: 3 of 3 (without theta3)" in lines


def test_no_progress_without_the_option_off_a_terminal(capsys):
    code, _, err = run(capsys, "singularities", "planar3r", "--task", "vx,vy")
    assert code == 0 and err == ""


def test_ticks_are_throttled():
    messages = []
    budget = Budget(None, messages.append)
    budget.stage("many items")
    for k in range(1, 1001):
        budget.tick(k, 1000)
    assert messages[0] == "many items" and messages[-1] == "many items: 1000 of 1000"
    assert len(messages) < 100


def test_api_progress_callback():
    messages = []
    analyse(dhkin.load_robot("wam6"), progress=messages.append)
    assert "the block determinants" in messages and "factoring" in messages
    assert any(m.startswith("solving and naming the factors: 1 of ") for m in messages)


# ----- --numeric ----------------------------------------------------------------------------


def _sigma_min(robot, configuration, task):
    q = np.array([x if p else math.radians(x)
                  for x, p in zip(configuration, robot.prismatic, strict=True)])
    rows = [("vx", "vy", "vz", "wx", "wy", "wz").index(t) for t in task]
    return np.linalg.svd(robot.jacobian(q)[rows], compute_uv=False)[-1]


NUMERIC_CASES = [("our", None), ("wam7", None), ("planar2r", "vx,vy"), ("planar3r", None),
                 (str(ARMS / "stanford.yaml"), None), ("puma560", "position"),
                 ("planar3r", "vx,vy")]


@pytest.mark.parametrize("name, task", NUMERIC_CASES)
def test_numeric_json_verified(capsys, name, task):
    argv = ["singularities", name, "--numeric", "--json"] + (["--task", task] if task else [])
    code, out, err = run(capsys, *argv)
    assert code == 0 and err == ""
    data = json.loads(out)
    assert data["method"] == "numeric" and data["complete"] is False
    assert any("can be missed" in note for note in data["notes"])
    assert data["sets"] and data["singular"] == sum(s["count"] for s in data["sets"])
    robot = dhkin.load_robot(name)
    for group in data["sets"]:
        assert group["kind"] in ("wrist", "elbow", "shoulder", "other")
        assert group["rank_drop"] >= 1 and group["max_sigma_min"] < SEARCH_SINGULAR
        if len(data["task"]) < robot.n:  # generic null motions: none is the singular one
            assert group["null_motion"] is None
        else:
            assert len(group["null_motion"]) == robot.n
        assert len(group["lost_motion"]) == len(data["task"])
        for configuration, sigma in zip(group["configurations_deg"], group["sigma_min"],
                                        strict=True):
            assert _sigma_min(robot, configuration, data["task"]) < SEARCH_SINGULAR
            assert sigma < SEARCH_SINGULAR


@pytest.mark.parametrize("name, task", NUMERIC_CASES[:4] + NUMERIC_CASES[-1:])
def test_numeric_text(capsys, name, task):
    argv = ["singularities", name, "--numeric"] + (["--task", task] if task else [])
    code, out, err = run(capsys, *argv)
    assert code == 0 and err == ""
    assert out.startswith("Sampled singularities of ") and "can be missed" in out
    assert "descents reached a singular configuration" in out and "  1. " in out


def test_numeric_is_reproducible():
    robot = dhkin.load_robot("ur5")
    first, second = (analyse(robot, method="numeric", seed=3) for _ in range(2))
    assert isinstance(first, NumericAnalysis)
    assert [s.to_json()["configurations_deg"] for s in first.sets] == [
        s.to_json()["configurations_deg"] for s in second.sets]


def test_numeric_with_symbolic_parameters_refused(capsys):
    code, out, err = run(capsys, "singularities", "our", "--numeric", "--symbolic-parameters")
    assert code == 2 and out == "" and err.count("\n") == 1


def test_numeric_bounded_by_the_time_limit():
    with pytest.raises(AnalysisTimeout, match="time limit of 0.01 s"):
        analyse(robot_from_dict(random_arm(40)), method="numeric", time_limit=0.01)


def test_unknown_method():
    with pytest.raises(ValueError, match="unknown method"):
        analyse(dhkin.load_robot("planar2r"), method="sampled")


def general_6r() -> dhkin.Robot:
    """The general 6R of issue 24: the Puma 560 with alpha3 = 1 rad (not a multiple of
    pi/2; benchmarks/singularity_speed.py --general times it and its kin)."""
    data = yaml.safe_load((Path(__file__).resolve().parents[1] / "robots" / "puma560.yaml")
                          .read_text())
    data["joints"][2]["alpha"] = 1
    return robot_from_dict(data)


@pytest.mark.parametrize("name", ["our", "ur5", "puma560", "wam6", "general 6R"])
def test_numeric_sets_lie_on_the_exact_factors(name):
    robot = general_6r() if name == "general 6R" else dhkin.load_robot(name)
    exact = analyse(robot)
    assert all(f.verification.passed for f in exact.factors if f.variables)
    sampled = analyse(robot, method="numeric")
    factors = [f for f in exact.factors if f.variables]
    values = [sp.lambdify(robot.symbols, f.expression, "numpy") for f in factors]
    table = np.array([[abs(float(f(*np.radians(q)))) for f in values]
                      for group in sampled.sets for q in group.configurations_deg])
    assert len(table) >= 10
    assert table.min(axis=1).max() < 1e-6  # each configuration on some exact factor
    assert table.min(axis=0).max() < 1e-6  # each exact factor hit by some configuration


def test_numeric_never_singular_task(capsys):
    """planar2r with vx, vy, wz never loses rank (the exact analysis says so too): no
    set, and a note saying that the descents found none."""
    code, out, _ = run(capsys, "singularities", "planar2r", "--numeric", "--json")
    data = json.loads(out)
    assert code == 0 and data["sets"] == [] and data["singular"] == 0
    assert any("none of the" in note for note in data["notes"])
    assert not analyse(dhkin.load_robot("planar2r")).conditions
