"""Save, or compare, what the CLI answers for every shipped and published arm.

A refactoring must not change answers. Run this before and after it:

    python tools/behaviour_snapshot.py save DIR      # writes DIR/<arm>.<command>.json
    python tools/behaviour_snapshot.py compare OLD NEW

``save`` runs, for each robot shipped in ``robots/`` and each published arm in
``tests/data/arms``: ``dhkin singularities ARM --json`` (and ``--task position`` for arms
whose default task is not square), ``dhkin distance ARM --at ... --json`` at three seeded
configurations and on a seeded 40-row path, and ``dhkin ik ARM --target-of ... --json`` at
three seeded configurations (arms without a closed form record the CLI's one-line error).
Wall-clock fields (``seconds``, ``seconds_exact``, ``elapsed``...) are dropped (two saves of
the same code then compare equal). ``compare`` prints every file
whose JSON differs (numbers compared to a relative 1e-9) and exits 1 if any does; a
snapshot saved before the JSON's schema version 2 is upgraded first (:func:`upgraded`).
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import sys
import tempfile
import zlib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TIMING_KEYS = {"seconds", "elapsed", "elapsed_s", "time", "time_s", "timings", "wall"}


def arms() -> dict[str, str]:
    """Arm label -> CLI argument (a shipped name or a file path)."""
    found = {p.stem: p.stem for p in sorted((ROOT / "robots").glob("*.yaml"))}
    found.update({f"published-{p.stem}": str(p)
                  for p in sorted((ROOT / "tests" / "data" / "arms").glob("*.yaml"))})
    return found


def run(argv: list[str]) -> object:
    """The parsed JSON the CLI prints, or ``{"error": line, "exit": code}``."""
    from dhkin.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as stop:
            code = stop.code
    if code not in (0, None):
        return {"error": err.getvalue().strip(), "exit": code}
    try:
        return json.loads(out.getvalue())
    except json.JSONDecodeError:
        return {"text": out.getvalue()}


def strip_timing(value):
    if isinstance(value, dict):
        return {k: strip_timing(v) for k, v in value.items()
                if k not in TIMING_KEYS and not k.startswith("seconds")}
    if isinstance(value, list):
        return [strip_timing(v) for v in value]
    return value


#: Keys the JSON gained in schema version 2 (issue 24): ``singularities`` adds
#: ``schema_version`` and ``factors[].solutions_exact`` (``solutions_rad`` became numbers);
#: ``distance`` adds ``task`` and ``notes``. A snapshot saved before them is upgraded.
SCHEMA_2_KEYS = {"schema_version", "solutions_exact", "task", "notes"}


def upgraded(old, new):
    """``old`` (a snapshot's JSON value) in the form of schema version 2, the keys it lacks
    taken from ``new``: the answers compare, not the schema."""
    if isinstance(old, dict) and isinstance(new, dict):
        old = dict(old)
        if "schema_version" not in old and "solutions_rad" in old:
            import sympy as sp

            old["solutions_rad"] = {k: [float(sp.sympify(x)) if isinstance(x, str) else x
                                        for x in xs] for k, xs in old["solutions_rad"].items()}
        for key in SCHEMA_2_KEYS & (set(new) - set(old)):
            old[key] = new[key]
        return {k: upgraded(v, new.get(k)) for k, v in old.items()}
    if isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        return [upgraded(a, b) for a, b in zip(old, new, strict=True)]
    return old


def save(folder: Path) -> None:
    from dhkin import load_robot

    folder.mkdir(parents=True, exist_ok=True)
    for label, arg in arms().items():
        robot = load_robot(arg)
        rng = np.random.default_rng(zlib.crc32(label.encode()))
        low, high = robot.limits[:, 0], robot.limits[:, 1]
        low, high = np.maximum(low, -np.pi), np.minimum(high, np.pi)
        configs = np.degrees(rng.uniform(low, high, (3, robot.n)))
        results = {"singularities": run(["singularities", arg, "--json"])}
        if isinstance(results["singularities"], dict) and "error" in results["singularities"]:
            results["singularities-position"] = run(
                ["singularities", arg, "--task", "position", "--json"])
        results["distance"] = [run(["distance", arg, "--at", *map(str, c), "--json"])
                               for c in configs]
        path = np.degrees(rng.uniform(low, high, (40, robot.n)))
        with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as handle:
            handle.write(",".join(robot.joint_names) + "\n")
            for row in path:
                handle.write(",".join(repr(float(v)) for v in row) + "\n")
        results["distance-path"] = run(["distance", arg, "--path", handle.name, "--json"])
        Path(handle.name).unlink()
        results["ik"] = [run(["ik", arg, "--target-of", *map(str, c), "--json"])
                         for c in configs]
        for command, value in results.items():
            (folder / f"{label}.{command}.json").write_text(
                json.dumps(strip_timing(value), indent=1, sort_keys=True) + "\n")
        print(label, flush=True)


def same(a, b, trail="") -> list[str]:
    if isinstance(a, dict) and isinstance(b, dict):
        out = [f"{trail}.{k}: only in one" for k in sorted(set(a) ^ set(b))]
        for k in sorted(set(a) & set(b)):
            out += same(a[k], b[k], f"{trail}.{k}")
        return out
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{trail}: length {len(a)} -> {len(b)}"]
        pairs = enumerate(zip(a, b, strict=True))
        return [d for i, (x, y) in pairs for d in same(x, y, f"{trail}[{i}]")]
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not (
            isinstance(a, bool) or isinstance(b, bool)):
        if math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-9) or (a != a and b != b):
            return []
        return [f"{trail}: {a!r} -> {b!r}"]
    return [] if a == b else [f"{trail}: {a!r} -> {b!r}"]


def compare(old: Path, new: Path) -> int:
    differing = 0
    for before in sorted(old.glob("*.json")):
        after = new / before.name
        if not after.exists():
            print(f"{before.name}: missing in {new}")
            differing += 1
            continue
        newer = strip_timing(json.loads(after.read_text()))
        diffs = same(upgraded(strip_timing(json.loads(before.read_text())), newer), newer)
        if diffs:
            differing += 1
            print(f"{before.name}: {len(diffs)} differences")
            for line in diffs[:12]:
                print("   ", line[:300])
    print(f"{differing} of {len(list(old.glob('*.json')))} files differ")
    return 1 if differing else 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "save":
        save(Path(sys.argv[2]))
    elif len(sys.argv) == 4 and sys.argv[1] == "compare":
        sys.exit(compare(Path(sys.argv[2]), Path(sys.argv[3])))
    else:
        sys.exit(__doc__)
