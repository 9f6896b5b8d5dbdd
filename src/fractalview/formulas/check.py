"""`fractalview check FILE.glsl`: whether a fractal's or a shape's DE is safe to march, and what to fix.

A marcher steps step_factor x DE along a ray; where a step passes the surface the image has a hole. A
user's formula has no Python reference, so the shader's own DE is judged, through the probe pass, at its
defaults and at each parameter's ends (the others at their defaults):

- along rays from START bounds out through points near the set: a fixed-step march (steps of STEP x
  bound) finds where each ray first meets the surface, where the DE turns negative, refined by
  bisection. At points before it, step_factor x DE must not exceed the distance to it along the ray;
  at most TOLERATED of them may. An exact DE passes at any angle; gaps under FLOOR x bound are float32
  noise (tests/surface_samples.py's float_resolution) and are allowed for. The surface is where the DE
  changes sign, not where it falls under a threshold such as 1e-4 x bound: the Mandelbulb's DE drops
  from 7e-4 to 9e-5 of the bound at a seam between escape iterations, where the ray meets no set point
  for 2e-3 of the bound, a lower bound on both sides (its reference says so); judged against such drops
  1.3% of its points "overshoot". The points judged reach out to the ray's origin, past the bound: in a scene
  of objects each object's DE is evaluated wherever the scene's march goes.
- NaN or Inf at the hard points (the origin, the axes from 1e-6 of the bound to the bound, the bound
  sphere), at points inside the bound and along the rays;
- the bound: finite, positive for a fractal (a shape may say unbounded), and no negative DE 1.02 to 2
  bounds out. A bound that fails only at a parameter's end, or by a little, is a warning: it cuts the
  render at the bound sphere, it makes no holes.

Where the Python reference of a shipped fractal has an escape-time `inside` test, its tests judge the
DE against the set itself; the contract has no GLSL hook for one, so these rays judge the DE against its
own surface, and a DE whose zero set is not the set the user means (docs/formula-check.md) passes.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from ..compose.shader_build import ShaderError
from ..library import catalog
from ..library.paths import shaders_dir
from ..model.scene import SceneError

KINDS = {"fractals": "fractal", "shapes": "shape"}  # a formula's folder, and what its file is
LADDER = (1.0, 0.9, 0.75, 0.6, 0.5, 0.4, 0.3, 0.25, 0.2, 0.15, 0.1)  # step factors to suggest, largest first
TOLERATED = 0.005  # share of overshooting points a safe DE may have: the most the shipped fractals'
                   # references allow near the surface (LOWER_BOUND, the Mandelbulb's and Mandelbox's)
STEP, ZERO, FLOOR = 1e-3, 1e-6, 1e-5  # times the bound: the fixed step, a DE that is the surface, float noise
START = 1.5  # rays start on a sphere this many bounds out, aimed at points near the set
SAMPLES_PER_RAY = 32  # judged points before each crossing, at log-uniform gaps from 2 FLOOR to the ray's origin
CHUNK = 250  # fixed steps per probe call: most rays meet the set within a few chunks
BISECTIONS = 16  # halvings of the fixed step at a crossing: 1.5e-8 of the bound, under float32's reach
RAYS = 256
EDGE_SHARE = 2  # each parameter edge gets RAYS / EDGE_SHARE rays
DESCENTS = 6  # rounds of moving the rays' targets towards the set
UNBOUNDED = 2.0  # the radius checked for a shape without a bound (a plane)
INSIDE = 512  # random points in the bound, for NaN
OUTSIDE = 1024  # points 1.02 to 2 bounds out, where the DE must not be negative
FAR = 1.1  # a set past this many bounds is a problem; nearer, a warning (the Mandelbulb at 1 iteration: 1.05)


@dataclass(frozen=True)
class Formula:
    path: Path  # as the user gave it, for the messages
    name: str
    kind: str  # fractal | shape
    text: str

    def line_of(self, pattern: str) -> int | None:
        """The first line matching `pattern` (a regex), counted from 1."""
        m = re.search(pattern, self.text, re.M)
        return self.text.count("\n", 0, m.start()) + 1 if m else None

    def function_line(self, suffix: str) -> int | None:
        """The line declaring NAME_bound(), NAME_de(...)."""
        return self.line_of(rf"^[ \t]*(?:float|real)\s+{self.name}_{suffix}\s*\(")

    def at(self, line: int | None) -> str:
        return f"{self.path}:{line}" if line else str(self.path)

    def declared_step_factor(self) -> tuple[float, int | None]:
        """NAME_step_factor and its line (a shape has none: its DE must be a lower bound as it is, 1)."""
        m = re.search(rf"^[ \t]*const\s+float\s+{self.name}_step_factor\s*=\s*([0-9.]+(?:[eE][+-]?\d+)?)f?\s*;",
                      self.text, re.M)
        if self.kind == "shape" or not m:
            return 1.0, None
        return float(m.group(1)), self.text.count("\n", 0, m.start()) + 1


@dataclass
class Report:
    lines: list[str] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    evaluations: int = 0
    edges: int = 0  # parameter edges checked


# --- which file, under which name -------------------------------------------------------------------------

@contextlib.contextmanager
def catalogued(path: Path) -> Iterator[Formula]:
    """The formula in `path`, known to the catalogue by its stem: as it is, or with its folder's parent
    added to FRACTALVIEW_PATH for the duration (then taken out again)."""
    if not path.is_file():
        raise SceneError(f"check: {path}: no such file")
    if path.suffix != ".glsl":
        raise SceneError(f"check: {path}: expected a .glsl file of fractals/ or shapes/")
    resolved, folder = path.resolve(), path.resolve().parent.name
    if folder not in KINDS:
        raise SceneError(f"check: {path}: a formula sits in a folder named fractals/ or shapes/ (DIR/fractals/"
                         f"{path.stem}.glsl, DIR/shapes/...) for the catalogue to read it; move it there")
    text = path.read_text()
    header = re.search(r"^\s*//\s*@(fractal|shape)\b", text, re.M)
    if header and header.group(1) != KINDS[folder]:
        raise SceneError(f"check: {path}: its header says @{header.group(1)} but it sits in {folder}/")
    previous = os.environ.get("FRACTALVIEW_PATH")
    added = not _is_catalogued(resolved)
    if added:
        os.environ["FRACTALVIEW_PATH"] = os.pathsep.join(filter(None, [previous, str(resolved.parent.parent)]))
        catalog.reload()
    try:
        if not _is_catalogued(resolved):  # a clash of names has raised already; this is a safeguard
            raise SceneError(f"check: {path}: the catalogue does not read it")
        yield Formula(path, path.stem, KINDS[folder], text)
    finally:
        if added:
            if previous is None:
                os.environ.pop("FRACTALVIEW_PATH", None)
            else:
                os.environ["FRACTALVIEW_PATH"] = previous
            catalog.reload()


def _is_catalogued(resolved: Path) -> bool:
    catalog.fractals(), catalog.nodes("shape")  # read: the user's files are listed
    package = {(shaders_dir() / folder).resolve() for folder in KINDS}
    return resolved.parent in package or resolved in catalog._user_files.values()


def scene_for(formula: Formula, params: dict[str, Any] | None = None):
    from ..model.scene import scene_from_dict

    params = params or {}
    if formula.kind == "fractal":
        return scene_from_dict({"fractal": formula.name, "params": params}, "<check>")
    return scene_from_dict({"objects": [{"shape": formula.name, "params": params}]}, "<check>")


def unit_of(formula: Formula):
    return (catalog.fractals() if formula.kind == "fractal" else catalog.nodes("shape"))[formula.name]


# --- points --------------------------------------------------------------------------------------------------

def hard_points(bound: float) -> tuple[np.ndarray, list[str]]:
    """The origin, both halves of each axis from 1e-6 of the bound to the bound, and 64 points of the
    bound sphere: where divisions by |p|, atan2(0, 0) and the like give NaN."""
    points, labels = [np.zeros(3)], ["the origin"]
    for axis, name in enumerate("xyz"):
        for sign in (1.0, -1.0):
            for share in (1e-6, 1e-4, 1e-2, 0.1, 0.5, 1.0):
                p = np.zeros(3)
                p[axis] = sign * share * bound
                points.append(p)
                labels.append(f"the {'+' if sign > 0 else '-'}{name} axis at {share:g} x the bound")
    sphere = bound * fibonacci_sphere(64)
    points += list(sphere)
    labels += [f"the bound sphere at {shown(p)}" for p in sphere]
    return np.array(points), labels


def fibonacci_sphere(count: int) -> np.ndarray:
    """`count` unit vectors spread evenly over the sphere."""
    z = 1.0 - (2.0 * np.arange(count) + 1.0) / count
    phi = np.arange(count) * math.pi * (3.0 - math.sqrt(5.0))
    r = np.sqrt(1.0 - z * z)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def in_ball(rng: np.random.Generator, count: int, radius: float) -> np.ndarray:
    directions = rng.normal(size=(count, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    return directions * radius * rng.uniform(0.0, 1.0, (count, 1)) ** (1 / 3)


def shown(p) -> str:
    return "(" + ", ".join(f"{v:.4g}" for v in p) + ")"


# --- the probes: NaN, the bound -------------------------------------------------------------------------------

class Prober:
    """The renderer's probe pass for one scene, counting the DE evaluations."""

    def __init__(self, renderer, scene, report: Report):
        self.renderer, self.scene, self.report = renderer, scene, report

    def __call__(self, points: np.ndarray) -> np.ndarray:
        if not len(points):
            return np.zeros(0)
        self.report.evaluations += len(points)
        return self.renderer.probe(self.scene, points)[0].astype(np.float64)

    def bound(self) -> float:
        return self.renderer.probe_bound(self.scene)


