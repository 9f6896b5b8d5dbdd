"""Lights besides the sun ([[lights]]): validated like every table, compiled in only when a scene has them
(their number and shadows as #defines, their values as uniforms), point lights falling off with the
inverse square of the distance in the documented unit, shadow rays by the scene's shadow effect that end
at a point light; in scenes of objects, on tiny renders."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from fractalview.model import light_edits
from fractalview.model.camera_frame import view_frame
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_io import scene_from_toml, scene_to_toml
from fractalview.compose.shader_build import fragment_source
from conftest import assert_finite_frame, scene_of

SIZE = (32, 18)
GREY = {"base": [0.5, 0.5, 0.5], "accent": [0.5, 0.5, 0.5], "specular": 0.0}
CAMERA = {"position": [0.0, -4.0, 3.0], "target": [0.0, 0.0, 0.3], "up": [0.0, 0.0, 1.0], "fov": 50.0}
# a dim sun and no sky light: what a light adds stands out, and nothing clips
DIM = {"sun_colour": [0.02, 0.02, 0.02], "ambient": 0.0, "specular": 0.0}


def ground(*objects, lights=(), effects=None, lighting=None, **more):
    """A grey ground plane (z = 0) with the given objects on it, seen from above at a slant."""
    data = {"objects": [{"shape": "plane", "material": GREY}, *objects], "camera": CAMERA,
            "lighting": {**DIM, **(lighting or {})}, "effects": effects or {},
            "quality": {"max_distance": 40.0, "epsilon": 0.02, "shadow_epsilon": 0.02},  # pixels are wide at 32x18
            **more}
    if lights:
        data["lights"] = list(lights)
    return scene_from_dict(data, "<test>")


def ball(z=0.6, radius=0.5, x=0.0, y=0.0):
    return {"shape": "sphere", "params": {"radius": radius}, "transform": {"position": [x, y, z]}, "material": GREY}


def point(position, strength=4.0, shadows=False, colour=(1.0, 1.0, 1.0)):
    return {"kind": "point", "position": list(position), "strength": strength, "colour": list(colour),
            "shadows": shadows}


def linear(srgb: np.ndarray) -> np.ndarray:
    """encode_srgb undone (core/lighting.glsl)."""
    c = srgb.astype(np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def hit_points(scene, frame) -> np.ndarray:
    """The world position of each pixel's hit (H x W x 3), as core/camera.glsl casts the rays."""
    camera = scene.camera
    forward, right, up = view_frame(camera["position"], camera["target"], camera["up"])
    h, w = frame.depth.shape
    jj, ii = np.meshgrid(np.arange(w) + 0.5, (h - 1 - np.arange(h)) + 0.5)
    tan = math.tan(math.radians(camera["fov"]) / 2)
    ndc_x, ndc_y = (jj - 0.5 * w) / (0.5 * h), (ii - 0.5 * h) / (0.5 * h)
    rays = forward + tan * (ndc_x[..., None] * right + ndc_y[..., None] * up)
    rays /= np.linalg.norm(rays, axis=-1, keepdims=True)
    return np.asarray(camera["position"]) + rays * np.where(frame.hit, frame.depth, 0.0)[..., None]


def on_ground(frame, points) -> np.ndarray:
    """Pixels that show the ground (the shading there uses the hit point, which `points` holds)."""
    return frame.hit & (frame.normal[..., 2] > 0.999) & (np.abs(points[..., 2]) < 0.05)


# --- the scene format ---------------------------------------------------------------------------------

def test_lights_load_save_and_take_their_declared_defaults():
    scene = ground(lights=[point([1.0, 0.0, 1.0], shadows=True), {"kind": "directional"}])
    first, second = scene.lights
    assert (first.kind, first.shadows, first.params["position"]) == ("point", True, (1.0, 0.0, 1.0))
    assert second.kind == "directional" and second.shadows is False
    assert set(second.params) == {"direction", "colour", "strength"}
    assert scene_from_toml(scene_to_toml(scene), "<again>") == scene
    assert "lights" not in ground().to_dict()  # a scene without lights saves none


