"""Fixtures for the browser tests: the built site served on 127.0.0.1, and Debian's Chromium.

The tests skip, saying why, when Chromium or the built site is missing on a developer's
machine; with CI=true (as `.ci/run` sets) they fail instead. Chromium itself comes from
``tests/chromium.py``, shared with the JupyterLab test.
"""

from __future__ import annotations

import functools
import threading
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import chromium
import pytest
from chromium import missing

ROOT = Path(__file__).resolve().parents[2]
SITE = ROOT / "_build" / "html"
browser = chromium.browser  # the session fixture, shared with tests/lab


def site_pages() -> list[str]:
    """Every HTML page of the built site, as paths relative to _build/html."""
    if not SITE.is_dir():
        return []
    skip = {"_static", "_sources", "_images", "jupyter_execute"}
    return sorted(
        p.relative_to(SITE).as_posix()
        for p in SITE.rglob("*.html")
        if not skip.intersection(p.relative_to(SITE).parts[:-1])
        and not any(part.startswith(".") for part in p.relative_to(SITE).parts)
    )


def pytest_generate_tests(metafunc):
    """Parametrize ``page_path`` with every page of the built site."""
    if "page_path" in metafunc.fixturenames:
        pages = site_pages()
        metafunc.parametrize("page_path", pages or [None], ids=pages or ["no-site"])


@pytest.fixture(scope="session")
def pages() -> list[str]:
    return site_pages()


@pytest.fixture(scope="session")
def site() -> Path:
    if not (SITE / "index.html").is_file():
        missing(f"no built site at {SITE}: run `make book` first", "the browser tests")
    return SITE


class _QuietHandler(SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's name
        pass


@pytest.fixture(scope="session")
def base_url(site: Path):
    """The site, served by a thread on 127.0.0.1 on a free port."""
    handler = functools.partial(_QuietHandler, directory=str(site))
    server = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()
    thread.join(timeout=5)
