"""Scenes of objects on the GPU: every shape, operator, deformation and domain operation, composed by the
shader builder, agrees with the float64 tree composed from the nodes' references; composed scenes stay
lower bounds; the structure, not a slider, decides what compiles."""

from __future__ import annotations

import numpy as np
import pytest

import fractalview
from fractalview.library import catalog
from fractalview.library.paths import scenes_dir
from fractalview.reference import scene_reference
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_io import scene_from_toml, scene_to_toml
from fractalview.compose.shader_build import fragment_source
from conftest import assert_finite_frame

CAMERA = {"position": [4.0, 3.0, 2.5], "target": [0.0, 0.0, 0.0], "up": [0.0, 0.0, 1.0]}
OBJECT_SCENES = sorted(p.stem for p in scenes_dir().glob("*.toml") if "[[objects]]" in p.read_text())


def scene_of_objects(*objects, **sections):
    return scene_from_dict({"objects": list(objects), "camera": CAMERA, **sections}, "<test>")


def near_surface(scene, count: int, seed: int) -> np.ndarray:
    """Points around the scene, half of them close to its surface (where the marcher looks)."""
    reference = scene_reference(scene)
    radius = reference.bound() if reference.bound() > 0 else 6.0
    rng = np.random.default_rng(seed)
    points = rng.uniform(-radius, radius, (count * 4, 3))
    d = reference.de(points)
    near = points[np.argsort(np.abs(d))[:count // 2]]
    return np.concatenate([near, points[:count - len(near)]]).astype(np.float32).astype(np.float64)


def assert_agrees(renderer, scene, count=400, seed=1, rtol=1e-4, atol=2e-5, outside_only=False):
    """Shader and reference agree; inside fractals their escape-time DEs mean nothing, so scenes with
    fractals are compared outside the solid only (as the fractals' own tests are)."""
    points = near_surface(scene, count, seed)
    if outside_only:
        points = points[~scene_reference(scene).inside(points)]
    shader, _ = renderer.probe(scene, points)
    expected = scene_reference(scene).de(points)
    error = np.abs(shader - expected)
    worst = np.argmax(error - atol - rtol * np.abs(expected))
    assert (error <= atol + rtol * np.abs(expected)).all(), \
        f"at {points[worst]}: shader {shader[worst]} against reference {expected[worst]}"


def test_the_catalogue_has_every_kind_of_node():
    assert len(catalog.nodes("shape")) >= 9 and len(catalog.nodes("operator")) >= 6
    assert catalog.nodes("deform") and catalog.nodes("domain")


@pytest.mark.parametrize("shape", sorted(catalog.nodes("shape")))
def test_each_shape_agrees_with_its_reference_when_placed(renderer, shape):
    placed = {"shape": shape, "transform": {"position": [0.3, -0.2, 0.1], "rotation": [20.0, -35.0, 50.0],
                                            "scale": 1.3}}
    assert_agrees(renderer, scene_of_objects(placed))
    scene = scene_of_objects(placed)
    expected = scene_reference(scene).bound()
    assert renderer.probe_bound(scene) == pytest.approx(expected, rel=1e-5, abs=1e-6)


@pytest.mark.parametrize("op", sorted(catalog.nodes("operator")))
def test_each_operator_agrees_with_its_reference(renderer, op):
    params = {p.key: p.default for p in catalog.nodes("operator")[op].params}
    scene = scene_of_objects({"shape": "box"}, {"shape": "sphere", "params": {"radius": 0.8}, "op": op,
                                                "transform": {"position": [0.6, 0.5, 0.4]}, **params})
    assert_agrees(renderer, scene)


@pytest.mark.parametrize("kind, name", [("deform", n) for n in sorted(catalog.nodes("deform"))]
                         + [("domain", n) for n in sorted(catalog.nodes("domain"))])
def test_each_deformation_and_domain_operation_agrees_with_its_reference(renderer, kind, name):
    modifier = {"type": name, **{p.key: p.default for p in catalog.nodes(kind)[name].params}}
    scene = scene_of_objects({"shape": "box", "params": {"size": [0.5, 0.4, 0.3]},
                              "transform": {"position": [0.2, 0.1, 0.0]}, kind: [modifier]})
    assert_agrees(renderer, scene, rtol=2e-4, atol=5e-5)


@pytest.mark.parametrize("name", OBJECT_SCENES)
def test_shipped_scenes_of_objects_agree_render_and_round_trip(renderer, name):
    scene = fractalview.load_scene(scenes_dir() / f"{name}.toml")
    assert scene_from_toml(scene_to_toml(scene), "again") == scene
    assert_agrees(renderer, scene, rtol=1e-3, atol=1e-4, outside_only=True)
    frame = renderer.render(scene, 64, 36)
    assert_finite_frame(frame)
    assert frame.hit.mean() > 0.05 and frame.color[frame.hit].mean() > 0.15, "objects in view, and lit"
    assert frame.color.std() > 0.05, "a picture, not a flat field"


@pytest.mark.parametrize("name", OBJECT_SCENES)
def test_shipped_scenes_of_objects_are_lower_bounds_near_the_surface(renderer, name):
    """No ball of radius DE x step factor around a point near the surface holds a point of the solid."""
    scene = fractalview.load_scene(scenes_dir() / f"{name}.toml")
    reference = scene_reference(scene)
    points = near_surface(scene, 600, seed=5)
    points = points[~reference.inside(points)]
    shader, _ = renderer.probe(scene, points)
    radius = 0.999 * np.maximum(shader.astype(np.float64), 0.0) * step_factor(scene)
    rng = np.random.default_rng(6)
    directions = rng.normal(size=(len(points), 48, 3))
    directions /= np.linalg.norm(directions, axis=2, keepdims=True)
    taps = points[:, None] + directions * (radius[:, None] * rng.uniform(0, 1, (len(points), 48)) ** (1 / 3))[..., None]
    hit = reference.inside(taps.reshape(-1, 3)).reshape(len(points), 48).any(axis=1)
    assert hit.mean() <= 0.002, f"{hit.sum()} of {len(points)} balls reach into the solid"


def step_factor(scene) -> float:
    """The step factor the marcher applies to this scene: the fractals' declared ones (SCENE_STEP_FACTOR)
    times the quality knob."""
    from test_reference import step_factor as fractal_step_factor

    fractals = [leaf.name for leaf in _leaves(scene.objects) if leaf.kind == "fractal"]
    return float(np.prod([fractal_step_factor(name) for name in fractals])) * scene.quality["step_factor"]


def _leaves(objects):
    for obj in objects:
        if obj.hidden:
            continue
        if obj.kind == "group":
            yield from _leaves(obj.objects)
        else:
            yield obj


def test_a_group_moves_its_members_and_composes_like_the_reference(renderer):
    group = {"objects": [{"shape": "sphere", "params": {"radius": 0.5}},
                         {"shape": "torus", "op": "smooth_union", "k": 0.2}],
             "transform": {"position": [0.5, 0.0, 0.3], "rotation": [0.0, 30.0, 0.0], "scale": 0.8}}
    scene = scene_of_objects({"shape": "box", "params": {"size": [2.0, 2.0, 0.1]},
                              "transform": {"position": [0.0, 0.0, -1.0]}}, group)
    assert_agrees(renderer, scene)


def test_materials_blend_where_a_smooth_operator_joins_two_objects(renderer):
    red, blue = {"base": [1.0, 0.0, 0.0]}, {"base": [0.0, 0.0, 1.0]}
    scene = scene_of_objects({"shape": "sphere", "material": red, "transform": {"position": [-0.6, 0.0, 0.0]}},
                             {"shape": "sphere", "material": blue, "transform": {"position": [0.6, 0.0, 0.0]},
                              "op": "smooth_union", "k": 0.6},
                             camera={"position": [0.0, -4.0, 0.0], "target": [0.0, 0.0, 0.0], "up": [0.0, 0.0, 1.0]})
    frame = renderer.render(scene, 64, 32)
    row = frame.color[16]
    hit = frame.hit[16]
    left, middle, right = row[hit][:5].mean(axis=0), row[31:33].mean(axis=0), row[hit][-5:].mean(axis=0)
    assert left[0] > 2 * left[2] and right[2] > 2 * right[0], "each sphere keeps its colour"
    assert hit[31:33].all() and abs(middle[0] - middle[2]) < 0.5 * max(middle[0], middle[2]), "the fillet blends"


def test_sliders_do_not_recompile_and_new_nodes_compile_once(renderer):
    scene = scene_of_objects({"shape": "sphere"}, {"shape": "box", "op": "smooth_union", "k": 0.1})
    renderer.render(scene, 8, 8)
    before = renderer.compilations
    for radius in (0.5, 0.7, 0.9):
        renderer.render(scene.edited("objects[0].params", "radius", radius), 8, 8)
    renderer.render(scene.edited("objects[1]", "k", 0.4), 8, 8)
    assert renderer.compilations == before
    bigger = scene_from_dict({**scene.to_dict(), "objects": scene.to_dict()["objects"] + [{"shape": "torus"}]}, "x")
    renderer.render(bigger, 8, 8)
    renderer.render(bigger.edited("objects[2].params", "major", 1.5), 8, 8)
    assert renderer.compilations == before + 1


def test_two_instances_of_one_file_have_their_own_parameters(renderer):
    scene = scene_of_objects({"shape": "sphere", "params": {"radius": 0.3}, "transform": {"position": [-1.0, 0, 0]}},
                             {"shape": "sphere", "params": {"radius": 0.9}, "transform": {"position": [1.0, 0, 0]}})
    d, _ = renderer.probe(scene, np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]))
    assert d == pytest.approx([-0.3, -0.9], abs=1e-6)


