"""Driving the real explorer under Xvfb, as a user would: real X key presses and mouse drags (xdotool),
the window's own pixels (an X screen grab), and the files it writes. Every wait is for an observable
condition with a timeout, never a bare sleep.

Closing the window and dropping files on it speak the X protocols a window manager and a file manager
would (WM_DELETE_WINDOW, XDND), through ctypes and libX11.

The explorer is told (environment variables, docs/explorer.md) where to put screenshots, and to keep a
small JSON map of its panel widgets' rectangles (FRACTALVIEW_UI_MAP), so that a test can put the
pointer on the power slider without guessing coordinates.
"""

from __future__ import annotations

import ctypes
import json
import os
import random
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, ImageGrab

from fractalview.processes import stop

TOOLS = ("Xvfb", "xdotool")


def require_tools() -> None:
    missing = [tool for tool in TOOLS if shutil.which(tool) is None]
    if missing:
        pytest.fail(f"the explorer's end-to-end tests need {' and '.join(missing)} (Debian: apt-get install "
                    f"xvfb xauth xdotool, or scripts/install-system-deps.sh as root)", pytrace=False)


def wait_for(condition, timeout: float, what: str, interval: float = 0.05):
    """Poll `condition` until it returns something truthy; fail naming `what` after `timeout` seconds."""
    deadline = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what}")
        time.sleep(interval)


INPUTS = ("key", "keydown", "keyup", "type", "mousemove", "mousedown", "mouseup", "click")  # xdotool calls that send input
# Asleep this long after the last input was sent, the explorer has read it (frames_pass): it sleeps a whole
# wake.AWAKE_AFTER_INPUT_S after the last input it read, which came after the moment it was sent
RESTED_S = 0.9


