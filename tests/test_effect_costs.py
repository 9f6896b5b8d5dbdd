"""What the panel says an effect costs (explorer/effect_costs.py), from fabricated timings: only costs
measured on the scene and the view shown, in ms per frame at the area's size, and nothing rather than
nonsense ("ao < 7209.8 ms", "timed on 0% of it", a cost of the scene before a switch)."""

from __future__ import annotations

import itertools

import pytest

from fractalview.explorer.effect_costs import MIN_SHARE, NOISY, EffectCosts
from conftest import scene_of

SIZE = (1280, 720)
PER_PIXEL = {"ao": 2e-8, "soft_shadows": 5e-8}  # what each effect costs a pixel, in seconds
BASE = 1e-7  # the rest of the picture, a pixel


def measure(costs: EffectCosts, scene, size=SIZE, pixels=SIZE[0] * SIZE[1] // 4, jitter=lambda m: 0.0):
    """Run a whole measurement with draws that take what PER_PIXEL says (plus jitter(measurement))."""
    while (m := costs.next(scene, size, pixels, 128)) is not None:
        effects = sum(c for name, c in PER_PIXEL.items() if name in m.scene.effects)
        costs.record(m, m.pixels * (BASE + effects) + jitter(m))
    return costs


def expected_ms(name: str, size=SIZE) -> float:
    return size[0] * size[1] * PER_PIXEL[name] * 1000.0


@pytest.fixture
def scene():
    scene = scene_of("mandelbulb")
    assert set(scene.effects) == set(PER_PIXEL)
    return scene


def test_a_clean_measurement_says_each_cost_in_ms_per_frame_at_the_size(scene):
    costs = measure(EffectCosts(repeats=3, warmups=1), scene)
    assert costs.known(scene, SIZE)
    assert costs.shown("ao", scene, SIZE) == f"{expected_ms('ao'):.1f} ms"
    assert costs.shown("soft_shadows", scene, SIZE) == f"{expected_ms('soft_shadows'):.1f} ms"
    assert costs.frame_ms == pytest.approx(SIZE[0] * SIZE[1] * (BASE + sum(PER_PIXEL.values())) * 1000.0)


def test_the_costs_of_another_scene_or_view_are_never_said(scene):
    costs = measure(EffectCosts(repeats=3, warmups=1), scene)
    moved = scene.with_camera(position=[4.0, 0.5, 2.0])  # a view change: another picture
    other = scene_of("menger").with_effect("ao", True)  # a scene switch that keeps an effect on
    for shown, size in ((moved, SIZE), (other, SIZE), (scene, (800, 450))):
        assert not costs.known(shown, size)
        assert costs.shown("ao", shown, size) == ""
    # the new view's measurement starts: the old costs go, and nothing is said until it ends
    assert costs.next(moved, SIZE, SIZE[0] * SIZE[1] // 4, 128) is not None
    assert costs.measuring and costs.costs_ms == {} and costs.noise_ms == {}
    assert costs.shown("ao", scene, SIZE) == "" and costs.shown("ao", moved, SIZE) == ""
    measure(costs, moved)
    assert costs.shown("ao", moved, SIZE) == f"{expected_ms('ao'):.1f} ms"
    assert costs.shown("ao", scene, SIZE) == ""


def test_a_noise_larger_than_the_frame_says_nothing_of_the_effect(scene):
    """Two tiles timed, scaled to the frame, and one round disturbed by the machine: the old text was a
    bound many times the frame's own time ("< 7209.8 ms")."""
    disturbed = lambda m: 0.05 if m.variant == "" and m.round == 3 else 0.0  # noqa: E731 (50 ms, once)
    costs = measure(EffectCosts(repeats=5, warmups=1), scene, pixels=1, jitter=disturbed)
    assert costs.noise_ms["ao"] > costs.costs_ms["ao"] and costs.noise_ms["ao"] > costs.frame_ms
    said = costs.shown("ao", scene, SIZE)
    assert said == NOISY and "<" not in said
    assert f"give or take {costs.noise_ms['ao']:.1f} ms" in costs.detail("ao")  # the figures, on hover


def test_a_cost_within_a_small_noise_is_a_bound_and_never_negative(scene):
    free = dict(PER_PIXEL, ao=0.0)  # ao costs nothing; the machine's jitter, a little, per draw
    jitter = itertools.cycle([0.0, 3e-5, -3e-5, 1e-5, -1e-5, 2e-5])
    costs = EffectCosts(repeats=5, warmups=1)
    while (m := costs.next(scene, SIZE, SIZE[0] * SIZE[1] // 4, 128)) is not None:
        effects = sum(c for name, c in free.items() if name in m.scene.effects)
        costs.record(m, m.pixels * (BASE + effects) + next(jitter))
    said = costs.shown("ao", scene, SIZE)
    assert costs.costs_ms["ao"] <= costs.noise_ms["ao"] <= costs.sane_noise_ms
    assert said.startswith("< ") and said.endswith(" ms") and "-" not in said


def test_a_cost_with_a_large_share_of_noise_is_said_as_about(scene):
    """The noise a third of the cost: said to the ms with ~, not to a tenth of one."""
    wobble = lambda m: (2e-3 if m.round % 2 else 0.0) if m.variant == "" else 0.0  # noqa: E731
    costs = measure(EffectCosts(repeats=5, warmups=1), scene, jitter=wobble)
    cost, noise = costs.costs_ms["soft_shadows"], costs.noise_ms["soft_shadows"]
    assert cost / 4 < noise < cost
    assert costs.shown("soft_shadows", scene, SIZE) == f"~{cost:.0f} ms"


def test_at_least_a_share_of_the_frame_is_timed(scene):
    """Asked for one pixel (a frame budget a slow machine spends on a few), a few percent is timed: a
    tile or two scaled up hundreds of times was the machine's jitter, not the effect's cost."""
    costs = measure(EffectCosts(repeats=3, warmups=1), scene, pixels=1)
    assert costs.measured_pixels >= 0.5 * MIN_SHARE * SIZE[0] * SIZE[1]


def test_the_legend_says_the_share_timed_with_the_digits_it_needs(scene):
    costs = measure(EffectCosts(repeats=3, warmups=1), scene)
    share = 100.0 * costs.measured_pixels / (SIZE[0] * SIZE[1])
    assert costs.legend() == (f"costs: ms per 1280x720 frame, timed on {share:.0f}% of it "
                              f"({costs.measured_pixels:,} pixels)")
    costs.measured_pixels = 64 * 64  # a share under one percent: never "0%"
    assert "timed on 0.44% of it (4,096 pixels)" in costs.legend()


def test_before_a_measurement_nothing_is_said(scene):
    costs = EffectCosts()
    assert not costs.known(scene, SIZE) and costs.shown("ao", scene, SIZE) == "" and costs.shown("ao") == ""
