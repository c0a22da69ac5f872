"""Published arms (tests/data/arms/) and the shipped planar arms, checked against an
independent forward kinematics written here from the YAML text itself.

The reference below shares nothing with dhkin except the file: it parses the YAML with
``yaml.safe_load``, evaluates each value with sympy, builds the 4x4 link matrices of the
file's convention directly (standard ``Rz Tz Tx Rx``, modified ``Rx Tx Rz Tz``), and
differentiates the pose by central differences (linear rows from the position, angular rows
from ``dR/dq R^T``). Where a fact about an arm is published, it is checked too.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
import yaml

import dhkin

ROOT = Path(__file__).resolve().parents[1]
ARMS = sorted((ROOT / "tests" / "data" / "arms").glob("*.yaml"))
PLANAR = [ROOT / "robots" / "planar2r.yaml", ROOT / "robots" / "planar3r.yaml"]
ALL = ARMS + PLANAR
IDS = [p.stem for p in ALL]


# ----- the independent reference --------------------------------------------------------------


def _number(value) -> float:
    """A file value as a float (test-only evaluator: the files are our own data)."""
    if isinstance(value, bool):
        raise TypeError(value)
    return float(sp.sympify(str(value)))


def _rot(axis: str, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    m = np.eye(4)
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def _trans(x: float, y: float, z: float) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = x, y, z
    return m


def _fixed(raw) -> np.ndarray:
    """``Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll)``, rpy = [roll, pitch, yaw]."""
    if raw is None:
        return np.eye(4)
    x, y, z = (_number(v) for v in raw.get("xyz", [0, 0, 0]))
    roll, pitch, yaw = (_number(v) for v in raw.get("rpy", [0, 0, 0]))
    return _trans(x, y, z) @ _rot("z", yaw) @ _rot("y", pitch) @ _rot("x", roll)


class Reference:
    """Forward kinematics of one robot file, from its YAML only."""

    def __init__(self, path: Path):
        data = yaml.safe_load(path.read_text())
        self.convention = data["convention"]
        self.rows = []
        for row in data["joints"]:
            self.rows.append({
                "prismatic": row["type"] == "prismatic",
                "a": _number(row["a"]),
                "alpha": _number(row["alpha"]),
                "const": _number(row["theta"] if row["type"] == "prismatic" else row["d"]),
                "offset": _number(row.get("offset", 0)),
                "sign": -1.0 if row.get("flip", False) else 1.0,
            })
        self.limits = np.array([[_number(v) for v in row["limits"]] for row in data["joints"]])
        self.base = _fixed(data.get("base"))
        self.tool = _fixed(data.get("tool"))

    @property
    def n(self) -> int:
        return len(self.rows)

    def link(self, row: dict, q: float) -> np.ndarray:
        variable = row["sign"] * q + row["offset"]
        theta, d = (row["const"], variable) if row["prismatic"] else (variable, row["const"])
        if self.convention == "standard":
            return _rot("z", theta) @ _trans(0, 0, d) @ _trans(row["a"], 0, 0) @ _rot(
                "x", row["alpha"])
        assert self.convention == "modified"
        return _rot("x", row["alpha"]) @ _trans(row["a"], 0, 0) @ _rot("z", theta) @ _trans(
            0, 0, d)

    def fk(self, q) -> np.ndarray:
        pose = self.base.copy()
        for row, value in zip(self.rows, q, strict=True):
            pose = pose @ self.link(row, value)
        return pose @ self.tool

    def jacobian(self, q, h: float = 1e-6) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        rotation = self.fk(q)[:3, :3]
        out = np.zeros((6, self.n))
        for k in range(self.n):
            step = np.zeros(self.n)
            step[k] = h
            plus, minus = self.fk(q + step), self.fk(q - step)
            out[:3, k] = (plus[:3, 3] - minus[:3, 3]) / (2 * h)
            w = (plus[:3, :3] - minus[:3, :3]) / (2 * h) @ rotation.T
            out[3:, k] = [w[2, 1], w[0, 2], w[1, 0]]
        return out


@cache
def _loaded(path: Path):
    return dhkin.load_robot(path), Reference(path)


def _configurations(ref: Reference, count: int = 20, seed: int = 7) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(ref.limits[:, 0], ref.limits[:, 1], size=(count, ref.n))


# ----- every file: loads, FK and Jacobian agree with the reference ---------------------------


def test_arm_files_are_present():
    assert len(ARMS) >= 15
    assert {"planar2r", "planar3r"} <= set(dhkin.shipped_robots())


@pytest.mark.parametrize("path", ALL, ids=IDS)
def test_file_loads_and_cites_its_source(path):
    robot, ref = _loaded(path)
    assert robot.n == ref.n
    assert robot.convention == ref.convention
    assert len(robot.source) > 40 and robot.description
    np.testing.assert_allclose(robot.limits, ref.limits, rtol=0, atol=1e-15)


@pytest.mark.parametrize("path", ALL, ids=IDS)
def test_fk_matches_independent_fk(path):
    robot, ref = _loaded(path)
    for q in _configurations(ref):
        np.testing.assert_allclose(robot.fk(q), ref.fk(q), rtol=0, atol=1e-12)


@pytest.mark.parametrize("path", ALL, ids=IDS)
def test_jacobian_matches_central_differences(path):
    robot, ref = _loaded(path)
    for q in _configurations(ref):
        np.testing.assert_allclose(robot.jacobian(q), ref.jacobian(q), rtol=0, atol=1e-7)


SYMBOLIC = [p for p in ALL if _loaded(p)[1].n <= 6] + [ARMS[0].parent / "franka_panda.yaml"]


@pytest.mark.parametrize("path", SYMBOLIC, ids=[p.stem for p in SYMBOLIC])
def test_symbolic_jacobian_matches_numeric(path):
    robot, ref = _loaded(path)
    q = _configurations(ref, count=1, seed=3)[0]
    exact = robot.jacobian_symbolic()
    value = np.array(exact.subs(dict(zip(robot.symbols, q, strict=True))).evalf(), dtype=float)
    np.testing.assert_allclose(value, robot.jacobian(q), rtol=0, atol=1e-12)


# ----- published facts -----------------------------------------------------------------------


def _arm(stem: str):
    return _loaded(ROOT / "tests" / "data" / "arms" / f"{stem}.yaml")[0]


@pytest.mark.parametrize("stem, d1, a2, a3, d4, d5, d6", [
    ("ur3", 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819),
    ("ur10", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922),
])
def test_ur_zero_pose(stem, d1, a2, a3, d4, d5, d6):
    """UR's zero position (UR's DH article): the arm stretched out horizontally along the
    base x axis (a2, a3 < 0, so towards -x), the flange facing -y, at height d1 - d5."""
    pose = _arm(stem).fk(np.zeros(6))
    np.testing.assert_allclose(pose[:3, 3], [a2 + a3, -(d4 + d6), d1 - d5], atol=1e-15)
    np.testing.assert_allclose(pose[:3, 2], [0, -1, 0], atol=1e-15)


@pytest.mark.parametrize("q, flange", [
    ([0, -math.pi / 4, 0, -3 * math.pi / 4, 0, math.pi / 2, math.pi / 4],
     [0.306891, 0.0, 0.590282]),
    ([0.5, -0.5, 0.5, -2.0, 0.5, 2.0, 0.5], [0.170393, 0.426516, 0.67564]),
    ([-1.0, 0.7, -0.4, -1.5, 1.2, 3.0, -1.0], [0.127726, -0.728431, 0.359837]),
])
def test_panda_flange_positions(q, flange):
    """Flange (link8) positions that MoveIt's compute_fk gives for Franka's URDF (6 digits);
    the first is Franka's 'ready' pose, flange 0.590 m high, pointing straight down."""
    pose = _arm("franka_panda").fk(q)
    np.testing.assert_allclose(pose[:3, 3], flange, atol=2e-6)
    if q[1] == -math.pi / 4:
        np.testing.assert_allclose(pose[:3, 2], [0, 0, -1], atol=1e-15)