class XServer:
    """A private Xvfb, started with -noreset: without it the server resets whenever its last client
    disconnects (each xdotool call is a client), and a connection made during a reset is refused, so one
    launch in a few dozen failed to open the display. The display number is drawn from a high range so
    as not to meet anyone else's server."""

    def __init__(self, width: int = 1024, height: int = 768):
        require_tools()
        problems = []
        for _ in range(10):
            number = random.randrange(1000, 30000)
            if self._start(number, width, height, problems):
                self.display = f":{number}"
                self.last_sent = 0.0  # time.time() of the last xdotool call that sent input (frames_pass)
                break
        else:
            raise AssertionError("Xvfb did not start: " + " | ".join(problems[-3:]))
        wait_for(self._answers, 20, f"the X server on {self.display} to answer")

    def _start(self, number: int, width: int, height: int, problems: list[str]) -> bool:
        read, write = os.pipe()
        self.process = subprocess.Popen(
            ["Xvfb", f":{number}", "-displayfd", str(write), "-screen", "0", f"{width}x{height}x24",
             "-nolisten", "tcp", "-noreset"], pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        os.close(write)
        with os.fdopen(read, "rb") as ready:
            said = ready.readline()  # written once the server accepts connections; empty if it died
        if said.strip() == str(number).encode():
            return True
        self.process.wait(10)
        problems.append(self.process.stderr.read().decode(errors="replace").strip()[-300:])
        return False

    def _answers(self) -> bool:
        if self.process.poll() is not None:
            raise AssertionError(f"Xvfb {self.display} exited: {self.process.stderr.read().decode(errors='replace')}")
        probe = subprocess.run(["xdotool", "getdisplaygeometry"], capture_output=True, timeout=10,
                               env={**os.environ, "DISPLAY": self.display})
        return probe.returncode == 0

    def state(self) -> str:
        if self.process.poll() is not None:
            return f"exited with {self.process.returncode}: {self.process.stderr.read().decode(errors='replace')}"
        socket = Path(f"/tmp/.X11-unix/X{self.display[1:]}")
        return f"running, socket {'present' if socket.exists() else 'MISSING'}, answers: {self._answers()}"

    def xdotool(self, *args: str, timeout: float = 20) -> str:
        if args[0] in INPUTS:  # before: the explorer may read the input before xdotool has exited
            self.last_sent = time.time()
        result = subprocess.run(["xdotool", *map(str, args)], capture_output=True, text=True, timeout=timeout,
                                env={**os.environ, "DISPLAY": self.display})
        if result.returncode != 0 and args[0] != "search":
            raise AssertionError(f"xdotool {' '.join(map(str, args))}: {result.stderr.strip()}")
        return result.stdout

    def grab(self) -> np.ndarray:
        return np.asarray(ImageGrab.grab(xdisplay=self.display).convert("RGB"))

    def close_window(self, window: int) -> None:
        """Ask the window to close as a window manager's close button does: WM_DELETE_WINDOW."""
        with _Xlib(self.display) as x:
            x.client_message(window, x.atom("WM_PROTOCOLS"), [x.atom("WM_DELETE_WINDOW")])

    def drop_files(self, window: int, paths: list[Path], timeout: float = 20) -> None:
        """Drag files from a source window of ours and drop them on `window`, speaking XDND as a file
        manager does: Enter, Position, Drop, then hand over the text/uri-list when the target asks."""
        self.last_sent = time.time()  # a drop is input too (frames_pass)
        with _Xlib(self.display) as x:
            source = x.lib.XCreateSimpleWindow(x.dpy, x.lib.XDefaultRootWindow(x.dpy), 0, 0, 1, 1, 0, 0, 0)
            selection, uri_list = x.atom("XdndSelection"), x.atom("text/uri-list")
            x.lib.XSetSelectionOwner(x.dpy, selection, source, 0)
            x.client_message(window, x.atom("XdndEnter"), [source, 5 << 24, uri_list, 0, 0])
            x.client_message(window, x.atom("XdndPosition"), [source, 0, (100 << 16) | 100, 0, x.atom("XdndActionCopy")])
            x.client_message(window, x.atom("XdndDrop"), [source, 0, 0, 0, 0])
            data = "".join(f"file://{Path(p).resolve()}\r\n" for p in paths).encode()
            request = x.wait_event(30, timeout)  # SelectionRequest: the target asks for the data
            assert request is not None, "the window never asked for the dropped data"
            r = request.xselectionrequest
            x.lib.XChangeProperty(x.dpy, r.requestor, r.property, r.target, 8, 0, data, len(data))
            reply = _XEvent()
            reply.xselection.type = 31  # SelectionNotify
            reply.xselection.requestor, reply.xselection.selection = r.requestor, r.selection
            reply.xselection.target, reply.xselection.property, reply.xselection.time = r.target, r.property, r.time
            x.lib.XSendEvent(x.dpy, r.requestor, 0, 0, ctypes.byref(reply))
            x.lib.XFlush(x.dpy)
            finished = x.wait_event(33, timeout)  # XdndFinished
            assert finished is not None, "the window never finished the drop"
            x.lib.XDestroyWindow(x.dpy, source)

    def stop(self) -> None:
        stop(self.process)


class _ClientMessage(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong), ("send_event", ctypes.c_int),
                ("display", ctypes.c_void_p), ("window", ctypes.c_ulong), ("message_type", ctypes.c_ulong),
                ("format", ctypes.c_int), ("data", ctypes.c_long * 5)]


class _SelectionRequest(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong), ("send_event", ctypes.c_int),
                ("display", ctypes.c_void_p), ("owner", ctypes.c_ulong), ("requestor", ctypes.c_ulong),
                ("selection", ctypes.c_ulong), ("target", ctypes.c_ulong), ("property", ctypes.c_ulong),
                ("time", ctypes.c_ulong)]


class _Selection(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong), ("send_event", ctypes.c_int),
                ("display", ctypes.c_void_p), ("requestor", ctypes.c_ulong), ("selection", ctypes.c_ulong),
                ("target", ctypes.c_ulong), ("property", ctypes.c_ulong), ("time", ctypes.c_ulong)]


class _XEvent(ctypes.Union):
    _fields_ = [("type", ctypes.c_int), ("xclient", _ClientMessage), ("xselectionrequest", _SelectionRequest),
                ("xselection", _Selection), ("pad", ctypes.c_long * 24)]


