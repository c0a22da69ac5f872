"""Every page of the built book, in a real browser (Debian's Chromium, via Playwright).

For each page: no JavaScript errors, no request to any host but 127.0.0.1 (all others are
recorded and aborted), every plotly figure draws, maths typesets, saved widgets render (no
page keeps any: live-widget cells show a note instead).
On the intro page, moving the plotly slider changes what is drawn.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import pytest
from chromium import stays_local

TIMEOUT_MS = 30_000

# Expected once sphinx-thebe is loaded twice; the book has thebe off, so this should not
# appear, but it is harmless if it does (a duplicate `let` in an inline snippet).
IGNORED_ERRORS = ("Identifier 'THEBE_JS_URL' has already been declared",)


@dataclass
class Visit:
    page: object
    errors: list[str] = field(default_factory=list)
    foreign: list[str] = field(default_factory=list)
    broken: list[str] = field(default_factory=list)


def visit(browser, url: str) -> Visit:
    """Open ``url`` in a fresh context, recording errors and blocking foreign requests."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    page = context.new_page()
    record = Visit(page)

    def route(route):
        if stays_local(route.request.url):
            route.continue_()
        else:
            record.foreign.append(route.request.url)
            route.abort()

    context.route("**/*", route)
    page.on("pageerror", lambda exc: record.errors.append(f"pageerror: {exc}"))
    page.on(
        "console",
        lambda msg: record.errors.append(f"console.{msg.type}: {msg.text}")
        if msg.type == "error" else None,
    )
    page.on(
        "response",
        lambda response: record.broken.append(f"{response.status} {response.url}")
        if response.status >= 400 else None,
    )
    page.goto(url, wait_until="load", timeout=TIMEOUT_MS)
    page.wait_for_load_state("networkidle", timeout=TIMEOUT_MS)
    return record


def test_page(browser, base_url, page_path):
    """``page_path`` runs over every HTML page of the site (see conftest.py)."""
    if page_path is None:
        pytest.fail("the built site has no pages", pytrace=False)
    record = visit(browser, base_url + page_path)
    page = record.page
    try:
        figures = page.locator(".plotly-graph-div").count()
        if figures:
            # Every figure has drawn its SVG layers; 3D scenes also have their WebGL canvas.
            page.wait_for_function(
                """() => [...document.querySelectorAll('.plotly-graph-div')].every(
                    gd => gd.querySelector('.main-svg') &&
                          (!gd._fullLayout || !gd._fullLayout._has('gl3d') ||
                           gd.querySelector('.gl-container canvas')))""",
                timeout=TIMEOUT_MS,
            )
            assert page.get_by_text("WebGL is not supported").count() == 0
        maths = page.locator(".math").count()
        if maths:
            # MathJax replaces the TeX in every .math element with its own output.
            page.wait_for_function(
                """() => [...document.querySelectorAll('.math')].every(
                    el => el.querySelector('mjx-container'))""",
                timeout=TIMEOUT_MS,
            )
            assert page.locator(".math mjx-container").count() >= maths
            assert page.locator("mjx-merror").count() == 0, "MathJax reported a TeX error"
        views = page.locator('script[type="application/vnd.jupyter.widget-view+json"]').count()
        if views:
            # embed-amd.js puts each saved widget view into a .widget-subarea.
            page.wait_for_function(
                f"""() => document.querySelectorAll('.widget-subarea .jupyter-widgets')
                          .length >= {views}""",
                timeout=TIMEOUT_MS,
            )
        page.wait_for_load_state("networkidle", timeout=TIMEOUT_MS)
        errors = [e for e in record.errors if not any(i in e for i in IGNORED_ERRORS)]
        assert not record.foreign, f"requests outside 127.0.0.1: {record.foreign}"
        assert not record.broken, f"failed requests: {record.broken}"
        assert not errors, f"JavaScript errors: {errors}"
    finally:
        page.context.close()


def test_pages_found(site, pages):
    """The site has the pages the book promises (a guard against testing an empty site)."""
    assert "book/intro.html" in pages
    assert "book/bibliography.html" in pages
    # the Reference part: the command line and one API page per subpackage
    assert "book/reference/cli.html" in pages
    assert "book/reference/api.html" in pages
    assert len([p for p in pages if p.startswith("book/reference/dhkin")]) >= 15


