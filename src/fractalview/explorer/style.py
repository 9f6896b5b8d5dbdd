"""The panel's look: its text colours, one set for every section, and apply_style(), the imgui style the
window sets once after imgui.create_context(). imgui's default windows and popups are 94% opaque: over
the panel a dropdown's rows or the help overlay's lines had the panel's labels showing through them."""

from imgui_bundle import imgui

DIM = imgui.ImVec4(0.7, 0.7, 0.7, 1.0)  # what is said beside a control: sizes, paths, hints
GREEN = imgui.ImVec4(0.55, 0.9, 0.55, 1.0)  # done: written, saved
RED = imgui.ImVec4(1.0, 0.45, 0.4, 1.0)  # a problem

# what lies over something else: windows (the help overlay), popups (dropdowns, tooltips, questions)
OPAQUE = (imgui.Col_.window_bg, imgui.Col_.popup_bg)


def apply_style() -> None:
    """Windows and popups in their colours, fully opaque (call once, after imgui.create_context())."""
    style = imgui.get_style()
    for part in OPAQUE:
        colour = style.color_(part)
        style.set_color_(part, imgui.ImVec4(colour.x, colour.y, colour.z, 1.0))
