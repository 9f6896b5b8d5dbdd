"""The help overlay (H or ?): every key and mouse action, read from key_bindings.BINDINGS, in a window
over the middle of the view. It is sized from the window every frame, so it fits however small the
window is or becomes: Close stays at its top, and the table under it scrolls where it does not fit.
Its background is opaque (style.apply_style): the panel's labels must not show through its lines. It is
drawn whether or not the panel is (F1); recorded in the UI map as help, help.close and help.table."""

from __future__ import annotations

from imgui_bundle import imgui

from . import intents as do
from .key_bindings import SECTIONS, listed

TITLE = "Keys and mouse"
KEY_COLOUR = imgui.ImVec4(1.0, 0.85, 0.45, 1.0)
LARGEST = (720, 600)  # as large as it gets: the table reads in one glance at 1280x720
MARGIN = 8  # between the overlay and the window's edges


def draw(widgets, state, report) -> list:
    """The overlay, when state.help_shown; ToggleHelp when its Close button is pressed."""
    if not state.help_shown:
        return []
    width, height = report.window_size
    imgui.set_next_window_pos(imgui.ImVec2(width / 2, height / 2), imgui.Cond_.always, imgui.ImVec2(0.5, 0.5))
    imgui.set_next_window_size(imgui.ImVec2(*fitted(report.window_size)), imgui.Cond_.always)
    flags = imgui.WindowFlags_.no_collapse | imgui.WindowFlags_.no_saved_settings | imgui.WindowFlags_.no_resize
    imgui.begin(TITLE, None, int(flags))
    imgui.internal.bring_window_to_display_front(imgui.internal.get_current_window())  # over the panel, clicked or not
    widgets.record_window("help")
    pressed = widgets.button("Close", "help.close", "H or ?")  # first: always in sight, however small the window
    imgui.same_line()
    imgui.text_disabled("H or ? shows and hides this list")
    columns = int(imgui.TableFlags_.sizing_stretch_prop | imgui.TableFlags_.scroll_y | imgui.TableFlags_.row_bg)
    if imgui.begin_table("keys", 2, columns):
        imgui.table_setup_column("input", int(imgui.TableColumnFlags_.width_fixed))
        imgui.table_setup_column("does", int(imgui.TableColumnFlags_.width_stretch))
        for section in SECTIONS:
            imgui.table_next_row()
            imgui.table_next_column()
            imgui.separator_text(section)
            for binding in listed(section):
                imgui.table_next_row()
                imgui.table_next_column()
                imgui.text_colored(KEY_COLOUR, binding.label)
                imgui.table_next_column()
                imgui.text_wrapped(binding.help)
        imgui.end_table()
        widgets.record("help.table")
    imgui.end()
    return [do.ToggleHelp()] if pressed else []


def fitted(window_size: tuple[int, int]) -> tuple[float, float]:
    """The overlay's size in a window of this size: LARGEST, or the window less its margins."""
    return tuple(float(max(1, min(largest, side - 2 * MARGIN))) for largest, side in zip(LARGEST, window_size))
