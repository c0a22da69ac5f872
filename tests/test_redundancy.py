"""Redundancy resolution and numeric IK (dhkin.redundancy).

What is pinned here:

* the generalised inverses: ``J J^+ = I``, the weighted pseudoinverse minimises the weighted
  norm, the damped inverse is bounded by ``1 / (2 lambda)``, the adaptive damping is zero away
  from singularities, and it is ruled by the task's m-th singular value for every shape of
  task (a 7-joint arm on the 6-row twist, a 6-joint arm on the 3-row position task, a planar
  2-joint arm on its 2-row position task and on the 6-row twist);
* null-space motion leaves the tool still. Two statements are tested, on the WAM-7:
  (1) ``J N = 0`` to 1e-12; (2) a finite step of 0.01-0.1 rad along ``N z`` followed by the Newton
  correction of :func:`null_space_step` moves the tool by under 1e-9 m (and 1e-9 per rotation
  entry) per radian of joint motion. Without the correction the displacement is second order:
  it shrinks 100-fold when the step shrinks 10-fold (tested too). The exact closed-form
  self-motion (:func:`dhkin.ik.self_motion`) is tested in test_ik.py;
* the Jacobian derivative and the manipulability and joint-limit gradients match central
  differences;
* damped least squares stays bounded through a near-singular wrist motion where the
  pseudoinverse needs hundreds of rad/s;
* the null-space objectives do their job on a tracked trajectory (lower joint-limit cost, higher
  manipulability) without spoiling the tracking;
* the iterative IK converges and reports failures.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import dhkin
from dhkin import ik
from dhkin import redundancy as rd
from dhkin.book import trajectories
from dhkin.jacobian import compiled_jacobian, jacobian_hessian
from dhkin.measures import manipulability, manipulability_gradient

WAM7 = dhkin.load_robot("wam7")
PUMA = dhkin.load_robot("puma560")


def rotation(axis, angle):
    """Rodrigues' formula."""
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def inner_configuration(robot, rng, margin=0.8):
    middle = robot.limits.mean(axis=1)
    half = 0.5 * np.ptp(robot.limits, axis=1) * margin
    return rng.uniform(middle - half, middle + half)


joint_values = st.lists(st.floats(-1.0, 1.0, allow_nan=False), min_size=7, max_size=7)


# ----- generalised inverses --------------------------------------------------------------


@settings(max_examples=30, deadline=None, derandomize=True, database=None)
@given(values=joint_values)
def test_inverses_of_the_wam7_jacobian(values):
    q = np.array(values)
    jac = WAM7.jacobian(q)
    assume(np.linalg.svd(jac, compute_uv=False)[-1] > 1e-3)   # full row rank
    np.testing.assert_allclose(jac @ rd.pinv(jac), np.eye(6), atol=1e-10)
    weights = np.array([4.0, 3.0, 2.0, 1.5, 1.0, 0.8, 0.5])
    jw = rd.weighted_pinv(jac, weights)
    np.testing.assert_allclose(jac @ jw, np.eye(6), atol=1e-10)
    twist = np.array([0.1, -0.2, 0.05, 0.3, 0.0, -0.1])
    best = jw @ twist
    # any other solution q_dot + N z costs more in the W metric
    other = best + rd.null_space_projector(jac) @ np.linspace(-1, 1, 7)
    assert best @ (weights * best) <= other @ (weights * other) + 1e-12
    np.testing.assert_allclose(rd.joint_rates(jac, twist, "weighted", weights=weights), best)
    damped = rd.damped_pinv(jac, 0.1)
    assert np.linalg.norm(damped, 2) <= 1 / (2 * 0.1) + 1e-12
    np.testing.assert_allclose(rd.damped_pinv(jac, 0.0), rd.pinv(jac), atol=1e-9)
    for method in ("pinv", "dls"):
        inverse = rd.pinv(jac) if method == "pinv" else rd.damped_pinv(jac, 0.04)
        np.testing.assert_allclose(rd.joint_rates(jac, twist, method), inverse @ twist,
                                   atol=1e-10)


