"""One renderer for the window and for headless use: programs per scene structure, uniforms per frame,
drawing in tiles (no single draw runs long enough for a GPU watchdog) and reading back colour and AOVs."""

from __future__ import annotations

import math
from typing import Callable, Iterator

import moderngl
import numpy as np

from ..compose import hybrid_build, light_build, tree_build
from ..compose.shader_build import (
    ShaderError,
    explain_compile_error,
    fragment_source,
    structure_key,
    vertex_source,
)
from ..library import catalog
from ..model import palettes
from ..model.camera_frame import view_frame
from ..model.scene import Scene
from . import adaptive_aa, cone, held_signals, lens
from .context import get_context
from .frame import Frame

OUTPUTS = 4  # colour, aux, normal, stage evaluations: the outputs of core/main.glsl
LINEAR, PASSES = 4, 5  # its further outputs, linear colour and (occlusion, object id): render(..., linear=True)
DEFAULT_TILE = 256  # pixels per tile side: about 30 ms per draw on llvmpipe
CONE_UNIT = 0  # texture unit of the cone pre-pass's output in the main pass
MASK_UNIT = 1  # texture unit of adaptive anti-aliasing's mask (adaptive_aa.MASK_DEFINE)
MAX_CONE_TEXELS = 1 << 20  # Renderer.prepare draws a region's whole pre-pass up to this many blocks
ProgressCallback = Callable[[int, int], None]


