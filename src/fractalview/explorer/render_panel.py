"""The Files section's "Render to file": the format, the quality preset and, for an EXR, its passes;
a button that starts the render (file_render.py) at the screenshot's size, its progress and a Cancel,
and what the last one wrote or why it failed. The choices are the explorer's state (state.PanelFields),
changed by EditField intents as the panel's other fields are."""

from __future__ import annotations

from imgui_bundle import imgui

from ..model.presets import presets
from ..outputs import passes
from . import intents as do
from .file_render import FORMATS, Order
from .style import DIM, GREEN
from .widgets import flow_checkboxes

LABELS = {"png": "PNG", "png16": "PNG 16-bit", "exr": "EXR", "tiff": "TIFF"}


def order(fields, size: tuple[int, int]) -> Order:
    """What the panel's choices (state.PanelFields) ask to render, at `size`."""
    return Order(size, fields.render_quality, fields.render_format,
                 tuple(p for p in passes.PASSES if p in fields.render_passes))


def draw(widgets, state, size: tuple[int, int], intents: list) -> None:
    choices = state.fields
    imgui.separator_text("Render to file")
    for key, same in zip(FORMATS, flow_checkboxes([LABELS[key] for key in FORMATS])):  # a radio button is as wide
        if same:
            imgui.same_line()
        if imgui.radio_button(f"{LABELS[key]}##render", choices.render_format == key) and key != choices.render_format:
            intents.append(do.EditField("render_format", key))
        widgets.record(f"render.format.{key}")
    names = list(presets())
    imgui.set_next_item_width(imgui.calc_item_width() * 0.6)
    if imgui.begin_combo("quality##render", choices.render_quality):
        for name in names:
            if imgui.selectable(name, name == choices.render_quality)[0]:
                intents.append(do.EditField("render_quality", name))
            widgets.record(f"render.quality.{name}")
        imgui.end_combo()
    widgets.record("render.quality")
    if choices.render_format == "exr":
        imgui.text("passes")
        for name, same in zip(passes.PASSES, flow_checkboxes(list(passes.PASSES))):
            if same:
                imgui.same_line()
            changed, on = imgui.checkbox(f"{name}##pass", name in choices.render_passes)
            widgets.record(f"render.pass.{name}")
            if changed:
                kept = tuple(p for p in choices.render_passes if p != name) + ((name,) if on else ())
                intents.append(do.EditField("render_passes", kept))
    job = state.jobs.file_render
    if job is None:
        if widgets.button("Render to file", "button.render", "As `fractalview render` does, in a process of its "
                          "own: the window goes on meanwhile"):
            intents.append(do.RenderToFile(order(choices, size)))
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(DIM, f"{size[0]}x{size[1]}, into {state.settings.screenshots}/")
        imgui.pop_text_wrap_pos()
    else:
        imgui.progress_bar(job.progress(), imgui.ImVec2(imgui.calc_item_width(), 0),
                           f"{job.order.quality} {job.seconds:.0f} s")
        imgui.same_line()
        if widgets.button("Cancel##render", "button.render_cancel"):
            intents.append(do.CancelRender())
    if state.jobs.last_render:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(GREEN, state.jobs.last_render)
        imgui.pop_text_wrap_pos()
