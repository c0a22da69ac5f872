"""Colab's first cell: the hidden install cell of book/intro.ipynb installs a working dhkin.

On Colab, a notebook opened from the repository has no dhkin; the cell tagged
``remove-cell`` that tests for ``google.colab`` installs it with ``%pip`` from the project's
repository. Its URL is ``repository.url`` of _config.yml (``make colab-cell`` copies it there;
the first test fails until they agree). The second test runs the cell itself, in IPython,
in a fresh venv (``_build/colab/venv``), with only the repository URL replaced by a wheel
built from this checkout: outside Colab it must install nothing; with ``google.colab``
imported it installs dhkin, which then imports and loads every robot it ships, by name.
"""

from __future__ import annotations

import json
import re
import shutil
import sys

import nbformat
import yaml
from live_envs import BUILD, ROOT, clean_env, fresh_venv, pip_install, run

COLAB = BUILD / "colab"
NOTEBOOK = ROOT / "book" / "intro.ipynb"
REQUIREMENT = re.compile(r'"dhkin @ git\+(?P<url>[^"\s]+)"')

# Runs the cell twice in one IPython shell: without google.colab (nothing may happen), then
# with a stand-in google.colab module imported, as on Colab. %pip's exit code is checked.
RUN_CELL = """
import importlib.util, sys, types
from IPython.core.interactiveshell import InteractiveShell

cell = open(sys.argv[1], encoding="utf-8").read()
shell = InteractiveShell.instance()
shell.run_cell(cell).raise_error()
assert importlib.util.find_spec("dhkin") is None, "the cell installed dhkin outside Colab"
sys.modules["google"] = types.ModuleType("google")
sys.modules["google.colab"] = types.ModuleType("google.colab")
shell.run_cell(cell).raise_error()
assert shell.user_ns.get("_exit_code") == 0, f"%pip exited {shell.user_ns.get('_exit_code')}"
"""

LOAD_ROBOTS = """
import json
import dhkin
names = dhkin.shipped_robots()
robots = {name: dhkin.load_robot(name).n for name in names}
print(json.dumps({"file": dhkin.__file__, "robots": robots}))
"""


def install_cell() -> str:
    """The source of the code cell that installs dhkin on Colab."""
    nb = nbformat.read(NOTEBOOK, as_version=4)
    cells = [c.source for c in nb.cells
             if c.cell_type == "code" and "google.colab" in c.source and "%pip" in c.source]
    assert len(cells) == 1, f"{NOTEBOOK.name}: expected one Colab install cell, found {len(cells)}"
    return cells[0]


def test_install_cell_uses_the_configured_repository(repository_url):
    found = REQUIREMENT.findall(install_cell())
    assert found == [repository_url], (
        f"the Colab install cell installs from {found}, _config.yml's repository.url is "
        f"{repository_url!r}: run `make colab-cell`")


def test_install_cell_installs_dhkin_from_a_wheel_of_the_checkout(repository_url):
    wheels = COLAB / "wheel"
    shutil.rmtree(wheels, ignore_errors=True)
    run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
         "--disable-pip-version-check", "-w", str(wheels), str(ROOT)], cwd=ROOT, env=clean_env())
    (wheel,) = wheels.glob("dhkin-*.whl")

    python = fresh_venv(COLAB / "venv")
    pip_install(python, "ipython")  # Colab's notebooks run in IPython (the cell uses %pip)
    cell = install_cell()
    assert f"git+{repository_url}" in cell
    script = COLAB / "cell.py"
    script.write_text(cell.replace(f"git+{repository_url}", wheel.as_uri()), encoding="utf-8")
    run([str(python), "-c", RUN_CELL, str(script)], cwd=COLAB, env=clean_env())

    report = json.loads(run([str(python), "-c", LOAD_ROBOTS], cwd=COLAB, env=clean_env()))
    assert report["file"].startswith(str(COLAB / "venv")), report["file"]
    shipped = sorted(p.stem for p in (ROOT / "robots").glob("*.yaml"))
    assert sorted(report["robots"]) == shipped, report["robots"]
    # each loaded with all its joints: as many as its file lists (read here with yaml alone)
    joints = {p.stem: len(yaml.safe_load(p.read_text(encoding="utf-8"))["joints"])
              for p in (ROOT / "robots").glob("*.yaml")}
    assert report["robots"] == joints, (report["robots"], joints)
