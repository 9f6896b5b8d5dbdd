"""The explorer's input, on an imgui context without a window: whether a mouse press belongs to the
fractal (a drag that looks or orbits) or to the panel is decided from where the pointer is in the frame
that sees the press, not in the frame before it; a left press on the fractal released within CLICK_PX of
where it began is a click, which picks the object there (PickAt)."""

from __future__ import annotations

import glfw
import pytest
from imgui_bundle import imgui

from fractalview.explorer import intents as do
from fractalview.explorer.input import Input, intents

PANEL_WIDTH, WIDTH, HEIGHT = 200, 400, 300


class Backend:
    """imgui_bundle's GlfwRenderer as far as Input uses it."""

    def mouse_button_callback(self, window, button, action, mods):
        imgui.get_io().add_mouse_button_event(button, action == glfw.PRESS)


@pytest.fixture
def gui():
    context = imgui.create_context()
    io = imgui.get_io()
    io.set_ini_filename(None)
    io.display_size = imgui.ImVec2(WIDTH, HEIGHT)
    io.backend_flags |= imgui.BackendFlags_.renderer_has_textures  # no font texture to build
    yield Input(Backend())
    imgui.destroy_context(context)


def frame(gui: Input):
    """One explorer frame as App.frame orders it: imgui's frame first, then the input is taken."""
    imgui.get_io().delta_time = 1 / 60
    imgui.new_frame()
    taken = gui.take()
    imgui.set_next_window_pos(imgui.ImVec2(0, 0))
    imgui.set_next_window_size(imgui.ImVec2(PANEL_WIDTH, HEIGHT))
    imgui.begin("panel")
    imgui.end()
    imgui.end_frame()
    return taken


def test_a_press_just_off_the_panel_drags_the_fractal(gui):
    gui._cursor_pos(None, 100, 150)  # resting over the panel
    frame(gui), frame(gui)
    assert imgui.get_io().want_capture_mouse
    # within one slow frame: off the panel, press, move
    gui._cursor_pos(None, 300, 150)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)
    gui._cursor_pos(None, 330, 140)
    taken = frame(gui)
    assert taken.holding and taken.look == (30.0, -10.0)
    gui._cursor_pos(None, 340, 140)
    assert frame(gui).look == (10.0, 0.0)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, 0)
    frame(gui)
    assert not frame(gui).holding


def test_a_press_on_the_panel_is_not_a_look(gui):
    gui._cursor_pos(None, 300, 150)  # resting over the fractal
    frame(gui), frame(gui)
    assert not imgui.get_io().want_capture_mouse
    gui._cursor_pos(None, 100, 150)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)
    gui._cursor_pos(None, 150, 150)
    taken = frame(gui)
    assert not taken.holding and taken.look == (0.0, 0.0)
    gui._cursor_pos(None, 300, 150)  # dragging on from the panel over the fractal stays the panel's
    assert frame(gui).look == (0.0, 0.0)


# --- clicks: a left press and release that hardly moved picks the object there (input.CLICK_PX) ----------


def rest_over_the_fractal(gui: Input, x: float = 300, y: float = 150) -> None:
    gui._cursor_pos(None, x, y)
    frame(gui), frame(gui)
    assert not imgui.get_io().want_capture_mouse


def test_a_click_within_one_frame_is_a_pick_where_it_was_pressed(gui):
    rest_over_the_fractal(gui)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)
    gui._cursor_pos(None, 302, 151)  # a hand's jitter
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, 0)
    gui._cursor_pos(None, 320, 160)  # moving on after the release changes nothing
    taken = frame(gui)
    assert taken.clicks == [(300, 150)] and not taken.holding
    assert intents(taken, None, 1 / 60, HEIGHT)[-1] == do.PickAt(300, 150)
    assert frame(gui).clicks == []  # once


def test_a_press_held_over_frames_and_released_in_place_is_a_click_too(gui):
    rest_over_the_fractal(gui)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)
    assert frame(gui).holding
    gui._cursor_pos(None, 301, 152)
    assert frame(gui).clicks == []
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, 0)
    assert frame(gui).clicks == [(300, 150)]


def test_a_drag_looks_as_before_and_picks_nothing(gui):
    rest_over_the_fractal(gui)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)
    gui._cursor_pos(None, 304, 150)  # CLICK_PX away: a drag
    taken = frame(gui)
    assert taken.holding and taken.look == (4.0, 0.0) and taken.clicks == []
    gui._cursor_pos(None, 300, 150)  # back where it started: still a drag
    assert frame(gui).look == (-4.0, 0.0)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, 0)
    taken = frame(gui)
    assert taken.clicks == [] and not any(isinstance(i, do.PickAt) for i in intents(taken, None, 1 / 60, HEIGHT))
    # quicker than a frame, too
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)
    gui._cursor_pos(None, 310, 150)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, 0)
    taken = frame(gui)
    assert taken.look == (10.0, 0.0) and taken.clicks == []


def test_a_click_on_the_panel_or_with_the_right_button_picks_nothing(gui):
    rest_over_the_fractal(gui)
    gui._cursor_pos(None, 100, 150)  # onto the panel within one frame, and click there
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, 0)
    assert frame(gui).clicks == []
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)  # held on the panel over frames
    frame(gui)
    gui._cursor_pos(None, 300, 150)
    frame(gui)
    gui._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, 0)
    assert frame(gui).clicks == []
    rest_over_the_fractal(gui)
    gui._button(None, glfw.MOUSE_BUTTON_RIGHT, glfw.PRESS, 0)
    gui._button(None, glfw.MOUSE_BUTTON_RIGHT, glfw.RELEASE, 0)
    assert frame(gui).clicks == []
