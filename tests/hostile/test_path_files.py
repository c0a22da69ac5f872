"""Hostile path files for ``dhkin distance ROBOT --path FILE`` (issue 24, item 8).

Every bad path file ends in one :class:`~dhkin.model.paths.PathFileError` line naming the
file (and the row when there is one); CLI status 2, nothing on stdout.
"""

from __future__ import annotations

import numpy as np
import pytest

from dhkin.cli import main
from dhkin.model.paths import PathFileError, read_path


def write(tmp_path, text: str, encoding: str = "utf-8"):
    path = tmp_path / "path.csv"
    path.write_text(text, encoding=encoding)
    return path


def test_bom_without_header(tmp_path):
    """Item 8: "'\\ufeff0' is not a number"."""
    path = write(tmp_path, "0,10\n20,30\n", encoding="utf-8-sig")
    assert read_path(str(path), 2).tolist() == [[0, 10], [20, 30]]


def test_bom_with_header(tmp_path):
    path = write(tmp_path, "q1,q2\n0,10\n", encoding="utf-8-sig")
    assert read_path(str(path), 2).tolist() == [[0, 10]]


def test_single_row_with_semicolons_is_not_a_header(tmp_path):
    """Item 8: a single row '0;0;0' was taken as a header: "no configurations"."""
    path = write(tmp_path, "0;0;0\n")
    with pytest.raises(PathFileError, match=r"row 0 .*commas") as caught:
        read_path(str(path), 3)
    assert "no configurations" not in str(caught.value)


def test_header_only_has_no_configurations(tmp_path):
    with pytest.raises(PathFileError, match="no configurations"):
        read_path(str(write(tmp_path, "q1,q2,q3\n")), 3)


HOSTILE = {
    "empty": "",
    "blank lines": "\n\n \n",
    "header only": "a,b\n",
    "semicolons": "0;0\n1;1\n",
    "wrong columns": "0,0,0\n",
    "NaN": "0,nan\n",
    "inf": "0,inf\n",
    "huge": "0,1e999\n",
    "words": "0,0\nx,y\n",
    "quote": '0,"0\n',
    "NUL": "0,\x000\n",
    "two headers": "a,b\nc,d\n0,0\n",
}


@pytest.mark.parametrize("name", list(HOSTILE))
def test_hostile_path_file(tmp_path, refused, name):
    path = write(tmp_path, HOSTILE[name])
    assert str(path) in refused("distance", "planar2r", "--path", str(path))


def test_not_utf8_missing_folder_too_long(tmp_path, refused):
    bad = tmp_path / "bad.csv"
    bad.write_bytes(b"\xff0,0\n")
    for target in (bad, tmp_path / "missing.csv", tmp_path, tmp_path / ("a" * 300)):
        refused("distance", "planar2r", "--path", str(target))


def test_a_good_path_with_a_bom_runs(tmp_path, capsys):
    path = write(tmp_path, "30,10\n30,1\n", encoding="utf-8-sig")
    assert main(["distance", "planar2r", "--path", str(path), "--json"]) == 0
    assert '"rows": 2' in capsys.readouterr().out
    assert np.isfinite(read_path(str(path), 2)).all()
