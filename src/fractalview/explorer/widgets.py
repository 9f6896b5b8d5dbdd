"""One imgui widget per declared parameter, chosen from its declaration alone (type, range, choices):

    float, int   slider over [min, max] (logarithmic when the range spans three decades), a drag
                 field when unbounded; Ctrl+click types a value
    bool         checkbox
    choice       combo of the declared choices
    vec3         colour editor when the range is exactly [0, 1], else three sliders (or drag fields)
    angle        (unit=degrees, float or vec3) a drag field, ANGLE_SPEED degrees a pixel within the range:
                 a slider over 360 degrees turns several degrees a pixel, too coarse to place anything

The declaration's help, range and default are the tooltip; right-click resets to the default. Each
widget's screen rectangle is recorded under its id (for FRACTALVIEW_UI_MAP, which the tests read).
"""

from __future__ import annotations

import contextlib
from typing import Any, Iterator, Mapping

from imgui_bundle import imgui

from ..library.declarations import Param

FORMAT = "%.4g"
ANGLE_SPEED = 0.25  # degrees a pixel of drag (Shift: faster, Alt: slower, as imgui's drags)
ANGLE_FORMAT = "%.4g\u00b0"  # the default font has Latin-1, so the degree sign
# a value's frame, as keyframe editors colour theirs: a key here, driven by a track, edited and not keyed
TRACK_COLOURS = {"key": imgui.ImVec4(0.55, 0.5, 0.1, 0.9), "driven": imgui.ImVec4(0.2, 0.42, 0.2, 0.9),
                 "edited": imgui.ImVec4(0.62, 0.33, 0.08, 0.9)}
_FRAME_PARTS = (imgui.Col_.frame_bg, imgui.Col_.frame_bg_hovered, imgui.Col_.frame_bg_active)


class Widgets:
    def __init__(self):
        self.rects: dict[str, list[float]] = {}

    def record(self, widget_id: str, width: float | None = None) -> None:
        """Remember the last item's rectangle; `width` narrows it to the widget's frame (an item's
        rectangle also holds its label, to the right)."""
        lo, size = imgui.get_item_rect_min(), imgui.get_item_rect_size()
        w = size.x if width is None else min(size.x, width)
        self.rects[widget_id] = [round(lo.x, 1), round(lo.y, 1), round(w, 1), round(size.y, 1)]

    def record_window(self, widget_id: str) -> None:
        pos, size = imgui.get_window_pos(), imgui.get_window_size()
        self.rects[widget_id] = [round(pos.x, 1), round(pos.y, 1), round(size.x, 1), round(size.y, 1)]

    def text_field(self, label: str, text: str, widget_id: str) -> str:
        """A one-line text field whose text is all selected when it is clicked, so typing replaces it:
        a path typed into a prefilled field never ends up spliced into the old one."""
        _, text = imgui.input_text(label, text, imgui.InputTextFlags_.auto_select_all)
        self.record(widget_id)
        return text

    def path_field(self, label: str, text: str, widget_id: str) -> tuple[str, bool]:
        """A text_field for a path: (its text, whether Enter was pressed in it)."""
        entered, text = imgui.input_text(label, text, imgui.InputTextFlags_.auto_select_all
                                         | imgui.InputTextFlags_.enter_returns_true)
        self.record(widget_id)
        return text, entered

    def param(self, param: Param, value: Any, widget_id: str) -> tuple[bool, Any]:
        """Draw the widget; (changed, new value). The value is returned in the Param's canonical form."""
        label = f"{param.key}##{widget_id}"
        if param.type != "bool":
            label = fit_label(label)
        frame = imgui.calc_item_width()
        changed, new = _widget(param, value, label)
        self.record(widget_id, None if param.type == "bool" else frame)
        if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip(tooltip(param))
        if imgui.is_item_clicked(imgui.MouseButton_.right) and value != param.default:
            return True, param.default
        if changed:
            return True, _canonical(param, new)
        return False, value

    def catalogue_items(self, units: Mapping[str, Any], current: str, tag: str = "",
                        record: str | None = None) -> str | None:
        """The rows of an open combo over a catalogue (fractals, shapes, lights ...): each name, its help as
        the tooltip, recorded as record + name where given; the name picked other than current, else None.
        tag: an id suffix ("##add.light") where the same names stand in another combo."""
        picked = None
        for name, unit in units.items():
            chosen, _ = imgui.selectable(f"{name}{tag}", name == current)
            if record is not None:
                self.record(f"{record}{name}")
            if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
                imgui.set_tooltip(unit.help)
            if chosen and name != current:
                picked = name
        return picked

    def catalogue_combo(self, label: str, units: Mapping[str, Any], current: str, tag: str = "",
                        record: str | None = None) -> str | None:
        """A combo over a catalogue showing current (an adder shows ""): the name picked, else None."""
        if not imgui.begin_combo(label, current):
            return None
        picked = self.catalogue_items(units, current, tag, record)
        imgui.end_combo()
        return picked

    def button(self, label: str, widget_id: str, tip: str = "") -> bool:
        pressed = imgui.button(label)
        self.record(widget_id)
        if tip and imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip(tip)
        return pressed

    def checkbox(self, label: str, value: bool, widget_id: str, tip: str = "") -> tuple[bool, bool]:
        changed, value = imgui.checkbox(label, value)
        self.record(widget_id)
        if tip and imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
            imgui.set_tooltip(tip)
        return changed, value


