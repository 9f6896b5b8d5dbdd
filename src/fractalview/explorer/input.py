"""Keyboard and mouse from GLFW: forwarded to imgui first, then gathered for the camera unless the
panel wants them (a text field has the keyboard, the pointer is over the panel).

Held keys are tracked from key events, not polled, and a key pressed and released within one slow frame
still counts as held for that frame, so quick taps are never lost. intents() says what a frame's input
asks for, as the panel's widgets do.

A left press on the fractal released within CLICK_PX of where it was pressed is a click as well as the
(small) look it always was: it picks the object under the pointer (PickAt, handled by the app, which has
the renderer). A longer drag only looks, and a press on the panel neither looks nor picks.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import glfw
from imgui_bundle import imgui

from . import intents as do
from . import key_bindings
from .camera_controller import Movement
from .key_bindings import MOVE, SHIFT

FORWARD, RIGHT, UP = MOVE["forward"], MOVE["right"], MOVE["up"]  # declared with their help in key_bindings
CLICK_PX = 4.0  # a press and release closer than this is a click: a hand's jitter is not a look-around


@dataclass
class Press:
    key: int
    ctrl: bool
    shift: bool


@dataclass
class FrameInput:
    """What the user did since the last frame, for the camera and the shortcuts."""

    movement: Movement
    fast: bool
    look: tuple[float, float]  # pointer motion while looking (fly) or orbiting, in pixels
    scroll: float
    presses: list[Press]
    drops: list[str]
    holding: bool  # a movement key or a mouse button is down: a gesture is going on
    clicks: list[tuple[float, float]] = field(default_factory=list)  # left clicks on the fractal, window coords


@dataclass
class Input:
    backend: object  # imgui_bundle's GlfwRenderer: it turns events into imgui's
    held: set[int] = field(default_factory=set)
    _tapped: set[int] = field(default_factory=set)
    _presses: list[Press] = field(default_factory=list)
    _drops: list[str] = field(default_factory=list)
    _scroll: float = 0.0
    _look: list[float] = field(default_factory=lambda: [0.0, 0.0])
    _dragging: int | None = None  # the mouse button that started a drag on the fractal
    _pressed: int | None = None  # a button pressed since the last frame, not yet known to be on the fractal
    _released: bool = False  # ... and released again before that frame
    _cursor: tuple[float, float] | None = None
    _press_at: tuple[float, float] | None = None  # where a left press began; None once it moved CLICK_PX
    _clicks: list[tuple[float, float]] = field(default_factory=list)
    _released_at: tuple[float, float] | None = None  # a click within one frame, not yet known to be ours
    last_event: float = -float("inf")  # perf_counter of the last key, pointer or wheel event: the user is busy

    def _event(self) -> None:
        self.last_event = time.perf_counter()

    def attach(self, window) -> None:
        glfw.set_key_callback(window, self._key)
        glfw.set_char_callback(window, self._char)
        glfw.set_cursor_pos_callback(window, self._cursor_pos)
        glfw.set_mouse_button_callback(window, self._button)
        glfw.set_scroll_callback(window, self._scroll_event)
        glfw.set_drop_callback(window, self._drop)
        glfw.set_window_focus_callback(window, self._focus)

    # --- callbacks --------------------------------------------------------------------------------

    def _key(self, window, key, scancode, action, mods) -> None:
        self._event()
        self.backend.keyboard_callback(window, key, scancode, action, mods)
        if action == glfw.PRESS:
            self.held.add(key)
            self._tapped.add(key)
            if not imgui.get_io().want_text_input:
                self._presses.append(Press(key, bool(mods & glfw.MOD_CONTROL), bool(mods & glfw.MOD_SHIFT)))
        elif action == glfw.RELEASE:
            self.held.discard(key)

    def _char(self, window, char) -> None:
        self._event()
        self.backend.char_callback(window, char)

    def _cursor_pos(self, window, x, y) -> None:
        self._event()
        imgui.get_io().add_mouse_pos_event(x, y)  # not the backend's: it drops motion when unfocused
        if (self._dragging is not None or self._pressed is not None) and self._cursor is not None:
            self._look[0] += x - self._cursor[0]
            self._look[1] += y - self._cursor[1]
        if self._press_at is not None and math.dist(self._press_at, (x, y)) >= CLICK_PX:
            self._press_at = None  # a drag now, for good, even if it comes back
        self._cursor = (x, y)

    def _button(self, window, button, action, mods) -> None:
        """Whether a press is on the fractal or on the panel is decided in take(), after imgui has seen
        this frame's pointer position: its want_capture_mouse still describes the last frame's, and a
        pointer that moved off the panel and pressed within one slow frame would be taken as the panel's."""
        self._event()
        self.backend.mouse_button_callback(window, button, action, mods)
        buttons = (glfw.MOUSE_BUTTON_LEFT, glfw.MOUSE_BUTTON_RIGHT)
        if action == glfw.PRESS and self._dragging is None and self._pressed is None and button in buttons:
            self._pressed, self._released = button, False  # motion counts from now, if it is ours
            self._press_at = self._pointer(window) if button == glfw.MOUSE_BUTTON_LEFT else None
        elif action == glfw.RELEASE and button == self._pressed:
            self._released = True
            if self._press_at is not None:  # a click, the fractal's or the panel's: take() knows
                self._released_at, self._press_at = self._press_at, None
        elif action == glfw.RELEASE and button == self._dragging:
            self._dragging = None
            if self._press_at is not None:  # the press was on the fractal (settled in an earlier frame)
                self._clicks.append(self._press_at)
            self._press_at = None

    def _pointer(self, window) -> tuple[float, float] | None:
        if self._cursor is None and window is not None:  # no motion seen yet: ask where it is
            self._cursor = tuple(glfw.get_cursor_pos(window))
        return self._cursor

    def _scroll_event(self, window, dx, dy) -> None:
        self._event()
        self.backend.scroll_callback(window, dx, dy)
        if not imgui.get_io().want_capture_mouse:
            self._scroll += dy

    def _drop(self, window, paths) -> None:
        self._event()
        self._drops.extend(paths)

    def _focus(self, window, focused) -> None:
        imgui.get_io().add_focus_event(bool(focused))
        if not focused:  # keys released while we were not looking would stay held for ever
            self.held.clear()
            self._dragging = self._pressed = self._press_at = self._released_at = None

    # --- once per frame -----------------------------------------------------------------------------

    def take(self) -> FrameInput:
        """This frame's input; call it after imgui.new_frame(), which settles who has the pointer."""
        self._settle_press()
        keys = self.held | self._tapped
        if imgui.get_io().want_text_input or any(k in keys for k in (glfw.KEY_LEFT_CONTROL, glfw.KEY_RIGHT_CONTROL)):
            movement = Movement()
        else:
            movement = Movement(_axis(keys, FORWARD), _axis(keys, RIGHT), _axis(keys, UP))
        frame = FrameInput(movement, any(k in keys for k in SHIFT), tuple(self._look), self._scroll,
                           self._presses, self._drops, bool(movement) or self._dragging is not None, self._clicks)
        self._tapped, self._presses, self._drops, self._clicks = set(), [], [], []
        self._scroll, self._look = 0.0, [0.0, 0.0]
        return frame


    def _settle_press(self) -> None:
        if self._pressed is None:
            return
        if imgui.get_io().want_capture_mouse:  # the press was the panel's: its motion is not a look
            self._look = [0.0, 0.0]
            self._press_at = None  # nor a pick
        elif not self._released:
            self._dragging = self._pressed
        elif self._released_at is not None:  # pressed and released on the fractal within the frame
            self._clicks.append(self._released_at)
        self._pressed, self._released_at = None, None


