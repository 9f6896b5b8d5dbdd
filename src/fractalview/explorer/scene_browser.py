"""The panel's scene browser: a "Scenes" section with every shipped scene as a thumbnail to click, its
whole name under it in as many lines as it takes (scene_list.py: the gallery's picture, else a
placeholder; the name's lines), the files opened lately (recent_files.py),
and, for the Files section, the desktop's open and save dialogs (file_dialogs.py). What the user picks
goes back as the panel's own intents, Open and Save, so a scene opened here is opened exactly as one
typed into the path field (asking first over unsaved edits).

Widgets in the UI map: header.scenes, scene.NAME (a scene's thumbnail), scene.NAME.cell (the thumbnail
and its name), recent[i], button.open_dialog, button.save_dialog. What each cell showed in the last frame
is kept in SceneBrowser.drawn, for the tests: the map holds rectangles, not text."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from imgui_bundle import imgui

from . import intents as do
from .file_dialogs import FileDialogs
from .scene_list import SceneEntry, label_lines, shipped_scenes
from .style import DIM
from .widgets import beside, button_width

THUMBNAIL = (96, 54)  # pixels, the gallery's 16:9
LOADS_PER_FRAME = 3   # pictures decoded a frame, so that opening the section never stalls the view


class Thumbnails:
    """Each picture decoded once, shrunk and kept as a texture; one that cannot be read is not tried again."""

    def __init__(self):
        self._textures: dict[Path, object] = {}
        self._broken: set[Path] = set()
        self._budget = LOADS_PER_FRAME
        self.waiting = False  # pictures were left for the next frame: the window must not sleep yet

    def new_frame(self) -> None:
        self._budget, self.waiting = LOADS_PER_FRAME, False

    def get(self, ctx, path: Path | None):
        if ctx is None or path is None or path in self._broken:  # no context: a panel drawn in a test
            return None
        if path not in self._textures and self._budget <= 0:
            self.waiting = True
        elif path not in self._textures:
            self._budget -= 1
            try:
                self._textures[path] = _texture(ctx, path)
            except Exception:  # a damaged picture costs its thumbnail, nothing else
                self._broken.add(path)
        return self._textures.get(path)


@dataclass(frozen=True)
class DrawnCell:
    """What a scene's cell showed: its picture or the placeholder, and the lines of its name."""
    picture: bool
    label: tuple[str, ...]


def _texture(ctx, path: Path):
    from PIL import Image

    with Image.open(path) as picture:
        small = picture.convert("RGBA").resize(THUMBNAIL, Image.Resampling.LANCZOS)
    return ctx.texture(small.size, 4, small.tobytes())  # rows top first, as imgui's uv (0, 0) is the top


