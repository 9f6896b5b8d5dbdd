"""The explorer's window layout (the docked panel, the fractal area beside it, the status bar) and the
status bar's text, without a window; and, headless, the picture put at the area's place."""

from __future__ import annotations

import numpy as np
import pytest

from fractalview.explorer.layout import (
    AREA_MIN,
    PANEL_MIN,
    SPLITTER,
    Rect,
    arrange,
    default_panel_width,
    panel_width,
    viewport,
)
from fractalview.explorer.progressive import MOVING, Status
from fractalview.explorer.status_bar import ELLIPSIS, HELP_HINT, fit, status_text
from conftest import scene_of

BAR = 46  # the status bar's height with imgui's default font and style


def test_the_area_is_beside_the_panel_and_above_the_status_bar():
    layout = arrange((1280, 720), None, False, BAR)
    assert layout.panel == Rect(0, 0, 360, 720)
    assert layout.splitter == Rect(360, 0, SPLITTER, 720)
    assert layout.area == Rect(360 + SPLITTER, 0, 1280 - 360 - SPLITTER, 720 - BAR)
    assert layout.status_bar == Rect(layout.area.x, 720 - BAR, layout.area.w, BAR)
    assert not layout.collapsed
    # the parts tile the window: nothing of the fractal lies under the panel or the bar
    assert layout.panel.w + layout.splitter.w + layout.area.w == 1280
    assert layout.area.h + layout.status_bar.h == 720


def test_collapsed_the_fractal_takes_the_whole_window():
    layout = arrange((1280, 720), 500, True, BAR)
    assert layout.collapsed and layout.area == Rect(0, 0, 1280, 720)
    assert layout.panel.w == 0 and layout.splitter.w == 0 and layout.status_bar.h == 0


def test_the_panel_width_is_the_one_asked_for_held_within_bounds():
    assert arrange((1280, 720), 500, False, BAR).panel.w == 500
    assert arrange((1280, 720), 10, False, BAR).panel.w == PANEL_MIN
    assert arrange((1280, 720), 5000, False, BAR).area.w >= AREA_MIN
    assert default_panel_width(640) == 268 and default_panel_width(1920) == 360
    # the width asked for is kept: a window made small and large again gets it back
    assert arrange((500, 400), 480, False, BAR).panel.w < 480
    assert arrange((1600, 900), 480, False, BAR).panel.w == 480


@pytest.mark.parametrize("window", [(1, 1), (2, 2), (7, 3), (64, 64), (150, 40), (200, 90), (300, 200), (0, 0),
                                    (-5, 10)])
@pytest.mark.parametrize("wanted", [None, 0, 220, 10_000])
@pytest.mark.parametrize("collapsed", [False, True])
def test_tiny_windows_never_give_an_empty_area(window, wanted, collapsed):
    layout = arrange(window, wanted, collapsed, BAR)
    w, h = layout.window
    assert layout.area.w >= 1 and layout.area.h >= 1
    for rect in (layout.panel, layout.splitter, layout.status_bar):
        assert rect.w >= 0 and rect.h >= 0
    assert layout.area.x + layout.area.w <= w and layout.area.y + layout.area.h <= h
    assert layout.panel.w + layout.splitter.w + layout.area.w == w
    assert 0 <= panel_width(wanted, w) < w


def test_the_area_in_framebuffer_pixels_counts_y_from_the_bottom():
    layout = arrange((1280, 720), None, False, BAR)
    assert viewport(layout.area, (1280, 720), (1280, 720)) == (366, BAR, 914, 720 - BAR)
    assert viewport(layout.area, (1280, 720), (2560, 1440)) == (732, 2 * BAR, 1828, 2 * (720 - BAR))  # HiDPI
    assert viewport(Rect(0, 0, 0, 0), (10, 10), (0, 0))[2:] == (1, 1)


def status(phase, progress=0.0, sample=0, samples=4, resolution=(914, 674)):
    return Status(phase, progress, sample, samples, resolution)


def test_the_status_text_names_each_phase():
    area = (914, 674)
    moving = status_text(status("moving", resolution=(457, 337)), 41.6, area, drafting=True)
    assert moving.state.startswith("moving (draft)") and "42 ms/frame" in moving.state
    assert "457x337 of 914x674" in moving.state and not moving.converged
    refining = status_text(status("refining", 0.42), 66, area)
    assert refining.state.startswith("refining 42%") and "914x674" in refining.state
    assert "samples 0/4" in refining.state
    aa = status_text(status("anti-aliasing", 0.999, sample=3), 66, area)
    assert aa.state.startswith("anti-aliasing 99%") and "samples 3/4" in aa.state


