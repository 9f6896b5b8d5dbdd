"""What the user can ask of the explorer, one frozen dataclass per kind: the only vocabulary between the
panels, the key bindings, the mouse and gamepad, the jobs that finish, and the state (reducer.py applies
them). An intent says what is wanted, not how: it names no widget and holds no reference to the window.

Paths into the scene are the panel's: `where` is the table a value lives in, ("params",), ("camera",),
a section (("lighting",)), an effect (("effects", NAME)), a light ("lights[0]",) or an object's table
("objects[1].params",); an object is named by its path ("objects[1].objects[0]").
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Union

# --- editing the scene ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SetValue:
    where: tuple[str, ...]
    key: str
    value: Any


@dataclass(frozen=True)
class SwitchFractal:
    name: str
    keep_camera: bool = False  # else the fractal's own view (scenes/NAME.toml)


@dataclass(frozen=True)
class SetEffect:
    name: str
    on: bool


@dataclass(frozen=True)
class AddObject:
    kind: str  # "shape" or "fractal"
    name: str
    group: str = ""  # the group's path; "": the scene's top level


@dataclass(frozen=True)
class RemoveObject:
    path: str


@dataclass(frozen=True)
class DuplicateObject:
    path: str


@dataclass(frozen=True)
class MoveObject:
    path: str
    step: int  # -1: earlier in the CSG order, 1: later


@dataclass(frozen=True)
class HideObject:
    path: str
    hidden: bool


@dataclass(frozen=True)
class SetOperator:
    path: str
    op: str


@dataclass(frozen=True)
class AddModifier:
    path: str
    kind: str  # "domain" or "deform"
    name: str


@dataclass(frozen=True)
class RemoveModifier:
    path: str
    kind: str
    index: int


@dataclass(frozen=True)
class OwnMaterial:
    path: str
    own: bool  # False: the group's, or the scene's colouring


@dataclass(frozen=True)
class SelectObject:
    path: str | None  # the object picked in the view or the panel; None: none


@dataclass(frozen=True)
class PickAt:
    """A click on the fractal, in window coordinates: select the object drawn there (None: the sky). The
    app turns it into SelectObject before the reducer, since finding the object renders (object_pick.py)."""

    x: float
    y: float


@dataclass(frozen=True)
class AddLight:
    kind: str


@dataclass(frozen=True)
class RemoveLight:
    index: int


@dataclass(frozen=True)
class SetLightKind:
    index: int
    kind: str


# --- the camera -------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Move:
    """Held movement keys or a stick for one frame (camera_controller.Movement)."""

    movement: Any
    dt: float
    fast: bool


@dataclass(frozen=True)
class Look:
    """A drag on the fractal, in pixels of a view `height` pixels tall: look around, or orbit."""

    dx: float
    dy: float
    height: float


@dataclass(frozen=True)
class SpeedStep:
    """Scroll notches or +/-: fly speed x1.25 a step (orbit: zoom)."""

    steps: float


@dataclass(frozen=True)
class SetCameraMode:
    mode: str  # camera_controller.FLY or ORBIT


@dataclass(frozen=True)
class SetFlySpeed:
    speed: float


@dataclass(frozen=True)
class StopAtSurface:
    on: bool


@dataclass(frozen=True)
class ResetView:
    pass


@dataclass(frozen=True)
class BackOut:
    pass


# --- views, history, tuning -------------------------------------------------------------------------------


@dataclass(frozen=True)
class SaveBookmark:
    name: str  # "": the next "view N"


@dataclass(frozen=True)
class GoToBookmark:
    mark: Any  # bookmarks.Bookmark


@dataclass(frozen=True)
class GoToNumber:
    number: int  # 1 ... 9, of this fractal's bookmarks


@dataclass(frozen=True)
class ForgetBookmark:
    mark: Any


@dataclass(frozen=True)
class Undo:
    pass


@dataclass(frozen=True)
class Redo:
    pass


@dataclass(frozen=True)
class SetFrameBudget:
    ms: float


@dataclass(frozen=True)
class SetStillSamples:
    samples: int


# --- files, pictures, questions ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Open:
    path: str


@dataclass(frozen=True)
class Save:
    path: str
    overwrite: bool  # the panel's "replace an existing file": a yes given beforehand


@dataclass(frozen=True)
class Answer:
    choice: str  # a button of the pending question (confirm.py)


@dataclass(frozen=True)
class Screenshot:
    scale: int  # times the area's size


@dataclass(frozen=True)
class RenderToFile:
    order: Any  # file_render.Order


@dataclass(frozen=True)
class CancelRender:
    pass


@dataclass(frozen=True)
class EditField:
    """Text typed or a choice made in the panel and not yet applied (state.PanelFields): the path to
    open or save to, replacing files, the bookmark's name, the screenshot's scale, keeping the camera."""

    name: str
    value: Any


@dataclass(frozen=True)
class ToggleHelp:
    pass


@dataclass(frozen=True)
class TogglePanel:
    pass


@dataclass(frozen=True)
class Quit:
    pass


# --- the timeline -----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Play:
    on: bool


@dataclass(frozen=True)
class Loop:
    on: bool


@dataclass(frozen=True)
class Seek:
    time: float


@dataclass(frozen=True)
class StepToKey:
    direction: int  # -1: the previous key, 1: the next


@dataclass(frozen=True)
class SetKey:
    pass


@dataclass(frozen=True)
class DeleteKey:
    pass


@dataclass(frozen=True)
class Animate:
    pass


@dataclass(frozen=True)
class Record:
    on: bool


# --- what the explorer's own work reports -----------------------------------------------------------------


@dataclass(frozen=True)
class FilesChanged:
    """Shader or formula files changed on disk (hot_reload.py)."""

    paths: tuple[Path, ...]


@dataclass(frozen=True)
class ScreenshotRendered:
    colour: Any  # the picture, float RGB rows top first
    scene: Any  # the scene it shows, as embedded in the PNG


@dataclass(frozen=True)
class ShotOvertaken:
    """The view changed before a waiting screenshot (screenshots.ViewShot) was sharp."""


@dataclass(frozen=True)
class RenderEnded:
    written: bool
    said: str  # what it wrote, or why it did not


Intent = Union[
    SetValue, SwitchFractal, SetEffect, AddObject, RemoveObject, DuplicateObject, MoveObject, HideObject,
    SetOperator, AddModifier, RemoveModifier, OwnMaterial, SelectObject, PickAt, AddLight, RemoveLight,
    SetLightKind,
    Move, Look, SpeedStep, SetCameraMode, SetFlySpeed, StopAtSurface, ResetView, BackOut,
    SaveBookmark, GoToBookmark, GoToNumber, ForgetBookmark, Undo, Redo, SetFrameBudget, SetStillSamples,
    Open, Save, Answer, Screenshot, RenderToFile, CancelRender, EditField, ToggleHelp, TogglePanel, Quit,
    Play, Loop, Seek, StepToKey, SetKey, DeleteKey, Animate, Record,
    FilesChanged, ScreenshotRendered, ShotOvertaken, RenderEnded,
]
