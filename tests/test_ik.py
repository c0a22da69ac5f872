"""Closed-form inverse kinematics (dhkin.ik) and the `dhkin ik` command.

What is pinned here:

* every returned solution reproduces the target by forward kinematics (``Robot.fk``, not the
  solver's own check) to 1e-9 m and 1e-9 per rotation-matrix entry, on random targets of every
  covered arm, in every way it is covered (:func:`dhkin.ik.closed_forms` over the shipped and
  the published arms: WAM-6 both tables, Puma 560, UR5, OUR, UR3, UR10, the WAM-7 and the
  LWR4 with joint 1, 2 or 3 locked and by the swivel angle), and on singular and
  near-singular ones;
* the configuration the target came from is among the solutions (up to 2 pi) whenever the
  target is not flagged singular;
* singular targets (theta5 = 0, a stretched elbow, the wrist centre on axis 1, q = 0) do not
  raise, set ``singular`` and say which joint;
* joint limits: ``within_limits`` keeps exactly the solutions inside the limits, ``violations``
  marks the others; angles are wrapped by 2 pi into the limits where they fit;
* structure checks: arms that are not covered raise one clear ValueError;
* the CLI's JSON contract and its one-line errors.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import dhkin
from dhkin import ik
from dhkin.cli import main

TOL = 1e-9
TWO_PI = 2 * np.pi
PUBLISHED = sorted((Path(__file__).resolve().parent / "data" / "arms").glob("*.yaml"))

_ROBOTS: dict[str, dhkin.Robot] = {}


def robot(name: str) -> dhkin.Robot:
    """A shipped robot by name, or a published arm by the path of its file."""
    if name not in _ROBOTS:
        _ROBOTS[name] = dhkin.load_robot(name)
    return _ROBOTS[name]


# (robot, lock joint, swivel?) for every way the closed form covers a shipped or published arm
FORMS = [(name, form) for name in dhkin.shipped_robots() + [str(p) for p in PUBLISHED]
         for form in ik.closed_forms(robot(name))]
CASES = [(name, form.lock_joint, form.swivel) for name, form in FORMS]
CASE_IDS = ["-".join(filter(None, [Path(name).stem, form.label.replace(" ", "")]))
            for name, form in FORMS]
METHOD = {"wam6": "spherical-wrist", "wam6_listing": "spherical-wrist",
          "puma560": "spherical-wrist", "ur5": "three-parallel", "our": "three-parallel",
          "wam7": "spherical-wrist"}

def wrapped_distance(solutions: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Largest joint difference (rad, modulo 2 pi) of each solution from q."""
    d = np.asarray(solutions) - q
    return np.abs(d - TWO_PI * np.round(d / TWO_PI)).max(axis=-1)


def fk_errors(arm, solutions, pose) -> tuple[float, float]:
    if len(solutions) == 0:
        return 0.0, 0.0
    diff = arm.fk(solutions) - pose
    return float(np.abs(diff[..., :3, 3]).max()), float(np.abs(diff[..., :3, :3]).max())


def solve_case(name, lock_joint, by_swivel, q, **options):
    arm = robot(name)
    kwargs = dict(options)
    if lock_joint is not None:
        kwargs["lock"] = {lock_joint: float(q[lock_joint - 1])}
    if by_swivel:
        kwargs["swivel"] = float(ik.swivel_angle(arm, q))
    return ik.solve(arm, arm.fk(q), **kwargs)


#: Closer than this to a singularity of the arm (smallest singular value of the free
#: joints' J, units of J) the joint values of a target are determined only to about the
#: square root of the rounding, which can pass 1e-6 rad, and not every such singularity is a
#: degenerate step of the solver (flagged): the published LWR4 with joint 2 locked is
#: singular at q1 = q3 = q5 = q7 = 0 for any elbow angle, and with the elbow 1e-5 rad from
#: straight its solution is 4e-3 rad from the generator (the pose is still reproduced to
#: 1e-15). There the generator is not looked for.
NEAR_SINGULAR = 1e-4


