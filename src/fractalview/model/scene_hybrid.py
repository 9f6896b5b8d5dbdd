"""[hybrid]: formulas chained with the scene's fractal in one orbit, validated. The chain's knobs come from
the hybrid section's declarations (core/hybrid.glsl), each slot's range from core/hybrid_slot.glsl and its
parameters from its formula's file; every problem is one line naming the slot and the key.
"""

from __future__ import annotations

from typing import Any, Mapping

from ..compose import hybrid_build
from ..library import catalog
from ..library.declarations import Param
from ..messages import shown_name, shown_value
from .tables import SceneError, no_unknown
from .tables import table as _table

HYBRID = "hybrid"  # the section: formulas chained with the first in one orbit ([[hybrid.slots]])

# The older [hybrid] form: one second formula (formula, [hybrid.params]) and how the two took turns. Read
# as the two slots it describes; a scene is always written with [[hybrid.slots]].
OLD_HYBRID = (
    Param("mode", "choice", "ranges", choices=("alternate", "ranges"),
          help="alternate: first, second, first, ...; ranges: first_iterations of the first, then the second"),
    Param("first_iterations", "int", 2, 0, 64, help="ranges: iterations of the first formula"),
)
OLD_HYBRID_KEYS = ("formula", "params") + tuple(p.key for p in OLD_HYBRID)


def hybrid_from_data(given: Any, first: str, quality: Mapping[str, Any], source: str) -> dict[str, Any]:
    """[hybrid]: the chain's knobs and its slots: [[hybrid.slots]], slot 0 being the scene's fractal with
    [params] (its table holds only its range), each further slot a formula with its own params and range.
    The older form (formula = NAME, [hybrid.params], mode, first_iterations) is read as its two slots."""
    if not isinstance(given, Mapping):
        raise SceneError(f"{source}: [hybrid]: expected a table")
    knobs = catalog.sections()[HYBRID].params
    no_unknown(given, tuple(p.key for p in knobs) + ("slots",) + OLD_HYBRID_KEYS, source, HYBRID)
    old = [key for key in OLD_HYBRID_KEYS if key in given]
    if "slots" in given and old:
        raise SceneError(f"{source}: [hybrid] {old[0]}: give either [[hybrid.slots]] or the older "
                         "formula = NAME form, not both")
    if "slots" not in given and not old:
        raise SceneError(f"{source}: [hybrid] slots: expected [[hybrid.slots]] tables (slot 0 the fractal's, "
                         "then a formula = NAME in each further one)")
    slots = _slots(given["slots"], source) if "slots" in given else _old_slots(given, source)
    capable = _hybrid_formulas()
    if first not in capable:
        raise SceneError(f"{source}: [hybrid]: {first} cannot take part in a hybrid (those that can: {', '.join(capable)})")
    if quality["precision"] != "float":
        raise SceneError(f"{source}: [quality] precision: hybrids run in float only")
    knobs_given = _table({HYBRID: {p.key: given[p.key] for p in knobs if p.key in given}}, HYBRID, knobs, source)
    taken = len(hybrid_build.schedule(slots, knobs_given["iterations"]))
    if taken < knobs_given["iterations"]:
        raise SceneError(f"{source}: [hybrid] slots: no slot takes iteration {taken} of the {knobs_given['iterations']} "
                         "(a slot takes the iterations from <= i < to); widen a slot's range or lower iterations")
    return {**knobs_given, "slots": slots}


def _hybrid_formulas() -> list[str]:
    return [name for name, unit in catalog.fractals().items() if unit.attrs.get("hybrid") == "true"]


def _slots(given: Any, source: str) -> tuple[dict[str, Any], ...]:
    """[[hybrid.slots]]: 2 to MAX_SLOTS tables; slot 0 is the fractal's, so only its range."""
    most = hybrid_build.MAX_SLOTS
    if not isinstance(given, list) or not all(isinstance(entry, Mapping) for entry in given):
        raise SceneError(f"{source}: [hybrid] slots: expected an array of tables ([[hybrid.slots]]), "
                         f"got {shown_value(given)}")
    if not 2 <= len(given) <= most:
        raise SceneError(f"{source}: [hybrid] slots: {len(given)} given; a hybrid chains 2 to {most} slots (slot 0 "
                         "the fractal's, then the formulas chained with it)")
    ranges = hybrid_build.slot_unit().params
    keys = tuple(p.key for p in ranges)
    out = []
    for k, entry in enumerate(given):
        where = f"{HYBRID}.slots[{k}]"
        if k == 0 and ("formula" in entry or "params" in entry):
            raise SceneError(f"{source}: [{where}] {'formula' if 'formula' in entry else 'params'}: slot 0 is the "
                             f"scene's fractal with [params]; its table takes only {', '.join(keys)}")
        no_unknown(entry, keys if k == 0 else ("formula", "params") + keys, source, where)
        slot = _range(entry, where, ranges, source)
        if k > 0:
            formula = _slot_formula(entry.get("formula"), where, source)
            params = _table({f"{where}.params": entry.get("params", {})}, f"{where}.params",
                            catalog.fractals()[formula].params, source)
            slot = {"formula": formula, "params": params, **slot}
        out.append(slot)
    return tuple(out)


def _range(entry: Mapping[str, Any], where: str, ranges: tuple[Param, ...], source: str) -> dict[str, Any]:
    slot = _table({where: {p.key: entry[p.key] for p in ranges if p.key in entry}}, where, ranges, source)
    if slot["to"] < slot["from"]:
        raise SceneError(f"{source}: [{where}] to: {slot['to']} is before from = {slot['from']} (a slot takes "
                         "the iterations from <= i < to)")
    return slot


def _slot_formula(name: Any, where: str, source: str) -> str:
    capable = _hybrid_formulas()
    if name in capable:
        return name
    why = ""
    if isinstance(name, str) and name in catalog.fractals():
        why = f" ({name} declares no hybrid=true: it provides no {name}_map step to chain)"
    elif isinstance(name, str) and name in catalog.nodes("shape"):
        why = f" ({name} is a shape; a slot takes a fractal)"
    raise SceneError(f"{source}: [{where}] formula: expected one of {', '.join(capable)}, got {shown_name(name)}{why}")


def _old_slots(given: Mapping[str, Any], source: str) -> tuple[dict[str, Any], ...]:
    """The older form's two slots: the fractal, then formula with [hybrid.params]; mode alternate takes
    turns of one iteration, ranges gives the first first_iterations to the fractal and the rest to formula."""
    formula = _slot_formula(given.get("formula"), HYBRID, source)
    params = _table({f"{HYBRID}.params": given.get("params", {})}, f"{HYBRID}.params",
                    catalog.fractals()[formula].params, source)
    old = _table({HYBRID: {p.key: given[p.key] for p in OLD_HYBRID if p.key in given}}, HYBRID, OLD_HYBRID, source)
    whole = hybrid_build.slot_unit().defaults()  # every iteration, turns of one
    n = old["first_iterations"]
    first, second = (whole, whole) if old["mode"] == "alternate" else ({**whole, "to": n}, {**whole, "from": n})
    return dict(first), {"formula": formula, "params": params, **second}
