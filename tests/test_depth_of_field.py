"""Thin-lens depth of field: the lens sequence, the camera keys, and tiny renders (a pinhole is the image
of before bit for bit; with an aperture the plane in focus stays sharp and what is far blurs), and the
explorer's still accumulation against Renderer.render."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fractalview.rendering import cone, lens
from fractalview.rendering import renderer as renderer_module
from fractalview.rendering.renderer import _jitter
from fractalview.model.scene import SceneError, scene_from_dict
from conftest import assert_finite_frame, imgui_frames, scene_of

W, H = 48, 27
FOCUS = 2.5  # the near sponge's front face, from the camera, along the view


def near_and_far(**camera):
    """A level-2 Menger sponge whose front face is FOCUS ahead, and a big one 14 further on."""
    return scene_from_dict({
        "objects": [
            {"fractal": "menger", "params": {"iterations": 2}, "transform": {"position": [-1.2, 0.0, 0.0]}},
            {"fractal": "menger", "params": {"iterations": 2},
             "transform": {"position": [6.0, 14.0, 0.0], "scale": 4.0}}],
        "camera": {"position": [-0.4, -3.5, 0.0], "target": [-0.4, 0.0, 0.0], "up": [0.0, 0.0, 1.0], **camera},
        "lighting": {"sun_direction": [-0.3, -0.8, 0.5]},
        "quality": {"aa": 16},
    }, "<test>")


def luminance(colour):
    return colour @ np.array([0.2126, 0.7152, 0.0722], np.float32)


def sharpness(colour, region) -> float:
    """Mean luminance step between neighbours that both lie in `region` (a pinhole render's mask)."""
    lum = luminance(colour)
    across = np.abs(np.diff(lum, axis=1))[region[:, 1:] & region[:, :-1]]
    down = np.abs(np.diff(lum, axis=0))[region[1:] & region[:-1]]
    return float(np.concatenate([across, down]).mean())


def contrast(colour, region) -> float:
    """The spread of luminance over `region`: a blur averages the holes into the faces (and, unlike the
    steps between neighbours, the noise of a few samples hardly adds to it)."""
    return float(luminance(colour)[region].std())


# --- the lens sequence ----------------------------------------------------------------------------------

def test_sample_zero_is_the_lens_centre_and_all_lie_in_the_disk():
    assert lens.sample(0) == (0.0, 0.0)
    points = np.array([lens.sample(k) for k in range(256)])
    assert (np.hypot(*points.T) <= 1.0 + 1e-12).all()


def test_the_lens_samples_cover_the_disk_evenly():
    for n in (16, 64, 256):
        points = np.array([lens.sample(k) for k in range(n)])
        r2 = (points ** 2).sum(axis=1)
        assert abs(r2.mean() - 0.5) < 2.0 / n + 0.02, "uniform on the disk: E[r^2] = 1/2"
        quadrants = np.histogram(np.arctan2(points[:, 1], points[:, 0]), bins=4, range=(-math.pi, math.pi))[0]
        assert quadrants.min() >= n / 4 - 3


def test_the_lens_samples_do_not_follow_the_jitter():
    for n in (16, 32, 64):
        jitter = np.array([_jitter(k) for k in range(1, n)])
        points = np.array([lens.sample(k) for k in range(1, n)])
        correlation = np.corrcoef(np.c_[jitter, points].T)[:2, 2:]
        assert np.abs(correlation).max() < 0.3, correlation


def test_the_concentric_map_keeps_areas():
    square = np.random.default_rng(5).random((20000, 2))
    points = np.array([lens.concentric(u, v) for u, v in square])
    rings = np.histogram(np.hypot(*points.T) ** 2, bins=4, range=(0.0, 1.0))[0]  # rings of equal area
    sectors = np.histogram(np.arctan2(points[:, 1], points[:, 0]), bins=8, range=(-math.pi, math.pi))[0]
    for counts in (rings, sectors):
        assert np.abs(counts / len(points) * len(counts) - 1.0).max() < 0.05


# --- the camera keys ------------------------------------------------------------------------------------

def test_focus_defaults_to_the_target_and_the_keys_are_checked():
    camera = scene_of("mandelbulb").camera
    assert camera["aperture"] == 0.0 and camera["focus_distance"] == 0.0
    assert lens.focus_distance(camera) == pytest.approx(math.dist(camera["position"], camera["target"]))
    assert lens.uniforms({**camera, "aperture": 0.1, "focus_distance": 1.5}) == \
        {"u_lens_radius": 0.1, "u_focus_distance": 1.5}
    with pytest.raises(SceneError, match=r"^<edit>: \[camera\] aperture: -0.1 is below the minimum 0$"):
        scene_of("mandelbulb").edited("camera", "aperture", -0.1)
    with pytest.raises(SceneError, match=r"\[camera\] focus_distance: expected a number"):
        scene_of("mandelbulb").edited("camera", "focus_distance", "near")


def test_an_aperture_turns_the_cone_pre_pass_off():
    scene = scene_of("mandelbulb").edited("quality", "cone", 8)
    assert cone.block_size(scene) == 8
    assert cone.block_size(scene.with_camera(aperture=0.01)) == 0  # the cone holds rays from the eye only


# --- renders --------------------------------------------------------------------------------------------

@pytest.fixture
def pinhole_shader(monkeypatch):
    """Programs composed as before depth of field: camera_ray() returns the pinhole ray at once."""
    compose = renderer_module.fragment_source
    head = "vec3 camera_ray(vec2 pixel, out vec3r origin) {"

    def pinhole(*args, **kwargs):
        source = compose(*args, **kwargs)
        assert source.text.count(head) == 1
        text = source.text.replace(head, head + " origin = u_cam_pos; return camera_direction(pixel);")
        return type(source)(type(source.composed)(text, source.composed.files), source.defines)

    monkeypatch.setattr(renderer_module, "fragment_source", pinhole)


@pytest.mark.parametrize("name", ["mandelbulb", "menger_and_sphere"])
def test_aperture_zero_is_the_old_image_bit_for_bit(renderer, name, request):
    scene = scene_of(name).edited("quality", "aa", 3).with_camera(focus_distance=0.7)  # lens samples off centre
    now = renderer.render(scene, W, H)
    request.getfixturevalue("pinhole_shader")
    before = renderer.render(scene, W, H)
    assert np.array_equal(now.color, before.color) and np.array_equal(now.depth, before.depth)


def test_the_focus_plane_stays_sharp_and_the_far_sponge_blurs(renderer):
    pinhole = renderer.render(near_and_far(), W, H)
    near, far = pinhole.hit & (pinhole.depth < 4.0), pinhole.hit & (pinhole.depth > 10.0)
    assert near.sum() > 200 and far.sum() > 100
    blurred = renderer.render(near_and_far(aperture=0.5, focus_distance=FOCUS), W, H)
    assert_finite_frame(blurred)

    def kept(frame, region, measure=contrast) -> float:
        return measure(frame.color, region) / measure(pinhole.color, region)

    # measured: edges 0.96, contrast near 0.97 and far 0.40; focused far instead, near 0.48 and far 0.91
    assert kept(blurred, near, sharpness) > 0.85, "the edges on the plane in focus blurred"
    assert kept(blurred, near) > 0.9 and kept(blurred, far) < 0.6
    far_focus = renderer.render(near_and_far(aperture=0.5, focus_distance=14.0), W, H)
    assert kept(far_focus, near) < 0.6 and kept(far_focus, far) > 0.8
    hit = pinhole.hit  # sample 0 is the lens centre: the AOVs are the pinhole's, to a float's rounding
    assert np.array_equal(blurred.hit, hit) and np.allclose(blurred.depth[hit], pinhole.depth[hit], rtol=1e-5)


def test_depth_of_field_in_double_precision_stays_finite(renderer):
    scene = scene_of("mandelbulb").edited("quality", "precision", "double").edited("quality", "aa", 2)
    frame = renderer.render(scene.with_camera(aperture=0.05), W, H)
    assert_finite_frame(frame)


def test_the_explorer_accumulates_the_blurred_image_of_a_render(renderer):
    """What the window's still accumulation converges to (each pass's jitter and lens point, in place)
    is what Renderer.render gives with the same aperture and samples."""
    from fractalview.explorer.gl_view import GLView
    from fractalview.explorer.programs import Programs
    from fractalview.explorer.progressive import CONVERGED, Scheduler

    scene = scene_of("mandelbulb").edited("quality", "aa", 4).with_camera(aperture=0.15)
    size = (48, 30)
    view = GLView(renderer.ctx, renderer)
    view.resize(size)
    pair = Programs(renderer).get(scene)
    scheduler = Scheduler(budget_s=10.0, settle_s=0.0, min_tile=16)
    for frame, changed in enumerate([True] + [False] * 5):
        scheduler.begin_frame(frame, size, changed, 4)
        while (job := scheduler.next_job(0.0)) is not None:
            view.run(job, pair, scene)
            scheduler.finished(job, 1e-3)
    assert scheduler.status.phase == CONVERGED
    expected = renderer.render(scene, *size).color
    pinhole = renderer.render(scene.with_camera(aperture=0.0), *size).color
    assert np.abs(expected - pinhole).max() > 0.05, "the aperture blurs"
    assert np.abs(view.read_accumulation() - expected).max() < 1e-4


# --- the panel ------------------------------------------------------------------------------------------

def test_focus_on_the_centre_is_the_surface_ahead_else_the_target():
    from fractalview.explorer.camera_controller import CameraController
    from fractalview.explorer.lens_panel import focus_here

    controller = CameraController(lambda p: float(np.linalg.norm(p)) - 1.0)  # the unit sphere
    camera = {"position": (0.0, -4.0, 0.0), "target": (0.0, 10.0, 0.0), "up": (0.0, 0.0, 1.0), "fov": 45.0}
    assert focus_here(controller, camera) == pytest.approx(3.0, abs=1e-3)
    away = {**camera, "target": (0.0, -10.0, 0.0)}
    assert focus_here(controller, away) == pytest.approx(6.0)  # nothing ahead: the target's distance


def test_the_camera_panel_draws_the_depth_of_field_widgets():
    from types import SimpleNamespace

    from fractalview.explorer import lens_panel
    from fractalview.explorer.camera_controller import CameraController
    from fractalview.explorer.panel import Panel

    with imgui_frames() as frame:
        panel, intents = Panel(), []
        app = SimpleNamespace(shown=scene_of("mandelbulb").with_camera(aperture=0.05),
                              controller=CameraController(lambda p: math.nan))
        frame(lambda: lens_panel.draw(panel, app, intents))
    assert {"camera.aperture", "camera.focus_distance", "camera.focus_here"} <= set(panel.widgets.rects)
    assert intents == []
