"""`fractalview bench explorer`: scripted explorer sessions, replayed in real time through the explorer's own
Viewer (progressive scheduler, programs, GL view, effect-cost timing) on an offscreen framebuffer, with no
window. Writes docs/explorer-bench.md, .csv and a plot of frame time across the sessions (.png).

Why headless: the window's frame log mixes the fractal with the panel, the swap and whatever the X server
does; this measures the part the explorer can change, with the code the window runs (viewer.py), and it
runs where there is no display. Each frame is what app.py does less input, the panel and the swap: the
scripted change (a camera move, a slider value), viewer.draw, view.present into the offscreen "screen",
then ctx.finish, timed with perf_counter around the whole; perf_counter also drives the scheduler's
`now`, and the budget the scheduler gets follows the window's rule (the frame budget less the measured
overhead, at least 40% of it), so what the scheduler decides here is what it would decide in the window.

One session per scene, from a fresh Renderer and Viewer (as a launch: its programs are compiled in the
session), in phases: open, fly toward the surface, orbit, drag a parameter, toggle an effect, open the
next scene. After each change the session waits for convergence, then goes on drawing while the
explorer times the effect costs, then pauses a little in the window's idle frames (in which the Viewer
compiles the programs one effect toggle away): those idle frames are measured too, apart.
"""

from __future__ import annotations

import math
import os
import re
import statistics
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

import moderngl
import numpy as np

from ..compose.shader_build import structure_key
from ..explorer.camera_controller import CameraController, Movement
from ..explorer.progressive import CONVERGED
from ..explorer.progressive import MOVING as MOVING_STATE
from ..explorer.settings import from_environment
from ..explorer.surface import closest_approach, distance_function
from ..explorer.viewer import Stats, Viewer
from ..library import catalog
from ..library.paths import scenes_dir
from ..model.scene import Scene, SceneError
from ..model.scene_io import load_scene
from ..rendering.renderer import Renderer
from . import explorer_silhouette as silhouette
from .csv_table import write_csv
from .timing import machine_description

DEFAULTS = from_environment({})  # the explorer's defaults, not this shell's FRACTALVIEW_* overrides
BUDGET_S, SAMPLES = DEFAULTS.budget_s, DEFAULTS.samples

# The shipped scenes replayed by default: all of them (less the animated ones) take about 15 minutes on
# 2 llvmpipe cores, so a subset that covers each kind: a classic fractal, an IFS, a hybrid, objects.
SUBSET = ("mandelbulb", "menger", "hybrid_mandelbox_mandelbulb", "menger_and_sphere")
MOVE_S = 3.0  # each scripted motion
CONVERGE_S = 60.0  # longest wait for convergence after a change
IDLE_S = 15.0  # longest wait for the effect-cost timing after convergence
PAUSE_S = 2.5  # then a user's pause, in the window's idle frames (the programs a toggle away compile)
IDLE_WAIT_S = 0.25  # how long the window waits for input before an idle frame (app.py)
ORBIT_PX = 6.0  # mouse motion per frame while orbiting, pixels
SWEEP = 0.1  # share of a parameter's range the drag sweeps to, and back
TOGGLED = ("fog", "glow", "ao", "soft_shadows")  # the first a scene lacks is switched on
BLANK = 3.0  # a converged picture with a luminance spread below this (8-bit) is taken for blank

CAPTURE_AT = (0.25, 0.5, 0.75)  # shares of a motion at which the preview is read back (silhouette IoU)
MOVING, SETTLING, IDLE = "moving", "settling", "idle"  # what a frame belonged to
PHASES = ("open", "fly", "orbit", "drag", "toggle", "next")
PARTS = ("sessions", "iou", "window", "flip", "idle")  # what `bench explorer --only` can name (explorer_report.py)


@dataclass(frozen=True)
class Frame:
    t: float  # seconds since the session began, at the frame's end
    seconds: float  # the whole frame
    render: float  # viewer.draw's draws
    jobs: int
    state: str  # the scheduler's phase after the frame
    resolution: tuple[int, int]
    part: str  # MOVING, SETTLING or IDLE
    compiled: int  # programs compiled during the frame
    passes: int  # complete full-resolution passes in the accumulation after the frame
    first: str = ""  # why it is a program's first draw: "compile", or the first to a target, "preview",
    #                  "tile" or "scratch" (llvmpipe JITs a program again for each: the 8-bit preview, the
    #                  blended float accumulation, the float scratch that effect costs are timed in)

    @property
    def drew(self) -> bool:
        return self.render > 0.0


@dataclass
class Phase:
    scene: str
    name: str
    what: str  # the change made, in words
    start: float  # session time the phase began
    still: float = math.nan  # session time the change was complete: the motion stopped (else = start)
    frames: list[Frame] = field(default_factory=list)
    first_frame: float = math.nan  # seconds from `still` to the end of the first frame that drew
    first_frame_ms: float = math.nan  # that frame's own time (open, toggle, next: the compile)
    full_pass: float = math.nan  # seconds from `still` to the first complete full-resolution pass
    converged: float = math.nan  # seconds from `still` to convergence
    first_kind: str = ""  # Frame.first of the first frame that drew
    contrast: float = math.nan  # luminance spread of the converged picture
    costs: dict = field(default_factory=dict)  # the effect costs the panel would show after it
    silhouettes: list = field(default_factory=list)  # explorer_silhouette.score of previews drawn while moving


