"""Hybrid scenes: chains of formulas in one orbit, each slot with its own parameters and iterations,
checked like a fractal of their own (the shader's DE against the float64 reference, the step factor,
the bound), and the [hybrid] table's validation."""

import re

import numpy as np
import pytest

import fractalview
from fractalview.compose import hybrid_build
from fractalview.compose.hybrid_build import schedule
from fractalview.library.paths import scenes_dir
from fractalview.reference import scene_reference
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_io import scene_from_toml, scene_to_toml
from fractalview.compose.shader_build import fragment_source
from conftest import assert_finite_frame, imgui_frames

LEGACY = scenes_dir() / "hybrid_mandelbox_mandelbulb.toml"  # the older [hybrid] form: formula = NAME
SHIPPED = sorted(scenes_dir().glob("hybrid_*.toml"))

# Four slots, both formulas twice, and every way of taking turns: slot 0 only before iteration 7,
# slots 2 and 3 only from iteration 3, slot 2 two iterations a turn. The order is in test_schedule_*.
CHAIN = """\
fractal = "mandelbulb"
[params]
power = 8.0
[hybrid]
iterations = 12
bailout = 8.0
bound = 3.6
[[hybrid.slots]]
to = 7
[[hybrid.slots]]
formula = "mandelbox"
params = { scale = -1.5 }
[[hybrid.slots]]
formula = "mandelbulb"
from = 3
repeat = 2
params = { power = 4.0 }
[[hybrid.slots]]
formula = "mandelbox"
from = 3
params = { scale = -2.0, fold_limit = 0.9 }
"""
CHAIN_ORDER = [0, 1, 0, 1, 2, 2, 3, 1, 2, 2, 3, 1]

BASE = 'fractal = "mandelbox"\n[hybrid]\n'


@pytest.fixture(scope="module")
def hybrid():
    return fractalview.load_scene(LEGACY)


@pytest.fixture(scope="module", params=[p.stem for p in SHIPPED] + ["chain"])
def any_hybrid(request):
    """Each shipped hybrid scene, and the four-slot CHAIN."""
    if request.param == "chain":
        return scene_from_toml(CHAIN, "chain.toml")
    return fractalview.load_scene(scenes_dir() / f"{request.param}.toml")


@pytest.fixture(scope="module", params=[p.stem for p in SHIPPED])
def shipped(request):
    return fractalview.load_scene(scenes_dir() / f"{request.param}.toml")


def outside(scene, count, seed):
    ref = scene_reference(scene)
    rng = np.random.default_rng(seed)
    radius = ref.bound()
    points = rng.uniform(-radius, radius, (count * 6, 3)).astype(np.float32).astype(np.float64)
    return points[~ref.inside(points)][:count], rng


def near_surface(scene, count, seed, within=0.05):
    """Outside points with a reference DE below `within`: their orbits run long, so they see the
    slots' later turns (most points of the bounding cube escape in a few iterations)."""
    ref = scene_reference(scene)
    points, _ = outside(scene, 60000, seed)
    return points[ref.de(points) < within][:count]


# --- the format ---------------------------------------------------------------------------------------------

def test_the_older_form_is_read_as_its_two_slots(hybrid):
    slots = hybrid.hybrid["slots"]
    assert hybrid.fractal == "mandelbox" and hybrid.params["scale"] == -1.5
    assert dict(slots[0]) == {"from": 0, "to": 64, "repeat": 1}
    assert slots[1]["formula"] == "mandelbulb" and slots[1]["params"]["power"] == 8.0
    assert (slots[1]["from"], slots[1]["to"], slots[1]["repeat"]) == (0, 64, 1)
    assert schedule(slots, 10) == [0, 1] * 5  # mode = "alternate"
    ranges = scene_from_toml(BASE + 'formula = "mandelbulb"\nmode = "ranges"\nfirst_iterations = 3\n', "r.toml")
    assert schedule(ranges.hybrid["slots"], 6) == [0, 0, 0, 1, 1, 1]
    written = scene_to_toml(hybrid)
    assert "[[hybrid.slots]]" in written and "mode" not in written  # written in the slots form
    assert scene_from_toml(written, "x") == hybrid


