"""The explorer's drawing without its window: each frame, what the progressive scheduler asks for within
the frame budget (previews while the view moves, at the draft quality where that keeps the program;
full-resolution tiles and anti-aliasing passes when still), and in idle frames the effect-cost timing, then the programs one effect toggle away (compiled
and drawn once, so that a toggle does not wait for the compiler and the JIT).

The window (app.py) owns one and puts its picture on the screen under the panel; `fractalview bench
explorer` owns one on an offscreen framebuffer and replays scripted sessions through it, so the
benchmark times the very code the window runs.
"""

from __future__ import annotations

import dataclasses

import math
import time
from dataclasses import dataclass
from typing import Callable

import moderngl

from ..compose.shader_build import ShaderError, structural_defines, structure_key
from ..library import catalog
from ..model.presets import presets, with_preset
from ..model.scene import Scene, SceneError
from ..rendering import cone
from ..rendering.renderer import Renderer
from .effect_costs import EffectCosts
from .gl_view import GLView
from .programs import Programs
from .progressive import Scheduler

DRAFT = "draft"  # the quality preset previews are drawn with while the view moves
# The idle work compiles programs, which blocks a frame for 0.3-1.5 s here and over 10 s with both cores
# busy, so it waits until the user has left the input alone: a click on the panel meets no such frame.
MEASURE_AFTER_S = 1.0  # no input this long (and converged): time the effects' costs
PRECOMPILE_AFTER_S = 2.0  # no input nor change this long (costs measured): compile the neighbours, one a frame


@dataclass
class Stats:
    frame_ms: float = 0.0  # whole frame: input, panel, fractal, present, swap
    render_ms: float = 0.0  # the fractal's draws alone

    @property
    def overhead_s(self) -> float:
        """What a frame costs besides the fractal: the panel, composing, swapping."""
        return max(0.0, self.frame_ms - self.render_ms) / 1000.0

    def update(self, frame_s: float, render_s: float) -> None:
        w = 0.2 if self.frame_ms else 1.0
        self.frame_ms += w * (1000.0 * frame_s - self.frame_ms)
        self.render_ms += w * (1000.0 * render_s - self.render_ms)

    def draw_budget(self, frame_budget_s: float) -> float:
        """What the fractal's draws get of the frame budget: the rest of a frame taken off, keeping at
        least 40% of it (the scheduler's budget_s)."""
        return max(0.4 * frame_budget_s, frame_budget_s - self.overhead_s)