def test_lwr4_stands_straight_up_at_zero():
    """De Luca's LWR4 table: at q = 0 the arm is vertical, flange d3 + d5 = 0.79 m up."""
    pose = _arm("kuka_lwr4").fk(np.zeros(7))
    np.testing.assert_allclose(pose, _trans(0, 0, 0.79), atol=1e-15)


def test_jaco_joint_1_turns_the_other_way():
    """Kinova's DH table has theta1 = -Q1: joint 1 turns about -z0."""
    robot = _arm("kinova_jaco2_6dof")
    q = _configurations(Reference(ROOT / "tests/data/arms/kinova_jaco2_6dof.yaml"), 5)
    np.testing.assert_allclose(robot.jacobian(q)[:, 3:, 0], [[0, 0, -1]] * 5, atol=1e-15)
    assert [j.flip for j in robot.joints] == [True] + [False] * 5
    assert robot.joints[3].alpha == robot.joints[4].alpha == sp.pi / 3  # 60-degree wrist


#: OPW parameters (a1, a2, b, c1, c2, c3, c4 in metres; joint offsets, rad; sign
#: corrections) of the arms written from them, as their files' sources give them.
OPW = {
    "kuka_kr6_r700_sixx": (0.025, -0.035, 0.0, 0.400, 0.315, 0.365, 0.080,
                           [0, -math.pi / 2, 0, 0, 0, 0], [-1, 1, 1, -1, 1, -1]),
    "abb_irb2400": (0.100, -0.135, 0.0, 0.615, 0.705, 0.755, 0.085,
                    [0, 0, -math.pi / 2, 0, 0, 0], [1] * 6),
    "fanuc_m10ia": (0.15, -0.20, 0.0, 0.45, 0.60, 0.64, 0.10,
                    [0, 0, -math.pi / 2, 0, 0, math.pi], [1, 1, -1, -1, -1, -1]),
    "staubli_tx40": (0.0, 0.0, 0.035, 0.320, 0.225, 0.225, 0.065,
                     [0, 0, -math.pi / 2, 0, 0, 0], [1] * 6),
}


