"""The book's Reference part (book/_ext/dhkin_reference.py): every public name documented
and on a page, every command of the parser on the command-line page."""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path

import pytest
import yaml

import dhkin
from dhkin import cli

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
reference = importlib.import_module("dhkin_reference")


def public_names() -> list[tuple[str, str]]:
    return [(module, name) for module in reference.all_modules()
            for name in reference.exported(module)]


@pytest.mark.parametrize("module", reference.all_modules())
def test_every_public_name_is_documented(module):
    """A name of any ``__all__`` has a docstring, or a ``#:`` comment for a value."""
    missing = [name for name in reference.exported(module)
               if not reference.docstring(module, name).strip()]
    assert not missing, f"{module}: public names without documentation: {missing}"


@pytest.mark.parametrize("module", reference.all_modules())
def test_every_module_has_a_docstring_and_a_public_surface(module):
    imported = importlib.import_module(module)
    assert (imported.__doc__ or "").strip(), f"{module} has no docstring"
    assert hasattr(imported, "__all__"), f"{module} has no __all__"


def test_the_docstring_check_sees_a_missing_comment(tmp_path, monkeypatch):
    (tmp_path / "refprobe.py").write_text('__all__ = ["DOCUMENTED", "BARE", "f"]\n'
                                          "#: Metres.\nDOCUMENTED = 1.5\nBARE = 2.5\n"
                                          "def f():\n    pass\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    assert reference.data_doc("refprobe", "DOCUMENTED") == "Metres."
    assert reference.data_doc("refprobe", "BARE") == ""
    assert reference.docstring("refprobe", "f") == ""


@pytest.fixture(scope="module")
def pages() -> dict[str, str]:
    return {name: reference.api_rst(name) for name in reference.PAGES}


def test_every_public_name_is_on_a_page(pages):
    """Each name of each ``__all__`` is documented (an autodoc or py:data directive for its
    home) on exactly one page, wherever in the package its code lives."""
    text = "\n".join(pages.values())
    for module, name in public_names():
        home = reference.home_of(module, name)
        if home in reference.all_modules():
            assert f".. automodule:: {home}\n" in text, home
            continue
        short = home.rsplit(".", 1)[1]
        module_of_home = home.rsplit(".", 1)[0]
        documented = text.count(f":: {home}\n") + text.count(
            f".. py:data:: {short}\n   :module: {module_of_home}\n")
        assert documented == 1, f"{module}.{name} (home {home}) documented {documented} times"


def test_page_tables_list_the_whole_surface(pages):
    for name, text in pages.items():
        for public in reference.exported(name):
            assert f"`~{reference.home_of(name, public)}`" in text, (name, public)


def test_homes_prefer_the_defining_subpackage():
    assert reference.home_of("dhkin", "Robot") == "dhkin.robot.Robot"
    assert reference.home_of("dhkin", "DHTable") == "dhkin.model.DHTable"
    assert reference.home_of("dhkin.robot", "Joint") == "dhkin.model.Joint"


def test_references_resolve_to_the_home():
    assert reference.home_target("dhkin.robot.Robot.fk", []) == "dhkin.robot.Robot.fk"
    assert reference.home_target("dhkin.Robot", []) == "dhkin.robot.Robot"
    # an inherited attribute is documented on the class that defines it
    assert reference.home_target("Robot.length_scale", [dhkin]) == \
        "dhkin.model.DHTable.length_scale"
    assert reference.home_target("dhkin.viz", []) == "dhkin.viz"
    assert reference.home_target("_private", [dhkin]) is None


def test_reference_pages_and_toc_follow_pages():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = {chapter["file"] for part in toc["parts"] for chapter in part["chapters"]}
    files |= {section["file"] for part in toc["parts"] for chapter in part["chapters"]
              for section in chapter.get("sections", [])}
    assert "book/reference/cli" in files
    for name in reference.PAGES:
        slug = name.replace(".", "-")
        page = ROOT / "book" / "reference" / f"{slug}.md"
        assert f"```{{eval-rst}}\n.. dhkin-api:: {name}\n```" in page.read_text(), page
        assert f"book/reference/{slug}" in files, slug


def test_numpy_headings_become_rubrics():
    lines = ["Text.", "", "Notes", "-----", "body", "    Inner", "    -----"]
    reference.headings_to_rubrics(lines)
    assert lines == ["Text.", "", ".. rubric:: Notes", "", "body", "    .. rubric:: Inner", ""]


# --- the command-line page -----------------------------------------------------------------

def fake_run(example: str) -> str:
    return f"(output of {example})"


def test_cli_page_has_every_command_and_option():
    parser = cli.build_parser()
    text = reference.cli_rst(parser, cli.EXAMPLES, run=fake_run)
    commands = reference.commands(parser)
    assert set(commands) == set(cli.HANDLERS)
    for name, (sub, _) in commands.items():
        assert f"\ndhkin {name}\n" in text, name
        assert f"$ dhkin {cli.EXAMPLES[name]}\n" in text, name
        assert f"(output of {cli.EXAMPLES[name]})" in text, name
        for action in sub._actions:
            for option in action.option_strings:
                if option not in ("-h", "--help"):
                    assert f"``{option}" in text, (name, option)
            if action.help and not isinstance(action, argparse._HelpAction):
                first_words = " ".join(action.help.split()[:3])
                assert first_words in " ".join(text.split()), (name, action.dest)


def test_cli_page_follows_a_new_command():
    parser = cli.build_parser()
    commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    extra = commands.add_parser("newcommand", help="a command the page does not know yet")
    extra.add_argument("--flag", action="store_true", help="a new flag")
    with pytest.raises(ValueError, match="no example of the command 'newcommand'"):
        reference.cli_rst(parser, cli.EXAMPLES, run=fake_run)
    text = reference.cli_rst(parser, {**cli.EXAMPLES, "newcommand": "newcommand our"},
                             run=fake_run)
    assert "\ndhkin newcommand\n" in text and "``--flag``" in text and "a new flag" in text
