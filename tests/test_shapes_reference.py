"""The analytic shapes (shaders/shapes/) and their float64 references, with no GL: declarations, and the
references' distances against a brute-force distance to a dense sampling of each surface.

The surface is sampled by Newton steps onto the zero set of the reference's DE (p - d g / |g|^2, g a
central-difference gradient), from random points and then by descent along the surface towards each
query point. Every sample is checked to lie on the zero set, so each brute-force distance is a true
distance to some surface point: never below the exact distance, and close to it after the descent.
Membership (the sign) is checked against each module's inside(), written independently of de().
"""

from __future__ import annotations

import functools
import importlib
import re
from pathlib import Path

import numpy as np
import pytest

from fractalview.library.declarations import parse_unit
from fractalview.library.paths import shaders_dir
from fractalview.reference import shapes as shapes_package
from conftest import RecordingParams, glsl_globals

SHAPES = shaders_dir() / "shapes"
REFERENCES = Path(shapes_package.__file__).parent


def shape_names() -> list[str]:
    return sorted(path.stem for path in SHAPES.glob("*.glsl"))


def reference_names() -> list[str]:
    return sorted(path.stem for path in REFERENCES.glob("*.py") if not path.stem.startswith("_"))


@functools.cache
def unit(name: str):
    text = (SHAPES / f"{name}.glsl").read_text()
    return parse_unit(text, "shape", name, f"shapes/{name}.glsl")


def module(name: str):
    return importlib.import_module(f"{shapes_package.__name__}.{name}")


# --- declarations ---------------------------------------------------------------------------------------

def test_every_shape_file_has_a_reference_and_every_reference_a_shape_file():
    assert shape_names(), "no shapes found in shaders/shapes/"
    assert shape_names() == reference_names()


@pytest.mark.parametrize("name", shape_names())
def test_header_is_read_and_matches_the_reference(name):
    first = (SHAPES / f"{name}.glsl").read_text().splitlines()[0]
    assert first.startswith("// @shape "), f"shapes/{name}.glsl must open with its // @shape header"
    u = unit(name)
    assert u.kind == "shape" and u.help, "parse_unit read no @shape header"
    text = (SHAPES / f"{name}.glsl").read_text()
    assert parse_unit(text, "fractal", name, f"shapes/{name}.glsl").help == "", "a header is read for its kind only"
    assert u.attrs.get("exact") in ("true", "false")
    ref = module(name)
    assert isinstance(ref.EXACT, bool) and ref.EXACT == (u.attrs["exact"] == "true")
    for function in ("de", "bound", "inside"):
        assert callable(getattr(ref, function, None)), f"reference.shapes.{name} lacks {function}()"


@pytest.mark.parametrize("name", shape_names())
def test_params_are_declared_with_ranges_and_help(name):
    u = unit(name)
    assert u.params, f"{name} declares no parameters"
    for p in u.params:
        assert p.uniform == f"{name}_{p.key}", "a shape's parameters are uniforms, not @options"
        assert p.type in ("float", "int", "bool", "vec3") and p.help and p.group
        if p.type != "bool":
            assert p.min is not None and p.max is not None, f"{p.key} needs min= and max= to stay valid"




@pytest.mark.parametrize("name", shape_names())
def test_every_global_name_carries_the_prefix(name):
    """The builder renames NAME_ per instance, so every global must start with it."""
    text = (SHAPES / f"{name}.glsl").read_text()
    names = glsl_globals(text)
    assert f"{name}_bound" in names and f"{name}_de" in names
    assert [n for n in names if not n.startswith(f"{name}_")] == []
    assert re.search(rf"^float {name}_bound\(\s*\)", text, re.M)
    assert re.search(rf"^float {name}_de\(\s*vec3 \w+\s*\)", text, re.M)
    assert not re.search(r"^\s*(?:struct|in|out)\s", text, re.M)


@pytest.mark.parametrize("name", shape_names())
def test_reference_reads_every_declared_param(name):
    params = RecordingParams(unit(name).defaults())
    module(name).de(np.zeros((4, 3)), params)
    assert params.read == set(params), f"de() ignores {sorted(set(params) - params.read)}"