def first_slider_figure(page):
    """The page's first plotly figure with a slider, scrolled into view, and its label."""
    page.wait_for_function(
        "() => document.querySelector('.plotly-graph-div .slider-container')",
        timeout=TIMEOUT_MS,
    )
    graph = page.locator(".plotly-graph-div", has=page.locator(".slider-container")).first
    graph.scroll_into_view_if_needed()
    page.wait_for_timeout(500)
    return graph, graph.locator(".slider-group > text.slider-label")


def click_slider(page, graph, label_text: str, fraction: float) -> None:
    """Click ``graph``'s slider rail at ``fraction`` of its length and wait until the slider's
    label is no longer ``label_text`` (and half a second more for plotly to redraw)."""
    rail = graph.locator(".slider-rail-touch-rect").bounding_box()
    page.mouse.click(rail["x"] + fraction * rail["width"], rail["y"] + rail["height"] / 2)
    page.wait_for_function(
        """([gd, text]) =>
            gd.querySelector('.slider-group > text.slider-label').textContent !== text""",
        arg=[graph.element_handle(), label_text],
        timeout=TIMEOUT_MS,
    )
    page.wait_for_timeout(500)


def test_slider_moves_the_arm(browser, base_url, site):
    """Clicking along the intro figure's slider redraws the arm (no kernel involved)."""
    record = visit(browser, base_url + "book/intro.html")
    page = record.page
    try:
        graph, label = first_slider_figure(page)
        before_label = label.text_content()
        before_image = graph.screenshot()
        before_x = graph.evaluate("gd => Array.from(gd._fullData[0].x)")

        click_slider(page, graph, before_label, 0.9)
        after_label = label.text_content()
        after_x = graph.evaluate("gd => Array.from(gd._fullData[0].x)")
        after_image = graph.screenshot()

        assert before_label.startswith("theta2 (deg) = ")
        assert after_label != before_label
        assert after_x != before_x, "the links' coordinates did not change"
        assert after_image != before_image, "the figure looks the same after moving the slider"
        assert not record.foreign and not [
            e for e in record.errors if not any(i in e for i in IGNORED_ERRORS)
        ]
    finally:
        page.context.close()


def test_live_widget_cells_show_a_note(browser, base_url, site):
    """Static pages show no dead sliders: a live-widget cell is a one-line note there."""
    record = visit(browser, base_url + "book/intro.html")
    page = record.page
    try:
        assert page.locator(".dhkin-live-note").count() == 1
        assert "launch button" in page.locator(".dhkin-live-note").first.text_content()
        # the note carries this page's own launch links (not followed: no network here)
        links = {a.text_content(): a.get_attribute("href")
                 for a in page.locator(".dhkin-live-note a.dhkin-launch").all()}
        assert set(links) == {"Binder", "Colab"}, links
        assert links["Binder"].endswith("?urlpath=lab/tree/book/intro.ipynb")
        assert links["Colab"].endswith("/blob/main/book/intro.ipynb")
        assert page.locator('script[type="application/vnd.jupyter.widget-view+json"]').count() == 0
        assert page.locator('script[type="application/vnd.jupyter.widget-state+json"]').count() == 0
    finally:
        page.context.close()


def test_no_page_is_heavier_than_600_kib(site, pages):
    """Pages stay light: no HTML page of the site over 600 KiB (figures included)."""
    heavy = {p: (site / p).stat().st_size // 1024 for p in pages
             if (site / p).stat().st_size > 600 * 1024}
    assert not heavy, f"pages over 600 KiB: {heavy}"


def test_ik_branch_slider_moves_the_solutions(browser, base_url, site):
    """The IK-branch slider (3D arms and 2D joint-space points in one figure) redraws both."""
    record = visit(browser, base_url + "book/singularity-borders.html")
    page = record.page
    try:
        graph, label = first_slider_figure(page)
        before_label = label.text_content()
        both = "gd => [Array.from(gd._fullData[0].x), Array.from(gd._fullData[8].y)]"
        before = graph.evaluate(both)
        click_slider(page, graph, before_label, 0.6)
        after = graph.evaluate(both)
        assert before_label.startswith("wrist centre short of full stretch (mm) = ")
        assert after[0] != before[0], "the arms did not move"
        assert after[1] != before[1], "the joint-space points did not move"
        assert not record.foreign and not [
            e for e in record.errors if not any(i in e for i in IGNORED_ERRORS)
        ]
    finally:
        page.context.close()