def test_a_hidden_object_is_compiled_out():
    shown = scene_of_objects({"shape": "sphere"}, {"shape": "torus"})
    hidden = scene_of_objects({"shape": "sphere"}, {"shape": "torus", "hidden": True})
    assert "shaders/shapes/torus.glsl" in fragment_source(shown).composed.files
    assert "shaders/shapes/torus.glsl" not in fragment_source(hidden).composed.files


def test_an_unbounded_repetition_is_marched_to_max_distance_and_fades_in_fog(renderer):
    scene = scene_of_objects({"shape": "sphere", "params": {"radius": 0.4},
                              "domain": [{"type": "repeat", "spacing": [2.0, 2.0, 2.0]}]},
                             quality={"max_distance": 60.0}, effects={"fog": True})
    assert renderer.probe_bound(scene) < 0
    frame = renderer.render(scene, 48, 32)
    assert_finite_frame(frame)
    far = frame.depth[frame.hit]
    assert frame.hit.mean() > 0.3 and far.max() > 15.0, "copies far down the grid are hit"


BAD = [
    ({"objects": [{"shape": "blob"}]}, r"objects\[0\] shape: unknown shape 'blob'"),
    ({"objects": [{"shape": "sphere"}, {"shape": "box", "op": "melt"}]}, r"objects\[1\] op: unknown operator 'melt'"),
    ({"objects": [{"shape": "sphere"}, {"shape": "box", "op": "smooth_union"}]}, r"objects\[1\] k: smooth_union needs it"),
    ({"objects": [{"shape": "sphere"}, {"shape": "box", "op": "smooth_union", "k": -1}]}, r"objects\[1\]\] k: -1"),
    ({"objects": [{"shape": "sphere"}, {"objects": []}]}, r"objects\[1\]\.objects: expected a non-empty array"),
    ({"objects": [{"shape": "sphere", "fractal": "menger"}]}, r"objects\[0\]: give exactly one of"),
    ({"objects": [{"shape": "sphere", "params": {"radius": 99}}]}, r"objects\[0\]: \[params\] radius: 99"),
    ({"objects": [{"shape": "sphere", "deform": [{"type": "melt"}]}]}, r"objects\[0\]\.deform\[0\] type: unknown deform"),
    ({"objects": [{"shape": "sphere"}], "fractal": "menger"}, r"fractal: a scene has either fractal"),
    ({"objects": [{"shape": "sphere", "op": "subtract"}]}, r"objects\[0\] op: the first object has nothing"),
    ({"objects": [{"shape": "sphere"}] * 60}, r"objects: 60 objects need about \d+ uniform components"),
    ({"fractal": "mandelbox", "hybrid": {"formula": "sphere"}}, r"\[hybrid\] formula: expected one of"),
]


