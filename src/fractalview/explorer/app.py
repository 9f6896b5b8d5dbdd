"""The window and its main loop: GLFW window, moderngl on its context, the imgui panel over the
fractal, and the loop that sleeps while nothing changes. Each frame: the input and the panel say what
the user asks for as intents (intents.py), reducer.py applies them to the explorer's state (state.py),
and the viewer draws what the progressive scheduler asks for within the frame budget; present, swap.
Nothing here decides what an intent does."""

from __future__ import annotations

import functools
import json
import math
import os
import signal
import time
from pathlib import Path

import sys

import OpenGL

if "OpenGL.GL" not in sys.modules:  # read at the first import of an API: where a test imported one first, too late
    OpenGL.ERROR_CHECKING = False  # imgui's backend calls PyOpenGL a few hundred times a frame

import glfw  # noqa: E402
import moderngl  # noqa: E402
from imgui_bundle import imgui  # noqa: E402
from imgui_bundle.python_backends.glfw_backend import GlfwRenderer  # noqa: E402

from ..model.scene import Scene  # noqa: E402
from ..rendering.context import ContextError  # noqa: E402
from ..rendering.renderer import Renderer  # noqa: E402
from . import (  # noqa: E402
    back_buffer,
    back_out_prompt,
    confirm_dialog,
    gamepad,
    help_overlay,
    hot_reload,
    input,
    popups,
    reducer,
    screenshots,
    status_bar,
    wake,
)
from . import intents as do  # noqa: E402
from .frame_parts import FrameParts  # noqa: E402
from .input import Input, with_pad  # noqa: E402
from .layout import arrange, viewport  # noqa: E402
from .object_pick import object_at  # noqa: E402
from .panel import Panel  # noqa: E402
from .panel_cache import PanelCache  # noqa: E402
from .settings import Settings  # noqa: E402
from .state import ExplorerState  # noqa: E402
from .style import apply_style  # noqa: E402
from .surface import distance_function  # noqa: E402
from .view_report import ViewReport  # noqa: E402
from .viewer import Stats, Viewer, drawn_part  # noqa: E402


STATUS_REFRESH_S = 0.25  # the status bar's numbers, four times a second: readable, and a still bar most frames