@contextlib.contextmanager
def track_coloured(state: str | None) -> Iterator[None]:
    """The widgets drawn meanwhile framed in the colour of their timeline state (TRACK_COLOURS: a key,
    a driven value, an edit not keyed; none for None), hovered and dragged too, so that the mark stays
    while the value is edited."""
    colour = TRACK_COLOURS.get(state)
    if colour is not None:
        for part in _FRAME_PARTS:
            imgui.push_style_color(part, colour)
    try:
        yield
    finally:
        if colour is not None:
            imgui.pop_style_color(len(_FRAME_PARTS))


def tooltip(param: Param) -> str:
    default = ", ".join(f"{v:g}" for v in param.default) if param.type == "vec3" else param.default
    lines = [f"{param.key}: {param.help}" if param.help else param.key, f"range {param.describe_range()}, default {default}"]
    if is_angle(param):
        lines.append(f"drag: {ANGLE_SPEED:g} degrees a pixel; Ctrl+click to type a value; right-click to reset")
    elif param.type in ("float", "int", "vec3"):
        lines.append("Ctrl+click to type a value; right-click to reset")
    else:
        lines.append("right-click to reset")
    return "\n".join(lines)


def _flags(param: Param) -> int:
    flags = imgui.SliderFlags_.always_clamp
    if param.min is not None and param.max is not None and param.min > 0 and param.max / param.min >= 1000:
        flags |= imgui.SliderFlags_.logarithmic
    return int(flags)


def _bounded(param: Param) -> bool:
    return param.min is not None and param.max is not None


def is_angle(param: Param) -> bool:
    """Declared in degrees (unit=degrees): dragged finely, not slid over its range."""
    return param.unit == "degrees" and param.type in ("float", "vec3")


def _angle(param: Param, value: Any, label: str) -> tuple[bool, Any]:
    lo = param.min if param.min is not None else 0.0  # imgui's drags: min == max means unbounded
    hi = param.max if param.max is not None else 0.0
    flags = int(imgui.SliderFlags_.always_clamp) if _bounded(param) else 0
    if param.type == "vec3":
        return imgui.drag_float3(label, list(value), ANGLE_SPEED, lo, hi, ANGLE_FORMAT, flags)
    return imgui.drag_float(label, float(value), ANGLE_SPEED, lo, hi, ANGLE_FORMAT, flags)