def non_finite(de: np.ndarray, labels: list[str]) -> str:
    """'NaN at A, B (and N more)' for the points where the DE is NaN or Inf, '' where there are none."""
    said = []
    for what, where in (("NaN", np.isnan(de)), ("Inf", np.isinf(de))):
        at = [labels[i] for i in np.flatnonzero(where)]
        if at:
            more = f" (and {len(at) - 3} more)" if len(at) > 3 else ""
            said.append(f"{what} at {', '.join(at[:3])}{more}")
    return "; ".join(said)


def non_finite_at_hard_points(probe: Prober, reach: float, rng: np.random.Generator) -> str:
    """NaN or Inf at the hard points of a sphere of radius `reach` and at points inside it, or ''."""
    points, labels = hard_points(reach)
    inside = in_ball(rng, INSIDE, reach)
    labels = labels + [f"{shown(p)} inside the bound" for p in inside]
    return non_finite(probe(np.concatenate([points, inside])), labels)


def escapes(probe: Prober, bound: float, rng: np.random.Generator) -> tuple[str, float]:
    """Where the DE is negative 1.02 to 2 bounds out: a message ('' if nowhere) and the farthest such
    radius, in bounds."""
    outside = fibonacci_sphere(OUTSIDE) * bound * rng.uniform(1.02, 2.0, (OUTSIDE, 1))
    radii = np.linalg.norm(outside, axis=1) / bound
    negative = np.flatnonzero(probe(outside) < 0.0)
    if not len(negative):
        return "", 0.0
    i = negative[np.argmax(radii[negative])]
    return (f"the DE is negative at {len(negative)} of {OUTSIDE} points 1.02 to 2 bounds out, as far as "
            f"{shown(outside[i])} ({radii[i]:.3g} x the bound {bound:.4g}): the set reaches beyond the bound "
            "(rays start at it, so renders cut the set there), or the DE's sign is wrong"), float(radii[i])


