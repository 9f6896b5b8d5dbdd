"""The palette editor, drawn where the panel meets a palette parameter ([colouring] palette): a chooser of
the named palettes, the gradient as the shader shows it, and each stop's colour, position and removal,
with a button to add one. Edits go back as SetValue(where, "palette", stops) intents, through the Scene
like any edit (palette_edits.py does the work; stops are uniforms, so no edit recompiles).

UI map ids: colouring.palette (the chooser), colouring.palette.gradient, colouring.palette.stops[i].colour,
.stops[i].position, .stops[i].remove, colouring.palette.add, colouring.palette.as_stops (cosine only).
"""

from __future__ import annotations

from imgui_bundle import imgui

from ..model import palettes
from ..model.palettes import MAX_STOPS
from . import intents as do
from . import palette_edits
from .style import DIM

STRIP_STEPS = 64  # colours across the gradient strip
STRIP_HEIGHT = 18.0


def draw(panel, param, values, where: tuple[str, ...], intents: list) -> None:
    """`values`: the table holding the palette (the colouring section: its base and accent give the cosine
    ramp); `where`: that table, as panel._params has it."""
    path = ".".join(where + (param.key,))
    value = values[param.key]
    chosen = _chooser(panel, param, value, path)
    if chosen is not None:
        intents.append(do.SetValue(where, param.key, chosen))
        value = chosen
    _strip(panel, value, values, path)
    if isinstance(value, str) and value == palettes.COSINE:
        imgui.text_colored(DIM, "the ramp base -> accent -> base (edit base and accent)")
        if panel.widgets.button(f"edit as stops##{path}", f"{path}.as_stops", "Start a gradient from this ramp"):
            intents.append(do.SetValue(where, param.key, palette_edits.editable(value, values)))
        return
    stops = palette_edits.editable(value, values)
    edited = _stops(panel, stops, path)
    if edited is not None and edited != stops:
        intents.append(do.SetValue(where, param.key, edited))


def _chooser(panel, param, value, path: str):
    """The named palettes; the one picked (a name), or None."""
    picked = None
    opened = imgui.begin_combo(f"{param.key}##{path}", palette_edits.label(value))
    panel.widgets.record(path, imgui.calc_item_width())
    if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
        imgui.set_tooltip(f"{param.help}\nright-click to reset")
    if imgui.is_item_clicked(imgui.MouseButton_.right) and value != param.default:
        picked = param.default
    if opened:
        for name in palettes.known():
            selected, _ = imgui.selectable(name, name == value)
            panel.widgets.record(f"{path}.{name}")
            if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
                imgui.set_tooltip("the base -> accent cosine ramp" if name == palettes.COSINE else palettes.named(name)[0])
            if selected and name != value:
                picked = name
        imgui.end_combo()
    return picked


def _strip(panel, value, values, path: str) -> None:
    """The gradient over one period, as the shader's palette() gives it, with a tick at each stop."""
    width = imgui.calc_item_width()
    lo = imgui.get_cursor_screen_pos()
    draw_list = imgui.get_window_draw_list()
    colours = [imgui.color_convert_float4_to_u32(imgui.ImVec4(*c, 1.0))
               for c in palette_edits.preview(value, values, STRIP_STEPS + 1)]
    step = width / STRIP_STEPS
    for i in range(STRIP_STEPS):
        a, b = colours[i], colours[i + 1]
        draw_list.add_rect_filled_multi_color(imgui.ImVec2(lo.x + i * step, lo.y),
                                              imgui.ImVec2(lo.x + (i + 1) * step, lo.y + STRIP_HEIGHT), a, b, b, a)
    stops = palettes.stops_of(value)
    tick = imgui.color_convert_float4_to_u32(imgui.ImVec4(1.0, 1.0, 1.0, 0.9))
    for position, _ in stops or ():
        x = lo.x + position * width
        draw_list.add_triangle_filled(imgui.ImVec2(x, lo.y + STRIP_HEIGHT - 6), imgui.ImVec2(x - 4, lo.y + STRIP_HEIGHT + 2),
                                      imgui.ImVec2(x + 4, lo.y + STRIP_HEIGHT + 2), tick)
    imgui.dummy(imgui.ImVec2(width, STRIP_HEIGHT + 4))
    panel.widgets.record(f"{path}.gradient", width)


def _stops(panel, stops, path: str):
    """A row per stop: colour, position, remove; then "add stop". The edited stops, or None."""
    edited = None
    swatch = int(imgui.ColorEditFlags_.no_inputs) | int(imgui.ColorEditFlags_.float)
    for i, (position, colour) in enumerate(stops):
        where = f"{path}.stops[{i}]"
        changed, rgb = imgui.color_edit3(f"##{where}.colour", list(colour), swatch)
        panel.widgets.record(f"{where}.colour")
        if changed:
            edited = palette_edits.with_colour(stops, i, rgb)
        imgui.same_line()
        imgui.set_next_item_width(imgui.calc_item_width() - imgui.get_frame_height() - 8)
        changed, at = imgui.slider_float(f"##{where}.position", position, 0.0, 1.0, "%.3f",
                                         int(imgui.SliderFlags_.always_clamp))
        panel.widgets.record(f"{where}.position")
        if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip("Position 0..1: held between its neighbours")
        if changed:
            edited = palette_edits.with_position(stops, i, at)
        imgui.same_line()
        imgui.begin_disabled(len(stops) <= 2)
        if panel.widgets.button(f"x##{where}.remove", f"{where}.remove", "Remove this stop"):
            edited = palette_edits.without_stop(stops, i)
        imgui.end_disabled()
    imgui.begin_disabled(len(stops) >= MAX_STOPS)
    if panel.widgets.button(f"add stop##{path}", f"{path}.add", f"In the widest gap (at most {MAX_STOPS} stops)"):
        edited = palette_edits.with_stop_added(stops)
    imgui.end_disabled()
    return edited