class _Xlib:
    """Just enough of libX11 through ctypes for a window manager's close and a file manager's drop."""

    def __init__(self, display: str):
        lib = self.lib = ctypes.cdll.LoadLibrary("libX11.so.6")
        vp, ul = ctypes.c_void_p, ctypes.c_ulong
        lib.XOpenDisplay.restype, lib.XOpenDisplay.argtypes = vp, [ctypes.c_char_p]
        lib.XInternAtom.restype, lib.XInternAtom.argtypes = ul, [vp, ctypes.c_char_p, ctypes.c_int]
        lib.XSendEvent.argtypes = [vp, ul, ctypes.c_int, ctypes.c_long, vp]
        lib.XDefaultRootWindow.restype, lib.XDefaultRootWindow.argtypes = ul, [vp]
        lib.XCreateSimpleWindow.restype = ul
        lib.XCreateSimpleWindow.argtypes = [vp, ul, ctypes.c_int, ctypes.c_int, ctypes.c_uint, ctypes.c_uint,
                                            ctypes.c_uint, ul, ul]
        lib.XSetSelectionOwner.argtypes = [vp, ul, ul, ul]
        lib.XChangeProperty.argtypes = [vp, ul, ul, ul, ctypes.c_int, ctypes.c_int, ctypes.c_char_p, ctypes.c_int]
        lib.XPending.argtypes = lib.XFlush.argtypes = lib.XCloseDisplay.argtypes = [vp]
        lib.XNextEvent.argtypes = [vp, vp]
        lib.XDestroyWindow.argtypes = [vp, ul]
        self.dpy = lib.XOpenDisplay(display.encode())
        assert self.dpy, f"cannot open X display {display}"

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.lib.XCloseDisplay(self.dpy)

    def atom(self, name: str) -> int:
        return self.lib.XInternAtom(self.dpy, name.encode(), 0)

    def client_message(self, window: int, message_type: int, data: list[int]) -> None:
        event = _XEvent()
        event.xclient.type = 33  # ClientMessage
        event.xclient.window, event.xclient.message_type, event.xclient.format = window, message_type, 32
        for i, value in enumerate(data):
            event.xclient.data[i] = value
        self.lib.XSendEvent(self.dpy, window, 0, 0, ctypes.byref(event))
        self.lib.XFlush(self.dpy)

    def wait_event(self, event_type: int, timeout: float) -> _XEvent | None:
        deadline = time.monotonic() + timeout
        event = _XEvent()
        while time.monotonic() < deadline:
            while self.lib.XPending(self.dpy):
                self.lib.XNextEvent(self.dpy, ctypes.byref(event))
                if event.type == event_type:
                    return event
            time.sleep(0.02)
        return None


