"""Headless Chromium driven over the Chrome DevTools protocol, for testing and timing the HTML report.

Uses --remote-debugging-pipe (file descriptors 3 and 4, NUL-separated JSON),
so it needs nothing but the standard library and a chromium binary. No browser
is ever downloaded: `find_chromium()` looks for an installed one only.

    with Browser() as browser:
        page = browser.open(Path("reports/html/index.html").resolve().as_uri())
        page.evaluate("document.title")
        page.screenshot(Path("shot.png"))
"""

from __future__ import annotations

import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

CANDIDATES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable", "chrome")
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--disable-extensions", "--disable-default-apps",
         "--no-default-browser-check", "--mute-audio", "--hide-scrollbars")


def find_chromium():
    """The path of an installed Chromium or Chrome (CLAIMCHECK_CHROMIUM first), or None."""
    explicit = os.environ.get("CLAIMCHECK_CHROMIUM")
    if explicit and Path(explicit).exists():
        return explicit
    for name in CANDIDATES:
        found = shutil.which(name)
        if found:
            return found
    return None


class BrowserError(RuntimeError):
    pass


class Browser:
    """One headless browser process with a fresh profile; close() (or `with`) ends it and removes the profile."""

    def __init__(self, executable=None, width=1280, height=900, timeout=60.0):
        self.executable = executable or find_chromium()
        if not self.executable:
            raise BrowserError("no chromium found (install Debian's chromium, or set CLAIMCHECK_CHROMIUM)")
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="claimcheck-chromium-")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        # Move the child's ends above 10, so that dup2 onto 3 and 4 cannot clobber one another.
        child_r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
        child_w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
        os.close(to_browser_r)
        os.close(from_browser_w)

        def wire():
            os.dup2(child_r, 3)
            os.dup2(child_w, 4)

        args = [self.executable, *FLAGS, f"--user-data-dir={self.profile}", f"--window-size={width},{height}",
                "--remote-debugging-pipe", "about:blank"]
        self.process = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.PIPE, pass_fds=(3, 4, child_r, child_w), preexec_fn=wire)
        os.close(child_r)
        os.close(child_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []

    # -- protocol ---------------------------------------------------------------------------------
    def _send(self, method, params=None, session=None):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        return self._next_id

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.monotonic() > deadline:
                raise BrowserError("timed out waiting for the browser")
            ready, _, _ = select.select([self._from_browser], [], [], max(0.0, min(1.0, deadline - time.monotonic())))
            if not ready:
                if self.process.poll() is not None:
                    raise BrowserError(f"the browser exited ({self.process.returncode}): {self._stderr()}")
                continue
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise BrowserError(f"the browser closed the pipe: {self._stderr()}")
            self._buffer += chunk
        raw, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(raw)

    def _stderr(self):
        try:
            return self.process.stderr.read().decode(errors="replace")[-2000:] if self.process.poll() is not None else ""
        except Exception:  # pragma: no cover
            return ""

    def call(self, method, params=None, session=None, timeout=None):
        """Send a command and wait for its result; events that arrive meanwhile are kept in self.events."""
        wanted = self._send(method, params, session)
        deadline = time.monotonic() + (timeout or self.timeout)
        while True:
            message = self._read_message(deadline)
            if message.get("id") == wanted:
                if "error" in message:
                    raise BrowserError(f"{method}: {message['error']}")
                return message.get("result", {})
            if "method" in message:
                self.events.append(message)

    def wait_for(self, method, session=None, timeout=None, since=0):
        """The first event `method` (of that session) received after index `since` of self.events."""
        deadline = time.monotonic() + (timeout or self.timeout)
        index = since
        while True:
            while index < len(self.events):
                event = self.events[index]
                index += 1
                if event["method"] == method and (session is None or event.get("sessionId") == session):
                    return event
            message = self._read_message(deadline)
            if "method" in message:
                self.events.append(message)

    # -- pages -------------------------------------------------------------------------------------
    def open(self, url, timeout=None):
        """A new tab with console, exception and network events recorded, navigated to url and loaded."""
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        page = Page(self, session, target)
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(f"{domain}.enable", session=session)
        page.navigate(url, timeout=timeout)
        return page

    def close(self):
        if self.process.poll() is None:
            try:
                self._send("Browser.close")
                self.process.wait(timeout=10)
            except Exception:
                self.process.kill()
                self.process.wait()
        for fd in (self._to_browser, self._from_browser):
            try:
                os.close(fd)
            except OSError:
                pass
        if self.process.stderr:
            self.process.stderr.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Page:
    def __init__(self, browser, session, target):
        self.browser, self.session, self.target = browser, session, target
        self.load_seconds = None

    def navigate(self, url, timeout=None):
        """Go to url and wait for its load event; self.load_seconds is the wall time from request to load."""
        since = len(self.browser.events)
        start = time.perf_counter()
        result = self.browser.call("Page.navigate", {"url": url}, session=self.session)
        if result.get("errorText"):
            raise BrowserError(f"navigation to {url} failed: {result['errorText']}")
        self.browser.wait_for("Page.loadEventFired", session=self.session, timeout=timeout, since=since)
        self.load_seconds = time.perf_counter() - start
        return self.load_seconds

    def evaluate(self, expression):
        """The value of a JavaScript expression (returned by value; promises awaited)."""
        result = self.browser.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                        "awaitPromise": True}, session=self.session)
        if "exceptionDetails" in result:
            raise BrowserError(f"{expression!r} threw: {result['exceptionDetails'].get('exception', {}).get('description') or result['exceptionDetails'].get('text')}")
        return result["result"].get("value")

    def screenshot(self, path, full_page=False):
        params = {"format": "png"}
        if full_page:
            metrics = self.browser.call("Page.getLayoutMetrics", session=self.session)
            size = metrics.get("cssContentSize") or metrics["contentSize"]
            params.update(captureBeyondViewport=True,
                          clip={"x": 0, "y": 0, "width": size["width"], "height": min(size["height"], 16000), "scale": 1})
        data = self.browser.call("Page.captureScreenshot", params, session=self.session)["data"]
        Path(path).write_bytes(base64.b64decode(data))
        return Path(path)

    def _events(self, *methods):
        return [e for e in self.browser.events if e.get("sessionId") == self.session and e["method"] in methods]

    def console_errors(self):
        """Console errors, uncaught exceptions and error log entries of this page, as text."""
        errors = []
        for event in self._events("Runtime.consoleAPICalled", "Runtime.exceptionThrown", "Log.entryAdded"):
            params = event["params"]
            if event["method"] == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                errors.append(" ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
            elif event["method"] == "Runtime.exceptionThrown":
                details = params.get("exceptionDetails", {})
                errors.append(details.get("exception", {}).get("description") or details.get("text", "exception"))
            elif event["method"] == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
                errors.append(params["entry"].get("text", ""))
        return errors

    def requests(self):
        """The URLs this page requested."""
        return [e["params"]["request"]["url"] for e in self._events("Network.requestWillBeSent")]