class Session:
    """One scene's scripted session: a fresh Renderer and Viewer on an offscreen screen of the window's size."""

    def __init__(self, ctx: moderngl.Context, size: tuple[int, int], budget_s: float = BUDGET_S,
                 samples: int = SAMPLES, move_s: float = MOVE_S, converge_s: float = CONVERGE_S,
                 idle_s: float = IDLE_S, pause_s: float = PAUSE_S, silhouettes: bool = True):
        self.ctx, self.size, self.budget_s, self.samples = ctx, size, budget_s, samples
        self.captures: list | None = [] if silhouettes else None  # previews read back while moving
        self.move_s, self.converge_s, self.idle_s, self.pause_s = move_s, converge_s, idle_s, pause_s
        self._drawn: set[tuple] = set()  # (structure, target) drawn so far in the session
        self.screen = ctx.framebuffer(color_attachments=[ctx.texture(size, 4)])
        self.phases: list[Phase] = []
        self.begin = self.last = time.perf_counter()
        self.renderer = self.viewer = None
        self.overhead = Stats()  # the window's own smoothing of frame and draw times

    # --- frames --------------------------------------------------------------------------------------

    def frame(self, scene_for: Callable[[float], Scene], part: str) -> Scene:
        """One frame as the window runs it: the scripted change for this frame's dt, the fractal's draws
        within the budget, the picture composed into the screen; returns the scene drawn."""
        t0 = time.perf_counter()
        dt, self.last = t0 - self.last, t0
        scene = scene_for(dt)
        viewer = self.viewer
        viewer.scheduler.budget_s = self.overhead.draw_budget(self.budget_s)
        compiled = self.renderer.compilations
        spent, jobs = viewer.draw(t0, self.size, scene, self.samples)
        viewer.view.present(self.size)
        self.ctx.finish()
        end = time.perf_counter()
        self.overhead.update(end - t0, spent)
        if viewer.problem:
            raise RuntimeError(f"{self.phases[-1].scene}: {viewer.problem}")
        status = viewer.scheduler.status
        compiled = self.renderer.compilations - compiled
        first = ["compile"] if compiled else []
        key = structure_key(scene)
        targets = ["preview" if status.phase == MOVING_STATE else "tile"] if jobs else []
        if status.phase == CONVERGED and scene.effects:  # the effect costs are timed from the first such frame
            targets.append("scratch")
        for target in targets:
            if (key, target) not in self._drawn:
                self._drawn.add((key, target))
                first.append(target)
        self.phases[-1].frames.append(Frame(end - self.begin, end - t0, spent, jobs, status.phase,
                                            tuple(status.resolution), part, compiled,
                                            viewer.scheduler.accumulated, "+".join(first)))
        return scene

    def _phase(self, label: str, name: str, what: str) -> Phase:
        now = time.perf_counter() - self.begin
        phase = Phase(label, name, what, now, still=now)  # a motion moves `still` to where it stops
        self.phases.append(phase)
        return phase

    def settle(self, scene: Scene) -> None:
        """Frames of the still scene until converged (at most converge_s), then while the effect costs
        are being timed (at most idle_s); the phase's times are counted from its `still`."""
        phase = self.phases[-1]
        deadline = time.perf_counter() + self.converge_s
        while self.viewer.scheduler.phase != CONVERGED and time.perf_counter() < deadline:
            self.frame(lambda dt: scene, SETTLING)
        deadline = time.perf_counter() + self.idle_s
        while self.viewer.effect_costs.measuring and time.perf_counter() < deadline:
            self.frame(lambda dt: scene, IDLE)
        converged = self.viewer.scheduler.phase == CONVERGED
        if converged:  # read before the pause, which draws nothing to the view
            phase.contrast = _contrast(self.screen, self.size)
        deadline = time.perf_counter() + self.pause_s
        while time.perf_counter() < deadline:
            time.sleep(IDLE_WAIT_S)
            self.frame(lambda dt: scene, IDLE)
        _times(phase, converged)
        phase.costs = _costs(self.viewer.effect_costs)
        self.last = time.perf_counter()  # the read-back is not the next frame's dt

    def move(self, scene: Scene, change: Callable[[Scene, float, float], Scene]) -> Scene:
        """Frames for move_s seconds, each with change(scene, dt, seconds since the start) drawn."""
        start = time.perf_counter()
        current = [scene]

        def step(dt: float) -> Scene:
            current[0] = change(current[0], dt, time.perf_counter() - start)
            return current[0]

        due = [f * self.move_s for f in CAPTURE_AT] if self.captures is not None else []
        while time.perf_counter() - start < self.move_s:
            drawn = self.frame(step, MOVING)
            if due and time.perf_counter() - start >= due[0] and self._capture(drawn):
                due.pop(0)
        self.phases[-1].still = time.perf_counter() - self.begin
        return current[0]

    def _capture(self, scene: Scene) -> bool:
        """Read back the preview this frame drew, if it drew one (scored after the session)."""
        view, frame = self.viewer.view, self.phases[-1].frames[-1]
        if not (frame.jobs and frame.state == MOVING_STATE and view.previewing):
            return False
        self.captures.append((self.phases[-1], silhouette.Capture(
            self.phases[-1].name, scene, self.viewer.draft(scene), view.preview_size, self.size,
            silhouette.read_preview(view))))
        self.last = time.perf_counter()  # the read-back is not the next frame's dt
        return True

    def score_silhouettes(self) -> None:
        """Each captured preview's IoUs into its phase (after the script: the references take seconds)."""
        for phase, capture in self.captures or []:
            got = silhouette.score(self.ctx, self.viewer.view, self.viewer.programs.get(capture.scene),
                                   self.renderer, capture)
            phase.silhouettes.append({k: v for k, v in got.items() if not isinstance(v, np.ndarray)})

    # --- the script ----------------------------------------------------------------------------------

    def run(self, path: Path, next_path: Path) -> list[Phase]:
        label = path.stem
        self._phase(label, "open", "a fresh Renderer and Viewer, the scene's own view")
        self.renderer = Renderer(self.ctx)
        self.viewer = Viewer(self.ctx, self.renderer, self.budget_s, screen=self.screen)
        home = load_scene(path)
        self.settle(home)

        controller = CameraController(lambda p: math.nan)
        _follow(controller, home)
        self._phase(label, "fly", f"forward for {self.move_s:g} s at speed {controller.speed:g}")
        flown = self.move(home, lambda s, dt, t: _camera(s, controller.move(s.camera, Movement(forward=1.0), dt)))
        self.settle(flown)

        self._phase(label, "orbit", f"back home, target picked, {ORBIT_PX:g} px per frame")
        start = _camera(home, controller.pick_target(home.camera))
        orbited = self.move(start, lambda s, dt, t: _camera(s, controller.orbit(s.camera, ORBIT_PX, 0.0,
                                                                                  self.size[1])))
        self.settle(orbited)

        section, param, base = _first_float(orbited)
        peak = _sweep_to(param, base)
        self._phase(label, "drag", f"{section} {param.key} {base:g} -> {peak:g} -> {base:g}")
        swept = self.move(orbited, lambda s, dt, t: orbited.edited(
            section, param.key, base + (peak - base) * math.sin(math.pi * min(1.0, t / self.move_s))))
        swept = swept.edited(section, param.key, base)  # let go where it began
        self.settle(swept)

        effect, on, toggled = _toggle(swept)
        self._phase(label, "toggle", f"{effect} {'on' if on else 'off'}")
        self.frame(lambda dt: toggled, SETTLING)
        self.settle(toggled)

        self._phase(label, "next", f"open {next_path.stem}")
        following = load_scene(next_path)
        self.frame(lambda dt: following, SETTLING)
        self.settle(following)
        return self.phases

    def close(self) -> None:
        if self.viewer is not None:
            self.viewer.view.resize((1, 1))  # gives back its window-sized buffers (GLView has no release)
            # Mesa leaves GL_INVALID_OPERATION behind when a bound framebuffer is released: bind one the
            # renderer keeps for good before the screen goes
            self.viewer.renderer.target(1, 1).use()
        self.screen.color_attachments[0].release()
        self.screen.release()