def test_adaptive_damping_only_near_a_singularity():
    assert rd.adaptive_damping(0.2, epsilon=0.05, lambda_max=0.1) == 0.0
    assert rd.adaptive_damping(0.0, epsilon=0.05, lambda_max=0.1) == pytest.approx(0.1)
    values = rd.adaptive_damping(np.linspace(0, 0.05, 11), epsilon=0.05, lambda_max=0.1)
    assert np.all(np.diff(values) <= 0) and values[-1] == 0.0
    jac = WAM7.jacobian(np.array([0.1, 0.6, -0.3, 1.2, 0.4, -0.7, 0.2]))
    smallest = np.linalg.svd(jac, compute_uv=False)[-1]
    assert smallest > 0.05
    np.testing.assert_allclose(rd.joint_rates(jac, np.ones(6), "adaptive-dls", epsilon=0.05),
                               rd.joint_rates(jac, np.ones(6), "pinv"), atol=1e-12)


def m_th_singular_value(jac) -> float:
    """The task's smallest singular value, from its definition: the m-th of the m singular
    values of J (m, n), of which the last m - n are zero when n < m."""
    m, n = jac.shape
    values = np.zeros(m)
    values[:min(m, n)] = np.linalg.svd(jac, compute_uv=False)
    return float(values[-1])


PLANAR = dhkin.load_robot("planar2r")
TASKS = {   # Jacobians of each task: at a regular configuration, then near a singularity
    "wam7 on the 6-row twist": [WAM7.jacobian(np.array([0.1, 0.6, -0.3, 1.2, 0.4, -0.7, 0.2])),
                                WAM7.jacobian(np.array([0.0, 0.02, 0.0, 0.03, 0.0, 0.5, 0.0]))],
    "puma on the 3-row position task": [PUMA.jacobian(np.array([0.3, 0.4, -0.6, 0.5, 0.4, 0.7]))
                                        [:3], PUMA.jacobian(np.array([0.3, 0.4, 1.57, 0.5, 0.4,
                                                                      0.7]))[:3]],
    "planar 2R on its 2-row position task": [PLANAR.jacobian(np.array([0.3, 1.4]))[:2],
                                             PLANAR.jacobian(np.array([0.3, 0.01]))[:2]],
    "planar 2R on the 6-row twist": [PLANAR.jacobian(np.array([0.3, 1.4]))],
}


@pytest.mark.parametrize("task", TASKS)
def test_adaptive_damping_follows_the_m_th_singular_value_of_the_task(task):
    """One rule for the adaptive damping, whatever the shape of J: the damping of the m-th
    singular value. A rule that assumed a 6-row task (``n >= 6``) would always damp the
    planar arm on its planar task (and a rule with the rows of J would differ from it there):
    this test holds joint_rates to the definition for each shape."""
    for jac in TASKS[task]:
        twist = np.linspace(0.2, -0.1, jac.shape[0])
        sigma_m = m_th_singular_value(jac)
        assert rd.task_sigma_min(np.linalg.svd(jac, compute_uv=False), jac.shape[0]) == sigma_m
        expected = rd.damped_pinv(jac, float(rd.adaptive_damping(sigma_m, 0.05, 0.1))) @ twist
        np.testing.assert_allclose(rd.joint_rates(jac, twist, "adaptive-dls", epsilon=0.05,
                                                  lambda_max=0.1), expected, atol=1e-12)
    regular = TASKS[task][0]
    undamped = rd.joint_rates(regular, np.ones(regular.shape[0]), "pinv")
    adaptive = rd.joint_rates(regular, np.ones(regular.shape[0]), "adaptive-dls", epsilon=0.05)
    if task == "planar 2R on the 6-row twist":     # it can never move in all six directions
        assert not np.allclose(adaptive, undamped, atol=1e-6)
    else:                                          # far from singular: plain least squares
        np.testing.assert_allclose(adaptive, undamped, atol=1e-12)


def test_tracking_reports_the_task_sigma_min():
    """track's sigma_min and manipulability follow the same rule (zero for n < 6)."""
    q = np.linspace([0.1, 0.3, 0.2, 1.0, 0.1, 0.4, 0.2], [0.2, 0.4, 0.1, 1.1, 0.0, 0.3, 0.3], 5)
    run = rd.track(WAM7, WAM7.fk(q), q[0], dt=0.01)
    np.testing.assert_allclose(run.sigma_min, [m_th_singular_value(WAM7.jacobian(p))
                                               for p in run.q], rtol=1e-12)
    planar_path = PLANAR.fk(np.linspace([0.3, 1.4], [0.4, 1.3], 5))
    planar = rd.track(PLANAR, planar_path, np.array([0.3, 1.4]), dt=0.01)
    assert np.all(planar.sigma_min == 0.0) and np.all(planar.manipulability == 0.0)