# --- parameter cases: the defaults, the corners of the declared ranges, random draws ---------------------

def _draw(p, rng, corner: str | None):
    if p.type == "bool":
        return bool(rng.integers(2)) if corner is None else corner == "max"
    if p.type == "vec3":
        if corner is None:
            return tuple(float(v) for v in rng.uniform(p.min, p.max, 3))
        return (p.min,) * 3 if corner == "min" else (p.max,) * 3
    value = rng.uniform(p.min, p.max) if corner is None else (p.min if corner == "min" else p.max)
    return int(round(value)) if p.type == "int" else float(value)


CASES = ["defaults", "min", "max", "corners-1", "corners-2", "random-1", "random-2"]


@functools.cache
def params_of(name: str, case: str) -> dict:
    u = unit(name)
    if case == "defaults":
        return u.defaults()
    rng = np.random.default_rng([sum(map(ord, name)), CASES.index(case)])
    values = {}
    for p in u.params:
        if case in ("min", "max"):
            corner = case
        elif case.startswith("corners"):
            corner = ("min", "max")[rng.integers(2)]
        else:
            corner = None
        values[p.key] = p.check(_draw(p, rng, corner))
    return values


def all_cases(bounded: bool = False):
    """Every shape with every parameter case; only those with a bound (not the plane) if `bounded`."""
    names = [n for n in shape_names() if not bounded or module(n).bound(unit(n).defaults()) >= 0]
    return [pytest.param(name, case, id=f"{name}-{case}") for name in names for case in CASES]


# --- sampling the surface ---------------------------------------------------------------------------------

class Shape:
    """One shape with one parameter table: its DE, a scale, and points on its surface."""

    def __init__(self, name: str, params: dict):
        self.ref, self.params = module(name), params
        self.radius = float(self.ref.bound(params))
        self.scale = self.radius if self.radius > 0 else 1.0
        self.rng = np.random.default_rng(7)
        if self.radius > 0:
            self.centre, half = np.zeros(3), 1.25 * self.radius
        else:  # unbounded: sample around the surface point nearest the origin
            self.centre, half = self.project(np.zeros((1, 3)))[0], 3.0
        start = self.centre + self.rng.uniform(-half, half, (3000, 3))
        self.samples = self.on_surface(self.project(start))

    def de(self, p):
        return self.ref.de(p, self.params)

    def gradient(self, p, d=None):
        # The step stays below the distance, so the taps see one piece of the surface (sharp edges).
        d = self.de(p) if d is None else d
        h = np.clip(0.25 * np.abs(d), 1e-9 * self.scale, 1e-7 * self.scale)[:, None]
        return np.stack([(self.de(p + h * e) - self.de(p - h * e)) / (2 * h[:, 0]) for e in np.eye(3)], axis=1)

    def project(self, p, steps=6):
        for _ in range(steps):
            d = self.de(p)
            g = self.gradient(p, d)
            p = p - (d / np.maximum(np.einsum("ij,ij->i", g, g), 1e-12))[:, None] * g
        return p

    def on_surface(self, p):
        return p[np.abs(self.de(p)) <= 1e-9 * self.scale]

    def distance(self, queries):
        """Brute force: the nearest sample, refined by descent along the surface from the closest few."""
        diff = queries[:, None, :] - self.samples[None, :, :]
        coarse = np.einsum("qsk,qsk->qs", diff, diff)
        best = np.sqrt(coarse.min(axis=1))
        # Candidates: the 4 nearest samples, and the Newton foot of the query itself.
        near = np.argsort(coarse, axis=1)[:, :4]
        s = np.concatenate([self.samples[near].reshape(-1, 3), queries])
        owner = np.concatenate([np.repeat(np.arange(len(queries)), 4), np.arange(len(queries))])
        s = self.project(s)
        for _ in range(8):
            d = self.de(s)
            ok = np.abs(d) <= 1e-9 * self.scale
            np.minimum.at(best, owner[ok], np.linalg.norm(queries[owner] - s, axis=1)[ok])
            g = self.gradient(s, d)
            n = g / np.maximum(np.linalg.norm(g, axis=1), 1e-12)[:, None]
            t = queries[owner] - s
            s = self.project(s + 0.5 * (t - np.einsum("ij,ij->i", t, n)[:, None] * n), steps=2)
        return best

    @functools.cached_property
    def checked(self):
        """Query points, their DE and their brute-force distance to the surface."""
        q = self.queries()
        return q, self.de(q), self.distance(q)

    def queries(self):
        """Points around the shape, inside it at depths from tiny to deep, and just off its surface."""
        rng = self.rng
        reach = 1.5 * self.radius if self.radius > 0 else 1.0
        around = self.centre + rng.uniform(-reach, reach, (80, 3))
        base = self.samples[rng.integers(len(self.samples), size=120)]
        normal = self.gradient(base)
        depth = self.scale * 10.0 ** rng.uniform(-4, -0.3, 120)
        depth[80:] *= rng.choice([-1.0, 1.0], 40) * 1e-2
        return np.concatenate([around, base - depth[:, None] * normal])


