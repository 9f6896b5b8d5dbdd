"""The one place the explorer's state changes: `apply(state, intent, world)` carries out one intent
(intents.py) on the ExplorerState (state.py). It calls no GLFW and no GL; what it needs of the running
window, the area's size and the picture on the screen, it asks of `world`, so a test drives it with a
stand-in. A problem the user can cause (a scene that does not load, a file that cannot be written, a
value out of range) becomes a line in the status bar, never the end of the session.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Protocol

import numpy as np

from ..formats.files import OutputError
from ..formulas import embed as formula_embed
from ..model import light_edits, object_edits
from ..model.scene import Scene, SceneError, scene_from_dict
from ..model.scene_io import load_scene, save_scene
from . import file_render, flight_history, hot_reload, screenshots
from . import intents as do
from .camera_controller import FLY, ORBIT
from .confirm import unsaved_changes
from .edits import set_value
from .fractal_switch import switched
from .state import ExplorerState, PanelFields, save_path, user_path
from .surface import closest_approach
from .timeline import animated

# after these the last failure stays said (they report their own, or are the camera's)
KEEPS_PROBLEM = (do.Open, do.Save, do.Screenshot, do.Answer, do.RenderToFile, do.ScreenshotRendered,
                 do.ShotOvertaken, do.RenderEnded, do.FilesChanged, do.Move, do.Look)

FIELDS = {f.name for f in dataclasses.fields(PanelFields)}

# the edits that are a function of model/ taking the scene and the intent's fields, in their order
SCENE_EDITS = {
    do.AddObject: object_edits.add_object, do.RemoveObject: object_edits.remove_object,
    do.DuplicateObject: object_edits.duplicate_object, do.MoveObject: object_edits.move_object,
    do.HideObject: object_edits.set_hidden, do.SetOperator: object_edits.set_operator,
    do.AddModifier: object_edits.add_modifier, do.RemoveModifier: object_edits.remove_modifier,
    do.OwnMaterial: object_edits.set_material,
    do.AddLight: light_edits.add_light, do.RemoveLight: light_edits.remove_light,
    do.SetLightKind: light_edits.set_light_kind,
}


class World(Protocol):
    """What the reducer asks of the window it runs in."""

    @property
    def area_size(self) -> tuple[int, int]: ...  # the picture beside the panel, in pixels

    def finished_picture(self, scene: Scene, size: tuple[int, int], samples: int) -> Any:
        """The picture on the screen when it is `scene` at `size` with all `samples` (None: it is not)."""


def apply(state: ExplorerState, intent: do.Intent, world: World) -> None:
    hierarchy = _hierarchy(state.scene)
    try:
        _apply(state, intent, world)
        if state.selected_object is not None and _hierarchy(state.scene) != hierarchy:
            state.selected_object = None  # a path names a place in the hierarchy it was picked in
    except (SceneError, OutputError) as exc:
        state.messages.said, state.messages.load_problem = "", str(exc)
    else:
        if not isinstance(intent, KEEPS_PROBLEM):
            state.messages.load_problem = ""


def _apply(state: ExplorerState, intent: do.Intent, world: World) -> None:
    match intent:
        case do.SetValue(where, key, value):
            _set(state, where, key, value)
        case do.SwitchFractal(name, keep_camera):
            state.scene, home, state.messages.said = switched(state.scene, name, keep_camera)
            if home is not None:
                state.home_camera = home
        case do.SetEffect(name, on):
            state.scene = state.scene.with_effect(name, on)
        case _ if type(intent) in SCENE_EDITS:  # an edit of the objects or lights, its fields the arguments
            fields = (getattr(intent, f.name) for f in dataclasses.fields(intent))
            state.scene = SCENE_EDITS[type(intent)](state.scene, *fields)
        case do.SelectObject(path):
            state.selected_object = path
        case do.Move() | do.Look() | do.SpeedStep() | do.SetCameraMode() | do.SetFlySpeed() | do.StopAtSurface() | \
                do.ResetView() | do.BackOut():
            _camera(state, intent)
        case do.SaveBookmark(name):
            mark = state.bookmarks.add(name, state.scene.label, state.shown.camera, state.scene.to_dict())
            if name:  # the panel's name field, used: cleared for the next
                state.fields.bookmark_name = ""
            state.messages.said = f"saved view {mark.name!r}"
        case do.GoToBookmark(mark):
            _goto(state, mark)
        case do.GoToNumber(number):
            marks = state.bookmarks.for_fractal(state.scene.label)
            if number <= len(marks):
                _goto(state, marks[number - 1])
            else:
                state.messages.said = (f"no bookmark {number} for {state.scene.label} ({len(marks)} saved; "
                                       "B saves one)")
        case do.ForgetBookmark(mark):
            state.bookmarks.remove(mark)
        case do.Undo():
            scene = state.undo.undo(live=state.scene)
            state.scene = scene or state.scene
            state.timeline.forget()
            state.messages.said = "undone" if scene else "nothing to undo"
        case do.Redo():
            state.undo.push(state.scene)
            scene = state.undo.redo()
            state.scene = scene or state.scene
            state.timeline.forget()
            state.messages.said = "redone" if scene else "nothing to redo"
        case do.SetFrameBudget(ms):
            state.tuning.frame_budget_s = ms / 1000.0
        case do.SetStillSamples(samples):
            state.tuning.still_samples = samples
        case do.Open(path):
            _open(state, path)
        case do.Save(path, overwrite):
            _carry_out(state, state.confirm.save(path, user_path(path).exists(), overwrite), world)
        case do.Answer(choice):
            _carry_out(state, state.confirm.answer(choice), world)
        case do.Quit():
            _carry_out(state, state.confirm.quit(state.unsaved()), world)
        case do.Screenshot(scale):
            _screenshot(state, scale, world)
        case do.ScreenshotRendered(colour, scene):
            state.jobs.screenshot = None
            _write_screenshot(state, colour, scene)
        case do.ShotOvertaken():
            shot, state.jobs.screenshot = state.jobs.screenshot, None
            if shot is not None:
                _shot_in_background(state, shot.scene, shot.size, shot.samples,
                                    "the view changed before it was sharp: ")
        case do.RenderToFile(order):
            _render_to_file(state, order)
        case do.CancelRender():
            if state.jobs.file_render is not None:
                state.jobs.file_render.cancel()
        case do.RenderEnded(written, said):
            state.jobs.file_render = None
            if written:
                state.jobs.last_render = state.messages.said = said
                print(f"fractalview: {said}", flush=True)
            else:
                state.jobs.last_render, state.messages.load_problem = "", said
        case do.EditField(name, value):
            if name not in FIELDS:
                raise TypeError(f"not a field of the panel: {name!r}")
            setattr(state.fields, name, value)
        case do.ToggleHelp():
            state.help_shown, state.help_used = not state.help_shown, True
        case do.TogglePanel():
            state.panel_visible = not state.panel_visible
        case do.Play() | do.Loop() | do.Seek() | do.StepToKey() | do.SetKey() | do.DeleteKey() | do.Animate() | \
                do.Record():
            _timeline(state, intent)
        case do.FilesChanged(paths):
            scene, problem = hot_reload.reload(list(paths), state.scene)
            state.messages.reload_problem = problem
            if not problem:
                state.scene = scene  # hot_reload bumped the library's generation: programs compose anew
                state.messages.said = f"reloaded {', '.join(p.name for p in paths)}"
        case _:
            raise TypeError(f"not an intent of the explorer: {intent!r}")


# --- editing ----------------------------------------------------------------------------------------------


def _hierarchy(scene: Scene) -> tuple:
    """The hierarchy of objects, kinds and names depth first: what an object's path refers to."""
    def walk(objects) -> tuple:
        return tuple((obj.kind, obj.name, walk(obj.objects)) for obj in objects)
    return walk(scene.objects)



