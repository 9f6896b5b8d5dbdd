"""The explorer's input, on an imgui context without a window: whether a mouse press belongs to the
fractal (a drag that looks or orbits) or to the panel is decided from where the pointer is in the frame
that sees the press, not in the frame before it."""

from __future__ import annotations

import glfw
import pytest
from imgui_bundle import imgui

from fractalview.explorer.input import Input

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