def session(ctx: moderngl.Context, path: Path, next_path: Path, size: tuple[int, int], **options) -> list[Phase]:
    """One scene's phases, the next scene opened last (Session's options: budget_s, samples, move_s,
    converge_s, idle_s, pause_s)."""
    replay = Session(ctx, size, **options)
    try:
        phases = replay.run(path, next_path)
        replay.score_silhouettes()
        return phases
    finally:
        replay.close()


# --- the scripted changes -----------------------------------------------------------------------------

def _follow(controller: CameraController, scene: Scene) -> None:
    """As app.py does for the scene shown: its reference DE for the speeds, and its closest approach."""
    controller.distance = distance_function(scene)
    controller.min_distance = closest_approach(scene)


def _camera(scene: Scene, camera: dict) -> Scene:
    changed = {k: camera[k] for k in ("position", "target") if tuple(camera[k]) != tuple(scene.camera[k])}
    if not changed:
        return scene
    try:
        return scene.with_camera(**changed)
    except SceneError:  # past the camera's range: stays, as in the window
        return scene


def _first_float(scene: Scene):
    """(section, Param, value) of the first float parameter: the fractal's, else the first object's that has one."""
    if scene.fractal is not None:
        units = [("params", catalog.fractals()[scene.fractal], scene.params)]
    else:
        units = [(section, catalog.fractals()[o.name] if o.kind == "fractal" else catalog.nodes("shape")[o.name],
                  o.params) for section, o in _leaves(scene.objects, "objects")]
    for section, unit, values in units:
        for param in unit.params:
            if param.type == "float" and param.uniform is not None:
                return section, param, float(values[param.key])
    raise SceneError(f"{scene.label}: no float parameter to drag")


