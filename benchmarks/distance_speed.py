"""How long do the symbolic-parameter analysis and the distance to singularity take?

Run:  .venv/bin/python benchmarks/distance_speed.py [--rows 100000]

For each shipped arm: the seconds of ``analyse(robot, parameters="symbolic")`` (the
numeric analysis, then the symbolic repetition of its exact part: ``seconds_symbolic``)
and its ``cancelled`` list. For each 6-joint arm: the seconds of
``path_distances`` on a random path of ``--rows`` configurations (the analysis and the
compilation are cached per table object, :func:`dhkin.model.cache.per_table`, and done
before the clock starts), against the baseline in
the same process: the same function called row by row on 500 rows, scaled to ``--rows``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import dhkin
from dhkin.singularities import analyse
from dhkin.singularities.proximity import distance, distance_model, path_distances

SIX_JOINT = ["our", "ur5", "puma560", "wam6", "wam6_listing"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", type=int, default=100_000)
    parser.add_argument("--skip-wam7", action="store_true")
    args = parser.parse_args()
    print(f"{'arm':<14} {'numeric':>8} {'symbolic':>9}  cancelled")
    for name in dhkin.shipped_robots():
        robot = dhkin.load_robot(name)
        if robot.n not in (6, 7) or (args.skip_wam7 and robot.n == 7):
            continue
        started = time.perf_counter()
        result = analyse(robot, parameters="symbolic")
        total = time.perf_counter() - started
        print(f"{name:<14} {total - result.symbolic.seconds:>7.2f}s "
              f"{result.symbolic.seconds:>8.2f}s  {list(result.symbolic.cancelled)}")
    print(f"\n{'arm':<14} {'path of ' + str(args.rows):>16} {'row by row (scaled)':>20}")
    rng = np.random.default_rng(0)
    for name in SIX_JOINT:
        robot = dhkin.load_robot(name)
        distance_model(robot)
        path = rng.uniform(-np.pi, np.pi, (args.rows, robot.n))
        started = time.perf_counter()
        path_distances(robot, path)
        vectorised = time.perf_counter() - started
        started = time.perf_counter()
        for q in path[:500]:
            distance(robot, q, check=False)
        per_row = (time.perf_counter() - started) * args.rows / 500
        print(f"{name:<14} {vectorised:>15.2f}s {per_row:>19.1f}s")


if __name__ == "__main__":
    main()
