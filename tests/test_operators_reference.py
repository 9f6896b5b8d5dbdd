"""The node files of scenes of objects (shaders/operators, shaders/deform, shaders/domain) against their
float64 references, with no GL: pairing, declarations, and the declared Lipschitz and lower-bound
factors measured by brute force on exact distances of spheres and boxes.

The true distance to a combined, deformed or repeated surface is measured on a dense sampling of its
zero set: random lines, uniform in direction and offset (so by Crofton's formula their crossings are
uniform over the surface), each bisected at every sign change. A sampled distance can only exceed
the true one (by about h^2 / 8d for a sample spacing h), so the measured factors are, if anything,
slightly low; the lower-bound assertions cannot fail for want of samples. Each test prints what it
measured (pytest -s shows it).
"""

from __future__ import annotations

import importlib
from pathlib import Path

import numpy as np
import pytest

from fractalview.library.declarations import parse_unit
from fractalview.library.paths import shaders_dir
from conftest import RecordingParams, glsl_globals

KINDS = {"operators": "operator", "deform": "deform", "domain": "domain"}
REFERENCE = "fractalview.reference"


def node_files(folder: str) -> list[str]:
    return sorted(path.stem for path in (shaders_dir() / folder).glob("*.glsl"))


def reference_modules(folder: str) -> list[str]:
    package = importlib.import_module(f"{REFERENCE}.{folder}")
    return sorted(p.stem for p in Path(package.__file__).parent.glob("*.py") if not p.stem.startswith("_"))


def unit(folder: str, name: str):
    path = f"{folder}/{name}.glsl"
    return parse_unit((shaders_dir() / path).read_text(), KINDS[folder], name, path)


def module(folder: str, name: str):
    return importlib.import_module(f"{REFERENCE}.{folder}.{name}")


def params(folder: str, name: str, **values):
    """The file's defaults, with `values` for the keys it declares."""
    u = unit(folder, name)
    merged = u.defaults()
    merged.update({k: v for k, v in values.items() if k in merged})
    return merged


NODES = [(folder, name) for folder in KINDS for name in node_files(folder)]
OPERATORS = node_files("operators")
DEFORMS = node_files("deform")


# --- exact distances of the test objects ------------------------------------------------------------

def sphere(centre, radius):
    c = np.asarray(centre, np.float64)
    return lambda p: np.linalg.norm(p - c, axis=1) - radius


def box(centre, half):
    c, b = np.asarray(centre, np.float64), np.asarray(half, np.float64)

    def de(p):
        q = np.abs(p - c) - b
        return np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)
    return de


def sphere_bound(centre, radius):
    return float(np.linalg.norm(centre)) + radius


def box_bound(centre, half):
    return float(np.linalg.norm(centre) + np.linalg.norm(half))


# --- brute force ---------------------------------------------------------------------------------------

def zero_set(f, radius, rng, lines=16000, steps=240):
    """Points of f's zero set inside the ball of `radius`, about uniform over the surface."""
    found = []
    for chunk in np.array_split(np.arange(lines), 8):
        n = len(chunk)
        u = rng.normal(size=(n, 3))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        v = rng.normal(size=(n, 3))
        v -= (v * u).sum(axis=1, keepdims=True) * u
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        w = np.cross(u, v)
        rho, phi = radius * np.sqrt(rng.uniform(size=n)), rng.uniform(0, 2 * np.pi, n)
        origin = (rho * np.cos(phi))[:, None] * v + (rho * np.sin(phi))[:, None] * w
        half = np.sqrt(radius**2 - rho**2)
        t = np.linspace(-1.0, 1.0, steps)[None, :] * half[:, None]
        points = origin[:, None, :] + t[..., None] * u[:, None, :]
        values = f(points.reshape(-1, 3)).reshape(n, steps)
        line, step = np.nonzero(np.sign(values[:, :-1]) * np.sign(values[:, 1:]) < 0)
        lo, hi = t[line, step], t[line, step + 1]
        o, d = origin[line], u[line]
        f_lo = f(o + lo[:, None] * d)
        for _ in range(48):
            mid = 0.5 * (lo + hi)
            f_mid = f(o + mid[:, None] * d)
            same = np.sign(f_mid) == np.sign(f_lo)
            lo, f_lo = np.where(same, mid, lo), np.where(same, f_mid, f_lo)
            hi = np.where(same, hi, mid)
        found.append(o + (0.5 * (lo + hi))[:, None] * d)
    return np.concatenate(found)