def near_singular(arm, q, lock_joint) -> float:
    """The smallest singular value of the Jacobian columns of the free joints at ``q``."""
    jac = arm.jacobian(q)
    if lock_joint is not None:
        jac = np.delete(jac, lock_joint - 1, axis=1)
    return float(np.linalg.svd(jac, compute_uv=False)[-1])


def sample(arm, rng, count):
    return rng.uniform(arm.limits[:, 0], arm.limits[:, 1], size=(count, arm.n))


# ----- random targets ----------------------------------------------------------------------


@pytest.mark.parametrize(("name", "lock_joint", "by_swivel"), CASES, ids=CASE_IDS)
def test_batch_round_trip_and_generator_on_random_targets(name, lock_joint, by_swivel):
    """2000 random targets per arm: every solution reproduces its target; the generating
    configuration is always among the solutions of a non-singular target."""
    arm = robot(name)
    rng = np.random.default_rng(12)
    q = sample(arm, rng, 2000)
    poses = arm.fk(q)
    kwargs = {}
    if lock_joint is not None:
        q[:, lock_joint - 1] = ik.LOCK_PROBE
        poses = arm.fk(q)
        kwargs["lock"] = {lock_joint: ik.LOCK_PROBE}
    if by_swivel:
        kwargs["swivel"] = ik.swivel_angle(arm, q)
    batch = ik.solve_batch(arm, poses, **kwargs)
    assert batch.count.max() <= 8
    used = np.arange(8)[None, :] < batch.count[:, None]
    flat = batch.solutions[used]
    owners = np.repeat(np.arange(len(q)), batch.count)
    diff = arm.fk(flat) - poses[owners]
    assert np.abs(diff[:, :3, 3]).max() <= TOL
    assert np.abs(diff[:, :3, :3]).max() <= TOL
    assert np.all(np.isnan(batch.solutions[~used]))
    distance = np.where(used, wrapped_distance(batch.solutions, q[:, None, :]), np.inf)
    found = distance.min(axis=1) < 1e-6
    assert np.all(found | batch.singular), np.flatnonzero(~found & ~batch.singular)[:5]
    assert batch.singular.mean() < 0.01
    if lock_joint is not None:
        assert np.all(flat[:, lock_joint - 1] == ik.LOCK_PROBE)
    # a regular spherical-wrist arm has 8 solutions for most targets
    if name in ("wam6", "puma560"):
        assert np.mean(batch.count == 8) > 0.9


