"""DH tables rendered from robot files, for the book and for reports.

The book never retypes a DH table: it renders the robot file with :func:`dh_table`.
Values are the exact ones from the file, printed in LaTeX (``\\sqrt{0.55^2 + ...}``
becomes its exact simplified form); lengths in metres, angles in radians with the joint
limits also in degrees.
"""

from __future__ import annotations

import math
import re

import sympy as sp

from ..robot import Robot

__all__ = ["dh_table", "latex", "verdict_table"]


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
    for k, (joint, symbol) in enumerate(zip(robot.joints, robot.symbols, strict=True), 1):
        variable = sp.latex(symbol)
        offset = "" if joint.offset == 0 else f" + {latex(joint.offset)}"
        if joint.revolute:
            d, theta = f"${latex(joint.d)}$", f"${variable}{offset}$"
        else:
            d, theta = f"${variable}{offset}$", f"${latex(joint.theta)}$"
        lo, hi = robot.limits[k - 1]
        limits = (f"{math.degrees(lo):.1f} .. {math.degrees(hi):.1f}" if joint.revolute
                  else f"{lo:.3f} .. {hi:.3f} m")
        lines.append(f"| {k} | {joint.type} | ${latex(joint.a)}$ | ${latex(joint.alpha)}$ "
                     f"| {d} | {theta} | {limits} |")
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