def nearest_distance(queries, surface):
    s2 = (surface**2).sum(axis=1)
    out = np.empty(len(queries))
    for i in range(0, len(queries), 128):
        q = queries[i:i + 128]
        d2 = (q**2).sum(axis=1)[:, None] + s2[None, :] - 2.0 * q @ surface.T
        nearest = surface[np.argmin(d2, axis=1)]
        out[i:i + 128] = np.linalg.norm(q - nearest, axis=1)
    return out


def ball_points(radius, count, rng):
    p = rng.normal(size=(count, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    return p * radius * rng.uniform(size=(count, 1)) ** (1 / 3)


def needed_factor(f, radius, rng, queries=1500, near=0.02):
    """max |f(p)| / distance(p, zero set of f) over points of the ball not within `near` of the set:
    the factor f must be divided by to be a lower bound there."""
    surface = zero_set(f, radius, rng)
    p = ball_points(radius, queries * 3, rng)
    p = p[np.abs(f(p)) > near][:queries]
    return float((np.abs(f(p)) / nearest_distance(p, surface)).max()), surface


def slope(f, radius, rng, pairs=200_000):
    """Largest |f(p) - f(q)| / |p - q| over random pairs in the ball, |p - q| from 1e-4 to 1."""
    p = ball_points(radius, pairs, rng)
    d = rng.normal(size=(pairs, 3))
    d *= (10.0 ** rng.uniform(-4, 0, (pairs, 1))) / np.linalg.norm(d, axis=1, keepdims=True)
    q = p + d
    keep = np.linalg.norm(q, axis=1) <= radius
    p, q = p[keep], q[keep]
    return float((np.abs(f(p) - f(q)) / np.linalg.norm(p - q, axis=1)).max())


# --- every file, every kind ---------------------------------------------------------------------------

@pytest.mark.parametrize("folder", KINDS)
def test_each_file_has_a_reference_and_each_reference_a_file(folder):
    assert node_files(folder), f"no files in shaders/{folder}"
    assert node_files(folder) == reference_modules(folder)


@pytest.mark.parametrize("folder,name", NODES)
def test_every_declared_parameter_is_read_by_the_reference(folder, name):
    ref, u = module(folder, name), unit(folder, name)
    values = RecordingParams(u.defaults())
    points = np.random.default_rng(0).uniform(-2, 2, (16, 3))
    if folder == "operators":
        ref.op(points[:, 0], points[:, 1], values)
    elif folder == "deform":
        ref.deform(points, values) if hasattr(ref, "deform") else ref.displace(points, points[:, 0], values)
        ref.lipschitz(1.0, values)
        ref.bound(1.0, values)
    else:
        ref.domain(points, values)
        ref.bound(1.0, values)
    assert {p.key for p in u.params} <= values.read, f"never read: {sorted({p.key for p in u.params} - values.read)}"


@pytest.mark.parametrize("folder,name", NODES)
def test_header_and_global_names(folder, name):
    """The header the builder reads, the functions the contract names, and every global name under
    the file's prefix (the builder renames the prefix per instance)."""
    u, ref = unit(folder, name), module(folder, name)
    text = (shaders_dir() / folder / f"{name}.glsl").read_text()
    assert u.help
    names = glsl_globals(text)
    assert names and all(n.startswith(f"{name}_") for n in names), names
    if folder == "operators":
        assert float(u.attrs["lipschitz"]) == ref.LIPSCHITZ
        assert f"vec2 {name}_op(float a, float b)" in text
    elif folder == "deform":
        kind = u.attrs["kind"]
        assert kind in ("point", "distance")
        assert hasattr(ref, "deform" if kind == "point" else "displace")
        signature = f"vec3 {name}_deform(vec3 p)" if kind == "point" else f"float {name}_displace(vec3 p, float d)"
        assert signature in text
        assert f"float {name}_lipschitz(float radius)" in text and f"float {name}_bound(float radius)" in text
    else:
        assert f"vec3 {name}_domain(vec3 p)" in text and f"float {name}_bound(float radius)" in text


# --- operators -----------------------------------------------------------------------------------------

PAIRS = {
    "two_spheres": ((sphere((0, 0, 0), 1.0), sphere((1.1, 0.2, 0.0), 0.7)), 2.2),
    "sphere_box": ((sphere((0, 0, 0), 1.0), box((0.8, 0.3, 0.1), (0.6, 0.5, 0.7))), 2.4),
}
BLEND = 0.5  # the smooth operators' k in these tests: a wide blend


def combined(name, pair):
    (fa, fb), radius = PAIRS[pair]
    ref, values = module("operators", name), params("operators", name, k=BLEND)
    return (lambda p: ref.op(fa(p), fb(p), values)[0]), radius, ref.LIPSCHITZ


@pytest.mark.parametrize("pair", PAIRS)
@pytest.mark.parametrize("name", OPERATORS)
def test_operator_is_a_lower_bound(name, pair):
    """DE / LIPSCHITZ never exceeds the distance to the combined surface."""
    f, radius, lipschitz = combined(name, pair)
    factor, _ = needed_factor(f, radius, np.random.default_rng(3))
    print(f"\noperator {name} on {pair}: needed factor {factor:.5f}, declared {lipschitz}")
    assert factor <= lipschitz * (1 + 1e-9)


@pytest.mark.parametrize("pair", PAIRS)
@pytest.mark.parametrize("name", OPERATORS)
def test_operator_lipschitz_constant(name, pair):
    f, radius, lipschitz = combined(name, pair)
    measured = slope(f, radius, np.random.default_rng(4))
    print(f"\noperator {name} on {pair}: measured Lipschitz {measured:.5f}, declared {lipschitz}")
    assert measured <= lipschitz * (1 + 1e-9)
    assert measured >= 0.9 * lipschitz  # the declared bound is not slack: spheres have unit gradients


@pytest.mark.parametrize("name", [n for n in OPERATORS if n.startswith("smooth_")])
def test_smooth_operator_at_zero_blend_is_the_sharp_one(name):
    rng = np.random.default_rng(5)
    a, b = rng.uniform(-2, 2, (2, 1000))
    a[:10] = b[:10]  # ties
    smooth = module("operators", name).op(a, b, params("operators", name, k=0.0))
    sharp = module("operators", name.removeprefix("smooth_")).op(a, b, {})
    assert np.array_equal(smooth[0], sharp[0]) and np.array_equal(smooth[1], sharp[1])
    blended = module("operators", name).op(a, b, params("operators", name, k=BLEND))
    assert ((blended[1] >= 0) & (blended[1] <= 1)).all()


# --- deformations --------------------------------------------------------------------------------------

DEFORM_CASES = [
    ("twist", {"rate": 1.0}, "box", ((0, 0, 0), (0.8, 0.3, 1.0))),
    ("twist", {"rate": 2.0}, "sphere", ((0.5, 0.0, 0.2), 0.5)),
    ("bend", {"rate": 0.8}, "box", ((0, 0, 0), (1.0, 0.3, 0.3))),
    ("bend", {"rate": -1.5}, "sphere", ((0.4, 0.0, 0.3), 0.5)),
    ("displace", {"amplitude": 0.1, "frequency": 8.0, "field": "sine"}, "sphere", ((0, 0, 0), 1.0)),
    ("displace", {"amplitude": -0.08, "frequency": 5.0, "field": "sine"}, "box", ((0, 0, 0), (0.7, 0.5, 0.6))),
    ("displace", {"amplitude": 0.1, "frequency": 4.0, "field": "noise"}, "sphere", ((0, 0, 0), 1.0)),
]
CASE_IDS = [f"{n}-{shape}-{'-'.join(str(v) for v in p.values())}" for n, p, shape, _ in DEFORM_CASES]


def deformed(name, values, shape, args):
    ref = module("deform", name)
    f, radius = (sphere(*args), sphere_bound(*args)) if shape == "sphere" else (box(*args), box_bound(*args))
    if hasattr(ref, "deform"):
        return (lambda p: f(ref.deform(p, values))), radius, ref
    return (lambda p: ref.displace(p, f(p), values)), radius, ref


def test_deform_cases_cover_every_file():
    assert {case[0] for case in DEFORM_CASES} == set(DEFORMS)


@pytest.mark.parametrize("name,values,shape,args", DEFORM_CASES, ids=CASE_IDS)
def test_deformed_de_is_a_lower_bound(name, values, shape, args):
    """The deformed DE divided by lipschitz(radius) never exceeds the distance to the deformed surface
    within the deformed bound, and that surface lies inside bound(radius)."""
    values = params("deform", name, **values)
    f, radius, ref = deformed(name, values, shape, args)
    declared, bound = ref.lipschitz(radius, values), ref.bound(radius, values)
    rng = np.random.default_rng(6)
    factor, _ = needed_factor(f, bound, rng)
    measured = slope(f, bound, rng)
    print(f"\ndeform {name} {values} on a {shape}: needed factor {factor:.4f}, measured Lipschitz "
          f"{measured:.4f}, declared {declared:.4f}")
    assert factor <= declared * (1 + 1e-9)
    assert measured <= declared * (1 + 1e-9)
    outer = zero_set(f, 1.5 * bound, rng, lines=4000)
    assert len(outer) and np.linalg.norm(outer, axis=1).max() <= bound + 1e-9


@pytest.mark.parametrize("name", [n for n in DEFORMS if hasattr(module("deform", n), "deform")])
def test_point_deformation_stretch_reaches_its_bound(name):
    """The map itself stretches by up to lipschitz(radius) in the ball: the bound is tight, not slack."""
    values = params("deform", name, rate=1.5)
    ref, radius = module("deform", name), 1.2
    rng = np.random.default_rng(7)
    p = ball_points(radius, 400_000, rng)
    d = rng.normal(size=p.shape)
    d *= 1e-5 / np.linalg.norm(d, axis=1, keepdims=True)
    keep = np.linalg.norm(p + d, axis=1) <= radius
    stretch = np.linalg.norm(ref.deform(p[keep] + d[keep], values) - ref.deform(p[keep], values), axis=1) / 1e-5
    declared = ref.lipschitz(radius, values)
    print(f"\n{name} rate 1.5 in a ball of {radius}: map stretch {stretch.max():.4f}, declared {declared:.4f}")
    assert stretch.max() <= declared * (1 + 1e-6)
    assert stretch.max() >= 0.97 * declared


@pytest.mark.parametrize("field", ["sine", "noise"])
def test_displacement_field_slope(field):
    """|grad g| per unit of frequency stays within the declared slope (1 for sine, 2 sqrt 3 for noise)
    and |g| <= 1, which the bound relies on."""
    ref = module("deform", "displace")
    values = params("deform", "displace", amplitude=1.0, frequency=1.0, field=field)
    g = lambda p: ref.field(p, values)
    rng = np.random.default_rng(8)
    measured = slope(g, 6.0, rng)
    declared = ref.lipschitz(1.0, values) - 1.0
    print(f"\ndisplace field {field}: measured slope {measured:.4f}, declared {declared:.4f}")
    assert measured <= declared
    assert np.abs(g(ball_points(6.0, 100_000, rng))).max() <= 1.0


# --- domain operations ---------------------------------------------------------------------------------

@pytest.mark.parametrize("axes", [(True, False, False), (True, True, True), (False, True, True)])
def test_mirror_keeps_a_lower_bound(axes):
    values = params("domain", "mirror", **dict(zip("xyz", axes)))
    ref = module("domain", "mirror")
    centre, r = (0.4, -0.3, 0.2), 0.6  # crosses the planes: the fold keeps its positive part
    f = lambda p: sphere(centre, r)(ref.domain(p, values))
    radius = ref.bound(sphere_bound(centre, r), values)
    factor, surface = needed_factor(f, radius, np.random.default_rng(9))
    print(f"\nmirror {axes}: needed factor {factor:.4f}, declared 1")
    assert factor <= 1.0 + 1e-9
    assert np.linalg.norm(surface, axis=1).max() <= radius + 1e-9
    for axis in np.nonzero(axes)[0]:  # symmetric across each chosen plane
        flipped = surface.copy()
        flipped[:, axis] *= -1
        assert np.abs(f(flipped)).max() < 1e-9


def lattice_distance(points, centres, r):
    """Exact distance to the surface of the union of disjoint spheres of radius r."""
    best = np.full(len(points), np.inf)
    for c in centres:
        best = np.minimum(best, np.abs(np.linalg.norm(points - c, axis=1) - r))
    return best


@pytest.mark.parametrize("spacing", [(2.0, 2.5, 3.0), (2.0, 0.0, 0.0)])
def test_repeat_keeps_a_lower_bound(spacing):
    """A centred sphere of radius 0.9 repeated at spacings >= 2 x 0.9: the DE against the exact distance
    to all the copies (spacing 0: that axis is not repeated)."""
    ref, values = module("domain", "repeat"), params("domain", "repeat", spacing=spacing)
    r, s = 0.9, np.array(spacing)
    grid = np.stack(np.meshgrid(*[np.arange(-5, 6)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    centres = np.unique(grid * s, axis=0)
    p = np.random.default_rng(10).uniform(-6, 6, (4000, 3))
    de = sphere((0, 0, 0), r)(ref.domain(p, values))
    factor = float((np.abs(de) / lattice_distance(p, centres, r)).max())
    print(f"\nrepeat {spacing}: needed factor {factor:.6f}, declared 1")
    assert factor <= 1.0 + 1e-9
    assert ref.bound(r, values) < 0


def test_repeat_of_an_off_centre_object_is_not_a_lower_bound_as_the_contract_warns():
    """shaders/CONTRACT.md: a copy within its cell is not enough when the object is off-centre; a
    neighbour's copy across the face can be nearer than the own one. So the DE over-reaches here."""
    ref, values = module("domain", "repeat"), params("domain", "repeat", spacing=(2.0, 2.0, 2.0))
    centre, r = np.array([0.85, 0.0, 0.0]), 0.1  # bound 0.95 <= spacing / 2
    p = np.array([[-0.95, 0.0, 0.0]])
    de = sphere(centre, r)(ref.domain(p, values))  # 1.7, from the own copy
    true = np.linalg.norm(p - (centre - [2.0, 0.0, 0.0]), axis=1) - r  # 0.1, the copy across the face
    assert de == pytest.approx([1.7]) and true == pytest.approx([0.1])


@pytest.mark.parametrize("counts,spacing", [((3, 2, 1), (2.0, 2.5, 3.0)), ((1, 4, 5), (1.8, 2.0, 1.9))])
def test_repeat_limited_makes_the_declared_copies(counts, spacing):
    """Exactly count copies per axis, centred on the origin, all inside bound(radius), and the DE a
    lower bound of the distance to them, inside the block and beyond it."""
    ref = module("domain", "repeat_limited")
    values = params("domain", "repeat_limited", spacing=spacing, **dict(zip(["count_x", "count_y", "count_z"], counts)))
    r = 0.9
    rng = np.random.default_rng(11)
    p = rng.uniform(-15, 15, (200_000, 3))
    made = np.unique(np.round(p - ref.domain(p, values), 9), axis=0)
    assert len(made) == np.prod(counts)
    assert np.allclose(made.mean(axis=0), 0.0)
    for axis in range(3):
        assert len(np.unique(made[:, axis])) == counts[axis]
        steps = np.diff(np.unique(made[:, axis]))
        assert np.allclose(steps, spacing[axis])
    assert np.allclose(np.sort(made, axis=0), np.sort(ref.centres(values), axis=0))
    bound = ref.bound(r, values)
    assert (np.linalg.norm(made, axis=1) + r <= bound + 1e-12).all()
    assert np.isclose((np.linalg.norm(made, axis=1) + r).max(), bound)  # and no larger than needed
    q = rng.uniform(-8, 8, (4000, 3))
    de = sphere((0, 0, 0), r)(ref.domain(q, values))
    factor = float((np.abs(de) / lattice_distance(q, made, r)).max())
    print(f"\nrepeat_limited {counts} {spacing}: needed factor {factor:.6f}, declared 1")
    assert factor <= 1.0 + 1e-9
