"""Fixtures for the live-notebook test: JupyterLab on 127.0.0.1, and Debian's Chromium.

The server runs on a copy of ``book/`` in a temporary folder, with its own Jupyter config,
data, runtime and IPython folders there too: nothing it writes (saved notebooks with
outputs, checkpoints, workspaces, settings) reaches the repository. Anything the server or
its kernels try to fetch over HTTP(S) goes to a recording proxy on 127.0.0.1 (which refuses
it), so the test can tell that nothing tried to leave the machine. The server and every
kernel it started are stopped at the end of the session, whatever happened.

Chromium comes from ``tests/chromium.py`` (shared with tests/browser): the test skips
(saying why) when it is missing on a developer's machine and fails instead under CI=true.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import socket
import socketserver
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

import chromium
import pytest
import yaml
from chromium import stays_local

ROOT = Path(__file__).resolve().parents[2]
browser = chromium.browser  # the session fixture, shared with tests/browser
START_TIMEOUT_S = 90
STOP_TIMEOUT_S = 30

# JupyterLab options that keep it from reaching the internet: no news feed, no update check
# (both would fetch from the internet), and the read-only extension manager (the default one
# searches PyPI). The same options are in the Makefile's `make lab`.
OFFLINE_OPTIONS = [
    "--LabApp.news_url=None",
    "--LabApp.check_for_updates_class=jupyterlab.handlers.announcements.NeverCheckForUpdate",
    "--LabApp.extension_manager=readonly",
]

# User settings of the test's JupyterLab: don't ask about (or fetch) news; the notebook's
# default windowing mode is kept, so cells render as they would for a reader.
USER_SETTINGS = {
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
}


def toc_notebooks() -> list[str]:
    """The notebooks of ``_toc.yml`` in book order, as paths relative to the repository.

    Entries that are Markdown pages (``book/bibliography.md``) are not notebooks and are left
    out; an entry that names no file at all is an error.
    """
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    files: list[str] = []

    def walk(node):
        if isinstance(node, dict):
            for key in ("root", "file"):
                if isinstance(node.get(key), str):
                    files.append(node[key])
            for value in node.values():
                if isinstance(value, list | dict):
                    walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    walk(toc)
    notebooks = []
    for entry in files:
        stem = ROOT / entry
        if stem.with_suffix(".ipynb").is_file():
            notebooks.append(stem.with_suffix(".ipynb").relative_to(ROOT).as_posix())
        elif not stem.with_suffix(".md").is_file():
            raise FileNotFoundError(f"_toc.yml lists {entry!r}, which is neither .ipynb nor .md")
    return notebooks


def pytest_generate_tests(metafunc):
    """Parametrize ``notebook`` with every notebook of ``_toc.yml``, in book order."""
    if "notebook" in metafunc.fixturenames:
        notebooks = toc_notebooks()
        metafunc.parametrize("notebook", notebooks, ids=[Path(n).stem for n in notebooks])


class _RecordingProxy(socketserver.ThreadingTCPServer):
    """An HTTP(S) proxy on 127.0.0.1 that records each request line and refuses it."""

    daemon_threads = True
    allow_reuse_address = True

    def __init__(self):
        self.requests: list[str] = []
        super().__init__(("127.0.0.1", 0), _ProxyHandler)


class _ProxyHandler(socketserver.StreamRequestHandler):
    def handle(self):
        line = self.rfile.readline(4096).decode("latin-1").strip()
        if line:
            self.server.requests.append(line)
        self.wfile.write(
            b"HTTP/1.1 403 Forbidden\r\nContent-Length: 0\r\nConnection: close\r\n\r\n")


@dataclass
class Lab:
    """A running JupyterLab: its base URL, token, served folder and log."""

    url: str
    token: str
    root: Path
    log: Path
    process: subprocess.Popen
    proxy: _RecordingProxy
    kernel_pids: dict[int, str] = field(default_factory=dict)

    def api(self, method: str, path: str) -> object:
        request = urllib.request.Request(
            f"{self.url}{path}", method=method, headers={"Authorization": f"token {self.token}"}
        )
        opener = urllib.request.build_opener(urllib.request.ProxyHandler({}))
        with opener.open(request, timeout=10) as response:
            body = response.read()
        return json.loads(body) if body else None

    def log_text(self, start: int = 0) -> str:
        with open(self.log, encoding="utf-8", errors="replace") as stream:
            stream.seek(start)
            return stream.read()

    def log_size(self) -> int:
        return self.log.stat().st_size

    def remember_kernels(self) -> None:
        """Record the pids of the server's child processes (its kernels) for the teardown."""
        self.kernel_pids.update(_children(self.process.pid))

    def shutdown_kernels(self) -> None:
        self.remember_kernels()
        for kernel in self.api("GET", "api/kernels") or []:
            try:
                self.api("DELETE", f"api/kernels/{kernel['id']}")
            except urllib.error.HTTPError as error:  # already gone
                if error.code != 404:
                    raise


