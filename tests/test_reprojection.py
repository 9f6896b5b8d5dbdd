"""The picture kept across a small camera move (explorer/reprojection.py): the last accumulation,
reprojected through its depth into the new camera, stands where the new view has no samples yet, in
place of the coarse preview; and what changes nothing the shader reads keeps the accumulation."""

from __future__ import annotations

import numpy as np

from fractalview.explorer.camera_controller import CameraController
from fractalview.explorer.reprojection import same_but_camera
from fractalview.explorer.viewer import drawn_part
from fractalview.explorer.timeline import animated
from conftest import scene_of

W, H = 160, 90


def one_sample(name: str):
    scene = scene_of(name).edited("quality", "aa", 1)
    return scene.edited("quality", "aa_max", 0) if scene.quality["aa_max"] else scene


def orbited(scene, pixels: float = 6.0):
    camera = CameraController(lambda p: 1.0).orbit(scene.camera, pixels, 0.0, H)
    return scene.with_camera(**{k: camera[k] for k in ("position", "target", "up")})


def test_only_a_camera_can_be_reprojected():
    scene = one_sample("mandelbulb")
    assert same_but_camera(scene, orbited(scene))
    assert not same_but_camera(scene, scene.edited("params", "power", 7.0))
    assert not same_but_camera(scene, orbited(scene).edited("camera", "aperture", 0.05))  # a lens's blur
    assert same_but_camera(scene, animated(orbited(scene)))  # the animation's table draws nothing


def test_a_key_table_changes_nothing_drawn():
    scene = one_sample("mandelbulb")
    assert drawn_part(animated(scene)) == drawn_part(scene)
    assert drawn_part(scene.edited("params", "power", 7.0)) != drawn_part(scene)


def _view(renderer, size=(W, H)):
    from fractalview.explorer.gl_view import GLView

    screen = renderer.ctx.framebuffer(color_attachments=[renderer.ctx.texture(size, 4)])
    clock = [0.0]
    view = GLView(renderer.ctx, renderer, screen, clock=lambda: clock[0])
    view.resize(size)
    return view, screen, clock


def _shown(view, screen, size) -> np.ndarray:
    view.present(size)
    w, h = size
    return np.frombuffer(screen.read(components=3), np.uint8).reshape(h, w, 3)[::-1].astype(float)


def test_a_small_orbit_shows_the_last_picture_reprojected(renderer):
    from fractalview.explorer.programs import Programs
    from fractalview.explorer.progressive import Job

    scene = one_sample("mandelbulb")
    view, screen, clock = _view(renderer)
    pair = Programs(renderer).get(scene)
    view.run(Job("tile", (W, H), (0, 0, W, H)), pair, scene)
    clock[0] += 10.0  # faded in
    _shown(view, screen, (W, H))
    moved = orbited(scene)
    view.run(Job("preview", (W // 4, H // 4), (0, 0, W // 4, H // 4)), pair, moved)  # the move's first frame
    assert view.reprojection.shown and not view.previewing
    reprojected = _shown(view, screen, (W, H))
    history = np.frombuffer(view.reprojection.history.read(), np.uint8).reshape(H, W, 4)[::-1]
    held = history[..., 3] > 127
    assert held.mean() > 0.6  # measured 0.81 at 320x180: off the old picture and disoccluded parts aside
    truth = np.clip(renderer.render(moved, W, H).color, 0.0, 1.0) * 255.0
    view.reprojection.shown = False
    view._touch(0, 0, W, H)
    preview = _shown(view, screen, (W, H))
    error, coarse = np.abs(reprojected - truth).mean(), np.abs(preview - truth).mean()
    assert error < 0.8 * coarse, (error, coarse)  # measured 3.9 against 6.3 at 320x180
    assert np.abs(reprojected - truth)[held].mean() < 6.0


def test_later_frames_of_a_long_move_show_the_preview(renderer):
    from fractalview.explorer.gl_view import GESTURE_S
    from fractalview.explorer.programs import Programs
    from fractalview.explorer.progressive import Job

    scene = one_sample("menger")
    view, screen, clock = _view(renderer)
    pair = Programs(renderer).get(scene)
    view.run(Job("tile", (W, H), (0, 0, W, H)), pair, scene)
    view.run(Job("preview", (W // 4, H // 4), (0, 0, W // 4, H // 4)), pair, orbited(scene))
    assert view.reprojection.shown
    clock[0] += GESTURE_S + 0.01
    view.run(Job("preview", (W // 4, H // 4), (0, 0, W // 4, H // 4)), pair, orbited(scene, 30.0))
    assert not view.reprojection.shown and view.previewing  # a reprojection a frame costs a bigger preview
    view.run(Job("tile", (W, H), (0, 0, 32, 32), restart=True), pair, orbited(scene, 30.0))  # settled: once more
    assert view.reprojection.shown


def test_a_resize_keeps_the_picture_for_the_new_area(renderer):
    from fractalview.explorer.programs import Programs
    from fractalview.explorer.progressive import Job

    scene = one_sample("menger")
    view, screen, clock = _view(renderer)
    pair = Programs(renderer).get(scene)
    view.run(Job("tile", (W, H), (0, 0, W, H)), pair, scene)
    wider = (W + 40, H)
    view.resize(wider)  # the panel collapsed: the area grows
    view.run(Job("preview", (wider[0] // 4, H // 4), (0, 0, wider[0] // 4, H // 4)), pair, scene)
    assert view.reprojection.shown and view.reprojection.anchor_size == (W, H)
    history = np.frombuffer(view.reprojection.history.read(), np.uint8).reshape(H, wider[0], 4)
    assert (history[..., 3] > 127).mean() > 0.6


def test_a_preview_of_a_draft_quality_reprojects_the_picture_it_previews(renderer):
    """The Viewer draws previews at the draft preset; the reprojection compares what the picture is of."""
    from fractalview.explorer.programs import Programs
    from fractalview.explorer.progressive import Job
    from fractalview.model.presets import with_preset

    scene = one_sample("mandelbulb")
    view, screen, clock = _view(renderer)
    pair = Programs(renderer).get(scene)
    view.run(Job("tile", (W, H), (0, 0, W, H)), pair, scene)
    moved = orbited(scene)
    draft = with_preset(moved, "draft")
    assert not same_but_camera(scene, draft)
    view.run(Job("preview", (W // 4, H // 4), (0, 0, W // 4, H // 4)), pair, draft, shown=moved)
    assert view.reprojection.shown
