"""Every notebook of the book, live in JupyterLab 4, in a real browser (Debian's Chromium).

nbval runs the cells without a front end: a widget that renders nothing, or a figure that
never updates, passes there. Here each notebook of ``_toc.yml`` is opened in JupyterLab, in
a workspace of its own (``?reset``, so no tab of another notebook is restored), all its cells
are run, and then:

- no cell has an error output, no output shows a traceback, every code cell ran, and the
  kernel reported no error, not even from a widget callback;
- every plotly figure is drawn (its SVG layers, and its WebGL canvas for 3D scenes);
- every widget output renders a widget, and for every live widget (one with sliders), moving
  one slider with the mouse changes what its figure draws: the figure's data, and its pixels;
- no request leaves 127.0.0.1: the browser's are recorded and aborted, the server's and the
  kernel's go to a recording proxy (see conftest.py).

The live widgets are found in the rendered page (ipywidgets 8's ``.jupyter-widgets`` views
and their noUiSlider handles), so the test knows nothing of the package that made them.
"""

from __future__ import annotations

import re
import time
import warnings
from urllib.parse import quote

import pytest
from chromium import stays_local

OPEN_TIMEOUT_MS = 60_000
RUN_TIMEOUT_MS = 300_000
DRAW_TIMEOUT_MS = 60_000
REDRAW_TIMEOUT_MS = 45_000
PLOTLY_MIME = "application/vnd.plotly.v1+json"
WIDGET_MIME = "application/vnd.jupyter.widget-view+json"
TRACEBACK = re.compile(r"Traceback \(most recent call last\)|Exception in comm_msg")

# Console messages of JupyterLab itself that say nothing about the notebooks.
IGNORED_CONSOLE = (
    "Disabling terminals plugin",  # terminals are off on the test's server
)

_PANEL = "window.jupyterapp && window.jupyterapp.shell.currentWidget"

_READY = """async () => {
    const panel = window.jupyterapp.shell.currentWidget;
    await panel.context.ready;
    await panel.sessionContext.ready;
    const log = window.__dhkinKernelLog = {errors: [], stderr: []};
    panel.sessionContext.iopubMessage.connect((_, msg) => {
        const type = msg.header.msg_type;
        if (type === 'error') {
            log.errors.push(`${msg.content.ename}: ${msg.content.evalue}`);
        } else if (type === 'stream' && msg.content.name === 'stderr') {
            log.stderr.push(msg.content.text);
        }
    });
    const kernel = panel.sessionContext.session && panel.sessionContext.session.kernel;
    return kernel ? kernel.name : null;
}"""

_RUN_ALL = """async (ms) => Promise.race([
    window.jupyterapp.commands.execute('notebook:run-all-cells').then(() => 'done'),
    new Promise(resolve => setTimeout(() => resolve('timeout'), ms)),
])"""

_IDLE = """() => {
    const kernel = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
    return kernel && kernel.status === 'idle';
}"""

_CELLS = """() => {
    const cells = window.jupyterapp.shell.currentWidget.content.model.cells;
    const found = [];
    for (let i = 0; i < cells.length; i++) {
        const cell = cells.get(i);
        if (cell.type !== 'code') continue;
        found.push({index: i, count: cell.executionCount, outputs: cell.outputs.toJSON(),
                    empty: !cell.sharedModel.getSource().trim()});
    }
    return found;
}"""

# Every plotly figure in the notebook: drawn when plotly has laid it out, with its SVG layers,
# a non-zero size and, for a 3D scene, its WebGL canvas.
_FIGURES = """() => [...window.jupyterapp.shell.currentWidget.content.node
        .querySelectorAll('.js-plotly-plot')].map(gd => {
    const layout = gd._fullLayout;
    const gl3d = Boolean(layout && layout._has && layout._has('gl3d'));
    const box = gd.getBoundingClientRect();
    return {
        drawn: Boolean(layout && gd.querySelector('.main-svg') && box.width > 0 &&
                       box.height > 0 && (!gl3d || gd.querySelector('.gl-container canvas'))),
        inWidget: Boolean(gd.closest('.jupyter-widgets')),
    };
})"""