def test_unknown_method_or_objective():
    jac = WAM7.jacobian(np.zeros(7))
    with pytest.raises(ValueError, match="unknown method"):
        rd.joint_rates(jac, np.zeros(6), "magic")
    with pytest.raises(ValueError, match="needs weights"):
        rd.joint_rates(jac, np.zeros(6), "weighted")
    with pytest.raises(ValueError, match="unknown secondary"):
        rd.resolved_rate_step(WAM7, np.zeros(7), np.zeros(6), 0.01, secondary="comfort")


# ----- the null space ----------------------------------------------------------------------


@settings(max_examples=40, deadline=None, derandomize=True, database=None)
@given(values=joint_values, z=st.lists(st.floats(-1, 1), min_size=7, max_size=7))
def test_null_space_projector(values, z):
    q = np.array(values)
    jac = WAM7.jacobian(q)
    assume(np.linalg.svd(jac, compute_uv=False)[-1] > 1e-3)
    n = rd.null_space_projector(jac)
    assert np.abs(jac @ n).max() < 1e-12
    np.testing.assert_allclose(n @ n, n, atol=1e-12)
    weights = np.array([1.0, 2.0, 3.0, 1.0, 0.5, 0.5, 0.2])
    assert np.abs(jac @ rd.null_space_projector(jac, weights)).max() < 1e-12
    rates = rd.joint_rates(jac, np.zeros(6), "pinv", secondary=np.array(z))
    assert np.abs(jac @ rates).max() < 1e-12


@pytest.mark.parametrize("step", [0.01, 0.03, 0.1])
def test_finite_null_space_step_keeps_the_tool_still(step):
    """With the Newton correction: under 1e-9 (m, and per rotation entry) per radian."""
    rng = np.random.default_rng(4)
    for _ in range(10):
        q = inner_configuration(WAM7, rng)
        moved = rd.null_space_step(WAM7, q, rng.normal(size=7), step)
        travelled = np.linalg.norm(moved - q)
        assert travelled > 0.5 * step
        position, rot = ik.pose_errors(WAM7, moved, WAM7.fk(q))
        assert position / travelled < 1e-9 and rot / travelled < 1e-9


def test_first_order_null_space_step_is_second_order_accurate():
    rng = np.random.default_rng(5)
    q = inner_configuration(WAM7, rng)
    z = rng.normal(size=7)
    moves = []
    for step in (1e-2, 1e-3):
        moved = rd.null_space_step(WAM7, q, z, step, correct=False)
        moves.append(np.linalg.norm(WAM7.fk(moved)[:3, 3] - WAM7.fk(q)[:3, 3]))
    assert moves[0] < 1e-3 * 1e-2                 # O(step^2) with a modest constant
    assert 50 < moves[0] / moves[1] < 200          # 10x smaller step: about 100x less motion


# ----- derivatives ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["wam7", "ur5", "puma560", "our"])
def test_jacobian_hessian_matches_central_differences(name):
    robot = dhkin.load_robot(name)
    for variant in (robot, dhkin.modified_from_standard(robot)):
        q = np.random.default_rng(6).uniform(-1.5, 1.5, robot.n)
        hess = jacobian_hessian(variant, q)
        h = 1e-6
        numeric = np.stack([(variant.jacobian(q + h * e) - variant.jacobian(q - h * e)) / (2 * h)
                            for e in np.eye(robot.n)])
        np.testing.assert_allclose(hess, numeric, atol=1e-8)
    batch = jacobian_hessian(robot, np.zeros((3, robot.n)))
    assert batch.shape == (3, robot.n, 6, robot.n)


