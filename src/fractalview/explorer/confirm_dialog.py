"""The pending question of confirm.Confirmations as an imgui modal in the middle of the window: its
text and a button per choice (recorded in the UI map as confirm.save, confirm.quit, confirm.cancel,
confirm.overwrite, confirm.run_its_code); Escape answers Cancel."""

from __future__ import annotations

from imgui_bundle import imgui

from . import intents as do
from .confirm import CANCEL


def draw(widgets, state, report) -> list:
    """An Answer once a button is pressed."""
    question = state.confirm.pending
    if question is None:
        return []
    if not imgui.is_popup_open(question.title):
        imgui.open_popup(question.title)
    width, height = report.window_size
    imgui.set_next_window_pos(imgui.ImVec2(width / 2, height / 2), imgui.Cond_.always, imgui.ImVec2(0.5, 0.5))
    opened, _ = imgui.begin_popup_modal(question.title, None, int(imgui.WindowFlags_.always_auto_resize))
    if not opened:
        return []
    intents = []
    widgets.record_window("confirm")
    imgui.push_text_wrap_pos(min(480.0, width - 32.0))
    imgui.text_unformatted(question.text)
    imgui.pop_text_wrap_pos()
    for n, choice in enumerate(question.choices):
        if n:
            imgui.same_line()
        if widgets.button(f"{choice}##confirm", f"confirm.{choice.lower().replace(' ', '_')}"):
            intents.append(do.Answer(choice))
    if not intents and imgui.is_key_pressed(imgui.Key.escape):
        intents.append(do.Answer(CANCEL))
    if intents:
        imgui.close_current_popup()
    imgui.end_popup()
    return intents
