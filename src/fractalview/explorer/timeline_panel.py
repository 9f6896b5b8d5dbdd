"""The "Timeline" section: play/pause, loop, a time slider to scrub with a mark at every key, the time
and duration, the previous and next key, set / delete the key at the current time, record a flight, and
what is edited at this time but not keyed. A still scene gets the section too, to start an animation
(set a key, record a flight, or "animate"). What the user asks for goes back as the timeline's intents:
Play, Seek, Loop, StepToKey, SetKey, DeleteKey, Record, Animate (intents.py)."""

from __future__ import annotations

from imgui_bundle import imgui

from . import intents as do
from .style import DIM, RED
from .timeline import NEW_DURATION
from .widgets import beside, box_width, button_width, fit_label

ORANGE = imgui.ImVec4(0.95, 0.6, 0.25, 1.0)
KEY_MARK = imgui.ImVec4(0.95, 0.85, 0.2, 1.0)


def draw(panel, state, intents: list) -> None:
    animation = state.scene.animation
    flags = int(imgui.TreeNodeFlags_.default_open) if animation is not None else 0
    if not panel._header("Timeline", "timeline", flags):
        return
    timeline, scene, widgets = state.timeline, state.scene, panel.widgets
    if timeline.recording:
        imgui.text_colored(RED, f"recording a flight: {timeline.time:6.2f} s")
        widgets.record("timeline.time")
        beside(button_width("Stop"))
        if widgets.button("Stop##timeline.record", "timeline.record", "F: keep the flight as camera keys"):
            intents.append(do.Record(False))
        return
    if animation is None:
        imgui.text_colored(DIM, "a still scene")
        if widgets.button("animate", "timeline.animate", f"Give the scene a {NEW_DURATION:g} s timeline"):
            intents.append(do.Animate())
        beside(button_width("record flight"))
        _record_button(widgets, intents)
        return
    if widgets.button("Pause##timeline" if timeline.playing else "Play##timeline", "timeline.play",
                      "K: play the scene in real time (previews drop quality, never time)"):
        intents.append(do.Play(not timeline.playing))
    beside(box_width("loop"))
    changed, loop = widgets.checkbox("loop##timeline", timeline.loop, "timeline.loop",
                                     "At the end, start again (else stop there)")
    if changed:
        intents.append(do.Loop(loop))
    said = f"{timeline.time:6.2f} / {animation.duration:g} s"
    beside(imgui.calc_text_size(said).x)
    imgui.text(said)
    widgets.record("timeline.time")
    label = fit_label("time##timeline")
    frame = imgui.calc_item_width()
    changed, t = imgui.slider_float(label, timeline.time, 0.0, animation.duration, "%.2f s",
                                    int(imgui.SliderFlags_.always_clamp))
    widgets.record("timeline.scrub", frame)
    times = timeline.key_times(scene)
    _key_marks(widgets, times, animation.duration, frame)
    if changed:
        intents.append(do.Seek(t))
    for label, verb, intent, enabled, tip in (
            ("<##timeline.previous", "previous_key", do.StepToKey(-1), timeline.previous_key(scene) is not None,
             "Left: the previous key"),
            (">##timeline.next", "next_key", do.StepToKey(1), timeline.next_key(scene) is not None,
             "Right: the next key"),
            ("set key", "set_key", do.SetKey(), True,
             "I: a key here of every value the tracks drive and of what you edited"),
            ("delete key", "delete_key", do.DeleteKey(), timeline.key_here(scene), "Shift+I: the key at this time")):
        if verb != "previous_key":
            beside(button_width(label))
        imgui.begin_disabled(not enabled)
        if widgets.button(label, f"timeline.{verb}", tip):
            intents.append(intent)
        imgui.end_disabled()
    _record_button(widgets, intents)
    imgui.same_line()
    imgui.push_text_wrap_pos(0.0)
    imgui.text_colored(DIM, f"keys at {', '.join(f'{k:g}' for k in times)} s" if times else "no keys")
    imgui.pop_text_wrap_pos()
    if timeline.edits:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(ORANGE, f"edited here, not keyed: {', '.join(timeline.edits)} (set key keeps it)")
        imgui.pop_text_wrap_pos()
        widgets.record("timeline.edits")


def _record_button(widgets, intents: list) -> None:
    if widgets.button("record flight", "timeline.record",
                      "F: fly while time runs; stop, and the path becomes smoothed camera keys"):
        intents.append(do.Record(True))


def _key_marks(widgets, times: list[float], duration: float, frame: float) -> None:
    """A tick under the time slider at each key (recorded as timeline.key.I for the UI map)."""
    lo, size = imgui.get_item_rect_min(), imgui.get_item_rect_size()
    grab, padding = imgui.get_style().grab_min_size, 2.0  # imgui's slider: its grab's centre runs over this
    inner = max(1.0, min(size.x, frame) - 2 * padding - grab)
    x0 = lo.x + padding + grab / 2
    draw_list = imgui.get_window_draw_list()
    colour = imgui.get_color_u32(KEY_MARK)
    for i, t in enumerate(times):
        x = x0 + inner * (t / duration if duration > 0 else 0.0)
        y = lo.y + size.y
        draw_list.add_triangle_filled(imgui.ImVec2(x, y - 5), imgui.ImVec2(x - 4, y + 1), imgui.ImVec2(x + 4, y + 1),
                                      colour)
        widgets.rects[f"timeline.key.{i}"] = [round(x - 4, 1), round(y - 5, 1), 8.0, 6.0]
