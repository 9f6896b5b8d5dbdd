"""A coarse preview marches at the pixel footprint of the picture it previews (Renderer.render's
footprint_height, the explorer's preview jobs): its rays hit where that picture's do, so that it is a
sparse sampling of the true picture rather than a swollen one. Measured at 320x180 with previews of a
quarter of the side (docs/explorer.md, "Staying responsive", has the figures); here at 192x108 and 48x27."""

from __future__ import annotations

import numpy as np
import pytest

import fractalview
from fractalview.library.paths import scenes_dir
from fractalview.playback import scene_at

W, H, SCALE = 192, 108, 4


def one_sample(path):
    scene = scene_at(fractalview.load_scene(path), 0.0).edited("quality", "aa", 1)
    return scene.edited("quality", "aa_max", 0) if scene.quality["aa_max"] else scene


def upscaled(hit: np.ndarray) -> np.ndarray:
    return np.repeat(np.repeat(hit, SCALE, 0), SCALE, 1)[:H, :W]


@pytest.mark.parametrize("path", sorted(scenes_dir().glob("*.toml")), ids=lambda p: p.stem)
def test_a_preview_covers_what_the_picture_covers(renderer, path):
    scene = one_sample(path)
    true = renderer.render(scene, W, H, aovs=True).hit
    preview = upscaled(renderer.render(scene, W // SCALE, H // SCALE, footprint_height=H).hit)
    swollen = upscaled(renderer.render(scene, W // SCALE, H // SCALE).hit)  # its own pixels' footprint
    # measured: within 0.01 on every shipped scene (at its own footprint, up to 0.11 more: tree, hopf)
    assert abs(preview.mean() - true.mean()) < 0.02, (preview.mean(), true.mean())
    iou = np.logical_and(preview, true).sum() / max(np.logical_or(preview, true).sum(), 1)
    iou_swollen = np.logical_and(swollen, true).sum() / max(np.logical_or(swollen, true).sum(), 1)
    assert iou >= iou_swollen - 0.01, (iou, iou_swollen)


def test_the_explorers_preview_is_the_render_at_the_areas_footprint(renderer):
    from fractalview.explorer.gl_view import GLView
    from fractalview.explorer.progressive import Job
    from fractalview.explorer.programs import Programs

    scene = one_sample(scenes_dir() / "mandelbulb.toml")
    view = GLView(renderer.ctx, renderer)
    view.resize((W, H))
    pair = Programs(renderer).get(scene)
    image = (W // SCALE, H // SCALE)
    view.run(Job("preview", image, (0, 0, *image)), pair, scene)
    raw = np.frombuffer(view.preview_fbo.read(viewport=(0, 0, *image), components=3), np.uint8)
    shown = raw.reshape(image[1], image[0], 3)[::-1].astype(np.float32) / 255.0
    expected = renderer.render(scene, *image, footprint_height=H).color
    assert np.abs(shown - np.clip(expected, 0, 1)).max() < 1.5 / 255  # 8 bits: the same picture
    unlike = renderer.render(scene, *image).color  # at its own pixels' footprint: another picture
    assert np.abs(shown - np.clip(unlike, 0, 1)).max() > 4 / 255
