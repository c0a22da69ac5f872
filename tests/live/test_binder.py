"""Every notebook runs in Binder's environment: binder/requirements.txt and nothing else.

repo2docker (which builds Binder's images) first installs its base environment, the Jupyter
packages that serve the notebooks and run their kernel in the same environment, then runs
``pip install -r binder/requirements.txt`` from the repository root. It installs none of the
project's extras. This test does the same in a fresh venv, ``_build/binder/venv``: first the
Python packages of repo2docker's base environment (``REPO2DOCKER_BASE``), then
binder/requirements.txt.

The base environment matters: it is where the kernel and the widget and plotly front-end
extensions come from. (The notebooks' figures go through plotly's mimetype renderer, which
needs ``nbformat``: dhkin depends on it, so that a bare ``pip install dhkin ipykernel`` shows
figures too.)

Then nbval (from the test venv, which has it) executes every notebook of book/ with a kernel
that runs the Binder venv's python, so the notebooks see exactly Binder's packages: one that
imports a package only the test or book extras have (hypothesis, pytest, jupyter-book) fails.
"""

from __future__ import annotations

import json
import sys

from live_envs import BUILD, ROOT, clean_env, fresh_venv, pip_install, run

BINDER = BUILD / "binder"
KERNEL = "dhkin-binder"
# The pip-installable part of repo2docker's base environment for Python 3.11
# (repo2docker/buildpacks/conda/environment.py-3.11.yml; the rest is nodejs, the hub's
# single-user server and two small server extensions, none of which a kernel imports).
REPO2DOCKER_BASE = ("jupyterlab==4.*", "notebook==7.*", "ipywidgets==8.*", "jupyter_server==2.*")
# Packages of the test and book extras that Binder's environment must not have.
EXTRAS_ONLY = ("pytest", "hypothesis", "nbval", "playwright", "jupyter_book", "ruff")


def test_notebooks_run_in_binders_environment():
    python = fresh_venv(BINDER / "venv")
    pip_install(python, *REPO2DOCKER_BASE)
    # From the repository root, as repo2docker does: requirements.txt installs "." from there.
    pip_install(python, "-r", "binder/requirements.txt")

    leaked = run([str(python), "-c", (
        "import importlib.util, json; "
        f"print(json.dumps([m for m in {EXTRAS_ONLY!r} if importlib.util.find_spec(m)]))"
    )], env=clean_env())
    assert json.loads(leaked) == [], f"Binder's venv has packages of the extras: {leaked}"

    # A kernel spec for the Binder venv's python, found through JUPYTER_PATH.
    spec = BINDER / "jupyter" / "kernels" / KERNEL / "kernel.json"
    spec.parent.mkdir(parents=True, exist_ok=True)
    spec.write_text(json.dumps({
        "argv": [str(python), "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (Binder's environment)",
        "language": "python",
    }), encoding="utf-8")
    env = clean_env()
    env["JUPYTER_PATH"] = str(BINDER / "jupyter")

    output = run([
        sys.executable, "-m", "pytest", "--nbval-lax", f"--nbval-kernel-name={KERNEL}",
        "--nbval-cell-timeout=60", "-p", "no:cacheprovider", "-q", "book/",
    ], cwd=ROOT, env=env)
    print(output[-2000:])
    assert " passed" in output and " failed" not in output, output[-4000:]
