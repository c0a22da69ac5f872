"""dhkin.book.widgets: live in Jupyter, a note on the static page."""

from __future__ import annotations

import numpy as np

import dhkin
from dhkin.book import widgets
from dhkin.viz import interactive_arm


def test_live_carries_the_widget_and_the_note(monkeypatch):
    monkeypatch.delenv(widgets.STATIC_ENV, raising=False)
    shown = widgets.live(interactive_arm, dhkin.load_robot("our"), np.zeros(6), what="Sliders")
    assert shown.widget is not None
    bundle = shown._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert widgets.NOTE_CLASS in bundle["text/html"] and "launch button" in bundle["text/html"]


def test_static_build_builds_no_widget(monkeypatch):
    monkeypatch.setenv(widgets.STATIC_ENV, "1")
    called = []
    shown = widgets.live(lambda: called.append(1), what="Sliders")
    assert shown.widget is None and not called
    bundle = shown._repr_mimebundle_()
    assert set(bundle) == {"text/html", "text/plain"}
