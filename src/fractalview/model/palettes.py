"""Gradient palettes for the colouring effects: a palette is a list of stops (position 0..1, sRGB colour).

A scene names one in `[colouring] palette`: "cosine" (the default: core/colouring.glsl's cosine ramp
between the material's base and accent colours, as before palettes existed), the stem of a file in
palettes/ (palettes/fire.toml: `stops = [[0.0, [r, g, b]], ...]` and a `help` line), or the stops inline.
The palette list is a directory listing, as the fractal list is. The shader gets the stops as uniforms
(u_palette_stops, u_palette_size: core/palette.glsl), in OKLab, so editing a stop never recompiles.
"""

from __future__ import annotations

import tomllib
from functools import cache, lru_cache
from typing import Any

from ..library.declarations import Param, ValueProblem
from ..library.paths import palettes_dir
from ..messages import shown_name, shown_value

COSINE = "cosine"  # the built-in ramp between the material's base and accent colours: no stops
MAX_STOPS = 16  # the shader's array: 64 uniform components (scene_objects.OBJECT_UNIFORM_COMPONENTS leaves room)
FILE_KEYS = ("help", "stops")
_POSITION = Param("position", "float", 0.0, 0.0, 1.0)
_COLOUR = Param("colour", "vec3", (0.0, 0.0, 0.0), 0.0, 1.0)

Stops = tuple[tuple[float, tuple[float, float, float]], ...]


class PaletteParam(Param):
    """`[colouring] palette`: a name or a list of stops, checked here; not a uniform of its own (the
    renderer sets the stops' uniforms from it: uniforms())."""

    def check(self, value: Any) -> str | Stops:
        return checked(value)

    def describe_range(self) -> str:
        return f"{' | '.join(known())} | [[position, [r, g, b]], ...] (2 to {MAX_STOPS} stops)"


PALETTE = PaletteParam("palette", "palette", COSINE, help="Gradient the colouring effects index: a name from "
                       "palettes/, cosine (the base -> accent ramp), or inline stops [[position, [r, g, b]], ...]")


def names() -> list[str]:
    """The palettes of palettes/, by file stem."""
    return sorted(p.stem for p in palettes_dir().glob("*.toml") if p.stem != COSINE)


def known() -> list[str]:
    return [COSINE] + names()


def checked(value: Any) -> str | Stops:
    """A palette value in canonical form (a known name, or a tuple of stops) or ValueProblem."""
    if isinstance(value, str):
        if value != COSINE:
            if value not in names():
                raise ValueProblem(f"unknown palette {shown_name(value)} (known: {', '.join(known())})")
            try:
                named(value)
            except PaletteFileError as exc:  # a broken shipped file is the scene's problem too
                raise ValueProblem(str(exc)) from None
        return value
    return checked_stops(value)


def checked_stops(value: Any) -> Stops:
    if not isinstance(value, (list, tuple)):
        raise ValueProblem(f"expected a palette name ({', '.join(known())}) or a list of stops "
                           f"[[position, [r, g, b]], ...], got {shown_value(value)}")
    if not 2 <= len(value) <= MAX_STOPS:
        raise ValueProblem(f"{len(value)} stop{'' if len(value) == 1 else 's'}: a palette has 2 to {MAX_STOPS}")
    stops = []
    for i, stop in enumerate(value):
        if not isinstance(stop, (list, tuple)) or len(stop) != 2:
            raise ValueProblem(f"stops[{i}]: expected [position, [r, g, b]], got {shown_value(stop)}")
        for param, part in zip((_POSITION, _COLOUR), stop):
            try:
                param.check(part)
            except ValueProblem as exc:
                raise ValueProblem(f"stops[{i}] {param.key}: {exc}") from None
        position, colour = _POSITION.check(stop[0]), _COLOUR.check(stop[1])
        if stops and position < stops[-1][0]:
            raise ValueProblem(f"stops[{i}] position: {position:g} comes before stops[{i - 1}] at "
                               f"{stops[-1][0]:g} (stops go in order of position)")
        stops.append((position, colour))
    return tuple(stops)


class PaletteFileError(ValueError):
    """A palette file that cannot be used, in one line naming the file and the key."""


@cache
def named(name: str) -> tuple[str, Stops]:
    """(help, stops) of palettes/NAME.toml."""
    path = palettes_dir() / f"{name}.toml"
    where = f"palettes/{name}.toml"
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise PaletteFileError(f"{where}: cannot read: {exc}") from None
    for key in data:
        if key not in FILE_KEYS:
            raise PaletteFileError(f"{where}: {shown_name(key)}: unknown key (known: {', '.join(FILE_KEYS)})")
    if not isinstance(data.get("help", ""), str):
        raise PaletteFileError(f"{where}: help: expected a line of text")
    if "stops" not in data:
        raise PaletteFileError(f"{where}: stops: missing (a list of [position, [r, g, b]])")
    try:
        return data.get("help", ""), checked_stops(data["stops"])
    except ValueProblem as exc:
        raise PaletteFileError(f"{where}: stops: {exc}") from None


def stops_of(value: str | Stops) -> Stops | None:
    """The stops a checked palette value stands for; None for the cosine ramp."""
    if isinstance(value, str):
        return None if value == COSINE else named(value)[1]
    return value


@lru_cache(maxsize=64)
def uniforms(value: str | Stops) -> dict[str, Any]:
    """core/palette.glsl's uniforms for a checked palette value: the stops' positions and OKLab colours,
    padded to MAX_STOPS; u_palette_size 0 selects the cosine ramp."""
    stops = stops_of(value)
    if stops is None:
        return {"u_palette_size": 0}
    from . import oklab  # here, not at the top: `fractalview list` needs no numpy

    lab = oklab.from_linear(oklab.srgb_to_linear([colour for _, colour in stops]))
    rows = [(float(p), *map(float, c)) for (p, _), c in zip(stops, lab)]
    rows += [rows[-1]] * (MAX_STOPS - len(rows))
    return {"u_palette_size": len(stops), "u_palette_stops": tuple(rows)}


def gradient(stops: Stops, t) -> Any:
    """Linear RGB of the gradient at t (an array, 0..1): what core/palette.glsl's palette_gradient gives,
    for the panel's preview and the tests. Before the first stop its colour, after the last the last's."""
    import numpy as np

    from . import oklab

    positions = np.array([p for p, _ in stops])
    lab = oklab.from_linear(oklab.srgb_to_linear([c for _, c in stops]))
    t = np.asarray(t, np.float64)
    mixed = np.stack([np.interp(t, positions, lab[:, k]) for k in range(3)], axis=-1)
    return oklab.to_linear(mixed)


def cosine_stops(base, accent, count: int = 13) -> Stops:
    """Stops that follow core/colouring.glsl's cosine ramp from `base` to `accent` and back (linear
    colours, as [colouring] holds them), sampled evenly: 13 stops keep within 3/255 of it in sRGB
    (palettes/classic.toml is this for the default colours; the editor starts from it)."""
    import math

    from . import oklab

    stops = []
    for i in range(count):
        position = i / (count - 1)
        w = 0.5 - 0.5 * math.cos(2.0 * math.pi * position)
        linear = [b + (a - b) * w for b, a in zip(base, accent)]
        srgb = oklab.linear_to_srgb(linear)
        stops.append((round(position, 6), tuple(round(float(c), 4) for c in srgb)))
    return tuple(stops)
