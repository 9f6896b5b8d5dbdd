"""A few renders compared with committed reference PNGs, with a tolerance (never bit-exact)."""

import numpy as np
import pytest
from PIL import Image

import reference_images as refs
from conftest import scene_of


@pytest.mark.parametrize("name", refs.SCENES)
def test_render_matches_reference_image(renderer, name, tmp_path):
    expected = np.asarray(Image.open(refs.FOLDER / f"{name}.png").convert("RGB"), np.float32) / 255.0
    frame = renderer.render(scene_of(name), *refs.SIZE)
    mean, share = refs.compare(frame.color, expected)
    assert mean < refs.MEAN_TOLERANCE and share < 0.01, f"{name}: mean difference {mean:.4f}, {share:.1%} of pixels off"


def test_the_comparison_notices_a_changed_picture(renderer):
    expected = np.asarray(Image.open(refs.FOLDER / "menger.png").convert("RGB"), np.float32) / 255.0
    changed = renderer.render(scene_of("menger").edited("params", "iterations", 1), *refs.SIZE)
    mean, share = refs.compare(changed.color, expected)
    assert mean >= refs.MEAN_TOLERANCE or share >= 0.01