def _widget(param: Param, value: Any, label: str) -> tuple[bool, Any]:
    if param.type == "bool":
        return imgui.checkbox(label, bool(value))
    if param.choices:
        changed, index = imgui.combo(label, param.choices.index(value), list(param.choices))
        return changed, param.choices[index]
    if is_angle(param):
        return _angle(param, value, label)
    if param.type == "vec3":
        if param.min == 0.0 and param.max == 1.0:
            return imgui.color_edit3(label, list(value), int(imgui.ColorEditFlags_.float))
        if _bounded(param):
            return imgui.slider_float3(label, list(value), param.min, param.max, FORMAT, _flags(param))
        return imgui.drag_float3(label, list(value), 0.01, 0.0, 0.0, FORMAT)
    if param.type == "int":
        if _bounded(param):
            return imgui.slider_int(label, int(value), int(param.min), int(param.max), "%d", _flags(param))
        return imgui.drag_int(label, int(value))
    if _bounded(param):
        return imgui.slider_float(label, float(value), param.min, param.max, FORMAT, _flags(param))
    return imgui.drag_float(label, float(value), 0.01, 0.0, 0.0, FORMAT)


def _canonical(param: Param, value: Any) -> Any:
    if param.type == "vec3":
        lo = param.min if param.min is not None else -float("inf")
        hi = param.max if param.max is not None else float("inf")
        return tuple(min(hi, max(lo, float(v))) for v in value)
    if param.type == "int":
        return int(value)
    if param.type == "float":
        return float(value)
    return value


def flow_checkboxes(labels: list[str]) -> list[bool]:
    """Place checkboxes side by side while they fit the panel's width, wrapping to the next line before
    one would be clipped at its edge. Call before each; True where it continues the line."""
    style = imgui.get_style()
    right = imgui.get_cursor_screen_pos().x + imgui.get_content_region_avail().x
    x, placed = imgui.get_cursor_screen_pos().x, []
    for k, label in enumerate(labels):
        width = imgui.get_frame_height() + style.item_inner_spacing.x + imgui.calc_text_size(label.split("##")[0]).x
        same = k > 0 and x + style.item_spacing.x + width <= right
        x = (x + style.item_spacing.x if same else imgui.get_cursor_screen_pos().x) + width
        placed.append(same)
    return placed


# --- fitting the panel's width: no text is cut at its edge, however narrow the panel is dragged ----------

def visible(label: str) -> str:
    return label.split("##")[0]


def button_width(label: str) -> float:
    return imgui.calc_text_size(visible(label)).x + 2 * imgui.get_style().frame_padding.x


def box_width(label: str) -> float:
    """A checkbox's or a radio button's: its box, then its label."""
    return imgui.get_frame_height() + imgui.get_style().item_inner_spacing.x + imgui.calc_text_size(visible(label)).x


def beside(width: float) -> None:
    """same_line() where an item `width` wide still fits before the panel's edge; else the next line."""
    imgui.same_line()
    if imgui.get_content_region_avail().x < width:
        imgui.new_line()


def fit_label(label: str, least_share: float = 0.5) -> str:
    """Size the next labelled widget (slider, field) so that its label fits beside it, the widget keeping
    at least `least_share` of the width; a label still too long is cut with an ellipsis (the widget's
    tooltip names it). The label to draw, its id unchanged."""
    style = imgui.get_style()
    avail = imgui.get_content_region_avail().x
    text, _, widget_id = label.partition("##")
    room = lambda t: imgui.calc_text_size(t).x + style.item_inner_spacing.x  # noqa: E731
    frame = max(avail * least_share, avail - room(text))
    imgui.set_next_item_width(frame)
    if not text or room(text) <= avail - frame:
        return label
    while len(text) > 1 and room(text + "...") > avail - frame:
        text = text[:-1]
    return f"{text}...##{widget_id or label}"

