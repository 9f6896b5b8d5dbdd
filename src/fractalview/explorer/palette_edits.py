"""What the palette editor (palette_panel.py) does to a palette, without imgui: each function takes the
stops and gives new ones, which the panel hands to the Scene as `[colouring] palette` (validated there,
undoable like any edit). A named palette, once a stop of it is edited, becomes inline stops."""

from __future__ import annotations

from typing import Any, Mapping

from ..model import oklab, palettes
from ..model.palettes import MAX_STOPS, Stops


def label(value: str | Stops) -> str:
    """What the palette chooser shows for a palette value."""
    return value if isinstance(value, str) else f"custom ({len(value)} stops)"


def editable(value: str | Stops, colouring: Mapping[str, Any]) -> Stops:
    """The stops to edit: a named palette's, a custom one's, or for the cosine ramp stops that follow it
    from the scene's base to its accent (palettes.cosine_stops)."""
    stops = palettes.stops_of(value)
    return stops if stops is not None else palettes.cosine_stops(colouring["base"], colouring["accent"])


def with_colour(stops: Stops, index: int, colour) -> Stops:
    rgb = tuple(min(1.0, max(0.0, float(c))) for c in colour)
    return stops[:index] + ((stops[index][0], rgb),) + stops[index + 1:]


def with_position(stops: Stops, index: int, position: float) -> Stops:
    """The stop moved to `position`, held between its neighbours: stops keep their order, so the slider
    being dragged keeps its stop (a stop dragged past another would swap places under the mouse)."""
    low = stops[index - 1][0] if index > 0 else 0.0
    high = stops[index + 1][0] if index + 1 < len(stops) else 1.0
    held = min(high, max(low, float(position)))
    return stops[:index] + ((held, stops[index][1]),) + stops[index + 1:]


def with_stop_added(stops: Stops) -> Stops:
    """A new stop in the middle of the widest gap, with the gradient's colour there, so that adding one
    changes nothing until it is edited. Unchanged at MAX_STOPS."""
    if len(stops) >= MAX_STOPS:
        return stops
    gaps = [stops[i + 1][0] - stops[i][0] for i in range(len(stops) - 1)]
    i = max(range(len(gaps)), key=gaps.__getitem__)
    position = round(0.5 * (stops[i][0] + stops[i + 1][0]), 6)
    colour = tuple(round(float(c), 4) for c in oklab.linear_to_srgb(palettes.gradient(stops, position)))
    return stops[:i + 1] + ((position, colour),) + stops[i + 1:]


def without_stop(stops: Stops, index: int) -> Stops:
    """The stop removed; unchanged where only two are left (a palette has at least two)."""
    return stops if len(stops) <= 2 else stops[:index] + stops[index + 1:]


def preview(value: str | Stops, colouring: Mapping[str, Any], count: int) -> list[tuple[float, float, float]]:
    """sRGB colours at `count` even steps over one period: what the shader's palette() shows, for the
    gradient strip (the cosine ramp from the scene's base and accent, as core/colouring.glsl mixes them)."""
    import numpy as np

    t = np.linspace(0.0, 1.0, count)
    stops = palettes.stops_of(value)
    if stops is None:
        w = (0.5 - 0.5 * np.cos(2.0 * np.pi * t))[:, None]
        linear = np.asarray(colouring["base"]) * (1.0 - w) + np.asarray(colouring["accent"]) * w
    else:
        linear = palettes.gradient(stops, t)
    return [tuple(map(float, c)) for c in oklab.linear_to_srgb(linear)]
