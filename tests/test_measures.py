"""dhkin.measures: batch measures of the geometric Jacobian (singular values, condition
number, manipulability, velocity ellipsoid)."""

from __future__ import annotations

import numpy as np

import dhkin
from dhkin.jacobian import reference_position
from dhkin.measures import (
    condition_number,
    lost_motion,
    manipulability,
    singular_values,
    smallest_singular_value,
    velocity_ellipsoid,
)


def test_batch_measures_have_jacobian_shapes():
    robot = dhkin.load_robot("our")
    q = np.random.default_rng(0).uniform(-3, 3, (4, 5, 6))
    assert smallest_singular_value(robot, q).shape == (4, 5)
    assert condition_number(robot, q).shape == (4, 5)
    jac = robot.jacobian(q)
    w = manipulability(jac)
    assert w.shape == (4, 5)
    assert np.allclose(w, np.abs(np.linalg.det(jac)))
    gram = np.sqrt(np.linalg.det(jac @ np.swapaxes(jac, -1, -2)))
    assert np.allclose(w, gram)
    assert np.allclose(singular_values(jac)[..., 0] / singular_values(jac)[..., -1],
                       condition_number(jac))
    singular = np.zeros(6)  # theta3 = 0 and theta5 = 0
    assert smallest_singular_value(robot, singular) < 1e-12
    assert np.isinf(condition_number(robot, singular)) or condition_number(robot, singular) > 1e12
    wam7 = dhkin.load_robot("wam7")
    q7 = np.random.default_rng(1).uniform(-1, 1, (3, 7))
    j7 = wam7.jacobian(q7)
    assert np.allclose(manipulability(j7), np.sqrt(np.linalg.det(j7 @ np.swapaxes(j7, -1, -2))))


def test_velocity_ellipsoid_axes():
    robot = dhkin.load_robot("wam6")
    q = np.random.default_rng(5).uniform(-3, 3, (4, 6))
    jac = robot.jacobian(q, point="wrist-center")
    radii, axes = velocity_ellipsoid(jac)
    assert radii.shape == (4, 3) and axes.shape == (4, 3, 3)
    for k in range(4):
        gram = jac[k, :3] @ jac[k, :3].T
        assert np.allclose(axes[k] @ np.diag(radii[k] ** 2) @ axes[k].T, gram, atol=1e-12)
    # at the elbow singularity the wrist centre cannot move along the arm: one radius is zero
    elbow = np.array([0.3, 0.5, np.pi / 2 + np.arctan(3 / 20), 0.1, 0.7, 0.2])
    r, _ = velocity_ellipsoid(robot.jacobian(elbow, point="wrist-center"))
    assert r[-1] < 1e-12 < r[-2]


def test_lost_motion_reference_point_is_the_point_of_the_jacobian():
    """``lost_motion(point=k)`` is about the point of the end effector at frame k's origin
    now (:func:`dhkin.jacobian.reference_position`), and its J is the flange J moved there."""
    wam = dhkin.load_robot("wam6")
    q = np.radians([10, 20, 98.53, 40, 50, 60])
    for point in ("flange", "wrist-center", 3):
        info = lost_motion(wam, q, point=point)
        assert np.allclose(info["point"], reference_position(wam, q, point))
        assert np.allclose(info["jacobian"][3:], wam.jacobian(q)[3:])
    assert np.allclose(lost_motion(wam, q, "wrist-center")["jacobian"],
                       wam.jacobian(q, point="wrist-center"))
