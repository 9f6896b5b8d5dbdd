"""The cone pre-pass ([quality] cone = K): each ray starts where its block's cone has shown the way free,
so the image is the one without it up to how sphere tracing samples a ray, no start lies beyond a hit,
and a pixel does not depend on the tiling. Tiny renders (64x40) on the shared context."""

import math

import numpy as np
import pytest

from fractalview.rendering import cone
from fractalview.bench.accuracy import REFERENCE, with_quality
from fractalview.rendering.renderer import _read
from fractalview.compose.shader_build import fragment_source
from conftest import scene_of

W, H = 64, 40
K = 4


def starts_per_pixel(renderer, scene, k=K):
    """The pre-pass's start distance of each pixel's block, as an H x W image (row 0 at the top)."""
    blocks = renderer.cone_starts(scene.edited("quality", "cone", k), W, H)[..., 0]
    rows, cols = np.arange(H)[:, None], np.arange(W)[None, :]
    return blocks[(H - 1 - rows) // k, cols // k]


def footprint(scene, depth):
    """The hit epsilon at each ray length: quality.epsilon pixel footprints."""
    return scene.quality["epsilon"] * 2.0 * math.tan(math.radians(scene.camera["fov"]) / 2.0) / H * depth


@pytest.mark.parametrize("name", ["hopf", "csg_on_ground"])
def test_the_image_is_the_one_without_it(renderer, name):
    scene = scene_of(name)
    without = renderer.render(scene, W, H)
    with_cone = renderer.render(scene.edited("quality", "cone", K), W, H)
    # Where a ray lands within its hit epsilon moves with its start, and so do the shadow and the normal
    # there: on hopf's thin tubes at 64x40, 76 of the pixels both hit differ by over 0.1 (mean 0.0093)
    # with shadow rays blocked under eps, 88 (mean 0.0105) blocked under half their first DE as well.
    assert np.abs(with_cone.color - without.color).mean() < 0.012
    assert not (without.hit & ~with_cone.hit).any(), "a pixel went from hit to miss"
    both = without.hit & with_cone.hit
    close = np.abs(with_cone.depth[both] - without.depth[both]) <= 1.5 * footprint(scene, without.depth[both])
    assert close.mean() > 0.99  # the rest: a grazing ray that met another surface (csg_on_ground has 4)
    assert with_cone.steps.mean() < without.steps.mean()  # what it is for


@pytest.mark.parametrize("name", ["mandelbulb", "csg_on_ground", "menger"])
def test_no_start_lies_beyond_a_hit(renderer, name):
    """Nor beyond a jittered ray's hit (the cone holds the jitter), nor a converged march's."""
    scene = scene_of(name)
    start = starts_per_pixel(renderer, scene)
    assert np.isfinite(start).all() and (start >= 0.0).all()
    assert (start <= renderer.render(scene, W, H).depth).all()
    target = renderer.target(W, H)
    for jitter in [(-0.499, -0.499), (0.499, 0.499), (-0.499, 0.499)]:
        renderer.draw(scene, W, H, (0, 0, W, H), target, jitter)
        hit_at = _read(target, 1, W, H)[..., 0]
        assert (start[hit_at >= 0.0] <= hit_at[hit_at >= 0.0]).all(), f"jitter {jitter}"
    if name == "menger":  # thin bars and holes: a converged march finds hits the default one misses
        converged = renderer.render(with_quality(scene, **{**REFERENCE, "aa": 1}), W, H)
        assert (start <= converged.depth).all()


def test_a_thin_scene_differs_only_where_a_ray_grazes(renderer):
    """Where a ray passes a bar within the hit epsilon, whether it hits depends on where its steps land;
    starting later moves them. A handful of pixels may flip, either way (docs/cone.md)."""
    scene = scene_of("menger")
    without = renderer.render(scene, W, H)
    with_cone = renderer.render(scene.edited("quality", "cone", K), W, H)
    assert (without.hit != with_cone.hit).mean() < 0.005
    assert np.abs(with_cone.color - without.color).mean() < 0.01


def test_pixels_do_not_depend_on_the_tiling(renderer):
    scene = scene_of("menger").edited("quality", "cone", K)
    whole = renderer.render(scene, W, H, tile=256)
    tiled = renderer.render(scene, W, H, tile=12)  # tiles that cut blocks in two
    assert np.array_equal(whole.color, tiled.color) and np.array_equal(whole.depth, tiled.depth)
    x, y, w, h = 13, 7, 30, 21
    region = renderer.render(scene, W, H, tile=16, region=(x, y, w, h))
    assert np.array_equal(region.color, whole.color[y:y + h, x:x + w])
    assert np.array_equal(region.depth, whole.depth[y:y + h, x:x + w])


def test_samples_of_one_render_share_it(renderer):
    scene = scene_of("mandelbulb")
    without = renderer.render(scene.edited("quality", "aa", 3), W, H)
    with_cone = renderer.render(scene.edited("quality", "aa", 3).edited("quality", "cone", K), W, H)
    assert np.abs(with_cone.color - without.color).mean() < 0.01


def test_blurred_samples_each_get_their_own(renderer):
    """Motion blur: each sample's camera differs (here it comes a quarter nearer each sample, so that the
    first one's starts would lie past the later ones' surface), so each sample draws its own pre-pass."""
    scene = scene_of("menger").edited("quality", "aa", 3)
    moved = [scene.with_camera(position=tuple(p * (1.0 - 0.25 * k) for p in scene.camera["position"]))
             for k in range(3)]
    without = renderer.render(scene, W, H, sample_scene=lambda k: moved[k])
    on = [s.edited("quality", "cone", K) for s in moved]
    with_cone = renderer.render(on[0], W, H, sample_scene=lambda k: on[k])
    assert np.abs(with_cone.color - without.color).mean() < 0.01


def test_off_the_program_is_the_one_of_before_and_cone_is_no_part_of_the_structure():
    scene = scene_of("mandelbulb")
    before = fragment_source(scene)
    assert fragment_source(scene.edited("quality", "cone", K)).key == before.key  # a pass, asked for apart
    assert "cone" not in before.text and "shaders/core/cone.glsl" not in before.composed.files
    on = fragment_source(scene, passes=(cone.DEFINE,))
    assert "cone_start()" in on.text and on.key != before.key


def test_blocks_are_the_same_whatever_the_tiling():
    assert cone.blocks(0, 0, 64, 40, 4) == (0, 0, 16, 10)
    assert cone.blocks(12, 6, 12, 12, 4) == (3, 1, 3, 4)  # pixels 12..23 and 6..17
    assert cone.blocks(13, 0, 1, 1, 8) == (1, 0, 1, 1)


def test_a_march_step_effect_turns_it_off():
    scene = scene_of("mandelbulb").edited("quality", "cone", K)
    assert cone.block_size(scene) == K
    assert cone.block_size(scene.with_effect("glow", True)) == 0
    assert cone.block_size(scene.edited("quality", "cone", 0)) == 0
