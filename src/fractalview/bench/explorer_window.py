"""The real window's frame while flying, part by part (issue 26: at most 5 ms a frame outside the
fractal at 1280x720; the preview while flying at least twice as wide as before). A part of `fractalview
bench explorer` (--only window), since the issue's targets are that benchmark's: the headless sessions
time the fractal's draws, this the rest of the window's frame, which only a real window has.

Per scene: `fractalview SCENE` on a private Xvfb at 1280x720 with a frame log (FRACTALVIEW_FRAME_LOG,
whose "parts_ms" with a log waits for each part's GL work before the next: explorer/frame_parts.py) and
no idle work (FRACTALVIEW_IDLE_WORK=0: no effect costs or precompiling in the frames); wait for the log
to say converged, then hold W for HOLD_S (xdotool keydown/keyup, real key events to the focused
window). Over the frames of the hold that are moving and drew: the median of each part, of frame_ms less
the fractal's part ("outside"), of the preview's width, and the frames per second from the log's times.
"""

from __future__ import annotations

import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ..processes import stop
from .explorer_idle import Failed, _wait

SIZE = (1280, 720)
HOLD_S = 3.0
PARTS = ("input", "panel", "fractal", "present", "imgui", "swap", "rest")
TARGET_OUTSIDE_MS = 5.0
# Median preview width flying headless at 1280x720 before issue 26's changes (docs/explorer-bench.md at
# 64c2d3a, 2 AMD EPYC cores): the target is twice it
BEFORE_WIDTH = {"mandelbulb": 200, "menger": 560, "hybrid_mandelbox_mandelbulb": 120, "menger_and_sphere": 520}


def summarize(frames: list[dict]) -> dict:
    """The figures of a hold from its frame log's lines: the moving frames that drew."""
    moving = [f for f in frames if f.get("phase") == "moving" and f.get("jobs", 0) > 0 and "parts_ms" in f]
    if not moving:
        return {"frames": 0}
    parts = {p: statistics.median(f["parts_ms"].get(p, 0.0) for f in moving) for p in PARTS}
    outside = statistics.median(f["frame_ms"] - f["parts_ms"].get("fractal", 0.0) for f in moving)
    span = moving[-1]["t"] - moving[0]["t"]
    return {"frames": len(moving), "parts_ms": parts, "outside_ms": outside,
            "frame_ms": statistics.median(f["frame_ms"] for f in moving),
            "width": statistics.median(f["resolution"][0] for f in moving),
            "height": statistics.median(f["resolution"][1] for f in moving),
            "fps": (len(moving) - 1) / span if span > 0 else float("nan")}


def _xvfb() -> tuple[subprocess.Popen, str]:
    if not (shutil.which("Xvfb") and shutil.which("xdotool")):
        raise Failed("Xvfb and xdotool are needed (scripts/install-system-deps.sh installs them)")
    read, write = os.pipe()
    process = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1600x900x24", "-nolisten",
                                "tcp", "-noreset"], pass_fds=(write,), stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read, "rb") as ready:
        number = ready.readline().strip().decode()
    if not number:
        stop(process)
        raise Failed("Xvfb did not start")
    return process, f":{number}"


def hold(scene: Path, display: str, seconds: float = HOLD_S) -> dict:
    """Launch the explorer on `scene`, let it converge, hold W; the summary of the hold, load beside."""
    folder = Path(tempfile.mkdtemp(prefix="fractalview-window-"))
    log = folder / "frames.log"
    env = {**os.environ, "DISPLAY": display, "FRACTALVIEW_WINDOW": f"{SIZE[0]}x{SIZE[1]}",
           "FRACTALVIEW_FRAME_LOG": str(log), "FRACTALVIEW_IDLE_WORK": "0",
           "FRACTALVIEW_SCREENSHOTS": str(folder / "shots"), "FRACTALVIEW_BOOKMARKS": str(folder / "b.toml"),
           "FRACTALVIEW_RECENT": str(folder / "r.toml")}
    env.pop("FRACTALVIEW_UI_MAP", None)
    xdotool = lambda *a: subprocess.run(["xdotool", *map(str, a)], capture_output=True, text=True,  # noqa: E731
                                        timeout=30, env=env).stdout
    frames = lambda: [json.loads(line) for line in (log.read_text() if log.exists() else "").splitlines()  # noqa: E731
                      if line.strip()]
    process = subprocess.Popen([sys.executable, "-m", "fractalview", str(scene)], env=env, cwd=folder,
                               stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)

    def alive():
        if process.poll() is not None:
            raise Failed(f"the explorer exited with {process.returncode}")
        return True

    try:
        window = _wait(lambda: alive() and xdotool("search", "--name", "^fractalview").split(), 120,
                       "the explorer's window")[0]
        _wait(lambda: alive() and (lines := frames()) and lines[-1]["phase"] == "converged", 300, "convergence")
        xdotool("windowfocus", "--sync", window)
        load = _loadavg()
        count = len(frames())
        xdotool("keydown", "w")
        try:
            time.sleep(seconds)  # holding the key is the input
        finally:
            xdotool("keyup", "w")
        time.sleep(0.3)  # the last frames of the hold into the log
        result = summarize(frames()[count:])
        result.update(scene=scene.stem, load=load, load_after=_loadavg())
        return result
    finally:
        stop(process, 20)
        shutil.rmtree(folder, ignore_errors=True)


