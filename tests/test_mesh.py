"""The Menger mesh of the surface-against-mesh benchmark is the same sponge, seen from the same camera."""

import numpy as np

from fractalview.bench.mesh import measure_mesh, sponge_cells, sponge_mesh
from fractalview.reference import reference
from conftest import scene_of


def test_cells_are_the_sponge():
    level = 2
    cells = sponge_cells(level)
    assert cells.sum() == 20 ** level
    size = 3 ** level
    centres = (np.argwhere(np.ones_like(cells)) + 0.5) * (2.0 / size) - 1.0
    expected = reference("menger").inside_by_digits(centres, level).reshape(cells.shape)
    assert np.array_equal(cells, expected)


def test_mesh_keeps_exactly_the_visible_faces():
    level = 2
    cells = sponge_cells(level)
    padded = np.pad(cells, 1)
    visible = 0
    for axis in range(3):
        for shift in (-1, 1):
            visible += (padded & ~np.roll(padded, shift, axis=axis)).sum()
    vertices, indices = sponge_mesh(level)
    assert len(vertices) == 4 * visible and len(indices) == 6 * visible
    assert np.abs(vertices[:, :3]).max() == 1.0
    assert np.allclose(np.linalg.norm(vertices[:, 3:], axis=1), 1.0)


def test_mesh_and_ray_marcher_draw_the_same_silhouette(renderer):
    scene = scene_of("menger").edited("params", "iterations", 2)
    w, h = 96, 54
    mesh = measure_mesh(renderer, 2, scene, w, h, runs=1)
    sky = np.array([0.75, 0.8, 0.85])
    covered = np.abs(mesh["picture"] - sky).max(axis=2) > 0.02
    marched = renderer.render(scene.edited("quality", "epsilon", 0.1), w, h).hit  # no epsilon-fat silhouette
    assert (covered == marched).mean() > 0.97
