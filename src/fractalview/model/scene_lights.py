"""The lights besides the sun: a scene's [[lights]] array, validated into Light values.

    [[lights]]
    kind = "point"                  # a file in shaders/lights/: point or directional
    position = [1.5, -1.0, 2.0]     # point: where it is (directional: direction = [x, y, z], towards it)
    colour = [1.0, 0.6, 0.3]
    strength = 4.0                  # point: what a facing surface 1 unit away gets, in the sun's unit
    shadows = true                  # shadow rays to it, by the scene's shadow effect (default false)

At most MAX_LIGHTS of them. A kind's parameters are declared in its GLSL file and are uniforms (dragging
a light never recompiles); kind and shadows are the engine's keys, declared here, and compiled in (the
number of lights and which cast shadows are #defines: light_build.py). A problem names the light by its
place and the key: `scene.toml: lights[1] kind: unknown kind of light 'spot' (known: ...)`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from ..library import catalog
from ..library.declarations import Param, Unit
from ..messages import shown_name, shown_value
from .tables import ReadOnly, SceneError, check, no_unknown, table

MAX_LIGHTS = 3  # the lights core/lights.glsl has hooks for
SHADOWS = Param("shadows", "bool", False, help="Cast shadows: shadow rays to the light, made by the scene's "
                "shadow effect (soft or hard shadows; without one no light casts shadows)")
ENGINE_KEYS = ("kind", SHADOWS.key)


@dataclass(frozen=True)
class Light:
    kind: str  # a file of shaders/lights/
    params: Mapping[str, Any]  # its declared parameters
    shadows: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "params", ReadOnly(self.params))

    def unit(self) -> Unit:
        return catalog.lights()[self.kind]

    def to_dict(self) -> dict[str, Any]:
        plain = {k: list(v) if isinstance(v, tuple) else v for k, v in self.params.items()}
        return {"kind": self.kind, **plain, SHADOWS.key: self.shadows}


def lights_from_data(given: Any, source: str) -> tuple[Light, ...]:
    """Validate a [[lights]] array into Lights; omitted values take their declared defaults."""
    if not isinstance(given, list):
        raise SceneError(f"{source}: lights: expected an array of tables ([[lights]]), got {shown_value(given)}")
    if len(given) > MAX_LIGHTS:
        raise SceneError(f"{source}: lights: at most {MAX_LIGHTS} lights besides the sun, got {len(given)}")
    return tuple(_light(entry, source, f"lights[{i}]") for i, entry in enumerate(given))


def _light(entry: Any, source: str, where: str) -> Light:
    if not isinstance(entry, Mapping):
        raise SceneError(f"{source}: {where}: expected a table like {{ kind = \"point\", ... }}, got {shown_value(entry)}")
    kinds = catalog.lights()
    if "kind" not in entry:
        raise SceneError(f"{source}: {where} kind: missing (one of {', '.join(kinds)})")
    kind = entry["kind"]
    if not isinstance(kind, str) or kind not in kinds:
        raise SceneError(f"{source}: {where} kind: unknown kind of light {shown_name(kind)} (known: {', '.join(kinds)})")
    unit = kinds[kind]
    no_unknown(entry, ENGINE_KEYS + tuple(p.key for p in unit.params), source, where)
    params = table({where: {k: v for k, v in entry.items() if k not in ENGINE_KEYS}}, where, unit.params, source)
    shadows = check(SHADOWS, entry[SHADOWS.key], source, where, SHADOWS.key) if SHADOWS.key in entry else SHADOWS.default
    return Light(kind, params, shadows)
