"""`fractalview bench explorer`, its parts run in order: the headless sessions (explorer.py) with the
silhouette IoU of their previews, the IoU of every shipped scene (explorer_silhouette.py), the real window
part by part (explorer_window.py), FLIP after a small orbit step (explorer_orbit_flip.py); each writes its
own section of docs/explorer-bench.md. Apart from explorer.py, whose sessions the FLIP part replays, so
that neither imports the other back."""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path
from typing import Sequence

from ..library.paths import scenes_dir
from . import explorer_orbit_flip, explorer_window
from . import explorer_silhouette as silhouette
from .explorer import PARTS, _loadavg, _sessions, put_section, scene_paths
from .timing import machine_description


def run(out: Path, width: int = 1280, height: int = 720, runs: int = 1, scenes: Sequence[str] | None = None,
        only: Sequence[str] | None = None) -> int:
    """The parts of PARTS named in `only` (default all; "idle" is commands/bench.py's, explorer_idle), their
    reports into `out` (explorer-bench.md, a section a part; .csv and .png: the sessions'); 0 on success, 1
    when a converged picture came out blank (a frame log of a black image would be fast too)."""
    parts, out, status = set(only or PARTS), Path(out), 0
    # the sessions' private Mesa cache lives as long as the run: the context made with it serves the later parts
    cache = tempfile.TemporaryDirectory(prefix="fractalview-bench-explorer-mesa-")
    try:
        if parts & {"sessions", "iou"}:
            status = _sessions(out, width, height, runs, scenes, "iou" in parts, cache.name)
        _other_parts(out, parts, width, height, scenes)
    finally:
        cache.cleanup()
    return status


def _other_parts(out: Path, parts: set, width: int, height: int, scenes) -> None:
    from .. import default_renderer
    from ..rendering.context import headless_context

    machine = machine_description(default_renderer())
    md = out / "explorer-bench.md"
    if "iou" in parts:
        load = _loadavg()
        rows = silhouette.shipped(headless_context(), scene_paths(("all",)) + sorted(scenes_dir().glob("anim_*.toml")))
        put_section(md, "shipped", silhouette.report(rows, f"{machine}; load average {load} at the start, "
                                                      f"{_loadavg()} at the end"))
    if "window" in parts:
        put_section(md, "window", explorer_window.report(explorer_window.measure(scene_paths(scenes)), machine))
    if "flip" in parts:
        load = _loadavg()
        results = explorer_orbit_flip.measure(headless_context(), scene_paths(scenes), (width, height))
        commit = next((c for c in (subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                                                  text=True, cwd=where).stdout.strip()
                                   for where in (Path(__file__).parent, Path.cwd())) if c), "unknown")
        put_section(md, "flip", explorer_orbit_flip.report(results, (width, height), commit, f"{machine}; load "
                                                           f"average {load} at the start, {_loadavg()} at the end"))
