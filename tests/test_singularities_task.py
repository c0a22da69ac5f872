"""dhkin.singularities on any number of joints and any task rows: short arms (planar 2R and
3R, a SCARA, a 4- and a 5-joint arm), float DH tables against exact ones, flipped joints,
and the one-line errors of bad tasks.

Every exact result is checked against the numeric Jacobian of :mod:`dhkin.jacobian` (itself
checked against an independent reference in ``tests/test_published_arms.py``): the product
of the factors against the numeric determinant of the task rows, every solution singular,
every singular configuration of the numeric search explained.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import dhkin
from dhkin.cli import main
from dhkin.singularities import analyse
from dhkin.singularities.exact import TASK_ROWS, task_rows

ROOT = Path(__file__).resolve().parents[1]
ARMS = ROOT / "tests" / "data" / "arms"

SHORT = {  # file, task, expected factors (canonical form) and kinds
    "planar2:position": ("planar2", "position", {"sin(theta2)": "elbow"}),
    "planar3": ("planar3", None, {"sin(theta2)": "elbow"}),
    "cobra600": ("adept_cobra600", None, {"sin(theta2)": "elbow"}),
    "orion5": ("rawr_orion5", None, {"sin(theta3)": "elbow"}),
    "youbot": ("kuka_youbot_arm", None, {"sin(theta3)": "elbow"}),
}


def _arm(stem: str) -> dhkin.Robot:
    return dhkin.load_robot(str(ARMS / f"{stem}.yaml"))


def _determinant_matches(result, rows, samples: int = 5) -> None:
    """The product of the factors equals the numeric determinant of the task rows."""
    robot = result.robot
    value = sp.lambdify(robot.symbols, result.determinant, "numpy")
    rng = np.random.default_rng(3)
    for _ in range(samples):
        q = rng.uniform(robot.limits[:, 0], robot.limits[:, 1])
        numeric = np.linalg.det(robot.jacobian(q)[list(rows)])
        assert float(value(*q)) == pytest.approx(numeric, rel=1e-9, abs=1e-12)


@pytest.fixture(scope="module")
def short_results():
    return {key: analyse(_arm(stem), task=task) for key, (stem, task, _) in SHORT.items()}


@pytest.mark.parametrize("key", sorted(SHORT))
def test_short_arms_factors_kinds_and_checks(short_results, key):
    result = short_results[key]
    expected = SHORT[key][2]
    found = {sp.sstr(f.expression): f.kind for f in result.factors if f.variables}
    assert found == expected
    for f in result.factors:
        if f.variables:
            assert f.verification is not None and f.verification.passed
    rows = task_rows(result.task)
    if result.determinant is not None:
        _determinant_matches(result, rows)
    else:
        assert result.search.singular == result.search.explained


def test_default_tasks_are_the_rows_that_move(short_results):
    assert short_results["planar3"].task == ("vx", "vy", "wz")
    assert short_results["cobra600"].task == ("vx", "vy", "vz", "wz")
    assert short_results["youbot"].task == TASK_ROWS


def test_planar_2r_with_wz_never_loses_rank_and_says_which_task_can():
    result = analyse(_arm("planar2"))
    assert result.task == ("vx", "vy", "wz")
    assert result.determinant is None and not result.factors and not result.conditions
    assert result.search.singular == 0
    assert any("never lose rank" in n and "--task position" in n for n in result.notes)


def test_flipped_joint_determinant_matches_the_numeric_one():
    jaco = _arm("kinova_jaco2_6dof")
    assert jaco.joints[0].flip
    result = analyse(jaco)
    _determinant_matches(result, range(6))
    for f in result.factors:
        if f.variables:
            assert f.verification is not None and f.verification.passed


def _float_copy(tmp_path, source: Path) -> Path:
    text = source.read_text().replace("-pi/2", "-1.57079632679").replace(
        "pi/2", "1.57079632679").replace("alpha: pi,", "alpha: 3.14159265359,")
    path = tmp_path / source.name
    path.write_text(text)
    return path


@pytest.mark.parametrize("source", [ROOT / "robots" / "puma560.yaml", ARMS / "kuka_kr5.yaml"])
def test_float_table_gives_the_exact_answer(tmp_path, source):
    exact = analyse(dhkin.load_robot(str(source)))
    floats = dhkin.load_robot(str(_float_copy(tmp_path, source)))
    snapped = analyse(floats)

    def summary(result):
        return [(sp.sstr(f.expression), f.kind, f.solutions_deg) for f in result.factors]

    assert summary(snapped) == summary(exact)
    assert any("1.57079632679 was read as pi/2" in n for n in snapped.notes)
    assert "elbow" in {f.kind for f in snapped.factors}
    kept = analyse(floats, exact_floats=True)
    assert not any("was read as" in n for n in kept.notes)
    assert summary(kept) != summary(exact)


@settings(max_examples=40, deadline=None)
@given(st.sets(st.sampled_from(TASK_ROWS), min_size=1))
def test_task_rows_parse_any_subset_in_order(names):
    rows = task_rows(",".join(sorted(names)))
    assert [TASK_ROWS[r] for r in rows] == [n for n in TASK_ROWS if n in names]


def test_task_words():
    assert task_rows("position") == (0, 1, 2)
    assert task_rows("orientation,vx") == (0, 3, 4, 5)


def _run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize(("task", "words"), [
    ("vq", "unknown task row 'vq'"),
    (",", "empty task"),
    ("vz,wx", "wider than"),
])
def test_bad_tasks_are_one_line_and_exit_2(capsys, task, words):
    code, out, err = _run(capsys, "singularities", str(ARMS / "planar2.yaml"),
                          f"--task={task}")
    assert code == 2 and out == ""
    assert words in err and len(err.strip().splitlines()) == 1


def test_cli_task_option_and_json_field(capsys):
    import json
    code, out, _ = _run(capsys, "singularities", "planar2r", "--task", "position", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["task"] == ["vx", "vy", "vz"] and data["determinant"] is None
    code, out, _ = _run(capsys, "singularities", "puma560", "--json")
    assert json.loads(out)["task"] == list(TASK_ROWS)


@pytest.mark.parametrize("stem", ["franka_panda", "kuka_lwr4", "rethink_sawyer",
                                  "rethink_baxter_left"])
def test_seven_joint_search_is_fully_explained(stem):
    """Every singular configuration the numeric search finds satisfies a reported exact
    condition (a common factor, or a set of factors that covers every minor)."""
    result = analyse(_arm(stem))
    assert result.search.singular > 0
    assert result.search.singular == result.search.explained
    for condition in result.conditions:
        assert condition.rank_drop >= 1 and condition.sigma_min < 1e-9


def test_a_file_without_joints_is_one_line_and_exit_2(capsys, tmp_path):
    path = tmp_path / "empty.yaml"
    path.write_text("name: empty\nconvention: standard\njoints: []\n")
    code, out, err = _run(capsys, "singularities", str(path))
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "joint" in err


def test_no_wrist_centre_note_is_true_for_angular_and_full_tasks():
    """Without a wrist centre the flange is analysed, and the note says why that is the same
    answer: only for tasks whose rank does not depend on the reference point."""
    our = dhkin.load_robot("our")
    for task, why in (("orientation", "same rank at every reference point"),
                      (None, "det J is the same for every reference point")):
        result = analyse(our, point="wrist-center", task=task)
        note = next(n for n in result.notes if "has no wrist centre" in n)
        assert why in note and result.point == "flange"
    with pytest.raises(ValueError, match="depends on the reference point"):
        analyse(our, point="wrist-center", task="position")


def test_wide_tasks_report_no_generic_null_motion():
    """abb_irb140 at the wrist centre, position: joint 6 never moves the wrist centre, so
    [0, 0, 0, 0, 0, 1] was printed as the null motion of every factor; a wide task has no
    singular null motion to report (lost_motion is the singular direction)."""
    result = analyse(dhkin.load_robot(str(ARMS / "abb_irb140.yaml")), point="wrist-center",
                     task="position")
    checked = [f.verification for f in result.factors if f.verification is not None]
    assert checked and all(v.null_motion is None and len(v.lost_motion) == 3 for v in checked)
    entry = next(f for f in result.to_json()["factors"] if "verification" in f)
    assert entry["verification"]["null_motion"] is None


def test_wrist_centre_notes_name_the_point_and_fold_zero_columns():
    """At the wrist centre the sentences name the wrist centre, not the tool, and the zero
    columns of joints 4-6 give one note each instead of 19 near-identical ones."""
    result = analyse(dhkin.load_robot("puma560"), point="wrist-center", task="position")
    zero = [n for n in result.notes if "identically" in n or "is zero" in n]
    assert len(zero) == 3 and all("never moves the wrist centre" in n for n in zero)
    abb = analyse(dhkin.load_robot(str(ARMS / "abb_irb140.yaml")), point="wrist-center",
                  task="position")
    elbow = abb.factor("elbow")[0]
    assert "the tool" not in elbow.description and "the wrist centre" in elbow.description
    orientation = analyse(dhkin.load_robot("puma560"), task="orientation")
    assert not any("wrist centre" in n for n in orientation.notes)