@pytest.mark.parametrize("data, message", BAD)
def test_bad_objects_are_one_line_naming_the_object_and_key(data, message):
    with pytest.raises(SceneError, match=message) as refused:
        scene_from_dict(data, "s.toml")
    assert "\n" not in str(refused.value) and str(refused.value).startswith("s.toml: ")


@pytest.mark.parametrize("name", OBJECT_SCENES)
def test_nothing_of_a_shipped_scene_lies_outside_its_bound(renderer, name):
    scene = fractalview.load_scene(scenes_dir() / f"{name}.toml")
    reference = scene_reference(scene)
    bound = reference.bound()
    assert renderer.probe_bound(scene) == pytest.approx(bound, rel=1e-5)
    if bound < 0:  # unbounded (an infinite repetition, a ground plane): marched to max_distance instead
        return
    rng = np.random.default_rng(9)
    directions = rng.normal(size=(40000, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    assert not reference.inside(directions * bound * rng.uniform(1.0, 1.3, (40000, 1))).any()


def test_a_smooth_unions_fillet_widens_the_bound_by_a_quarter_of_k(renderer):
    spheres = [{"shape": "sphere"}, {"shape": "sphere", "transform": {"position": [1.5, 0.0, 0.0]},
                                     "op": "smooth_union", "k": 2.0}]
    assert renderer.probe_bound(scene_of_objects(*spheres)) == pytest.approx(2.5 + 0.5)
    spheres[1].update(op="union")
    del spheres[1]["k"]
    assert renderer.probe_bound(scene_of_objects(*spheres)) == pytest.approx(2.5)


def test_a_scene_whose_objects_are_all_hidden_shows_the_sky(renderer):
    scene = scene_of_objects({"shape": "sphere", "hidden": True})
    frame = renderer.render(scene, 8, 8)
    assert not frame.hit.any() and np.isfinite(frame.color).all()