@pytest.mark.parametrize(("name", "lock_joint", "by_swivel"), CASES, ids=CASE_IDS)
@settings(max_examples=40, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_every_solution_reproduces_the_target(name, lock_joint, by_swivel, data):
    arm = robot(name)
    q = np.array([data.draw(st.floats(lo, hi, allow_nan=False), label=f"q{k + 1}")
                  for k, (lo, hi) in enumerate(arm.limits)])
    if lock_joint is not None:     # held where the form was found (test_wam7_lock_values)
        q[lock_joint - 1] = ik.LOCK_PROBE
    result = solve_case(name, lock_joint, by_swivel, q)
    pose = arm.fk(q)
    position, rotation = fk_errors(arm, result.solutions, pose)
    assert position <= TOL and rotation <= TOL
    assert result.solutions.shape == (len(result), arm.n) and len(result) <= 8
    assert result.violations.shape == result.solutions.shape
    assert np.all(result.errors <= TOL)
    if result.singular:
        assert any("singular" in note for note in result.notes)
    elif near_singular(arm, q, lock_joint) >= NEAR_SINGULAR:
        assert wrapped_distance(result.solutions, q).min() < 1e-6


def test_single_and_batch_agree():
    arm = robot("ur5")
    q = sample(arm, np.random.default_rng(3), 20)
    batch = ik.solve_batch(arm, arm.fk(q))
    for i in range(len(q)):
        single = ik.solve(arm, arm.fk(q[i]))
        np.testing.assert_array_equal(single.solutions, batch.result(i).solutions)
        assert single.singular == bool(batch.singular[i])


def test_methods_and_solution_counts():
    q = np.array([0.1, 0.2, -0.3, 0.4, 0.5, 0.6])
    for name in ("wam6", "wam6_listing", "puma560", "ur5", "our"):
        result = ik.solve(robot(name), robot(name).fk(q))
        assert result.method == METHOD[name]
        assert len(result) == 8 and not result.singular
        assert len(set(result.branches.tolist())) == 8
    wam7 = robot("wam7")
    q7 = np.array([0.1, 0.2, 0.3, 0.9, 0.5, 0.6, 0.7])
    assert ik.solve(wam7, wam7.fk(q7), lock={3: 0.3}).method == "spherical-wrist"
    by_swivel = ik.solve(wam7, wam7.fk(q7), swivel=float(ik.swivel_angle(wam7, q7)))
    assert by_swivel.method == "swivel" and len(by_swivel) == 8


def test_modified_dh_base_and_tool_give_the_same_solutions():
    """The solver reads the chain generically: the same arm in Craig's convention, and with a
    base and a tool transform, is solved as well."""
    puma = robot("puma560")
    modified = dhkin.modified_from_standard(puma)
    q = np.array([0.3, -0.2, 0.5, 1.0, -0.7, 2.0])
    standard = ik.solve(puma, puma.fk(q))
    craig = ik.solve(modified, modified.fk(q))
    assert np.abs(modified.fk(q) - puma.fk(q)).max() < 1e-12
    np.testing.assert_allclose(np.sort(craig.solutions, axis=0),
                               np.sort(standard.solutions, axis=0), atol=1e-9)
    data = {"name": "UR5 on a stand", "convention": "standard",
            "base": {"xyz": [0.1, -0.2, 0.5], "rpy": [0.1, 0.2, 0.3]},
            "tool": {"xyz": [0.01, 0.02, 0.15], "rpy": [0.4, -0.1, 0.2]},
            "joints": [{"type": "revolute", "a": str(j.a), "alpha": str(j.alpha), "d": str(j.d),
                        "offset": 0.1 * k, "limits": ["-2*pi", "2*pi"]}
                       for k, j in enumerate(robot("ur5").joints)]}
    mounted = dhkin.robot_from_dict(data)
    result = ik.solve(mounted, mounted.fk(q))
    assert fk_errors(mounted, result.solutions, mounted.fk(q)) <= (TOL, TOL)
    assert wrapped_distance(result.solutions, q).min() < 1e-9


@pytest.mark.parametrize("joint", [1, 3])
@pytest.mark.parametrize("value", [0.0, 0.4, np.pi / 2, -2.5])
def test_wam7_lock_values(joint, value):
    """Locking joint 1 or 3 leaves a covered arm at any value, the special ones included
    (joint 2 held at 0 would line axes 1 and 3 up: ik.closed_forms probes at LOCK_PROBE)."""
    arm = robot("wam7")
    rng = np.random.default_rng(joint)
    for q in sample(arm, rng, 20):
        q[joint - 1] = value
        result = solve_case("wam7", joint, False, q)
        assert fk_errors(arm, result.solutions, arm.fk(q)) <= (TOL, TOL)
        assert result.singular or wrapped_distance(result.solutions, q).min() < 1e-6
    with pytest.raises(ValueError, match="coincide"):
        ik.solve(arm, arm.fk(np.zeros(7)), lock={2: 0.0})


def test_wam7_can_lock_another_joint():
    """Locking joint 1 leaves axes 2-4 for the position and 5-7 as the wrist."""
    wam7 = robot("wam7")
    q = np.array([0.4, 0.3, -0.5, 1.1, 0.2, -0.4, 0.9])
    result = ik.solve(wam7, wam7.fk(q), lock={1: 0.4})
    assert result.method == "spherical-wrist"
    assert np.all(result.solutions[:, 0] == 0.4)
    assert wrapped_distance(result.solutions, q).min() < 1e-9
    with pytest.raises(ValueError, match="no closed-form IK"):
        ik.solve(wam7, wam7.fk(q), lock={5: 0.2})


def test_the_covered_arms_are_found_by_the_structure_detection():
    """One list of covered arms (ik.closed_forms), shared with benchmarks/ik_speed.py; it holds
    every case pinned before it was computed, and arms that are not covered have no form."""
    assert {("wam6", None, False), ("wam6_listing", None, False), ("puma560", None, False),
            ("ur5", None, False), ("our", None, False), ("wam7", 3, False),
            ("wam7", None, True)} <= set(CASES)
    methods = {(Path(name).stem, form.label): form.method for name, form in FORMS}
    assert methods[("wam7", "swivel")] == methods[("kuka_lwr4", "swivel")] == "swivel"
    assert methods[("ur3", "")] == methods[("ur10", "")] == "three-parallel"
    for name in ("planar2r", "planar3r", str(PUBLISHED[0].parent / "stanford.yaml"),
                 str(PUBLISHED[0].parent / "franka_panda.yaml")):
        assert ik.closed_forms(robot(name)) == ()
    for name, form in FORMS:
        solver = ik.closed_form_ik(robot(name), form.lock, form.swivel)
        assert solver.method == form.method


def test_unreachable_target_gives_no_solution():
    arm = robot("ur5")
    pose = arm.fk(np.full(6, 0.2))
    pose[0, 3] += 3.0
    result = ik.solve(arm, pose)
    assert len(result) == 0 and result.solutions.shape == (0, 6) and not result.singular


# ----- singular and near-singular targets ------------------------------------------------------


SINGULAR = [
    ("puma560", [0.3, 0.4, -0.5, 0.6, 0.0, 0.7], "theta4"),      # wrist: axes 4 and 6 aligned
    ("wam6", [0.3, 0.4, 0.2, 0.6, 0.0, 0.7], "theta4"),
    ("wam6_listing", [0.3, 0.4, 0.2, 0.6, 0.0, 0.7], "theta4"),
    ("ur5", [0.3, 0.4, -0.5, 0.6, 0.0, 0.7], "theta6"),          # axis 6 parallel to 2-4
    ("our", [0.3, 0.4, -0.5, 0.6, 0.0, 0.7], "theta6"),
    ("ur5", [0.3, 0.4, 0.0, 0.6, 0.5, 0.7], "theta3"),           # elbow stretched
    ("ur5", [0.3, 0.4, np.pi, 0.6, 0.5, 0.7], "theta3"),         # elbow folded
    ("our", [0.0] * 6, "theta"),
    ("puma560", [0.0] * 6, "theta4"),
    ("wam6", [0.0] * 6, "theta4"),
]


@pytest.mark.parametrize(("name", "q", "joint"), SINGULAR)
def test_singular_targets_are_flagged_and_solved(name, q, joint):
    arm = robot(name)
    q = np.array(q, dtype=float)
    result = ik.solve(arm, arm.fk(q))
    assert result.singular
    assert len(result) >= 1
    assert fk_errors(arm, result.solutions, arm.fk(q)) <= (TOL, TOL)
    assert any(joint in note for note in result.notes if note.startswith("singular"))


def test_lwr4_elbow_nearly_straight_still_reproduces_the_pose():
    """A singular target that no step of the solver sees as degenerate, next to the
    stretched elbow: the solutions still reproduce the pose (the generator is only near,
    see NEAR_SINGULAR)."""
    arm = robot(str(PUBLISHED[0].parent / "kuka_lwr4.yaml"))
    q = np.array([0.0, ik.LOCK_PROBE, 0.0, 1e-5, 0.0, 1.0, 0.0])
    result = ik.solve(arm, arm.fk(q), lock={2: ik.LOCK_PROBE})
    assert near_singular(arm, q, 2) < NEAR_SINGULAR
    assert fk_errors(arm, result.solutions, arm.fk(q)) <= (TOL, TOL)
    assert wrapped_distance(result.solutions, q).min() < 1e-2


def test_double_root_on_a_short_lever_is_flagged():
    """The LWR4 with joint 2 locked, elbow nearly straight (q4 = 1/32 rad) and q3 = 0: joint
    3 has a double root on a 5 mm lever. It is flagged (and merged, so the generator is found
    exactly) instead of two roots 1e-6 rad apart made by rounding."""
    arm = robot(str(PUBLISHED[0].parent / "kuka_lwr4.yaml"))
    q = np.array([0.0, ik.LOCK_PROBE, 0.0, 1 / 32, 0.0, 1.0, 0.0])
    result = ik.solve(arm, arm.fk(q), lock={2: ik.LOCK_PROBE})
    assert result.singular and any("theta3" in note for note in result.notes)
    assert wrapped_distance(result.solutions, q).min() < 1e-12


def test_wrist_centre_on_axis_1_is_a_shoulder_family():
    """WAM-6: with the wrist centre on axis 1, theta1 is free (one representative)."""
    arm = robot("wam6")
    # theta2 that puts the wrist centre on axis 1, for theta3 = 0.5 (a root of its distance)
    grid = np.linspace(-3, 3, 6001)
    q = np.zeros((grid.size, 6))
    q[:, 0], q[:, 1], q[:, 2] = 0.3, grid, 0.5
    frames = arm.frames(q)
    along = np.einsum("ni,ni->n", frames[:, 4, :3, 3], frames[:, 1, :3, 0])  # x of frame 1
    k = int(np.flatnonzero(np.diff(np.sign(along)))[0])
    lo, hi = grid[k], grid[k + 1]
    for _ in range(60):  # bisection to rounding
        mid = 0.5 * (lo + hi)
        qm = np.array([0.3, mid, 0.5, 0, 0, 0])
        f = arm.frames(qm)
        value = f[4, :3, 3] @ f[1, :3, 0]
        if np.sign(value) == np.sign(along[k]):
            lo = mid
        else:
            hi = mid
    target_q = np.array([0.3, 0.5 * (lo + hi), 0.5, 0.6, 0.5, 0.7])
    result = ik.solve(arm, arm.fk(target_q))
    assert result.singular
    assert any("theta1 not determined" in note for note in result.notes)
    assert fk_errors(arm, result.solutions, arm.fk(target_q)) <= (TOL, TOL)


@pytest.mark.parametrize("name", ["puma560", "wam6", "ur5", "our"])
@pytest.mark.parametrize("theta5", [1e-15, 1e-12, 1e-9, 1e-7, 1e-6, 1e-4, -1e-9])
def test_near_singular_wrist_targets(name, theta5):
    arm = robot(name)
    q = np.array([0.3, 0.4, -0.5, 0.6, theta5, 0.7])
    result = ik.solve(arm, arm.fk(q))
    assert len(result) >= 1
    assert fk_errors(arm, result.solutions, arm.fk(q)) <= (TOL, TOL)
    if abs(theta5) >= 1e-6:
        assert wrapped_distance(result.solutions, q).min() < 1e-7
    if abs(theta5) <= 1e-9:
        assert result.singular


@pytest.mark.parametrize(("q", "joint"), [
    ([0.3, 0.0, 0.5, 1.0, 0.2, 0.5, 0.1], "theta1"),   # axes 1 and 3 aligned
    ([0.3, 0.4, 0.5, 1.0, 0.2, 0.0, 0.1], "theta5"),   # axes 5 and 7 aligned
])
def test_wam7_swivel_families(q, joint):
    arm = robot("wam7")
    q = np.array(q)
    result = ik.solve(arm, arm.fk(q), swivel=float(ik.swivel_angle(arm, q)))
    assert result.singular and any(joint in note for note in result.notes)
    assert fk_errors(arm, result.solutions, arm.fk(q)) <= (TOL, TOL)
    # the arm itself is not singular there: redundancy keeps J at full rank
    assert np.linalg.svd(arm.jacobian(q), compute_uv=False)[-1] > 1e-3


def test_wam7_upright_is_solved_with_a_note():
    arm = robot("wam7")
    result = ik.solve(arm, arm.fk(np.zeros(7)), swivel=0.0)
    assert result.singular
    assert any("x axis of frame 0" in note for note in result.notes)
    assert wrapped_distance(result.solutions, np.zeros(7)).min() < 1e-12


# ----- swivel angle and self-motion ---------------------------------------------------------


def test_swivel_angle_parametrises_the_self_motion():
    arm = robot("wam7")
    q = np.array([0.2, 0.5, -0.3, 1.2, 0.4, -0.6, 0.8])
    psi0 = float(ik.swivel_angle(arm, q))
    swivels = psi0 + np.linspace(-0.6, 0.6, 25)
    path = ik.self_motion(arm, q, swivels)
    assert np.all(np.isfinite(path))
    np.testing.assert_allclose(ik.swivel_angle(arm, path), swivels, atol=1e-9)
    assert np.abs(arm.fk(path) - arm.fk(q)).max() < 1e-12    # the flange stays put
    elbow = arm.frames(path)[:, 3, :3, 3]
    assert np.ptp(elbow, axis=0).max() > 0.05                # while the elbow moves
    assert np.abs(np.diff(path, axis=0)).max() < 0.2         # along one continuous branch
    middle = int(np.argmin(np.abs(swivels - psi0)))
    assert wrapped_distance(path[middle], q) < 1e-9


# ----- joint limits --------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["puma560", "wam6", "ur5"])
def test_within_limits_keeps_exactly_the_solutions_inside(name):
    arm = robot(name)
    lower, upper = arm.limits[:, 0], arm.limits[:, 1]
    rng = np.random.default_rng(7)
    for q in sample(arm, rng, 30):
        everything = ik.solve(arm, arm.fk(q))
        inside = ik.solve(arm, arm.fk(q), within_limits=True)
        expected_inside = ~everything.violations.any(axis=1)
        np.testing.assert_array_equal(inside.solutions, everything.solutions[expected_inside])
        assert np.all((inside.solutions >= lower) & (inside.solutions <= upper))
        assert not inside.violations.any()
        outside = (everything.solutions < lower) | (everything.solutions > upper)
        np.testing.assert_array_equal(everything.violations, outside)
        # the generating configuration (inside the limits) survives
        assert wrapped_distance(inside.solutions, q).min() < 1e-6 or inside.singular
        for i in range(len(everything)):
            assert everything.violated_joints(i) == [int(j) + 1 for j in
                                                     np.flatnonzero(outside[i])]


def test_angles_are_wrapped_into_the_limits_when_they_fit():
    """UR5 joints turn +-360 deg: every angle fits, none is reported as violating."""
    arm = robot("ur5")
    for q in sample(arm, np.random.default_rng(2), 20):
        result = ik.solve(arm, arm.fk(q))
        assert not result.violations.any()
        assert np.all(np.abs(result.solutions) <= np.pi)
    wam7 = robot("wam7")
    q = np.array([0.1, 0.2, 0.3, 2.5, -4.5, 0.1, 0.2])      # joint 5 near its lower limit
    result = ik.solve(wam7, wam7.fk(q), swivel=float(ik.swivel_angle(wam7, q)))
    assert np.abs(result.solutions - q).max(axis=1).min() < 1e-9   # found as is, not -4.5+2pi


def test_locked_value_outside_the_limits_is_reported():
    arm = robot("wam7")
    q = np.array([0.1, 0.2, 2.9, 1.0, 0.3, 0.4, 0.5])           # joint 3 limit is 2.8
    result = ik.solve(arm, arm.fk(q), lock={3: 2.9})
    assert len(result) and np.all(result.violations[:, 2])
    assert len(ik.solve(arm, arm.fk(q), lock={3: 2.9}, within_limits=True)) == 0


# ----- structure and input checks ------------------------------------------------------------


def test_redundant_arm_needs_lock_or_swivel():
    arm = robot("wam7")
    with pytest.raises(ValueError, match="redundant"):
        ik.solve(arm, arm.fk(np.zeros(7)))
    with pytest.raises(ValueError, match="either lock or swivel"):
        ik.solve(arm, arm.fk(np.zeros(7)), lock={3: 0.0}, swivel=0.1)


@pytest.mark.parametrize(("name", "kwargs", "match"), [
    ("ur5", {"swivel": 0.3}, "7-joint arm"),
    ("ur5", {"lock": {3: 0.0}}, "6 free joints"),
    ("wam7", {"lock": {0: 0.0}}, "1..7"),
    ("wam7", {"lock": {8: 0.0}}, "1..7"),
    ("wam7", {"lock": {3: float("nan")}}, "finite"),
    ("wam7", {"lock": [3, 0.0]}, "dict"),
    ("wam7", {"lock": {3.5: 0.0}}, "integers"),
    ("wam7", {"lock": {3: "x"}}, "radians"),
])
def test_bad_requests_raise_clear_errors(name, kwargs, match):
    arm = robot(name)
    with pytest.raises(ValueError, match=match):
        ik.solve(arm, arm.fk(np.zeros(arm.n)), **kwargs)


def test_arms_that_are_not_covered_raise(minimal):
    two_link = dhkin.robot_from_dict(minimal)
    with pytest.raises(ValueError, match="6 free joints"):
        ik.solve(two_link, np.eye(4))
    skew = {"name": "generic 6R", "convention": "standard",
            "joints": [{"type": "revolute", "a": 0.1 * (k + 1), "alpha": 0.3 + 0.2 * k,
                        "d": 0.05 * k, "offset": 0, "limits": [-3, 3]} for k in range(6)]}
    with pytest.raises(ValueError, match="no closed-form IK.*spherical wrist.*parallel"):
        ik.solve(dhkin.robot_from_dict(skew), np.eye(4))
    slider = dict(skew)
    slider["joints"] = list(skew["joints"])
    slider["joints"][0] = {"type": "prismatic", "a": 0, "alpha": 0, "theta": 0, "offset": 0,
                           "limits": [0, 1]}
    with pytest.raises(ValueError, match="revolute arms only"):
        ik.solve(dhkin.robot_from_dict(slider), np.eye(4))


@pytest.mark.parametrize(("pose", "match"), [
    (np.diag([1.0, 1.0, 2.0, 1.0]), "not orthonormal"),
    (np.diag([1.0, 1.0, -1.0, 1.0]), "reflection"),
    (np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]]), "last row"),
    (np.full((4, 4), np.nan), "non-finite"),
    (np.eye(3), "shape"),
    ("not a pose", "4x4"),
])
def test_non_rigid_poses_are_refused(pose, match):
    with pytest.raises(ValueError, match=match):
        ik.solve(robot("ur5"), pose)


