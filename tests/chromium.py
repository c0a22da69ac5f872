"""Debian's Chromium for the tests that use a real browser (tests/browser, tests/lab).

One launch recipe and one rule for what may leave the machine, shared by the static-site
tests and the JupyterLab test. Both conftests import :func:`browser` as their session
fixture. The tests skip, saying why, when Chromium is missing on a developer's machine and
fail instead under ``CI=true`` (as ``.ci/run`` sets).
"""

from __future__ import annotations

import os
import shutil
from urllib.parse import urlsplit

import pytest

IN_CI = os.environ.get("CI", "").lower() in {"1", "true", "yes"}

# Flags that work for Debian's chromium as root, headless (see shared notes); swiftshader
# gives plotly's 3D (WebGL) figures a software renderer.
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--enable-unsafe-swiftshader",
]


def missing(reason: str, what: str):
    """Skip with ``reason``, or fail under CI=true, where ``what`` must run."""
    if IN_CI:
        pytest.fail(f"{reason} (CI=true: {what} must run)", pytrace=False)
    pytest.skip(reason)


def stays_local(url: str) -> bool:
    """Whether a request to ``url`` stays on this machine (127.0.0.1, data: or blob:)."""
    return url.startswith(("data:", "blob:")) or urlsplit(url).hostname == "127.0.0.1"


@pytest.fixture(scope="session")
def browser():
    """Headless Chromium (Playwright gives every launch a fresh temporary profile)."""
    executable = shutil.which("chromium")
    if executable is None:
        missing("Chromium not found on PATH: `apt-get install chromium` (Debian) to run these",
                "the browser tests")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(
            executable_path=executable, headless=True, args=CHROMIUM_ARGS
        )
        yield browser
        browser.close()