def _set(state: ExplorerState, where: tuple[str, ...], key: str, value) -> None:
    """A panel edit: of the Scene where no track drives the value, else of this time (timeline.py)."""
    path = ".".join(where + (key,))
    if state.timeline.drives(state.scene, path):
        state.timeline.edit(state.scene, path, value)
    else:
        state.scene = set_value(state.scene, where, key, value)
        state.timeline.touch(path)


def set_camera(state: ExplorerState, camera) -> None:
    """A new view: what the camera's keys drive is an edit of this time, the rest of the Scene."""
    shown = state.shown.camera
    changed = {k: camera[k] for k in ("position", "target", "up", "fov") if _plain(camera[k]) != _plain(shown[k])}
    driven = {k: v for k, v in changed.items() if state.timeline.drives(state.scene, f"camera.{k}")}
    kept = {k: v for k, v in changed.items() if k not in driven}
    if kept:
        state.scene = state.scene.with_camera(**kept)
        for k in kept:
            state.timeline.touch(f"camera.{k}")
    for k, v in driven.items():
        state.timeline.edit(state.scene, f"camera.{k}", v)


def _plain(value):
    """A camera value for comparing: a vector as a tuple of floats, whether a list or a tuple."""
    return tuple(float(v) for v in value) if isinstance(value, (list, tuple)) else float(value)


