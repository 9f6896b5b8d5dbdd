"""What the user asks for, applied to the explorer: shortcuts from the keyboard, intents from the panel,
camera moves from the mouse and keys, and the file operations (open, save, screenshot, hot reload).

A mixin of App (app.py), which holds the state; each method changes the Scene only through its own
validated operations, and a problem the user can cause (a scene that does not load, a file that cannot
be written) becomes a line in the panel, never the end of the session."""

from __future__ import annotations

from pathlib import Path

import glfw
import numpy as np

from ..formats.files import OutputError
from ..formulas import embed as formula_embed
from ..model import light_edits, object_edits
from ..model.scene import Scene, SceneError, scene_from_dict
from ..model.scene_io import load_scene, save_scene
from . import file_render, flight_history, hot_reload, key_bindings, screenshots
from .camera_controller import FLY, ORBIT
from .confirm import unsaved_changes
from .edits import set_value
from .fractal_switch import switched
from .input import FrameInput
from .timeline import animated


class Actions:
    # --- input ----------------------------------------------------------------------------------------

    def _handle_input(self, gathered: FrameInput, dt: float) -> None:
        for press in gathered.presses:
            self._shortcut(press)
        for path in gathered.drops[:1]:  # a drop of several files opens the first
            self._apply(("open", path))
        camera = self.shown.camera  # the view as drawn: at this time, with this time's edits
        controller = self.controller
        if gathered.movement:
            camera = controller.move(camera, gathered.movement, dt, gathered.fast)
        dx, dy = gathered.look
        if dx or dy:
            height = self.layout.area.h  # the view's height on the screen: what a drag is measured by
            camera = controller.look(camera, dx, dy, height) if controller.mode == FLY else \
                controller.orbit(camera, dx, dy, height)
        if gathered.scroll:
            if controller.mode == FLY:
                controller.change_speed(gathered.scroll)
            else:
                camera = controller.zoom(camera, gathered.scroll)
        if camera is not self.shown.camera and camera != dict(self.shown.camera):
            try:
                self._set_camera(camera)
            except SceneError as exc:  # flown past the camera's declared range: stay where it was
                self.message = f"cannot go there: {exc}"
        self._update_distance()
        self._track_flight()

    def _track_flight(self) -> None:
        """Keep the path flown outside (for Backspace), and say so once when the camera gets inside."""
        d, epsilon = self.camera_distance, self.controller.min_distance
        self.flight.record(self.shown.camera, d, epsilon)
        inside = not flight_history.outside(d, epsilon)
        if inside and not self.inside_solid:
            self.message = f"inside the solid (distance {d:.3g}): Backspace or \"back out\" steps back outside"
        self.inside_solid = inside

    def _shortcut(self, press) -> None:
        binding = key_bindings.binding_for(press.key, press.ctrl, press.shift)  # the one table of keys
        action = binding.intent(self, press.key) if binding is not None else None
        if action:
            self._apply(action)

    # --- intents --------------------------------------------------------------------------------------

    def _apply(self, intent: tuple) -> None:
        kind, *args = intent
        try:
            if kind == "set":
                self._set(*args)
            elif kind == "fractal":
                self._switch_fractal(*args)
            elif kind == "effect":
                self.scene = self.scene.with_effect(*args)
            elif kind == "object":
                self.scene = _object_edit(self.scene, *args)
                glfw.set_window_title(self.window, self._title())
            elif kind == "light":
                self.scene = _light_edit(self.scene, *args)
            elif kind == "mode":
                self.controller.mode = args[0]
                if args[0] == ORBIT:
                    self._set_camera(self.controller.pick_target(self.shown.camera))
            elif kind == "speed":
                self.controller.speed = args[0]
            elif kind == "speed_step":
                if self.controller.mode == FLY:
                    self.controller.change_speed(args[0])
                else:
                    self._set_camera(self.controller.zoom(self.shown.camera, args[0]))
            elif kind == "stop_at_surface":
                self.controller.stop_at_surface = args[0]
            elif kind == "budget_ms":
                self.frame_budget_s = args[0] / 1000.0
            elif kind == "still_samples":
                self.still_samples = args[0]
            elif kind == "undo":
                scene = self.undo.undo(live=self.scene)
                self.scene = scene or self.scene
                self.timeline.forget()
                self.message = "undone" if scene else "nothing to undo"
            elif kind == "redo":
                self.undo.push(self.scene)
                scene = self.undo.redo()
                self.scene = scene or self.scene
                self.timeline.forget()
                self.message = "redone" if scene else "nothing to redo"
            elif kind == "reset_view":
                self._set_camera(self.home_camera)
            elif kind == "bookmark":
                mark = self.bookmarks.add(args[0], self.scene.label, self.shown.camera, self.scene.to_dict())
                self.message = f"saved view {mark.name!r}"
            elif kind == "goto":
                self._goto(args[0])
            elif kind == "goto_number":
                marks = self.bookmarks.for_fractal(self.scene.label)
                if args[0] <= len(marks):
                    self._goto(marks[args[0] - 1])
                else:
                    self.message = f"no bookmark {args[0]} for {self.scene.label} ({len(marks)} saved; B saves one)"
            elif kind == "forget":
                self.bookmarks.remove(args[0])
            elif kind == "open":
                self._open(args[0])
            elif kind == "save":
                self._confirmed(self.confirm.save(args[0], user_path(args[0]).exists(), args[1]))
            elif kind == "answer":
                self._confirmed(self.confirm.answer(args[0]))
            elif kind == "help":
                self.help_shown = not self.help_shown
            elif kind == "back_out":
                self._back_out()
            elif kind == "screenshot":
                self._screenshot(args[0])
            elif kind == "render_file":
                self._render_file(args[0])
            elif kind == "render_cancel":
                if self.file_render is not None:
                    self.file_render.cancel()
            elif kind == "toggle_panel":
                self.panel.visible = not self.panel.visible
            elif kind == "timeline":
                self._timeline(*args)
            elif kind == "quit":
                running = [f"the render to {self.file_render.output.name}"] if self.file_render else []
                self._confirmed(self.confirm.quit(
                    unsaved_changes(self.saved_scene.to_dict(), self.scene.to_dict()) + running))
        except (SceneError, OutputError) as exc:
            self.message = ""
            self.load_problem = str(exc)
        else:
            if kind not in ("open", "save", "screenshot", "answer", "render_file"):
                self.load_problem = ""

    def _confirmed(self, outcome: tuple | None) -> None:
        """Carry out what a request or an answer of confirm.Confirmations came to (None: it asks, or
        the user cancelled)."""
        if outcome is None:
            return
        if outcome[0] == "exit":
            self.quit = True
        elif outcome[0] == "save_then_quit":
            fields = self.panel.fields
            self._confirmed(self.confirm.save(fields.save_path, user_path(fields.save_path).exists(),
                                              fields.overwrite, then_quit=True))
        elif outcome[0] == "write":
            _, path, overwrite, then_quit = outcome
            self._save(path, overwrite)  # an OutputError: shown, and no quitting
            self.quit = self.quit or then_quit
        elif outcome[0] == "open_running":
            with formula_embed.allowed_once():  # for this opening: the next picture is asked about again
                self._open(outcome[1])

    def _goto(self, mark) -> None:
        """A bookmark: its whole scene where it holds one (an undoable edit), then its view."""
        if mark.scene is not None:
            self.scene = scene_from_dict(mark.scene, f"bookmark {mark.name!r}")
            self.timeline.forget()
        self._set_camera(mark.camera)
        self.message = f"view {mark.name!r}" + ("" if mark.scene is not None else " (an older bookmark: its view only)")

    def _back_out(self) -> None:
        """Backspace or "back out": the last place flown through outside the surface (flight_history.py)."""
        camera = self.flight.step_back(self.shown.camera, lambda p: self._distance(np.asarray(p, np.float64)),
                                       self.controller.min_distance)
        if camera is None:
            self.message = "no earlier position outside the surface to go back to (R resets the view)"
            return
        self._set_camera(camera)
        self.message = f"backed out to distance {self._distance(np.asarray(camera['position'], np.float64)):.3g}"

    def _timeline(self, verb: str, *args) -> None:
        timeline, scene = self.timeline, self.scene
        if verb == "play":
            timeline.play(scene, args[0])
        elif verb == "loop":
            timeline.loop = bool(args[0])
        elif verb == "seek":
            timeline.seek(scene, args[0])
        elif verb in ("previous_key", "next_key"):
            t = getattr(timeline, verb)(scene)
            if t is not None:
                timeline.seek(scene, t)
        elif verb == "set_key":
            self.scene = timeline.set_key(scene)
            self.message = f"key at {timeline.time:g} s"
        elif verb == "delete_key":
            self.scene = timeline.delete_key(scene)
            self.message = f"deleted the key at {timeline.time:g} s" if self.scene is not scene else "no key here"
        elif verb == "animate":
            self.scene = animated(scene)
        elif verb == "record" and args[0] and not timeline.recording:
            self.scene = timeline.start_flight(scene)
            self.message = "recording a flight: fly, then F (or Stop) to keep it"
        elif verb == "record" and not args[0] and timeline.recording:
            self.scene, made = timeline.stop_flight(scene)
            self.message = f"recorded the flight as {made} camera keys"
        if timeline.dropped:
            self.message = f"dropped the unkeyed edit of {', '.join(timeline.dropped)} (set a key to keep one)"
            timeline.dropped = []

    def _set(self, where: tuple[str, ...], key: str, value) -> None:
        """A panel edit: of the Scene where no track drives the value, else of this time (timeline.py)."""
        path = ".".join(where + (key,))
        if self.timeline.drives(self.scene, path):
            self.timeline.edit(self.scene, path, value)
        else:
            self.scene = set_value(self.scene, where, key, value)
            self.timeline.touch(path)

    def _set_camera(self, camera) -> None:
        """A new view: what the camera's keys drive is an edit of this time, the rest of the Scene."""
        shown = self.shown.camera
        changed = {k: camera[k] for k in ("position", "target", "up", "fov") if _plain(camera[k]) != _plain(shown[k])}
        driven = {k: v for k, v in changed.items() if self.timeline.drives(self.scene, f"camera.{k}")}
        kept = {k: v for k, v in changed.items() if k not in driven}
        if kept:
            self.scene = self.scene.with_camera(**kept)
            for k in kept:
                self.timeline.touch(f"camera.{k}")
        for k, v in driven.items():
            self.timeline.edit(self.scene, f"camera.{k}", v)

    def _switch_fractal(self, name: str, keep_camera: bool = False) -> None:
        """The fractal in its own scene's view (fractal_switch.py); R then goes back to that view."""
        self.scene, home, self.message = switched(self.scene, name, keep_camera)
        if home is not None:
            self.home_camera = home
        glfw.set_window_title(self.window, self._title())

    def _open(self, path: str) -> None:
        path = path.strip()
        if not path:
            raise SceneError("open: type the path of a .toml scene or a fractalview PNG first")
        try:
            scene = load_scene(user_path(path))  # a SceneError leaves the current scene in place
        except formula_embed.EmbeddedCodeError as exc:
            self.confirm.embedded_code(path, exc.names)  # asked first; a yes opens it (open_running)
            return
        self.undo.push(self.scene)  # edits not yet settled into the history: Ctrl+Z brings them back
        self.recent.add(user_path(path))
        self.scene, self.source = scene, path
        self.timeline.forget()
        self.timeline.flight, self.timeline.playing, self.timeline.time = None, False, 0.0
        self.home_camera = dict(scene.camera)
        self.undo.push(scene)
        self.saved_scene = scene
        self.flight.forget()
        self.panel.fields.save_path = save_path(scene, path)
        glfw.set_window_title(self.window, self._title())
        self.load_problem, self.message = "", f"opened {path}"

    def _save(self, path: str, overwrite: bool) -> None:
        if not path.strip():
            raise OutputError("save: type a file name for the scene first")
        written = save_scene(self.scene, user_path(path), overwrite=overwrite)
        self.saved_scene = self.scene
        self.recent.add(written)
        unkeyed = f" (not the unkeyed edit of {', '.join(self.timeline.edits)}: set a key to keep it)" \
            if self.timeline.edits else ""
        self.load_problem, self.message = "", f"saved the scene to {written}{unkeyed}"

    def _screenshot(self, scale: int) -> None:
        if self.screenshot is not None:
            self.message = "a screenshot is already being rendered"
            return
        w, h = self.area_size  # the picture beside the panel, as shown
        size, samples = (w * scale, h * scale), self.samples
        converged = self.viewer.shows(self.shown, size) and self.scheduler.accumulated == samples
        if converged and not self.programs.error:
            self._write_screenshot(self.view.read_accumulation(), screenshots.shot_scene(self.shown, samples))
        else:
            self.screenshot = screenshots.ScreenshotJob(self.shown, size, samples, self.scheduler.tile_side(),
                                                        self.timeline.sampler(self.scene))
            self.message = f"rendering a {size[0]}x{size[1]} screenshot..."

    def _render_file(self, order: file_render.Order) -> None:
        if self.file_render is not None:
            self.message = "a render to file is already under way"
            return
        suffix = file_render.FORMATS[order.format][0]
        output = screenshots.free_path(self.settings.screenshots, self.shown, suffix)
        self.file_render = file_render.FileRender(self.shown, output, order)
        self.last_render, self.message = "", f"rendering {output.name} at {order.quality} quality..."

    def poll_file_render(self) -> None:
        """Each frame: once the render to file has ended, say what it wrote or why it did not."""
        done = self.file_render.poll() if self.file_render is not None else None
        if done is None:
            return
        self.file_render = None
        written, said = done
        if written:
            self.last_render = self.message = said
            print(f"fractalview: {said}", flush=True)
        else:
            self.last_render, self.load_problem = "", said

    def _write_screenshot(self, colour, scene: Scene) -> None:
        try:
            path = screenshots.write(self.settings.screenshots, colour, scene)
        except OutputError as exc:
            self.load_problem = str(exc)
            return
        self.last_screenshot = str(path)
        self.message = f"screenshot: {path}"
        print(f"fractalview: wrote screenshot {path}", flush=True)

    def _reload(self, paths) -> None:
        scene, problem = hot_reload.reload(paths, self.scene)
        self.reload_problem = problem
        if not problem:
            self.scene = scene  # hot_reload bumped the library's generation: programs compose anew
            self.message = f"reloaded {', '.join(p.name for p in paths)}"