def test_converged_says_converged_and_not_a_last_pass_nearly_done():
    text = status_text(status("converged", 1.0, sample=4), 12, (914, 674))
    assert text.state.startswith("converged") and text.converged
    assert "4 samples" in text.state and "4/4" not in text.state and "%" not in text.state
    assert "1 sample" in status_text(status("converged", 1.0, 1, 1), 12, (914, 674)).state


def test_what_is_under_way_is_said():
    text = status_text(status("converged", 1.0, 4), 12, (914, 674), compiling=True, measuring=True,
                       screenshot=0.5)
    assert "compiling" in text.state and "measuring effect costs" in text.state and "screenshot 50%" in text.state
    assert "compiling" not in status_text(status("converged", 1.0, 4), 12, (914, 674)).state


def test_a_problem_takes_the_note_line_with_all_of_it_in_the_detail():
    problems = ["shaders/core/lighting.glsl:12: syntax error\n  this is not glsl;", "bookmarks: unreadable"]
    text = status_text(status("converged", 1.0, 4), 12, (914, 674), problems=problems, message="saved")
    assert text.problem and text.note.startswith("shaders/core/lighting.glsl:12: syntax error")
    assert "\n" not in text.note and "more" in text.note
    assert text.detail == "\n".join(problems)
    quiet = status_text(status("converged", 1.0, 4), 12, (914, 674), message="saved the scene")
    assert not quiet.problem and quiet.note == "saved the scene"


def test_until_help_is_first_opened_the_note_says_how():
    converged = status("converged", 1.0, 4)
    first = status_text(converged, 12, (914, 674), help_used=False)
    assert first.note == HELP_HINT and "H" in first.note and not first.problem
    said = status_text(converged, 12, (914, 674), message="saved the scene", help_used=False)
    assert said.note.startswith(HELP_HINT) and said.note.endswith("saved the scene")  # the hint first: never cut
    assert status_text(converged, 12, (914, 674), help_used=True).note == ""
    assert status_text(converged, 12, (914, 674), message="saved the scene", help_used=True).note == "saved the scene"
    broken = status_text(converged, 12, (914, 674), problems=["a shader does not compile"], help_used=False)
    assert broken.problem and broken.note == "a shader does not compile"  # in red, alone


def test_fit_cuts_text_to_the_width_with_an_ellipsis():
    measure = lambda s: 7.0 * len(s)  # noqa: E731 (the default font: 7 px a character)
    assert fit("converged", 100, measure) == ("converged", False)
    shown, cut = fit("timed on 52% of it and then some more words", 140, measure)
    assert cut and shown.endswith(ELLIPSIS) and measure(shown) <= 140 and len(shown) == 20
    assert fit("abc", 1, measure) == (ELLIPSIS, True)


def test_the_picture_lands_at_the_area_in_the_window(renderer):
    """present() puts the area's picture at its origin in a larger framebuffer and nothing elsewhere."""
    from fractalview.explorer.gl_view import FADE_S
    from fractalview.explorer.viewer import Viewer

    ctx = renderer.ctx
    screen = ctx.framebuffer(color_attachments=[ctx.texture((40, 24), 4)])
    viewer = Viewer(ctx, renderer, budget_s=1.0, screen=screen)
    scene, now = scene_of("menger"), 0.0
    for _ in range(200):
        viewer.draw(now, (24, 16), scene, 1)
        now += 0.05
        if not viewer.scheduler.busy:
            break
    # the refined pixels' fade-in is on the real clock, and with a warm shader cache the view converges
    # within it: the preview showed through. Past it:
    viewer.view._epoch -= 10 * FADE_S
    viewer.view.present((40, 24), (10, 3))
    pixels = np.frombuffer(screen.read(components=3), np.uint8).reshape(24, 40, 3)[::-1]  # row 0 at the top
    expected = np.clip(viewer.view.read_accumulation() * 255 + 0.5, 0, 255)
    top = 24 - 3 - 16
    assert np.abs(pixels[top:top + 16, 10:34].astype(float) - expected).max() <= 1
    outside = pixels.copy()
    outside[top:top + 16, 10:34] = 0
    assert outside.max() == 0
    viewer.view.resize((1, 1))
    renderer.target(1, 1).use()
    screen.color_attachments[0].release()
    screen.release()


def test_a_moving_view_says_no_sample_count():
    text = status_text(Status(MOVING, 0.0, 3, 4, (86, 63)), 60.0, (914, 674), drafting=True)
    assert "samples" not in text.state and "86x63 of 914x674" in text.state
