"""dhkin.book.tables: the verdict table shows its cells as written, with pipes guarded."""

from __future__ import annotations

from dhkin.book.tables import verdict_table


def test_verdict_table_keeps_maths_and_guards_pipes():
    table = verdict_table([{"claim": "Table 4: $|\\det J_{11}| < 10^{-6}$", "verdict": "differs",
                            "dhkin": "a | b", "why": "$J_{12} = 0$"}])
    row = table.splitlines()[2]
    assert r"$\vert \det J_{11}\vert  < 10^{-6}$" in row and r"a \| b" in row
    assert r"$J_{12} = 0$" in row and "**differs**" in row
    assert row.count(" | ") == 4  # five separators inside the row: no pipe of the text split a cell


def test_verdict_table_converts_nothing():
    table = verdict_table([{"claim": "theta3 = 0", "dhkin": "x", "verdict": "holds"}])
    assert "theta3 = 0" in table and "$" not in table


def test_short_trig_names_sums_of_joint_variables():
    import sympy as sp

    from dhkin.book.notation import short_latex, short_trig

    t = sp.symbols("theta1:4")
    expr = sp.cos(t[1] + t[2]) * sp.sin(t[0]) + sp.sin(2 * t[0])
    short = short_trig(expr, t)
    assert sp.Symbol("c_{23}") in short.free_symbols and sp.Symbol("s_{1}") in short.free_symbols
    assert sp.sin(2 * t[0]) in short.atoms(sp.sin)  # not a sum of joint variables: kept
    printed = short_latex(sp.Matrix([[sp.cos(t[0])]]), t)
    assert printed == r"\left[\begin{matrix}c_{1}\end{matrix}\right]"
