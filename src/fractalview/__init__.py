"""fractalview: sphere-traced 3D fractals. The Python API:

    scene = fractalview.load_scene("scenes/mandelbulb.toml")   # or a PNG that fractalview saved
    frame = fractalview.render(scene, 320, 180)                # .color .depth .steps ...
    fractalview.save_png("m.png", frame.color, scene)
"""

from __future__ import annotations

from .frame import Frame
from .image_io import save_png
from .scene import Scene, SceneError
from .scene_io import load_scene, save_scene

__all__ = ["Frame", "Scene", "SceneError", "load_scene", "save_scene", "save_png", "render", "default_renderer"]

_renderer = None


def default_renderer():
    """One renderer for the API, on the context current at first use (headless EGL when there is none)."""
    global _renderer
    if _renderer is None:
        from .renderer import Renderer

        _renderer = Renderer()
    return _renderer


def render(scene: Scene, width: int, height: int, **options) -> Frame:
    """Render a scene headless (or on the current context); options go to Renderer.render."""
    return default_renderer().render(scene, width, height, **options)
