"""The lights of a scene as GLSL: each light's kind file spliced under the light's prefix, and the hooks
core/light_link.glsl and core/lights.glsl read (see their headers and shaders/CONTRACT.md, "Lights").

Light k has the prefix lk: its kind is `#include "lights/KIND.glsl" as lk` (uniforms lk_position,
lk_colour, ...; its radiance lk_light). What is compiled in is the structure alone, the kinds and which
lights cast shadows, so dragging a light never recompiles; a scene without lights has none of this in
its program. A light's shadows are compiled in only where one of the scene's effects makes shadow rays
for lights (declares the light_visibility stage); without one, no light casts shadows, as the sun does not.
It names no kind of light and no effect.
"""

from __future__ import annotations

from typing import Any

from ..library import catalog

SHADOW_STAGE = "light_visibility"
LINK_FILE = "core/light_link.glsl"  # one light's share, added to the lights' before it, per light
CORE_FILE = "core/lights.glsl"


def structure(scene) -> tuple[tuple[str, bool], ...]:
    """What the composed source depends on: (kind, casts shadows) per light, in order."""
    effects = catalog.effects()
    shadowing = any(SHADOW_STAGE in effects[name].attrs.get("stage", "").split(",")
                    for name in scene.effects if name in effects)
    return tuple((light.kind, light.shadows and shadowing) for light in scene.lights)


def defines(lights: tuple[tuple[str, bool], ...]) -> dict[str, str | None]:
    """The hooks for these lights, injected at the top of the program (so that an effect file can hold
    its light_visibility function under #ifdef LIGHTS: a program without lights has none of it)."""
    if not lights:
        return {}
    out: dict[str, str | None] = {"LIGHTS": None}
    for k, (_, shadows) in enumerate(lights):
        if k:
            out[f"l{k}_AFTER"] = f"l{k - 1}_shade"
        if shadows:
            out[f"l{k}_SHADOWS"] = None
    out["LIGHTS_SHADE"] = f"l{len(lights) - 1}_shade"
    return out


def includes(lights: tuple[tuple[str, bool], ...]) -> list[str]:
    """The root source's lines for these lights: each light's kind file and its link of the chain
    (core/light_link.glsl), then core/lights.glsl."""
    if not lights:
        return []
    lines = []
    for k, (kind, _) in enumerate(lights):
        lines += [f'#include "lights/{kind}.glsl" as l{k}', f'#include "{LINK_FILE}" as l{k}']
    return lines + [f'#include "{CORE_FILE}"']


def uniforms(lights) -> dict[str, Any]:
    """Every light's uniform values, under the names its prefix gives them."""
    values: dict[str, Any] = {}
    for k, light in enumerate(lights):
        for param in light.unit().params:
            if param.uniform:
                values[f"l{k}_{param.key}"] = param.uniform_value(light.params[param.key])
    return values
