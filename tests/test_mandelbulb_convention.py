"""The Mandelbulb's two conventions for the polar angle of the triplex power: from the z axis (colatitude,
acos(z/r), fractalview's default and Fragmentarium's Mandelbulb.frag) or from the xy plane (latitude,
asin(z/r): Mandelbulber2's "Mandelbulb" and Fragmentarium's AlternateVersion), z^n = r^n (cos n lat cos n phi,
cos n lat sin n phi, sin n lat)."""

import numpy as np

from fractalview.library import catalog
from fractalview.reference import mandelbulb
from conftest import scene_of

# Each inside one bulb (with a 0.01 margin: 200 points around it are inside too) and 0.05 outside the other.
IN_COLATITUDE_ONLY = (-0.92, 0.42, 0.18)
IN_LATITUDE_ONLY = (-0.81, 0.36, 0.5)


def latitude_scene():
    return scene_of("mandelbulb").edited("params", "latitude", True)


def triplex_power(z, n, latitude):
    """z^n as the other programs write it: Mandelbulber2's asin, Fragmentarium's acos (its powN1)."""
    r, phi = np.linalg.norm(z, axis=1), n * np.arctan2(z[:, 1], z[:, 0])
    if latitude:
        lat = n * np.arcsin(z[:, 2] / r)
        return r[:, None] ** n * np.stack([np.cos(lat) * np.cos(phi), np.cos(lat) * np.sin(phi), np.sin(lat)], 1)
    theta = n * np.arccos(z[:, 2] / r)
    return r[:, None] ** n * np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], 1)


def test_each_convention_is_the_formula_of_the_program_it_names():
    z = np.random.default_rng(4).normal(size=(1000, 3))
    for scene, latitude in ((scene_of("mandelbulb"), False), (latitude_scene(), True)):
        params = dict(scene.params)
        expected = triplex_power(z, params["power"], latitude)
        assert np.allclose(mandelbulb.map(z, np.ones(len(z)), params)[0], expected, rtol=1e-9, atol=1e-9)


def test_the_default_is_the_colatitude_so_scenes_are_unchanged():
    declared = {p.key: p.default for p in catalog.fractals()["mandelbulb"].params}
    assert declared["latitude"] is False and scene_of("mandelbulb").params["latitude"] is False


def test_shader_agrees_with_reference_in_latitude(renderer):
    scene = latitude_scene()
    params = dict(scene.params)
    rng = np.random.default_rng(11)
    points = rng.uniform(-1.2, 1.2, (2400, 3)).astype(np.float32).astype(np.float64)
    points = points[~mandelbulb.inside(points, params)][:600]
    expected = mandelbulb.de(points, params)
    tol = mandelbulb.AGREEMENT
    for precision in ("float", "double"):
        shader, _ = renderer.probe(scene.edited("quality", "precision", precision), points)
        error = np.abs(shader - expected)
        assert (error <= tol["atol"] + tol["rtol"] * np.abs(expected)).mean() >= tol["share"], precision
        assert error.max() <= tol["worst_atol"] + tol["rtol"] * np.abs(expected).max(), precision


def test_a_point_inside_one_convention_is_outside_the_other(renderer):
    points = np.array([IN_COLATITUDE_ONLY, IN_LATITUDE_ONLY])
    colatitude, latitude = scene_of("mandelbulb"), latitude_scene()
    assert list(mandelbulb.inside(points, dict(colatitude.params))) == [True, False]
    assert list(mandelbulb.inside(points, dict(latitude.params))) == [False, True]
    de_colatitude, _ = renderer.probe(colatitude, points)
    de_latitude, _ = renderer.probe(latitude, points)
    assert de_colatitude[0] < 0 < 0.03 < de_colatitude[1]  # the DE is negative inside (see the GLSL)
    assert de_latitude[1] < 0 < 0.03 < de_latitude[0]
