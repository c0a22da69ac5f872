"""The helpers of the singularity chapters' sentences (``dhkin.book.singular_prose``)."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from dhkin.book.singular_prose import PAPER_ARM_SINGULARITY_DEG, power_latex, sci_latex

PAPER_DIR = Path(__file__).resolve().parents[2] / "shared" / "paper"
TITLE = "Geometric Jacobians Derivation and Kinematic Singularity Analysis"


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


def test_the_paper_states_its_arm_singularity():
    texts = [p.read_text(encoding="utf-8") for p in sorted(PAPER_DIR.glob("*.txt"))]
    texts = [t for t in texts if TITLE in t]
    if not texts:
        reason = f"the paper's text is not in {PAPER_DIR}"
        if os.environ.get("CI") == "true":
            pytest.fail(reason)
        pytest.skip(reason)
    found = re.findall(r"approximately \$\\theta_3 = (\d+)°\$", texts[0])
    assert found == [str(PAPER_ARM_SINGULARITY_DEG)]


def test_printed_latex_keeps_the_paper_order():
    from dhkin.book import paper
    from dhkin.book.singular_prose import printed_latex

    assert printed_latex("0.5*sin(t2 - 1.0*t3) + 2.0*cos(t1)") == (
        r"0.5 \sin{\left(\theta_{2} - 1.0 \theta_{3} \right)} + 2.0 \cos{\left(\theta_{1} \right)}")
    text = printed_latex(paper.DET_OUR)
    assert text.startswith(r"0.00014448 \sin{\left(\theta_{5} \right)} \left(168.0 \sin")
    assert "*" not in text
