"""Hard cases stay numerically stable: each case is a named test (docs/stability.md lists them, with
what broke, why, and the fix)."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fractalview.library import catalog
from fractalview.reference import reference
from conftest import assert_finite_frame, fractal_names, scene_of

W, H = 24, 14


def bare(scene):
    for effect in list(scene.effects):
        scene = scene.with_effect(effect, False)
    return scene


def symmetry_points(bound):
    """The origin, points on the axes and diagonals, and on the planes x=y, x=z, y=z, x=0."""
    values = [0.0, 1e-30, 1e-20, 1e-7, 0.5 * bound, bound]
    points = [(0.0, 0.0, 0.0)]
    for v in values:
        points += [(v, 0, 0), (0, v, 0), (0, 0, v), (-v, 0, 0), (0, 0, -v), (v, v, v), (-v, v, -v),
                   (v, v, 0), (v, 0, v), (0, v, v), (0, v, 0.3 * bound), (v, v, 0.2 * bound)]
    return np.array(points, np.float64)


# --- the DE at the origin, at symmetry points and on fold planes ---------------------------------

@pytest.mark.parametrize("name", fractal_names())
def test_de_is_finite_at_symmetry_points(renderer, name):
    scene = scene_of(name)
    points = symmetry_points(reference(name).bound(dict(scene.params)))
    d, _ = renderer.probe(scene, points)
    assert np.isfinite(d).all(), f"non-finite DE at {points[~np.isfinite(d)][0]}"
    outside = ~reference(name).inside(points, dict(scene.params))
    assert (d[outside] >= 0).all(), f"negative DE outside the set at {points[outside & (d < 0)][0]}"


@pytest.mark.parametrize("name", fractal_names())
def test_reference_is_finite_at_symmetry_points(name):
    scene = scene_of(name)
    points = symmetry_points(reference(name).bound(dict(scene.params)))
    with np.errstate(all="ignore"):
        d = reference(name).de(points, dict(scene.params))
    assert np.isfinite(d).all()


# --- every parameter over its declared range ------------------------------------------------------

def edge_values(param):
    if param.choices:
        return list(param.choices)
    if param.type == "bool":
        return [False, True]
    lo, hi = param.min, param.max
    if param.type == "vec3":
        return [(lo,) * 3, (hi,) * 3, (lo, hi, lo)] if lo is not None else [(0.0, 0.0, 0.0)]
    values = [v for v in (lo, hi, (lo + hi) / 2 if lo is not None and hi is not None else None) if v is not None]
    return [int(round(v)) if param.type == "int" else v for v in values]


def parameter_cases():
    for name in fractal_names():
        for param in catalog.fractals()[name].params:
            for value in edge_values(param):
                yield pytest.param(name, param.key, value, id=f"{name}-{param.key}-{value}")


@pytest.mark.parametrize("name, key, value", list(parameter_cases()))
def test_every_parameter_edge_renders_finite(renderer, name, key, value):
    scene = bare(scene_of(name)).edited("params", key, value)
    frame = renderer.render(scene, W, H)
    assert_finite_frame(frame)
    points = np.random.default_rng(1).uniform(-2, 2, (256, 3))
    d, _ = renderer.probe(scene, points)
    assert np.isfinite(d).all()


@pytest.mark.parametrize("name", fractal_names())
def test_random_parameter_combinations_render_finite(renderer, name):
    params = catalog.fractals()[name].params

    def value_strategy(param):
        if param.choices:
            return st.sampled_from(param.choices)
        if param.type == "bool":
            return st.booleans()
        if param.type == "int":
            return st.integers(int(param.min), int(param.max))
        number = st.floats(param.min, param.max, allow_nan=False, allow_infinity=False)
        return st.tuples(number, number, number) if param.type == "vec3" else number

    @settings(max_examples=12, deadline=None, derandomize=True,
              suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
    @given(st.fixed_dictionaries({p.key: value_strategy(p) for p in params}))
    def check(values):
        scene = bare(scene_of(name))
        data = scene.to_dict()
        data["params"].update({k: list(v) if isinstance(v, tuple) else v for k, v in values.items()})
        from fractalview.model.scene import scene_from_dict

        frame = renderer.render(scene_from_dict(data, "<hypothesis>"), 16, 9)
        assert_finite_frame(frame)

    check()


def test_mandelbulb_high_power_many_iterations_stays_finite(renderer):
    # dr grows like (n r^(n-1))^k: power 16 over 64 iterations overflows float unless clamped.
    scene = scene_of("mandelbulb").edited("params", "power", 16.0).edited("params", "iterations", 64)
    assert_finite_frame(renderer.render(scene, W, H))
    d, _ = renderer.probe(scene, np.random.default_rng(2).uniform(-1.2, 1.2, (2000, 3)))
    assert np.isfinite(d).all()


# --- the camera: inside, on the surface, far away, extreme fields of view -------------------------

def test_camera_inside_the_solid(renderer):
    scene = scene_of("menger").edited("params", "iterations", 1).with_camera(position=(0.8, 0.8, 0.8),
                                                                               target=(0.0, 0.0, 0.0))
    frame = renderer.render(scene, W, H)
    assert_finite_frame(frame)
    assert frame.hit.all() and (frame.depth == 0).all()


def test_camera_on_the_surface(renderer):
    scene = scene_of("menger").edited("params", "iterations", 1).with_camera(position=(0.8, 0.8, 1.0),
                                                                               target=(0.0, 0.0, 3.0))
    frame = renderer.render(scene, W, H)
    assert_finite_frame(frame)


@pytest.mark.parametrize("name", fractal_names())
def test_camera_a_million_units_away(renderer, name):
    scene = scene_of(name)
    offset = np.asarray(scene.camera["position"]) - np.asarray(scene.camera["target"])
    far = tuple(np.asarray(scene.camera["target"]) + offset / np.linalg.norm(offset) * 1e6)
    frame = renderer.render(scene.edited("quality", "max_distance", 1e7).with_camera(position=far, fov=1.0), W, H)
    assert_finite_frame(frame)


@pytest.mark.parametrize("distance", [1e2, 1e4, 1e6])
def test_far_camera_hits_at_the_right_depth(renderer, distance):
    # The centre ray of an odd-sized image runs exactly at the target: onto the face z = 1. The hit
    # may come early by the hit epsilon (a pixel footprint at that distance), no more.
    scene = scene_of("menger").edited("params", "iterations", 1).edited("quality", "max_distance", 1e7)
    frame = renderer.render(scene.with_camera(position=(0.8, 0.8, distance), target=(0.8, 0.8, 0.0), fov=1.0), 15, 15)
    footprint = 2 * np.tan(np.radians(0.5)) / 15 * distance
    assert frame.hit[7, 7]
    assert -footprint - 0.1 <= frame.depth[7, 7] - (distance - 1.0) <= 0.1  # float32 resolves 0.06 at 10^6
    assert_finite_frame(frame)


@pytest.mark.parametrize("fov", [1.0, 170.0])
@pytest.mark.parametrize("name", ["mandelbulb", "menger"])
def test_extreme_field_of_view(renderer, name, fov):
    scene = scene_of(name)
    target = np.asarray(scene.camera["target"])
    closer = tuple(target + (np.asarray(scene.camera["position"]) - target) * 0.5)
    frame = renderer.render(scene.with_camera(fov=fov, position=closer), 121, 69)
    assert_finite_frame(frame)
    assert frame.hit.any()


def test_rays_grazing_and_parallel_to_fold_planes(renderer):
    # Looking exactly along a face and along the fold plane x = y of the sponge.
    for position, target in [((3.0, 1.0, 0.0), (0.0, 1.0, 0.0)), ((3.0, 3.0, 0.2), (0.0, 0.0, 0.2)),
                             ((0.0, 0.0, 3.0), (0.0, 0.0, 0.0))]:
        scene = scene_of("menger").with_camera(position=position, target=target)
        assert_finite_frame(renderer.render(scene, W, H))


# --- normals --------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["menger"] + [n for n in fractal_names() if n == "sierpinski"])
def test_normals_at_sharp_edges_are_unit(renderer, name):
    scene = scene_of(name).with_camera(fov=10.0)
    for normals in ("tetra", "central"):
        frame = renderer.render(scene.edited("quality", "normals", normals), 48, 27)
        lengths = np.linalg.norm(frame.normal[frame.hit], axis=1)
        assert np.allclose(lengths, 1.0, atol=1e-3)


def test_normals_when_the_epsilon_is_tiny_next_to_the_coordinates(renderer):
    # A far camera with a narrow view: taps a pixel footprint apart at coordinates near 1 cancel.
    scene = scene_of("menger").with_camera(position=(0.5, 0.5, 400.0), target=(0.5, 0.5, 0.0), fov=1.0)
    scene = scene.edited("quality", "normal_epsilon", 0.01)
    frame = renderer.render(scene, W, H)
    assert_finite_frame(frame)
    assert np.allclose(np.linalg.norm(frame.normal[frame.hit], axis=1), 1.0, atol=1e-3)


# --- no sparkle: a tiny camera nudge changes little ----------------------------------------------

@pytest.mark.parametrize("name", fractal_names())
def test_no_sparkle_under_a_tiny_camera_nudge(renderer, name):
    scene = scene_of(name)
    a = renderer.render(scene, 64, 36)
    nudged = tuple(np.asarray(scene.camera["position"]) * (1 + 1e-5))
    b = renderer.render(scene.with_camera(position=nudged), 64, 36)
    changed = np.abs(a.color - b.color).max(axis=2) > 0.1
    assert changed.mean() < 0.02, f"{changed.mean():.1%} of pixels jumped"
    assert np.abs(a.color - b.color).mean() < 0.01


# --- deep zoom: float32 breaks, double holds -------------------------------------------------------

def test_deep_zoom_is_clean_in_double_and_broken_in_float(renderer):
    from fractalview.bench.deep_zoom import zoom_scene

    truth = renderer.render(zoom_scene(1e-3, "double"), 64, 36).color
    double = renderer.render(zoom_scene(1e-7, "double"), 64, 36)
    single = renderer.render(zoom_scene(1e-7, "float"), 64, 36)
    assert_finite_frame(double)
    assert np.abs(double.color - truth).mean() < 0.01, "double precision should hold at a 10^-7 zoom"
    assert np.abs(single.color - truth).mean() > 0.05, "float32 was expected to break at a 10^-7 zoom"


def test_double_precision_is_refused_where_the_de_is_float_only():
    from fractalview.model.scene import SceneError

    float_only = [n for n, u in catalog.fractals().items() if "double" not in u.attrs.get("precision", "")]
    for name in float_only:
        with pytest.raises(SceneError, match=r"\[quality\] precision: .* has no double-precision DE"):
            scene_of(name).edited("quality", "precision", "double")


def continuity_cases():
    for name in fractal_names():
        for param in catalog.fractals()[name].params:
            if param.type == "float" and param.min is not None and param.max is not None:
                for edge, inward in ((param.min, 1.0), (param.max, -1.0)):
                    yield pytest.param(name, param.key, edge, inward * 1e-4 * (param.max - param.min),
                                       id=f"{name}-{param.key}-{edge:g}")


@pytest.mark.parametrize("name, key, edge, step", list(continuity_cases()))
def test_image_at_a_parameter_edge_is_continuous_with_just_inside(renderer, name, key, edge, step):
    scene = bare(scene_of(name))
    at_edge = renderer.render(scene.edited("params", key, edge), W, H)
    inside = renderer.render(scene.edited("params", key, edge + step), W, H)
    assert np.abs(at_edge.color - inside.color).mean() < 0.01
    assert (at_edge.hit != inside.hit).mean() < 0.02