def test_the_older_form_draws_as_it_did(renderer, hybrid):
    """The older alternate and ranges forms give the same DE as the shader glue they replace did:
    iteration i took the second formula when i % 2 == 1 (alternate) or i >= first_iterations (ranges)."""
    ranges = hybrid.edited("hybrid.slots[0]", "to", 3).edited("hybrid.slots[1]", "from", 3)
    for scene, second in ((hybrid, lambda i: i % 2 == 1), (ranges, lambda i: i >= 3)):
        points, _ = outside(scene, 300, seed=5)
        ref = scene_reference(scene)
        old = [1 if second(i) else 0 for i in range(scene.hybrid["iterations"])]
        assert schedule(scene.hybrid["slots"], scene.hybrid["iterations"]) == old
        shader, _ = renderer.probe(scene, points)
        error = np.abs(shader - ref.de(points))
        assert error.max() < 5e-4


def test_every_hybrid_round_trips(any_hybrid):
    assert scene_from_toml(scene_to_toml(any_hybrid), "x") == any_hybrid


def test_a_formula_may_take_several_slots_each_with_its_own_parameters():
    scene = scene_from_toml(CHAIN, "chain.toml")
    assert [formula for formula, _, _ in hybrid_build.chain(scene)] == ["mandelbulb", "mandelbox", "mandelbulb", "mandelbox"]
    values = hybrid_build.uniforms(scene)
    assert (values["h0_power"], values["h2_power"]) == (8.0, 4.0)
    assert (values["h1_scale"], values["h3_scale"]) == (-1.5, -2.0)
    assert values["u_hybrid_schedule"][:12] == tuple(CHAIN_ORDER)  # the slots' ranges, worked out once
    same = scene_from_toml('fractal = "mandelbulb"\n[hybrid]\nformula = "mandelbulb"\n[hybrid.params]\npower = 3.0\n', "s")
    assert (same.params["power"], same.hybrid["slots"][1]["params"]["power"]) == (8.0, 3.0)


def test_schedule_takes_turns_within_each_slots_range():
    def slot(start=0, end=64, repeat=1):
        return {"from": start, "to": end, "repeat": repeat}
    assert schedule([slot(), slot(), slot()], 7) == [0, 1, 2, 0, 1, 2, 0]
    assert schedule([slot(repeat=2), slot()], 7) == [0, 0, 1, 0, 0, 1, 0]
    assert schedule([slot(end=2), slot(start=2)], 5) == [0, 0, 1, 1, 1]
    assert schedule([slot(end=1), slot(start=3)], 5) == [0]  # no slot takes iteration 1: the orbit ends
    assert schedule(scene_from_toml(CHAIN, "c").hybrid["slots"], 12) == CHAIN_ORDER


# --- the GLSL -----------------------------------------------------------------------------------------------

def test_each_slot_is_its_formula_file_under_its_own_prefix():
    scene = scene_from_toml(CHAIN, "chain.toml")
    lines = hybrid_build.source_lines(hybrid_build.structure(scene))
    assert all(line.startswith(("#include ", "#define ")) for line in lines)  # no GLSL written in Python
    assert '#include "fractals/mandelbox.glsl" as h3' in lines and "#define HYBRID_SLOTS 4" in lines
    assert '#include "core/hybrid_link.glsl" as h2' in lines and "#define h2_AFTER_MAP h1_chain_map" in lines
    text = fragment_source(scene).text
    assert "if (slot == h2_SLOT) h2_map(z, dr);" in text  # slot 2's map is called, from its link of the chain
    for power_or_scale in ("h0_power", "h1_scale", "h2_power", "h3_scale"):
        assert re.search(rf"uniform float {power_or_scale};", text)
    assert "hybrid_map(u_hybrid_schedule[m], z, dr)" in text  # the chain loop, from core/hybrid.glsl