@pytest.mark.parametrize("lights, message", [
    ([point([0, 0, 1])] * 4, "<test>: lights: at most 3 lights besides the sun, got 4"),
    ([{"kind": "spot"}], "<test>: lights[0] kind: unknown kind of light 'spot' (known: directional, point)"),
    ([{"position": [0, 0, 1]}], "<test>: lights[0] kind: missing (one of directional, point)"),
    ([point([0, 0, 1]), {"kind": "point", "strength": -1.0}], "<test>: [lights[1]] strength: -1.0 is below the minimum 0.001"),
    ([{"kind": "point", "direction": [0, 0, 1]}], "<test>: [lights[0]] 'direction': unknown key"),
    ([{"kind": "directional", "colour": [2.0, 0.0, 0.0]}], "<test>: [lights[0]] colour: 2.0 is above the maximum 1"),
    ([{"kind": "point", "shadows": "yes"}], "<test>: [lights[0]] shadows: expected true or false"),
    ({"kind": "point"}, "<test>: lights: expected an array of tables ([[lights]])"),
    (["point"], "<test>: lights[0]: expected a table"),
])
def test_bad_lights_are_one_line_naming_the_file_and_the_key(lights, message):
    with pytest.raises(SceneError) as caught:
        scene_from_dict({"fractal": "menger", "lights": lights}, "<test>")
    assert str(caught.value).startswith(message) and "\n" not in str(caught.value)


def test_edits_add_move_and_remove_lights():
    scene = scene_of("menger")
    lit = light_edits.add_light(scene, "point")
    assert lit.lights[0].params["position"] == tuple(scene.camera["position"])  # a new light sits at the eye
    moved = lit.edited("lights[0]", "position", [0.0, 0.0, 2.0]).edited("lights[0]", "shadows", True)
    assert moved.lights[0].params["position"] == (0.0, 0.0, 2.0) and moved.lights[0].shadows
    turned = light_edits.set_light_kind(moved, 0, "directional")
    assert turned.lights[0].kind == "directional" and turned.lights[0].shadows
    assert turned.lights[0].params["colour"] == moved.lights[0].params["colour"]
    assert light_edits.remove_light(turned, 0) == scene
    full = light_edits.add_light(light_edits.add_light(lit, "point"), "directional")
    with pytest.raises(SceneError, match="at most 3 lights"):
        light_edits.add_light(full, "point")
    with pytest.raises(SceneError, match=r"lights\[0\]\] strength: 1000000000.0 is above the maximum 10000"):
        lit.edited("lights[0]", "strength", 1e9)
    with pytest.raises(SceneError, match=r"lights\[5\]: the scene has 1 lights"):
        lit.edited("lights[5]", "strength", 1.0)


# --- what is compiled ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["mandelbulb", "menger_and_sphere", "csg_on_ground"])
def test_a_scene_without_lights_compiles_the_program_it_did_before(name):
    """No light file, no hook, no loop over zero lights: the same source as the scene never given any."""
    scene = scene_of(name)
    source = fragment_source(scene)
    assert fragment_source(scene_from_dict({**scene.to_dict(), "lights": []}, "<test>")).text == source.text
    added_and_removed = light_edits.remove_light(light_edits.add_light(scene, "point"), 0)
    assert fragment_source(added_and_removed).text == source.text
    assert not [f for f in source.composed.files if f.startswith("shaders/lights/") or f.endswith("/lights.glsl")]
    assert not re.search(r"#define LIGHT|#define l\d_|lights_shade|_shade\(Hit|^float \w+_light_visibility\(", source.text, re.M)
    assert "STAGE_LIGHT_VISIBILITY(h.p" not in source.text  # the hook is defined, as every stage's, never called


def test_the_number_of_lights_and_their_shadows_are_defines_their_values_uniforms():
    shadowed = {"soft_shadows": {"k": 16.0}}
    text = fragment_source(ground(lights=[point([1, 0, 1], shadows=True), point([0, 1, 1])], effects=shadowed)).text
    assert "#define l0_SHADOWS" in text and "#define l1_AFTER l0_shade" in text and "l1_SHADOWS" not in text
    assert "#define LIGHTS_SHADE l1_shade" in text and not re.search(r"\bl2_", text)
    no_shadows = fragment_source(ground(lights=[point([1, 0, 1])], effects=shadowed)).text
    assert "STAGE_LIGHT_VISIBILITY(h.p" not in no_shadows  # no shadow ray for a light without shadows
    # shadows asked for, but no shadow effect: as the sun, the light casts none, and none is compiled
    unshadowed = fragment_source(ground(lights=[point([1, 0, 1], shadows=True)])).text
    assert "l0_SHADOWS" not in unshadowed
    moved = ground(lights=[point([-2.0, 0.5, 3.0], strength=50.0, colour=(1.0, 0.0, 0.0), shadows=True)],
                   effects=shadowed)
    still = ground(lights=[point([1, 0, 1], shadows=True)], effects=shadowed)
    assert fragment_source(moved).key == fragment_source(still).key


