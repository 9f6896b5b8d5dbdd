"""The explorer benchmark replays a session through the explorer's Viewer and records every phase: a short
one, on a tiny screen, with sane figures, and the report, table and plot written from it."""

from __future__ import annotations

import csv
import math

from fractalview.bench import explorer
from fractalview.library.paths import scenes_dir


def test_a_short_session_records_every_phase(renderer, tmp_path):
    phases = explorer.session(renderer.ctx, scenes_dir() / "mandelbulb.toml", scenes_dir() / "menger.toml",
                              (96, 54), move_s=0.5, converge_s=10.0, idle_s=2.0, pause_s=0.3)
    assert [p.name for p in phases] == list(explorer.PHASES)
    for phase in phases:
        row = explorer.summary(phase)
        assert row["frames"] > 0, phase.name
        assert math.isfinite(phase.converged) and 0.0 <= phase.full_pass <= phase.converged < 10.0, phase.name
        assert math.isfinite(phase.first_frame) and phase.first_frame <= phase.converged, phase.name
        assert phase.contrast > explorer.BLANK, f"{phase.name}: the converged picture is blank"
        assert all(f.seconds > 0.0 and math.isfinite(f.seconds) for f in phase.frames), phase.name
    for phase in phases[1:4]:  # fly, orbit, drag move for move_s, a preview a frame
        row = explorer.summary(phase)
        assert row["moving_frames"] > 0 and row["moving_fps"] > 0, phase.name
        assert row["preview_median"] == "96x54", phase.name  # a tiny view is previewed at full size
        assert 0.4 < phase.still - phase.start < 1.5, phase.name
    flown = phases[1]
    assert flown.frames[-1].t > flown.still
    toggle = explorer.summary(phases[4])
    assert toggle["new_program_frames"] >= 1 and toggle["first_frame_kind"]  # a program the session had not drawn

    blank = explorer.write([phases], tmp_path, (96, 54), "a test")
    assert blank == []
    rows = list(csv.DictReader((tmp_path / "explorer-bench.csv").open()))
    assert [r["phase"] for r in rows] == list(explorer.PHASES)
    assert "| mandelbulb | fly |" in (tmp_path / "explorer-bench.md").read_text()
    assert (tmp_path / "explorer-bench.png").stat().st_size > 10_000


def test_the_idle_report_says_which_targets_held_and_which_were_missed():
    """bench idle's report from its figures (the run itself, a real window for over a minute, is the
    benchmark's): a share over 1% of a core, or a frame drawn asleep, is marked missed."""
    from fractalview.bench import explorer_idle

    measured = {"load_start": "0.1 0.2 0.3", "load_end": "0.2 0.2 0.3", "converged_s": 3.2, "asleep_s": 9.5,
                "costs_ms": {"ao": 30.1}, "asleep_cpu": 0.3, "asleep_frames": 0, "hidden_phase": "refining",
                "hidden_cpu": 0.1, "hidden_frames": 0, "key_to_frame_s": 0.09, "key_frame_phase": "moving",
                "key_frame_ms": 70.0}
    good = explorer_idle.report(measured, "mandelbulb", "a test")
    assert "missed" not in good and "0.30% of a core, 0 frames" in good and "ao 30.1 ms" in good
    for change in ({"asleep_cpu": 1.5}, {"asleep_frames": 3}, {"hidden_frames": 2}, {"key_frame_phase": "converged"}):
        assert good.count("met") - explorer_idle.report({**measured, **change}, "mandelbulb", "a test").count(
            "met") == 1, change
        assert "**missed**" in explorer_idle.report({**measured, **change}, "mandelbulb", "a test"), change
