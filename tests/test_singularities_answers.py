"""Issue 24, the analysis answers: one-row tasks, the wrist-centre position task, the
minor sizes in the messages, the DH-symbol form of every task and the JSON schema."""

from __future__ import annotations

import pytest

import dhkin
from dhkin.singularities import analyse

# ----- item 2: a one-row task ----------------------------------------------------------------


@pytest.mark.parametrize(("name", "task"), [("planar2r", "vx"), ("planar3r", "vx"),
                                             ("puma560", "wz")])
def test_a_one_row_task_is_analysed(name, task):
    """The shoulder rule needs two axes: a one-joint sub-arm (a 1x1 minor) has one."""
    result = analyse(dhkin.load_robot(name), task=task)
    assert result.task == (task,)


def test_conditions_speak_of_the_real_minor_size():
    """planar2r vx: the 1x2 row loses rank where both entries vanish (s1 = s12 = 0)."""
    result = analyse(dhkin.load_robot("planar2r"), task="vx")
    assert result.conditions
    for condition in result.conditions:
        assert "1x1 minor" in condition.description and "6x6" not in condition.description
    text = dhkin.singularities.report_text(result)
    assert "Factors: none" not in text and "6x6" not in text
