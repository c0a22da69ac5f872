"""How long does the exact singularity analysis take? One process, after import.

Run:  .venv/bin/python benchmarks/singularity_speed.py

For each shipped arm and each published arm of ``tests/data/arms`` (planar, SCARA, 4- and
5-joint arms, 6-joint arms, the 7-joint Panda, LWR 4, Sawyer and Baxter) it prints the
seconds of the exact part (twists in a middle frame, the cofactor determinant or all the
maximal minors, reduction, factoring, one-angle splitting, exact solutions) and of the whole
analysis (with the numeric naming, SVD checks, sampled zero-set curves and, for non-square
task matrices, the search for singular configurations), for the first call in the process
and for a second call; then the whole CLI call (``dhkin singularities ARM --json``, a new
process, imports included) for the 7-joint arms. Then the general arms of issue 24: the
UR5 and the Puma 560 with one twist that is not a multiple of pi/2 (each twist in turn set to
0.7 rad) and arms of random geometry (6, 7, 8 joints), each analysed exactly within a time
limit (``--time-limit``; the stage reached is printed when it runs out) and with
``method="numeric"`` (``--general`` runs this part alone). The baseline it is measured
against, in the same process, is the naive route the paper's approach implies: the
base-frame symbolic Jacobian and ``sympy.det`` on it, given a fixed time budget (the full
``simplify`` of it does not finish in minutes).
"""

from __future__ import annotations

import argparse
import multiprocessing
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp
import yaml

import dhkin
from dhkin.robot import robot_from_dict
from dhkin.singularities import AnalysisTimeout, analyse

ROBOTS = Path(__file__).resolve().parents[1] / "robots"
ARMS = sorted((Path(__file__).resolve().parents[1] / "tests" / "data" / "arms").glob("*.yaml"))


def naive(name: str) -> None:
    robot = dhkin.load_robot(name)
    sp.simplify(robot.jacobian_symbolic().det(method="berkowitz"))


def one_twist(name: str, joint: int, alpha: float = 0.7) -> dhkin.Robot:
    """The shipped arm ``name`` with the twist of ``joint`` (0-based) set to ``alpha`` rad."""
    data = yaml.safe_load((ROBOTS / f"{name}.yaml").read_text())
    data["joints"][joint]["alpha"] = alpha
    data["name"] = f"{name} alpha{joint + 1}={alpha:g}"
    return robot_from_dict(data)


def random_arm(joints: int, seed: int) -> dhkin.Robot:
    """A revolute arm of random geometry: lengths 0.05..0.5 m, twists 0.2..1.3 rad."""
    rng = np.random.default_rng(seed)
    return robot_from_dict({"name": f"random {joints}R", "convention": "standard", "joints": [
        {"type": "revolute", "a": round(float(rng.uniform(0.05, 0.5)), 3),
         "alpha": round(float(rng.uniform(0.2, 1.3)), 3),
         "d": round(float(rng.uniform(0.05, 0.5)), 3), "limits": ["-pi", "pi"]}
        for _ in range(joints)]})


def general(time_limit: float) -> None:
    """The exact and the numeric analysis of the general arms (module docstring)."""
    arms = [one_twist(name, k) for name in ("ur5", "puma560") for k in range(6)]
    arms += [random_arm(n, n) for n in (6, 7, 8)]
    print(f"{'general arm':<22} {'exact':>8} {'numeric':>8}  factors or stage reached")
    for robot in arms:
        started = time.perf_counter()
        try:
            exact = analyse(robot, time_limit=time_limit)
            what = ", ".join(f.kind for f in exact.factors if f.variables)
        except AnalysisTimeout as stopped:
            what = f"time limit during {stopped.stage}"
        seconds = time.perf_counter() - started
        numeric = analyse(robot, method="numeric", time_limit=time_limit)
        print(f"{robot.name[:22]:<22} {seconds:>7.2f}s {numeric.seconds:>7.2f}s  {what}; "
              f"numeric: {len(numeric.sets)} sets", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--naive-budget", type=float, default=20.0,
                        help="seconds given to the naive route before it is stopped")
    parser.add_argument("--time-limit", type=float, default=60.0,
                        help="seconds given to each exact analysis of a general arm")
    parser.add_argument("--general", action="store_true",
                        help="only the general arms (one twist off pi/2, random geometry)")
    args = parser.parse_args()
    if args.general:
        general(args.time_limit)
        return
    print(f"{'arm':<22} {'exact, 1st':>10} {'total, 1st':>10} {'exact, 2nd':>10} "
          f"{'total, 2nd':>10}")
    for name in list(dhkin.shipped_robots()) + [str(p) for p in ARMS]:
        robot = dhkin.load_robot(name)
        first = analyse(robot)
        second = analyse(robot)
        label = Path(name).stem[:22]
        print(f"{label:<22} {first.seconds_exact:>9.3f}s {first.seconds:>9.3f}s "
              f"{second.seconds_exact:>9.3f}s {second.seconds:>9.3f}s"
              + (f"  search {first.search.singular} singular, {first.search.explained} "
                 "explained" if first.search else ""))
    for path in ARMS:
        if dhkin.load_robot(str(path)).n != 7:
            continue
        started = time.perf_counter()
        subprocess.run([sys.executable, "-m", "dhkin", "singularities", str(path), "--json"],
                       check=True, capture_output=True)
        print(f"CLI {path.stem:<22} {time.perf_counter() - started:>7.2f}s")
    started = time.perf_counter()
    worker = multiprocessing.Process(target=naive, args=("our",))
    worker.start()
    worker.join(args.naive_budget)
    if worker.is_alive():
        worker.terminate()
        worker.join()
        print(f"baseline: simplify(det(J)) of the base-frame OUR Jacobian did not finish in "
              f"{args.naive_budget:.0f} s (stopped)")
    else:
        print(f"baseline: simplify(det(J)) of the base-frame OUR Jacobian took "
              f"{time.perf_counter() - started:.1f} s")
    general(args.time_limit)


if __name__ == "__main__":
    main()
