"""fractalview: sphere-traced 3D fractals. The Python API:

    scene = fractalview.load_scene("scenes/mandelbulb.toml")   # or a PNG that fractalview saved
    frame = fractalview.render(scene, 320, 180)                # .color .depth .steps ...
    fractalview.save_png("m.png", frame.color, scene)
    frame = fractalview.render(scene, 320, 180, linear=True)   # + .linear .occlusion .object_id
    fractalview.save_exr("m.exr", frame, scene, passes=("depth", "normal"))  # a tiled EXR
    still = fractalview.scene_at(scene, 2.5)                   # an animated scene at t = 2.5 s

The names load on first use (PEP 562), so that `import fractalview` costs nothing: the command line
imports this package before it can catch a Ctrl-C, and `fractalview list` needs no numpy.
"""

# No imports at all, not even `from __future__` (which imports the module __future__): each import here
# is a moment when a Ctrl-C would print a traceback from inside this file.
TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (type checkers know the name)
if TYPE_CHECKING:
    from .model.scene import Scene, SceneError
    from .model.scene_io import load_scene, save_scene
    from .playback import frame_times, sample_scenes, scene_at
    from .outputs.exr_io import save_exr
    from .outputs.image_io import save_png
    from .rendering.frame import Frame

__all__ = ["Frame", "Scene", "SceneError", "load_scene", "save_scene", "save_png", "save_exr", "render",
           "default_renderer", "scene_at", "frame_times", "sample_scenes", "object_edits"]

_LAZY = {"Frame": "rendering.frame", "save_png": "outputs.image_io", "save_exr": "outputs.exr_io",
         "Scene": "model.scene", "SceneError": "model.scene", "load_scene": "model.scene_io",
         "save_scene": "model.scene_io", "scene_at": "playback", "frame_times": "playback",
         "sample_scenes": "playback"}

_MODULES = {"object_edits": "model.object_edits"}  # modules of the API: `from fractalview import object_edits`

_renderer = None


def __getattr__(name: str):
    module = _LAZY.get(name) or _MODULES.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib

    loaded = importlib.import_module(f".{module}", __name__)
    value = loaded if name in _MODULES else getattr(loaded, name)
    globals()[name] = value  # once loaded, an ordinary attribute
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


def default_renderer():
    """One renderer for the API, on the context current at first use (headless EGL when there is none)."""
    global _renderer
    if _renderer is None:
        from .rendering.renderer import Renderer

        _renderer = Renderer()
    return _renderer


def render(scene: "Scene", width: int, height: int, **options) -> "Frame":
    """Render a scene headless (or on the current context); options go to Renderer.render."""
    return default_renderer().render(scene, width, height, **options)