def test_gradients_match_central_differences():
    rng = np.random.default_rng(8)
    h = 1e-6
    for _ in range(5):
        q = inner_configuration(WAM7, rng)
        numeric = np.array([(manipulability(WAM7, q + h * e) - manipulability(WAM7, q - h * e))
                            / (2 * h) for e in np.eye(7)])
        np.testing.assert_allclose(manipulability_gradient(WAM7, q), numeric, atol=1e-8)
        numeric = np.array([(rd.joint_limit_cost(WAM7, q + h * e)
                             - rd.joint_limit_cost(WAM7, q - h * e)) / (2 * h)
                            for e in np.eye(7)])
        np.testing.assert_allclose(rd.joint_limit_gradient(WAM7, q), numeric, atol=1e-8)
    assert rd.joint_limit_cost(WAM7, WAM7.limits.mean(axis=1)) == 0.0
    assert rd.joint_limit_cost(WAM7, WAM7.limits[:, 1]) == pytest.approx(1 / 8)


# ----- damped least squares through a singularity -----------------------------------------------


def wrist_pass():
    """Puma 560 poses whose tool axis passes 1 mrad from the wrist singularity (theta5 = 0):
    a 0.4 rad turn about the direction the wrist loses there, tilted by 1e-3 rad."""
    q_singular = np.array([0.3, 0.4, -0.6, 0.5, 0.0, 0.7])
    frames = PUMA.frames(q_singular)
    z4, z5 = frames[3, :3, 2], frames[4, :3, 2]
    lost = np.cross(z4, z5)
    start = PUMA.fk(q_singular)
    angles = np.linspace(-0.2, 0.2, 201)
    poses = np.repeat(start[None], angles.size, axis=0)
    for k, angle in enumerate(angles):
        poses[k, :3, :3] = rotation(lost, angle) @ rotation(z5, 1e-3) @ start[:3, :3]
    first = ik.solve(PUMA, poses[0]).solutions
    q0 = first[np.argmin(np.abs(first - q_singular).sum(axis=1))]
    return poses, q0


def test_damped_least_squares_stays_bounded_through_a_singularity():
    poses, q0 = wrist_pass()
    dt = 0.01
    plain = rd.track(PUMA, poses, q0, dt=dt, method="pinv")
    adaptive = rd.track(PUMA, poses, q0, dt=dt, method="adaptive-dls")
    fixed = rd.track(PUMA, poses, q0, dt=dt, method="dls", damping=0.04)
    assert plain.sigma_min.min() < 1e-3                       # the path does pass near it
    assert np.abs(plain.qdot).max() > 100.0                    # pinv: hundreds of rad/s
    for damped in (adaptive, fixed):
        assert np.all(np.isfinite(damped.q)) and np.all(np.isfinite(damped.qdot))
        assert np.abs(damped.qdot).max() < 5.0                 # bounded
        assert damped.position_error.max() < 0.01              # a bounded tracking error
        assert damped.orientation_error.max() < 0.01
    assert adaptive.orientation_error[-1] < 1e-5               # and it recovers afterwards
    # the bound |q_dot| <= |x_dot| / (2 lambda) of every damped step
    jac = PUMA.jacobian(adaptive.q[100])
    assert np.linalg.norm(rd.damped_pinv(jac, 0.04), 2) <= 1 / 0.08 + 1e-9


def test_tracking_a_feasible_path_with_the_pseudoinverse():
    q_path = np.linspace([0.1, 0.3, 0.2, 1.0, 0.1, 0.4, 0.2], [0.5, 0.7, -0.2, 1.5, -0.3, 0.1,
                                                                0.6], 101)
    result = rd.track(WAM7, WAM7.fk(q_path), q_path[0], dt=0.01)
    assert result.position_error.max() < 1e-4 and result.orientation_error.max() < 1e-4
    assert result.q.shape == result.qdot.shape == (101, 7)
    assert result.t[-1] == pytest.approx(1.0)
    assert np.all(result.sigma_min > 0) and np.all(result.manipulability > 0)


# ----- null-space objectives ------------------------------------------------------------------


Q_NEAR_LIMITS = np.array([2.2, 1.5, 2.4, 2.7, -4.0, 1.3, 2.5])


def wam7_poses(shift, count=101):
    """Poses from fk(Q_NEAR_LIMITS): a straight line by ``shift`` (m), fixed orientation."""
    start = WAM7.fk(Q_NEAR_LIMITS)
    poses = np.repeat(start[None], count, axis=0)
    poses[:, :3, 3] += np.linspace(0, 1, count)[:, None] * np.asarray(shift)
    return poses