def test_nearly_rigid_pose_is_orthonormalised():
    arm = robot("puma560")
    q = np.array([0.1, 0.2, -0.3, 0.4, 0.5, 0.6])
    pose = arm.fk(q)
    noisy = pose.copy()
    noisy[:3, :3] += 1e-8 * np.random.default_rng(0).normal(size=(3, 3))
    result = ik.solve(arm, noisy)
    assert len(result) == 8
    assert fk_errors(arm, result.solutions, pose) <= (1e-7, 1e-7)
    assert wrapped_distance(result.solutions, q).min() < 1e-6


# ----- the command line ------------------------------------------------------------------------


def run(capsys, *argv):
    try:
        code = main([str(a) for a in argv])
    except SystemExit as stop:  # argparse's own usage errors
        code = stop.code
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize(("name", "angles", "extra"), [
    ("puma560", [10, 20, -30, 40, 50, 60], []),
    ("ur5", [10, -80, 45, -30, 60, 15], []),
    ("our", [5, 25, -60, 10, -40, 70], []),
    ("wam6", [10, 20, 30, 40, 50, 60], []),
    ("wam7", [10, 20, 30, 40, 50, 60, 70], []),
    ("wam7", [10, 20, 30, 40, 50, 60, 70], ["--lock", "3=30"]),
    ("wam7", [10, 20, 30, 40, 50, 60, 70], ["--swivel", "12.5"]),
])
def test_cli_json_contract(capsys, name, angles, extra):
    code, out, err = run(capsys, "ik", name, "--target-of", *angles, *extra, "--json")
    assert code == 0 and err == ""
    data = json.loads(out)
    assert isinstance(data["solutions"], list) and isinstance(data["singular"], bool)
    arm = robot(name)
    solutions = np.radians(np.array(data["solutions"]))
    assert solutions.shape[1:] == (arm.n,) and 1 <= len(solutions) <= 8
    target = arm.fk(np.radians(angles))
    assert fk_errors(arm, solutions, target) <= (TOL, TOL)
    if "--swivel" not in extra:  # the target's own configuration is among the solutions
        assert wrapped_distance(solutions, np.radians(angles)).min() < 1e-9
    if "--lock" in extra:
        assert np.allclose(np.array(data["solutions"])[:, 2], 30.0)


