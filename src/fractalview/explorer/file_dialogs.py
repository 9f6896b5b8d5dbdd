"""The desktop's own open and save dialogs (portable-file-dialogs, shipped with imgui-bundle), asked
without blocking: start one, then poll it each frame, so the explorer keeps drawing while it is open.

On Linux pfd runs a helper program (zenity or one of its clones, or kdialog). Where none is installed
no dialog is started (pfd would have nothing to run) and `missing` says so in one line; the panel's
path fields keep working."""

from __future__ import annotations

import shutil
import sys

HELPERS = ("zenity", "matedialog", "qarma", "kdialog")  # what pfd looks for on Linux, in its order
FILTERS = ["Scenes and pictures (.toml, .png, .exr, .tif)", "*.toml *.png *.exr *.tif *.tiff", "All files", "*"]
SCENE_FILTERS = ["Scenes (.toml)", "*.toml", "All files", "*"]


def helper() -> str | None:
    """The program pfd will run for a dialog, or None where this desktop has none."""
    if sys.platform in ("win32", "darwin"):  # pfd calls the system's own (Win32, AppleScript)
        return sys.platform
    return next((name for name in HELPERS if shutil.which(name)), None)


class FileDialogs:
    """At most one dialog at a time; `poll` gives ("open" | "save", path) once it is answered."""

    def __init__(self):
        self.helper = helper()
        self._asked = None  # (verb, the pfd dialog)

    @property
    def missing(self) -> str:
        return "" if self.helper else \
            "no file dialogs: they need zenity or kdialog installed; type a path and press Enter"

    @property
    def busy(self) -> bool:
        return self._asked is not None

    def open(self, start: str) -> None:
        self._ask("open", lambda pfd: pfd.open_file("Open a scene or a fractalview PNG", start, FILTERS))

    def save(self, start: str) -> None:
        self._ask("save", lambda pfd: pfd.save_file("Save the scene as", start, SCENE_FILTERS))

    def poll(self) -> tuple[str, str] | None:
        """The answer, once there is one; None while the dialog is open, after a cancel, or with none."""
        if self._asked is None:
            return None
        verb, dialog = self._asked
        if not dialog.ready(0):
            return None
        self._asked = None
        answer = dialog.result()
        path = (answer[0] if answer else "") if isinstance(answer, list) else answer
        return (verb, path) if path else None

    def _ask(self, verb: str, make) -> None:
        if self.helper is None or self._asked is not None:
            return
        from imgui_bundle import portable_file_dialogs as pfd  # only once a dialog is asked for
        self._asked = (verb, make(pfd))