# --- the camera -------------------------------------------------------------------------------------------


def _camera(state: ExplorerState, intent: do.Intent) -> None:
    controller, camera = state.controller, state.shown.camera  # the view as drawn: at this time, with its edits
    moved = None
    match intent:
        case do.Move(movement, dt, fast):
            moved = controller.move(camera, movement, dt, fast)
        case do.Look(dx, dy, height):
            moved = controller.look(camera, dx, dy, height) if controller.mode == FLY else \
                controller.orbit(camera, dx, dy, height)
        case do.SpeedStep(steps):
            if controller.mode == FLY:
                controller.change_speed(steps)
            else:
                moved = controller.zoom(camera, steps)
        case do.SetCameraMode(mode):
            controller.mode = mode
            if mode == ORBIT:
                moved = controller.pick_target(camera)
        case do.SetFlySpeed(speed):
            controller.speed = speed
        case do.StopAtSurface(on):
            controller.stop_at_surface = on
        case do.ResetView():
            moved = state.home_camera
        case do.BackOut():
            moved = _back_out(state)
    if moved is None or moved == dict(camera):
        return
    try:
        set_camera(state, moved)
    except SceneError as exc:  # flown past the camera's declared range: stay where it was
        state.messages.said = f"cannot go there: {exc}"


def _back_out(state: ExplorerState) -> dict | None:
    """Backspace or "back out": the last place flown through outside the surface (flight_history.py)."""
    distance = state.controller.distance
    camera = state.flight.step_back(state.shown.camera, lambda p: distance(np.asarray(p, np.float64)),
                                    state.controller.min_distance)
    if camera is None:
        state.messages.said = "no earlier position outside the surface to go back to (R resets the view)"
        return None
    state.messages.said = f"backed out to distance {distance(np.asarray(camera['position'], np.float64)):.3g}"
    return camera


def track_camera(state: ExplorerState) -> None:
    """After each frame's input: the camera's distance to the surface, the path flown outside (for
    Backspace), and a line once when the camera gets inside the solid."""
    scene = state.shown
    if state.tracked is not scene:
        state.tracked = scene
        state.controller.min_distance = closest_approach(scene)
        state.camera_distance = state.controller.distance(np.asarray(scene.camera["position"], np.float64))
    d, epsilon = state.camera_distance, state.controller.min_distance
    state.flight.record(scene.camera, d, epsilon)
    inside = not flight_history.outside(d, epsilon)
    if inside and not state.inside_solid:
        state.messages.said = f"inside the solid (distance {d:.3g}): Backspace or \"back out\" steps back outside"
    state.inside_solid = inside


