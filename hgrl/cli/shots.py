"""Screenshots of a recording as a person sees it: the rerun web viewer served on 127.0.0.1,
opened in headless Chromium (Debian's `chromium`, software GL) driven over the DevTools
protocol, one PNG per requested time of the `sim_time` timeline (typed into the time panel's
time field, bottom right: rerun 0.41 takes no start time from a blueprint or from a URL of the
web viewer served this way). The browser's console is saved beside them; the exit code is 1
if it shows an error of the viewer (its ERROR log lines, uncaught exceptions).

    python -m hgrl.cli.shots data/recordings/I-p1.0-hgrl-s0-d900-s100.rrd --times 60 300 600 --out data/runs/shots

Each screenshot waits in real time for the viewer to load and draw: until the viewer has started
and three captures in a row are the same picture, at most `--wait-s` (default 60 s: software
rendering here is slow; a plain `chromium --screenshot` captures a blank page)."""

from __future__ import annotations

import argparse
import base64
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.parse
from pathlib import Path

from hgrl.cli.common import free_port, start_rerun
from hgrl.config import ConfigError

CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-quic",
    "--use-gl=angle",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--remote-debugging-pipe",
)


class DevTools:
    """The DevTools protocol over Chromium's pipe (file descriptors 3 and 4 of the browser)."""

    def __init__(self, browser: str, user_dir: Path, size: tuple[int, int]):
        to_browser_r, self._w = os.pipe()
        self._r, from_browser_w = os.pipe()

        def fds() -> None:  # in the child: the browser reads fd 3 and writes fd 4
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        args = [browser, *CHROMIUM_FLAGS, f"--user-data-dir={user_dir}", f"--window-size={size[0]},{size[1]}"]
        self.proc = subprocess.Popen(
            args, preexec_fn=fds, pass_fds=(3, 4), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        )
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buf = b""
        self._id = 0
        self.events: list[dict] = []

    def call(self, method: str, session: str | None = None, **params) -> dict:
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params}
        if session is not None:
            msg["sessionId"] = session
        os.write(self._w, json.dumps(msg).encode() + b"\0")
        while True:
            reply = self._read()
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise RuntimeError(f"DevTools {method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def _read(self) -> dict:
        while b"\0" not in self._buf:
            chunk = os.read(self._r, 1 << 20)
            if not chunk:
                raise RuntimeError("the browser closed its DevTools pipe")
            self._buf += chunk
        raw, self._buf = self._buf.split(b"\0", 1)
        return json.loads(raw)

    def close(self) -> None:
        try:
            self.call("Browser.close")
        except (RuntimeError, OSError):
            pass
        self.proc.wait(timeout=30)


def _console_lines(events: list[dict]) -> list[str]:
    lines = []
    for e in events:
        if e.get("method") == "Runtime.consoleAPICalled":
            p = e["params"]
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
            lines.append(f"{p.get('type')}: {text}")
        elif e.get("method") == "Runtime.exceptionThrown":
            lines.append(f"exception: {e['params']['exceptionDetails'].get('text', '')}")
    return lines


def viewer_errors(lines: list[str]) -> list[str]:
    """The viewer's own errors among the console lines: its ERROR-level log lines and uncaught
    exceptions. Not the welcome screen's failed fetch of its examples (this machine's closed
    network) nor shader sources printed at debug level."""
    return [line for line in lines if " ERROR " in line or line.startswith("exception:")]


def _click(tools: DevTools, session: str, x: int, y: int) -> None:
    for kind in ("mousePressed", "mouseReleased"):
        tools.call("Input.dispatchMouseEvent", session, type=kind, x=x, y=y, button="left", clickCount=1)


def _key(tools: DevTools, session: str, key: str, code: str, vk: int, modifiers: int = 0, text: str = "") -> None:
    tools.call(
        "Input.dispatchKeyEvent",
        session,
        type="keyDown",
        key=key,
        code=code,
        windowsVirtualKeyCode=vk,
        modifiers=modifiers,
        text=text,
    )
    tools.call(
        "Input.dispatchKeyEvent",
        session,
        type="keyUp",
        key=key,
        code=code,
        windowsVirtualKeyCode=vk,
        modifiers=modifiers,
    )


def _seek(tools: DevTools, session: str, size: tuple[int, int], t: float) -> None:
    """Type `t` into the time panel's time field (its right end, on the bottom row)."""
    _click(tools, session, size[0] - 100, size[1] - 14)
    time.sleep(2.0)
    _key(tools, session, "a", "KeyA", 65, modifiers=2)  # select what the field holds
    tools.call("Input.insertText", session, text=f"{t:g}s")
    time.sleep(1.0)
    _key(tools, session, "Enter", "Enter", 13, text="\r")


def _drawn(tools: DevTools, session: str, wait_s: float, poll_s: float = 2.0, same: int = 3) -> bytes:
    """The page as a PNG once the viewer has started ("Wasm loaded" on the console) and `same`
    captures in a row, `poll_s` apart, are the same picture: it has loaded and drawn. At most
    `wait_s` of real time; then the last capture."""
    deadline, last, repeats = time.monotonic() + wait_s, b"", 0
    while True:
        time.sleep(poll_s)
        png = base64.b64decode(tools.call("Page.captureScreenshot", session, format="png")["data"])
        started = any("Wasm loaded" in line for line in _console_lines(tools.events))
        repeats = repeats + 1 if started and png == last else 1
        last = png
        if repeats >= same or time.monotonic() >= deadline:
            return png


def shoot(rrd: Path, times: list[float | None], out: Path, wait_s: float, size: tuple[int, int]) -> list[str]:
    """One PNG per time in `out` (`None`: the time the viewer opens at, `<stem>-open.png`);
    returns the browser console's lines."""
    browser = shutil.which("chromium") or shutil.which("chromium-headless-shell")
    if browser is None:
        raise SystemExit("error: no Chromium on PATH (Debian: apt-get install chromium)")
    web, grpc = free_port(), free_port()
    args = ["--serve-web", "--bind", "127.0.0.1", "--web-viewer-port", str(web), "--port", str(grpc), str(rrd)]
    try:
        server = start_rerun(args, web)
    except ConfigError as err:
        raise SystemExit(f"error: {err}") from None
    out.mkdir(parents=True, exist_ok=True)
    lines: list[str] = []
    try:
        time.sleep(5.0)  # the server loads the file
        with tempfile.TemporaryDirectory(prefix="hgrl-shots-") as user_dir:
            tools = DevTools(browser, Path(user_dir), size)
            try:
                for t in times:
                    source = f"rerun+http://127.0.0.1:{grpc}/proxy"
                    url = f"http://127.0.0.1:{web}/?url={urllib.parse.quote(source, safe='')}"
                    target = tools.call("Target.createTarget", url="about:blank")["targetId"]
                    session = tools.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
                    tools.call("Runtime.enable", session)
                    tools.call("Page.enable", session)
                    tools.call(
                        "Emulation.setDeviceMetricsOverride",
                        session,
                        width=size[0],
                        height=size[1],
                        deviceScaleFactor=1,
                        mobile=False,
                    )
                    tools.call("Page.navigate", session, url=url)
                    png = _drawn(tools, session, wait_s)  # real time: the viewer loads, decodes and draws
                    if t is None:  # as the viewer opens the recording
                        name = "open"
                    else:
                        _seek(tools, session, size, t)
                        png = _drawn(tools, session, min(wait_s, 20.0))  # and draws the new time
                        name = f"t{t:g}"
                    path = out / f"{rrd.stem}-{name}.png"
                    path.write_bytes(png)
                    print(f"wrote {path}", flush=True)
                    tools.call("Target.closeTarget", targetId=target)
            finally:
                lines = _console_lines(tools.events)
                tools.close()
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        server.wait(timeout=30)
    (out / f"{rrd.stem}-console.txt").write_text("\n".join(lines) + "\n")
    return lines


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m hgrl.cli.shots` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(
        prog="python -m hgrl.cli.shots", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("rrd", type=Path)
    p.add_argument("--times", type=float, nargs="+", default=[60.0, 300.0, 600.0], help="sim_time [s] of each shot")
    p.add_argument("--opening", action="store_true", help="also one shot as the viewer opens (`<stem>-open.png`)")
    p.add_argument("--out", type=Path, default=Path("data/runs/shots"))
    p.add_argument("--wait-s", type=float, default=60.0, help="at most this long for the viewer to draw [s]")
    p.add_argument("--size", type=int, nargs=2, default=[1600, 1000], metavar=("W", "H"))
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if not args.rrd.is_file():
        print(f"error: {args.rrd} does not exist", file=sys.stderr)
        return 2
    times = ([None] if args.opening else []) + args.times
    lines = shoot(args.rrd, times, args.out, args.wait_s, tuple(args.size))
    errors = viewer_errors(lines)
    for line in errors:
        print(f"console: {line}", file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