def _stat(pid: int) -> list[str] | None:
    """The fields of /proc/PID/stat after the command name (state first), or None."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None


def _children(pid: int) -> dict[int, str]:
    """The direct children of ``pid`` with their start times (Linux /proc; empty elsewhere).

    The start time tells a kernel from a later process that happens to reuse its pid.
    """
    children = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        fields = _stat(int(stat.parent.name))
        if fields and int(fields[1]) == pid:
            children[int(stat.parent.name)] = fields[19]
    return children


def _alive(pid: int, started: str) -> bool:
    """Whether the process ``pid`` that started at ``started`` still runs (zombies don't)."""
    fields = _stat(pid)
    return fields is not None and fields[19] == started and fields[0] != "Z"


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


# The browser window of the test: a common laptop screen. (The WebGL of plotly's 3D figures
# runs on the CPU here, through SwiftShader, and costs in proportion to the pixels drawn.)
VIEWPORT = {"width": 1024, "height": 768}


@dataclass
class LabContext:
    """The session's browser context, and the requests it refused to send off 127.0.0.1."""

    context: object
    foreign: list[str] = field(default_factory=list)

    def route(self, route):
        url = route.request.url
        if stays_local(url):
            route.continue_()
        else:
            self.foreign.append(url)
            route.abort()


@pytest.fixture(scope="session")
def lab_context(browser, lab):
    """One browser context for the session (its HTTP cache shared by the notebooks)."""
    context = browser.new_context(viewport=VIEWPORT)
    state = LabContext(context)
    context.route("**/*", state.route)
    yield state
    context.close()


@pytest.fixture(scope="session")
def lab(tmp_path_factory, browser):
    """JupyterLab serving a copy of book/ on 127.0.0.1 (free port, random token)."""
    base = tmp_path_factory.mktemp("lab")
    root = base / "root"
    shutil.copytree(
        ROOT / "book", root / "book",
        ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__", "_build"),
    )
    for name, settings in USER_SETTINGS.items():
        path = base / "config" / "lab" / "user-settings" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(settings), encoding="utf-8")

    proxy = _RecordingProxy()
    proxy_thread = threading.Thread(target=proxy.serve_forever, daemon=True)
    proxy_thread.start()
    proxy_url = f"http://127.0.0.1:{proxy.server_address[1]}"

    env = dict(os.environ)
    env.update(
        JUPYTER_CONFIG_DIR=str(base / "config"),
        JUPYTER_DATA_DIR=str(base / "data"),
        JUPYTER_RUNTIME_DIR=str(base / "runtime"),
        IPYTHONDIR=str(base / "ipython"),
        HTTP_PROXY=proxy_url, HTTPS_PROXY=proxy_url, ALL_PROXY=proxy_url,
        http_proxy=proxy_url, https_proxy=proxy_url, all_proxy=proxy_url,
        NO_PROXY="127.0.0.1,localhost", no_proxy="127.0.0.1,localhost",
    )
    port, token = _free_port(), secrets.token_hex(16)
    log = base / "server.log"
    command = [
        sys.executable, "-m", "jupyter", "lab", "--no-browser",
        "--ip=127.0.0.1", f"--port={port}", "--ServerApp.port_retries=0",
        f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}",
        "--ServerApp.allow_root=True", "--ServerApp.terminals_enabled=False",
        # window.jupyterapp: the test runs cells and reads outputs through JupyterLab's API.
        "--LabApp.expose_app_in_browser=True",
        # Should this process outlive the test (killed runner), it stops by itself.
        "--ServerApp.shutdown_no_activity_timeout=900",
        "--MappingKernelManager.cull_idle_timeout=600",
        *OFFLINE_OPTIONS,
    ]
    with open(log, "wb") as out:
        process = subprocess.Popen(
            command, cwd=base, env=env, stdout=out, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, start_new_session=True,
        )
    server = Lab(f"http://127.0.0.1:{port}/", token, root, log, process, proxy)
    try:
        deadline = time.monotonic() + START_TIMEOUT_S
        while True:
            if process.poll() is not None:
                pytest.fail(f"JupyterLab exited ({process.returncode}):\n{server.log_text()}",
                            pytrace=False)
            try:
                server.api("GET", "api/status")
                break
            except (urllib.error.URLError, ConnectionError, TimeoutError):
                if time.monotonic() > deadline:
                    pytest.fail(f"JupyterLab did not answer in {START_TIMEOUT_S} s:\n"
                                f"{server.log_text()}", pytrace=False)
                time.sleep(0.3)
        yield server
    finally:
        _stop(server)
        proxy.shutdown()
        proxy.server_close()
        proxy_thread.join(timeout=5)


def _stop(server: Lab) -> None:
    """Shut the kernels down through the API, stop the server, then check nothing is left."""
    process = server.process
    if process.poll() is None:
        try:
            server.shutdown_kernels()
        except Exception as error:  # noqa: BLE001 - keep stopping whatever happened
            print(f"could not shut the kernels down through the API: {error}")
        server.remember_kernels()
        process.send_signal(signal.SIGTERM)  # the server also stops its kernels on SIGTERM
        try:
            process.wait(timeout=STOP_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)  # the server's own process group
            process.wait(timeout=STOP_TIMEOUT_S)
    deadline = time.monotonic() + STOP_TIMEOUT_S
    left = {pid: t for pid, t in server.kernel_pids.items() if _alive(pid, t)}
    while left and time.monotonic() < deadline:
        time.sleep(0.2)
        left = {pid: t for pid, t in left.items() if _alive(pid, t)}
    for pid in left:  # kernels run in sessions of their own: end them one by one, by pid
        os.kill(pid, signal.SIGKILL)
    assert not left, f"kernels still running after the server stopped: {sorted(left)}"
