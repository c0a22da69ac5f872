"""The pieces of dhkin.ik, each against an independent reference.

* ``trig.wrap_angle`` is the compiled twin of ``spatial.wrap_to_pi``: equal to the last bit;
* ``trig.roots`` solves ``a cos x + b sin x = c`` and reports the kind of root;
  ``trig.three_axes`` inverts ``Rz(x) a Rz(y) b Rz(z)``;
* the tuple algebra of ``vectors`` agrees with numpy;
* ``structure``: the named constants of each covered arm (frozen dataclasses) and the
  reasons given for arms that are not covered;
* ``swivel.swivel_reference`` is the one home of the swivel reference direction: the
  kernel's P-local use, ``swivel_angle`` and ``redundancy.swivel_circle`` agree with it;
* ``selfmotion.swivel_points`` is the one home of the swivel geometry (S, E, W from the
  solver's constants): it agrees with S, E, W found independently as the points nearest the
  joint axes, on the WAM-7 and the published LWR4 (and the other published 7-joint arms,
  which have no spherical shoulder and wrist, are refused by both);
* ``finish``: the FK check (``finish.fk_error``) is the compiled twin of
  ``spatial.pose_deviation`` of ``kinematics.compiled_fk``, and ``shift_into_limits``
  moves by whole turns only.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

import dhkin
from dhkin import ik
from dhkin.ik import finish, structure, trig, vectors
from dhkin.ik.swivel import swivel_reference
from dhkin.kinematics import compiled_fk, joint_axes
from dhkin.redundancy import swivel_circle
from dhkin.spatial import nearest_point_to_lines, pose_deviation, wrap_to_pi

ARMS = Path(__file__).resolve().parent / "data" / "arms"

_ROBOTS: dict[str, dhkin.Robot] = {}


def robot(name: str) -> dhkin.Robot:
    if name not in _ROBOTS:
        _ROBOTS[name] = dhkin.load_robot(name)
    return _ROBOTS[name]


def rz(x):
    c, s = math.cos(x), math.sin(x)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# ----- trig --------------------------------------------------------------------------------


def test_wrap_angle_is_the_compiled_twin_of_wrap_to_pi():
    rng = np.random.default_rng(0)
    k = np.arange(-6, 7)
    x = np.concatenate([rng.uniform(-50, 50, 2000), k * np.pi, k * np.pi + 1e-15,
                        k * np.pi - 1e-15, np.nextafter(k * np.pi, np.inf), [0.0, -0.0]])
    compiled = np.array([trig.wrap_angle(float(v)) for v in x])
    assert np.array_equal(compiled, wrap_to_pi(x))
    assert np.all(np.abs(compiled) <= np.pi + 1e-14)   # [-pi, pi), up to rounding at odd k pi


@pytest.mark.parametrize("x_true", [-2.5, -0.3, 0.0, 1.0, 3.0])
def test_roots_solve_the_trig_equation(x_true):
    a, b = 0.7, -1.9
    c = a * math.cos(x_true) + b * math.sin(x_true)
    x1, x2, kind = trig.roots(a, b, c, math.nan, False, 1.0)
    assert kind == trig.TWO_ROOTS
    for x in (x1, x2):
        assert abs(a * math.cos(x) + b * math.sin(x) - c) < 1e-12
    assert min(abs(trig.wrap_angle(x - x_true)) for x in (x1, x2)) < 1e-12


def test_root_kinds():
    assert trig.roots(1.0, 0.0, 1.0, math.nan, True, 1.0)[2] == trig.DOUBLE_ROOT
    assert trig.roots(1.0, 0.0, 2.0, math.nan, True, 1.0)[2] == trig.NO_ROOT
    assert trig.roots(0.0, 0.0, 0.0, math.nan, True, 1.0)[2] == trig.FREE_ANGLE
    assert trig.roots(0.0, 0.0, 1.0, math.nan, True, 1.0)[2] == trig.NO_ROOT
    assert trig.roots(1e-9, 0.0, 0.0, math.nan, True, 1.0)[2] == trig.NEAR_FREE


def test_a_double_root_within_the_rounding_of_a_short_lever():
    """g^2 by difference cannot tell two roots apart below the rounding of c: with a lever
    |(a, b)| of 5 mm on an arm of about 1 m, g/r = 1e-6 is still a double root, while on a
    lever of 1 m it is two roots (the relative test alone would call both two roots)."""
    for lever, kind in ((4.745e-3, trig.DOUBLE_ROOT), (1.0, trig.TWO_ROOTS)):
        c = lever * math.cos(1e-6)                        # roots 1e-6 rad either side of 0
        x1, x2, found = trig.roots(lever, 0.0, c, math.nan, True, 1.18)
        assert found == kind
        if kind == trig.DOUBLE_ROOT:
            assert x1 == x2 == 0.0                        # merged


def test_three_axes_inverts_the_product():
    rng = np.random.default_rng(1)
    for _ in range(20):
        a = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        b = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        a *= np.linalg.det(a)
        b *= np.linalg.det(b)
        x, y, z = rng.uniform(-3, 3, 3)
        n = rz(x) @ a @ rz(y) @ b @ rz(z)
        first, second, kind = trig.three_axes(tuple(map(tuple, n)), tuple(map(tuple, a)),
                                              tuple(map(tuple, b)))
        assert kind != trig.NO_ROOT
        for triple in (first, second):
            u, v, w = triple
            np.testing.assert_allclose(rz(u) @ a @ rz(v) @ b @ rz(w), n, atol=1e-10)


# ----- vectors -----------------------------------------------------------------------------


def test_tuple_algebra_matches_numpy():
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(3, 3)), rng.normal(size=(3, 3))
    u, v = rng.normal(size=3), rng.normal(size=3)
    ta, tb, tu, tv = tuple(map(tuple, a)), tuple(map(tuple, b)), tuple(u), tuple(v)
    np.testing.assert_allclose(vectors.cross(tu, tv), np.cross(u, v), atol=1e-15)
    np.testing.assert_allclose(vectors.unit(tu), u / np.linalg.norm(u), atol=1e-15)
    np.testing.assert_allclose(vectors.mat_vec(ta, tv), a @ v, atol=1e-14)
    np.testing.assert_allclose(vectors.mat_t_vec(ta, tv), a.T @ v, atol=1e-14)
    np.testing.assert_allclose(vectors.mat_mat(ta, tb), a @ b, atol=1e-14)
    np.testing.assert_allclose(vectors.mat_t_mat(ta, tb), a.T @ b, atol=1e-14)
    np.testing.assert_allclose(vectors.mat_mat_t(ta, tb), a @ b.T, atol=1e-14)
    np.testing.assert_allclose(vectors.rz_times(0.7, ta), rz(0.7) @ a, atol=1e-14)
    pose_a, pose_b = np.eye(4), np.eye(4)
    pose_a[:3, :3], pose_a[:3, 3] = rz(0.3), u
    pose_b[:3, :3], pose_b[:3, 3] = rz(-1.1), v
    rotation, translation = vectors.rigid_product(pose_a, pose_b)
    np.testing.assert_allclose(rotation, (pose_a @ pose_b)[:3, :3], atol=1e-15)
    np.testing.assert_allclose(translation, (pose_a @ pose_b)[:3, 3], atol=1e-15)


# ----- structure ---------------------------------------------------------------------------


@pytest.mark.parametrize(("name", "lock", "swivel", "kind"), [
    ("puma560", None, False, structure.SphericalWrist),
    ("wam6", None, False, structure.SphericalWrist),
    ("ur5", None, False, structure.ThreeParallel),
    ("our", None, False, structure.ThreeParallel),
    ("wam7", {3: 0.4}, False, structure.SphericalWrist),
    ("wam7", None, True, structure.Swivel),
])
def test_structure_constants_are_named_and_frozen(name, lock, swivel, kind):
    solver = ik.closed_form_ik(robot(name), lock, swivel)
    found = solver.structure
    assert type(found) is kind and solver.method == kind.method
    with pytest.raises(dataclasses.FrozenInstanceError):
        found.method = "other"
    # the kernel takes the fields in declaration order
    fields = [getattr(found, f.name) for f in dataclasses.fields(found)]
    arguments = found.kernel_arguments()
    assert all(x is y for x, y in zip(arguments, fields[:len(arguments)], strict=True))
    assert solver.joint_numbers == tuple(int(j) + 1 for j in solver.chain.joints)


def test_spherical_wrist_centre_is_where_axes_4_to_6_meet():
    """The wrist centre, mapped to the world by fk, lies on joint axes 4-6 at any q."""
    arm = robot("puma560")
    found = ik.closed_form_ik(arm).structure
    q = np.array([0.3, -0.7, 0.4, 1.1, -0.6, 2.0])
    flange = arm.fk(q)
    centre = flange[:3, :3] @ found.wrist_in_flange + flange[:3, 3]
    directions, points = dhkin.kinematics.joint_axes(arm, q)
    for k in (3, 4, 5):
        off = centre - points[k]
        assert np.linalg.norm(off - (off @ directions[k]) * directions[k]) < 1e-12


def test_frames_at_zero_carry_the_joint_axes():
    """The one walk at q = 0 gives the same axes as kinematics.joint_axes (P-local)."""
    arm = robot("wam7")
    first, constants = structure.chain_constants(arm)
    frames = structure.frames_at_zero(constants)
    assert len(frames) == arm.n + 1
    directions, points = dhkin.kinematics.joint_axes(arm, np.zeros(arm.n))
    for k in range(arm.n):
        world = first @ frames[k]
        np.testing.assert_allclose(world[:3, 2], directions[k], atol=1e-14)
        np.testing.assert_allclose(world[:3, 3], points[k], atol=1e-14)
    np.testing.assert_allclose(first @ frames[-1], arm.fk(np.zeros(arm.n)), atol=1e-14)


def test_detect_gives_every_reason():
    arm = robot("wam7")
    chain = structure.free_chain(arm, {5: 0.2})       # breaks the wrist: no structure left
    with pytest.raises(ValueError) as error:
        structure.detect(chain, swivel=False)
    assert "spherical wrist" in str(error.value) and "parallel" in str(error.value)


def test_solvers_are_cached_per_table():
    """closed_form_ik uses the one cache policy (dhkin.model.cache.per_table): one solver per
    table (its exact content) and lock, shared by a second load of the same arm."""
    arm = dhkin.load_robot("ur5")
    solver = ik.closed_form_ik(arm)
    assert ik.closed_form_ik(arm, {}) is solver
    assert solver.robot.fingerprint == arm.fingerprint
    assert ik.closed_form_ik(dhkin.load_robot("ur5")) is solver
    assert ik.closed_form_ik(arm, swivel=False) is solver
    pose = arm.fk(np.full(6, 0.3))
    assert len(solver.solve(pose)) == 8


def test_lock_is_checked_in_one_place():
    with pytest.raises(ValueError, match="1..7"):
        ik.solve(robot("wam7"), np.eye(4), lock={9: 0.0})
    with pytest.raises(ValueError, match="integers"):
        ik.ClosedFormIK(robot("wam7"), {"3": 0.0})
    with pytest.raises(ValueError, match="finite"):
        ik.closed_form_ik(robot("wam7"), {3: float("nan")})


# ----- the swivel reference: one home --------------------------------------------------------


def test_swivel_reference_and_its_fallback():
    u = (0.6, 0.0, 0.8)
    ref, along = swivel_reference(u, (0.0, 0.0, 1.0), (1.0, 0.0, 0.0))
    assert not along
    np.testing.assert_allclose(ref, [-0.8, 0.0, 0.6], atol=1e-15)
    ref, along = swivel_reference((0.0, 0.0, -1.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0))
    assert along and ref == (1.0, 0.0, 0.0)


def mounted_wam7() -> dhkin.Robot:
    """The WAM-7 on a tilted, shifted base (frame 0 is not the world frame)."""
    data = {"name": "WAM-7 on a stand", "convention": "standard",
            "base": {"xyz": [0.1, -0.2, 0.5], "rpy": [0.3, -0.2, 0.7]},
            "joints": [{"type": "revolute", "a": str(j.a), "alpha": str(j.alpha),
                        "d": str(j.d), "limits": ["-2*pi", "2*pi"]}
                       for j in robot("wam7").joints]}
    return dhkin.robot_from_dict(data)


def test_swivel_circle_and_swivel_angle_share_the_reference():
    """The elbow seen from swivel_circle's reference is at swivel_angle, for random q,
    also with a base rotated so that frame 0 is not the world frame."""
    rng = np.random.default_rng(4)
    for arm in (robot("wam7"), mounted_wam7()):
        for q in rng.uniform(-3, 3, (20, 7)):
            circle = swivel_circle(arm, q)
            psi = float(ik.swivel_angle(arm, q))
            np.testing.assert_allclose(circle.points([psi])[0], circle.elbow, atol=1e-9)


@pytest.mark.parametrize("mounted", [False, True])
def test_swivel_angle_is_measured_from_the_fallback_when_sw_is_along_axis_1(mounted):
    """Straight up (q = 0) SW is along axis 1: the kernel (P-local), swivel_angle and
    swivel_circle (world frame) all fall back to the x axis of frame 0."""
    arm = mounted_wam7() if mounted else robot("wam7")
    q = np.zeros(7)
    q[1] = 1e-3                                       # bend a little: the circle is not a point
    q[3] = -2e-3
    directions, points = dhkin.kinematics.joint_axes(arm, q)
    result = ik.solve(arm, arm.fk(np.zeros(7)), swivel=0.3)
    assert any("x axis of frame 0" in note for note in result.notes)
    ref, along = swivel_reference(tuple(directions[0]), tuple(directions[0]),
                                  tuple(arm.chain.base[:3, 0]))
    assert along
    np.testing.assert_allclose(ref, arm.chain.base[:3, 0], atol=1e-15)


# ----- the swivel geometry: one home ------------------------------------------------------


def nearest_point_geometry(arm, q):
    """S, E, W of a 7-joint arm found without the solver: the points nearest axes 1-3 and
    5-7, and the foot of S on axis 4 (the old second home, kept here as the reference)."""
    directions, origins = joint_axes(arm, q)
    shoulder, miss_s = nearest_point_to_lines(origins[:3], directions[:3])
    wrist, miss_w = nearest_point_to_lines(origins[4:], directions[4:])
    z4, o4 = directions[3], origins[3]
    return shoulder, o4 + ((shoulder - o4) @ z4) * z4, wrist, max(miss_s, miss_w)


@pytest.mark.parametrize("name", ["wam7", str(ARMS / "kuka_lwr4.yaml")])
def test_swivel_points_agree_with_the_axes_at_q(name):
    """On the WAM-7 (link offsets at the elbow) and the LWR4 (none), in both conventions:
    the solver's S, E, W are where the axes at q meet, and swivel_circle uses them."""
    arm = robot(name)
    rng = np.random.default_rng(7)
    for variant in (arm, dhkin.modified_from_standard(arm)):
        qs = rng.uniform(arm.limits[:, 0], arm.limits[:, 1], (10, 7))
        found = ik.swivel_points(variant, qs)
        assert found.elbow.shape == found.wrist.shape == (10, 3)
        for k, q in enumerate(qs):
            shoulder, elbow, wrist, miss = nearest_point_geometry(variant, q)
            assert miss < 1e-12
            np.testing.assert_allclose(found.shoulder, shoulder, atol=1e-12)
            np.testing.assert_allclose(found.elbow[k], elbow, atol=1e-12)
            np.testing.assert_allclose(found.wrist[k], wrist, atol=1e-12)
            circle = swivel_circle(variant, q)
            np.testing.assert_allclose(circle.elbow, elbow, atol=1e-12)
            np.testing.assert_allclose(circle.points([ik.swivel_angle(variant, q)])[0],
                                       circle.elbow, atol=1e-9)