class Viewer:
    def __init__(self, ctx: moderngl.Context, renderer: Renderer, budget_s: float,
                 screen: moderngl.Framebuffer | None = None):
        self.ctx, self.renderer = ctx, renderer
        self.programs = Programs(renderer)
        self.view = GLView(ctx, renderer, screen)
        self.scheduler = Scheduler(budget_s=budget_s)
        self.effect_costs = EffectCosts()
        self.problem = ""  # a draw that failed (declarations and scene out of step after a reload)
        self._drawn = None
        self._draft_of: tuple[Scene, Scene] | None = None
        self._changed_at = -math.inf
        self._warm: set[tuple] = set()  # structures compiled and drawn once (their JIT paid)
        self._all_warm: Scene | None = None  # a scene whose neighbours' programs are all warm

    def draw(self, now: float, size: tuple[int, int], scene: Scene, samples: int,
             sample_scene: Callable[[int], Scene] | None = None,
             measure_effects: bool = True, last_input: float = -math.inf) -> tuple[float, int]:
        """This frame's draws of `scene` at `size` (seconds spent, draws made); sample_scene(k): the scene
        accumulated pass k draws (motion blur), else the scene.
        `last_input`: when the user last touched a key, the pointer or the wheel (the idle work waits)."""
        self.view.resize(size)
        pair = self.programs.get(scene)
        if pair is None:  # nothing has ever compiled: nothing to draw
            return 0.0, 0
        if self.programs.fresh(scene):
            self.scheduler.skip_next()
        preview = self.draft(scene)
        drawn = (drawn_part(scene), id(pair[0]), self.programs.generation)
        if drawn != self._drawn:
            self._changed_at = now
        self.scheduler.begin_frame(now, size, drawn != self._drawn, samples)
        self._drawn = drawn
        spent, jobs = 0.0, 0
        self.problem = ""
        try:
            while (job := self.scheduler.next_job(spent)) is not None:
                t = time.perf_counter()
                self.view.run(job, pair, preview if job.kind == "preview" else
                              sample_scene(job.sample) if sample_scene else scene, shown=scene)
                self.ctx.finish()
                took = time.perf_counter() - t
                self.scheduler.finished(job, took)
                spent += took
                jobs += 1
            if measure_effects and not self.scheduler.busy \
                    and now - last_input >= MEASURE_AFTER_S:
                spent += self._measure_effects(scene, size, spent)
                if not self.effect_costs.measuring and now - max(self._changed_at, last_input) >= PRECOMPILE_AFTER_S:
                    spent += self._precompile_neighbour(scene)
        except (KeyError, moderngl.Error, ShaderError) as exc:  # ShaderError: a pre-pass after a bad edit
            self.problem = f"cannot draw: {exc}"
        return spent, jobs

    def shows(self, scene: Scene, size: tuple[int, int]) -> bool:
        """True when the accumulation holds this scene, converged, at this size (a screenshot can take it)."""
        return (self.scheduler.phase == "converged" and self._drawn is not None and self._drawn[0] == scene
                and size == self.view.size)

    def draft(self, scene: Scene) -> Scene:
        """The scene as previews draw it while moving: with the draft quality preset but the scene's own
        epsilon (its hit threshold: 4 footprints would swell every surface), when that keeps the same
        program (a preset that changed a compile-time option would cost a compile mid-move)."""
        if self._draft_of is not None and self._draft_of[0] is scene:
            return self._draft_of[1]
        draft = scene
        if DRAFT in presets():
            try:  # the hit threshold stays the scene's: the preview's surfaces are where the picture's are
                candidate = with_preset(scene, DRAFT).edited("quality", "epsilon", scene.quality["epsilon"])
            except SceneError:
                candidate = scene
            if structural_defines(candidate) == structural_defines(scene) and \
                    cone.passes(candidate) == cone.passes(scene):  # the same program, passes and all
                draft = candidate
        self._draft_of = (scene, draft)
        return draft

    @property
    def drafting(self) -> bool:
        """True when previews are drawn at the draft quality."""
        return self._draft_of is not None and self._draft_of[1] is not self._draft_of[0]

    def idle_work_due(self, scene: Scene, size: tuple[int, int], last_input: float,
                      measure_effects: bool = True) -> float | None:
        """When draw() would next do idle work for this scene if nothing changes (the window sleeps until
        then), or None when none is left: effect costs known, neighbours compiled. None while the
        scheduler is busy too: the window draws anyway, and this is asked again when it converges."""
        if not measure_effects or self.scheduler.busy or self.programs.error:
            return None
        if self.effect_costs.due(scene, size):
            return last_input + MEASURE_AFTER_S
        if self._all_warm is not scene:  # asked at every wake of a sleeping window: the 10 scenes built once
            if next(self._cold_neighbours(scene), None) is not None:
                return max(self._changed_at, last_input) + PRECOMPILE_AFTER_S
            self._all_warm = scene  # warm programs stay warm
        return None

    def _cold_neighbours(self, scene: Scene):
        """The scene with each effect toggled, as far as it is allowed, whose program is not warm yet."""
        for name in catalog.effects():
            try:
                neighbour = scene.with_effect(name, name not in scene.effects)
            except SceneError:  # excluded by an effect the scene has
                continue
            if structure_key(neighbour) not in self._warm:
                yield neighbour

    def _precompile_neighbour(self, scene: Scene) -> float:
        """In an idle frame, compile one of the scene's neighbours (each effect toggled) and draw a pixel
        with it into each kind of target, so that the JIT is paid before the user toggles that effect: a
        toggle then shows at once. Programs stay cached for the session (Renderer keeps them by source).
        With Mesa's cache cold such a frame takes 250-500 ms here, so it waits for 2 s of idleness."""
        self._warm.add(structure_key(scene))
        neighbour = next(self._cold_neighbours(scene), None)
        if neighbour is None:
            return 0.0
        self._warm.add(structure_key(neighbour))
        t = time.perf_counter()
        try:
            pair = self.renderer.program(neighbour, passes=cone.passes(neighbour))
        except ShaderError:
            return time.perf_counter() - t
        self.view.warm(pair, neighbour)
        self.ctx.finish()
        return time.perf_counter() - t

    def _measure_effects(self, scene: Scene, size: tuple[int, int], spent: float) -> float:
        """Time effect-cost tiles with what this frame's budget has left (at least one draw)."""
        if self.programs.error:  # a broken shader would be timed as nothing
            return 0.0
        cost = self.scheduler.cost
        used = 0.0
        while (m := self.effect_costs.next(scene, size, int(self.scheduler.budget_s / max(cost.per_pixel, 1e-12)),
                                           self.scheduler.tile_side())) is not None:
            if used > 0.0 and spent + used + cost.high * m.pixels > self.scheduler.budget_s:
                break
            try:
                pair = self.renderer.program(m.scene, passes=cone.passes(m.scene))
            except ShaderError:  # (cannot happen for a scene that compiled, less one effect)
                self.effect_costs.record(m, math.nan)
                continue
            t = time.perf_counter()
            self.view.draw_scratch(pair, m.scene, size, m.region)
            self.ctx.finish()
            took = time.perf_counter() - t
            self.effect_costs.record(m, took)
            used += took
        return used


def drawn_part(scene: Scene) -> Scene:
    """What of a scene the picture depends on: all of it but the animation's table (a key set at the
    value shown changes the table, not the picture), unless a shutter accumulates other times."""
    animation = scene.animation
    if animation is None or animation.shutter > 0:
        return scene
    return dataclasses.replace(scene, animation=None)