class Renderer:
    def __init__(self, ctx: moderngl.Context | None = None, library: str | None = None):
        """`library`: compose every program from this shaders/ folder instead of the package's (the
        scenes benchmark's baseline, an earlier version of the shaders)."""
        self.ctx = ctx or get_context()
        self.library = library
        self._programs: dict[str, tuple[moderngl.Program, moderngl.VertexArray]] = {}
        self._targets: dict[tuple, moderngl.Framebuffer] = {}
        self._masks: dict[tuple[int, int], moderngl.Texture] = {}  # adaptive anti-aliasing's, by tile size
        self.compilations = 0  # programs compiled so far: a slider drag must not add to this
        self._cone_drawn: tuple | None = None  # what the last pre-pass drew (see _cone_texture)

    # --- programs -------------------------------------------------------------------------------

    def program(self, scene: Scene, entry: str = "core/main.glsl",
                passes: tuple[str, ...] = ()) -> tuple[moderngl.Program, moderngl.VertexArray]:
        """The scene's program for `entry`; `passes`, the #defines of the renderer's passes it reads
        (shader_build.fragment_source): draw() asks for cone.DEFINE where it draws the cone pre-pass."""
        source = fragment_source(scene, entry, self.library, passes)
        cached = self._programs.get(source.key)  # by content: a reload that changed no file compiles nothing
        if cached is None:
            try:
                with held_signals.held():  # a stop mid-compile could crash llvmpipe: raised after it
                    program = self.ctx.program(vertex_shader=vertex_source(), fragment_shader=source.text)
            except moderngl.Error as exc:
                raise ShaderError(explain_compile_error(str(exc), source)) from None
            cached = (program, self.ctx.vertex_array(program, []))
            self._programs[source.key] = cached
            self.compilations += 1
        return cached

    def set_uniforms(self, program: moderngl.Program, scene: Scene, width: int, height: int,
                     footprint_height: int | None = None) -> None:
        """footprint_height: the height of the picture whose pixels size the epsilons, where that is not
        this width x height image (a coarse preview of a finer picture: that picture's)."""
        values = _camera_uniforms(scene.camera)
        values.update(lens.uniforms(scene.camera), **palettes.uniforms(scene.colouring["palette"]))
        values["u_resolution"] = (float(width), float(height))
        values["u_footprint_height"] = float(footprint_height or height)
        units = [] if scene.objects else [(catalog.fractals()[scene.fractal], scene.params)]
        if scene.objects:
            values.update(tree_build.uniforms(scene.objects, scene.colouring, scene.lighting))
        values.update(light_build.uniforms(scene.lights))
        units += [(catalog.sections()[name], getattr(scene, name)) for name in catalog.sections()
                  if getattr(scene, name) is not None]
        if scene.hybrid:  # each slot's parameters and range, under the slot's prefix
            values.update(hybrid_build.uniforms(scene))
        units += [(catalog.effects()[name], params) for name, params in scene.effects.items()]
        for unit, table in units:
            for param in unit.params:
                if param.uniform:
                    values[param.uniform] = param.uniform_value(table[param.key])
        for name, value in values.items():
            uniform = program.get(name, None)
            if uniform is not None:  # the driver drops uniforms the code does not use
                uniform.value = value

    # --- drawing --------------------------------------------------------------------------------

    def target(self, width: int, height: int, outputs: int = OUTPUTS) -> moderngl.Framebuffer:
        """An offscreen framebuffer with the first `outputs` float outputs of core/main.glsl (the shader
        writes the others nowhere)."""
        key = (width, height) if outputs == OUTPUTS else (width, height, outputs)
        if key not in self._targets:
            attachments = [self.ctx.texture((width, height), 4, dtype="f4") for _ in range(outputs)]
            self._targets[key] = self.ctx.framebuffer(color_attachments=attachments)
        return self._targets[key]

    def draw(self, scene: Scene, width: int, height: int, region: tuple[int, int, int, int],
             target: moderngl.Framebuffer, jitter: tuple[float, float] = (0.0, 0.0),
             entry: str = "core/main.glsl", mask: moderngl.Texture | None = None,
             lens_sample: tuple[float, float] = (0.0, 0.0), footprint_height: int | None = None) -> None:
        """Draw region (x, y, w, h) of the whole width x height image, y counted from the top,
        into the lower-left corner of `target`. A scene with [quality] cone gets the cone pre-pass first
        (for this region's blocks; drawn once for the samples of one region). mask: a w x h texture, 0
        where the draw leaves the target as it was (adaptive anti-aliasing's further samples). lens_sample:
        the sample's point of the lens (lens.sample), beside its jitter."""
        k = cone.block_size(scene) if entry == "core/main.glsl" else 0
        passes = (cone.passes(scene) if k else ()) + ((adaptive_aa.MASK_DEFINE,) if mask is not None else ())
        program, vao = self.program(scene, entry, passes)
        x, y, w, h = region
        origin = (x, height - y - h)  # GL counts from the lower left
        if k:
            self.cone_pass(scene, width, height, origin, (w, h), program)
        self.set_uniforms(program, scene, width, height, footprint_height)
        program["u_tile_origin"].value = (float(origin[0]), float(origin[1]))
        jitter_uniform = program.get("u_jitter", None)
        if jitter_uniform is not None:
            jitter_uniform.value = jitter
        lens_uniform = program.get("u_lens", None)
        if lens_uniform is not None:
            lens_uniform.value = lens_sample
        if mask is not None:
            mask.use(MASK_UNIT)
            program["u_sample_mask"].value = MASK_UNIT
        target.use()
        self.ctx.viewport = (0, 0, w, h)
        vao.render(moderngl.TRIANGLES, vertices=3)

    def render(self, scene: Scene, width: int, height: int, tile: int = DEFAULT_TILE,
               progress: ProgressCallback | None = None,
               sample_scene: Callable[[int], Scene] | None = None,
               region: tuple[int, int, int, int] | None = None, aovs: bool = True, linear: bool = False,
               footprint_height: int | None = None) -> Frame:
        """scene.quality["aa"] jittered samples per pixel, averaged. sample_scene(k), when given, is the
        scene sample k draws (motion blur: animation.sample_scenes); each must compile to scene's program,
        as the scenes of one animation do (keys drive uniforms only). region (x, y, w, h; y from the top):
        only that part of the width x height image, a w x h Frame; each pixel is what the whole image has
        there, since a pixel's ray depends on its place alone (the farm's poster tiles). aovs=False: the
        colour alone (the AOVs None), a quarter of the read-back and of the arrays to fill. linear=True:
        also Frame.linear (averaged as the colour is) and, with aovs, Frame.occlusion and .object_id, from
        two more outputs that other renders neither attach nor read (EXR files). footprint_height: the
        height of the finer picture this one is a coarse preview of, whose pixels then size the epsilons
        (set_uniforms), so that its rays hit where that picture's do."""
        if width < 1 or height < 1:
            raise ValueError(f"image size must be at least 1x1, got {width}x{height}")
        rx, ry, rw, rh = region if region is not None else (0, 0, width, height)
        if not (0 <= rx and 0 <= ry and rw >= 1 and rh >= 1 and rx + rw <= width and ry + rh <= height):
            raise ValueError(f"region {region} is not within the {width}x{height} image")
        samples = scene.quality["aa"]
        refine = adaptive_aa.adaptive(scene.quality)
        scenes = self._sample_scenes(scene, adaptive_aa.most_samples(scene.quality), sample_scene)
        colour = np.zeros((rh, rw, 3), np.float32)
        linear_colour = np.zeros((rh, rw, 3), np.float32) if linear else None
        passes = np.zeros((rh, rw, 2), np.float32) if linear and aovs else None
        reads = (tuple(range(OUTPUTS)) if aovs else (0,)) + ((LINEAR,) if linear else ()) + \
            ((PASSES,) if passes is not None else ())
        if aovs:
            aux = np.zeros((rh, rw, 4), np.float32)
            normal = np.zeros((rh, rw, 3), np.float32)
            stages = np.zeros((rh, rw, 4), np.float32)
            sample_counts = np.full((rh, rw), samples, np.int32)
        tiles = [(rx + x, ry + y, w, h) for x, y, w, h in _tiles(rw, rh, tile)]
        target = self.target(min(tile, rw), min(tile, rh), PASSES + 1 if linear else OUTPUTS)
        if sample_scene is None:  # one pre-pass for every tile and sample (a blurred sample needs its own)
            self.prepare(scene, width, height, (rx, ry, rw, rh))
        for done, (x, y, w, h) in enumerate(tiles, start=1):
            at = (slice(y - ry, y - ry + h), slice(x - rx, x - rx + w))
            stats = adaptive_aa.PixelStats(h, w) if refine else None
            linear_stats = adaptive_aa.PixelStats(h, w) if refine and linear else None
            for sample in range(samples):
                self.draw(scenes[sample], width, height, (x, y, w, h), target, _jitter(sample),
                          lens_sample=lens.sample(sample), footprint_height=footprint_height)
                outputs = {i: _read(target, i, w, h) for i in reads}
                if stats is not None:
                    stats.add(outputs[0][..., :3])
                else:
                    colour[at] += outputs[0][..., :3]
                if linear_stats is not None:
                    linear_stats.add(outputs[LINEAR][..., :3])
                elif linear:
                    linear_colour[at] += outputs[LINEAR][..., :3]
                if aovs and sample == 0:  # AOVs come from the pixel centre's ray
                    aux[at] = outputs[1]
                    normal[at] = outputs[2][..., :3]
                    stages[at] = outputs[3]
                    if passes is not None:
                        passes[at] = outputs[PASSES][..., :2]
            if stats is not None:
                self._refine(stats, scenes, width, height, (x, y, w, h), target, scene.quality, linear_stats)
                colour[at] = stats.mean()
                if linear_stats is not None:
                    linear_colour[at] = linear_stats.mean()
                if aovs:
                    sample_counts[at] = stats.count
            self.ctx.finish()
            if progress:
                progress(done, len(tiles))
        error = self.ctx.error
        if error != "GL_NO_ERROR":
            raise RuntimeError(f"OpenGL error after rendering: {error}")
        if samples > 1 and not refine:
            colour /= samples
            if linear:
                linear_colour /= samples
        if not aovs:
            return Frame(color=colour, linear=linear_colour)
        depth = np.where(aux[..., 0] < 0.0, np.inf, aux[..., 0]).astype(np.float32)
        return Frame(color=colour, depth=depth,
                     steps=aux[..., 1].astype(np.int32), de_evals=aux[..., 2].astype(np.int32),
                     iterations=aux[..., 3].astype(np.int32), normal=normal,
                     stage_evals=stages.astype(np.int32), samples=sample_counts, linear=linear_colour,
                     occlusion=None if passes is None else passes[..., 0].copy(),
                     object_id=None if passes is None else passes[..., 1].astype(np.int32))

    def _refine(self, stats: adaptive_aa.PixelStats, scenes: list[Scene], width: int, height: int,
                region: tuple[int, int, int, int], target: moderngl.Framebuffer, quality,
                linear: adaptive_aa.PixelStats | None = None) -> None:
        """Adaptive anti-aliasing of one drawn tile: rounds of further samples where the mean is still
        noisy (adaptive_aa.needs_more), each drawn with the round's mask so that the rest discards.
        linear: the linear colour's running sums, given the same samples (render(..., linear=True))."""
        w, h = region[2:]
        most, threshold = adaptive_aa.most_samples(quality), float(quality["aa_threshold"])
        count, mask = int(quality["aa"]), None
        while (n := adaptive_aa.round_size(count, most)) and \
                (mask := adaptive_aa.needs_more(stats, threshold, most, mask, region[:2])).any():
            texture = self._mask_texture(w, h)
            texture.write(np.ascontiguousarray(mask[::-1], dtype=np.uint8) * 255)  # GL rows run bottom-up
            for sample in range(count, count + n):
                self.draw(scenes[sample], width, height, region, target, _jitter(sample), mask=texture,
                          lens_sample=lens.sample(sample))
                stats.add(_read(target, 0, w, h)[..., :3], mask)
                if linear is not None:
                    linear.add(_read(target, LINEAR, w, h)[..., :3], mask)
            count += n

    def _mask_texture(self, width: int, height: int) -> moderngl.Texture:
        if (width, height) not in self._masks:
            texture = self.ctx.texture((width, height), 1, dtype="f1")
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._masks[(width, height)] = texture
        return self._masks[(width, height)]

    def prepare(self, scene: Scene, width: int, height: int, region: tuple[int, int, int, int]) -> None:
        """Draw the cone pre-pass for all of `region` (x, y, w, h; y from the top) ahead of its tiles, if
        the scene has one: one small draw, and one switch of framebuffers, instead of one per tile. The
        tiles' draws find their blocks in it (a draw outside it draws its own)."""
        k = cone.block_size(scene)
        x, y, w, h = region
        if k and -(-w // k) * -(-h // k) <= MAX_CONE_TEXELS:
            self._cone_drawn = None  # drawn now, even if the last one holds it: a benchmark times it
            self._cone_texture(scene, width, height, (x, height - y - h), (w, h), k)

    def _cone_texture(self, scene: Scene, width: int, height: int, origin: tuple[int, int],
                      size: tuple[int, int], k: int) -> tuple[moderngl.Framebuffer, tuple[int, int]]:
        """The pre-pass texture holding the blocks of the draw at `origin` (its lower-left pixel in GL's
        count) of `size`, and the block in its texel (0, 0): the one drawn last if it holds them (the
        other samples and tiles of a region), else one drawn now for these blocks. Each block's value
        depends on the block alone (cone.blocks), so it does not matter which draw made it."""
        bx, by, nx, ny = cone.blocks(*origin, *size, k)
        cone_program, cone_vao = self.program(scene, cone.ENTRY)
        inputs = (cone_program.glo, scene, width, height, k)
        if self._cone_drawn is not None:
            drawn_inputs, (dx, dy, dnx, dny) = self._cone_drawn
            if drawn_inputs == inputs and dx <= bx and dy <= by and bx + nx <= dx + dnx and by + ny <= dy + dny:
                return self._cone_target(dnx, dny), (dx, dy)
        target = self._cone_target(nx, ny)
        self.set_uniforms(cone_program, scene, width, height)
        cone_program["u_cone_block"].value = k
        cone_program["u_cone_origin"].value = (bx, by)
        target.use()
        self.ctx.viewport = (0, 0, nx, ny)
        cone_vao.render(moderngl.TRIANGLES, vertices=3)
        self._cone_drawn = (inputs, (bx, by, nx, ny))
        return target, (bx, by)

    def cone_pass(self, scene: Scene, width: int, height: int, origin: tuple[int, int], size: tuple[int, int],
                  program: moderngl.Program) -> None:
        """Draw (or reuse) the cone pre-pass of a draw's blocks and bind it for `program`, the main pass
        (compiled with cone.passes(scene)); origin: the draw's lower-left pixel in the whole image. It
        leaves another framebuffer bound and blending as it was: call it before binding the target and
        before enabling blending (the explorer's accumulation blends)."""
        k = cone.block_size(scene)
        target, first = self._cone_texture(scene, width, height, origin, size, k)
        target.color_attachments[0].use(CONE_UNIT)
        for name, value in (("u_cone_start", CONE_UNIT), ("u_cone_block", k), ("u_cone_origin", first)):
            uniform = program.get(name, None)
            if uniform is not None:
                uniform.value = value

    def _cone_target(self, nx: int, ny: int) -> moderngl.Framebuffer:
        # Kept, not released, as the probe's: x start distance, y the pre-pass's DE evaluations.
        key = ("cone", nx, ny)
        if key not in self._targets:
            texture = self.ctx.texture((nx, ny), 2, dtype="f4")
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._targets[key] = self.ctx.framebuffer(color_attachments=[texture])
        return self._targets[key]

    def cone_starts(self, scene: Scene, width: int, height: int) -> np.ndarray:
        """The cone pre-pass of the whole image, by block (cone.blocks; row 0 the bottom blocks, as GL
        counts): [..., 0] the start distance (1e30 where the block misses), [..., 1] its DE evaluations."""
        k = cone.block_size(scene)
        if not k:
            raise ValueError("the scene has no cone pre-pass ([quality] cone = 0, or a march_step effect)")
        self._cone_drawn = None  # this one, whole
        target, _ = self._cone_texture(scene, width, height, (0, 0), (width, height), k)
        _, _, nx, ny = cone.blocks(0, 0, width, height, k)
        raw = target.read(viewport=(0, 0, nx, ny), components=2, dtype="f4")
        return np.frombuffer(raw, np.float32).reshape(ny, nx, 2).copy()

    def _sample_scenes(self, scene: Scene, samples: int,
                       sample_scene: Callable[[int], Scene] | None) -> list[Scene]:
        """The scene of each sample, each checked once (not per tile) to be drawn by scene's program."""
        if sample_scene is None:
            return [scene] * samples
        key = structure_key(scene)  # what picks the program
        scenes = [sample_scene(k) for k in range(samples)]
        for k, other in enumerate(scenes):
            if structure_key(other) != key:
                raise ValueError(f"sample_scene({k}) needs another shader program than the scene's (another "
                                 "fractal, effect or option): the samples of one render differ in uniforms only")
        return scenes

    def _probe_target(self, width: int, height: int) -> moderngl.Framebuffer:
        # Kept, not released: releasing the bound framebuffer leaves GL_INVALID_OPERATION behind on Mesa.
        key = ("probe", width, height)
        if key not in self._targets:
            self._targets[key] = self.ctx.framebuffer(color_attachments=[self.ctx.texture((width, height), 4, dtype="f4")])
        return self._targets[key]

    def probe(self, scene: Scene, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The shader's DE and iteration count at each of N points (N x 3), as float32 and int32 arrays."""
        raw = self._probe_outputs(scene, points)
        return raw[:, 0].copy(), raw[:, 1].astype(np.int32)

    def probe_bound(self, scene: Scene) -> float:
        """The shader's scene_bound() for this scene (to check it against the reference's)."""
        return float(self._probe_outputs(scene, np.zeros((1, 3)))[0, 3])

    def _probe_outputs(self, scene: Scene, points: np.ndarray) -> np.ndarray:
        """core/probe.glsl's output per point: DE, iterations, orbit radius, scene_bound()."""
        points = np.asarray(points, np.float64).reshape(-1, 3)
        count = len(points)
        width = min(count, 1024)
        height = -(-count // width)
        high = np.zeros((height * width, 4), np.float32)
        high[:count, :3] = points
        low = np.zeros_like(high)  # what float32 loses: the double-precision probe adds it back
        low[:count, :3] = points - high[:count, :3]
        textures = [self.ctx.texture((width, height), 4, part.tobytes(), dtype="f4") for part in (high, low)]
        target = self._probe_target(width, height)
        try:
            program, vao = self.program(scene, "core/probe.glsl")
            self.set_uniforms(program, scene, width, height)
            for unit, (texture, name) in enumerate(zip(textures, ("u_probe_points", "u_probe_points_lo"))):
                texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
                texture.use(unit)
                if name in program:
                    program[name].value = unit
            target.use()
            self.ctx.viewport = (0, 0, width, height)
            vao.render(moderngl.TRIANGLES, vertices=3)
            raw = np.frombuffer(target.read(viewport=(0, 0, width, height), components=4, dtype="f4"),
                                np.float32).reshape(-1, 4)[:count]
        finally:
            for texture in textures:
                texture.release()
        return raw


def _tiles(width: int, height: int, tile: int) -> Iterator[tuple[int, int, int, int]]:
    for y in range(0, height, tile):
        for x in range(0, width, tile):
            yield x, y, min(tile, width - x), min(tile, height - y)


def _read(target: moderngl.Framebuffer, attachment: int, w: int, h: int) -> np.ndarray:
    raw = target.read(viewport=(0, 0, w, h), components=4, attachment=attachment, dtype="f4")
    return np.frombuffer(raw, np.float32).reshape(h, w, 4)[::-1]  # GL rows run bottom-up


def _jitter(sample: int) -> tuple[float, float]:
    """Sub-pixel offsets from the R2 low-discrepancy sequence; sample 0 is the pixel centre."""
    if sample == 0:
        return (0.0, 0.0)
    g = 1.32471795724474602596  # plastic number
    return ((sample / g) % 1.0 - 0.5, (sample / (g * g)) % 1.0 - 0.5)


def _camera_uniforms(camera) -> dict[str, object]:
    position = np.asarray(camera["position"], np.float64)
    forward, right, up = view_frame(position, camera["target"], camera["up"])
    return {
        "u_cam_pos": tuple(position), "u_cam_forward": tuple(forward), "u_cam_right": tuple(right),
        "u_cam_up": tuple(up), "u_world_up": tuple(np.asarray(camera["up"]) / np.linalg.norm(camera["up"])), "u_tan_half_fov": math.tan(math.radians(camera["fov"]) / 2.0),
    }
