"""dhkin.book.glue: myst-nb's glue in the book build, nothing where myst-nb is missing."""

from __future__ import annotations

from dhkin.book import glue as glue_module


def test_glue_with_myst_nb(monkeypatch):
    calls = []
    monkeypatch.setattr(glue_module, "_myst_glue", lambda *a, **k: calls.append((a, k)))
    glue_module.glue("answer", 42)
    assert calls == [(("answer", 42), {"display": False})]


def test_glue_without_myst_nb_does_nothing(monkeypatch, capsys):
    monkeypatch.setattr(glue_module, "_myst_glue", None)
    assert glue_module.glue("answer", 42) is None
    assert capsys.readouterr().out == ""
