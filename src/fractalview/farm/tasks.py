"""What a farm worker runs. Each worker process keeps one renderer (one EGL context of its own, its
programs compiled once) for all its tasks, on one thread of its own: a GL context is current on the
thread that made it, and a Dask worker may run tasks on several threads (--nthreads), so every render
goes through that one thread, one at a time.

A task takes its scenes as TOML text, with the user's formulas they use (formula_embed.carried: the
workers need not have the client's files), and gives back 8-bit sRGB pixels (image_io.to_8bit, as the
in-process path writes them): a quarter of the float colour's bytes to move, and the same bytes after.
"""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

_lock = threading.Lock()
_thread: ThreadPoolExecutor | None = None  # the one thread that owns the farm's GL context here
_renderer = None  # made on that thread, kept for every task


class OtherShaders(RuntimeError):
    """This worker composes another shader for the scene than the client did: another fractalview."""


def render_pixels(scene_toml: str, width: int, height: int, region: tuple[int, int, int, int] | None = None,
                  sample_tomls: tuple[str, ...] | None = None, shader_key: str | None = None,
                  formulas: dict[str, dict[str, str]] | None = None) -> np.ndarray:
    """The 8-bit pixels (h, w, 3) of `region` (x, y, w, h; default all) of the width x height image of
    the scene; sample_tomls: each AA sample's scene (motion blur), else every sample draws the scene.
    shader_key: the client's shader_build.fragment_source(scene).key, which this worker's must equal,
    so that a worker with other shaders (another version) fails its tasks rather than rendering else.
    formulas: formula_embed.carried(scene), each used as sent (formula_embed.use_sent)."""
    global _thread
    with _lock:
        if _thread is None:
            _thread = ThreadPoolExecutor(max_workers=1, thread_name_prefix="fractalview-render")
    return _thread.submit(_render, scene_toml, width, height, region, sample_tomls, shader_key, formulas).result()


def shader_key(scene) -> str:
    from ..compose.shader_build import fragment_source

    return fragment_source(scene).key


def _render(scene_toml: str, width: int, height: int, region, sample_tomls, expected_key, formulas) -> np.ndarray:
    from ..formulas.embed import use_sent
    from ..model.scene_io import scene_from_toml
    from ..outputs.image_io import to_8bit
    from ..rendering.context import new_headless_context
    from ..rendering.renderer import Renderer

    global _renderer
    if _renderer is None:
        _renderer = Renderer(new_headless_context())

    if formulas is not None:
        use_sent(formulas, "<farm task>")
    scene = scene_from_toml(scene_toml, "<farm task>")
    if expected_key is not None and shader_key(scene) != expected_key:
        raise OtherShaders("this worker composes another shader for the scene than the client: install the "
                           "same fractalview (and shaders/) on every worker")
    samples = [scene_from_toml(text, "<farm task sample>") for text in sample_tomls] if sample_tomls else None
    frame = _renderer.render(scene, width, height, region=region, aovs=False,
                             sample_scene=samples.__getitem__ if samples else None)
    return to_8bit(frame.color)