def _leaves(objects, where: str):
    for i, o in enumerate(objects):
        if o.kind == "group":
            yield from _leaves(o.objects, f"{where}[{i}].objects")
        else:
            yield f"{where}[{i}].params", o


def _sweep_to(param, base: float) -> float:
    """SWEEP of the range away from `base`, towards the side with more room."""
    span = param.max - param.min
    up = param.max - base >= base - param.min
    return min(param.max, base + SWEEP * span) if up else max(param.min, base - SWEEP * span)


def _toggle(scene: Scene) -> tuple[str, bool, Scene]:
    """(effect, switched on, the scene): the first of TOGGLED the scene lacks on, else its first effect off."""
    for name in TOGGLED:
        if name not in scene.effects:
            try:
                return name, True, scene.with_effect(name, True)
            except SceneError:  # excluded by an effect the scene has
                continue
    name = next(iter(scene.effects))
    return name, False, scene.with_effect(name, False)


# --- what a phase measured ----------------------------------------------------------------------------

def _times(phase: Phase, converged: bool) -> None:
    after = [f for f in phase.frames if f.part != MOVING]
    drew = next((f for f in after if f.drew), None)
    if drew is not None:
        phase.first_frame, phase.first_frame_ms = drew.t - phase.still, 1000.0 * drew.seconds
        phase.first_kind = drew.first
    full = next((f for f in after if f.passes >= 1), None)
    if full is not None:
        phase.full_pass = full.t - phase.still
    done = next((f for f in after if f.state == CONVERGED), None)
    if converged and done is not None:
        phase.converged = done.t - phase.still


def _costs(costs) -> dict[str, str]:
    """The effect costs as the panel says them (EffectCosts.shown where it has it)."""
    shown = getattr(costs, "shown", None)
    return {name: shown(name) if shown else f"{value:.1f} ms" for name, value in sorted(costs.costs_ms.items())}


def _contrast(screen: moderngl.Framebuffer, size: tuple[int, int]) -> float:
    """Spread of the picture's luminance: a black (or any flat) frame log would also be fast."""
    rgb = np.frombuffer(screen.read(viewport=(0, 0, *size), components=3), np.uint8).reshape(-1, 3)
    return float(np.std(rgb.astype(np.float32) @ np.array([0.2126, 0.7152, 0.0722], np.float32)))


