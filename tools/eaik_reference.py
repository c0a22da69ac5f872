"""Write the EAIK reference of the offset spherical-wrist IK: tests/data/ik/eaik_reference.json.

Run once (it needs EAIK, ``pip install EAIK``, the ``bench`` extra)::

    PYTHONPATH=src .venv/bin/python tools/eaik_reference.py

For each published arm of :data:`ARMS` (standard DH files in tests/data/arms), the targets are
``Robot.fk`` of seeded random joint values within the limits, and of configurations at and near
the wrist (q5 = 0, 1e-7, 1e-4 rad from it), elbow (the arm stretched, and 1e-7 rad from it) and
shoulder (the wrist centre on axis 1) singularities (:func:`targets`). EAIK (Ostermeier et al.
2024, subproblem decomposition) solves each with the arm's bare DH table (alpha, a, d: EAIK's
joint variable is the DH angle theta), and each of its exact solutions (not flagged
least-squares) is mapped to the file's joint values ``q = sign (theta - offset)``. Written: per
arm, the joint values (rad) whose ``Robot.fk`` is each target (EAIK's own DH forward kinematics
is checked to give the same pose to 1e-12) and EAIK's exact solutions (rad, the file's joints,
to 1e-12); tests/test_ik_offset.py checks that dhkin finds every one of them.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from eaik.IK_DH import DhRobot

import dhkin
from dhkin import ik

ROOT = Path(__file__).resolve().parents[1]
#: The arms compared (tests/data/arms/<name>.yaml).
ARMS = ("kuka_kr5", "abb_irb140", "kuka_kr6_r700_sixx", "abb_irb2400", "fanuc_m10ia",
        "staubli_tx40")
OUT = ROOT / "tests" / "data" / "ik" / "eaik_reference.json"
#: Random targets per arm.
RANDOM = 16


def _golden_minimum(f, grid: np.ndarray) -> float:
    """The argument of the least value of ``f`` (a smooth function of one angle, rad): the
    best point of ``grid``, refined by golden-section search."""
    best = grid[int(np.argmin([f(g) for g in grid]))]
    lo, hi = best - 0.01, best + 0.01
    for _ in range(80):
        m1, m2 = lo + 0.382 * (hi - lo), hi - 0.382 * (hi - lo)
        lo, hi = (m1, hi) if f(m1) > f(m2) else (lo, m2)
    return 0.5 * (lo + hi)


def _from_axis(robot: dhkin.Robot, q: np.ndarray, axis: int) -> float:
    """Distance (m) of the wrist centre (origin of frame 4) from joint axis ``axis`` (1-based)."""
    frames = robot.frames(q)
    line, point = frames[axis - 1], frames[4, :3, 3]
    offset = point - line[:3, 3]
    return float(np.linalg.norm(offset - (offset @ line[:3, 2]) * line[:3, 2]))


def stretched(robot: dhkin.Robot, q: np.ndarray) -> np.ndarray:
    """``q`` with q3 where the arm is stretched (the wrist centre farthest from axis 2)."""
    grid = np.linspace(-np.pi, np.pi, 721)
    q3 = _golden_minimum(lambda x: -_from_axis(robot, np.r_[q[:2], x, q[3:]], 2), grid)
    return np.r_[q[:2], q3, q[3:]]


def over_axis_1(robot: dhkin.Robot, q: np.ndarray) -> np.ndarray:
    """``q`` with q2 where the wrist centre is nearest axis 1 (on it, without a lateral
    offset; at the lateral offset's distance from it, with one): the shoulder singularity."""
    grid = np.linspace(-np.pi, np.pi, 721)
    q2 = _golden_minimum(lambda x: _from_axis(robot, np.r_[q[0], x, q[2:]], 1), grid)
    return np.r_[q[0], q2, q[2:]]


def targets(robot: dhkin.Robot, rng) -> tuple[np.ndarray, list[str]]:
    """Joint values (k, 6) and a label for each: random, then at and near singularities."""
    q = rng.uniform(robot.limits[:, 0], robot.limits[:, 1], size=(RANDOM, 6))
    labels = ["random"] * RANDOM
    base = np.array([0.3, -0.4, 0.5, 0.6, 0.7, 0.8])
    extra = []
    for q5, label in ((0.0, "wrist"), (1e-7, "near wrist"), (1e-4, "near wrist")):
        extra.append(np.r_[base[:4], q5, base[5]])
        labels.append(label)
    straight = stretched(robot, base)
    extra.append(straight)
    labels.append("elbow")
    extra.append(straight + np.r_[0, 0, 1e-7, 0, 0, 0])
    labels.append("near elbow")
    shoulder = over_axis_1(robot, base)
    extra.append(shoulder)
    labels.append("shoulder")
    extra.append(shoulder + np.r_[0, 1e-7, 0, 0, 0, 0])
    labels.append("near shoulder")
    return np.vstack([q, *extra]), labels


def eaik_solutions(robot: dhkin.Robot, solver: DhRobot, q: np.ndarray) -> list[list[float]]:
    """EAIK's exact solutions for the pose of ``q``, as the file's joint values (rad)."""
    sign = np.array([j.sign for j in robot.joints], dtype=float)
    offset = np.array([float(j.offset) for j in robot.joints])
    theta = sign * q + offset
    pose = solver.fwdKin(theta)
    if np.abs(pose - robot.fk(q)).max() > 1e-12:
        raise SystemExit(f"{robot.name}: EAIK's DH pose differs from dhkin's")
    result = solver.IK(pose)
    kept = []
    for row, approximate in zip(result.Q, result.is_LS, strict=True):
        if approximate:
            continue
        values = sign * (np.asarray(row) - offset)
        if np.abs(robot.fk(values) - pose).max() < 1e-9:
            kept.append([round(float(v), 12) for v in values])
    return kept


def main() -> None:
    rng = np.random.default_rng(22)
    data = {"source": "EAIK " + __import__("importlib.metadata").metadata.version("EAIK"),
            "arms": {}}
    for name in ARMS:
        robot = dhkin.load_robot(str(ROOT / "tests" / "data" / "arms" / f"{name}.yaml"))
        solver = DhRobot(*(np.array([float(getattr(j, key)) for j in robot.joints])
                           for key in ("alpha", "a", "d")))
        q, labels = targets(robot, rng)
        arm = {"family": solver.getKinematicFamily(), "targets": q.tolist(), "labels": labels,
               "solutions": [eaik_solutions(robot, solver, row) for row in q]}
        counts = [len(s) for s in arm["solutions"]]
        print(f"{name:20s} {arm['family']:40s} {len(q)} targets, EAIK exact solutions "
              f"per target: {np.bincount(counts).tolist()}, method {ik.closed_forms(robot)}")
        data["arms"][name] = arm
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(data, separators=(",", ":")) + "\n")
    print(f"wrote {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
