"""The help overlay (H or ?): every key and mouse action, read from key_bindings.BINDINGS, in a window
over the middle of the view (scrolling where the window is small). It is drawn whether or not the panel
is (F1)."""

from __future__ import annotations

from imgui_bundle import imgui

from . import intents as do
from .key_bindings import SECTIONS, listed

TITLE = "Keys and mouse"
KEY_COLOUR = imgui.ImVec4(1.0, 0.85, 0.45, 1.0)


def draw(widgets, state, report) -> list:
    """The overlay, when state.help_shown; ToggleHelp when its Close button is pressed."""
    if not state.help_shown:
        return []
    width, height = report.window_size
    imgui.set_next_window_pos(imgui.ImVec2(width / 2, height / 2), imgui.Cond_.always, imgui.ImVec2(0.5, 0.5))
    imgui.set_next_window_size(imgui.ImVec2(min(720, width - 16), min(600, height - 16)), imgui.Cond_.always)
    imgui.set_next_window_bg_alpha(0.94)
    flags = imgui.WindowFlags_.no_collapse | imgui.WindowFlags_.no_saved_settings | imgui.WindowFlags_.no_resize
    imgui.begin(TITLE, None, int(flags))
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
    imgui.end()
    return [do.ToggleHelp()] if pressed else []
