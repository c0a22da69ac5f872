"""Small helpers for the sentences of the singularity chapters (WAM and OUR).

The chapters print their results in sentences built from computed values
(``IPython.display.Markdown``); these helpers typeset such values, and hold the one figure
of the paper's prose that the chapters quote and :mod:`dhkin.book.paper` does not carry.
"""

from __future__ import annotations

import math

import sympy as sp
from sympy.parsing.sympy_parser import parse_expr

__all__ = ["PAPER_ARM_SINGULARITY_DEG", "power_latex", "printed_latex", "sci_latex"]

#: Section VI.A.1: "This angle is approximately theta_3 = 326°", the paper's conclusion from
#: Table 4 about the WAM's arm singularity (degrees). ``tests/test_singular_prose.py`` finds
#: this sentence in the paper's text.
PAPER_ARM_SINGULARITY_DEG = 326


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
