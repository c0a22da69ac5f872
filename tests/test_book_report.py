"""The whole-arm report behind the "analyse your own arm" chapter."""

from __future__ import annotations

from pathlib import Path

import plotly.graph_objects as go
from IPython.display import Markdown

from dhkin.book.report import arm_report


def test_report_of_a_six_joint_arm():
    items = list(arm_report("ur5"))
    kinds = [type(item) for item in items]
    assert kinds[:2] == [Markdown, Markdown] and go.Figure in kinds
    text = "\n".join(item.data for item in items if isinstance(item, Markdown))
    assert "\\det J" in text and "shoulder" in text and "wrist" in text and "elbow" in text
    figures = [item for item in items if isinstance(item, go.Figure)]
    # two 3D scenes (the joint slider, the checked configurations) and a 2D map of det J
    assert sum(bool(f.layout.scene.xaxis.title.text) for f in figures) == 2
    checked = figures[1].layout.sliders[0].steps
    assert {s.label.split(":")[0] for s in checked} == {"wrist", "elbow", "shoulder"}
    assert any(trace.type == "heatmap" for trace in figures[-1].data)
    assert figures[-1].data[0].colorbar.title.text == "det J (m³)"


def test_determinant_units():
    from dhkin import load_robot
    from dhkin.book.report import determinant_unit

    scara = load_robot(Path(__file__).parent / "data" / "arms" / "adept_cobra600.yaml")
    assert determinant_unit(scara, ("vx", "vy", "vz", "wz")) == "m²"
    assert determinant_unit(load_robot("ur5"), ("wx", "wy", "wz")) == "1 (no unit)"


def test_report_of_a_redundant_arm():
    items = list(arm_report("wam7"))
    assert "redundant" in items[-1].data