# The top-level widget views of the notebook (not those nested in another widget); each is
# marked with data-dhkin-widget=N for the locators below.
_WIDGETS = """() => {
    const node = window.jupyterapp.shell.currentWidget.content.node;
    const roots = [...node.querySelectorAll('.jp-OutputArea-output > .jupyter-widgets')]
        .filter(view => !view.parentElement.closest('.jupyter-widgets'));
    return roots.map((view, i) => {
        view.setAttribute('data-dhkin-widget', String(i));
        return {sliders: view.querySelectorAll('.widget-slider').length,
                figures: view.querySelectorAll('.js-plotly-plot').length};
    });
}"""

# What a widget's figures draw: their data and layout, typed arrays included.
_FINGERPRINT = """view => [...view.querySelectorAll('.js-plotly-plot')].map(gd => JSON.stringify(
    [gd.data, gd.layout],
    (key, value) => ArrayBuffer.isView(value) ? Array.from(value) : value)).join('\\n')"""

_REDRAWN = f"""([view, before]) => {{
    const now = ({_FINGERPRINT})(view);
    const gd = view.querySelector('.js-plotly-plot');
    return now !== before && gd && gd._fullLayout && gd.querySelector('.main-svg');
}}"""


def _text(value) -> str:
    return "".join(value) if isinstance(value, list) else str(value or "")


class Visit:
    """One notebook in a new page of the session's browser context, recording what goes wrong.

    The context (see ``lab_context`` in conftest.py) routes every request: those that would
    leave 127.0.0.1 are aborted and listed in ``lab_context.foreign``; a visit reports the
    ones made while it was open. Sharing the context keeps the browser's HTTP cache, so
    JupyterLab's scripts load once per session, not once per notebook; each notebook still
    opens in a workspace of its own.
    """

    def __init__(self, lab_context, lab):
        self.lab = lab
        self.lab_context = lab_context
        self.foreign_before = len(lab_context.foreign)
        self.page = lab_context.context.new_page()
        self.console: list[str] = []
        self.sockets: list[str] = []
        self.notes: dict[str, object] = {}
        self.page.on("websocket", self._websocket)
        self.page.on("pageerror", lambda exc: self.console.append(f"pageerror: {exc}"))
        self.page.on("console", self._console_message)

    @property
    def foreign(self) -> list[str]:
        return self.lab_context.foreign[self.foreign_before:] + self.sockets

    def _websocket(self, socket):
        if not stays_local(socket.url):
            self.sockets.append(socket.url)

    def _console_message(self, message):
        if message.type == "error" and not any(i in message.text for i in IGNORED_CONSOLE):
            self.console.append(f"console.error: {message.text}")

    def close(self):
        self.lab.remember_kernels()
        self.page.close()