@pytest.mark.parametrize("stem", ["franka_panda", "rethink_sawyer", "rethink_baxter_left"])
def test_seven_joint_arms_without_a_spherical_wrist_are_refused_by_both(stem):
    """Panda, Sawyer and Baxter have link offsets at the shoulder or wrist: their axes 1-3 or
    5-7 do not meet, and neither the swivel angle nor the circle is defined."""
    arm = robot(str(ARMS / f"{stem}.yaml"))
    q = np.full(7, 0.3)
    assert nearest_point_geometry(arm, q)[3] > 1e-3
    for function in (ik.swivel_angle, swivel_circle, ik.swivel_points):
        with pytest.raises(ValueError, match="do not meet|misses"):
            function(arm, q)


# ----- finish ------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["puma560", "ur5", "wam7"])
def test_fk_check_uses_the_robot_chain(name):
    arm = robot(name)
    q = np.random.default_rng(5).uniform(-3, 3, arm.n)
    pose = arm.fk(q)
    position, rotation = finish.fk_error(pose, q, *arm.chain.kernel_arguments())
    assert position < 1e-14 and rotation < 1e-14
    np.testing.assert_allclose(compiled_fk(arm)(q), pose, atol=1e-14)


@pytest.mark.parametrize("name", ["puma560", "wam7"])
def test_fk_error_is_the_compiled_twin_of_pose_deviation(name):
    """Against a target moved off the pose: the same two numbers, to the last bit or so."""
    arm = robot(name)
    rng = np.random.default_rng(6)
    for q in rng.uniform(-3, 3, (5, arm.n)):
        target = arm.fk(q + rng.normal(scale=1e-3, size=arm.n))
        compiled = finish.fk_error(target, q, *arm.chain.kernel_arguments())
        np.testing.assert_allclose(compiled, pose_deviation(compiled_fk(arm)(q), target),
                                   rtol=1e-12, atol=1e-16)
        np.testing.assert_allclose(compiled, ik.pose_errors(arm, q, target), rtol=0,
                                   atol=1e-14)


def test_shift_into_limits_moves_by_whole_turns():
    assert finish.shift_into_limits(3.0, -1.0, 1.0) == 3.0          # no turn fits: unchanged
    assert finish.shift_into_limits(-3.0, 0.0, 7.0) == -3.0 + 2 * math.pi
    assert finish.shift_into_limits(0.5, -10.0, 10.0) == 0.5        # the turn nearest 0
    assert finish.shift_into_limits(0.5, 5.0, 10.0) == 0.5 + 2 * math.pi
