"""Path files: joint configurations, one per row of a CSV file, read with a size limit.

``dhkin distance ROBOT --path FILE`` reads its path with :func:`read_path` (through
:func:`dhkin.model.files.read_bounded`). Values are degrees as written in the file; the
caller converts. Every problem is one :class:`PathFileError` line naming the file, the
row (counted from 0, a header not counted) with its line number, and the problem.
"""

from __future__ import annotations

import csv
import io

import numpy as np

from .files import InputFileError, read_bounded

__all__ = ["PathFileError", "read_path", "MAX_PATH_BYTES"]

#: Largest path file (CSV) ``dhkin distance --path`` reads: 64 MiB (about a million rows).
MAX_PATH_BYTES = 64 << 20


class PathFileError(ValueError):
    """A path file that cannot be used; the message is one line naming file, row, problem."""


def read_path(path: str, n: int, limit: int = MAX_PATH_BYTES) -> np.ndarray:
    """The configurations of a CSV path file, (N, n) in **degrees** as written.

    One configuration per row, ``n`` numbers separated by commas; a first row with no
    number and some letter is a header and skipped; a UTF-8 byte-order mark is ignored;
    rows are counted from 0 after the header. Raises :class:`PathFileError`
    (one line naming the file, the row and the problem) for a file that is missing, larger
    than ``limit`` bytes, not UTF-8, not CSV of numbers, has the wrong number of columns,
    NaN or inf, or no rows.
    """
    try:
        text = read_bounded(path, limit).decode("utf-8-sig")  # a byte-order mark is dropped
    except InputFileError as error:
        raise PathFileError(f"{path}: {error.reason}") from None
    except UnicodeDecodeError:
        raise PathFileError(f"{path}: not UTF-8 text") from None
    try:
        reader = csv.reader(io.StringIO(text), strict=True)
        rows = [(line, r) for line, r in enumerate(reader, start=1)
                if r and any(c.strip() for c in r)]
    except csv.Error as error:
        raise PathFileError(f"{path}: not CSV ({error})") from None
    if rows and _is_header(rows[0][1]):
        rows = rows[1:]
    if not rows:
        raise PathFileError(f"{path}: no configurations (one row of {n} joint angles in "
                            "degrees per configuration)")
    values = np.empty((len(rows), n))
    for i, (line, row) in enumerate(rows):
        where = f"{path}: row {i} (line {line})"
        if len(row) != n:
            other = next((s for s in ";\t|" if any(s in c for c in row)), None)
            hint = f"; columns are separated by commas, this row has {other!r}" if other else ""
            raise PathFileError(f"{where}: {len(row)} column{'s' * (len(row) != 1)}, expected "
                                f"{n} (one joint angle in degrees per column{hint})")
        bad = [c for c in row if not _is_number(c)]
        if bad:
            raise PathFileError(f"{where}: {bad[0].strip()!r} is not a number")
        values[i] = [float(c) for c in row]
        if not np.all(np.isfinite(values[i])):
            raise PathFileError(f"{where}: NaN or infinite value")
    return values


def _is_header(row: list[str]) -> bool:
    """Whether a first row is a header: no cell is a number and some cell has a letter (so
    that ``0;0;0``, a row with the wrong separator, is reported as a row)."""
    return (not any(_is_number(c) for c in row)
            and any(ch.isalpha() for c in row for ch in c))


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
