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
        # previews read back while moving, against the true picture's hit mask at their own pixel centres
        assert row["iou_frames"] >= 1 and row["iou_sampled"] >= 0.95, (phase.name, row["iou_sampled"])
        assert all(s["same"] == 1.0 for s in phase.silhouettes), phase.name  # the redraw is the preview drawn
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


def test_silhouette_iou_of_known_masks_and_the_coverage_reduction():
    import numpy as np

    from fractalview.bench import explorer_silhouette as silhouette

    a = np.zeros((4, 4), bool)
    a[:2] = True  # 8 pixels
    b = np.zeros((4, 4), bool)
    b[1:3] = True  # 8 pixels, 4 shared
    assert silhouette.iou(a, b) == 4 / 12
    assert silhouette.iou(a, a) == 1.0 and silhouette.iou(~a & a, ~a & a) == 1.0  # both empty: the same
    full = np.zeros((4, 8), bool)  # 8x4 to 4x2: blocks of 2x2
    full[0:2, 0:2] = True  # a whole block
    full[0, 2] = full[1, 2] = True  # half of the next: covered
    full[3, 7] = True  # a quarter of the last: not covered
    assert silhouette.coverage(full, (4, 2)).tolist() == [[True, True, False, False], [False, False, False, False]]


def test_the_window_parts_summary_from_a_fabricated_frame_log():
    from fractalview.bench import explorer_window

    def line(t, phase, jobs, fractal, width):
        parts = {"input": 1.0, "panel": 0.5, "fractal": fractal, "present": 0.1, "imgui": 3.0, "swap": 0.4, "rest": 0.1}
        return {"t": t, "frame_ms": sum(parts.values()), "phase": phase, "jobs": jobs, "resolution": [width, width // 2],
                "parts_ms": parts}

    frames = [line(0.0, "converged", 0, 0.0, 640)]  # before the key: not counted
    frames += [line(0.1 * k, "moving", 1, 50.0 + k, 300 + 10 * k) for k in range(1, 6)]
    frames.append(line(0.65, "moving", 0, 0.0, 999))  # drew nothing: not counted
    got = explorer_window.summarize(frames)
    assert got["frames"] == 5
    assert got["parts_ms"]["fractal"] == 53.0 and got["parts_ms"]["imgui"] == 3.0
    assert abs(got["outside_ms"] - 5.1) < 1e-9 and got["width"] == 330 and got["height"] == 165
    assert abs(got["fps"] - 10.0) < 1e-9  # 4 intervals over 0.4 s
    assert explorer_window.summarize(frames[:1]) == {"frames": 0}
    report = explorer_window.report([{**got, "scene": "mandelbulb", "load": "1 1 1"}], "a test")
    assert "| mandelbulb | 1 1 1 | 5 |" in report and "**missed**" in report  # 5.1 ms > 5, 330 < 2 x 200


def test_a_part_run_alone_rewrites_only_its_own_section(tmp_path):
    md = tmp_path / "explorer-bench.md"
    md.write_text("# sessions\n")
    explorer.put_section(md, "window", "## window\nfirst")
    explorer.put_section(md, "flip", "## flip")
    explorer.put_section(md, "window", "## window\nsecond")
    text = md.read_text()
    assert text.startswith("# sessions\n") and "second" in text and "first" not in text
    assert text.index("## window") < text.index("## flip")