def test_dragging_a_light_never_recompiles(renderer):
    scene = ground(ball(), lights=[point([1.0, -1.0, 1.0], shadows=True)], effects={"hard_shadows": {}})
    renderer.render(scene, *SIZE)
    before = renderer.compilations
    for x in (-1.0, 0.0, 2.0):
        renderer.render(scene.edited("lights[0]", "position", [x, -1.0, 1.0]), *SIZE)
    assert renderer.compilations == before


# --- what it looks like -------------------------------------------------------------------------------

def test_a_point_light_adds_colour_times_strength_over_distance_squared(renderer):
    """On the ground (normal +z, albedo 0.5, no specular) a light of strength S adds 0.5 S l_z / r^2 of
    linear light: the sun's unit at distance 1, the inverse square beyond."""
    position, strength = np.array([1.0, 0.5, 0.8]), 2.0
    plain = ground()
    lit = ground(lights=[point(position, strength)])
    before, after = renderer.render(plain, *SIZE), renderer.render(lit, *SIZE)
    points = hit_points(lit, after)
    floor = on_ground(after, points)
    assert floor.mean() > 0.5
    to = position - points
    r2 = (to ** 2).sum(axis=-1)
    expected = 0.5 * strength * np.maximum(to[..., 2], 0.0) / np.sqrt(r2) / r2
    added = linear(after.color) - linear(before.color)
    unclipped = floor & (after.color.max(axis=-1) < 0.99)
    assert unclipped.sum() > 100
    assert np.allclose(added[unclipped], expected[unclipped][:, None], rtol=0.02, atol=2e-4)
    near, far = np.argmin(np.where(floor, r2, np.inf)), np.argmax(np.where(floor, r2, -np.inf))
    assert added.reshape(-1, 3)[near, 0] > 20 * added.reshape(-1, 3)[far, 0]  # it brightens what is near it


def test_a_directional_light_adds_its_strength_times_the_cosine(renderer):
    direction = np.array([0.6, 0.0, 0.8])
    lit = ground(lights=[{"kind": "directional", "direction": list(direction), "strength": 0.5,
                          "colour": [1.0, 0.5, 0.0]}])
    before, after = renderer.render(ground(), *SIZE), renderer.render(lit, *SIZE)
    floor = on_ground(after, hit_points(lit, after))
    added = (linear(after.color) - linear(before.color))[floor]
    assert np.allclose(added, 0.5 * 0.5 * 0.8 * np.array([1.0, 0.5, 0.0]), atol=2e-4)


def segment_blocked(points, light, centre, radius) -> np.ndarray:
    """Whether the segment from each point to the light passes within `radius` of `centre`."""
    d = light - points
    length = np.linalg.norm(d, axis=-1, keepdims=True)
    d = d / length
    s = np.clip(((centre - points) * d).sum(axis=-1, keepdims=True), 0.0, length)
    return np.linalg.norm(points + d * s - centre, axis=-1) < radius


def test_a_point_light_casts_the_shadow_of_what_stands_in_its_way(renderer):
    light, centre, radius = np.array([1.2, 0.8, 1.5]), np.array([0.0, 0.0, 0.6]), 0.5
    lights = [point(light, 3.0, shadows=True)]
    shadowed = ground(ball(), lights=lights, effects={"hard_shadows": {}})
    unshadowed = ground(ball(), lights=[point(light, 3.0)], effects={"hard_shadows": {}})
    a, b = renderer.render(shadowed, *SIZE), renderer.render(unshadowed, *SIZE)
    points = hit_points(shadowed, a)
    floor = on_ground(a, points)
    darker = (b.color - a.color).max(axis=-1)
    assert (darker >= -1e-6).all()  # a shadow only takes light away
    inside = floor & segment_blocked(points, light, centre, radius * 0.9)
    outside = floor & ~segment_blocked(points, light, centre, radius * 1.15)
    assert inside.sum() >= 5 and outside.sum() >= 100
    assert (darker[inside] > 0.05).mean() > 0.9 and (darker[outside] < 1e-6).all()
    assert (a.stage_evals[..., 2] > b.stage_evals[..., 2]).any()