def test_notebook(lab, lab_context, notebook):
    """``notebook`` runs over every notebook of _toc.yml (see conftest.py)."""
    visit = Visit(lab_context, lab)
    page = visit.page
    log_start = lab.log_size()
    proxied_before = len(lab.proxy.requests)
    start = time.monotonic()
    try:
        # -- open, in a workspace of its own ---------------------------------------------
        workspace = "dhkin-" + re.sub(r"[^a-z0-9]+", "-", notebook.lower())
        page.goto(f"{lab.url}lab/workspaces/{workspace}/tree/{quote(notebook)}"
                  f"?reset&token={lab.token}", wait_until="load", timeout=OPEN_TIMEOUT_MS)
        visit.notes["load s"] = round(time.monotonic() - start, 1)
        page.wait_for_function(
            f"(path) => {_PANEL} && window.jupyterapp.shell.currentWidget.context &&"
            " window.jupyterapp.shell.currentWidget.context.path === path",
            arg=notebook, timeout=OPEN_TIMEOUT_MS,
        )
        visit.notes["notebook s"] = round(time.monotonic() - start, 1)
        kernel = page.evaluate(_READY)
        assert kernel, f"{notebook}: no kernel started"
        visit.notes["open s"] = round(time.monotonic() - start, 1)

        # -- run all cells ---------------------------------------------------------------
        assert page.evaluate(_RUN_ALL, RUN_TIMEOUT_MS) == "done", (
            f"{notebook}: running all cells took over {RUN_TIMEOUT_MS / 1000:.0f} s")
        page.wait_for_function(_IDLE, timeout=RUN_TIMEOUT_MS)
        visit.notes["run s"] = round(time.monotonic() - start - visit.notes["open s"], 1)

        cells = page.evaluate(_CELLS)
        problems = []
        expected_figures = expected_widgets = 0
        for cell in cells:
            if cell["count"] is None and not cell["empty"]:  # JupyterLab skips empty cells
                problems.append(f"cell {cell['index']} did not run")
            for output in cell["outputs"]:
                data = output.get("data", {})
                expected_figures += PLOTLY_MIME in data
                expected_widgets += WIDGET_MIME in data
                if output["output_type"] == "error":
                    problems.append(f"cell {cell['index']}: {output['ename']}: "
                                    f"{output['evalue']}")
                text = _text(output.get("text")) + _text(data.get("text/plain"))
                if TRACEBACK.search(text):
                    problems.append(f"cell {cell['index']} shows a traceback:\n{text}")
        assert not problems, f"{notebook}:\n" + "\n".join(problems)

        # -- every plotly figure is drawn ------------------------------------------------
        figures = []
        deadline = time.monotonic() + DRAW_TIMEOUT_MS / 1000
        while time.monotonic() < deadline:
            figures = page.evaluate(_FIGURES)
            outside = [f for f in figures if not f["inWidget"]]
            if len(outside) >= expected_figures and all(f["drawn"] for f in figures):
                break
            page.wait_for_timeout(250)
        outside = [f for f in figures if not f["inWidget"]]
        assert len(outside) >= expected_figures, (
            f"{notebook}: {expected_figures} plotly outputs, but only {len(outside)} "
            "plotly figures on the page (is the plotly JupyterLab extension missing?)")
        undrawn = sum(not f["drawn"] for f in figures)
        assert not undrawn, f"{notebook}: {undrawn} of {len(figures)} figures not drawn"
        assert page.get_by_text("WebGL is not supported").count() == 0
        visit.notes["figures"] = len(figures)

        # -- every widget renders; every live widget redraws its figure ------------------
        views = page.evaluate(_WIDGETS)
        assert len(views) == expected_widgets, (
            f"{notebook}: {expected_widgets} widget outputs, {len(views)} rendered widgets "
            "(is the ipywidgets JupyterLab extension missing?)")
        assert page.get_by_text("Error displaying widget").count() == 0
        moved = []
        for i, view in enumerate(views):
            if not view["sliders"]:
                continue
            assert view["figures"], (
                f"{notebook}: widget {i} has {view['sliders']} sliders but draws no figure")
            moved.append(_move_one_slider(
                page, page.locator(f'[data-dhkin-widget="{i}"]'), notebook, i))
            if moved[-1] == "keys":
                warnings.warn(f"{notebook}: widget {i}: dragging did not move its slider; "
                              "the arrow keys did", stacklevel=1)
        page.wait_for_function(_IDLE, timeout=RUN_TIMEOUT_MS)
        visit.notes["live widgets moved by"] = moved

        # -- nothing went wrong on the way -----------------------------------------------
        kernel_log = page.evaluate("() => window.__dhkinKernelLog")
        tracebacks = [t for t in kernel_log["stderr"] if TRACEBACK.search(t)]
        assert not kernel_log["errors"], f"{notebook}: kernel errors {kernel_log['errors']}"
        assert not tracebacks, f"{notebook}: tracebacks on stderr:\n" + "\n".join(tracebacks)
        server_log = lab.log_text(log_start)
        assert not TRACEBACK.search(server_log), (
            f"{notebook}: a traceback in the server's (or kernel's) log:\n{server_log}")
        assert not visit.foreign, f"{notebook}: requests outside 127.0.0.1: {visit.foreign}"
        proxied = lab.proxy.requests[proxied_before:]
        assert not proxied, f"{notebook}: the server or kernel tried to fetch: {proxied}"
        assert not visit.console, f"{notebook}: JavaScript errors: {visit.console}"
    finally:
        print(f"{notebook}: {time.monotonic() - start:.1f} s {visit.notes}")
        try:
            visit.close()
        finally:
            lab.shutdown_kernels()  # the next notebook starts with no other kernel running


