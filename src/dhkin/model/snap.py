"""Snapping float DH constants to the simple exact values they stand for.

Tables copied from datasheets and other toolboxes write ``alpha = 1.57079632679`` where
``pi/2`` is meant. Read exactly, that is a rational number whose cosine is not zero, and the
exact singularity analysis then sees a different arm: factors that belong apart merge, and
their zeros move. :func:`snapped_table` replaces every constant that lies within a relative
``1e-9`` (:data:`dhkin.tolerances.SNAP`) of a *simple* value by that value, and says which
ones it replaced:

* angles (``alpha``, the revolute offsets, the prismatic ``theta``, the tool and base
  angles): ``k pi / m`` for ``m`` in 1..12 and 16, 18, 24, 36 (so 15 deg, 30 deg, 45 deg,
  60 deg, 90 deg, ...);
* lengths and the entries of the tool and base transforms: 0 (within ``1e-9`` of the
  arm's length scale; of 1 for rotation entries), and ``+-sqrt(p)/q`` for ``p, q <= 12``
  (``1``, ``sqrt(2)/2``, ``sqrt(3)/2``, ...);
* every angle also snaps to 0 within ``1e-9`` rad.

A value that is already exact (an integer, a rational with a short decimal expansion as
written, or an expression such as ``pi/2``) is left alone unless it is within tolerance of a
simpler one and not equal to it; short decimals such as ``0.4318`` are far from every
candidate and stay as written.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import sympy as sp

from ..tolerances import SNAP
from .dh import DHTable

__all__ = ["Snap", "snap_angle", "snap_length", "snapped_table"]

_DENOMINATORS = tuple(range(1, 13)) + (16, 18, 24, 36)


@dataclass(frozen=True)
class Snap:
    """One replaced constant: where (``joint`` 1-based or None, ``field``), the value as
    written (``written``) and the exact value used (``value``)."""

    joint: int | None
    field: str
    written: sp.Expr
    value: sp.Expr

    def note(self) -> str:
        """One line saying what was written and what was read instead."""
        where = f"joint {self.joint} {self.field}" if self.joint else self.field
        return (f"{where} = {float(self.written)!r} was read as {sp.sstr(self.value)} "
                f"(within a relative {SNAP:g})")


def _close(x: float, y: float, scale: float) -> bool:
    return abs(x - y) <= SNAP * max(abs(y), scale)


def snap_angle(value: sp.Expr) -> sp.Expr:
    """``value`` (rad, exact) or the simple angle ``k pi / m`` it is within tolerance of.

    >>> snap_angle(sp.Rational(157079632679, 100000000000))
    pi/2
    >>> snap_angle(sp.Rational(1, 2))
    1/2
    """
    x = float(value)
    if _close(x, 0.0, 1.0):
        return sp.Integer(0)
    for m in _DENOMINATORS:
        k = round(x * m / math.pi)
        if k != 0 and _close(x, k * math.pi / m, 1.0):
            candidate = sp.Integer(k) * sp.pi / m
            return value if sp.simplify(candidate - value) == 0 else candidate
    return value


def snap_length(value: sp.Expr, scale: float = 1.0) -> sp.Expr:
    """``value`` (m, exact) or the simple length it is within tolerance of: 0 (relative to
    ``scale``, the arm's size), ``+-1`` or ``+-sqrt(p)/q`` for ``p, q <= 12``.

    >>> snap_length(sp.Rational(7071067811865, 10**13))
    sqrt(2)/2
    >>> snap_length(sp.Rational(4318, 10000))
    2159/5000
    """
    x = float(value)
    if _close(x, 0.0, scale):
        return sp.Integer(0)
    for q in range(1, 13):
        for p in range(1, 13):
            root = math.sqrt(p) / q
            if _close(abs(x), root, 0.0):
                candidate = sp.sign(x) * sp.sqrt(p) / q
                return value if sp.simplify(candidate - value) == 0 else candidate
    return value


def snapped_table(table: DHTable) -> tuple[DHTable, list[Snap]]:
    """The table with its float-like constants snapped (see the module docstring), and the
    list of what was replaced (empty when nothing was). Same class as ``table``."""
    snaps: list[Snap] = []
    scale = table.length_scale

    def check(joint, field, value, kind):
        if value is None:
            return None
        snapped = snap_angle(value) if kind == "angle" else snap_length(value, scale)
        if snapped is not value:
            snaps.append(Snap(joint, field, value, snapped))
        return snapped

    rows = []
    for k, joint in enumerate(table.joints, start=1):
        rows.append(replace(
            joint,
            a=check(k, "a", joint.a, "length"),
            alpha=check(k, "alpha", joint.alpha, "angle"),
            d=check(k, "d", joint.d, "length"),
            theta=check(k, "theta", joint.theta, "angle"),
            offset=check(k, "offset", joint.offset, "angle" if joint.revolute else "length"),
        ))
    transforms = {}
    for name in ("base", "tool"):
        matrix = getattr(table, name)
        snapped = matrix.copy()
        for i in range(3):
            for j in range(4):
                entry = matrix[i, j]
                if entry.is_number:
                    # rotation entries are plain numbers (scale 1), the translation metres
                    new = snap_length(entry, scale if j == 3 else 1.0)
                    if new is not entry:
                        snaps.append(Snap(None, f"{name}[{i}][{j}]", entry, new))
                        snapped[i, j] = new
        transforms[name] = snapped
    if not snaps:
        return table, []
    return replace(table, joints=tuple(rows), **transforms), snaps

