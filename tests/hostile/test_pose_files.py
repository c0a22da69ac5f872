"""Hostile pose files for ``dhkin ik ROBOT --pose FILE`` (issue 24, item 4).

Every bad pose file ends in one line on stderr naming ``--pose FILE``, status 2, nothing
on stdout.
"""

from __future__ import annotations

import json

import pytest

from dhkin.cli import MAX_POSE_BYTES, main

EYE = [[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]]


def with_entry(value):
    rows = [list(r) for r in EYE]
    rows[0][3] = value
    return rows


HOSTILE = {
    "huge integer": json.dumps(with_entry(0)).replace("0.5", "1" * 400, 1),
    "huge float": json.dumps(with_entry(0)).replace("0.5", "1e400", 1),
    "5000-digit integer": json.dumps(with_entry(0)).replace("0.5", "9" * 5000, 1),
    "NaN": json.dumps(with_entry(float("nan"))),
    "Infinity": json.dumps(with_entry(float("inf"))),
    "string entry": json.dumps(with_entry("1")),
    "null entry": json.dumps(with_entry(None)),
    "nested": json.dumps([EYE]),
    "3x3": json.dumps([r[:3] for r in EYE[:3]]),
    "ragged": json.dumps(EYE[:3] + [[0, 0, 1]]),
    "empty list": "[]",
    "empty file": "",
    "not JSON": "{{{",
    "deep": "[" * 100000 + "]" * 100000,
    "number": "1",
    "dict without transform": json.dumps({"x": EYE}),
    "booleans": json.dumps([[True] * 4] * 4),
    "not rigid": json.dumps([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
    "bad last row": json.dumps(EYE[:3] + [[0, 0, 0, 2]]),
    "reflection": json.dumps([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
    "too large": " " * (MAX_POSE_BYTES + 1) + json.dumps(EYE),
}


@pytest.mark.parametrize("name", list(HOSTILE))
def test_hostile_pose_file(tmp_path, refused, name):
    path = tmp_path / "pose.json"
    path.write_text(HOSTILE[name])
    err = refused("ik", "puma560", "--pose", str(path))
    assert f"--pose {path}" in err or "rigid" in err, err


def test_pose_file_with_a_400_digit_integer(tmp_path, refused):
    """Item 4: an OverflowError traceback."""
    path = tmp_path / "p.json"
    path.write_text(HOSTILE["huge integer"])
    assert "too large" in refused("ik", "puma560", "--pose", str(path))


def test_pose_file_that_is_not_utf8_or_missing(tmp_path, refused):
    path = tmp_path / "p.json"
    path.write_bytes(b"\xff\xfe[")
    for target in (path, tmp_path / "missing.json", tmp_path, tmp_path / ("a" * 300)):
        assert "--pose" in refused("ik", "puma560", "--pose", str(target))


def test_fk_json_output_is_a_pose_file(tmp_path, capsys):
    assert main(["fk", "puma560", "--at", "10", "20", "30", "40", "50", "60", "--json"]) == 0
    path = tmp_path / "pose.json"
    path.write_text(capsys.readouterr().out)
    assert main(["ik", "puma560", "--pose", str(path)]) == 0
    assert "solution" in capsys.readouterr().out
