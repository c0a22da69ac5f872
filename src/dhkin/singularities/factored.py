r"""det J as blocks and factors: the one home of the wrist-block factorisation.

The numeric analysis (:func:`dhkin.singularities.analyse`) and its repetition in DH symbols
(:mod:`dhkin.singularities.parameters`) factor the same matrices, chosen here:

* as many task rows as joints: the determinant of the task rows of J
  (:func:`~dhkin.singularities.exact.task_jacobian`), or, for a spherical wrist and all six
  rows, the blocks ``det J11`` and ``det J22`` at the wrist centre
  (:func:`~dhkin.singularities.exact.wrist_blocks`; ``det J = det J11 det J22``);
* otherwise the maximal minors of the task rows (:func:`minor_index_sets`).

Each determinant is factored (:func:`~dhkin.singularities.exact.factor_polynomial`) and each
factor written in a normal form chosen by the caller (``normalise``: the numeric analysis'
:func:`~dhkin.singularities.exact.canonical_form`, largest coefficient +1; the symbolic
one's positive Fourier form); the scales taken out go into the constant of their block.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import sympy as sp

from ..robot import Robot
from .exact import ExactConstants, factor_polynomial, task_jacobian, wrist_blocks
from .trigpoly import TrigVariables

__all__ = ["minor_index_sets", "determinant_pieces", "NormalisedFactor", "FactoredDeterminant",
           "factored_determinant"]


def minor_index_sets(rows: int, joints: int) -> list[tuple[tuple[int, ...], tuple[int, ...]]]:
    """The ``(kept rows, kept columns)`` of every maximal minor of an ``rows x joints``
    matrix (positions 0-based within the task rows and the joints), in the order of the
    left-out columns (or rows) ``(0,), (1,), ...``.

    >>> minor_index_sets(2, 3)
    [((0, 1), (1, 2)), ((0, 1), (0, 2)), ((0, 1), (0, 1))]
    """
    size = min(rows, joints)
    all_rows, all_columns = tuple(range(rows)), tuple(range(joints))
    if joints >= rows:
        return [(all_rows, tuple(c for c in all_columns if c not in out))
                for out in itertools.combinations(all_columns, joints - size)]
    return [(tuple(r for r in all_rows if r not in out), all_columns)
            for out in itertools.combinations(all_rows, rows - size)]


def determinant_pieces(robot: Robot, rows: tuple[int, ...], variables: TrigVariables,
                       constants: ExactConstants, decouple: bool) -> dict[str | None, sp.Matrix]:
    """The square matrices whose determinants multiply to the determinant of the task rows
    ``rows`` (0..5, as many as joints): ``{"det_J11": J11, "det_J22": J22}`` when
    ``decouple`` (a spherical wrist and all six rows), else ``{None: J_task}``.

    >>> from dhkin import load_robot
    >>> wam = load_robot("wam6")
    >>> pieces = determinant_pieces(wam, tuple(range(6)), TrigVariables.of(wam),
    ...                             ExactConstants(), decouple=True)
    >>> {name: matrix.shape for name, matrix in pieces.items()}
    {'det_J11': (3, 3), 'det_J22': (3, 3)}
    """
    if decouple:
        j11, j22 = wrist_blocks(robot, variables, constants)
        return {"det_J11": j11, "det_J22": j22}
    return {None: task_jacobian(robot, rows, variables, constants)}


@dataclass(frozen=True)
class NormalisedFactor:
    """One factor of a determinant: ``form`` (the caller's normal form), ``multiplicity``,
    ``block`` (``"J11"``, ``"J22"`` or None) and ``polynomial``, the same function as a
    polynomial in ``c_k, s_k`` (constants restored, divided by the scale taken out)."""

    form: sp.Expr
    multiplicity: int
    block: str | None
    polynomial: sp.Expr


@dataclass(frozen=True)
class FactoredDeterminant:
    """A determinant as ``constant * prod(f.form ** f.multiplicity for f in factors)``;
    ``blocks`` maps ``"det_J11"``, ``"det_J22"`` to their own such products when J
    decouples (else None). ``constant`` is the plain product of the blocks' constants (the
    caller simplifies it)."""

    constant: sp.Expr
    factors: tuple[NormalisedFactor, ...]
    blocks: dict[str, sp.Expr] | None


def factored_determinant(determinants: dict[str | None, sp.Expr | sp.Poly],
                         variables: TrigVariables, constants: ExactConstants,
                         normalise: Callable[[sp.Expr], tuple[sp.Expr, sp.Expr]],
                         simplify: Callable[[sp.Expr], sp.Expr] = lambda c: c
                         ) -> FactoredDeterminant:
    """Factor the determinants of :func:`determinant_pieces` (same keys; each from
    :func:`~dhkin.singularities.exact.exact_determinant`). ``normalise(polynomial)`` gives
    ``(form, scale)`` with ``polynomial == scale * form``; each block's constant (its
    factorisation's constant times the scales) is passed through ``simplify``.

    >>> c3, s3 = sp.symbols("c3 s3")
    >>> variables = TrigVariables((sp.Symbol("theta3"),), (c3,), (s3,))
    >>> constants = ExactConstants()
    >>> result = factored_determinant({None: 2 * s3}, variables, constants,
    ...                               lambda p: (p, sp.Integer(1)))
    >>> result.constant, [(f.form, f.multiplicity) for f in result.factors]
    (2, [(s3, 1)])
    """
    constant, factors, blocks = sp.Integer(1), [], {}
    for name, value in determinants.items():
        c, raw = factor_polynomial(value, variables, constants)
        block = name.replace("det_", "") if name else None
        built, scale_total = [], sp.Integer(1)
        for polynomial, multiplicity in raw:
            form, scale = normalise(polynomial)
            scale_total *= scale ** multiplicity
            built.append(NormalisedFactor(form, int(multiplicity), block,
                                          constants.restore(polynomial) / scale))
        block_constant = simplify(c * scale_total)
        constant *= block_constant
        factors += built
        if name:
            blocks[name] = sp.Mul(block_constant, *[f.form ** f.multiplicity for f in built])
    return FactoredDeterminant(constant, tuple(factors), blocks or None)
