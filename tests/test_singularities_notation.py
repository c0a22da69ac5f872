"""dhkin.singularities.notation: the one printer of c23, s_{234}, a_{2}; the book's
``short_trig`` and the CLI's ``abbreviated`` use the same rule (they were two copies)."""

from __future__ import annotations

import sympy as sp

from dhkin.book.notation import short_latex, short_trig
from dhkin.singularities.notation import abbreviate, abbreviated, abbreviation, symbol_name

THETA = sp.symbols("theta1:12")


def test_book_and_cli_name_the_same_sums():
    t1, t2, t3, t4 = THETA[:4]
    a2 = sp.Symbol("a2", positive=True)
    expr = a2 * sp.cos(t2 + t3) - sp.sin(t2 + t3 + t4) + sp.cos(t1 - t2)
    book = short_trig(expr, THETA)
    assert book == abbreviate(expr, latex=True)
    assert str(book) == "a2*c_{23} - s_{234} + cos(theta1 - theta2)"
    assert abbreviated(expr) == "a2 c23 + cos(theta1 - theta2) - s234"
    assert short_latex(sp.sin(t2 + t3), THETA) == "s_{23}"


def test_sums_with_two_digit_joints_are_not_abbreviated():
    """``c_{110}`` would not say which joints: both printers leave such a sum alone (the
    book's copy used to print it), and a single angle is always abbreviated."""
    t1, t10 = THETA[0], THETA[9]
    assert abbreviation(sp.cos(t1 + t10)) is None
    assert short_trig(sp.cos(t1 + t10), THETA) == sp.cos(t1 + t10)
    assert short_trig(sp.sin(t10), THETA) == sp.Symbol("s_{10}")


def test_joint_numbers_from_the_symbol_list():
    """With a list of joint symbols the number is the position in it, whatever the name."""
    x, y = sp.symbols("x y")
    assert abbreviate(sp.cos(x + y), latex=True, symbols=[x, y]) == sp.Symbol("c_{12}")
    assert abbreviation(sp.cos(x + y)) is None


def test_symbol_names():
    assert symbol_name(sp.Symbol("d5"), latex=True) == "d_{5}"
    assert symbol_name(sp.Symbol("theta3"), latex=True) == r"\theta_{3}"
    assert symbol_name(sp.Symbol("a2")) == "a2"