@functools.cache
def shape(name: str, case: str) -> Shape:
    return Shape(name, params_of(name, case))


# --- the properties ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("name, case", all_cases())
def test_de_is_a_lower_bound_negative_inside(name, case):
    s = shape(name, case)
    assert len(s.samples) >= 1000, "the surface sampling failed"
    q, de, brute = s.checked
    tol = 1e-7 * s.scale
    worst = np.argmax(np.abs(de) - brute)
    assert (np.abs(de) <= brute + tol).all(), \
        f"|de| = {abs(de[worst]):.6g} beyond the surface {brute[worst]:.6g} away, at {q[worst]}"
    clear = np.abs(de) > 1e-9 * s.scale
    inside = s.ref.inside(q, s.params)
    assert inside[clear].any() and (~inside[clear]).any(), "the queries should fall on both sides"
    assert ((de < 0) == inside)[clear].all(), f"sign differs from inside() at {q[clear & ((de < 0) != inside)][:3]}"


@pytest.mark.parametrize("name, case", all_cases())
def test_exact_shapes_give_the_distance(name, case):
    s = shape(name, case)
    if not s.ref.EXACT:
        pytest.skip(f"{name} is declared a lower bound only")
    q, de, brute = s.checked
    error = np.abs(np.abs(de) - brute)
    worst = np.argmax(error)
    assert error.max() <= 1e-6 * s.scale, \
        f"|de| = {abs(de[worst]):.6g} but the surface is {brute[worst]:.6g} away, at {q[worst]}"


@pytest.mark.parametrize("name, case", all_cases())
def test_de_is_1_lipschitz(name, case):
    s = shape(name, case)
    rng = np.random.default_rng(3)
    p = np.concatenate([s.checked[0], s.samples[:200]])
    step = rng.normal(size=p.shape)
    step *= (s.scale * 10.0 ** rng.uniform(-4, 0, len(p)) / np.linalg.norm(step, axis=1))[:, None]
    change = np.abs(s.de(p + step) - s.de(p))
    assert (change <= np.linalg.norm(step, axis=1) + 1e-9 * s.scale).all()


@pytest.mark.parametrize("name, case", all_cases(bounded=True))
def test_bound_holds_the_surface(name, case):
    """(Not for the unbounded shapes, whose bound is negative: test_unbounded_shapes_say_so.)"""
    s = shape(name, case)
    assert np.linalg.norm(s.samples, axis=1).max() <= s.radius * (1 + 1e-9)
    # and it is not far too large: some surface point reaches near it
    assert np.linalg.norm(s.samples, axis=1).max() >= 0.9 * s.radius


@pytest.mark.parametrize("name", [n for n in shape_names() if module(n).bound(unit(n).defaults()) < 0])
def test_unbounded_shapes_say_so(name):
    for case in CASES:
        assert shape(name, case).radius < 0
