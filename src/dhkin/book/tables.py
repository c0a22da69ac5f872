"""DH tables rendered from robot files, for the book and for reports.

The book never retypes a DH table: it renders the robot file with :func:`dh_table`.
Values are the exact ones from the file, printed in LaTeX (``\\sqrt{0.55^2 + ...}``
becomes its exact simplified form); lengths in metres, angles in radians with the joint
limits also in degrees. :func:`dh_rows` is the one place where a table's rows become text
cells: :func:`dh_table` prints them in LaTeX for the book, ``dhkin show`` as plain text.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from ..robot import Robot

__all__ = ["DHRow", "dh_rows", "dh_table", "latex", "verdict_table"]


def latex(value: sp.Expr | None) -> str:
    """A short LaTeX form of an exact value (decimals shown as decimals where exact)."""
    if value is None:
        return ""
    value = sp.sympify(value)
    if value.is_Rational:
        q = int(value.q)
        digits = 0
        while q % 10 == 0 or q % 2 == 0 or q % 5 == 0:
            q //= 2 if q % 2 == 0 else 5
            digits += 1
        if q == 1:  # a terminating decimal: print it exactly as one
            text = f"{sp.Float(value, 30):.{max(digits, 1)}f}".rstrip("0").rstrip(".")
            return "0" if text in ("-0", "") else text
    return sp.latex(value)


@dataclass(frozen=True)
class DHRow:
    """One joint's row of a DH table, every cell as text.

    ``number`` is the joint's 1-based number; ``a`` (m), ``alpha`` (rad), ``d`` (m) and
    ``theta`` (rad) are the row's parameters, where the joint variable's cell (``theta`` of
    a revolute joint, ``d`` of a prismatic one) holds the variable's symbol and ``offset``
    the constant added to it; ``limits`` are degrees (``"-170.0 .. 170.0"``) for a revolute
    joint and metres (``"0.000 .. 0.500 m"``) for a prismatic one. For the modified
    convention ``a`` and ``alpha`` are ``a_{i-1}`` and ``alpha_{i-1}``.
    """

    number: int
    type: str
    a: str
    alpha: str
    d: str
    theta: str
    offset: str
    limits: str
    revolute: bool
    offset_is_zero: bool


def dh_rows(robot: Robot, value: Callable[[sp.Expr | None], str],
            symbol: Callable[[sp.Symbol], str] = str) -> list[DHRow]:
    """The rows of ``robot``'s DH table, one :class:`DHRow` per joint.

    ``value`` prints an exact value of the file (or ``None``, the missing cell of a joint
    variable), ``symbol`` the joint variable's symbol.

    >>> from dhkin import load_robot
    >>> row = dh_rows(load_robot("planar2r"), sp.sstr)[1]
    >>> row.a, row.theta, row.limits
    ('2/5', 'theta2', '-180.0 .. 180.0')
    """
    rows = []
    for k, (joint, variable) in enumerate(zip(robot.joints, robot.symbols, strict=True), 1):
        lo, hi = robot.limits[k - 1]
        if joint.revolute:
            d, theta = value(joint.d), symbol(variable)
            limits = f"{math.degrees(lo):.1f} .. {math.degrees(hi):.1f}"
        else:
            d, theta = symbol(variable), value(joint.theta)
            limits = f"{lo:.3f} .. {hi:.3f} m"
        rows.append(DHRow(k, joint.type, value(joint.a), value(joint.alpha), d, theta,
                          value(joint.offset), limits, joint.revolute, joint.offset == 0))
    return rows


def dh_table(robot: Robot) -> str:
    """The DH table of ``robot`` as a Markdown table (with ``$...$`` maths).

    Columns: joint, type, ``a`` (m), ``alpha`` (rad), ``d`` (m), ``theta`` (rad), limits
    (deg). For the modified convention the header says ``a_{i-1}``, ``alpha_{i-1}``.
    """
    modified = robot.convention == "modified"
    a_name, alpha_name = (r"a_{i-1}", r"\alpha_{i-1}") if modified else ("a_i", r"\alpha_i")
    header = (f"| $i$ | type | ${a_name}$ (m) | ${alpha_name}$ (rad) | $d_i$ (m) "
              r"| $\theta_i$ (rad) | limits (deg) |")
    lines = [header, "|---|---|---|---|---|---|---|"]
    for row in dh_rows(robot, latex, sp.latex):
        offset = "" if row.offset_is_zero else f" + {row.offset}"
        d, theta = ((f"${row.d}$", f"${row.theta}{offset}$") if row.revolute
                    else (f"${row.d}{offset}$", f"${row.theta}$"))
        lines.append(f"| {row.number} | {row.type} | ${row.a}$ | ${row.alpha}$ "
                     f"| {d} | {theta} | {row.limits} |")
    return "\n".join(lines)


# A $...$ span of a table cell: its "|" is written \vert, since a bare one would end the cell.
_MATH = re.compile(r"(\$[^$]+\$)")


def verdict_table(rows: list[dict]) -> str:
    """A Markdown table of claims checked against dhkin.

    Each row is a dict with ``claim`` (what the source says), ``dhkin`` (what the package
    computes), ``verdict`` (``"holds"`` or ``"differs"``, or a short qualified verdict) and
    optionally ``why``. The cells are MyST Markdown whose maths the caller writes in
    ``$...$`` (LaTeX from sympy, :func:`latex` or
    :func:`dhkin.book.notation.short_latex`); nothing is converted. Inside maths a ``|`` is
    written ``\\vert``, outside it is escaped, so that no pipe ends a cell early.
    """
    def cell(text) -> str:
        parts = _MATH.split(" ".join(str(text).split()))
        return "".join(part.replace("|", "\\vert ") if k % 2 else part.replace("|", "\\|")
                       for k, part in enumerate(parts))

    lines = ["| # | the paper says | dhkin computes | verdict | why |",
             "|---|---|---|---|---|"]
    for number, row in enumerate(rows, 1):
        verdict = cell(row["verdict"])
        mark = f"**{verdict}**" if verdict.startswith("differs") else verdict
        lines.append(f"| {number} | {cell(row['claim'])} | {cell(row['dhkin'])} | {mark} "
                     f"| {cell(row.get('why', ''))} |")
    return "\n".join(lines)