def measure(paths) -> list[dict]:
    server, display = _xvfb()
    try:
        results = []
        for path in paths:
            got = hold(path.resolve(), display)
            print(f"  window {got['scene']:<28} outside {got.get('outside_ms', float('nan')):.1f} ms  "
                  f"preview width {got.get('width', 0):g}  {got.get('fps', float('nan')):.1f} fps  "
                  f"({got['frames']} frames)", flush=True)
            results.append(got)
        return results
    finally:
        stop(server)


def _loadavg() -> str:
    return " ".join(Path("/proc/loadavg").read_text().split()[:3])


def report(results: list[dict], machine: str) -> str:
    """The section of explorer-bench.md."""
    ok = lambda good: "met" if good else "**missed**"  # noqa: E731
    lines = [
        "## The real window while flying: the frame outside the fractal",
        "",
        f"`fractalview SCENE` on a private Xvfb, window {SIZE[0]}x{SIZE[1]} (the panel beside the fractal "
        f"area), FRACTALVIEW_IDLE_WORK=0, a frame log; converged, then W held {HOLD_S:g} s (xdotool keydown, "
        "keyup). Medians over the frames of the hold that moved and drew, from the log's parts_ms (with a "
        "log each part waits for its GL work: explorer/frame_parts.py); *outside*: frame_ms less the "
        "fractal's part; *fps* from the log's frame start times. "
        f"Machine: {machine}. Part of `fractalview bench explorer` (`--only window`, src/fractalview/bench/"
        "explorer_window.py).",
        "",
        "| scene | load at start | frames | " + " | ".join(f"{p} ms" for p in PARTS)
        + " | outside ms | frame ms | preview (median) | fps | before: width | outside <= 5 ms | width >= 2x before |",
        "|---|---|---:|" + "---:|" * len(PARTS) + "---:|---:|---|---:|---:|---|---|",
    ]
    for r in results:
        if not r["frames"]:
            lines.append(f"| {r['scene']} | {r['load']} | 0 | no moving frame in the log |")
            continue
        before = BEFORE_WIDTH.get(r["scene"])
        lines.append(
            f"| {r['scene']} | {r['load']} | {r['frames']} | "
            + " | ".join(f"{r['parts_ms'][p]:.1f}" for p in PARTS)
            + f" | {r['outside_ms']:.1f} | {r['frame_ms']:.1f} | {r['width']:g}x{r['height']:g} | {r['fps']:.1f} | "
            f"{before or ''} | {ok(r['outside_ms'] <= TARGET_OUTSIDE_MS)} | "
            f"{ok(r['width'] >= 2 * before) if before else ''} |")
    drew = [r for r in results if r["frames"]]
    outside = [r for r in drew if r["outside_ms"] <= TARGET_OUTSIDE_MS]
    wide = [r for r in drew if r["scene"] in BEFORE_WIDTH and r["width"] >= 2 * BEFORE_WIDTH[r["scene"]]]
    if drew:
        largest = max((p for p in PARTS if p != "fractal"),
                      key=lambda p: statistics.median(r["parts_ms"][p] for r in drew))
        lines += ["", f"- **At most {TARGET_OUTSIDE_MS:g} ms a frame outside the fractal**: "
                  f"{ok(len(outside) == len(drew))}, in {len(outside)} of {len(drew)} scenes (outside "
                  f"{min(r['outside_ms'] for r in drew):.1f} to {max(r['outside_ms'] for r in drew):.1f} ms; the "
                  f"largest part of it: {largest}).",
                  f"- **The preview while flying at least twice as wide as before**: {ok(len(wide) == len(drew))}, "
                  f"in {len(wide)} of {len(drew)} scenes ("
                  + "; ".join(f"{r['scene']} {r['width']:g} against {BEFORE_WIDTH.get(r['scene'], '?')}" for r in drew)
                  + ")."]
    lines += ["", "*before: width*: the median preview width flying headless over the whole 1280x720 before "
              "issue 26's changes (this file at 64c2d3a); the window's fractal area is narrower (the panel), "
              "so the comparison is against a larger area than the window's.", ""]
    return "\n".join(lines)
