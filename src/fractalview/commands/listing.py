"""`fractalview list`: the fractals, effects, nodes, lights and palettes there are, with their parameters."""

from __future__ import annotations

import argparse

TYPE_CHECKING = False
if TYPE_CHECKING:
    from ..library.declarations import Param


def run(argv: list[str]) -> int:
    from ..library import catalog
    from ..model.scene_objects import MATERIAL, TRANSFORM

    parser = argparse.ArgumentParser(prog="fractalview list", description="List fractals, effects and the "
                                     "nodes of scenes of objects, with their parameters.")
    parser.parse_args(argv)
    print("Fractals ([params] of a scene, or fractal = NAME in [[objects]]):")
    for name, unit in catalog.fractals().items():
        _print_unit(name, unit.help, unit.params)
    print("\nEffects ([effects] of a scene; each is compiled in only when listed):")
    for name, unit in catalog.effects().items():
        excludes = unit.attrs.get("excludes")
        _print_unit(name, unit.help + (f" (not with {excludes})" if excludes else ""), unit.params)
    headings = {"shape": "Shapes (shape = NAME in [[objects]], with its params)",
                "operator": "Operators (op = NAME in [[objects]]; their parameters sit beside op)",
                "deform": "Deformations (deform = [{ type = NAME, ... }] in [[objects]])",
                "domain": "Domain operations (domain = [{ type = NAME, ... }] in [[objects]])"}
    for kind, heading in headings.items():
        print(f"\n{heading}:")
        for name, unit in catalog.nodes(kind).items():
            _print_unit(name, unit.help, unit.params)
    print("\nLights ([[lights]] of a scene, up to 3: kind = NAME, its params, shadows = true|false):")
    for name, unit in catalog.lights().items():
        _print_unit(name, unit.help, unit.params)
    from ..model import palettes

    print("\nPalettes ([colouring] palette = NAME, a file of palettes/; or inline stops, see the README):")
    for name in palettes.known():
        _print_unit(name, "the cosine ramp between [colouring] base and accent (the default)"
                    if name == palettes.COSINE else palettes.named(name)[0], ())
    print("\nEvery object's tables:")
    for unit in (TRANSFORM, MATERIAL):
        _print_unit(unit.name, unit.help, unit.params)
    return 0


def _print_unit(name: str, help_text: str, params: tuple[Param, ...]) -> None:
    help_text = help_text.removeprefix(f"{name}: ")  # a formula from an older template names itself
    print(f"  {name}: {help_text}")
    for p in params:
        default = ",".join(f"{v:g}" for v in p.default) if p.type == "vec3" else p.default
        print(f"      {p.key:<14} {p.type:<6} {p.describe_range():<16} default {default!s:<12} {p.help}")

