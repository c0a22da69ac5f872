"""Serve the book's JavaScript from the site itself, so that every page works offline.

- **plotly.js**: figures are rendered by :class:`dhkin.viz.BookRenderer` as a ``<div>`` and a
  ``Plotly.newPlot`` call without plotly.js. This extension copies ``plotly.min.js`` from the
  installed ``plotly`` package into ``_static/`` and adds it (loaded before require.js, so
  that it defines ``window.Plotly`` rather than an AMD module) to exactly the pages that
  contain a plotly figure.
- **ipywidgets**: no page keeps saved widget state. The kernels this build runs get
  ``DHKIN_STATIC_BOOK=1``, and :func:`dhkin.book.widgets.live` then shows a one-line note
  instead of building the widget. Should a page keep widget state anyway, myst-nb adds its
  ``nb_ipywidgets_js`` scripts (``_config.yml``) and the build fails here, instead of
  producing a page whose sliders do not move or that reaches for a CDN. The note gets
  this page's own launch links (Binder, Colab: the theme's launch buttons, the rocket at
  the top of the page, for this page), so a reader can open the live version from there.

MathJax is served by the ``sphinx-mathjax-offline`` extension.

The extension also sets ``DHKIN_PLOTLY_MIMETYPES=text/html`` for the kernels the build runs
(see :class:`dhkin.viz.BookRenderer`).
"""

from __future__ import annotations

import hashlib
import html
import os
import re
import shutil
from pathlib import Path

from sphinx.application import Sphinx
from sphinx.errors import ExtensionError
from sphinx.util import logging

logger = logging.getLogger(__name__)

PLOTLY_JS = "plotly.min.js"


def plotly_js_path() -> Path:
    """The ``plotly.min.js`` shipped inside the installed plotly package."""
    import plotly

    path = Path(plotly.__file__).parent / "package_data" / PLOTLY_JS
    if not path.is_file():
        raise ExtensionError(f"dhkin_assets: {path} not found; is plotly installed?")
    return path


def _drop_duplicate_scripts(scripts: list) -> None:
    """Keep the first of identical script tags.

    sphinx-thebe adds its inline configuration (``const THEBE_JS_URL = ...``) once per
    read phase, so rebuilt pages declare the constant twice and raise a SyntaxError in the
    browser. Thebe is off here; dropping exact duplicates removes the error.
    """
    seen, unique = set(), []
    for js in scripts:
        attributes = getattr(js, "attributes", {})
        # Inline scripts come with a filename of None or "" depending on who added them.
        name = getattr(js, "filename", str(js)) or ""
        key = (name, tuple(sorted(map(str, attributes.items()))))
        if key not in seen:
            seen.add(key)
            unique.append(js)
    scripts[:] = unique


def _page_context(app: Sphinx, pagename, templatename, context, doctree) -> None:
    _add_launch_links(context)  # runs after the theme built them (priority, see setup())
    scripts = context.get("script_files", [])
    _drop_duplicate_scripts(scripts)
    # A figure may sit in the page or inside saved widget state (an ipywidgets Output).
    inline = [str(getattr(js, "attributes", {}).get("body", "")) for js in scripts]
    if any("plotly-graph-div" in text for text in [context.get("body", ""), *inline]):
        # Priority below the default (500) of myst-nb's require.js: plotly.min.js must run
        # before require.js defines `define`, or it registers as an AMD module instead of
        # setting window.Plotly.
        app.add_js_file(PLOTLY_JS, priority=100)
    # myst-nb has added require.js and embed-amd.js to pages with saved widget state (this
    # handler runs after it, see setup()).
    if any((getattr(js, "filename", None) or "").endswith("embed-amd.js") for js in scripts):
        raise ExtensionError(
            f"dhkin_assets: page {pagename!r} keeps saved ipywidgets state, whose sliders do "
            "not move on a static page; show live widgets with dhkin.book.widgets.live."
        )


