"""A hybrid as GLSL: each slot's files spliced under the slot's prefix, and the hooks core/hybrid.glsl calls.

Slot k has the prefix hk: its formula is `#include "fractals/NAME.glsl" as hk` (uniforms hk_power, the
step hk_map); its iteration range (from, to, repeat: declared in core/hybrid_slot.glsl) decides, with the
others', which slot takes each iteration: schedule() works that out once for every pixel and the program
reads it from the uniform u_hybrid_schedule. So two slots of one formula have their own parameters.
Slot 0 is the scene's fractal with [params]; the others are the [[hybrid.slots]] tables after it.

The chain loop is GLSL, written once in core/hybrid.glsl; this module writes only #include lines and
#defines, the uniform values under the slots' prefixes, and schedule(): which slot takes each iteration,
by the rule core/hybrid.glsl states (the float64 reference and the scene's validation use it). It names
no fractal.
"""

from __future__ import annotations

from typing import Any, Mapping

from ..library import catalog
from ..library.declarations import Unit

MAX_SLOTS = 6  # the most slots a [hybrid] chains (the scene refuses more)
SCHEDULE_LENGTH = 64  # u_hybrid_schedule's length: the most iterations a hybrid runs
SLOT_FILE = "core/hybrid_slot.glsl"
LINK_FILE = "core/hybrid_link.glsl"  # one slot's link of the chain, per slot
CHAIN_FILE = "core/hybrid.glsl"

def slot_unit() -> Unit:
    """The keys of a slot's iteration range (from, to, repeat), as core/hybrid_slot.glsl declares them
    (read again after catalog.reload(), as the catalogue is)."""
    return catalog.declared(SLOT_FILE, "slot", "hybrid_slot")


def chain(scene) -> list[tuple[str, Mapping[str, Any], Mapping[str, Any]]]:
    """(formula, its parameters, the slot's table) for each slot of a hybrid scene, slot 0 first."""
    slots = scene.hybrid["slots"]
    return [(scene.fractal, scene.params, slots[0])] + [(s["formula"], s["params"], s) for s in slots[1:]]


def structure(scene) -> tuple[str, ...] | None:
    """What a hybrid's composed source depends on: the slots' formulas, in order (None: no hybrid)."""
    return tuple(formula for formula, _, _ in chain(scene)) if scene.hybrid else None


def source_lines(formulas: tuple[str, ...]) -> list[str]:
    """The root source's lines for a chain of these formulas: every slot's files under its prefix, the
    hooks, and the chain itself (core/hybrid.glsl, which defines scene_de, scene_bound and
    SCENE_STEP_FACTOR)."""
    lines = []
    for k, name in enumerate(formulas):
        lines += [f'#include "fractals/{name}.glsl" as h{k}', f"#define h{k}_SLOT {k}"]
        if k:
            lines += [f"#define h{k}_AFTER_MAP h{k - 1}_chain_map",
                      f"#define h{k}_AFTER_STEP_FACTOR h{k - 1}_chain_step_factor"]
        lines.append(f'#include "{LINK_FILE}" as h{k}')
    lines.append(f"#define HYBRID_SLOTS {len(formulas)}")
    if formulas:
        last = len(formulas) - 1
        lines += [f"#define HYBRID_MAP h{last}_chain_map", f"#define HYBRID_STEP_FACTOR h{last}_chain_step_factor"]
    return lines + [f'#include "{CHAIN_FILE}"']


def uniforms(scene) -> dict[str, Any]:
    """{uniform: value} for every slot's formula parameters, under the slot's prefix, and the schedule: the
    slot of each iteration, the same for every pixel (u_hybrid_schedule in core/hybrid.glsl)."""
    values: dict[str, Any] = {}
    fractals = catalog.fractals()
    for k, (formula, params, _) in enumerate(chain(scene)):
        for param in fractals[formula].params:
            if param.uniform:
                values[f"h{k}_{param.key}"] = param.uniform_value(params[param.key])
    slots = schedule(scene.hybrid["slots"], SCHEDULE_LENGTH)
    values["u_hybrid_schedule"] = tuple(slots + [0] * (SCHEDULE_LENGTH - len(slots)))
    return values


def turn(slot: Mapping[str, Any], i: int) -> int:
    """The iterations a slot takes in a row when its turn comes at iteration i (hybrid_slot_turn)."""
    return slot["repeat"] if slot["from"] <= i < slot["to"] else 0


def schedule(slots, count: int) -> list[int]:
    """The slot that takes each of the first `count` iterations, by the rule core/hybrid.glsl states: the
    slots take turns in order; a slot whose turn is over, or that is out of its range, passes to the next.
    Shorter than `count` where no slot takes an iteration (the orbit ends there)."""
    order: list[int] = []
    slot, taken = 0, 0
    for i in range(count):
        for _ in range(len(slots) + 1):
            if taken < turn(slots[slot], i):
                taken += 1
                break
            slot, taken = (slot + 1) % len(slots), 0
        else:
            return order
        order.append(slot)
    return order