def _move_one_slider(page, view, notebook: str, index: int) -> str:
    """Drag the first slider of ``view`` and check that its figure draws something else.

    Returns how the slider was moved: "mouse", or "keys" when the drag did not move it.
    """
    figure = view.locator(".js-plotly-plot").first
    figure.scroll_into_view_if_needed()
    page.wait_for_timeout(300)
    before = view.evaluate(_FINGERPRINT)
    before_image = figure.screenshot()  # (an element screenshot scrolls to the element)

    slider = view.locator(".widget-slider").first
    readout = slider.locator(".widget-readout")
    before_value = readout.text_content()
    knob = slider.locator(".noUi-handle")
    handle = _bring_into_view(page, knob)
    track = slider.locator(".noUi-base").bounding_box()
    assert handle and track, f"{notebook}: widget {index}'s slider has no handle on screen"
    x, y = handle["x"] + handle["width"] / 2, handle["y"] + handle["height"] / 2
    # A fifth of the track, towards the side with more room.
    towards_right = track["x"] + track["width"] - x > track["width"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + track["width"] / 5 * (1 if towards_right else -1), y, steps=8)
    page.mouse.up()
    moved_by = "mouse"
    if not _changes(page, readout, before_value):
        # The keyboard moves a noUiSlider handle too: a few steps with the arrow keys.
        moved_by = "keys"
        knob.focus()
        for _ in range(5):
            page.keyboard.press("ArrowRight" if towards_right else "ArrowLeft")
        _changes(page, readout, before_value)
    after_value = readout.text_content()
    assert after_value != before_value, (
        f"{notebook}: neither the mouse nor the arrow keys moved widget {index}'s slider "
        f"from {before_value}")
    try:
        page.wait_for_function(_REDRAWN, arg=[view.element_handle(), before],
                               timeout=REDRAW_TIMEOUT_MS)
    except Exception as error:  # Playwright's TimeoutError
        pytest.fail(f"{notebook}: widget {index}: the slider moved ({before_value} -> "
                    f"{after_value}) but the figure's data did not change in "
                    f"{REDRAW_TIMEOUT_MS / 1000:.0f} s ({type(error).__name__})", pytrace=False)
    figure = view.locator(".js-plotly-plot").first
    page.wait_for_function(
        """gd => gd._fullLayout && gd.querySelector('.main-svg') &&
             (!gd._fullLayout._has('gl3d') || gd.querySelector('.gl-container canvas'))""",
        arg=figure.element_handle(), timeout=DRAW_TIMEOUT_MS,
    )
    page.wait_for_timeout(500)
    assert figure.screenshot() != before_image, (
        f"{notebook}: widget {index}: the figure's data changed but it looks the same")
    return moved_by


def _changes(page, locator, text: str, timeout_ms: int = 5_000) -> bool:
    """Whether the text of ``locator`` changes from ``text`` within ``timeout_ms``."""
    try:
        page.wait_for_function("([el, text]) => el.textContent !== text",
                               arg=[locator.element_handle(), text], timeout=timeout_ms)
    except Exception:  # noqa: BLE001 - Playwright's TimeoutError
        return False
    return True


def _bring_into_view(page, locator, tries: int = 30):
    """Scroll ``locator`` to the middle of the window until it stays there, uncovered.

    JupyterLab lays out cells only when they come near the window (content-visibility), so
    cells above change height as the notebook scrolls and move the element away again.
    Returns its bounding box once it has stayed put, inside the window, under the pointer.
    """
    box = None
    for _ in range(tries):
        locator.evaluate("el => el.scrollIntoView({block: 'center'})")
        page.wait_for_timeout(250)
        now = locator.bounding_box()
        steady = box and now and abs(now["x"] - box["x"]) < 0.5 and abs(now["y"] - box["y"]) < 0.5
        box = now
        if steady and locator.evaluate(
            """el => { const r = el.getBoundingClientRect();
                       const hit = document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2);
                       return Boolean(hit) && (hit === el || el.contains(hit)); }"""
        ):
            return box
    return box
