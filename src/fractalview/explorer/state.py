"""The explorer's document and view state in one place: the scene and the one last saved, its history,
the timeline, the camera's mode, what the panel has typed, the messages, the jobs under way and the
tuning. reducer.py changes it, intent by intent; the panels, the key bindings and the app read it.
Nothing here opens a window or touches GL, so a state is made and driven in a test as in the app.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from ..model.scene import Scene
from .bookmarks import Bookmarks
from .camera_controller import CameraController
from .confirm import Confirmations, unsaved_changes
from .file_render import FileRender
from .flight_history import FlightHistory
from .recent_files import RecentFiles
from .screenshots import ViewShot
from .settings import Settings
from .timeline import Timeline
from .undo import UndoStack


@dataclass
class PanelFields:
    """What the panel remembers between frames that keys and questions read too (text being typed,
    choices not yet applied): Ctrl+S saves to save_path, P shoots at scale."""

    open_path: str = ""
    save_path: str = ""
    overwrite: bool = False
    bookmark_name: str = ""
    scale: int = 1
    keep_camera: bool = False  # switching fractal keeps the view rather than taking the fractal's own
    render_format: str = "png"  # Render to file's choices (render_panel.py): a file_render.FORMATS key,
    render_quality: str = "final"  # a quality preset,
    render_passes: tuple[str, ...] = ()  # an EXR's passes


@dataclass
class Messages:
    said: str = ""  # the status bar's message line
    load_problem: str = ""  # the last open, save or edit that failed
    reload_problem: str = ""  # the shader files as last reloaded


@dataclass
class Jobs:
    screenshot: ViewShot | None = None  # a screenshot waiting for the view to have all its samples
    file_render: FileRender | None = None  # a render to file under way (the Files section's)
    last_screenshot: str = ""
    last_render: str = ""


@dataclass
class Tuning:
    frame_budget_s: float  # for the whole frame; the fractal gets what is left
    still_samples: int  # jittered passes once the view is still (at least the scene's aa)


@dataclass
class ExplorerState:
    settings: Settings
    scene: Scene
    source: str | None  # the file it was opened from
    saved_scene: Scene  # as last opened or saved: what "unsaved changes" are measured against
    home_camera: dict[str, Any]  # where R goes back to
    undo: UndoStack
    controller: CameraController  # fly or orbit, its speed, stopping at the surface
    bookmarks: Bookmarks
    recent: RecentFiles  # what the scene browser lists under Recent files
    tuning: Tuning
    timeline: Timeline = field(default_factory=Timeline)  # the time drawn, for a scene with [animation]
    flight: FlightHistory = field(default_factory=FlightHistory)  # where the camera was outside
    confirm: Confirmations = field(default_factory=Confirmations)  # questions before anything is lost
    fields: PanelFields = field(default_factory=PanelFields)
    messages: Messages = field(default_factory=Messages)
    jobs: Jobs = field(default_factory=Jobs)
    help_shown: bool = False
    help_used: bool = False  # the status bar says H opens help until it has been opened once
    panel_visible: bool = True
    inside_solid: bool = False
    selected_object: str | None = None  # an object's path (intents.SelectObject): highlighted in the panel
    camera_distance: float = math.nan
    tracked: Scene | None = None  # the scene camera_distance was measured in (reducer.track_camera)
    quit: bool = False

    @classmethod
    def opening(cls, scene: Scene, source: str | None, settings: Settings,
                distance: Callable[[Any], float]) -> ExplorerState:
        """The state of a window just opened on `scene`; `distance`: the scene's DE at a point, for the
        camera's moves (the app's GPU probe; a test's float64 reference)."""
        state = cls(settings=settings, scene=scene, source=source, saved_scene=scene, home_camera=dict(scene.camera),
                    undo=UndoStack(scene), controller=CameraController(distance),
                    bookmarks=Bookmarks(settings.bookmarks), recent=RecentFiles(settings.recent),
                    tuning=Tuning(settings.budget_s, settings.samples))
        if source:
            state.recent.add(source)
        state.fields.save_path = save_path(scene, source)
        return state

    @property
    def shown(self) -> Scene:
        """The scene drawn: at the timeline's time (the scene itself when it does not move)."""
        return self.timeline.scene_now(self.scene)

    @property
    def samples(self) -> int:
        return max(int(self.scene.quality["aa"]), self.tuning.still_samples)

    @property
    def title(self) -> str:
        return f"fractalview - {self.scene.label}" + (f" - {Path(self.source).name}" if self.source else "")

    def unsaved(self) -> list[str]:
        """The tables edited since the scene was opened or saved, and a render that quitting would stop."""
        running = [f"the render to {self.jobs.file_render.output.name}"] if self.jobs.file_render else []
        return unsaved_changes(self.saved_scene.to_dict(), self.scene.to_dict()) + running

    def problems(self) -> list[str]:
        """What the state knows to be wrong (the app adds the program's compile error)."""
        return [p for p in (self.messages.reload_problem, self.messages.load_problem) if p]


def save_path(scene: Scene, source: str | None) -> str:
    """Where Save writes by default: the opened .toml, else FRACTAL-view.toml here."""
    if source and source.endswith(".toml"):
        return source
    return f"{scene.label}-view.toml"


def user_path(text: str) -> Path:
    """A path typed into the panel or dropped on the window; ~ expands where it names a home."""
    try:
        return Path(text.strip()).expanduser()
    except RuntimeError:  # ~someone who has no home here: the name as typed
        return Path(text.strip())
