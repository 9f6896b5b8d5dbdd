"""Flying with a gamepad, through GLFW's gamepad API (which maps any common pad to one layout with SDL's
mapping database): the left stick moves forward, back and sideways, the right stick looks (in orbit
mode it orbits), the shoulder buttons go up (right) and down (left), and the triggers set the fly speed,
faster with the right one and slower with the left, by as much as each is pulled.

The sticks are analog: half a stick flies at half the speed. A dead zone keeps a worn stick's drift
from moving the camera; past it the travel is rescaled to start from zero. Only the window that has the
keyboard reads the pad, as a game does, so a pad used in another program leaves the view alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import glfw

from .camera_controller import Movement

DEAD_ZONE = 0.15  # of a stick's or trigger's travel
LOOK_VIEWS_PER_S = 0.5  # a stick pushed fully turns the view by half its height a second
SPEED_STEPS_PER_S = 4.0  # a trigger pulled fully: this many speed steps (1.25x each) a second


@dataclass(frozen=True)
class PadInput:
    movement: Movement
    look: tuple[float, float]  # as a pointer drag of this many pixels (right and down positive)
    speed_steps: float  # fly-speed steps, as the wheel's

    def __bool__(self) -> bool:
        return bool(self.movement or self.look != (0.0, 0.0) or self.speed_steps)


def from_state(axes, buttons, dt: float, view_height: int) -> PadInput:
    """One frame of a GLFW gamepad state (axes in GLFW's order, triggers from -1 released to 1)."""
    lx, ly = _stick(axes[glfw.GAMEPAD_AXIS_LEFT_X], axes[glfw.GAMEPAD_AXIS_LEFT_Y])
    rx, ry = _stick(axes[glfw.GAMEPAD_AXIS_RIGHT_X], axes[glfw.GAMEPAD_AXIS_RIGHT_Y])
    up = float(bool(buttons[glfw.GAMEPAD_BUTTON_RIGHT_BUMPER])) - float(bool(buttons[glfw.GAMEPAD_BUTTON_LEFT_BUMPER]))
    faster = _trigger(axes[glfw.GAMEPAD_AXIS_RIGHT_TRIGGER]) - _trigger(axes[glfw.GAMEPAD_AXIS_LEFT_TRIGGER])
    turn = LOOK_VIEWS_PER_S * view_height * dt
    return PadInput(Movement(-ly, lx, up), (rx * turn, ry * turn), faster * SPEED_STEPS_PER_S * dt)


def poll(window, dt: float, view_height: int) -> PadInput | None:
    """The first connected gamepad's input this frame, or None (no pad, or the window not focused)."""
    if not glfw.get_window_attrib(window, glfw.FOCUSED):
        return None
    for jid in range(glfw.JOYSTICK_1, glfw.JOYSTICK_LAST + 1):
        if glfw.joystick_is_gamepad(jid):
            state = glfw.get_gamepad_state(jid)
            if state is not None:
                return from_state(state.axes, state.buttons, dt, view_height)
    return None


def connected() -> bool:
    """True when a gamepad is plugged in (a sleeping window reads it now and then: it sends no events)."""
    return any(glfw.joystick_is_gamepad(jid) for jid in range(glfw.JOYSTICK_1, glfw.JOYSTICK_LAST + 1))


def touched(window) -> bool:
    """True when the pad would move or turn the view or change the fly speed (it wakes the window)."""
    return bool(poll(window, 1.0, 1))


def _stick(x: float, y: float) -> tuple[float, float]:
    """A stick's position past the dead zone, its travel rescaled to 0..1 (radially, so diagonals hold)."""
    length = (x * x + y * y) ** 0.5
    if length <= DEAD_ZONE:
        return 0.0, 0.0
    scale = min(1.0, (length - DEAD_ZONE) / (1.0 - DEAD_ZONE)) / length
    return x * scale, y * scale


def _trigger(value: float) -> float:
    """A trigger, -1 released to 1 pulled, as 0..1 past the dead zone."""
    pulled = (value + 1.0) / 2.0
    return max(0.0, (pulled - DEAD_ZONE) / (1.0 - DEAD_ZONE))
