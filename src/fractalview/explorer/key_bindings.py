"""Every key and mouse action of the explorer, in one table. input.py turns key presses into intents
through it and takes its movement keys from it, and the help overlay (H or ?), the panel's key list and the
key tables in README.md and docs/explorer.md are generated from it (tests/test_explorer_keys.py checks
the docs against it), so a key is declared once.

A binding's `intent(state, key)` gives the intent a press asks for (intents.py; reducer.py applies it),
read from the explorer's state (state.py); a binding without one is held (movement) or a mouse gesture,
handled by input.py, and is listed here for the help only.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import glfw

from . import intents as do

FLY, ORBIT = "fly", "orbit"  # camera_controller's modes (not imported: it would pull numpy into the docs' check)

# held keys as axes of a Movement (input.py): forward (W/S), right (D/A), up (E, Space / Q, C)
MOVE = {"forward": {glfw.KEY_W: 1, glfw.KEY_S: -1}, "right": {glfw.KEY_D: 1, glfw.KEY_A: -1},
        "up": {glfw.KEY_E: 1, glfw.KEY_SPACE: 1, glfw.KEY_Q: -1, glfw.KEY_C: -1}}
SHIFT = (glfw.KEY_LEFT_SHIFT, glfw.KEY_RIGHT_SHIFT)
DIGITS = {getattr(glfw, f"KEY_{n}"): n for n in range(1, 10)}

Intent = Callable[[Any, int], "do.Intent | None"]  # (the ExplorerState, the key) -> what the press asks


@dataclass(frozen=True)
class Binding:
    label: str  # how the help and the docs name the input: "Ctrl+S", "1 ... 9"
    help: str
    section: str
    keys: tuple[int, ...] = ()  # GLFW key codes, any of them
    intent: Intent | None = None
    ctrl: bool = False
    shift: bool | None = False  # None: with or without Shift (P, +, ?)

    def matches(self, key: int, ctrl: bool, shift: bool) -> bool:
        return self.intent is not None and key in self.keys and ctrl == self.ctrl and \
            (self.shift is None or shift == self.shift)


def _held(label: str, help: str, *keys: int) -> Binding:
    return Binding(label, help, "Fly and orbit", keys)


def _press(label: str, help: str, keys, intent: Intent, section: str = "Everywhere", ctrl: bool = False,
           shift: bool | None = None) -> Binding:
    return Binding(label, help, section, tuple(keys), intent, ctrl, shift)


TIMELINE = "Timeline"

BINDINGS: tuple[Binding, ...] = (
    _held("W / S", "forward / back (orbit: zoom towards / away from the target)", *MOVE["forward"]),
    _held("A / D", "strafe left / right (orbit: around the target)", *MOVE["right"]),
    _held("E or Space / Q or C", "up / down, along the scene's up (orbit: over / under the target)", *MOVE["up"]),
    _held("Shift (held)", "4x faster", *SHIFT),
    Binding("drag on the fractal, or right button held", "look around (orbit: turn the view around the target)",
            "Mouse"),
    Binding("click on the fractal", "select the object under the pointer in the Objects section (the sky: none)",
            "Mouse"),
    Binding("scroll", "fly speed, x1.25 a notch (orbit: zoom)", "Mouse"),
    _press("+ / -", "fly speed, x1.25 a step (orbit: zoom)", (glfw.KEY_EQUAL, glfw.KEY_KP_ADD),
           lambda state, key: do.SpeedStep(1), "Fly and orbit"),
    _press("-", "", (glfw.KEY_MINUS, glfw.KEY_KP_SUBTRACT), lambda state, key: do.SpeedStep(-1), "Fly and orbit"),
    _press("O", "fly / orbit (orbit turns around the surface in the middle of the view)", (glfw.KEY_O,),
           lambda state, key: do.SetCameraMode(ORBIT if state.controller.mode == FLY else FLY)),
    _press("Backspace", "back out: step back along the path flown, to the last place outside the surface",
           (glfw.KEY_BACKSPACE,), lambda state, key: do.BackOut()),
    _press("R", "back to the view the scene opened with", (glfw.KEY_R,), lambda state, key: do.ResetView()),
    _press("B", "bookmark the view and the whole scene (named \"view N\"; name it in the Camera section)",
           (glfw.KEY_B,), lambda state, key: do.SaveBookmark("")),
    _press("1 ... 9", "go to bookmark N (of this fractal)", tuple(DIGITS),
           lambda state, key: do.GoToNumber(DIGITS[key])),
    _press("P or F12", "screenshot, at the size chosen in the Files section", (glfw.KEY_P, glfw.KEY_F12),
           lambda state, key: do.Screenshot(state.fields.scale)),
    _press("Ctrl+Z", "undo any edit of the scene (a slider drag or a flight is one step)", (glfw.KEY_Z,),
           lambda state, key: do.Undo(), ctrl=True, shift=False),
    _press("Ctrl+Y or Ctrl+Shift+Z", "redo", (glfw.KEY_Y,), lambda state, key: do.Redo(), ctrl=True),
    _press("Ctrl+Shift+Z", "", (glfw.KEY_Z,), lambda state, key: do.Redo(), ctrl=True, shift=True),
    _press("Ctrl+S", "save the scene to the path in the Files section (asks before replacing a file)",
           (glfw.KEY_S,), lambda state, key: do.Save(state.fields.save_path, state.fields.overwrite), ctrl=True),
    _press("F1", "collapse / expand the panel (collapsed, the fractal takes the whole window)", (glfw.KEY_F1,),
           lambda state, key: do.TogglePanel()),
    _press("H or ?", "show / hide the help overlay: this list, over the view", (glfw.KEY_H, glfw.KEY_SLASH), lambda state, key: do.ToggleHelp()),
    _press("Ctrl+Q", "quit (asks first when the scene has unsaved changes; so does closing the window)",
           (glfw.KEY_Q,), lambda state, key: do.Quit(), ctrl=True),
    _press("K", "play / pause", (glfw.KEY_K,), lambda state, key: do.Play(not state.timeline.playing),
           TIMELINE),
    _press("Home", "back to the start", (glfw.KEY_HOME,), lambda state, key: do.Seek(0.0), TIMELINE),
    _press("I / Shift+I", "set / delete the key at the current time", (glfw.KEY_I,),
           lambda state, key: do.SetKey(), TIMELINE, shift=False),
    _press("Shift+I", "", (glfw.KEY_I,), lambda state, key: do.DeleteKey(), TIMELINE, shift=True),
    _press("Left / Right", "the previous / next key", (glfw.KEY_LEFT,),
           lambda state, key: do.StepToKey(-1), TIMELINE),
    _press("Right", "", (glfw.KEY_RIGHT,), lambda state, key: do.StepToKey(1), TIMELINE),
    _press("F", "record a flight; again: stop, and keep it as camera keys", (glfw.KEY_F,),
           lambda state, key: do.Record(not state.timeline.recording), TIMELINE),
    # read by gamepad.py through GLFW's gamepad API, listed here for the help
    Binding("left stick", "fly forward / back and sideways, as fast as it is pushed (orbit: zoom, and around "
            "the target)", "Gamepad"),
    Binding("right stick", "look around (orbit: orbit the target)", "Gamepad"),
    Binding("right / left shoulder", "up / down", "Gamepad"),
    Binding("right / left trigger", "faster / slower, by as much as it is pulled", "Gamepad"),
)
SECTIONS = ("Fly and orbit", "Mouse", "Gamepad", "Everywhere", TIMELINE)


def binding_for(key: int, ctrl: bool, shift: bool) -> Binding | None:
    """The binding a key press fires, if any (Ctrl must match; Shift where the binding says)."""
    return next((b for b in BINDINGS if b.matches(key, ctrl, shift)), None)


def listed(section: str) -> list[Binding]:
    """A section's rows for the help: a binding with no help of its own shares the row before it
    ("Ctrl+Y or Ctrl+Shift+Z", "I / Shift+I")."""
    return [b for b in BINDINGS if b.section == section and b.help]


def markdown() -> str:
    """The key tables of README.md and docs/explorer.md (between their `keys` markers)."""
    parts = []
    for section in SECTIONS:
        rows = "\n".join(f"| {b.label} | {b.help} |" for b in listed(section))
        parts.append(f"{section}:\n\n| input | does |\n|---|---|\n{rows}\n")
    return "\n".join(parts)


def plain_text() -> str:
    """The panel's "Keys and mouse" list."""
    return "\n".join(f"{b.label}: {b.help}" for section in SECTIONS for b in listed(section))


if __name__ == "__main__":  # python -m fractalview.explorer.key_bindings: the docs' tables, to paste
    print(markdown(), end="")