def test_the_longest_chain_compiles_and_agrees(renderer):
    """A chain of MAX_SLOTS slots, each its link of core/hybrid_link.glsl, compiles and agrees with the
    reference."""
    more = '[[hybrid.slots]]\nformula = "mandelbox"\n[[hybrid.slots]]\nformula = "mandelbulb"\n'
    text = CHAIN + more * ((hybrid_build.MAX_SLOTS - 4) // 2)
    scene = scene_from_toml(text, "long.toml")
    assert len(scene.hybrid["slots"]) == hybrid_build.MAX_SLOTS
    assert {4, 5} <= set(schedule(scene.hybrid["slots"], 12))
    points = near_surface(scene, 200, seed=6)
    shader, _ = renderer.probe(scene, points)
    assert np.abs(shader - scene_reference(scene).de(points)).max() < 5e-3


def test_the_slot_parameters_are_uniforms(renderer):
    """Two slots of one formula are set apart, and a slot's value is a uniform: no recompile."""
    scene = scene_from_toml(CHAIN, "chain.toml")
    program, _ = renderer.program(scene)
    for name in ("h1_scale", "h3_scale", "u_hybrid_schedule"):
        assert name in program, name
    points = near_surface(scene, 100, seed=2)
    before, _ = renderer.probe(scene, points)
    compiled = renderer.compilations
    edited = scene.edited("hybrid.slots[1].params", "scale", -1.8)  # slot 3, the other Mandelbox, keeps -2
    after, _ = renderer.probe(edited, points)
    assert renderer.compilations == compiled
    assert np.abs(after - scene_reference(edited).de(points)).max() < 5e-3 < np.abs(after - before).max()
    reordered = scene.edited("hybrid.slots[0]", "to", 3)  # a range is a uniform too: the schedule
    again, _ = renderer.probe(reordered, points)
    assert renderer.compilations == compiled
    assert np.abs(again - scene_reference(reordered).de(points)).max() < 5e-3


def test_a_hybrid_composes_each_formula_and_a_plain_scene_none(hybrid):
    files = fragment_source(hybrid).composed.files
    assert "shaders/fractals/mandelbox.glsl" in files and "shaders/fractals/mandelbulb.glsl" in files
    plain = hybrid.to_dict()
    del plain["hybrid"]
    files = fragment_source(scene_from_dict(plain, "x")).composed.files
    assert "shaders/fractals/mandelbulb.glsl" not in files and "shaders/core/hybrid.glsl" not in files


# --- the pictures and the DE --------------------------------------------------------------------------------

def test_hybrids_render_lit_and_finite(renderer, any_hybrid):
    frame = renderer.render(any_hybrid, 48, 27)
    assert_finite_frame(frame)
    assert 0.05 < frame.hit.mean() < 0.9
    assert frame.color[frame.hit].mean() > 0.1  # lit: the scenes' earth palette measured 0.138, a black surface 0


def test_hybrid_de_agrees_with_the_chained_reference(renderer, any_hybrid):
    points, _ = outside(any_hybrid, 800, seed=3)
    shader, _ = renderer.probe(any_hybrid, points)
    expected = scene_reference(any_hybrid).de(points)
    error = np.abs(shader - expected)
    # float32 through a chaotic orbit, as for the Mandelbulb (measured: 95th percentile 2e-5 relative;
    # 99.5% to 99.9% of points within these tolerances, the worst error 3e-5 to 1.2e-4)
    assert (error <= 1e-5 + 1e-3 * np.abs(expected)).mean() > 0.99
    assert error.max() < 5e-4


def test_hybrid_de_agrees_near_the_surface_where_every_slot_has_its_turns(renderer, any_hybrid):
    """Near the surface orbits run long, and float32 drifts further from float64 (measured: 95% to 100%
    within 2% and the worst error 3e-5 to 2e-3); a slot taking the wrong turns shows there (measured:
    another repeat or range gave 10% to 88% within 2% and the worst error 4e-2 to 1.4)."""
    points = near_surface(any_hybrid, 400, seed=1)
    assert len(points) >= 200
    shader, _ = renderer.probe(any_hybrid, points)
    expected = scene_reference(any_hybrid).de(points)
    error = np.abs(shader - expected)
    assert (error <= 1e-5 + 2e-2 * np.abs(expected)).mean() > 0.9
    assert error.max() < 5e-3


def test_hybrid_de_times_its_step_factor_is_a_lower_bound(renderer, shipped):
    points, rng = outside(shipped, 800, seed=4)
    shader, _ = renderer.probe(shipped, points)
    radius = shipped.hybrid["step_factor"] * shader.astype(np.float64)
    taps = 96
    directions = rng.normal(size=(len(points), taps, 3))
    directions /= np.linalg.norm(directions, axis=2, keepdims=True)
    distances = radius[:, None] * rng.uniform(0, 1, (len(points), taps)) ** (1 / 3)
    distances[:, 0] = 0.999 * radius
    inside = scene_reference(shipped).inside((points[:, None] + directions * distances[..., None]).reshape(-1, 3))
    # The scenes measured 1 to 2 balls in 18000 holding set points at their step factors (the nearest at
    # 0.96 DE, persisting down to 0.5): one of these 800 may.
    assert inside.reshape(len(points), taps).any(axis=1).sum() <= 1


def test_nothing_of_the_hybrid_lies_outside_its_bound(shipped):
    rng = np.random.default_rng(9)
    directions = rng.normal(size=(50000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    points = directions * shipped.hybrid["bound"] * rng.uniform(1.0, 1.3, (50000, 1))
    assert not scene_reference(shipped).inside(points).any()


# --- validation -------------------------------------------------------------------------------------------

SLOTS = '[[hybrid.slots]]\n[[hybrid.slots]]\nformula = "mandelbulb"\n'


@pytest.mark.parametrize("text, message", [
    ('formula = "menger"\n',
     r"^h\.toml: \[hybrid\] formula: expected one of mandelbox, mandelbulb, got 'menger' \(menger declares no hybrid"),
    ('formula = "mandelbulb"\nmode = "zigzag"\n', r"\[hybrid\] mode: expected one of alternate, ranges"),
    ('formula = "mandelbulb"\n[hybrid.params]\npowr = 3\n', r"\[hybrid.params\] 'powr': unknown key"),
    ('iterations = 4\n', r"\[hybrid\] slots: expected \[\[hybrid.slots\]\] tables"),
    ('formula = "mandelbulb"\n' + SLOTS, r"\[hybrid\] formula: give either \[\[hybrid.slots\]\] or the older"),
    ('slots = 3\n', r"\[hybrid\] slots: expected an array of tables"),
    ('[[hybrid.slots]]\n', r"\[hybrid\] slots: 1 given; a hybrid chains 2 to 6 slots"),
    (SLOTS * 3 + '[[hybrid.slots]]\nformula = "mandelbox"\n', r"\[hybrid\] slots: 7 given; a hybrid chains 2 to 6"),
    (SLOTS + '[[hybrid.slots]]\nformula = "nope"\n', r"\[hybrid.slots\[2\]\] formula: expected one of mandelbox, mandelbulb, got 'nope'$"),
    (SLOTS + '[[hybrid.slots]]\nformula = "kifs"\n', r"\[hybrid.slots\[2\]\] formula: .* \(kifs declares no hybrid=true"),
    (SLOTS + '[[hybrid.slots]]\nformula = "sphere"\n', r"\[hybrid.slots\[2\]\] formula: .* \(sphere is a shape; a slot takes a fractal\)"),
    (SLOTS + '[[hybrid.slots]]\nparams = { power = 3.0 }\n', r"\[hybrid.slots\[2\]\] formula: expected one of .*, got None"),
    ('[[hybrid.slots]]\nformula = "mandelbox"\n[[hybrid.slots]]\nformula = "mandelbulb"\n',
     r"\[hybrid.slots\[0\]\] formula: slot 0 is the scene's fractal with \[params\]; its table takes only from, to, repeat"),
    (SLOTS + 'form = 3\n', r"\[hybrid.slots\[1\]\] 'form': unknown key \(known: formula, params, from, to, repeat\)"),
    (SLOTS + 'params = { powr = 3 }\n', r"\[hybrid.slots\[1\].params\] 'powr': unknown key"),
    (SLOTS + 'from = 5\nto = 2\n', r"\[hybrid.slots\[1\]\] to: 2 is before from = 5 \(a slot takes the iterations from <= i < to\)"),
    (SLOTS + 'to = 65\n', r"\[hybrid.slots\[1\]\] to: 65 is above the maximum 64"),
    (SLOTS + 'repeat = 0\n', r"\[hybrid.slots\[1\]\] repeat: 0 is below the minimum 1"),
    ('iterations = 8\n[[hybrid.slots]]\nto = 2\n[[hybrid.slots]]\nformula = "mandelbulb"\nfrom = 4\n',
     r"\[hybrid\] slots: no slot takes iteration 2 of the 8"),
])
def test_bad_hybrid_tables(text, message):
    with pytest.raises(SceneError, match=message) as info:
        scene_from_toml(BASE + text, "h.toml")
    assert str(info.value).isprintable()


def test_a_fractal_that_cannot_chain_cannot_have_a_hybrid():
    with pytest.raises(SceneError, match=r"\[hybrid\]: kifs cannot take part in a hybrid"):
        scene_from_toml('fractal = "kifs"\n[hybrid]\n' + SLOTS, "h.toml")


def test_hybrids_refuse_double_precision():
    text = 'fractal = "mandelbulb"\n[hybrid]\nformula = "mandelbox"\n[quality]\nprecision = "double"\n'
    with pytest.raises(SceneError, match=r"\[quality\] precision: hybrids run in float only"):
        scene_from_toml(text, "h.toml")


def test_slot_edits_are_validated_like_a_file():
    scene = scene_from_toml(CHAIN, "chain.toml")
    assert scene.edited("hybrid.slots[1].params", "scale", 2.0).hybrid["slots"][1]["params"]["scale"] == 2.0
    assert scene.edited("hybrid.slots[2]", "repeat", 1).hybrid["slots"][2]["repeat"] == 1
    assert scene.edited("hybrid.slots[3]", "formula", "mandelbulb").hybrid["slots"][3]["formula"] == "mandelbulb"
    for section, key, value, message in [
        ("hybrid.slots[2]", "to", 1, r"<edit>: \[hybrid.slots\[2\]\] to: 1 is before from = 3"),
        ("hybrid.slots[4]", "to", 1, r"<edit>: \[hybrid.slots\[4\]\]: the hybrid has 4 slots \(0 to 3\)"),
        ("hybrid.slots[0].params", "power", 3.0, r"slot 0's parameters are the fractal's: section params"),
        ("hybrid.slots[k]", "to", 3, r"unknown section"),
        ("hybrid.slots[1].params", "powr", 3.0, r"\[hybrid.slots\[1\].params\] 'powr': unknown key"),
    ]:
        with pytest.raises(SceneError, match=message):
            scene.edited(section, key, value)


def test_the_panel_shows_each_slots_range_and_parameters():
    from types import SimpleNamespace

    from fractalview.explorer.panel import Panel

    with imgui_frames() as frame:
        panel = Panel()
        frame(lambda: panel._hybrid(SimpleNamespace(shown=scene_from_toml(CHAIN, "chain.toml")), []))
    shown = set(panel.widgets.rects)
    assert {"hybrid.iterations", "hybrid.slots[0].to", "hybrid.slots[2].repeat"} <= shown
    assert {"hybrid.slots[1].params.scale", "hybrid.slots[2].params.power", "hybrid.slots[3].params.scale"} <= shown
    assert not any(name.startswith("hybrid.slots[0].params") for name in shown)  # slot 0's are [params]
