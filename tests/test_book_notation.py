"""Textbook notation, numbers in sentences and printed expressions (``dhkin.book.notation``)."""

from __future__ import annotations

import pytest

from dhkin.book.notation import power_latex, printed_latex, sci_latex


def test_power_latex():
    assert power_latex(3.2e-16) == "10^{-15}"
    assert power_latex(8e-9) == "10^{-8}"
    assert power_latex(-2e-3) == "10^{-3}"
    assert power_latex(1.0) == "10^{0}"
    with pytest.raises(ValueError):
        power_latex(0.0)


def test_sci_latex():
    assert sci_latex(1.234e-4) == r"1.2 \times 10^{-4}"
    assert sci_latex(-2.04e-9, 0) == r"-2 \times 10^{-9}"
    assert sci_latex(0.0) == "0"


def test_printed_latex_keeps_the_paper_order():
    from dhkin.book import paper

    assert printed_latex("0.5*sin(t2 - 1.0*t3) + 2.0*cos(t1)") == (
        r"0.5 \sin{\left(\theta_{2} - 1.0 \theta_{3} \right)} + 2.0 \cos{\left(\theta_{1} \right)}")
    text = printed_latex(paper.DET_OUR)
    assert text.startswith(r"0.00014448 \sin{\left(\theta_{5} \right)} \left(168.0 \sin")
    assert "*" not in text
