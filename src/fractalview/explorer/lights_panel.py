"""The panel's view of a scene's lights besides the sun: a section per light with its kind, its declared
parameters (position or direction, colour, strength) and whether it casts shadows, a button to remove it,
and a list to add one (at most scene_lights.MAX_LIGHTS). Everything is read from the declarations; what
the user asks for goes back as intents: AddLight, RemoveLight, SetLightKind, and SetValue with where
("lights[i]",) for a value.
"""

from __future__ import annotations

from imgui_bundle import imgui

from ..compose.light_build import SHADOW_STAGE
from ..library import catalog
from ..model.scene_lights import MAX_LIGHTS, SHADOWS
from . import intents as do
from .style import DIM
from .widgets import beside, button_width


def draw(panel, state, intents: list) -> None:
    """The "Lights" section (open where the scene has lights): `panel` lends its widgets, its headers and
    its parameter widgets."""
    scene = state.shown
    flags = int(imgui.TreeNodeFlags_.default_open) if scene.lights else 0
    if not panel._header(f"Lights ({len(scene.lights)} besides the sun)", "lights", flags):
        return
    casting = [name for name, unit in catalog.effects().items()
               if SHADOW_STAGE in unit.attrs.get("stage", "").split(",")]
    shadowed = any(name in scene.effects for name in casting)
    for index, light in enumerate(scene.lights):
        _light(panel, light, index, shadowed, casting, intents)
    _adder(panel, len(scene.lights), intents)


def _light(panel, light, index: int, shadowed: bool, casting: list[str], intents: list) -> None:
    path = f"lights[{index}]"
    if not imgui.tree_node_ex(f"{path}: {light.kind}##{path}", int(imgui.TreeNodeFlags_.default_open)):
        return
    kinds = catalog.lights()
    kind = panel.widgets.catalogue_combo(f"kind##{path}", kinds, light.kind)
    if kind is not None:
        intents.append(do.SetLightKind(index, kind))
    panel.widgets.record(f"light.{path}.kind")
    beside(button_width("remove"))
    if panel.widgets.button(f"remove##{path}", f"light.{path}.remove"):
        intents.append(do.RemoveLight(index))
    tip = SHADOWS.help if shadowed else f"{SHADOWS.help}\n(now none: switch on {' or '.join(casting) or 'a shadow effect'})"
    changed, on = panel.widgets.checkbox(f"shadows##{path}", light.shadows, f"light.{path}.shadows", tip)
    if changed:
        intents.append(do.SetValue((path,), SHADOWS.key, on))
    if light.shadows and not shadowed:
        beside(imgui.calc_text_size("(no shadow effect on)").x)
        imgui.text_colored(DIM, "(no shadow effect on)")
    if light.kind in kinds:
        panel._params(kinds[light.kind].params, light.params, (path,), intents)
    imgui.tree_pop()


def _adder(panel, count: int, intents: list) -> None:
    imgui.begin_disabled(count >= MAX_LIGHTS)
    added = panel.widgets.catalogue_combo("add light##lights", catalog.lights(), "", "##add.light", "add.light.")
    if added is not None:
        intents.append(do.AddLight(added))
    panel.widgets.record("add.light")
    imgui.end_disabled()