def test_joint_limit_avoidance_is_pure_self_motion():
    """At a fixed pose the null-space gradient flow lowers H monotonically, keeps the tool
    still, and ends at a minimum of H along the exact (closed-form) self-motion."""
    result = rd.track(WAM7, wam7_poses([0, 0, 0], 301), Q_NEAR_LIMITS, dt=0.02, method="pinv",
                      secondary="joint-limits", k0=200)
    cost = rd.joint_limit_cost(WAM7, result.q)
    assert np.all(np.diff(cost) <= 1e-12) and cost[-1] < cost[0] - 5e-4
    assert result.position_error.max() < 1e-4 and result.orientation_error.max() < 1e-4
    final = result.q[-1]
    psi = float(ik.swivel_angle(WAM7, final))
    around = ik.self_motion(WAM7, final, psi + np.array([-0.05, 0.05]))
    assert np.all(rd.joint_limit_cost(WAM7, around) >= cost[-1])


def test_joint_limit_avoidance_along_a_line():
    poses = wam7_poses([-0.1, 0.1, -0.1])
    plain = rd.track(WAM7, poses, Q_NEAR_LIMITS, dt=0.02, method="pinv")
    avoid = rd.track(WAM7, poses, Q_NEAR_LIMITS, dt=0.02, method="pinv",
                     secondary="joint-limits", k0=1000)
    for result in (plain, avoid):
        assert result.position_error.max() < 1e-3 and result.orientation_error.max() < 1e-3
    assert rd.joint_limit_cost(WAM7, avoid.q[-1]) < rd.joint_limit_cost(WAM7, plain.q[-1]) - 5e-3


def test_manipulability_maximisation_in_the_null_space():
    still = rd.track(WAM7, wam7_poses([0, 0, 0]), Q_NEAR_LIMITS, dt=0.02,
                     secondary="manipulability", k0=20)
    assert np.all(np.diff(still.manipulability) >= -1e-12)
    assert still.position_error.max() < 1e-5
    poses = wam7_poses([-0.1, 0.1, -0.1])
    plain = rd.track(WAM7, poses, Q_NEAR_LIMITS, dt=0.02, method="pinv")
    better = rd.track(WAM7, poses, Q_NEAR_LIMITS, dt=0.02, secondary="manipulability", k0=50)
    assert better.position_error.max() < 1e-3 and better.orientation_error.max() < 1e-3
    assert better.manipulability[-1] > 1.2 * plain.manipulability[-1]
    assert np.all(np.diff(better.manipulability) > 0)


def test_resolved_rate_step_with_a_custom_objective():
    q = np.array([0.1, 0.4, -0.2, 1.0, 0.3, -0.5, 0.7])
    twist = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    moved, rates = rd.resolved_rate_step(WAM7, q, twist, 0.01, secondary=lambda q: -q, k0=1.0)
    assert np.abs(WAM7.jacobian(q) @ rates).max() < 1e-12 and np.abs(rates).max() > 0
    np.testing.assert_allclose(moved, q + 0.01 * rates)


# ----- iterative inverse kinematics -----------------------------------------------------------


@pytest.mark.parametrize("method", ["pinv", "adaptive-dls"])
def test_numeric_ik_converges_from_a_nearby_start(method):
    rng = np.random.default_rng(9)
    for name in ("puma560", "ur5", "wam7"):
        robot = dhkin.load_robot(name)
        for _ in range(5):
            q = inner_configuration(robot, rng)
            start = q + rng.normal(scale=0.2, size=robot.n)
            result = rd.numeric_ik(robot, robot.fk(q), start, method=method)
            assert result.converged and result.iterations < 30
            position, rot = ik.pose_errors(robot, result.q, robot.fk(q))
            assert position <= 1e-10 and rot <= 1e-10


def test_numeric_ik_kinematics_are_cached_per_table():
    """The compiled single-configuration Jacobian of numeric_ik, on a prismatic arm too
    (the Stanford arm: the compiled walk handles sliding joints), is built once per arm."""
    arm = dhkin.load_robot(str(Path(__file__).resolve().parent / "data" / "arms" /
                               "stanford.yaml"))
    q = np.array([0.3, -0.4, 0.5, 0.2, 0.6, -0.1])
    result = rd.numeric_ik(arm, arm.fk(q), q + 0.05)
    assert result.converged
    size = compiled_jacobian.cache_size()
    again = dhkin.load_robot(arm.path)                 # the same table: no new entry
    assert rd.numeric_ik(again, again.fk(q), q + 0.05).converged
    assert compiled_jacobian.cache_size() == size