# --- the rays ------------------------------------------------------------------------------------------------

@dataclass
class Rays:
    ratios: np.ndarray  # per judged point: its DE over its distance to the crossing (plus the float noise)
    points: np.ndarray  # the judged points
    gaps: np.ndarray  # their distances to the crossing
    count: int
    met: int  # rays that met the surface
    bad: str  # NaN/Inf along the rays, or ''

    def share_over(self, factor: float) -> float:
        return float(np.mean(factor * self.ratios > 1.0)) if len(self.ratios) else 0.0

    def safe_factor(self) -> float | None:
        """The largest factor of the ladder at which at most TOLERATED of the points overshoot."""
        return next((f for f in LADDER if self.share_over(f) <= TOLERATED), None)


def near_the_set(probe: Prober, bound: float, count: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """`count` points where the DE is small or negative, and their DEs: the least of many in the bound,
    each then stepped down the DE's gradient by a little more than the DE, while that lowers it (a thin
    set, a tree, is seldom met at random)."""
    points = in_ball(rng, 16 * count, bound)
    de = probe(points)
    best = np.argsort(np.where(np.isfinite(de), de, np.inf))[:count]
    points, de = points[best], np.where(np.isfinite(de[best]), de[best], np.inf)
    offsets = np.concatenate([np.eye(3), -np.eye(3)]) * STEP * bound
    for _ in range(DESCENTS):
        around = probe((points[:, None] + offsets).reshape(-1, 3)).reshape(count, 6)
        gradient = around[:, :3] - around[:, 3:]
        gradient /= np.maximum(np.linalg.norm(gradient, axis=1, keepdims=True), 1e-30)
        moved = points - gradient * (np.maximum(de, 0.0) + STEP * bound)[:, None]
        moved_de = probe(moved)
        better = np.isfinite(moved_de) & (moved_de < de) & (np.linalg.norm(moved, axis=1) < bound)
        points[better], de[better] = moved[better], moved_de[better]
    return points, de


def march_rays(probe: Prober, bound: float, count: int, rng: np.random.Generator) -> Rays:
    """The ray check: rays from START bounds out through points near the set, each marched in fixed steps
    to its first point where the DE turns negative, then judged at points before it."""
    zero, floor = ZERO * bound, FLOOR * bound
    targets, target_de = near_the_set(probe, bound, count, rng)
    origins = fibonacci_sphere(count)[rng.permutation(count)] * START * bound
    directions = targets - origins
    reach = np.linalg.norm(directions, axis=1)
    directions /= reach[:, None]
    b = np.einsum("ij,ij->i", origins, directions)
    root = np.sqrt(np.maximum(b * b - (START * bound) ** 2 + bound * bound, 0.0))
    entry = -b - root
    lo, hi, bad = first_crossings(probe, origins, directions, entry, -b + root, STEP * bound, zero)
    # A ray through a target inside the set meets it by the target, if not at a fixed step (a twig
    # thinner than the step): from the last step before the target.
    through = (target_de < zero) & ~(hi <= reach)
    hi[through] = reach[through]
    lo[through] = entry[through] + STEP * bound * np.floor((reach[through] - entry[through]) / (STEP * bound))
    rows = np.flatnonzero(np.isfinite(lo))
    o, d, a, z = origins[rows], directions[rows], lo[rows], hi[rows]
    for _ in range(BISECTIONS):
        mid = 0.5 * (a + z)
        near = probe(o + d * mid[:, None]) < zero
        a, z = np.where(near, a, mid), np.where(near, mid, z)
    # judged points, each a log-uniform gap before the crossing, up to the ray's origin
    keep = a > 2.0 * floor
    o, d, a = o[keep], d[keep], a[keep]
    gaps = np.exp(rng.uniform(np.log(2.0 * floor), np.log(a)[:, None], (len(a), SAMPLES_PER_RAY)))
    points = (o[:, None] + d[:, None] * (a[:, None] - gaps)[..., None]).reshape(-1, 3)
    points = points.astype(np.float32).astype(np.float64)  # as the probe reads them
    gaps = np.linalg.norm(points - np.repeat(o + d * a[:, None], SAMPLES_PER_RAY, axis=0), axis=1)
    de = probe(points)
    finite = np.isfinite(de)
    bad += list(points[~finite])
    said = f"NaN or Inf at {len(bad)} points along the rays, e.g. {shown(bad[0])}" if bad else ""
    return Rays((de[finite] - zero) / (gaps[finite] + floor), points[finite], gaps[finite], count, len(rows), said)


def first_crossings(probe: Prober, origins: np.ndarray, directions: np.ndarray, entry: np.ndarray,
                    exit_: np.ndarray, step: float, zero: float) -> tuple[np.ndarray, np.ndarray, list]:
    """For each ray, the last fixed step before the DE is first under `zero` and the step where it is
    (NaN where it never is between entry and exit), and the points where the DE is NaN or Inf. The
    march goes CHUNK steps at a time, for the rays still going."""
    lo, hi = np.full(len(origins), np.nan), np.full(len(origins), np.nan)
    bad = []
    pending, k0 = np.arange(len(origins)), 0
    while len(pending):
        t = entry[pending, None] + step * (k0 + np.arange(CHUNK))
        points = origins[pending, None] + directions[pending, None] * t[..., None]
        de = probe(points.reshape(-1, 3)).reshape(t.shape)
        within = t <= exit_[pending, None]
        bad += list(points[~np.isfinite(de) & within])
        below = (de < zero) & within
        met = below.any(axis=1)
        first = k0 + np.argmax(below[met], axis=1)
        rows = pending[met]
        hi[rows] = entry[rows] + step * first
        lo[rows] = np.where(first > 0, entry[rows] + step * (first - 1), 0.0)  # else from the ray's origin
        pending = pending[~met & within[:, -1]]
        k0 += CHUNK
    return lo, hi, bad


# --- the whole check, and what it says --------------------------------------------------------------------------

def check(formula: Formula, renderer, rays: int = RAYS, seed: int = 0) -> Report:
    """Every check of the module on one formula; report.problems is empty where it is safe."""
    report, rng = Report(), np.random.default_rng(seed)
    probe = Prober(renderer, _compiled(formula, renderer, scene_for(formula)), report)
    reach, bad = check_scene(formula, probe, "", report, rng)
    found = [("", None, bad)] if bad else []
    marched = [("", None, march_rays(probe, reach, rays, rng))]
    for param in unit_of(formula).params:
        line = formula.line_of(rf"\b{formula.name}_{param.key}\b.*@param\b|@option\s+{param.key}\b")
        for value in edge_values(param):
            edge = f"with {param.key} = {shown(value) if param.type == 'vec3' else str(value).lower()}"
            edge_probe = Prober(renderer, _compiled(formula, renderer, scene_for(formula, {param.key: value})), report)
            edge_reach, bad = check_scene(formula, edge_probe, edge, report, rng, reach)
            found += [(edge, line, bad)] if bad else []
            marched.append((edge, line, march_rays(edge_probe, edge_reach, edge_rays(rays), rng)))
            report.edges += 1
    found += [(edge, line, rays.bad) for edge, line, rays in marched if rays.bad]
    _non_finite_problems(formula, found, report)
    report.lines.append(f"NaN or Inf: {'found' if found else 'none'} at the hard points (the origin, the axes from "
                        f"1e-6 of the bound to the bound, the bound sphere), {INSIDE} points inside the bound and "
                        f"along the rays, at the defaults and at {report.edges} parameter edges (each parameter at "
                        "its ends, the others at their defaults)")
    judge_rays(formula, marched, report)
    return report


def _non_finite_problems(formula: Formula, found: list[tuple[str, int | None, str]], report: Report) -> None:
    """One problem per finding, naming the first scene that has it (the defaults, or a parameter's line)."""
    scenes: dict[str, list[tuple[str, int | None]]] = {}
    for edge, line, bad in found:
        scenes.setdefault(bad, []).append((edge, line))
    for bad, where in scenes.items():
        (edge, line), more = where[0], len(where) - 1
        also = f" ({'at the defaults and' if not edge else 'and'} at {more} parameter edge{'s' if more > 1 else ''}"\
               f"{'' if not edge else ' more'})" if more else ""
        report.problems.append(f"{formula.at(line)}: {edge + ' ' if edge else ''}the DE is {bad}{also}")


def check_scene(formula: Formula, probe: Prober, edge: str, report: Report, rng: np.random.Generator,
                fallback: float = UNBOUNDED) -> tuple[float, str]:
    """The bound and the set outside it, for the defaults (edge '') or one parameter edge; the radius
    that the rays are to search, and where the DE is NaN or Inf (''). A bound that fails at an edge is a
    warning: it cuts the render at that setting, it makes no holes."""
    bound = probe.bound()
    where, said = f"{formula.at(formula.function_line('bound'))}: ", edge or "at the defaults"
    serious = report.warnings if edge else report.problems
    reach = bound
    if not math.isfinite(bound):
        report.problems.append(f"{where}{formula.name}_bound() is {bound} {said}")
        reach = fallback
    elif bound <= 0.0 and formula.kind == "shape":
        if not edge:
            report.lines.append(f"bound: none (the shape is unbounded); checked within {UNBOUNDED:g} of the origin")
        reach = fallback
    elif bound <= 0.0:
        reach = fallback
        inside = probe(in_ball(rng, INSIDE, reach)) < 0.0
        if not edge or inside.any():  # a set that is empty at an edge (a slice past it) may have no bound
            serious.append(f"{where}{formula.name}_bound() is {bound:g} {said}, but it must be the positive radius "
                           "of a sphere at the origin holding the whole set"
                           + (f" (the DE is negative at {inside.sum()} of {INSIDE} points within {reach:.4g})"
                              if inside.any() else ""))
    else:
        escaped, farthest = escapes(probe, bound, rng)
        if escaped:
            (serious if farthest > FAR else report.warnings).append(f"{where}{edge + ' ' if edge else ''}{escaped}")
        if not edge:
            report.lines.append(f"bound: {bound:.6g}; the DE is " + ("negative" if escaped else "nowhere negative")
                                + f" at {OUTSIDE} points 1.02 to 2 bounds out")
    return reach, non_finite_at_hard_points(probe, reach, rng)


def _compiled(formula: Formula, renderer, scene):
    """The scene, its program compiled. A compile error as one line: the driver's first error in the
    formula's own file (the driver's warnings about the core, and errors that follow from it, left out)."""
    try:
        renderer.probe_bound(scene)
    except ShaderError as exc:
        lines = str(exc).splitlines() or [str(exc)]
        errors = [line for line in lines if "error" in line.lower()] or lines
        own = [line for line in errors if str(formula.path.resolve()) in line] or errors
        more = f" (and {len(errors) - 1} more errors)" if len(errors) > 1 else ""
        raise ShaderError(f"check: {formula.path} does not compile: {own[0]}{more}") from None
    return scene


def edge_values(param) -> list[Any]:
    """The values at a parameter's ends other than its default: min and max, the other choices, the other
    truth value."""
    if param.choices:
        return [c for c in param.choices if c != param.default]
    if param.type == "bool":
        return [not param.default]
    ends = [v for v in (param.min, param.max) if v is not None]
    if param.type == "vec3":
        values = [(float(v),) * 3 for v in ends]
    else:
        values = [int(v) if param.type == "int" else float(v) for v in ends]
    return [v for v in values if v != param.default]


def edge_rays(rays: int) -> int:
    return max(rays // EDGE_SHARE, 16)


def judge_rays(formula: Formula, marched: list[tuple[str, int | None, Rays]], report: Report) -> None:
    """The step factor: at the declared one, no more than TOLERATED of the judged points may overshoot,
    at the defaults and at each parameter edge; the suggestion is the least safe factor of them all."""
    declared, line = formula.declared_step_factor()
    where = formula.at(line) if line else formula.at(formula.function_line("de"))
    if formula.kind == "fractal" and line is None:
        report.warnings.append(f"{formula.path}: cannot read const float {formula.name}_step_factor = NUMBER; "
                               "judged at step factor 1")
    defaults = marched[0][2]
    report.lines.append(f"rays: {defaults.count} from {START:g} bounds out, {defaults.met} met the surface; "
                        f"{len(defaults.ratios)} points before it judged, {2 * FLOOR:g} x the bound from it up to "
                        f"the ray's origin; {edge_rays(defaults.count)} at each parameter edge")
    if not len(defaults.ratios):
        report.problems.append(f"{formula.path}: no ray met the surface (where the DE turns negative) at the "
                               "defaults: the set is empty, thinner than the fixed step, or outside the bound")
        return
    report.lines.append(f"DE / distance to the surface along the ray at the defaults: worst "
                        f"{defaults.ratios.max():.3g}, 99.9th percentile {np.quantile(defaults.ratios, 0.999):.3g}; "
                        f"at the declared step factor {declared:g}, {defaults.share_over(declared):.2%} overshoot")
    judged = [(edge, at, rays) for edge, at, rays in marched if len(rays.ratios)]
    empty = len(marched) - len(judged)
    safe = [(rays.safe_factor() or 0.0, edge) for edge, _, rays in judged]
    least, least_edge = min(safe, key=lambda pair: pair[0])
    shown_least, shown_defaults = (f"{f:g}" if f else f"under {LADDER[-1]:g}" for f in (least, safe[0][0]))
    report.lines.append(f"step factor: declared {declared:g}" + (f" ({where})" if line else " (a shape: 1)")
                        + f"; safe along these rays: {shown_defaults} at the defaults"
                        + (f", {shown_least} over the parameter edges too ({least_edge})" if least_edge else "")
                        + f" (the largest of {', '.join(f'{f:g}' for f in LADDER)} with at most {TOLERATED:.1%} "
                        "of the points overshooting)" + (f"; {empty} edges with no surface to judge" if empty else ""))
    over = [(edge, at, rays) for edge, at, rays in judged if rays.share_over(declared) > TOLERATED]
    if not over:
        if least > declared:
            report.lines.append(f"note: along these rays {least:g} would do too; the declared {declared:g} may "
                                "guard against what rays do not see (say why in the file's header)")
        return
    fix = (f"set it to {shown_least}" if formula.kind == "fractal" else
           f"divide the DE by {1.0 / least if least else max(r.ratios.max() for _, _, r in over):.3g} "
           "(a shape's DE must be a lower bound as it is)")
    also = len(over) - 1
    if over[0][0] == "":  # at the defaults: the edges tell the same story
        over = over[:1]
    for edge, at, rays in over:
        i = int(np.argmax(rays.ratios))
        more = f" (and at {also} of the {len(judged) - 1} parameter edges judged)" if not edge and also else ""
        narrow = f", or narrow the range of {edge.split()[1]} ({formula.at(at)})" if edge and at else ""
        report.problems.append(f"{where}: {edge + ' ' if edge else ''}at step factor {declared:g} the DE overshoots "
                               f"its own surface: {rays.share_over(declared):.1%} of the points before it would step "
                               f"past it, the DE up to {rays.ratios.max():.3g}x the distance along the ray (at "
                               f"{shown(rays.points[i])}, {rays.gaps[i]:.3g} before it){more}; {fix}{narrow}")


def run(argv: list[str]) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="fractalview check", description="Check that a fractal's or a shape's "
                                     "DE is safe to march: no NaN or Inf, a bound that holds, no overshoot at its "
                                     "step factor; and suggest the step factor that is safe.")
    parser.add_argument("file", type=Path, help="FILE.glsl in a folder named fractals/ or shapes/")
    parser.add_argument("--rays", type=int, default=RAYS, help=f"rays for the step factor (default {RAYS})")
    args = parser.parse_args(argv)
    if args.rays < 1:
        raise SceneError(f"check: --rays: expected a positive number, got {args.rays}")
    from .. import default_renderer

    started = time.perf_counter()
    with catalogued(args.file) as formula:
        print(f"checking {formula.path} ({formula.kind} {formula.name})")
        report = check(formula, default_renderer(), rays=args.rays)
    took = time.perf_counter() - started
    for line in report.lines:
        print(f"  {line}")
    print(f"  {report.evaluations} DE evaluations in {took:.1f} s")
    for warning in report.warnings:
        print(f"  warning: {warning}")
    if not report.problems:
        count = len(report.warnings)
        warned = f" ({count} warning{'s' if count > 1 else ''} above)" if count else ""
        print("safe: no NaN or Inf, the bound holds at the defaults, and the DE does not overshoot at its step "
              f"factor{warned}")
        return 0
    print(f"{len(report.problems)} problem{'s' if len(report.problems) > 1 else ''} to fix:")
    for problem in report.problems:
        print(f"  {problem}")
    return 1
