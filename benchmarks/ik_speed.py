"""Closed-form against iterative inverse kinematics: time per pose, solutions found, failures.

Run:  .venv/bin/python benchmarks/ik_speed.py [--count 2000] [--iterative 200] [--json out.json]

For every arm the closed form covers, in every way it covers it (:func:`dhkin.ik.closed_forms`
over the shipped robots and the published arms of tests/data/arms: the one list, shared with
tests/test_ik.py), in one process, on the same random targets (joint values uniform within
the limits, a locked joint at :data:`dhkin.ik.LOCK_PROBE`, fixed seed; the target is ``fk``
of them):

* closed form (:mod:`dhkin.ik`), the full solution set: microseconds per pose batched
  (``solve_batch`` over all targets, best of 3) and per single ``solve`` call (one pose at a
  time, as from Python); the first call (compile or cache load of the kernels) is shown
  apart. Checked before printing: every solution reproduces its target by ``Robot.fk`` to
  1e-9, and the generating configuration is among the solutions;
* iterative IK (:func:`dhkin.redundancy.numeric_ik`: Newton-Raphson with the pseudoinverse,
  and adaptive damped least squares), cold-started from q = 0 on the first ``--iterative``
  targets: time per solve, iterations, success (converged to 1e-10) and failures;
* solutions found: the iterative IK restarted from ``--starts`` random configurations on
  ``--multistart`` targets, counting the distinct solutions (modulo 2 pi) it finds against
  the closed form's full set (for the 6-joint arms; the WAM-7 has a continuum).

The speed ratio is iterative time per solve over closed-form time per pose. With EAIK
installed (``pip install EAIK``, the ``bench`` extra), a last column gives its time per pose
on the same targets for the standard-DH 6R arms without base or tool (its ``IK`` called
once per pose from Python, one thread; its variable is the DH angle, so the targets are
the same poses) and the ratio of dhkin's batch throughput to it.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

import dhkin
from dhkin import ik
from dhkin.redundancy import numeric_ik

try:
    from eaik.IK_DH import DhRobot
except ImportError:  # the bench extra is optional
    DhRobot = None

PUBLISHED = sorted((Path(__file__).resolve().parents[1] / "tests" / "data" / "arms")
                   .glob("*.yaml"))


def cases() -> list[tuple[str, dhkin.Robot, ik.ClosedForm]]:
    """``(label, robot, form)`` for every way the closed form covers a shipped or published
    arm (:func:`dhkin.ik.closed_forms`)."""
    found = []
    for name in dhkin.shipped_robots() + [str(p) for p in PUBLISHED]:
        robot = dhkin.load_robot(name)
        for form in ik.closed_forms(robot):
            found.append((" ".join(filter(None, [Path(name).stem, form.label])), robot, form))
    return found


def wrapped(d):
    return np.abs(d - 2 * np.pi * np.round(d / (2 * np.pi)))


def targets(robot, lock, count, seed):
    rng = np.random.default_rng(seed)
    q = rng.uniform(robot.limits[:, 0], robot.limits[:, 1], size=(count, robot.n))
    for joint, value in (lock or {}).items():
        q[:, joint - 1] = value
    return q, robot.fk(q)


def closed_form(robot, lock, by_swivel, q, poses):
    kwargs = {"lock": lock} if lock else {}
    swivels = ik.swivel_angle(robot, q) if by_swivel else None
    started = time.perf_counter()
    ik.solve(robot, poses[0], swivel=None if swivels is None else float(swivels[0]), **kwargs)
    first = time.perf_counter() - started
    best = np.inf
    for _ in range(3):
        started = time.perf_counter()
        batch = ik.solve_batch(robot, poses, swivel=swivels, **kwargs)
        best = min(best, time.perf_counter() - started)
    count = len(q)
    singles = min(count, 2000)
    started = time.perf_counter()
    for i in range(singles):
        ik.solve(robot, poses[i], swivel=None if swivels is None else float(swivels[i]),
                 **kwargs)
    single = (time.perf_counter() - started) / singles
    # checks
    used = np.arange(8)[None, :] < batch.count[:, None]
    owners = np.repeat(np.arange(count), batch.count)
    diff = robot.fk(batch.solutions[used]) - poses[owners]
    error = max(np.abs(diff[:, :3, 3]).max(), np.abs(diff[:, :3, :3]).max())
    assert error <= 1e-9, error
    distance = np.where(used, wrapped(batch.solutions - q[:, None]).max(axis=2), np.inf)
    found = (distance.min(axis=1) < 1e-6) | batch.singular
    assert found.all(), np.flatnonzero(~found)
    return {"first_call_ms": first * 1e3, "batch_us": best / count * 1e6,
            "single_us": single * 1e6, "mean_solutions": float(batch.count.mean()),
            "max_error": float(error), "singular": int(batch.singular.sum()), "batch": batch}


def eaik_us(robot, poses) -> float | None:
    """EAIK's time per pose (us) on ``poses``, one ``IK`` call each (best of 3), or None when
    EAIK is missing or the arm is not a standard-DH 6R arm without base and tool."""
    if (DhRobot is None or robot.n != 6 or robot.convention != "standard"
            or robot.prismatic.any() or not np.allclose(robot.chain.base, np.eye(4))
            or not np.allclose(robot.chain.tool, np.eye(4))):
        return None
    solver = DhRobot(*(np.array([float(getattr(j, key)) for j in robot.joints])
                       for key in ("alpha", "a", "d")))
    if not solver.hasKnownDecomposition():
        return None
    best = np.inf
    for _ in range(3):
        started = time.perf_counter()
        for pose in poses:
            solver.IK(pose)
        best = min(best, time.perf_counter() - started)
    return best / len(poses) * 1e6


def iterative(robot, poses, method, solutions):
    times, iterations, converged, among = [], [], 0, 0
    for i, pose in enumerate(poses):
        result = numeric_ik(robot, pose, np.zeros(robot.n), method=method)
        times.append(result.seconds)
        iterations.append(result.iterations)
        if result.converged:
            converged += 1
            if solutions is not None and len(solutions[i]):
                among += wrapped(solutions[i] - result.q).max(axis=1).min() < 1e-6
    return {"ms_per_solve": 1e3 * float(np.mean(times)),
            "median_ms": 1e3 * float(np.median(times)),
            "iterations": float(np.mean(iterations)), "success": converged / len(poses),
            "failures": len(poses) - converged, "in_closed_form_set": int(among)}


def multistart(robot, poses, closed, starts, seed):
    rng = np.random.default_rng(seed)
    found, total = [], []
    for pose, solutions in zip(poses, closed, strict=True):
        distinct: list[np.ndarray] = []
        for _ in range(starts):
            start = rng.uniform(robot.limits[:, 0], robot.limits[:, 1])
            result = numeric_ik(robot, pose, start)
            if result.converged and all(wrapped(result.q - s).max() > 1e-6 for s in distinct):
                distinct.append(result.q)
        found.append(len(distinct))
        total.append(len(solutions))
    return {"found": float(np.mean(found)), "closed_form": float(np.mean(total)),
            "fraction": float(np.sum(found) / np.sum(total))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=2000, help="targets per arm (closed form)")
    parser.add_argument("--iterative", type=int, default=200, help="targets per arm (iterative)")
    parser.add_argument("--multistart", type=int, default=10, help="targets for solutions found")
    parser.add_argument("--starts", type=int, default=32, help="random starts per target")
    parser.add_argument("--seed", type=int, default=2024)
    parser.add_argument("--json", metavar="PATH", help="also write the figures as JSON")
    args = parser.parse_args()
    print(f"dhkin {dhkin.__version__}, numpy {np.__version__}, {platform.python_version()}, "
          f"{platform.machine()}, one process")
    print(f"closed form on {args.count} random targets per arm; iterative IK from q = 0 on the "
          f"first {args.iterative}; multistart {args.starts} starts on {args.multistart}\n")
    header = (f"{'arm':18s} {'sols':>5s} {'batch':>9s} {'single':>9s} {'first':>8s}   "
              f"{'Newton':>9s} {'iters':>5s} {'ok':>6s} {'fail':>4s}   {'DLS':>9s} {'ok':>6s}"
              f"   {'ratio':>12s}   {'multistart found':>16s}   {'EAIK':>8s} {'x':>5s}")
    print(header)
    print(f"{'':18s} {'':5s} {'us/pose':>9s} {'us/call':>9s} {'ms':>8s}   {'ms/solve':>9s}"
          f"{'':63s}{'us/pose':>8s}")
    rows = {}
    for key, robot, form in cases():
        lock, by_swivel = form.lock, form.swivel
        q, poses = targets(robot, lock, args.count, args.seed)
        closed = closed_form(robot, lock, by_swivel, q, poses)
        batch = closed.pop("batch")
        m = min(args.iterative, args.count)
        sets = None if robot.n == 7 else [batch.result(i).solutions for i in range(m)]
        newton = iterative(robot, poses[:m], "pinv", sets)
        damped = iterative(robot, poses[:m], "adaptive-dls", sets)
        if robot.n == 6:
            k = min(args.multistart, args.count)
            multi = multistart(robot, poses[:k], [batch.result(i).solutions for i in range(k)],
                               args.starts, args.seed + 1)
            multi_text = f"{multi['found']:5.2f} of {multi['closed_form']:4.2f}"
        else:
            multi, multi_text = None, "(a continuum)"
        peer = eaik_us(robot, poses) if form.lock is None and not by_swivel else None
        peer_text = "" if peer is None else f"{peer:8.2f} {peer / closed['batch_us']:5.1f}"
        closed["eaik_us"] = peer
        ratio = newton["ms_per_solve"] * 1e3 / closed["batch_us"]
        ratio_single = newton["ms_per_solve"] * 1e3 / closed["single_us"]
        rows[key] = {"closed_form": closed, "newton": newton, "dls": damped,
                     "multistart": multi, "ratio_batch": ratio, "ratio_single": ratio_single}
        print(f"{key:18s} {closed['mean_solutions']:5.2f} {closed['batch_us']:9.2f} "
              f"{closed['single_us']:9.1f} {closed['first_call_ms']:8.1f}   "
              f"{newton['ms_per_solve']:9.3f} {newton['iterations']:5.1f} "
              f"{100 * newton['success']:5.1f}% {newton['failures']:4d}   "
              f"{damped['ms_per_solve']:9.3f} {100 * damped['success']:5.1f}%   "
              f"{ratio:5.0f}x/{ratio_single:4.0f}x   {multi_text:>16s}   {peer_text}")
    print("\nsols: mean number of closed-form solutions per target; batch: solve_batch time per "
          "pose; single: one solve() call;\nfirst: first call in this process (kernel compile "
          "or cache load); Newton/DLS: numeric_ik from q = 0 (pinv / adaptive-dls),\n"
          "ok = converged to 1e-10, fail = did not in 100 iterations; ratio: Newton time per "
          "solve over closed-form batch / single time;\nmultistart found: distinct solutions "
          f"found by Newton from {args.starts} random starts, against the closed form's set;\n"
          "EAIK: its time per pose (one IK call per pose, one thread), x: that over dhkin's "
          "batch time (dhkin's throughput over EAIK's).")
    six = [r for r in rows.values() if r["multistart"] is not None]
    converged = sum(r[m]["success"] * min(args.iterative, args.count)
                    for r in six for m in ("newton", "dls"))
    inside = sum(r[m]["in_closed_form_set"] for r in six for m in ("newton", "dls"))
    print(f"completeness: of the {converged:.0f} iterative solutions on the 6-joint arms "
          f"(Newton and DLS), {inside} are in the closed-form set")
    worst = max(r["closed_form"]["max_error"] for r in rows.values())
    print(f"checked: every closed-form solution reproduces its target to {worst:.1e} "
          "(limit 1e-9); every generating configuration was found")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            json.dump({"arguments": vars(args), "results": rows}, handle, indent=1)


if __name__ == "__main__":
    main()
