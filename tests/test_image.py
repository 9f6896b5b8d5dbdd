"""[image]: exposure in stops, tone mapping (none or filmic: ACES fitted) and gamma, applied last
(core/image.glsl). At the defaults the picture is bit for bit the one without it; its values are uniforms,
so that dragging exposure or switching the curve never recompiles."""

from __future__ import annotations

import re
import shutil

import numpy as np
import pytest

from fractalview.library.paths import shaders_dir
from fractalview.rendering.renderer import Renderer
from fractalview.model.scene import SceneError, scene_from_dict
from conftest import assert_finite_frame, scene_of

SIZE = (32, 18)


def imaged(scene, **image):
    return scene_from_dict({**scene.to_dict(), "image": image}, "<test>")


def linear(srgb: np.ndarray) -> np.ndarray:
    c = srgb.astype(np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


@pytest.fixture(scope="module")
def without_image(tmp_path_factory):
    """A copy of shaders/ whose image transform is the identity, written out."""
    folder = tmp_path_factory.mktemp("identity") / "shaders"
    shutil.copytree(shaders_dir(), folder)
    path = folder / "core/image.glsl"
    text = path.read_text()
    body = re.search(r"vec3 image_transform\(vec3 colour\) \{\n(.*?)\n\}", text, re.S)
    path.write_text(text.replace(body.group(1), "    return colour;"))
    return str(folder)


@pytest.mark.parametrize("name", ["mandelbulb", "csg_on_ground", "kifs"])
def test_the_defaults_leave_the_picture_bit_for_bit_as_it_is(renderer, without_image, name):
    scene = scene_of(name)
    assert dict(scene.image) == {"exposure": 0.0, "tone_map": "none", "gamma": 1.0}
    plain = Renderer(renderer.ctx, library=without_image).render(scene, *SIZE).color
    assert np.array_equal(renderer.render(scene, *SIZE).color, plain)
    assert not np.array_equal(renderer.render(imaged(scene, exposure=0.01), *SIZE).color, plain)


def test_exposure_multiplies_the_light_by_two_to_the_stops(renderer):
    scene = scene_of("mandelbulb")
    base = linear(renderer.render(scene, *SIZE).color)
    for stops in (1.0, -1.5):
        exposed = linear(renderer.render(imaged(scene, exposure=stops), *SIZE).color)
        unclipped = (np.maximum(base, base * 2 ** stops) < 0.95) & (base > 0.01)  # neither one clipped
        assert unclipped.sum() > 300
        assert np.allclose(exposed[unclipped], base[unclipped] * 2 ** stops, rtol=2e-3)


def test_filmic_rolls_highlights_off_below_one_and_keeps_their_order(renderer):
    """A sun four times too strong clips half the picture to white without a curve; filmic keeps every
    value under 1 and brighter stays brighter."""
    hot = scene_from_dict({**scene_of("mandelbulb").to_dict(), "lighting": {"sun_colour": [4.0, 4.0, 4.0]}}, "<test>")
    clipped = renderer.render(hot, *SIZE).color
    filmic = renderer.render(imaged(hot, tone_map="filmic"), *SIZE).color
    assert (clipped >= 0.999).mean() > 0.05
    assert filmic.max() < 1.0 and filmic.min() >= 0.0
    grey = filmic.mean(axis=-1).ravel()
    order = np.argsort(linear(renderer.render(imaged(hot, exposure=-4.0), *SIZE).color).mean(axis=-1).ravel())
    assert (np.diff(grey[order]) > -0.02).mean() > 0.95  # monotone, up to the hue shifts of the curve
    assert_finite_frame(renderer.render(imaged(hot, tone_map="filmic", exposure=10.0, gamma=0.2), *SIZE))


def test_gamma_raises_the_mid_tones(renderer):
    scene = scene_of("menger")
    base = renderer.render(scene, *SIZE).color
    brighter = renderer.render(imaged(scene, gamma=2.0), *SIZE).color
    mid = (base > 0.1) & (base < 0.9)
    assert mid.mean() > 0.3 and (brighter[mid] > base[mid]).all()


def test_changing_the_image_never_recompiles(renderer):
    scene = scene_of("menger")
    renderer.render(scene, *SIZE)
    before = renderer.compilations
    for image in ({"exposure": 2.0}, {"tone_map": "filmic"}, {"gamma": 1.8, "tone_map": "filmic", "exposure": -1.0}):
        renderer.render(imaged(scene, **image), *SIZE)
    assert renderer.compilations == before


@pytest.mark.parametrize("image, message", [
    ({"exposure": 11.0}, "<test>: [image] exposure: 11.0 is above the maximum 10"),
    ({"tone_map": "aces"}, "<test>: [image] tone_map: expected one of none, filmic, got 'aces'"),
    ({"gamma": 0.0}, "<test>: [image] gamma: 0.0 is below the minimum 0.2"),
    ({"contrast": 1.0}, "<test>: [image] 'contrast': unknown key"),
])
def test_bad_image_values_are_one_line(image, message):
    with pytest.raises(SceneError) as caught:
        scene_from_dict({"fractal": "menger", "image": image}, "<test>")
    assert str(caught.value).startswith(message)
