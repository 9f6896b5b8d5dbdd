"""Programs for the explorer: the renderer's, looked up once per scene structure, with the last good
one kept drawing when a new one fails to compile (e.g. a shader file saved with a typo).

The explorer asks the renderer once per structure (shader_build.structure_key: fractal, hybrid formula,
effects, compile-time options) and per generation of the shader library (catalog.generation: a hot
reload bumps it). A source that fails is remembered, not retried every frame.
"""

from __future__ import annotations

from ..compose.shader_build import ShaderError, structure_key
from ..library import catalog
from ..library.preprocessor import PreprocessError
from ..model.scene import Scene
from ..rendering import cone
from ..rendering.renderer import Renderer


class Programs:
    def __init__(self, renderer: Renderer):
        self.renderer = renderer
        self.error = ""  # the latest compile problem, shaders/FILE:LINE first; empty when all is well
        self._known: dict[tuple, object] = {}  # key -> (program, vao) or an error string
        self._last_good = None
        self._last_key = None

    @property
    def generation(self) -> int:
        return catalog.generation()

    def get(self, scene: Scene):
        """(program, vao) for the scene, or the last good pair (None before any) if it does not compile."""
        key = self._key(scene)
        found = self._known.get(key)
        if found is None:
            self._known = {k: v for k, v in self._known.items() if k[0] == key[0]}  # a reload's: stale
            try:
                found = self.renderer.program(scene, passes=cone.passes(scene))
            except (ShaderError, PreprocessError, FileNotFoundError) as exc:
                found = str(exc) or type(exc).__name__
            self._known[key] = found
        if isinstance(found, str):
            self.error = found
            return self._last_good
        self.error = ""
        self._last_good = found
        return found

    def fresh(self, scene: Scene) -> bool:
        """True if the scene's program was not used for the previous frame (so its first draw pays
        the shader JIT and should not be taken as a timing)."""
        key = self._key(scene)
        fresh, self._last_key = key != self._last_key, key
        return fresh

    def compiles(self, scene: Scene) -> bool:
        """True when the next get() for the scene compiles (a new structure, or the shaders changed):
        the window says "compiling" for a frame before it blocks on that."""
        return self._key(scene) not in self._known

    def _key(self, scene: Scene) -> tuple:
        return (self.generation, *structure_key(scene), cone.passes(scene))