def _percentile(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else math.nan


def summary(phase: Phase, budget_s: float = BUDGET_S) -> dict:
    """A phase's row: frames per second and preview size while moving, frame times of the frames that drew
    (less new programs' first draws and the idle effect-cost timing, both given apart), stalls."""
    active = [f for f in phase.frames if f.drew and f.part != IDLE]
    plain = [1000.0 * f.seconds for f in active if not f.first]
    moving = [f for f in phase.frames if f.part == MOVING]
    previews = sorted((f.resolution for f in moving if f.drew), key=lambda r: r[0] * r[1])
    new = [1000.0 * f.seconds for f in phase.frames if f.first]
    idle = [1000.0 * f.seconds for f in phase.frames if f.part == IDLE and f.drew and not f.first]
    stall_ms = 2000.0 * budget_s
    r = lambda v, n=1: round(v, n) if math.isfinite(v) else ""  # noqa: E731
    return {
        "scene": phase.scene, "phase": phase.name, "what": phase.what,
        "frames": len([f for f in phase.frames if f.drew]),
        "moving_frames": len(moving),
        "moving_fps": r(len(moving) / sum(f.seconds for f in moving)) if moving else "",
        "preview_median": f"{previews[len(previews) // 2][0]}x{previews[len(previews) // 2][1]}" if previews else "",
        "preview_min": f"{previews[0][0]}x{previews[0][1]}" if previews else "",
        "iou_sampled": r(silhouette.median(s["iou_sampled"] for s in phase.silhouettes), 3),
        "iou_coverage": r(silhouette.median(s["iou_coverage"] for s in phase.silhouettes), 3),
        "iou_frames": len(phase.silhouettes),
        "p50_ms": r(_percentile(plain, 50)), "p90_ms": r(_percentile(plain, 90)),
        "p99_ms": r(_percentile(plain, 99)), "max_ms": r(max(plain, default=math.nan)),
        "first_frame_s": r(phase.first_frame, 2), "first_frame_ms": r(phase.first_frame_ms),
        "first_frame_kind": phase.first_kind,
        "full_pass_s": r(phase.full_pass, 2), "converged_s": r(phase.converged, 2),
        "stalls": sum(1 for v in plain if v > stall_ms),
        "new_program_frames": len(new), "new_program_max_ms": r(max(new, default=math.nan)),
        "idle_frames": len(idle), "idle_max_ms": r(max(idle, default=math.nan)),
        "idle_stalls": sum(1 for v in idle if v > stall_ms),
        "effect_costs": "; ".join(f"{k} {v}" for k, v in phase.costs.items()),
        "contrast": r(phase.contrast),
    }


# --- the run ------------------------------------------------------------------------------------------

def scene_paths(names: Sequence[str] | None = None) -> list[Path]:
    """The shipped scenes to replay: `names`, else SUBSET; "all" for every scene but the animated ones."""
    if names == ("all",) or names == ["all"]:
        return [p for p in sorted(scenes_dir().glob("*.toml")) if not p.stem.startswith("anim_")]
    return [scenes_dir() / f"{name}.toml" for name in (names or SUBSET)]


def measure(width: int, height: int, runs: int = 1, names: Sequence[str] | None = None,
            **options) -> list[list[Phase]]:
    """Every scene's session, in rounds; each session opens the next scene in the list as its last phase."""
    from ..rendering.context import headless_context

    ctx = headless_context()
    paths = scene_paths(names)
    rounds = []
    for round_ in range(runs):
        phases = []
        for i, path in enumerate(paths):
            done = session(ctx, path, paths[(i + 1) % len(paths)], (width, height), **options)
            phases += done
            for p in done:
                row = summary(p, options.get("budget_s", BUDGET_S))
                print(f"  {round_ + 1}/{runs} {p.scene:<28} {p.name:<6} fps {row['moving_fps'] or '-':>5} "
                      f"preview {row['preview_median'] or '-':>9}  p50/p90/max {row['p50_ms']}/{row['p90_ms']}/"
                      f"{row['max_ms']} ms  first {row['first_frame_s']} s  full {row['full_pass_s']} s  "
                      f"converged {row['converged_s']} s  stalls {row['stalls']}  new {row['new_program_frames']}"
                      f"  idle max {row['idle_max_ms']} ms"
                      + (f"  IoU {row['iou_sampled']}/{row['iou_coverage']}" if row["iou_frames"] else ""), flush=True)
        rounds.append(phases)
    return rounds


def put_section(path: Path, name: str, body: str) -> None:
    """`body` as the part `name` of the report at `path`, in place of the one there (else at the end), so
    that a part run alone leaves the others' sections as they were."""
    block = f"<!-- part: {name} -->\n{body.rstrip()}\n<!-- /part: {name} -->\n"
    text = path.read_text() if path.exists() else ""
    pattern = re.compile(rf"<!-- part: {name} -->\n.*?<!-- /part: {name} -->\n", re.S)
    text = pattern.sub(lambda m: block, text) if pattern.search(text) else text.rstrip("\n") + "\n\n" + block
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text.lstrip("\n"))


def _sections(path: Path) -> str:
    """The parts' sections of the report at `path`, kept when the sessions' report is written anew."""
    text = path.read_text() if path.exists() else ""
    return "".join(m.group(0) for m in re.finditer(r"<!-- part: (\w+) -->\n.*?<!-- /part: \1 -->\n", text, re.S))


def _sessions(out: Path, width: int, height: int, runs: int, scenes, silhouettes: bool, cache: str) -> int:
    """Replay the sessions, write explorer-bench.md, .csv and .png into `out`."""
    from .. import default_renderer
    from ..rendering import context

    private = context._headless is None  # Mesa reads its cache's place when the context is made
    before = os.environ.get("MESA_SHADER_CACHE_DIR")
    if private:  # so that a rerun starts as cold as the first run, not from what the last run compiled
        os.environ["MESA_SHADER_CACHE_DIR"] = cache
    load = _loadavg()
    began = time.perf_counter()
    print(f"explorer benchmark at {width}x{height}, budget {BUDGET_S * 1000:g} ms, {SAMPLES} samples, "
          f"{runs} round{'s' if runs != 1 else ''}")
    rounds = measure(width, height, runs, scenes, silhouettes=silhouettes)
    wall = time.perf_counter() - began
    load_after = _loadavg()
    machine = machine_description(default_renderer())
    if private:
        os.environ.pop("MESA_SHADER_CACHE_DIR")
        if before is not None:
            os.environ["MESA_SHADER_CACHE_DIR"] = before
    cache_note = ("a fresh private Mesa shader cache for the run (MESA_SHADER_CACHE_DIR)" if private else
                  "the process's Mesa shader cache (its GL context was made before the run)")
    blank = write(rounds, out, (width, height), f"{machine}. Load average (1, 5, 15 min) {load} at the start, "
                  f"{load_after} at the end; {wall:.0f} s in all; {cache_note}")
    print(f"wrote {out / 'explorer-bench.md'}, .csv and .png in {wall:.0f} s")
    if blank:
        print(f"fractalview: the converged picture is blank in: {', '.join(blank)}")
        return 1
    return 0


