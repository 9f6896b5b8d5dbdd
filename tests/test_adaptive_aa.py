"""Adaptive anti-aliasing: the pixel statistics and masks (no GL), and renders that refine where it matters."""

import numpy as np
import pytest

from fractalview.rendering import adaptive_aa
from fractalview import load_scene
from fractalview.library.paths import scenes_dir


def test_standard_error_is_that_of_the_mean_per_pixel():
    rng = np.random.default_rng(1)
    samples = rng.random((6, 5, 4, 3))
    stats = adaptive_aa.PixelStats(5, 4)
    for sample in samples:
        stats.add(sample)
    expected = (samples.std(axis=0, ddof=1) / np.sqrt(6)).max(axis=2)
    np.testing.assert_allclose(stats.standard_error(), expected, rtol=1e-9)
    np.testing.assert_allclose(stats.mean(), samples.mean(axis=0), rtol=1e-6)


def test_masked_samples_count_only_where_masked():
    stats = adaptive_aa.PixelStats(2, 2)
    stats.add(np.zeros((2, 2, 3)))
    mask = np.array([[True, False], [False, False]])
    stats.add(np.ones((2, 2, 3)), mask)
    assert stats.count.tolist() == [[2, 1], [1, 1]]
    assert stats.mean()[0, 0, 0] == pytest.approx(0.5) and stats.mean()[0, 1, 0] == 0.0


def test_a_single_sample_has_no_error_and_nan_does_not_poison():
    stats = adaptive_aa.PixelStats(1, 1)
    stats.add(np.full((1, 1, 3), np.nan))
    assert stats.standard_error()[0, 0] == 0.0 and np.isfinite(stats.mean()).all()


def _noisy_pixel_stats(h, w, y, x, count=4):
    stats = adaptive_aa.PixelStats(h, w)
    for k in range(count):
        colour = np.zeros((h, w, 3))
        colour[y, x] = k % 2  # one pixel half sky, half surface
        stats.add(colour)
    return stats


def test_the_mask_takes_the_whole_blocks_of_the_image_that_hold_a_noisy_pixel():
    stats = _noisy_pixel_stats(12, 12, 3, 4)
    b = adaptive_aa.BLOCK
    expected = np.zeros((12, 12), bool)
    expected[0:b, b:2 * b] = True
    assert (adaptive_aa.needs_more(stats, 0.01, 16, None) == expected).all()
    # a tile whose first pixel is the image's (2, 1): its pixel (x 2, y 1) is the image's (4, 2), in the
    # image's block x 4..7, y 0..3, which is the tile's x 2..5, y 0..2
    shifted = np.zeros((12, 12), bool)
    shifted[0:3, 2:6] = True
    stats = _noisy_pixel_stats(12, 12, 1, 2)
    assert (adaptive_aa.needs_more(stats, 0.01, 16, None, origin=(2, 1)) == shifted).all()


def test_the_mask_shrinks_only_and_stops_at_most():
    stats = _noisy_pixel_stats(8, 8, 6, 6)
    previous = np.zeros((8, 8), bool)
    assert not adaptive_aa.needs_more(stats, 0.01, 16, previous).any()  # a settled pixel never comes back
    assert not adaptive_aa.needs_more(stats, 0.01, 4, None).any()  # already at most
    assert not adaptive_aa.needs_more(stats, 0.9, 16, None).any()  # under the threshold


def test_rounds_double_the_count_up_to_most():
    counts = [4]
    while n := adaptive_aa.round_size(counts[-1], 24):
        counts.append(counts[-1] + n)
    assert counts == [4, 8, 16, 24]


@pytest.fixture(scope="module")
def tree():
    return load_scene(scenes_dir() / "tree.toml")


def _with(scene, **quality):
    for key, value in quality.items():
        scene = scene.edited("quality", key, value)
    return scene


def test_a_render_refines_edges_and_leaves_flat_pixels_as_a_plain_render(renderer, tree):
    size = (64, 36)
    plain = renderer.render(_with(tree, aa=2), *size)
    adaptive = renderer.render(_with(tree, aa=2, aa_max=16, aa_threshold=0.01), *size)
    reference = renderer.render(_with(tree, aa=32), *size)
    counts = adaptive.samples
    assert counts.min() == 2 and counts.max() == 16 and set(np.unique(counts)) <= {2, 4, 8, 16}
    assert 0.0 < (counts > 2).mean() < 0.7  # the branches' edges, not the sky
    settled = counts == 2
    assert np.array_equal(adaptive.color[settled], plain.color[settled])  # the same two samples
    error = lambda frame: np.abs(frame.color - reference.color).mean()
    assert error(adaptive) < 0.75 * error(plain)
    assert np.isfinite(adaptive.color).all()


def test_aa_max_at_most_aa_is_the_plain_render(renderer, tree):
    plain = renderer.render(_with(tree, aa=3), 32, 18)
    same = renderer.render(_with(tree, aa=3, aa_max=3), 32, 18)
    assert np.array_equal(plain.color, same.color) and (same.samples == 3).all()


def test_a_region_refines_as_the_whole_image_does_where_its_edges_fall_on_blocks(renderer, tree):
    scene = _with(tree, aa=2, aa_max=8)
    whole = renderer.render(scene, 48, 28, tile=16)
    part = renderer.render(scene, 48, 28, region=(16, 8, 24, 12))
    assert np.array_equal(part.samples, whole.samples[8:20, 16:40])
    assert np.allclose(part.color, whole.color[8:20, 16:40], atol=1e-6)
