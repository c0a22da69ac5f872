"""Textbook notation for the book's formulas: ``cos(theta1 + theta2)`` printed as ``c_{12}``.

Also the typesetting of numbers in sentences (:func:`power_latex`, :func:`sci_latex`) and
of the paper's printed expressions in the paper's own order (:func:`printed_latex`).

Readers of Siciliano et al. or Craig expect ``c_1``, ``s_{23}``; sympy prints
``\\cos{\\left(\\theta_{2} + \\theta_{3} \\right)}``. :func:`short_trig` swaps every sine and
cosine of a sum of joint variables (each with coefficient 1) for a symbol with that name
(the package's one printer of these names, :mod:`dhkin.singularities.notation`);
:func:`short_latex` prints the result. Only the printing changes: the expression is not
simplified or expanded.
"""

from __future__ import annotations

import math

import sympy as sp
from sympy.parsing.sympy_parser import parse_expr

from ..singularities.notation import abbreviate

__all__ = ["short_trig", "short_latex", "power_latex", "sci_latex", "printed_latex"]


def short_trig(expr, symbols):
    """``expr`` (sympy expression or Matrix) with ``sin``/``cos`` of sums of ``symbols``
    (the joint variables, joint 1 first) replaced by symbols ``s_{ij...}``/``c_{ij...}``:
    :func:`dhkin.singularities.notation.abbreviate`, the one printer of these names.

    >>> t1, t2 = sp.symbols("theta1 theta2")
    >>> short_trig(sp.sin(t1) + 2 * sp.cos(t1 + t2), [t1, t2])
    2*c_{12} + s_{1}
    """
    return abbreviate(expr, latex=True, symbols=list(symbols))


def short_latex(expr, symbols) -> str:
    """LaTeX of :func:`short_trig` of ``expr`` (no multiplication signs).

    >>> t1, t2 = sp.symbols("theta1 theta2")
    >>> short_latex(sp.Rational(1, 5) * sp.sin(t2), [t1, t2])
    '\\\\frac{s_{2}}{5}'
    """
    return sp.latex(short_trig(expr, symbols))


def power_latex(x: float) -> str:
    """The order of magnitude of ``x`` (nonzero) as LaTeX: the power of ten nearest to it
    on a log scale.

    >>> power_latex(3.2e-16), power_latex(8e-9), power_latex(1.0)
    ('10^{-15}', '10^{-8}', '10^{0}')
    """
    if x == 0 or not math.isfinite(x):
        raise ValueError(f"no order of magnitude for {x!r}")
    return f"10^{{{round(math.log10(abs(x)))}}}"


def sci_latex(x: float, digits: int = 1) -> str:
    """``x`` in scientific notation as LaTeX, ``digits`` digits after the point.

    >>> sci_latex(1.234e-4), sci_latex(-2.04e-9, 0), sci_latex(0.0)
    ('1.2 \\\\times 10^{-4}', '-2 \\\\times 10^{-9}', '0')
    """
    if x == 0:
        return "0"
    mantissa, exponent = f"{x:.{digits}e}".split("e")
    return f"{mantissa} \\times 10^{{{int(exponent)}}}"


def printed_latex(text: str, n: int = 6) -> str:
    """LaTeX of an expression the paper prints (a string of :mod:`dhkin.book.paper`), in the
    paper's own order and numbers: nothing is evaluated, simplified or reordered.

    >>> print(printed_latex("0.5*sin(t2 - 1.0*t3)"))
    0.5 \\sin{\\left(\\theta_{2} - 1.0 \\theta_{3} \\right)}
    """
    names = {f"t{k}": sp.Symbol(f"theta{k}") for k in range(1, n + 1)}
    expression = parse_expr(text.replace("^", "**"), local_dict=names, evaluate=False)
    return sp.latex(expression, order="none")
