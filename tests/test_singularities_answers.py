"""Issue 24, the analysis answers: one-row tasks, the wrist-centre position task, the
minor sizes in the messages, the DH-symbol form of every task and the JSON schema."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import dhkin
from dhkin.singularities import analyse
from dhkin.singularities.proximity import distance, path_distances

# ----- item 2: a one-row task ----------------------------------------------------------------


@pytest.mark.parametrize(("name", "task"), [("planar2r", "vx"), ("planar3r", "vx"),
                                             ("puma560", "wz")])
def test_a_one_row_task_is_analysed(name, task):
    """The shoulder rule needs two axes: a one-joint sub-arm (a 1x1 minor) has one."""
    result = analyse(dhkin.load_robot(name), task=task)
    assert result.task == (task,)


def test_conditions_speak_of_the_real_minor_size():
    """planar2r vx: the 1x2 row loses rank where both entries vanish (s1 = s12 = 0)."""
    result = analyse(dhkin.load_robot("planar2r"), task="vx")
    assert result.conditions
    for condition in result.conditions:
        assert "1x1 minor" in condition.description and "6x6" not in condition.description
    text = dhkin.singularities.report_text(result)
    assert "Factors: none" not in text and "6x6" not in text


# ----- item 12: the position task at the wrist centre ----------------------------------------

ROOT = Path(__file__).resolve().parents[1]
SPHERICAL = [p for p in sorted((ROOT / "robots").glob("*.yaml"))
             + sorted((ROOT / "tests" / "data" / "arms").glob("*.yaml"))
             if dhkin.load_robot(p).has_spherical_wrist]


def _wrist_sigma(robot, q) -> np.ndarray:
    """sigma_min of the position rows of J at the wrist centre, shape (...)."""
    return np.linalg.svd(robot.jacobian(q, point="wrist-center")[..., :3, :],
                         compute_uv=False)[..., -1]


def test_every_shipped_and_published_spherical_wrist_is_checked():
    assert {p.stem for p in SPHERICAL} >= {"puma560", "wam6", "wam7", "abb_irb140",
                                          "kuka_kr5", "stanford"}


@pytest.mark.parametrize("path", SPHERICAL, ids=[p.stem for p in SPHERICAL])
def test_wrist_centre_position_task_matches_the_numeric_rank(path):
    """Each reported set has rank < 3 at random points of it; a generic configuration has
    rank 3; the shoulder and elbow are not named after the wrist."""
    robot = dhkin.load_robot(path)
    result = analyse(robot, point="wrist-center", task="position")
    rng = np.random.default_rng(7)
    generic = rng.uniform(robot.limits[:, 0], robot.limits[:, 1], (50, robot.n))
    assert np.median(_wrist_sigma(robot, generic)) > 1e-6
    assert not any("never lose" in note for note in result.notes)
    sets = [f for f in result.factors if f.variables] + list(result.conditions or ())
    assert sets, f"{robot.name}: no singular set of the wrist-centre position rows"
    for factor in (f for f in result.factors if f.variables):
        assert factor.kind != "wrist"
        for symbol, values in factor.solutions.items():
            k = robot.symbols.index(symbol)
            for value in values:
                q = generic[:5].copy()
                q[:, k] = float(value)
                assert np.all(_wrist_sigma(robot, q) < 1e-9), (robot.name, factor.equation)
        if factor.verification is not None:
            assert factor.verification.passed
    for condition in result.conditions or ():
        q = np.radians(condition.configuration_deg)
        assert _wrist_sigma(robot, q) < 1e-6, (robot.name, condition.condition)


def test_a_never_singular_verdict_carries_its_numeric_check():
    """planar2r's vx, vy, wz never lose rank; the note says how low sigma_min got."""
    robot = dhkin.load_robot("planar2r")
    result = analyse(robot)
    note = next(n for n in result.notes if "never lose rank" in n)
    reached = float(note.split("search reached is ")[1].split(";")[0])
    rng = np.random.default_rng(3)
    q = rng.uniform(robot.limits[:, 0], robot.limits[:, 1], (2000, robot.n))
    sampled = np.linalg.svd(robot.jacobian(q)[:, [0, 1, 5]], compute_uv=False)[:, -1].min()
    assert reached > 1e-3 and sampled > 1e-3


# ----- item 13: distance for a task -----------------------------------------------------------


def test_distance_takes_a_task():
    """planar2r's position rows lose rank on sin(theta2) = 0: 60 deg from theta2 = 60."""
    robot = dhkin.load_robot("planar2r")
    result = distance(robot, np.radians([0.0, 60.0]), task="position")
    assert result.task == ("vx", "vy", "vz")
    (elbow,) = result.factors
    assert elbow.expression == "sin(theta2)"
    assert float(elbow.joint_distance_deg) == pytest.approx(60.0)
    assert float(elbow.sigma_min_nearest) < 1e-12          # of the task rows
    assert float(result.sigma_min) > 0.1


def test_distance_with_no_singular_set_says_why():
    """planar2r's default task (vx, vy, wz) never loses rank: the result says so."""
    result = distance(dhkin.load_robot("planar2r"), np.radians([0.0, 60.0]))
    assert result.factors == () and result.task == ("vx", "vy", "wz")
    assert any("never lose rank" in note for note in result.notes)
    path = path_distances(dhkin.load_robot("planar2r"), np.radians([[0.0, 60.0]]),
                          task="position")
    assert path.task == ("vx", "vy", "vz") and path.factors[0].closest_deg == pytest.approx(60)