def _opw_fk(parameters, qs) -> np.ndarray:
    """The OPW forward kinematics (Brandstoetter et al. 2014, as opw_kinematics' forward()
    writes it): ``q = sign qs - offset``; the wrist centre from the planar arm, rotation
    ``Rz(q1) Ry(q2 + q3) Rz(q4) Ry(q5) Rz(q6)``, the flange c4 along its z axis."""
    a1, a2, b, c1, c2, c3, c4, offsets, signs = parameters
    q = np.asarray(qs) * np.asarray(signs) - np.asarray(offsets)
    psi3, k = math.atan2(a2, c3), math.hypot(a2, c3)
    cx1 = c2 * math.sin(q[1]) + k * math.sin(q[1] + q[2] + psi3) + a1
    cz1 = c2 * math.cos(q[1]) + k * math.cos(q[1] + q[2] + psi3)
    centre = [cx1 * math.cos(q[0]) - b * math.sin(q[0]),
              cx1 * math.sin(q[0]) + b * math.cos(q[0]), cz1 + c1]
    rotation = (_rot("z", q[0]) @ _rot("y", q[1] + q[2]) @ _rot("z", q[3]) @ _rot("y", q[4])
                @ _rot("z", q[5]))[:3, :3]
    pose = np.eye(4)
    pose[:3, :3], pose[:3, 3] = rotation, np.asarray(centre) + c4 * rotation[:, 2]
    return pose


@pytest.mark.parametrize("name", sorted(OPW))
def test_opw_arms_match_the_opw_forward_kinematics(name):
    """The DH tables written from OPW parameters are the OPW arms, joint conventions
    (offsets, sign corrections as flipped joints) included."""
    robot = _arm(name)
    for q in np.random.default_rng(3).uniform(-3, 3, size=(30, 6)):
        np.testing.assert_allclose(robot.fk(q), _opw_fk(OPW[name], q), rtol=0, atol=1e-14)


def test_kr6_r700_matches_the_published_pose():
    """opw_kinematics' test of the KR 6 R700 sixx: the pose at q = 0.2 rad (every joint),
    copied there from MoveIt, 7 digits."""
    pose = _arm("kuka_kr6_r700_sixx").fk(np.full(6, 0.2))
    expected = [[-0.5965795, 0.000371195, 0.8025539, 0.7341169],
                [-0.2724458, 0.9405218, -0.202958, -0.1520347],
                [-0.7548948, -0.3397331, -0.5609949, 0.182639], [0, 0, 0, 1]]
    np.testing.assert_allclose(pose, expected, rtol=0, atol=1e-6)


def test_scara_axes_are_vertical():
    """SCARA: every axis is vertical, so omega_x = omega_y = 0 and the slide (joint 3,
    below alpha2 = pi) moves the tool straight down."""
    robot = _arm("adept_cobra600")
    jac = robot.jacobian(_configurations(Reference(ROOT / "tests/data/arms/adept_cobra600.yaml")))
    np.testing.assert_allclose(jac[:, 3:5, :], 0, atol=1e-15)
    np.testing.assert_allclose(jac[:, :, 2], [[0, 0, -1, 0, 0, 0]] * len(jac), atol=1e-15)


def test_stanford_prismatic_column_is_its_axis():
    """The Stanford arm's joint 3 slides: its column is [z2; 0]."""
    robot = _arm("stanford")
    q = _configurations(Reference(ROOT / "tests/data/arms/stanford.yaml"), 5)
    jac, frames = robot.jacobian(q), robot.frames(q)
    np.testing.assert_allclose(jac[:, :3, 2], frames[:, 2, :3, 2], atol=1e-15)
    np.testing.assert_allclose(jac[:, 3:, 2], 0, atol=1e-15)


@pytest.mark.parametrize("name, lengths", [("planar2r", [0.5, 0.4]),
                                           ("planar3r", [0.5, 0.4, 0.2])])
def test_planar_arm_reach_and_jacobian(name, lengths):
    """Textbook planar arm (Siciliano et al. 2009, 2.9.1 and 3.1): reach a1 + ... + an at
    q = 0, position p = sum a_i (cos, sin)(q1 + ... + qi), and for the 2R arm
    det J_p = a1 a2 sin q2."""
    robot = dhkin.load_robot(name)
    assert [float(j.a) for j in robot.joints] == lengths
    np.testing.assert_allclose(robot.fk(np.zeros(robot.n))[:3, 3], [sum(lengths), 0, 0],
                               atol=1e-15)
    for q in _configurations(Reference(ROOT / "robots" / f"{name}.yaml")):
        angles = np.cumsum(q)
        p = [np.dot(lengths, np.cos(angles)), np.dot(lengths, np.sin(angles)), 0]
        np.testing.assert_allclose(robot.fk(q)[:3, 3], p, atol=1e-15)
        if robot.n == 2:
            det = np.linalg.det(robot.jacobian(q)[:2, :])
            assert det == pytest.approx(lengths[0] * lengths[1] * math.sin(q[1]), abs=1e-15)