def write(rounds: list[list[Phase]], out: Path, size: tuple[int, int], machine: str) -> list[str]:
    """explorer-bench.csv (every round), .md (the median of the rounds) and .png (the first round) into
    `out`; returns the phases whose converged picture was blank."""
    rows = [dict(round=k + 1, **summary(p)) for k, phases in enumerate(rounds) for p in phases]
    out.mkdir(parents=True, exist_ok=True)
    write_csv(rows, out / "explorer-bench.csv")
    _plot(rounds[0], out / "explorer-bench.png", size)
    kept = _sections(out / "explorer-bench.md")
    (out / "explorer-bench.md").write_text(_report(rows, machine, size, len(rounds)) + ("\n" + kept if kept else ""))
    return [f"{r['scene']} {r['phase']}" for r in rows if r["contrast"] != "" and r["contrast"] < BLANK]


def _loadavg() -> str:
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return " ".join(f"{v:.2f}" for v in os.getloadavg())


# --- the report ---------------------------------------------------------------------------------------

def _median_rows(rows: list[dict]) -> list[dict]:
    """One row per scene and phase: the median of each number over the rounds."""
    grouped: dict[tuple, list[dict]] = {}
    for row in rows:
        grouped.setdefault((row["scene"], row["phase"]), []).append(row)
    merged = []
    for group in grouped.values():
        row = dict(group[0])
        for key, value in row.items():
            numbers = [g[key] for g in group if isinstance(g[key], (int, float)) and not isinstance(g[key], bool)]
            if isinstance(value, (int, float)) and key != "round" and numbers:
                row[key] = round(statistics.median(numbers), 3 if key.startswith("iou") else 2)
        merged.append(row)
    return merged


def _num(value) -> float:
    return float(value) if isinstance(value, (int, float)) else math.nan


def _targets(rows: list[dict]) -> list[str]:
    def of(phase):
        return [r for r in rows if r["phase"] == phase]

    def seconds(r, key):
        return f"{r[key]} s" if r[key] != "" else "not in time"

    fly = of("fly")
    small = [r for r in fly if r["preview_median"] and
             any(v < least for v, least in zip(map(int, r["preview_median"].split("x")), (480, 270)))]
    lines = [
        "- **Flying: at least 24 frames/s, previews at least 480x270.** "
        + "; ".join(f"{r['scene']} {r['moving_fps']} fps at {r['preview_median']}" for r in fly)
        + f". Worst {min((_num(r['moving_fps']) for r in fly), default=math.nan):g} fps; {len(small)} of "
        f"{len(fly)} scenes' median preview is below 480x270. The scheduler sizes the preview to fill the budget, "
        f"so with the default {BUDGET_S * 1000:g} ms budget a frame takes about {BUDGET_S * 1000:g} ms, "
        f"{1 / BUDGET_S:.0f} frames/s, by design: 24 frames/s needs a budget of at most {1000 / 24:.0f} ms, and "
        "480x270 within it pixels about that much cheaper.",
        "- **A close view (where 3 s of flying lands) converged in at most 4 s.** "
        + "; ".join(f"{r['scene']} {seconds(r, 'converged_s')}" for r in fly) + ".",
        "- **The default view converged in at most 1.2 s** (open: from a fresh Renderer and Viewer). "
        + "; ".join(f"{r['scene']} {seconds(r, 'converged_s')}" for r in of("open"))
        + ". At the default distance after orbiting: "
        + "; ".join(f"{r['scene']} {seconds(r, 'converged_s')}" for r in of("orbit")) + ".",
    ]
    stalls = sum(r["stalls"] for r in rows)
    idle = sum(r["idle_stalls"] for r in rows)
    new = [_num(r["new_program_max_ms"]) for r in rows if r["new_program_frames"]]
    lines.append(f"- **No frame over twice the budget except a new program's first draw.** {stalls} such "
                 f"frames in the phases (moving and settling) and {idle} in the idle frames after convergence "
                 f"(effect costs, precompiling); the first draws of a program, given apart, took up to "
                 f"{max(new, default=math.nan):.0f} ms.")
    lines.append("- **An effect toggle shows within 0.3 s.** "
                 + "; ".join(f"{r['scene']} {r['first_frame_s']} s ({r['first_frame_ms']} ms frame, "
                             f"{r['first_frame_kind'] or 'nothing new'})" for r in of("toggle")) + ".")
    return lines