class SceneBrowser:
    def __init__(self, ctx=None):
        self.ctx = ctx  # the thumbnails' textures are made in it
        self.thumbnails = Thumbnails()
        self.dialogs = FileDialogs()
        self._entries: list[SceneEntry] | None = None
        self._labels: dict[tuple[str, float], list[str]] = {}  # (name, cell width): its lines, laid out once
        self.drawn: dict[str, DrawnCell] = {}  # by scene name, as the last frame drew the grid

    def draw(self, panel, state, intents: list) -> None:
        """The "Scenes" section (closed at first). Called every frame the panel shows, open or not, so an
        answered dialog is picked up wherever the panel is scrolled."""
        self._answer(state, intents)
        if not panel._header("Scenes", "scenes"):
            return
        if self._entries is None:
            self._entries = shipped_scenes()
        self._grid(panel, intents)
        imgui.separator_text("Recent files")
        recent = state.recent.existing()
        if not recent:
            imgui.text_colored(DIM, "none yet: what you open is listed here")
        for i, path in enumerate(recent):
            chosen, _ = imgui.selectable(f"{path.name}  ({path.parent})##recent{i}", False)
            panel.widgets.record(f"recent[{i}]")
            if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
                imgui.set_tooltip(str(path))
            if chosen:
                intents.append(do.Open(str(path)))

    def _grid(self, panel, intents) -> None:
        style = imgui.get_style()
        cell = THUMBNAIL[0] + 2 * style.frame_padding.x
        per_row = max(1, int((imgui.get_content_region_avail().x + style.item_spacing.x) // (cell + style.item_spacing.x)))
        labels = [self._label(entry.name, cell) for entry in self._entries]
        for i, entry in enumerate(self._entries):
            if i % per_row:
                imgui.same_line()
            row = labels[i - i % per_row:i - i % per_row + per_row]
            imgui.begin_group()
            texture = self.thumbnails.get(self.ctx, entry.thumbnail)
            size = imgui.ImVec2(*THUMBNAIL)
            if texture is not None:
                clicked = imgui.image_button(f"##scene.{entry.name}", imgui.ImTextureRef(texture.glo), size)
            else:  # no picture: a button of the same size, so the grid stays even
                clicked = imgui.button(f"no picture##scene.{entry.name}",
                                       imgui.ImVec2(cell, THUMBNAIL[1] + 2 * style.frame_padding.y))
            panel.widgets.record(f"scene.{entry.name}")
            if imgui.is_item_hovered(imgui.HoveredFlags_.for_tooltip):
                _tooltip(tooltip_text(entry))
            _label_under(labels[i], max(len(lines) for lines in row), cell)
            imgui.end_group()
            panel.widgets.record(f"scene.{entry.name}.cell")
            self.drawn[entry.name] = DrawnCell(texture is not None, tuple(labels[i]))
            if clicked:
                intents.append(do.Open(str(entry.path)))

    def _label(self, name: str, width: float) -> list[str]:
        key = (name, width)
        if key not in self._labels:
            self._labels[key] = label_lines(name, width, lambda text: imgui.calc_text_size(text).x)
        return self._labels[key]

    def dialog_buttons(self, panel, state, intents: list) -> None:
        """Open... and Save as... for the Files section, or the one line saying why there are none."""
        dialogs = self.dialogs
        imgui.begin_disabled(not dialogs.helper or dialogs.busy)
        if panel.widgets.button("Open a file...", "button.open_dialog", "The desktop's file dialog"):
            dialogs.open(_folder_of(state.source))
        beside(button_width("Save as..."))
        if panel.widgets.button("Save as...", "button.save_dialog",
                                "The desktop's file dialog; replacing a file still needs the tick below"):
            dialogs.save(state.fields.save_path)
        imgui.end_disabled()
        if dialogs.missing:
            imgui.push_text_wrap_pos(0.0)  # the panel's width, however narrow
            imgui.text_colored(DIM, dialogs.missing)
            imgui.pop_text_wrap_pos()
            panel.widgets.record("dialogs.missing")

    def _answer(self, state, intents) -> None:
        answered = self.dialogs.poll()
        if answered is None:
            return
        verb, path = answered
        if verb == "open":
            state.fields.open_path = path
            intents.append(do.Open(path))
        else:
            state.fields.save_path = path
            intents.append(do.Save(path, state.fields.overwrite))


def _tooltip(text: str) -> None:
    """A tooltip wrapped to a readable width (a scene's opening comment is a paragraph)."""
    imgui.begin_tooltip()
    imgui.push_text_wrap_pos(imgui.get_font_size() * 32)
    imgui.text_unformatted(text)
    imgui.pop_text_wrap_pos()
    imgui.end_tooltip()


def tooltip_text(entry: SceneEntry) -> str:
    """A thumbnail's tooltip: the scene's name, what its file says it shows (where it says), its path."""
    return "\n".join(part for part in (entry.name, entry.about, str(entry.path)) if part)


def _label_under(lines: list[str], row_lines: int, width: float) -> None:
    """A name's lines under its thumbnail, and the room of the lines it lacks beside the row's longest,
    so that the cells of a row are of one height."""
    imgui.text_colored(DIM, "\n".join(lines))
    short = row_lines - len(lines)
    if short > 0:  # the text's own item spacing is already there: the room is the lines' height, less it
        imgui.dummy(imgui.ImVec2(width, short * imgui.get_text_line_height() - imgui.get_style().item_spacing.y))


def _folder_of(source: str | None) -> str:
    from ..library.paths import scenes_dir

    folder = Path(source).expanduser().parent if source else scenes_dir()
    return str(folder if folder.is_dir() else scenes_dir()) + "/"