def test_shadow_rays_to_a_point_light_end_at_the_light(renderer):
    """A light between the ground and a ball above it lights the ground under it; the same light above
    the ball leaves the ground there in the ball's shadow."""
    high_ball = ball(z=2.5, radius=0.6)
    effects = {"hard_shadows": {}}
    below, above = np.array([0.0, 0.0, 1.2]), np.array([0.0, 0.0, 3.8])
    results = {}
    for name, position in (("below", below), ("above", above)):
        with_shadows = ground(high_ball, lights=[point(position, 4.0, shadows=True)], effects=effects)
        without = ground(high_ball, lights=[point(position, 4.0)], effects=effects)
        a, b = renderer.render(with_shadows, *SIZE), renderer.render(without, *SIZE)
        points = hit_points(with_shadows, a)
        foot = on_ground(a, points) & (np.linalg.norm(points[..., :2], axis=-1) < 0.35)
        results[name] = (foot, (b.color - a.color).max(axis=-1))
    foot, darker = results["below"]
    assert foot.sum() >= 2 and (darker[foot] < 1e-6).all()
    foot, darker = results["above"]
    assert foot.sum() >= 2 and (darker[foot] > 0.05).all()


def test_lights_without_shadows_add_no_shadow_ray(renderer):
    effects = {"soft_shadows": {"k": 16.0}}
    base = renderer.render(ground(ball(), effects=effects), *SIZE)
    off = renderer.render(ground(ball(), lights=[point([1, 1, 1]), point([-1, 0, 2])], effects=effects), *SIZE)
    on = renderer.render(ground(ball(), lights=[point([1, 1, 1], shadows=True)], effects=effects), *SIZE)
    no_effect = renderer.render(ground(ball(), lights=[point([1, 1, 1], shadows=True)]), *SIZE)
    assert np.array_equal(off.stage_evals, base.stage_evals) and np.array_equal(off.de_evals, base.de_evals)
    assert (no_effect.stage_evals[..., 2] == 0).all()
    extra = on.stage_evals[..., 2] - base.stage_evals[..., 2]
    assert (extra >= 0).all() and extra.sum() > 200  # one ray per lit pixel facing the light
    assert np.array_equal(on.stage_evals[..., :2], base.stage_evals[..., :2])


def test_lights_in_a_fractal_scene_and_where_the_maths_is_at_its_edge(renderer):
    """Finite everywhere: a light on the surface itself, inside an object, at full strength, a
    directional light given no direction, with filmic tone mapping and without."""
    edgy = [point([0.4, 0.2, 0.0], 1e4, shadows=True), point([0.0, 0.0, 0.6], 1e4, shadows=True),
            {"kind": "directional", "direction": [0.0, 0.0, 0.0], "strength": 100.0, "shadows": True}]
    for image in ({}, {"tone_map": "filmic", "exposure": 10.0}):
        frame = renderer.render(ground(ball(), lights=edgy, effects={"soft_shadows": {}}, image=image), *SIZE)
        assert_finite_frame(frame)
    fractal = scene_of("mandelbulb")
    lit = scene_from_dict({**fractal.to_dict(), "lights": [point([1.5, 1.5, 1.0], 3.0, shadows=True)]}, "<test>")
    before, after = renderer.render(fractal, *SIZE), renderer.render(lit, *SIZE)
    assert_finite_frame(after)
    assert (after.color >= before.color - 1e-6).all() and (after.color > before.color + 0.02).mean() > 0.1


def test_keys_move_a_light_and_never_its_structure():
    """lights[i].KEY drives a light's uniforms in an animation; its kind and shadows are compiled in."""
    from fractalview.playback import scene_at
    from fractalview.compose.shader_build import structure_key

    text = scene_to_toml(ground(ball(), lights=[point([2.0, 0.0, 1.0], shadows=True)], effects={"soft_shadows": {}}))
    keys = ('\n[animation]\nduration = 2.0\n[[keys]]\ntime = 0.0\n"lights[0]".position = [2.0, 0.0, 1.0]\n'
            '[[keys]]\ntime = 2.0\n"lights[0]".position = [0.0, 2.0, 1.0]\n"lights[0]".strength = 8.0\n')
    scene = scene_from_toml(text + keys, "<test>")
    middle = scene_at(scene, 1.0)
    assert middle.lights[0].params["position"] == pytest.approx((1.0, 1.0, 1.0))
    assert structure_key(middle) == structure_key(scene)
    with pytest.raises(SceneError, match=r"lights\[0\]\.shadows: unknown key 'shadows'"):
        scene_from_toml(text + keys + '"lights[0]".shadows = false\n', "<test>")