def _report(rows, machine: str, size, runs: int) -> str:
    table = _median_rows(rows)
    budget = BUDGET_S * 1000
    lines = [
        "# The explorer, replayed: frame times and convergence",
        "",
        f"Scripted sessions through the explorer's own Viewer (src/fractalview/explorer/viewer.py: the progressive "
        f"scheduler, the programs, the GL view, the effect-cost timing, the precompiling) on an offscreen "
        f"framebuffer of {size[0]}x{size[1]}, with the explorer's defaults: a {budget:g} ms frame budget and "
        f"{SAMPLES} samples when still.",
        "",
        f"Machine: {machine}; {runs} round{'s' if runs != 1 else ''}"
        f"{' (the table gives the median of the rounds, the CSV every round)' if runs > 1 else ''}.",
        "",
        "## How it is measured",
        "",
        "In real time: `time.perf_counter()` is the scheduler's `now` and gives each frame's dt. A frame is the "
        "window's frame less input, the imgui panel and the swap: the scripted change, `viewer.draw`, "
        "`view.present` into the offscreen screen, `ctx.finish()`, all inside the timing. The scheduler's budget "
        "follows app.py: the frame budget less the smoothed overhead (frame less draws), at least 40% of it.",
        "",
        "Each scene's session starts from a fresh Renderer and Viewer (its programs compile in the session, as "
        "at launch), then:",
        "",
        "1. **open**: the scene's own view, timed from before the Renderer is made;",
        f"2. **fly**: {MOVE_S:g} s forward (CameraController.move with a forward Movement and the frame's dt, at "
        "the explorer's default speed, with the scene's reference DE and closest approach), then still;",
        f"3. **orbit**: back to the scene's view, the orbit target picked on the surface ahead (as the O key "
        f"does), {MOVE_S:g} s of orbiting at {ORBIT_PX:g} px of mouse motion per frame, then still;",
        f"4. **drag**: {MOVE_S:g} s sweeping the fractal's (or first object's) first float parameter "
        f"{SWEEP:.0%} of its range away and back (Scene.edited each frame), then still;",
        "5. **toggle**: one effect switched on (the first of " + ", ".join(TOGGLED) + " the scene lacks);",
        "6. **next**: the next scene of the list opened in the same Viewer.",
        "",
        f"After each change the session draws until converged (at most {CONVERGE_S:g} s), then on while the "
        f"explorer times the effect costs (at most {IDLE_S:g} s), then pauses {PAUSE_S:g} s in the window's idle "
        f"frames (one every {IDLE_WAIT_S:g} s, as app.py waits for input), in which the Viewer compiles the "
        "programs one effect toggle away.",
        "",
        "Mesa's shader cache keeps what llvmpipe compiled across launches. With a fresh one for the run, the "
        "first scene's *open* and every *next* but the last meet a program this machine has never compiled; "
        "the other *open* phases find it cached by the previous session's *next* (a relaunch).",
        "",
        "Columns: *fps* and *preview* (median, and smallest) over the frames of the motion; frame times p50, "
        "p90, p99 and max over the phase's frames that drew (moving and settling), less the first draws of a "
        "program, which are given apart (*first draws*: their count and the longest): a frame that compiled "
        "one, or that drew a program for the first time to a target (llvmpipe compiles a program again for "
        "each: the 8-bit preview, the blended float accumulation, the float scratch the effect costs are "
        "timed in); *idle*: the longest of the idle frames after convergence that drew, less first draws, and "
        "how many went over twice the budget (blank: none drew, e.g. the effect costs of that very scene "
        "were known already); *first*: seconds from "
        "the change (open: from before the Renderer) to the end of the first frame that drew, that frame's ms, "
        "and what was new in it; *full*: to the first complete full-resolution pass; *conv*: to convergence, "
        f"both counted from the moment the change was complete; *stalls*: frames over twice the budget "
        f"({2 * budget:g} ms), first draws apart. Frames that drew nothing (the explorer spins while it waits "
        "0.12 s for the view to settle) are left out of the frame times.",
        "",
        "*IoU*: the silhouette of the preview the Viewer drew while moving, against the true picture's, at "
        f"{len(CAPTURE_AT)} frames of the motion ({', '.join(f'{c:.0%}' for c in CAPTURE_AT)} of it; the median): "
        "*sampled* against the hit mask of one sample at the preview's own pixel centres at the true threshold "
        "(Renderer.render at the preview's size, footprint_height the area's: the preview is a sparse sampling "
        "of the true picture, so 1.0 is right), *coverage* against the full-size hit mask reduced to the "
        "preview's size by coverage (a preview pixel covered where half its block is hit: how well the coarse "
        "picture shows the shape at its resolution; detail finer than its pixels lowers it). "
        "src/fractalview/bench/explorer_silhouette.py; every shipped scene, still, below.",
        "",
        "| scene | phase | what | fps | preview (min) | IoU sampled / coverage | p50 / p90 / p99 / max ms | first s (ms, new) | full s "
        "| conv s | stalls | first draws (max ms) | idle max ms (stalls) | effect costs shown |",
        "|---|---|---|---:|---|---|---|---|---:|---:|---:|---:|---:|---|",
    ]
    for r in table:
        preview = f"{r['preview_median']} ({r['preview_min']})" if r["preview_median"] else ""
        new = f"{r['new_program_frames']} ({r['new_program_max_ms']})" if r["new_program_frames"] else "0"
        idle = f"{r['idle_max_ms']} ({r['idle_stalls']})" if r["idle_frames"] else ""
        first = (f"{r['first_frame_s']} ({r['first_frame_ms']}{', ' + r['first_frame_kind'] if r['first_frame_kind'] else ''})"
                 if r["first_frame_s"] != "" else "")
        times = " / ".join(str(r[k]) for k in ("p50_ms", "p90_ms", "p99_ms", "max_ms")) if r["p50_ms"] != "" else ""
        iou = f"{r['iou_sampled']} / {r['iou_coverage']}" if r["iou_sampled"] != "" else ""
        lines.append(f"| {r['scene']} | {r['phase']} | {r['what']} | {r['moving_fps']} | {preview} | {iou} | {times} | "
                     f"{first} | {r['full_pass_s']} | {r['converged_s']} | {r['stalls']} | {new} | {idle} | "
                     f"{r['effect_costs']} |")
    lines += [
        "",
        "![frame time across the sessions](explorer-bench.png)",
        "",
        "## Against the targets of issue 13",
        "",
        *_targets(table),
        "",
        "## Headless and the window",
        "",
        "The window's frame adds input, the imgui panel (a few hundred GL calls through PyOpenGL), imgui's draw "
        "and the swap to what is timed here: part by part in the real window's section below (`--only window`). "
        "The scheduler counts that as overhead and "
        "gives the fractal that much less of the budget (at least 40% of it), so in the window a frame lasts "
        "about as long as here, but previews have about a third fewer pixels and convergence takes about "
        "budget / (budget - overhead) times as long, where draws dominate. `FRACTALVIEW_FRAME_LOG` writes the "
        "window's own figures per frame (frame_ms, render_ms, phase, resolution) to compare with.",
        "",
        "## Idle",
        "",
        "The last phase runs the real window, converged and left alone, and a hidden one: its CPU share "
        "and frames drawn asleep, in [explorer-idle.md](explorer-idle.md) (`fractalview bench idle` alone).",
        "",
        "Rerun: `fractalview bench explorer` (`--size WxH`, `--runs N`, `--scene NAME` repeatable, or "
        "`--scene all` for every scene but the animated ones; `--only " + ",".join(PARTS) + "` for some parts: "
        "iou runs the sessions too, and each part rewrites only its own section below).",
    ]
    return "\n".join(lines) + "\n"


