"""What the user asks for, applied to the explorer: shortcuts from the keyboard, intents from the panel,
camera moves from the mouse and keys, and the file operations (open, save, screenshot, hot reload).

A mixin of App (app.py), which holds the state; each method changes the Scene only through its own
validated operations, and a problem the user can cause (a scene that does not load, a file that cannot
be written) becomes a line in the panel, never the end of the session."""

from __future__ import annotations

from pathlib import Path

import glfw

from .. import object_edits
from ..files import OutputError
from ..scene import Scene, SceneError
from ..scene_io import load_scene, save_scene
from . import hot_reload, screenshots
from .camera_controller import FLY, ORBIT
from .edits import set_value
from .input import FrameInput
from .progressive import CONVERGED

DIGITS = {getattr(glfw, f"KEY_{n}"): n for n in range(1, 10)}
SPEED_KEYS = {glfw.KEY_EQUAL: 1, glfw.KEY_KP_ADD: 1, glfw.KEY_MINUS: -1, glfw.KEY_KP_SUBTRACT: -1}


class Actions:
    # --- input ----------------------------------------------------------------------------------------

    def _handle_input(self, gathered: FrameInput, dt: float) -> None:
        for press in gathered.presses:
            self._shortcut(press)
        for path in gathered.drops[:1]:  # a drop of several files opens the first
            self._apply(("open", path))
        camera = self.scene.camera
        controller = self.controller
        if gathered.movement:
            camera = controller.move(camera, gathered.movement, dt, gathered.fast)
        dx, dy = gathered.look
        if dx or dy:
            height = self.window_size[1]
            camera = controller.look(camera, dx, dy, height) if controller.mode == FLY else \
                controller.orbit(camera, dx, dy, height)
        if gathered.scroll:
            if controller.mode == FLY:
                controller.change_speed(gathered.scroll)
            else:
                camera = controller.zoom(camera, gathered.scroll)
        if camera is not self.scene.camera and camera != dict(self.scene.camera):
            try:
                self._set_camera(camera)
            except SceneError as exc:  # flown past the camera's declared range: stay where it was
                self.message = f"cannot go there: {exc}"
        self._update_distance()

    def _shortcut(self, press) -> None:
        key, ctrl = press.key, press.ctrl
        if ctrl:
            action = {glfw.KEY_Z: ("redo",) if press.shift else ("undo",), glfw.KEY_Y: ("redo",),
                      glfw.KEY_S: ("save", self.panel.fields.save_path, self.panel.fields.overwrite),
                      glfw.KEY_Q: ("quit",)}.get(key)
        else:
            action = {glfw.KEY_P: ("screenshot", 1), glfw.KEY_F12: ("screenshot", 1), glfw.KEY_B: ("bookmark", ""),
                      glfw.KEY_R: ("reset_view",), glfw.KEY_F1: ("toggle_panel",),
                      glfw.KEY_O: ("mode", ORBIT if self.controller.mode == FLY else FLY)}.get(key)
            if key in DIGITS:
                marks = self.bookmarks.for_fractal(self.scene.label)
                if DIGITS[key] <= len(marks):
                    action = ("goto", marks[DIGITS[key] - 1])
            if key in SPEED_KEYS:
                action = ("speed_step", SPEED_KEYS[key])
        if action:
            self._apply(action)

    # --- intents --------------------------------------------------------------------------------------

    def _apply(self, intent: tuple) -> None:
        kind, *args = intent
        try:
            if kind == "set":
                self.scene = set_value(self.scene, *args)
            elif kind == "fractal":
                self.scene = self.scene.with_fractal(args[0])
                glfw.set_window_title(self.window, self._title())
            elif kind == "effect":
                self.scene = self.scene.with_effect(*args)
            elif kind == "object":
                self.scene = _object_edit(self.scene, *args)
                glfw.set_window_title(self.window, self._title())
            elif kind == "mode":
                self.controller.mode = args[0]
                if args[0] == ORBIT:
                    self._set_camera(self.controller.pick_target(self.scene.camera))
            elif kind == "speed":
                self.controller.speed = args[0]
            elif kind == "speed_step":
                if self.controller.mode == FLY:
                    self.controller.change_speed(args[0])
                else:
                    self._set_camera(self.controller.zoom(self.scene.camera, args[0]))
            elif kind == "stop_at_surface":
                self.controller.stop_at_surface = args[0]
            elif kind == "budget_ms":
                self.frame_budget_s = args[0] / 1000.0
            elif kind == "still_samples":
                self.still_samples = args[0]
            elif kind == "undo":
                scene = self.undo.undo(live=self.scene)
                self.scene = scene or self.scene
                self.message = "undone" if scene else "nothing to undo"
            elif kind == "redo":
                self.undo.push(self.scene)
                scene = self.undo.redo()
                self.scene = scene or self.scene
                self.message = "redone" if scene else "nothing to redo"
            elif kind == "reset_view":
                self._set_camera(self.home_camera)
            elif kind == "bookmark":
                mark = self.bookmarks.add(args[0], self.scene.label, self.scene.camera)
                self.message = f"saved view {mark.name!r}"
            elif kind == "goto":
                self._set_camera(args[0].camera)
                self.message = f"view {args[0].name!r}"
            elif kind == "forget":
                self.bookmarks.remove(args[0])
            elif kind == "open":
                self._open(args[0])
            elif kind == "save":
                self._save(*args)
            elif kind == "screenshot":
                self._screenshot(args[0])
            elif kind == "toggle_panel":
                self.panel.visible = not self.panel.visible
            elif kind == "timeline":
                self._timeline(*args)
            elif kind == "quit":
                self.quit = True
        except (SceneError, OutputError) as exc:
            self.message = ""
            self.load_problem = str(exc)
        else:
            if kind not in ("open", "save", "screenshot"):
                self.load_problem = ""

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

    def _set_camera(self, camera) -> None:
        self.scene = self.scene.with_camera(**{k: camera[k] for k in ("position", "target", "up", "fov")})

    def _open(self, path: str) -> None:
        path = path.strip()
        if not path:
            raise SceneError("open: type the path of a .toml scene or a fractalview PNG first")
        scene = load_scene(user_path(path))  # a SceneError leaves the current scene in place
        self.scene, self.source = scene, path
        self.timeline.playing, self.timeline.time = False, 0.0
        self.home_camera = dict(scene.camera)
        self.undo.push(scene)
        self.panel.fields.save_path = save_path(scene, path)
        glfw.set_window_title(self.window, self._title())
        self.load_problem, self.message = "", f"opened {path}"

    def _save(self, path: str, overwrite: bool) -> None:
        if not path.strip():
            raise OutputError("save: type a file name for the scene first")
        written = save_scene(self.scene, user_path(path), overwrite=overwrite)
        self.load_problem, self.message = "", f"saved the scene to {written}"

    def _screenshot(self, scale: int) -> None:
        if self.screenshot is not None:
            self.message = "a screenshot is already being rendered"
            return
        w, h = self.framebuffer_size
        size, samples = (w * scale, h * scale), self.shot_samples
        converged = (self.scheduler.phase == CONVERGED and self.scheduler.accumulated == samples
                     and self._drawn is not None and self._drawn[0] == self.shown and size == self.view.size)
        if converged and not self.programs.error:
            self._write_screenshot(self.view.read_accumulation(), screenshots.shot_scene(self.shown, samples))
        else:
            self.screenshot = screenshots.ScreenshotJob(self.shown, size, samples, self.scheduler.tile_side())
            self.message = f"rendering a {size[0]}x{size[1]} screenshot..."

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
            self.scene = scene
            self.programs.invalidate()
            self.message = f"reloaded {', '.join(p.name for p in paths)}"


OBJECT_EDITS = ("add_object", "remove_object", "duplicate_object", "move_object", "set_hidden", "set_operator",
                "add_modifier", "remove_modifier", "set_material")


def _object_edit(scene: Scene, verb: str, *args) -> Scene:
    """A panel intent ("object", VERB, ...) as the object_edits function of that name."""
    if verb not in OBJECT_EDITS:
        raise SceneError(f"<edit>: {verb}: not an edit of the objects")
    return getattr(object_edits, verb)(scene, *args)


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
