# Jupyter Book 1.x configuration (jupyter-book>=1.0.4,<2; see README for why not 2.x).
# Build strictly: `make book` runs `jupyter-book build . -W -n --keep-going`.
title: "dhkin: Geometric Jacobians and singularities of robot arms"
author: "The dhkin authors"
copyright: "2025"
logo: book/_static/logo.svg
only_build_toc_files: true
exclude_patterns:
  - _build
  - .venv
  - README.md
  - docs
  - tests
  - benchmarks
  - src
  - robots
  - binder
  - tools
  - .ci
  - .venv
  - .pytest_cache
  - .ruff_cache
  - .hypothesis
  - "**.ipynb_checkpoints"

execute:
  # Every notebook runs on every build; results are cached in _build/.jupyter_cache,
  # so an unchanged notebook is not re-run. A cell error fails the build.
  execute_notebooks: cache
  # Seconds per cell: a guard against a hang, not a speed test (benchmarks/ measures speed);
  # the slowest cell takes about 20 s on a loaded two-core machine. Not larger: kernels with
  # ipywidgets sometimes stall for exactly the timeout before finishing (nbclient).
  timeout: 120
  allow_errors: false
  # Keep stderr visible (e.g. warnings) so that they are noticed.
  stderr_output: show

parse:
  myst_enable_extensions:
    - colon_fence
    - dollarmath
    - amsmath
    - substitution

bibtex_bibfiles:
  - book/references.bib

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: "https://mybinder.org"
  colab_url: "https://colab.research.google.com"
  thebe: false

repository:
  # Placeholder until the project has a public home; the launch, repository and
  # download-source buttons are built from it.
  url: https://github.com/dhkin/dhkin
  path_to_book: ""
  branch: main

html:
  favicon: book/_static/favicon.svg
  use_repository_button: true
  use_issues_button: false
  use_edit_page_button: false
  home_page_in_navbar: true
  extra_footer: "Joint angles are radians in the code; degrees only on labelled sliders and axes."

sphinx:
  # Merge `config` below into Jupyter Book's generated Sphinx configuration (instead of
  # replacing whole keys such as html_theme_options).
  recursive_update: true
  local_extensions:
    dhkin_assets: book/_ext
    # The Reference part: API pages from the docstrings (Sphinx autodoc)
    # and the command-line page from dhkin.cli.build_parser (book/_ext/dhkin_reference.py).
    # The build is offline (no intersphinx): references to numpy, sympy, plotly, ... and the
    # standard library (the names of its EXTERNAL) stay unresolved, and only those.
    dhkin_reference: book/_ext
  extra_extensions:
    - sphinx-mathjax-offline
    - sphinx_exercise
    - sphinx_togglebutton
    - sphinxcontrib.bibtex
  config:
    # No page keeps saved widget state: live ipywidgets cells go through
    # dhkin.book.widgets.live, which in this build's kernels shows a one-line note instead
    # (book/_ext/dhkin_assets.py sets DHKIN_STATIC_BOOK for them). Should a page keep widget
    # state anyway, these names make dhkin_assets fail the build instead of reaching out.
    nb_ipywidgets_js:
      widgets/require.js: {}
      widgets/embed-amd.js:
        data-jupyter-widgets-cdn: "_static/widgets/missing/"
    # A live widget's output also carries the note as text/html: the HTML builder prefers it
    # (text/html has priority 30 there; lower is preferred).
    nb_mime_priority_overrides:
      - ["html", "application/vnd.jupyter.widget-view+json", 40]
    # Markdown that code cells display may use MyST (and so $maths$).
    nb_render_markdown_format: myst
    # Light theme by default (the figures have white backgrounds); also avoids the theme's
    # "invalid theme mode" console error on a first visit.
    html_context:
      default_mode: light
    bibtex_reference_style: author_year
    bibtex_default_style: plain
    html_theme_options:
      use_download_button: true
      use_fullscreen_button: true
    suppress_warnings:
      - myst.domains
    # API pages: type hints in the signatures, short names shown (the targets are full),
    # members in the order of the source.
    autodoc_typehints: signature
    autodoc_member_order: bysource
    # The page contents of an API page list its module sections, not every function and
    # attribute (dhkin.singularities has over 350; its "Public names" table links them).
    toc_object_entries: false
    add_module_names: false
    python_use_unqualified_type_names: true