def test_cli_pose_file_and_within_limits(capsys, tmp_path):
    code, out, _ = run(capsys, "fk", "puma560", "--at", 10, 20, -30, 40, 50, 60, "--json")
    fk_file = tmp_path / "fk.json"
    fk_file.write_text(out)
    matrix_file = tmp_path / "pose.json"
    matrix_file.write_text(json.dumps(json.loads(out)["transform"]))
    for path in (fk_file, matrix_file):
        code, out, err = run(capsys, "ik", "puma560", "--pose", path, "--json")
        assert code == 0 and err == "" and len(json.loads(out)["solutions"]) == 8
    code, out, _ = run(capsys, "ik", "puma560", "--pose", matrix_file, "--json",
                       "--within-limits")
    inside = json.loads(out)
    arm = robot("puma560")
    degrees = np.degrees(arm.limits)
    solutions = np.array(inside["solutions"])
    assert len(solutions) < 8
    assert np.all((solutions >= degrees[:, 0] - 1e-9) & (solutions <= degrees[:, 1] + 1e-9))
    assert inside["violations"] == [[] for _ in solutions]


def test_cli_singular_target(capsys):
    code, out, _ = run(capsys, "ik", "puma560", "--target-of", 0, 30, -60, 20, 0, 10, "--json")
    data = json.loads(out)
    assert code == 0 and data["singular"] is True and data["notes"]