def _goto(state: ExplorerState, mark) -> None:
    """A bookmark: its whole scene where it holds one (an undoable edit), then its view."""
    if mark.scene is not None:
        state.scene = scene_from_dict(mark.scene, f"bookmark {mark.name!r}")
        state.timeline.forget()
    set_camera(state, mark.camera)
    state.messages.said = f"view {mark.name!r}" + ("" if mark.scene is not None else
                                                   " (an older bookmark: its view only)")


# --- the timeline -----------------------------------------------------------------------------------------


def _timeline(state: ExplorerState, intent: do.Intent) -> None:
    timeline, scene = state.timeline, state.scene
    match intent:
        case do.Play(on):
            timeline.play(scene, on)
        case do.Loop(on):
            timeline.loop = bool(on)
        case do.Seek(t):
            timeline.seek(scene, t)
        case do.StepToKey(direction):
            t = timeline.previous_key(scene) if direction < 0 else timeline.next_key(scene)
            if t is not None:
                timeline.seek(scene, t)
        case do.SetKey():
            state.scene = timeline.set_key(scene)
            state.messages.said = f"key at {timeline.time:g} s"
        case do.DeleteKey():
            state.scene = timeline.delete_key(scene)
            state.messages.said = f"deleted the key at {timeline.time:g} s" if state.scene is not scene else "no key here"
        case do.Animate():
            state.scene = animated(scene)
        case do.Record(True) if not timeline.recording:
            state.scene = timeline.start_flight(scene)
            state.messages.said = "recording a flight: fly, then F (or Stop) to keep it"
        case do.Record(False) if timeline.recording:
            state.scene, made = timeline.stop_flight(scene)
            state.messages.said = f"recorded the flight as {made} camera keys"
    if timeline.dropped:
        state.messages.said = f"dropped the unkeyed edit of {', '.join(timeline.dropped)} (set a key to keep one)"
        timeline.dropped = []


# --- files and questions ----------------------------------------------------------------------------------


def _carry_out(state: ExplorerState, outcome: tuple | None, world: World) -> None:
    """What a request or an answer of confirm.Confirmations came to (None: it asks, or the user cancelled)."""
    match outcome:
        case ("exit",):
            state.quit = True
        case ("save_then", then):
            fields = state.fields
            _carry_out(state, state.confirm.save(fields.save_path, user_path(fields.save_path).exists(),
                                                 fields.overwrite, then), world)
        case ("write", path, overwrite, then):
            _save(state, path, overwrite)  # an OutputError: shown, and nothing after it
            _carry_out(state, then, world)
        case ("open", path, running, discard):
            _open(state, path, running, discard)


def _open(state: ExplorerState, path: str, running: bool = False, discard: bool = False) -> None:
    """Open a scene or a picture. Over unsaved edits it asks first (discard: the user said yes); a
    picture carrying code asks first too (running: the user said yes, for this opening only)."""
    path = path.strip()
    if not path:
        raise SceneError("open: type the path of a .toml scene or a fractalview PNG first")
    try:
        if running:
            with formula_embed.allowed_once():  # the next picture is asked about again
                scene = load_scene(user_path(path))
        else:
            scene = load_scene(user_path(path))  # a SceneError leaves the current scene in place
    except formula_embed.EmbeddedCodeError as exc:
        state.confirm.embedded_code(path, exc.names)  # a yes comes back as ("open", path, True, False)
        return
    edits = unsaved_changes(state.saved_scene.to_dict(), state.scene.to_dict())
    if edits and not discard:
        state.confirm.open(path, edits, running)
        return
    state.undo.push(state.scene)  # edits not yet settled into the history: Ctrl+Z brings them back
    state.recent.add(user_path(path))
    state.scene, state.source = scene, path
    timeline = state.timeline
    timeline.forget()
    timeline.flight, timeline.playing, timeline.time = None, False, 0.0
    state.home_camera = dict(scene.camera)
    state.undo.push(scene)
    state.saved_scene = scene
    state.flight.forget()
    state.selected_object = None
    state.fields.save_path = save_path(scene, path)
    state.messages.load_problem, state.messages.said = "", f"opened {path}"


