"""`fractalview bench idle` (and the last phase of `bench explorer`): the real explorer window left alone.
The headless sessions of bench/explorer.py time the drawing; sleeping is the window loop's (app.py,
explorer/wake.py), so this runs `fractalview SCENE` itself on the display (or on an Xvfb of its own
where there is none), reads its frame log and UI map, and takes its CPU time from /proc:

1. launch to converged, then to asleep (the idle work, effect costs and precompiling, done);
2. asleep: CPU share of one core and frames drawn over WINDOW_S;
3. hidden (unmapped, as a minimised window is) while refining after a key: the same;
4. shown again and asleep: a key press, and the first frame after it.

Writes docs/explorer-idle.md.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ..library.paths import scenes_dir
from ..processes import stop

WINDOW_S = 10.0  # the measure: CPU share averaged over 10 s
SIZE = (1280, 720)
TARGET_CPU = 1.0  # percent of one core, asleep


class Failed(Exception):
    pass


def _wait(condition, timeout: float, what: str):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    raise Failed(f"timed out after {timeout:.0f} s waiting for {what}")


class _Display:
    """$DISPLAY, or a private Xvfb for the run."""

    def __init__(self):
        self.process = None
        self.name = os.environ.get("DISPLAY", "")
        if self.name:
            return
        if not shutil.which("Xvfb"):
            raise Failed("no display and no Xvfb to start one (scripts/install-system-deps.sh installs it)")
        read, write = os.pipe()
        self.process = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1600x900x24",
                                         "-nolisten", "tcp", "-noreset"], pass_fds=(write,),
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write)
        with os.fdopen(read, "rb") as ready:
            number = ready.readline().strip().decode()
        if not number:
            raise Failed("Xvfb did not start")
        self.name = f":{number}"

    def xdotool(self, *args) -> str:
        if not shutil.which("xdotool"):
            raise Failed("xdotool is needed to press a key and hide the window")
        done = subprocess.run(["xdotool", *map(str, args)], capture_output=True, text=True, timeout=30,
                              env={**os.environ, "DISPLAY": self.name})
        return done.stdout

    def close(self) -> None:
        if self.process is not None:
            stop(self.process)


class _Explorer:
    def __init__(self, display: _Display, scene: Path, folder: Path):
        self.display, self.folder = display, folder
        self.log, self.ui_path = folder / "frames.log", folder / "ui.json"
        env = {**os.environ, "DISPLAY": display.name, "FRACTALVIEW_WINDOW": f"{SIZE[0]}x{SIZE[1]}",
               "FRACTALVIEW_FRAME_LOG": str(self.log), "FRACTALVIEW_UI_MAP": str(self.ui_path),
               "FRACTALVIEW_SCREENSHOTS": str(folder / "shots"), "FRACTALVIEW_BOOKMARKS": str(folder / "b.toml"),
               "FRACTALVIEW_RECENT": str(folder / "r.toml")}
        self.started = time.monotonic()
        self.process = subprocess.Popen([sys.executable, "-m", "fractalview", str(scene)], env=env,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, cwd=folder)
        self.window = _wait(lambda: self._alive() and display.xdotool("search", "--name", "^fractalview").split(),
                            120, "the explorer's window")[0]

    def _alive(self) -> bool:
        if self.process.poll() is not None:
            raise Failed(f"the explorer exited with {self.process.returncode}")
        return True

    def frames(self) -> list[dict]:
        text = self.log.read_text() if self.log.exists() else ""
        return [json.loads(line) for line in text.splitlines() if line.strip()]

    def ui(self) -> dict:
        for _ in range(50):
            try:
                return json.loads(self.ui_path.read_text())
            except (OSError, json.JSONDecodeError):
                time.sleep(0.02)
        raise Failed("the UI map stayed unreadable")

    def cpu_s(self) -> float:
        with open(f"/proc/{self.process.pid}/stat") as stat:
            fields = stat.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def watch(self, seconds: float) -> tuple[float, int]:
        """CPU share of one core (percent) and frames drawn over `seconds`."""
        self._alive()
        cpu, frames, t = self.cpu_s(), len(self.frames()), time.monotonic()
        time.sleep(seconds)  # the measurement is of what happens meanwhile
        wall = time.monotonic() - t
        return 100.0 * (self.cpu_s() - cpu) / wall, len(self.frames()) - frames

    def close(self) -> None:
        stop(self.process, 20)


def measure(scene: Path) -> dict:
    display = _Display()
    folder = Path(tempfile.mkdtemp(prefix="fractalview-idle-"))
    app = None
    try:
        app = _Explorer(display, scene, folder)
        result = {"load_start": _loadavg()}
        _wait(lambda: app.ui().get("phase") == "converged", 300, "the view to converge")
        result["converged_s"] = time.monotonic() - app.started
        _wait(lambda: app.ui().get("asleep"), 600, "the explorer to fall asleep (idle work done)")
        result["asleep_s"] = time.monotonic() - app.started
        result["costs_ms"] = app.frames()[-1]["costs_ms"]
        result["asleep_cpu"], result["asleep_frames"] = app.watch(WINDOW_S)

        display.xdotool("windowfocus", "--sync", app.window)
        display.xdotool("key", "w")  # a step forward: the view has refining to do
        _wait(lambda: app.ui().get("phase") != "converged", 60, "the key to move the view")
        display.xdotool("windowunmap", "--sync", app.window)
        result["hidden_phase"] = app.frames()[-1]["phase"]
        result["hidden_cpu"], result["hidden_frames"] = app.watch(WINDOW_S)
        display.xdotool("windowmap", "--sync", app.window)

        display.xdotool("windowfocus", "--sync", app.window)
        focused = time.time()  # imgui takes the focus in a frame: asleep after that one
        _wait(lambda: (app.ui().get("asleep") or 0) > focused, 600, "the explorer to fall asleep again")
        count = len(app.frames())
        pressed = time.monotonic()
        display.xdotool("key", "w")
        _wait(lambda: len(app.frames()) > count, 60, "a frame after the key")
        result["key_to_frame_s"] = time.monotonic() - pressed
        first = app.frames()[count]
        result["key_frame_phase"], result["key_frame_ms"] = first["phase"], first["frame_ms"]
        result["load_end"] = _loadavg()
        return result
    finally:
        if app is not None:
            app.close()
        display.close()
        shutil.rmtree(folder, ignore_errors=True)


def _loadavg() -> str:
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "unknown"


def report(result: dict, scene: str, machine: str) -> str:
    ok = lambda good: "met" if good else "**missed**"  # noqa: E731
    costs = "; ".join(f"{k} {v} ms" for k, v in sorted(result["costs_ms"].items())) or "none"
    rows = [
        ("launch to converged", f"{result['converged_s']:.1f} s", ""),
        ("launch to asleep (effect costs measured, neighbours compiled)", f"{result['asleep_s']:.1f} s",
         f"costs shown: {costs}"),
        (f"asleep, {WINDOW_S:.0f} s", f"{result['asleep_cpu']:.2f}% of a core, {result['asleep_frames']} frames",
         f"target at most {TARGET_CPU:.0f}% and no frames: "
         f"{ok(result['asleep_cpu'] <= TARGET_CPU and result['asleep_frames'] == 0)}"),
        (f"hidden (unmapped) while {result['hidden_phase']}, {WINDOW_S:.0f} s",
         f"{result['hidden_cpu']:.2f}% of a core, {result['hidden_frames']} frames",
         f"target no frames (one may end that began before the unmap): {ok(result['hidden_frames'] <= 1)}"),
        ("a key press while asleep, to the end of the next frame",
         f"{result['key_to_frame_s']:.3f} s ({result['key_frame_ms']:.0f} ms frame)",
         f"that frame: {result['key_frame_phase']} (target: the first frame moves: "
         f"{ok(result['key_frame_phase'] == 'moving')})"),
    ]
    lines = [
        "# The explorer left alone: does it sleep?",
        "",
        f"`fractalview scenes/{scene}.toml` in a real window of {SIZE[0]}x{SIZE[1]} (explorer/wake.py decides when the loop "
        "sleeps), with its own settings: the effect costs measured and the neighbours' programs compiled in "
        "idle time, as a user has them. CPU time from /proc (user and system, all threads) over wall time; "
        "frames from the frame log. Hidden: `xdotool windowunmap`, as a window manager unmaps a minimised "
        "window, right after a key moved the view, so that it had refining left to do.",
        "",
        f"Machine: {machine}. Load average (1, 5, 15 min) {result['load_start']} at the start, "
        f"{result['load_end']} at the end.",
        "",
        "| what | measured | |",
        "|---|---|---|",
        *[f"| {a} | {b} | {c} |" for a, b, c in rows],
        "",
        "Asleep, the loop waits for events and looks at the shader files twice a second (hot reload), a "
        "gamepad's sticks twenty times a second where one is plugged in; each look costs well under a "
        "millisecond. Rerun: `fractalview bench idle` (a part of `fractalview bench explorer`).",
        "",
    ]
    return "\n".join(lines)


def run(out: Path, scene: str = "mandelbulb") -> int:
    """Measure and write explorer-idle.md into `out`; 0 on success, 1 when a target is missed, 2 when it
    cannot run here (no display)."""
    from .. import default_renderer
    from .timing import machine_description
    path = scenes_dir() / f"{scene}.toml"
    try:
        result = measure(path.resolve())
    except Failed as exc:
        print(f"fractalview bench idle: {exc}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    (out / "explorer-idle.md").write_text(report(result, scene, machine_description(default_renderer())))
    print(f"wrote {out / 'explorer-idle.md'}: asleep {result['asleep_cpu']:.2f}% of a core, "
          f"{result['asleep_frames']} frames in {WINDOW_S:.0f} s; hidden {result['hidden_frames']} frames")
    met = result["asleep_cpu"] <= TARGET_CPU and result["asleep_frames"] == 0 and result["hidden_frames"] <= 1 \
        and result["key_frame_phase"] == "moving"
    return 0 if met else 1