def test_cli_text_output(capsys):
    code, out, err = run(capsys, "ik", "puma560", "--target-of", 10, 20, -30, 40, 50, 60)
    assert code == 0 and err == ""
    assert "8 solutions" in out and "theta6 [deg]" in out
    assert "10.0000" in out and "outside the joint limit" in out
    code, out, _ = run(capsys, "ik", "wam7", "--target-of", 10, 20, 30, 40, 50, 60, 70)
    assert "swivel angle" in out and "(that of --target-of)" in out


@pytest.mark.parametrize(("argv", "match"), [
    (["ik", "ur5", "--target-of", "1", "2", "3"], "--target-of got 3 values"),
    (["ik", "wam7", "--target-of", *["1"] * 7, "--lock", "3:10"], "bad --lock"),
    (["ik", "wam7", "--target-of", *["1"] * 7, "--lock", "x=10"], "bad --lock"),
    (["ik", "wam7", "--target-of", *["1"] * 7, "--lock", "9=10"], "joints 1..7"),
    (["ik", "wam7", "--target-of", *["1"] * 7, "--lock", "3=1", "--lock", "3=2"], "twice"),
    (["ik", "ur5", "--pose", "/nonexistent/pose.json"], "no such file"),
    (["ik", "ur5", "--target-of", *["1"] * 6, "--swivel", "10"], "7-joint"),
    (["ik", "ur5"], "required"),
    (["ik", "ur5", "--target-of", "a"], "invalid float"),
])
def test_cli_errors_are_one_line(capsys, argv, match):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert match in err and err.count("\n") == 1 and "Traceback" not in err


@pytest.mark.parametrize(("content", "match"), [
    ("[[1,0,0,0],[0,1,0,0],[0,0,2,0],[0,0,0,1]]", "not a rigid transform"),
    ("[[1,0,0],[0,1,0],[0,0,1]]", "4x4 matrix"),
    ("{", "not valid JSON"),
    ('{"transform": "eye"}', "4x4 matrix"),
    ("[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,NaN]]", "non-finite"),
    (b"\xff\xfe", "not UTF-8"),
])
def test_cli_bad_pose_files(capsys, tmp_path, content, match):
    path = tmp_path / "pose.json"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    code, out, err = run(capsys, "ik", "ur5", "--pose", path)
    assert code == 2 and out == "" and match in err and err.count("\n") == 1


def test_cli_redundant_pose_needs_swivel_or_lock(capsys, tmp_path):
    path = tmp_path / "pose.json"
    path.write_text(json.dumps(np.eye(4).tolist()))
    code, _, err = run(capsys, "ik", "wam7", "--pose", path)
    assert code == 2 and "--swivel" in err and "--lock" in err