def _save(state: ExplorerState, path: str, overwrite: bool) -> None:
    if not path.strip():
        raise OutputError("save: type a file name for the scene first")
    written = save_scene(state.scene, user_path(path), overwrite=overwrite)
    state.saved_scene = state.scene
    state.recent.add(written)
    edits = state.timeline.edits
    unkeyed = f" (not the unkeyed edit of {', '.join(edits)}: set a key to keep it)" if edits else ""
    state.messages.load_problem, state.messages.said = "", f"saved the scene to {written}{unkeyed}"


def _screenshot(state: ExplorerState, scale: int, world: World) -> None:
    """At the view's size, the view's own picture: now if it has all its samples, else when it has them
    (the view goes on sharpening). Larger, a render in the background, as Render to file does."""
    if state.jobs.screenshot is not None:
        state.messages.said = "a screenshot is already waiting for the view to be sharp"
        return
    w, h = world.area_size  # the picture beside the panel, as shown
    size, samples, shown = (w * scale, h * scale), state.samples, state.shown
    finished = world.finished_picture(shown, size, samples)
    if finished is not None:
        _write_screenshot(state, finished, screenshots.shot_scene(shown, samples))
    elif scale == 1:
        state.jobs.screenshot = screenshots.ViewShot(shown, size, samples)
        state.messages.said = f"screenshot: written when the view has its {samples} sample{'s' * (samples != 1)}"
    else:
        _shot_in_background(state, shown, size, samples)


def _shot_in_background(state: ExplorerState, scene: Scene, size: tuple[int, int], samples: int,
                        why: str = "") -> None:
    """A screenshot rendered by `fractalview render` in a process of its own (file_render.py), at the
    scene's own quality with the view's samples, so the window goes on meanwhile."""
    w, h = size
    if not (1 <= w <= screenshots.MAX_SIDE and 1 <= h <= screenshots.MAX_SIDE):
        raise OutputError(f"screenshot size {w}x{h}: must be between 1x1 and "
                          f"{screenshots.MAX_SIDE}x{screenshots.MAX_SIDE}")
    if state.jobs.file_render is not None:
        state.messages.said = f"{why}a render to file is under way: the {w}x{h} screenshot waits for it (P again then)"
        return
    output = screenshots.free_path(state.settings.screenshots, scene, ".png")
    still = dataclasses.replace(screenshots.shot_scene(scene, samples), animation=None)  # the time shown, kept
    state.jobs.file_render = file_render.FileRender(still, output, file_render.Order(size, quality="", format="png"))
    state.jobs.last_render = ""
    state.messages.said = f"{why}rendering the {w}x{h} screenshot in the background, as Render to file does: {output.name}"


def _write_screenshot(state: ExplorerState, colour, scene: Scene) -> None:
    try:
        path = screenshots.write(state.settings.screenshots, colour, scene)
    except OutputError as exc:
        state.messages.load_problem = str(exc)
        return
    state.jobs.last_screenshot = str(path)
    state.messages.said = f"screenshot: {path}"
    print(f"fractalview: wrote screenshot {path}", flush=True)


def _render_to_file(state: ExplorerState, order: file_render.Order) -> None:
    if state.jobs.file_render is not None:
        state.messages.said = "a render to file is already under way"
        return
    suffix = file_render.FORMATS[order.format][0]
    output = screenshots.free_path(state.settings.screenshots, state.shown, suffix)
    state.jobs.file_render = file_render.FileRender(state.shown, output, order)
    state.jobs.last_render, state.messages.said = "", f"rendering {output.name} at {order.quality} quality..."
