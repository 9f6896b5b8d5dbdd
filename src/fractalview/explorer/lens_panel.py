"""Depth of field in the camera section: the aperture and the focus distance on logarithmic sliders
(lens radii and distances that matter span decades, from 0 up), what is in focus now, and "focus on the
centre", which puts the plane in focus at the surface under the middle of the view (what O picks as the
orbit target). Edits go back as SetValue(("camera",), KEY, value) intents, as the panel's others do.

UI map ids: camera.aperture, camera.focus_distance, camera.focus_here.
"""

from __future__ import annotations

import math

from imgui_bundle import imgui

from ..model.sections import CAMERA
from ..rendering import lens
from . import intents as do
from .style import DIM
from .widgets import fit_label, tooltip, track_coloured

KEYS = ("aperture", "focus_distance")  # drawn here, not by the panel's generic parameter widgets


def draw(panel, state, intents: list) -> None:
    imgui.separator_text("Depth of field")
    camera = state.shown.camera
    reach = {"aperture": CAMERA.param("aperture").max,  # a focus past the longest ray shows nothing
             "focus_distance": min(CAMERA.param("focus_distance").max, float(state.shown.quality["max_distance"]))}
    for key in KEYS:
        value = _slider(panel, CAMERA.param(key), float(camera[key]), reach[key])
        if value is not None:
            intents.append(do.SetValue(("camera",), key, value))
    where = " (the target's distance)" if camera["focus_distance"] == 0.0 else ""
    sharp = "a pinhole: all in focus" if camera["aperture"] == 0.0 else f"in focus at {lens.focus_distance(camera):.4g}{where}"
    imgui.text_colored(DIM, sharp)
    if panel.widgets.button("focus on the centre", "camera.focus_here",
                            "The plane in focus through the surface under the middle of the view (else the target)"):
        intents.append(do.SetValue(("camera",), "focus_distance", focus_here(state.controller, camera)))


def focus_here(controller, camera) -> float:
    """The distance to the surface straight ahead, marched as the orbit target is picked; where nothing
    is hit, the target's distance (what focus_distance 0 means)."""
    picked = controller.pick_target(camera)
    return math.dist(picked["position"], picked["target"])


def _slider(panel, param, value: float, high: float) -> float | None:
    """A logarithmic slider from 0 (ImGui reaches 0 at its left end); the new value, or None."""
    path = f"camera.{param.key}"
    flags = int(imgui.SliderFlags_.logarithmic) | int(imgui.SliderFlags_.always_clamp)
    frame = imgui.calc_item_width()
    with track_coloured(panel._state(path)):  # the timeline's marks, as the panel's parameter widgets show them
        changed, new = imgui.slider_float(fit_label(f"{param.key}##{path}"), value, 0.0, max(high, value), "%.4g",
                                          flags)
    panel.widgets.record(path, frame)
    if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
        imgui.set_tooltip(tooltip(param))
    if imgui.is_item_clicked(imgui.MouseButton_.right) and value != param.default:
        return param.default
    return float(new) if changed else None
