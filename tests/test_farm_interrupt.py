"""A farm run stopped by Ctrl-C (SIGINT to the whole foreground process group, as a terminal sends it,
the workers included) or by SIGTERM (to fractalview alone, as `kill PID` sends it) ends in one line
and exit 130 (143), keeps its checkpoint (the bands of a render, the frames of an animation) and
leaves no worker process behind; a local cluster first says once that its workers share this machine."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import fractalview
from conftest import ROOT

pytest.importorskip("distributed")  # make test installs the [farm] extra: this never skips there
psutil = pytest.importorskip("psutil")

ORBIT = ROOT / "scenes" / "anim_menger_orbit.toml"
# bands of 4 rows (BAND_BYTES at 32 pixels wide), so that a 32x2048 render has a checkpoint of many bands
RENDER = ("import sys; from fractalview.outputs import big_render; big_render.BAND_BYTES = 32 * 12 * 4; "
          "from fractalview.cli import main; sys.exit(main(sys.argv[1:]))")
WAIT_S = 240


def shown_lines(stderr: bytes) -> list[str]:
    """The lines a terminal is left showing: a progress bar redraws its line after each \\r and clears it."""
    lines = (line.rsplit("\r", 1)[-1].strip() for line in stderr.decode(errors="replace").split("\n"))
    return [line for line in lines if line]


def start(command: list[str], cwd: Path) -> subprocess.Popen:
    return subprocess.Popen(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)  # a group of its own, as a shell's job is


def wait_for(ready, child: subprocess.Popen) -> None:
    deadline = time.monotonic() + WAIT_S
    while not ready() and child.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    assert child.poll() is None and ready(), child.communicate()


def workers_of(child: subprocess.Popen) -> list:
    processes = psutil.Process(child.pid).children(recursive=True)
    workers = [p for p in processes if "spawn_main" in " ".join(p.cmdline())]
    assert len(workers) == 2, [p.cmdline() for p in processes]
    return processes


def stop(child: subprocess.Popen, signum: int) -> bytes:
    if signum == signal.SIGINT:
        os.killpg(child.pid, signum)  # Ctrl-C: the terminal signals every process of the job
    else:
        child.send_signal(signum)
    _, stderr = child.communicate(timeout=120)
    return stderr


def assert_all_gone(processes: list) -> None:
    deadline = time.monotonic() + 60
    alive = processes
    while alive and time.monotonic() < deadline:
        alive = [p for p in alive if p.is_running() and p.status() != psutil.STATUS_ZOMBIE]
        time.sleep(0.1)
    assert not alive, [p.cmdline() for p in alive]


def assert_one_line(stderr: bytes, signum: int) -> None:
    lines = shown_lines(stderr)
    assert len(lines) == 2, stderr.decode(errors="replace")
    note, stopped = lines
    assert note.startswith("fractalview: note: ") and "this machine" in note
    what = "interrupted" if signum == signal.SIGINT else "stopped by SIGTERM"
    assert stopped.startswith(f"fractalview: {what}") and "workers" in stopped, stopped
    assert b"Traceback" not in stderr


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_a_farm_render_stopped_says_one_line_and_keeps_its_bands(tmp_path, signum):
    output = tmp_path / "out.png"
    parts = tmp_path / "out.png.parts"
    child = start([sys.executable, "-c", RENDER, "render", str(ROOT / "scenes" / "mandelbulb.toml"),
                   "-o", str(output), "--size", "32x2048", "--tile", "4", "--workers", "2"], tmp_path)
    wait_for(lambda: any(parts.glob("band_*.npz")), child)
    processes = workers_of(child)
    stderr = stop(child, signum)
    assert child.returncode == 128 + signum, stderr
    assert_one_line(stderr, signum)
    assert not output.exists() and (parts / "manifest.json").is_file() and any(parts.glob("band_*.npz"))
    assert_all_gone(processes)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_a_farm_animation_stopped_says_one_line_and_keeps_its_frames(tmp_path, signum):
    folder = tmp_path / "frames"
    # 480 frames at 96x54: at 32x18 a loaded machine had rendered them all before the stop came, which
    # then fell in the cluster's close, where a Ctrl-C is ignored so as not to cut it short
    child = start([sys.executable, "-m", "fractalview", "animate", str(ORBIT), "-o", f"{folder}/",
                   "--size", "96x54", "--workers", "2"], tmp_path)
    wait_for(lambda: len(list(folder.glob("frame_*.png"))) >= 2, child)
    processes = workers_of(child)
    stderr = stop(child, signum)
    assert child.returncode == 128 + signum, stderr
    assert_one_line(stderr, signum)
    written = sorted(folder.glob("frame_*.png"))
    assert 2 <= len(written) < fractalview.load_scene(ORBIT).animation.frame_count
    for path in written:  # each frame whole: its scene reads back
        assert fractalview.load_scene(path).animation is None
    assert_all_gone(processes)