def _plot(phases: list[Phase], path: Path, size) -> None:
    """Frame time across each scene's session, a panel per scene, the phases shaded and named."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenes = list(dict.fromkeys(p.scene for p in phases))
    fig, axes = plt.subplots(len(scenes), 1, figsize=(13, 2.4 * len(scenes) + 0.9), sharey=True, squeeze=False)
    colours = plt.get_cmap("tab10")
    for row, (ax, scene) in enumerate(zip(axes[:, 0], scenes)):
        mine = [p for p in phases if p.scene == scene]
        t0 = mine[0].start
        ax.set_title(scene, loc="left", fontsize=9, color=colours(row))
        for k, p in enumerate(mine):
            end = mine[k + 1].start if k + 1 < len(mine) else p.frames[-1].t if p.frames else p.start
            ax.axvspan(p.start - t0, end - t0, color=("#ececec", "#ffffff")[k % 2], zorder=0)
            ax.text(p.start - t0 + 0.15, 0.97, p.name, transform=ax.get_xaxis_transform(), va="top", fontsize=8)
            if p.name in ("fly", "orbit", "drag"):
                ax.axvline(p.still - t0, color="0.55", lw=0.7, ls=":")
        frames = [f for p in mine for f in p.frames if f.drew]
        ax.plot([f.t - t0 for f in frames], [1000 * f.seconds for f in frames], lw=0.7, marker=".", ms=2.5,
                color=colours(row))
        idle = [f for f in frames if f.part == IDLE and not f.first]
        ax.plot([f.t - t0 for f in idle], [1000 * f.seconds for f in idle], "o", ms=3, mfc="none", color="0.4")
        new = [f for f in frames if f.first]
        ax.plot([f.t - t0 for f in new], [1000 * f.seconds for f in new], "kx", ms=5)
        ax.axhline(1000 * BUDGET_S, color="green", lw=0.9, ls="--")
        ax.axhline(2000 * BUDGET_S, color="red", lw=0.9, ls="--")
        ax.set_yscale("log")
        ax.set_ylabel("frame ms")
        ax.set_xlim(0, max(f.t - t0 for f in frames) * 1.01 if frames else 1)
    from matplotlib.lines import Line2D

    keys = [Line2D([], [], color=colours(k), marker=".", lw=0.7, label=scene) for k, scene in enumerate(scenes)]
    keys += [Line2D([], [], ls="", marker="o", mfc="none", color="0.4", label="idle: effect costs, precompiling"),
             Line2D([], [], ls="", marker="x", color="k", label="a program's first draw (compile or JIT)"),
             Line2D([], [], color="green", ls="--", label=f"budget {1000 * BUDGET_S:g} ms"),
             Line2D([], [], color="red", ls="--", label=f"twice the budget {2000 * BUDGET_S:g} ms")]
    axes[-1, 0].set_xlabel("seconds into the scene's session (dotted: the motion stops)")
    fig.suptitle(f"Explorer frame time, headless {size[0]}x{size[1]}, frames that drew", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.legend(handles=keys, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.savefig(path, dpi=90)
    plt.close(fig)