NOTE = re.compile(r'(<p class="dhkin-live-note">.*?)(</p>)', re.S)


def _launch_links(context) -> list[tuple[str, str]]:
    """(text, url) of the page's launch buttons, as sphinx-book-theme built them."""
    for group in context.get("header_buttons", []):
        if group.get("label") == "launch-buttons":
            return [(b["text"], b["url"]) for b in group.get("buttons", [])
                    if b.get("type") == "link"]
    return []


def _add_launch_links(context) -> None:
    """Append this page's launch links to every live-widget note of its body."""
    links = _launch_links(context)
    body = context.get("body", "")
    if not links or "dhkin-live-note" not in body:
        return
    anchors = " · ".join(
        f'<a class="dhkin-launch" href="{html.escape(url)}">{html.escape(text)}</a>'
        for text, url in links)
    context["body"] = NOTE.sub(lambda m: f"{m.group(1)} Launch this page: {anchors}.{m.group(2)}",
                               body)


def _copy_assets(app: Sphinx, exception: Exception | None) -> None:
    if exception is not None or app.builder.format != "html":
        return
    static = Path(app.outdir, "_static")
    static.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(plotly_js_path(), static / PLOTLY_JS)


def _package_digest(repo: Path) -> str:
    """A hash of the imported dhkin package's files and of the repository's robot files."""
    import dhkin

    root = Path(dhkin.__file__).parent
    files = sorted(p for p in root.rglob("*") if p.suffix in {".py", ".yaml", ".yml"})
    files += sorted((repo / "robots").glob("*.yaml"))
    digest = hashlib.sha256()
    for path in files:
        digest.update(str(path).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def _invalidate_stale_cache(app: Sphinx, config) -> None:
    """Empty the execution cache when dhkin itself changed.

    jupyter-cache keys executed notebooks on their own source only, so after a change to the
    package the book would show outputs of the old code. A digest of the package is kept
    next to the cache; when it differs the cache is removed, and :func:`_outdated` makes
    Sphinx re-read (so re-execute) every notebook.
    """
    app.dhkin_package_changed = False
    if getattr(config, "nb_execution_mode", "") != "cache":
        return
    # myst-nb's default, when no path is configured: <build dir>/.jupyter_cache
    cache = getattr(config, "nb_execution_cache_path", "") or ".jupyter_cache"
    cache = Path(app.outdir).parent / cache if cache == ".jupyter_cache" else Path(
        app.confdir, cache
    )
    stamp = cache.parent / (cache.name + ".dhkin-digest")
    digest = _package_digest(Path(app.confdir))
    if not stamp.is_file() or stamp.read_text().strip() != digest:
        if cache.exists():
            logger.info("dhkin_assets: dhkin changed since the last build; re-running notebooks")
            shutil.rmtree(cache)
        app.dhkin_package_changed = True
    stamp.parent.mkdir(parents=True, exist_ok=True)
    stamp.write_text(digest + "\n")


def _outdated(app: Sphinx, env, added, changed, removed) -> list[str]:
    """After a change to dhkin, every notebook page is out of date."""
    if not getattr(app, "dhkin_package_changed", False):
        return []
    return sorted(doc for doc in env.found_docs if str(env.doc2path(doc)).endswith(".ipynb"))


def setup(app: Sphinx) -> dict:
    # Kernels started by this build inherit the variable: dhkin's plotly renderer then emits
    # only text/html (myst-nb cannot render plotly's own mimetype and would warn about it).
    os.environ["DHKIN_PLOTLY_MIMETYPES"] = "text/html"
    # ... and dhkin.book.widgets.live shows its note instead of building a widget.
    os.environ["DHKIN_STATIC_BOOK"] = "1"
    app.connect("config-inited", _invalidate_stale_cache)
    app.connect("env-get-outdated", _outdated)
    app.connect("html-page-context", _page_context, priority=900)
    app.connect("build-finished", _copy_assets)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
