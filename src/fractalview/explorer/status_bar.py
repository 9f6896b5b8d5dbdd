"""The status bar: a small imgui window of its own along the bottom of the fractal area, so that it
never scrolls with the panel and a problem never pushes the panel's headers down. Two lines:

    state   the phase, the frame time, the resolution, the samples, and what is under way
            (compiling, measuring effect costs, a screenshot)
    note    a problem in red (a shader that does not compile, a scene that did not load), else the
            latest message; cut to the bar's width with "...", the whole of it in a tooltip. Until
            help has been opened once it starts with HELP_HINT: nothing else on the screen says H

What it says is computed by status_text(), without imgui; draw() only puts it on the screen.
It is drawn after the frame's draws, so that it tells what this frame did (converged, not 99%).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from imgui_bundle import imgui

from .layout import Rect
from .progressive import ANTIALIASING, CONVERGED, MOVING, REFINING, Status
from .style import DIM, GREEN, RED

SEPARATOR = "  |  "
HELP_HINT = "H: help"  # first on the note line, so that a long message cuts its own end, not this
ELLIPSIS = "..."  # the default font has no single-character ellipsis
FLAGS = int(imgui.WindowFlags_.no_decoration | imgui.WindowFlags_.no_move | imgui.WindowFlags_.no_saved_settings
            | imgui.WindowFlags_.no_focus_on_appearing | imgui.WindowFlags_.no_nav)


@dataclass(frozen=True)
class StatusText:
    state: str
    note: str
    problem: bool  # the note is a problem (shown red)
    detail: str  # the note in full, every problem, for the tooltip
    converged: bool


def status_text(status: Status, frame_ms: float, area: tuple[int, int], *, drafting: bool = False,
                compiling: bool = False, measuring: bool = False, screenshot: float | None = None,
                problems: tuple[str, ...] | list[str] = (), message: str = "", help_used: bool = True) -> StatusText:
    """What the bar says. `area`: the fractal area's size in pixels; `screenshot`: a screenshot's
    progress (0..1) while one is rendered; `help_used`: the help overlay has been opened (else the
    note says how to open it, before the message; a problem, in red, takes the line alone)."""
    parts = [_phase(status, drafting), f"{frame_ms:.0f} ms/frame", _resolution(status, area)]
    parts += [part for part in (_samples(status),) if part]
    if compiling:
        parts.append("compiling")
    if measuring:
        parts.append("measuring effect costs")
    if screenshot is not None:
        parts.append(f"screenshot {_percent(screenshot)}%")
    if problems:
        lines = problems[0].splitlines() or [""]
        more = len(problems) > 1 or len(lines) > 1
        note = lines[0] + ("  (more: hover)" if more else "")
        return StatusText(SEPARATOR.join(parts), note, True, "\n".join(problems), status.phase == CONVERGED)
    note = message if help_used else SEPARATOR.join(p for p in (HELP_HINT, message) if p)
    return StatusText(SEPARATOR.join(parts), note, False, note, status.phase == CONVERGED)


def _phase(status: Status, drafting: bool) -> str:
    if status.phase == CONVERGED:
        return "converged"
    if status.phase == REFINING:
        return f"refining {_percent(status.progress)}%"
    if status.phase == ANTIALIASING:
        return f"anti-aliasing {_percent(status.progress)}%"
    return MOVING + (" (draft)" if drafting else "")


def _percent(progress: float) -> int:
    """Never 100 before the end: the phase (or the screenshot's file) says when it is done."""
    return max(0, min(99, int(progress * 100)))


def _resolution(status: Status, area: tuple[int, int]) -> str:
    w, h = status.resolution
    if (w, h) == tuple(area) or w <= 0 or h <= 0:
        return f"{area[0]}x{area[1]}"
    return f"{w}x{h} of {area[0]}x{area[1]}"


def _samples(status: Status) -> str:
    if status.phase == CONVERGED:
        return f"{status.samples} sample{'s' if status.samples != 1 else ''}"
    if status.phase == MOVING:
        return ""  # a preview is one draft sample: a count of the last still view's would mislead
    return f"samples {status.sample}/{status.samples}"


def fit(text: str, width: float, measure: Callable[[str], float]) -> tuple[str, bool]:
    """The text, or its longest start that fits `width` with ELLIPSIS after it; (shown, whether cut)."""
    if measure(text) <= width:
        return text, False
    lo, hi = 0, len(text)  # the longest prefix that fits lies in [lo, hi)
    while lo < hi - 1:
        mid = (lo + hi) // 2
        if measure(text[:mid].rstrip() + ELLIPSIS) <= width:
            lo = mid
        else:
            hi = mid
    return text[:lo].rstrip() + ELLIPSIS, True


# --- on the screen ------------------------------------------------------------------------------------

def height() -> float:
    """The bar's height for two lines of the current font (call within an imgui frame)."""
    style = imgui.get_style()
    return 2 * imgui.get_text_line_height_with_spacing() - style.item_spacing.y + 2 * style.window_padding.y


def draw(text: StatusText, rect: Rect, widgets) -> None:
    """The bar at `rect`, its lines recorded in the UI map as status_bar.state and status_bar.note."""
    if rect.w <= 0 or rect.h <= 0:
        return
    imgui.set_next_window_pos(imgui.ImVec2(rect.x, rect.y), imgui.Cond_.always)
    imgui.set_next_window_size(imgui.ImVec2(rect.w, rect.h), imgui.Cond_.always)
    imgui.begin("##status_bar", None, FLAGS)
    widgets.record_window("status_bar")
    width = imgui.get_content_region_avail().x
    _line(text.state, GREEN if text.converged else DIM, width, text.state)
    widgets.record("status_bar.state")
    _line(text.note or " ", RED if text.problem else DIM, width, text.detail, always_tip=text.problem)
    widgets.record("status_bar.note")
    imgui.end()


def _line(text: str, colour, width: float, detail: str, always_tip: bool = False) -> None:
    shown, cut = fit(text, width, lambda s: imgui.calc_text_size(s).x)
    imgui.text_colored(colour, shown)
    if (cut or always_tip) and detail and imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
        imgui.begin_tooltip()
        imgui.push_text_wrap_pos(imgui.get_font_size() * 50)
        imgui.text_unformatted(detail)
        imgui.pop_text_wrap_pos()
        imgui.end_tooltip()
