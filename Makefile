# Two commands: `make book` builds the site, `make test` runs every check. See README.md.
SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := book

PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
JB := $(VENV)/bin/jupyter-book
STAMP := $(VENV)/.dhkin-installed
HTML := _build/html
PORT ?= 8000
LAB_PORT ?= 8888
# Notebooks the JupyterLab test runs at once (one JupyterLab and one Chromium each).
LAB_WORKERS ?= 2
# JupyterLab without the internet: no news feed, no update check, and the read-only extension
# manager (the default one searches PyPI). tests/lab/conftest.py uses the same options.
LAB_OFFLINE := --LabApp.news_url=None \
    --LabApp.check_for_updates_class=jupyterlab.handlers.announcements.NeverCheckForUpdate \
    --LabApp.extension_manager=readonly

.PHONY: book serve lab test test-live venv colab-cell clean-notebooks clean

venv: $(STAMP)

# Create .venv if missing; (re)install the project with its book and test extras whenever
# pyproject.toml changes.
$(STAMP): pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[book,test]'
	@touch $@

book: venv
	$(JB) build . --all -W -n --keep-going
	@echo "Open $(CURDIR)/$(HTML)/index.html (or: make serve)"

serve:
	@test -f $(HTML)/index.html || { echo "No site yet: run make book"; exit 1; }
	@echo "Serving on http://127.0.0.1:$(PORT)/ (Ctrl-C stops)"
	$(PY) -m http.server $(PORT) --bind 127.0.0.1 --directory $(HTML)

# The notebooks live, with working widgets: JupyterLab on the repository, opening the intro.
# Saving a notebook saves its outputs: `make clean-notebooks` before committing.
lab: venv
	@echo "JupyterLab on http://127.0.0.1:$(LAB_PORT)/ (Ctrl-C stops)"
	$(VENV)/bin/jupyter lab --ip=127.0.0.1 --port=$(LAB_PORT) --ServerApp.root_dir=$(CURDIR) \
	    --LabApp.default_url=/lab/tree/book/intro.ipynb $(LAB_OFFLINE) \
	    $(if $(filter 0,$(shell id -u)),--allow-root)

# Copy _config.yml's repository.url into the Colab install cell of book/intro.ipynb.
colab-cell: venv
	$(PY) tools/colab_cell.py --write

# Stages in order; each prints its wall time; all run, and the target fails if any failed.
# pytest's exit code 5 ("no tests collected") counts as a failure: every stage has tests.
# The last three test the notebooks as live readers meet them: in JupyterLab in Chromium,
# in Binder's environment, and through Colab's install cell (see README.md).
test: venv
	@bash tools/stages.sh \
	    "ruff" "$(VENV)/bin/ruff check src tests benchmarks book/_ext tools" \
	    "pytest" "$(PY) -m pytest tests/ --ignore=tests/browser --ignore=tests/lab --ignore=tests/live -q" \
	    "doctest" "$(PY) -m pytest --doctest-modules src -q -p no:cacheprovider" \
	    "nbval" "$(PY) -m pytest --nbval-lax --nbval-current-env --nbval-cell-timeout=120 book/ -q -p no:cacheprovider" \
	    "book" "$(JB) build . --all -W -n --keep-going" \
	    "browser" "$(PY) -m pytest tests/browser -q" \
	    $(LIVE_STAGES)

# The live-notebook stages alone.
test-live: venv
	@bash tools/stages.sh $(LIVE_STAGES)

LIVE_STAGES = \
	    "lab" "$(PY) -m pytest tests/lab -q -p no:cacheprovider -n $(LAB_WORKERS) --dist worksteal --durations=0" \
	    "binder" "$(PY) -m pytest tests/live/test_binder.py -q -p no:cacheprovider" \
	    "colab" "$(PY) -m pytest tests/live/test_colab.py -q -p no:cacheprovider"

clean-notebooks: venv
	$(PY) tools/clean_notebooks.py

clean:
	rm -rf _build .pytest_cache .ruff_cache
	find . -name __pycache__ -not -path './.venv/*' -prune -exec rm -rf {} +