def with_pad(frame: FrameInput, pad) -> FrameInput:
    """The frame's input with a gamepad's (gamepad.PadInput) added: the sticks to the keys' movement and
    the pointer's look, the triggers' speed steps to the wheel's; a stick off centre is a gesture."""
    if not pad:
        return frame
    m, p = frame.movement, pad.movement
    movement = Movement(*(max(-1.0, min(1.0, a + b)) for a, b in
                          ((m.forward, p.forward), (m.right, p.right), (m.up, p.up))))
    look = (frame.look[0] + pad.look[0], frame.look[1] + pad.look[1])
    holding = frame.holding or bool(p) or pad.look != (0.0, 0.0) or bool(pad.speed_steps)
    return FrameInput(movement, frame.fast, look, frame.scroll + pad.speed_steps, frame.presses, frame.drops,
                      holding, frame.clicks)


def intents(frame: FrameInput, state, dt: float, view_height: float) -> list[do.Intent]:
    """What a frame's input asks of the explorer: each key press as its binding says (key_bindings.py,
    read from the ExplorerState), the first file dropped opened, the camera moved by the held keys and
    turned by the drag (measured against the view's height on the screen), the wheel's notches, and each
    click on the fractal a pick where it was pressed."""
    asked = []
    for press in frame.presses:
        binding = key_bindings.binding_for(press.key, press.ctrl, press.shift)
        intent = binding.intent(state, press.key) if binding is not None else None
        if intent is not None:
            asked.append(intent)
    asked += [do.Open(path) for path in frame.drops[:1]]  # a drop of several files opens the first
    if frame.movement:
        asked.append(do.Move(frame.movement, dt, frame.fast))
    if frame.look != (0.0, 0.0):
        asked.append(do.Look(*frame.look, view_height))
    if frame.scroll:
        asked.append(do.SpeedStep(frame.scroll))
    asked += [do.PickAt(x, y) for x, y in frame.clicks]
    return asked


def _axis(keys: set[int], table: dict[int, int]) -> float:
    value = sum(v for k, v in table.items() if k in keys)
    return float(max(-1, min(1, value)))