OBJECT_EDITS = ("add_object", "remove_object", "duplicate_object", "move_object", "set_hidden", "set_operator",
                "add_modifier", "remove_modifier", "set_material")


def _object_edit(scene: Scene, verb: str, *args) -> Scene:
    """A panel intent ("object", VERB, ...) as the object_edits function of that name."""
    if verb not in OBJECT_EDITS:
        raise SceneError(f"<edit>: {verb}: not an edit of the objects")
    return getattr(object_edits, verb)(scene, *args)


LIGHT_EDITS = ("add_light", "remove_light", "set_light_kind")


def _light_edit(scene: Scene, verb: str, *args) -> Scene:
    """A panel intent ("light", VERB, ...) as the light_edits function of that name."""
    if verb not in LIGHT_EDITS:
        raise SceneError(f"<edit>: {verb}: not an edit of the lights")
    return getattr(light_edits, verb)(scene, *args)


def _plain(value):
    """A camera value for comparing: a vector as a tuple of floats, whether a list or a tuple."""
    return tuple(float(v) for v in value) if isinstance(value, (list, tuple)) else float(value)


def user_path(text: str) -> Path:
    """A path typed into the panel or dropped on the window; ~ expands where it names a home."""
    try:
        return Path(text.strip()).expanduser()
    except RuntimeError:  # ~someone who has no home here: the name as typed
        return Path(text.strip())


def save_path(scene: Scene, source: str | None) -> str:
    """Where Save writes by default: the opened .toml, else FRACTAL-view.toml here."""
    if source and source.endswith(".toml"):
        return source
    return f"{scene.label}-view.toml"