class Explorer:
    """One `fractalview [SCENE]` process on the X server, with its files in `folder`."""

    def __init__(self, x: XServer, folder: Path, scene: str | os.PathLike | None, size=(640, 400),
                 samples: int = 1, env: dict[str, str] | None = None, cwd: Path | None = None):
        self.x, self.folder = x, Path(folder)
        self.shots = self.folder / "shots"
        self.ui_path = self.folder / "ui.json"
        self.log_path = self.folder / "frames.log"
        self.folder.mkdir(parents=True, exist_ok=True)
        environment = {**os.environ, "DISPLAY": x.display, "FRACTALVIEW_SCREENSHOTS": str(self.shots),
                       "FRACTALVIEW_WINDOW": f"{size[0]}x{size[1]}", "FRACTALVIEW_SAMPLES": str(samples),
                       "FRACTALVIEW_UI_MAP": str(self.ui_path), "FRACTALVIEW_FRAME_LOG": str(self.log_path),
                       "FRACTALVIEW_BOOKMARKS": str(self.folder / "bookmarks.toml"),
                       "FRACTALVIEW_RECENT": str(self.folder / "recent.toml"),
                       # the idle work (effect costs, precompiling; tested in test_explorer_units) compiles,
                       # which blocks a frame for over 10 s with both cores busy: a panel flow would wait on it
                       "FRACTALVIEW_IDLE_WORK": "0", **(env or {})}
        args = [sys.executable, "-m", "fractalview"] + ([str(scene)] if scene is not None else [])
        self.output = open(self.folder / "explorer.out", "w")
        self.process = subprocess.Popen(args, env=environment, stdout=self.output, stderr=subprocess.STDOUT,
                                        cwd=cwd or self.folder)
        self.window = int(wait_for(self._find_window, 60, "the explorer's window").split()[0])
        wait_for(lambda: self.ui_path.exists(), 60, "the explorer's first frame")
        x.xdotool("windowfocus", "--sync", self.window)
        # Xvfb's pointer starts at the screen's centre, over the status bar of a 640x400 window: a long
        # note there shows its tooltip over the fractal, which a grab of the picture would then hold
        x.xdotool("mousemove", int(size[0] * 0.85), int(size[1] * 0.4))

    def _find_window(self):
        if self.process.poll() is not None:
            raise AssertionError(f"the explorer exited with {self.process.returncode}:\n{self.text_output()}"
                                 f"\n(X server {self.x.display}: {self.x.state()})")
        return self.x.xdotool("search", "--name", "^fractalview").strip()

    def text_output(self) -> str:
        self.output.flush()
        return (self.folder / "explorer.out").read_text()

    # --- what it shows ----------------------------------------------------------------------------------

    def ui(self) -> dict:
        for _ in range(20):
            try:
                return json.loads(self.ui_path.read_text())
            except (json.JSONDecodeError, FileNotFoundError):
                time.sleep(0.02)
        raise AssertionError("the UI map stayed unreadable")

    def widget(self, name: str) -> list[float]:
        """Where a panel widget is, once the panel has held it still for a few frames (counted, not
        timed: a loaded machine may draw one frame in a second, with scroll events still queued)."""
        def steady():
            first = self.ui()
            rect = first["widgets"].get(name)
            if not rect:
                return None
            self.frames_pass(3)
            return rect if rect == self.ui()["widgets"].get(name) else None
        return wait_for(steady, 60, f"panel widget {name} to be shown and stay put")

    def frames_pass(self, count: int = 2, timeout: float = 60) -> None:
        """Wait until the explorer has drawn `count` more frames, or has fallen asleep since it was sent
        its last input, so that it has seen what was sent. It sleeps only after a second without input
        (explorer/wake.py), drawing frames all along, so asleep at RESTED_S or more after that input it
        has read it. Input that makes no event (the pointer moved where it is) would leave it asleep:
        move_pointer always makes one."""
        start, sent = self.ui()["frame"], self.x.last_sent

        def passed():
            ui = self.ui()
            return ui["frame"] >= start + count or (ui["asleep"] is not None and ui["asleep"] > sent + RESTED_S)
        wait_for(passed, timeout, f"{count} frames to be drawn")

    def reveal(self, name: str) -> list[float]:
        """Scroll the panel (mouse wheel over it) until the widget is inside it; its rectangle."""
        for _ in range(12):
            rect = self.widget(name)
            px, py, pw, ph = self.ui()["widgets"]["panel"]
            top, bottom = py + 24, py + ph - 6
            if rect[1] >= top and rect[1] + rect[3] <= bottom:
                return rect
            below = rect[1] + rect[3] > bottom
            distance = rect[1] + rect[3] - bottom if below else top - rect[1]
            self.move_pointer(px + pw / 2, py + ph / 2)
            self.frames_pass()  # a wheel the explorer reads before it sees the pointer here dollies the camera
            clicks = max(1, min(20, int(distance // 60) + 1))  # a notch scrolls a few lines
            self.x.xdotool("click", "--repeat", clicks, "--delay", 30, 5 if below else 4)
        raise AssertionError(f"could not scroll panel widget {name} into view")

    def wait(self, condition, timeout: float, what: str):
        """wait_for, saying on failure what the explorer's panel showed."""
        try:
            return wait_for(condition, timeout, what)
        except AssertionError as exc:
            ui = self.ui()
            shown = {k: ui.get(k) for k in ("phase", "message", "problems", "typing", "fields")}
            raise AssertionError(f"{exc}; the explorer showed {shown}") from None

    def frames(self) -> list[dict]:
        return [json.loads(line) for line in self.log_path.read_text().splitlines() if line.strip()]

    def steady_scene(self, unlike: dict | None = None, what: str = "the scene to change", timeout: float = 60):
        """The explorer's scene once it differs from `unlike` (if given) and has stopped changing: the
        view is no longer moving and two looks a few frames apart agree."""
        if unlike is not None:
            wait_for(lambda: self.ui()["scene"] != unlike, timeout, what)

        def steady():
            first = self.ui()
            if first["phase"] == "moving":
                return None
            time.sleep(0.2)
            return first["scene"] if self.ui()["scene"] == first["scene"] else None
        return wait_for(steady, timeout, f"{what}: to settle")

    def wait_phase(self, phase: str, timeout: float = 60) -> None:
        wait_for(lambda: self.ui()["phase"] == phase, timeout, f"the view to be {phase}")

    def window_pixels(self) -> np.ndarray:
        w, h = self.ui()["window"]
        return self.x.grab()[:h, :w]

    def shots_taken(self) -> list[Path]:
        return sorted(self.shots.glob("*.png")) if self.shots.exists() else []

    # --- input ------------------------------------------------------------------------------------------

    def key(self, *keys: str) -> None:
        self.x.xdotool("key", "--delay", "60", *keys)

    def hold(self, key: str, seconds: float) -> None:
        self.x.xdotool("keydown", key)
        try:
            time.sleep(seconds)  # holding a key for a while is the input itself
        finally:
            self.x.xdotool("keyup", key)

    def move_pointer(self, x: float, y: float) -> None:
        """By way of the pixel beside, so that the explorer has an event to wake to even if the pointer
        is there already (frames_pass)."""
        self.x.xdotool("mousemove", int(x) + 1, int(y), "mousemove", int(x), int(y))

    def drag(self, start, end, button: int = 1, steps: int = 8, step_s: float = 0.05) -> None:
        self.move_pointer(*start)
        self.frames_pass()  # let a frame see the pointer where the press will be
        self.x.xdotool("mousedown", button)
        for i in range(1, steps + 1):
            f = i / steps
            self.move_pointer(start[0] + (end[0] - start[0]) * f, start[1] + (end[1] - start[1]) * f)
            time.sleep(step_s)
        self.x.xdotool("mouseup", button)

    def click(self, x: float, y: float) -> None:
        self.move_pointer(x, y)
        self.frames_pass()
        self.x.xdotool("click", 1)

    def screenshot(self, key: str = "p", timeout: float = 60) -> Path:
        """Press the screenshot key and wait for the new file (written atomically, so complete)."""
        before = set(self.shots_taken())
        self.key(key)
        new = wait_for(lambda: sorted(set(self.shots_taken()) - before), timeout, "a new screenshot file")
        assert len(new) == 1, f"one key press wrote {len(new)} screenshots"
        return new[0]

    # --- ending -----------------------------------------------------------------------------------------

    def close(self, timeout: float = 30, discard: bool = True) -> int:
        """Close the window like a window manager would; the exit status. With unsaved changes the
        explorer asks "Quit without saving?" first: `discard` answers Quit."""
        self.x.close_window(self.window)
        try:
            asked = wait_for(lambda: "exited" if self.process.poll() is not None else
                             "asked" if "confirm.quit" in self.ui()["widgets"] else None, timeout,
                             "the explorer to exit or to ask about unsaved changes")
            if asked == "asked" and discard:
                x, y, w, h = self.widget("confirm.quit")
                self.click(x + w / 2, y + h / 2)
            return self.process.wait(timeout)
        finally:
            self.output.close()

    def kill(self) -> None:
        stop(self.process)
        if not self.output.closed:
            self.output.close()


def image(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGB"))


def surface_share(pixels: np.ndarray) -> float:
    """Share of pixels that are the fractal rather than sky: the sky is bluer than it is red."""
    pixels = pixels.astype(np.int16)
    return float(np.mean(pixels[..., 0] > pixels[..., 2]))
