r"""The textbook notation of the DH symbols: ``c23`` for ``cos(theta2 + theta3)``, ``a_{2}``.

One printer for the whole package: the CLI's ``--symbolic-parameters`` lines, the
singularities JSON (``abbreviated``) and the book's formulas (:mod:`dhkin.book.notation`
re-uses :func:`abbreviate`).

* :func:`abbreviate` swaps every ``cos``/``sin`` of a sum of distinct joint angles (each
  with coefficient 1) for a symbol: ``c23``, ``s234`` (LaTeX ``c_{23}``, ``s_{234}``). The
  joint numbers come from the names ``theta1, theta2, ...``, or from the position in a given
  list of joint symbols (joint 1 first). A sum is left alone when a joint number has two
  digits (``c_{110}`` would not say which joints); a single angle is always abbreviated
  (``s_{10}``).
* :func:`abbreviated` prints a product of factors the textbook way: sign, rational
  constant, lengths (``a2``, ``d5``) and one-term factors, then sums in parentheses, each
  with its first printed term positive.
* :func:`symbol_name` prints one symbol: ``theta2`` as ``\theta_{2}``, ``a2`` as ``a_{2}``
  in LaTeX, unchanged in text.

Only the printing changes: nothing is simplified, expanded or reordered beyond what sympy
does on its own.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

__all__ = ["abbreviation", "abbreviate", "abbreviated", "symbol_name", "is_length",
           "number_word"]

_NUMBER_WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven"}


def number_word(n: int) -> str:
    """``3`` -> ``"three"`` (one to seven; larger numbers as digits), for the sentences of
    the notes and the report.

    >>> number_word(6), number_word(12)
    ('six', '12')
    """
    return _NUMBER_WORDS.get(n, str(n))


def _joint_number(term: sp.Expr, index: dict | None) -> int | None:
    """The 1-based joint number of ``term`` (a joint symbol), or None."""
    if index is not None:
        return index.get(term)
    name = str(term)
    if term.is_Symbol and name.startswith("theta") and name[5:].isdigit():
        return int(name[5:])
    return None


def abbreviation(atom: sp.Expr, latex: bool = False,
                 symbols: Sequence[sp.Symbol] | None = None) -> sp.Symbol | None:
    """The symbol ``c23`` for ``cos(theta2 + theta3)`` (``c_{23}`` with ``latex``), or None
    when the argument of ``atom`` (a ``cos`` or ``sin``) is not a sum of distinct joint
    angles with coefficient 1. ``symbols`` lists the joint symbols, joint 1 first (default:
    the joint number is read from the name ``thetaK``).

    >>> t2, t3 = sp.symbols("theta2 theta3")
    >>> abbreviation(sp.cos(t2 + t3)), abbreviation(sp.sin(t3), latex=True)
    (c23, s_{3})
    >>> abbreviation(sp.cos(t2 - t3)) is None
    True
    """
    index = None if symbols is None else {s: k for k, s in enumerate(symbols, 1)}
    numbers = [_joint_number(term, index) for term in sp.Add.make_args(sp.expand(atom.args[0]))]
    if None in numbers or len(set(numbers)) != len(numbers):
        return None
    if len(numbers) > 1 and max(numbers) > 9:
        return None
    letter = "c" if atom.func is sp.cos else "s"
    digits = "".join(str(k) for k in sorted(numbers))
    return sp.Symbol(f"{letter}_{{{digits}}}" if latex else f"{letter}{digits}")


def abbreviate(expression, latex: bool = False, symbols: Sequence[sp.Symbol] | None = None):
    """``expression`` (a sympy expression or Matrix) with every ``cos``/``sin`` that has an
    :func:`abbreviation` replaced by it.

    >>> t1, t2 = sp.symbols("theta1 theta2")
    >>> abbreviate(sp.sin(t1) + 2 * sp.cos(t1 + t2), latex=True)
    2*c_{12} + s_{1}
    """
    table = {}
    for atom in sp.sympify(expression).atoms(sp.cos, sp.sin):
        short = abbreviation(atom, latex, symbols)
        if short is not None:
            table[atom] = short
    return expression.xreplace(table)


def is_length(symbol) -> bool:
    """Whether ``symbol`` is a DH length symbol ``aK`` or ``dK``."""
    name = str(symbol)
    return bool(symbol.is_Symbol and name[:1] in "ad" and name[1:].isdigit())


def symbol_name(symbol, latex: bool = False) -> str:
    r"""The printed name of one symbol: ``\theta_{2}``, ``a_{2}``, ``d_{5}`` in LaTeX (sympy's
    LaTeX for any other symbol), the plain name in text.

    >>> symbol_name(sp.Symbol("a2"), latex=True), symbol_name(sp.Symbol("theta3"), True)
    ('a_{2}', '\\theta_{3}')
    """
    name = str(symbol)
    if not latex:
        return name
    if name.startswith("theta"):
        return f"\\theta_{{{name[5:]}}}"
    if is_length(symbol):
        return f"{name[0]}_{{{name[1:]}}}"
    return sp.latex(symbol)


def _monomial(term: sp.Expr, latex: bool) -> tuple[int, str]:
    """``(sign, text)`` of one product: number, then lengths, then the rest."""
    number, rest = term.as_coeff_Mul()
    sign = -1 if number < 0 else 1
    number = abs(number)
    parts = sp.Mul.make_args(rest) if rest != 1 else ()
    lengths = sorted((p for p in parts if is_length(p.as_base_exp()[0])), key=str)
    others = sorted((p for p in parts if not is_length(p.as_base_exp()[0])),
                    key=sp.default_sort_key)
    words = []
    if number != 1 or not parts:
        words.append(sp.latex(number) if latex else sp.sstr(number))
    for part in lengths + others:
        base, exponent = part.as_base_exp()
        if base.is_Symbol:
            text = symbol_name(base, latex)
        elif latex:
            text = sp.latex(base, symbol_names={s: symbol_name(s, True)
                                                for s in base.free_symbols})
        else:
            text = sp.sstr(base)
        if exponent != 1:
            text += f"^{{{exponent}}}" if latex else f"^{exponent}"
        words.append(text)
    return sign, " ".join(words)


def _sum_text(expression: sp.Expr, latex: bool) -> tuple[int, str]:
    """``(sign, text)`` of a sum, its first printed term made positive."""
    terms = [_monomial(t, latex) for t in sp.Add.make_args(expression)]
    terms.sort(key=lambda st: (st[1][:1] not in "ad", st[1]))
    sign = terms[0][0]
    text = terms[0][1]
    for term_sign, term in terms[1:]:
        text += (" + " if term_sign == sign else " - ") + term
    return sign, text


def abbreviated(expression: sp.Expr, latex: bool = False) -> str:
    r"""A product of factors printed the textbook way: sign, rational constant, lengths and
    one-term factors, then sums in parentheses (each with its first term positive);
    ``cos(theta2 + theta3)`` as ``c23``.

    >>> theta2, theta3, theta4 = sp.symbols("theta2 theta3 theta4")
    >>> a2, a3, d5 = sp.symbols("a2 a3 d5", positive=True)
    >>> f = (a2 * sp.cos(theta2) + a3 * sp.cos(theta2 + theta3)
    ...      - d5 * sp.sin(theta2 + theta3 + theta4))
    >>> abbreviated(a2 * a3 * sp.sin(theta3) * f)
    'a2 a3 s3 (a2 c2 + a3 c23 - d5 s234)'
    >>> abbreviated(-a2 * a3 * sp.sin(theta3) * f, latex=True)
    '-a_{2} a_{3} s_{3} \\left(a_{2} c_{2} + a_{3} c_{23} - d_{5} s_{234}\\right)'
    """
    expression = abbreviate(expression, latex)
    if isinstance(expression, sp.Add):
        sign, text = _sum_text(expression, latex)
        return text if sign > 0 else f"-({text})"
    number, rest = expression.as_coeff_Mul()
    sign = -1 if number < 0 else 1
    singles, sums = [], []
    for part in (sp.Mul.make_args(rest) if rest != 1 else ()):
        base = part.as_base_exp()[0]
        (sums if isinstance(base, sp.Add) else singles).append(part)
    words = []
    if singles or abs(number) != 1:
        words.append(_monomial(abs(number) * sp.Mul(*singles), latex)[1])
    for part in sorted(sums, key=lambda p: sp.count_ops(p)):
        base, exponent = part.as_base_exp()
        part_sign, inner = _sum_text(base, latex)
        if part_sign < 0 and exponent % 2:
            sign = -sign
        wrapped = f"\\left({inner}\\right)" if latex else f"({inner})"
        if exponent != 1:
            wrapped += f"^{{{exponent}}}" if latex else f"^{exponent}"
        words.append(wrapped)
    text = " ".join(words) if words else "1"
    return f"-{text}" if sign < 0 else text