class App:
    def __init__(self, scene: Scene, source: str | None, settings: Settings):
        self.settings = settings
        self.state = ExplorerState.opening(scene, source, settings, self._distance)
        self.stats = Stats()
        self.layout = arrange(settings.window, None, False, 0.0)  # each frame's from the window (layout.py)
        self.status_text: status_bar.StatusText | None = None
        self._status_said, self._status_at = None, -math.inf  # what the bar said, and when its numbers were read
        self._compile_shown = False  # this frame said "compiling": the next one compiles
        self._distance_for = None
        self._title = ""
        self.parts = FrameParts()  # the last frame's, for the frame log
        self._frames_drawn = 0
        self._sleeping = False  # the loop waits for events and draws nothing (_asleep)
        self._woken = False  # something wants a frame drawn: the window was uncovered, a file changed
        self._changed_files: list[Path] = []  # seen by the hot reload while asleep, for the next frame
        self._open_window()
        self.panel = Panel(self.ctx)
        self.watcher = hot_reload.ShaderWatcher()

    # --- setting up and tearing down ------------------------------------------------------------------

    def _open_window(self) -> None:
        glfw.ERROR_REPORTING = "ignore"  # a failure becomes one line below, not a Python warning
        if not glfw.init():
            raise ContextError(f"cannot open a window: {_glfw_error()} (`fractalview render` needs no display)")
        glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
        glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
        glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
        glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
        self._title = self.state.title
        self.window = glfw.create_window(*self.settings.window, self._title, None, None)
        if not self.window:
            problem = _glfw_error()
            glfw.terminate()
            raise ContextError(f"cannot open a window with OpenGL 3.3 core: {problem} "
                               "(on Debian: scripts/install-system-deps.sh)")
        glfw.make_context_current(self.window)
        glfw.swap_interval(1)
        self.ctx = moderngl.create_context()
        self.renderer = Renderer(self.ctx)
        self.viewer = Viewer(self.ctx, self.renderer, self.settings.budget_s)
        self.viewer.view.screen_kept = back_buffer.kept_across_swaps(self.ctx, self.window)  # write what changed
        imgui.create_context()
        apply_style()
        imgui.get_io().set_ini_filename(None)
        self.backend = GlfwRenderer(self.window, attach_callbacks=False)
        self.panel_cache = PanelCache(self.ctx, self.backend)  # the panel drawn again only when it changes
        self.input = Input(self.backend)
        self.input.attach(self.window)
        glfw.set_window_refresh_callback(self.window, self._wake)  # uncovered: its picture is gone
        glfw.set_framebuffer_size_callback(self.window, self._wake)

    def _wake(self, *_) -> None:
        self._woken = True

    def close(self) -> None:
        if self.state.jobs.file_render is not None:  # asked about on the way out (reducer: Quit)
            self.state.jobs.file_render.cancel()
        self.ctx.screen.use()
        self.backend.shutdown()
        imgui.destroy_context()
        glfw.destroy_window(self.window)
        glfw.terminate()

    # --- the loop ---------------------------------------------------------------------------------------

    def run(self) -> int:
        previous = signal.signal(signal.SIGTERM, self._on_term)
        log = open(self.settings.frame_log, "a", buffering=1) if self.settings.frame_log else None
        start = last = time.perf_counter()
        try:
            while not self.state.quit:
                if self._asleep():  # nothing to draw: no frame at all until an event or work is due
                    continue
                if self._idle() and not self._idle_work_due(time.perf_counter()):
                    glfw.wait_events_timeout(wake.IDLE_FRAME_S)  # just touched: a frame now and then
                else:
                    glfw.poll_events()
                if glfw.window_should_close(self.window):  # the close button: asked like Ctrl+Q
                    glfw.set_window_should_close(self.window, False)
                    self.apply(do.Quit())
                t0 = time.perf_counter()
                dt, last = t0 - last, t0
                render_s, jobs = self.frame(t0, dt)
                frame_s = time.perf_counter() - t0
                self.stats.update(frame_s, render_s)
                if log:
                    self._log(log, t0 - start, frame_s, render_s, jobs)
        finally:
            if log:
                log.close()
            signal.signal(signal.SIGTERM, previous)
            self.close()
        return 0

    def _on_term(self, signum, frame) -> None:
        self.state.quit = True
        glfw.post_empty_event()

    def _asleep(self) -> bool:
        """True after waiting instead of drawing a frame (ask again); False: draw one. It waits while the
        window is minimised or hidden, and while the view rests (wake.py): converged, untouched, with no
        idle work due and nothing under way."""
        if glfw.get_window_attrib(self.window, glfw.ICONIFIED) or not glfw.get_window_attrib(self.window, glfw.VISIBLE):
            glfw.wait_events_timeout(wake.LOOK_S)  # until shown again: no frame, no idle work
            return not (self.state.quit or glfw.window_should_close(self.window))
        now = time.perf_counter()
        due = self._next_due(now)
        if due is not None and due <= now:
            self._sleeping = False
            return False
        if not self._sleeping:  # an event may have come during the last frame: look before sleeping
            seen = self.input.last_event
            glfw.poll_events()
            if self.input.last_event != seen or self._woken or self.state.quit:
                return False
            self._sleeping = True
            self._write_ui_map(asleep=True)
        pad = gamepad.connected()
        glfw.wait_events_timeout(wake.wait_s(now, due, pad))
        self._changed_files += self.watcher.changed()
        if self._changed_files or (pad and gamepad.touched(self.window)):
            self._woken = True
        if self.state.quit or self._woken or glfw.window_should_close(self.window) or \
                time.perf_counter() - self.input.last_event < wake.AWAKE_AFTER_INPUT_S:
            self._sleeping = False
            return False
        return True

    def _next_due(self, now: float) -> float | None:
        """When the next frame is due while the view rests: now if anything is under way or the user
        touched the input within AWAKE_AFTER_INPUT_S; the idle work's time; None: not before an event."""
        if not self._idle() or self._woken or self.state.jobs.file_render is not None or self.panel.browser.dialogs.busy \
                or now - self.input.last_event < wake.AWAKE_AFTER_INPUT_S:
            return now
        return self._idle_work_at()

    def _idle_work_at(self) -> float | None:
        """When the effect costs or the neighbours' programs are due (Viewer.idle_work_due); None: done."""
        return self.viewer.idle_work_due(self.state.shown, self.area_size, self.input.last_event,
                                         self.settings.idle_work and not self.problems())

    def _idle_work_due(self, now: float) -> bool:
        """Idle work to do now: frame after frame until it is done, not at the idle rate."""
        due = self._idle_work_at()
        return due is not None and due <= now

    def _idle(self) -> bool:
        """Nothing to draw but what an event would bring. Events imgui holds for later frames count: it
        takes a burst (typed text, a click within one slow frame) a key or button change a frame."""
        state = self.state
        measuring = self.effect_costs.measuring and not self.problems()
        queued = imgui.get_current_context().input_events_queue.size() > 0
        return not (queued or self.scheduler.busy or self.view.fading or state.jobs.screenshot or measuring
                    or self.input.held or state.undo.current != state.scene or state.timeline.playing
                    or self._compile_shown or self.panel.browser.thumbnails.waiting)

    def frame(self, now: float, dt: float) -> tuple[float, int]:
        state = self.state
        parts = self.parts = FrameParts(self.ctx.finish if self.settings.frame_log else None)
        self.backend.process_inputs()
        imgui.new_frame()  # first: it decides whether the pointer is over the panel (Input.take)
        popups.close_on_escape_or_outside_click()  # before Input.take: the click that closes one counts
        gathered = with_pad(self.input.take(), gamepad.poll(self.window, dt, self.layout.area.h))
        playing = state.timeline.playing  # since the last frame: it moves on by the wall time that frame took
        for intent in input.intents(gathered, state, dt, self.layout.area.h):
            self.apply(intent)
        reducer.track_camera(state)
        parts.lap("input")
        self.layout = arrange(self.window_size, self.panel.width, not state.panel_visible, status_bar.height())
        report = self.report()
        asked = self.panel.draw(state, report)
        for overlay in (back_out_prompt, help_overlay, confirm_dialog):  # over the panel, shown without it too
            asked += overlay.draw(self.panel.widgets, state, report)
        for intent in asked:
            self.apply(intent)
        if playing:
            state.timeline.advance(state.scene, dt)
            state.timeline.sample(state.scene)  # a flight being recorded takes the view it flew to
        ended = state.jobs.file_render.poll() if state.jobs.file_render is not None else None
        if ended is not None:
            self.apply(do.RenderEnded(*ended))
        changed_files, self._changed_files = self._changed_files + self.watcher.changed(), []
        self._woken = False
        if changed_files:
            self.apply(do.FilesChanged(tuple(changed_files)))
        if state.title != self._title:
            self._title = state.title
            glfw.set_window_title(self.window, self._title)
        parts.lap("panel")
        render_s, jobs = 0.0, 0
        fb = self.framebuffer_size
        if fb[0] > 0 and fb[1] > 0:  # a minimised window has no framebuffer
            self.scheduler.budget_s = self.stats.draw_budget(state.tuning.frame_budget_s)
            x, y, w, h = self.area_viewport
            render_s, jobs = self._draw_fractal(now, (w, h))
            parts.lap("fractal")
            self.view.compose(fb, (x, y))
            parts.lap("present")
        self._draw_status_bar(now)
        imgui.render()  # after the draws, so that the status bar tells what this frame did
        _ = self.ctx.error  # clear anything moderngl left, before PyOpenGL runs
        drawn = fb[0] > 0 and fb[1] > 0
        self.panel_cache.render(imgui.get_draw_data(), fb, self.view if drawn else None, self.ctx.screen)
        parts.lap("imgui")
        glfw.swap_buffers(self.window)
        parts.lap("swap")
        busy = gathered.holding or imgui.is_any_item_active()
        state.undo.settle(state.scene, now, busy)
        self._write_ui_map()
        parts.lap("rest")
        return render_s, jobs

    def apply(self, intent: do.Intent) -> None:
        if isinstance(intent, do.PickAt):  # finding the object renders, and the reducer does no GL
            intent = self._pick(intent)
            if intent is None:
                return
        reducer.apply(self.state, intent, self)

    def _pick(self, click: do.PickAt) -> do.SelectObject | None:
        """The selection a click on the fractal asks for: the object drawn there, None on the sky; no
        intent at all (nothing to say) in a scene of one fractal, with a program that does not compile,
        or off the area. The layout is the last frame's: the one the user clicked on."""
        shown = self.state.shown
        if not shown.objects or self.programs.error:
            return None
        (fw, fh), (ww, wh) = self.framebuffer_size, self.layout.window
        x, y, w, h = self.area_viewport  # framebuffer pixels, y from the bottom: HiDPI counted
        px, py = int(click.x * fw / max(1, ww)) - x, int(click.y * fh / max(1, wh)) - (fh - y - h)
        if not (0 <= px < w and 0 <= py < h):
            return None
        return do.SelectObject(object_at(self.renderer, shown, (w, h), (px, py)))

    def report(self) -> ViewReport:
        """What the panel shows of the window and the viewer this frame (view_report.py)."""
        return ViewReport(self.window_size, self.layout, self.area_size, self.scheduler.status, self.scheduler.busy,
                          self.scheduler.budget_s, self.stats.frame_ms, self.stats.render_ms,
                          self.renderer.compilations, self.effect_costs, self.problems())

    # --- drawing the fractal ------------------------------------------------------------------------------

    def _draw_fractal(self, now: float, size: tuple[int, int]) -> tuple[float, int]:
        state = self.state
        shown = state.shown
        if self.programs.compiles(shown) and not self._compile_shown:
            self._compile_shown = True  # a frame that says "compiling" first: the compile blocks the window
            self.view.resize(size)  # what present() shows meanwhile: the last picture, or black
            return 0.0, 0
        self._compile_shown = False
        spent, jobs = self.viewer.draw(now, size, shown, state.samples,  # a new scene each frame while playing
                                       functools.partial(state.timeline.sample_scene, state.scene),  # blur
                                       measure_effects=self.settings.idle_work and not self.problems(),
                                       last_input=self.input.last_event)
        if self.viewer.problem:
            state.messages.reload_problem = self.viewer.problem
        shot = state.jobs.screenshot  # waiting for the view to have all its samples (screenshots.ViewShot)
        if shot is not None:
            picture = self.finished_picture(shot.scene, shot.size, shot.samples)
            if picture is not None:
                self.apply(do.ScreenshotRendered(picture, screenshots.shot_scene(shot.scene, shot.samples)))
            elif drawn_part(shown) != drawn_part(shot.scene) or tuple(size) != tuple(shot.size):
                self.apply(do.ShotOvertaken())
        return spent, jobs

    # --- what the reducer asks of the window (reducer.World) ---------------------------------------------

    def finished_picture(self, scene: Scene, size: tuple[int, int], samples: int):
        """The accumulated picture when it is `scene` at `size` with all its samples, else None (after a
        shader error, the last good program's: what the window shows)."""
        if self.viewer.shows(scene, size) and self.scheduler.accumulated == samples:
            return self.view.read_accumulation()
        return None

    def _draw_status_bar(self, now: float) -> None:
        """The bar's numbers (frame time, resolution, progress) are read anew at most every
        STATUS_REFRESH_S, what it says otherwise (the phase, a problem, a message) at once: the bar is
        then unchanged in most frames, and the panel cache keeps its picture (panel_cache.py)."""
        state = self.state
        measuring = self.effect_costs.measuring and not self.scheduler.busy and not self.problems()
        shot = state.jobs.screenshot
        status = self.scheduler.status
        said = (status.phase, self.drafting, self.programs.compiles(state.shown), measuring, shot is not None,
                tuple(self.problems()), state.messages.said, state.help_used, self.area_size)
        if said != self._status_said or now - self._status_at >= STATUS_REFRESH_S:
            self._status_said, self._status_at = said, now
            self.status_text = status_bar.status_text(
                status, self.stats.frame_ms, self.area_size, drafting=self.drafting,
                compiling=self.programs.compiles(state.shown), measuring=measuring,
                screenshot=status.progress if shot else None, problems=self.problems(), message=state.messages.said,
                help_used=state.help_used)
        status_bar.draw(self.status_text, self.layout.status_bar, self.panel.widgets)

    # --- the viewer's parts ------------------------------------------------------------------------------

    @property
    def scheduler(self):
        return self.viewer.scheduler

    @property
    def programs(self):
        return self.viewer.programs

    @property
    def view(self):
        return self.viewer.view

    @property
    def effect_costs(self):
        return self.viewer.effect_costs

    @property
    def drafting(self) -> bool:
        return self.viewer.drafting

    # --- the window ------------------------------------------------------------------------------------

    def problems(self) -> list[str]:
        return [p for p in [self.programs.error] + self.state.problems() if p]

    @property
    def window_size(self) -> tuple[int, int]:
        return glfw.get_window_size(self.window)

    @property
    def framebuffer_size(self) -> tuple[int, int]:
        return glfw.get_framebuffer_size(self.window)

    @property
    def area_viewport(self) -> tuple[int, int, int, int]:
        """The fractal area beside the panel in framebuffer pixels: x, y from the bottom, width, height."""
        return viewport(self.layout.area, self.layout.window, self.framebuffer_size)

    @property
    def area_size(self) -> tuple[int, int]:
        """The size of the picture: what the camera's aspect, previews, tiles and screenshots follow."""
        return self.area_viewport[2:]

    def _distance(self, point) -> float:
        """The shown scene's DE at a point, by the GPU probe (surface.py), kept per scene structure; the
        last point's answer is kept too (a frame asks at the camera twice: to move, then to track it)."""
        scene = self.state.shown
        if self._distance_for is None or self._distance_for[0] is not scene:
            key = (scene.fractal, repr(scene.params), repr(scene.hybrid), repr(scene.objects),
                   scene.quality["iterations"])
            if self._distance_for is None or self._distance_for[1] != key:
                self._distance_for = (scene, key, distance_function(scene, self.renderer.probe,
                                                                    self.renderer.probe_bound), None)
            else:
                self._distance_for = (scene, *self._distance_for[1:])
        scene_, key, function, last = self._distance_for
        where = tuple(float(v) for v in point)
        if last is None or last[0] != where:
            last = (where, function(point))
            self._distance_for = (scene_, key, function, last)
        return last[1]

    # --- for automation: the frame log and the widget map -------------------------------------------------

    def _log(self, log, t: float, frame_s: float, render_s: float, jobs: int) -> None:
        status = self.scheduler.status
        log.write(json.dumps({
            "t": round(t, 4), "frame_ms": round(frame_s * 1000, 2), "render_ms": round(render_s * 1000, 2),
            "jobs": jobs, "phase": status.phase, "progress": round(status.progress, 3),
            "resolution": list(status.resolution), "samples": status.samples,
            "screenshot": self.state.jobs.screenshot is not None, "measuring": self.effect_costs.measuring,
            "costs_ms": {k: round(v, 2) for k, v in self.effect_costs.costs_ms.items()},
            "problems": self.problems(),
            "parts_ms": {k: round(v, 2) for k, v in self.parts.ms.items()},
            "panel_redrawn": self.panel_cache.redrawn}) + "\n")

    def _write_ui_map(self, asleep: bool = False) -> None:
        """asleep: written as the loop goes to sleep, with the last frame's state and no new frame. A
        reader waiting for frames can stop waiting once the explorer fell asleep after its input."""
        path = self.settings.ui_map
        if path is None:
            return
        self._frames_drawn += 0 if asleep else 1  # so that a reader can wait for frames rather than for time
        state, fields, timeline = self.state, self.state.fields, self.state.timeline
        data = {"frame": self._frames_drawn, "asleep": time.time() if asleep else None,
                "window": list(self.window_size), "widgets": self.panel.rects,
                "scene": state.scene.to_dict(), "phase": self.scheduler.phase, "problems": self.problems(),
                "typing": imgui.get_io().want_text_input, "message": state.messages.said,
                "fields": {"open": fields.open_path, "save": fields.save_path, "keep_camera": fields.keep_camera},
                "time": timeline.time, "playing": timeline.playing,
                "recording": timeline.recording, "edits": list(timeline.edits),
                "help": state.help_shown, "asking": state.confirm.pending and state.confirm.pending.kind,
                "inside": state.inside_solid, "camera_distance": state.camera_distance,
                "rendering": state.jobs.file_render is not None, "rendered": state.jobs.last_render,
                "fading": self.view.fading, "selected": state.selected_object}
        data.update(self._layout_state())
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(json.dumps(data))
        os.replace(tmp, path)

    def _layout_state(self) -> dict:
        """For the UI map: the fractal area (window coordinates), the picture's size, the status bar's text."""
        text = self.status_text
        return {"area": self.layout.area.as_list(), "image": list(self.view.size), "collapsed": self.layout.collapsed,
                "status_bar": {"state": text.state, "note": text.note} if text else None}


def _glfw_error() -> str:
    _, description = glfw.get_error()
    if isinstance(description, bytes):
        description = description.decode(errors="replace")
    return description or "GLFW could not initialise"


def run(scene: Scene, source: str | None, settings: Settings,
        ask_embedded: tuple[str, tuple[str, ...]] | None = None) -> int:
    """ask_embedded: (a picture, the formulas it carries) to ask about running first (formula_embed)."""
    app = App(scene, source, settings)
    if ask_embedded is not None:
        app.state.confirm.embedded_code(*ask_embedded)
    return app.run()
