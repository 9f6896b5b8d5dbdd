"""Questions asked before something is lost: quitting or opening another scene with unsaved changes
(asked the same way: Save, go ahead, Cancel), saving over a file, and running the code a picture
carries. A small state machine without imgui (confirm_dialog.py draws the pending question as a modal): each
request either goes ahead at once, as an outcome, or leaves a Question pending, and the answer to it
gives the outcome. Nothing is overwritten or thrown away without a yes.

Outcomes, which reducer.py carries out:
    ("exit",)                               quit now
    ("write", path, overwrite, then)        save the scene to path (overwrite: the user said yes to it), then
                                            carry out `then` (an outcome, or None)
    ("save_then", then)                     save to the Files section's path, asking as Ctrl+S does, then `then`
    ("open", path, running, discard)        open a scene; running: compiling the code a picture carries
                                            (formula_embed); discard: the user said yes to losing the edits
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

QUIT, OPEN, OVERWRITE, EMBEDDED = "quit", "open", "overwrite", "embedded"
SAVE, DISCARD, CANCEL, REPLACE, RUN, OPEN_ANYWAY = "Save", "Quit", "Cancel", "Overwrite", "Run its code", "Open"
LOSING = (QUIT, OPEN)  # the questions before unsaved edits are lost: Save, go ahead, or Cancel


@dataclass(frozen=True)
class Question:
    kind: str  # QUIT, OPEN, OVERWRITE or EMBEDDED
    title: str  # the modal's title (also its imgui id)
    text: str
    choices: tuple[str, ...]  # the buttons, in order; the last one cancels
    path: str = ""
    then: tuple | None = None  # what a yes goes on to: quitting or opening (after saving, if Save)


class Confirmations:
    def __init__(self):
        self.pending: Question | None = None

    def quit(self, unsaved: list[str]) -> tuple | None:
        """Ctrl+Q or the window's close button."""
        if not unsaved:
            return ("exit",)
        self.pending = Question(QUIT, "Quit without saving?", f"Unsaved changes: {', '.join(unsaved)}.",
                                (SAVE, DISCARD, CANCEL), then=("exit",))
        return None

    def open(self, path: str, unsaved: list[str], running: bool = False) -> None:
        """Opening a scene over unsaved edits (from the path field, the browser, a drop or a dialog)."""
        self.pending = Question(OPEN, "Open without saving?",
                                f"Unsaved changes: {', '.join(unsaved)}. Opening {path} puts them aside "
                                "(Ctrl+Z brings them back, until you quit).", (SAVE, OPEN_ANYWAY, CANCEL), path,
                                ("open", path, running, True))

    def save(self, path: str, exists: bool, overwrite: bool = False, then: tuple | None = None) -> tuple | None:
        """Ctrl+S or Save scene onto `path`; `overwrite`: the panel's "replace an existing file", a yes
        given beforehand; `then`: what to carry out once written."""
        if exists and not overwrite:
            self.pending = Question(OVERWRITE, "Overwrite?", f"{path} already exists. Replace it with this scene?",
                                    (REPLACE, CANCEL), path, then)
            return None
        return ("write", path, overwrite, then)

    def embedded_code(self, path: str, names: tuple[str, ...]) -> None:
        """Opening a picture that carries the code of formulas this machine lacks."""
        self.pending = Question(EMBEDDED, "Run the code this picture carries?",
                                f"{path} carries the GLSL of {', '.join(names)}, which is not installed here. "
                                "Compiled, it runs on your GPU, and a bad one can hang it: run it only if you "
                                "trust where the picture comes from.", (RUN, CANCEL), path)

    def answer(self, choice: str) -> tuple | None:
        """A button of the pending question (Escape is Cancel); the outcome, or None."""
        question, self.pending = self.pending, None
        if question is None or choice not in question.choices or choice == CANCEL:
            return None
        if question.kind in LOSING:
            return ("save_then", question.then) if choice == SAVE else question.then
        if question.kind == EMBEDDED:
            return ("open", question.path, True, False)
        return ("write", question.path, True, question.then)


def unsaved_changes(saved: Mapping[str, Any], scene: Mapping[str, Any]) -> list[str]:
    """The tables of the scene (as to_dict gives it) that differ from the one last opened or saved."""
    names = {"params": "parameters", "hybrid": "hybrid", "fractal": "fractal"}
    first = ("fractal", "objects", "params", "hybrid", "camera")  # what was explored, before the settings
    keys = sorted(set(saved) | set(scene), key=lambda k: (first.index(k) if k in first else len(first), k))
    return [names.get(k, k) for k in keys if saved.get(k) != scene.get(k)]
