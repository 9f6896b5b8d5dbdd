"""While the camera is inside the solid: a small window at the bottom of the view saying so, with the
"back out" button (Backspace does the same: flight_history.py). Drawn whether or not the panel is."""

from __future__ import annotations

from imgui_bundle import imgui

from . import intents as do


def draw(widgets, state, report) -> list:
    if not state.inside_solid:
        return []
    width, height = report.window_size
    imgui.set_next_window_pos(imgui.ImVec2(width / 2, height - 12), imgui.Cond_.always, imgui.ImVec2(0.5, 1.0))
    flags = imgui.WindowFlags_.no_decoration | imgui.WindowFlags_.always_auto_resize | \
        imgui.WindowFlags_.no_saved_settings | imgui.WindowFlags_.no_focus_on_appearing
    imgui.begin("inside the solid", None, int(flags))
    widgets.record_window("inside")
    imgui.text_colored(imgui.ImVec4(1.0, 0.6, 0.4, 1.0), f"Inside the solid (distance {state.camera_distance:.3g})")
    imgui.same_line()
    pressed = widgets.button("Back out (Backspace)", "button.back_out",
                             "Step back along the path flown, to the last place outside the surface")
    imgui.end()
    return [do.BackOut()] if pressed else []