def test_numeric_ik_reports_failure():
    pose = PUMA.fk(np.zeros(6))
    pose[0, 3] += 5.0                                          # out of reach
    result = rd.numeric_ik(PUMA, pose, np.zeros(6), max_iterations=20, method="adaptive-dls")
    assert not result.converged and result.iterations == 20
    assert result.position_error > 1.0 and result.seconds >= 0


# ----- the self-motion circle -----------------------------------------------------------------


def test_swivel_circle_is_the_elbow_path_of_the_self_motion():
    rng = np.random.default_rng(31)
    for _ in range(5):
        q = rng.uniform(WAM7.limits[:, 0], WAM7.limits[:, 1])
        q[3] = rng.uniform(0.6, 2.8)                          # clear of the stretched elbow
        circle = rd.swivel_circle(WAM7, q)
        swivels = np.linspace(-np.pi, np.pi, 13)
        path = ik.self_motion(WAM7, q, swivels)
        assert np.isfinite(path).all()
        for psi, p in zip(swivels, path, strict=True):
            moved = rd.swivel_circle(WAM7, p)
            for name in ("shoulder", "wrist", "axis", "centre", "reference"):
                np.testing.assert_allclose(getattr(moved, name), getattr(circle, name),
                                           atol=1e-9)
            assert abs(moved.radius - circle.radius) < 1e-9
            np.testing.assert_allclose(moved.elbow, circle.points([psi])[0], atol=1e-9)
        # the circle is perpendicular to SW and centred on it
        offsets = circle.points(swivels) - circle.centre
        assert np.abs(offsets @ circle.axis).max() < 1e-12
        np.testing.assert_allclose(np.linalg.norm(offsets, axis=1), circle.radius)
        # its own swivel angle puts the elbow where it is
        np.testing.assert_allclose(circle.points([ik.swivel_angle(WAM7, q)])[0], circle.elbow,
                                   atol=1e-9)


def test_swivel_circle_refuses_other_arms_and_a_stretched_elbow():
    with pytest.raises(ValueError, match="7-joint"):
        rd.swivel_circle(PUMA, np.zeros(6))
    stretched = np.zeros(7)
    stretched[3] = np.arctan2(0.045, 0.55) + np.arctan2(0.045, 0.3)   # elbow on SW
    with pytest.raises(ValueError, match="shoulder-wrist line"):
        rd.swivel_circle(WAM7, stretched)


def test_damping_sweep_stays_under_the_bound_and_costs_accuracy():
    wam6 = dhkin.load_robot("wam6")
    q = np.array([0.3, -0.3, 0.6, 1.2, np.deg2rad(0.5), 0.5])
    direction = trajectories.still_joint_direction(wam6, q, joint=5)
    dt, speed = 0.002, 0.1
    count = int(0.04 / speed / dt) + 1
    poses = trajectories.straight_line(wam6.fk(q), direction, 0.02, 0.02, count)
    q = rd.track(wam6, poses[count // 2::-1], q, dt=dt).q[-1]  # back to the path's start
    sweep = rd.damping_sweep(wam6, poses, q, [0.01, 0.1], dt=dt)
    assert sweep.dampings.tolist() == [0.01, 0.1]
    assert np.all(sweep.peak_speed <= speed / (2 * sweep.dampings) + 1e-9)   # the DLS bound
    assert np.all(sweep.peak_joint_speed <= sweep.peak_speed + 1e-12)
    assert sweep.peak_speed[1] < sweep.peak_speed[0] < sweep.undamped_peak_speed
    assert np.all(sweep.position_error > sweep.undamped_position_error)
    undamped = rd.track(wam6, poses, q, dt=dt, method="pinv", gain=0.0)
    assert sweep.undamped_position_error == pytest.approx(undamped.position_error.max(), abs=1e-12)
    with pytest.raises(ValueError, match="positive"):
        rd.damping_sweep(wam6, poses, q, [0.0, 0.1], dt=dt)
