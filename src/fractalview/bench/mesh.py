"""`fractalview bench mesh`: the ray-marched Menger sponge against a triangle mesh of the same sponge.

The mesh is built with NumPy from the level-n occupancy grid (3^n cells a side): every cube face whose
neighbour cell is empty becomes a quad (4 vertices with position and normal, 2 triangles), so hidden
interior faces are dropped. It is drawn with moderngl from the Menger scene's camera at the same size,
and compared in vertices, triangles, GPU buffer bytes, build time and frame time. Writes docs/mesh.md.
"""

from __future__ import annotations

import math
import statistics
import time
from pathlib import Path

import moderngl
import numpy as np

from ..compose.shader_build import fragment_source
from ..library import catalog
from ..library.paths import scenes_dir
from ..model.camera_frame import view_frame
from ..model.scene_io import load_scene
from ..outputs.image_io import save_png
from ..rendering.renderer import Renderer
from .effects import bare
from .timing import frame_seconds, machine_description

MESH_VERTEX = "bench/mesh.vert"    # the mesh's program: shaders/bench/, read through the library
MESH_FRAGMENT = "bench/mesh.frag"


def sponge_cells(level: int) -> np.ndarray:
    """Occupancy of the level-n sponge on a 3^n grid: a cell survives unless, at some level, two or more
    of its base-3 digits are the middle digit."""
    size = 3 ** level
    index = np.arange(size)
    keep = np.ones((size, size, size), bool)
    for k in range(level):
        middle = (index // 3 ** k) % 3 == 1
        count = middle[:, None, None].astype(np.int8) + middle[None, :, None] + middle[None, None, :]
        keep &= count < 2
    return keep


def sponge_mesh(level: int) -> tuple[np.ndarray, np.ndarray]:
    """Interleaved float32 vertices (x, y, z, nx, ny, nz) and uint32 triangle indices, in [-1, 1]^3."""
    cells = sponge_cells(level)
    size = cells.shape[0]
    step = 2.0 / size
    vertices, indices = [], []
    base = 0
    for axis in range(3):
        for sign in (-1, 1):
            neighbour = np.zeros_like(cells)  # is the cell beyond this face occupied?
            source = [slice(None)] * 3
            target = [slice(None)] * 3
            if sign > 0:
                source[axis], target[axis] = slice(1, None), slice(None, -1)
            else:
                source[axis], target[axis] = slice(None, -1), slice(1, None)
            neighbour[tuple(target)] = cells[tuple(source)]
            faces = np.argwhere(cells & ~neighbour).astype(np.float32)
            if len(faces) == 0:
                continue
            u, v = [a for a in range(3) if a != axis]
            corners = np.zeros((4, 3), np.float32)
            corners[:, axis] = 1.0 if sign > 0 else 0.0
            corners[:, u] = (0, 1, 1, 0)
            corners[:, v] = (0, 0, 1, 1)
            positions = (faces[:, None, :] + corners[None]) * step - 1.0
            normal = np.zeros(3, np.float32)
            normal[axis] = sign
            block = np.concatenate([positions, np.broadcast_to(normal, positions.shape)], axis=2)
            vertices.append(block.reshape(-1, 6))
            # Counter-clockwise seen from outside: corners run along u then v, and u x v is +axis
            # except for axis y (x cross z = -y).
            outward = sign * (-1 if axis == 1 else 1)
            quad = np.array([0, 1, 2, 0, 2, 3] if outward > 0 else [0, 2, 1, 0, 3, 2], np.uint32)
            offsets = base + 4 * np.arange(len(faces), dtype=np.uint32)
            indices.append((offsets[:, None] + quad[None]).reshape(-1))
            base += 4 * len(faces)
    return np.concatenate(vertices), np.concatenate(indices)


def view_projection(camera, aspect: float) -> np.ndarray:
    eye = np.asarray(camera["position"], np.float64)
    forward, right, up = view_frame(eye, camera["target"], camera["up"])
    view = np.identity(4)
    view[0, :3], view[1, :3], view[2, :3] = right, up, -forward
    view[:3, 3] = -view[:3, :3] @ eye
    f = 1.0 / math.tan(math.radians(camera["fov"]) / 2)
    near, far = 0.01, 100.0
    projection = np.zeros((4, 4))
    projection[0, 0], projection[1, 1] = f / aspect, f
    projection[2, 2], projection[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    projection[3, 2] = -1.0
    return (projection @ view).astype(np.float32)


def measure_mesh(renderer: Renderer, level: int, scene, width: int, height: int, runs: int) -> dict:
    ctx = renderer.ctx
    start = time.perf_counter()
    vertices, indices = sponge_mesh(level)
    build = time.perf_counter() - start
    program = ctx.program(vertex_shader=catalog.read_shader(MESH_VERTEX),
                          fragment_shader=catalog.read_shader(MESH_FRAGMENT))
    start = time.perf_counter()
    vbo, ibo = ctx.buffer(vertices.tobytes()), ctx.buffer(indices.tobytes())
    ctx.finish()
    upload = time.perf_counter() - start
    vao = ctx.vertex_array(program, [(vbo, "3f 3f", "in_position", "in_normal")], index_buffer=ibo,
                           index_element_size=4)
    program["u_view_projection"].write(view_projection(scene.camera, width / height).T.copy().tobytes())
    sun = np.asarray(scene.lighting["sun_direction"], np.float32)
    program["u_sun"].value = tuple(sun / np.linalg.norm(sun))
    colour = ctx.texture((width, height), 4)
    depth = ctx.depth_renderbuffer((width, height))
    fbo = ctx.framebuffer([colour], depth)

    def draw():
        fbo.use()
        ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        fbo.clear(0.75, 0.8, 0.85, 1.0, depth=1.0)
        vao.render(moderngl.TRIANGLES)
        ctx.finish()

    draw()
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        draw()
        times.append(time.perf_counter() - start)
    picture = np.frombuffer(fbo.read(components=3), np.uint8).reshape(height, width, 3)[::-1] / 255.0
    ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
    renderer.target(1, 1).use()  # Mesa flags releasing the bound framebuffer: bind another first
    row = {"level": level, "vertices": len(vertices), "triangles": len(indices) // 3,
           "buffer_bytes": vbo.size + ibo.size, "build_s": build, "upload_s": upload,
           "frame_ms": statistics.median(times) * 1000, "picture": picture}
    for obj in (vao, vbo, ibo, fbo, colour, depth, program):
        obj.release()
    return row


def run(folder: Path, levels: list[int], width: int, height: int, runs: int) -> int:
    renderer = Renderer()
    scene = bare(load_scene(scenes_dir() / "menger.toml"))  # both sides: one light, no AO or shadows
    rows = []
    for level in levels:
        print(f"  level {level}: building and drawing the mesh ...", flush=True)
        mesh = measure_mesh(renderer, level, scene, width, height, runs)
        marched_scene = scene.edited("params", "iterations", level)
        marched = frame_seconds(renderer, marched_scene, width, height, runs) * 1000
        mesh["marched_ms"] = marched
        rows.append(mesh)
        print(f"  level {level}: {mesh['vertices']:,} vertices, {mesh['triangles']:,} triangles, "
              f"{mesh['buffer_bytes'] / 1e6:.1f} MB, build {mesh['build_s']:.2f} s, mesh {mesh['frame_ms']:.1f} ms, "
              f"ray-marched {marched:.1f} ms")
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "mesh").mkdir(exist_ok=True)
    last = rows[-1]
    save_png(folder / "mesh" / f"mesh_level{last['level']}.png", last["picture"], overwrite=True)
    marched_frame = renderer.render(scene.edited("params", "iterations", last["level"]), width, height)
    save_png(folder / "mesh" / f"marched_level{last['level']}.png", marched_frame.color, overwrite=True)
    shader_bytes = len(fragment_source(scene).text)
    lines = [
        "# Surface against mesh: the Menger sponge", "",
        f"The Menger scene's view at {width}x{height}, drawn as a triangle mesh (hidden interior faces removed; "
        "4 vertices of position and normal, float32, per visible face; uint32 indices; depth test, back-face "
        "culling, one Lambert light) and ray-marched (the scene's shader without its effects: march, normal, "
        "Blinn-Phong and sky, at the same level). Frame time: median of "
        f"{runs} after a warm-up, perf_counter around the draw plus ctx.finish(). The ray marcher's memory is "
        f"its program: a {shader_bytes:,}-byte shader and a handful of uniforms, whatever the level.",
        "", f"Machine: {machine_description(renderer)}.", "",
        "| level | vertices | triangles | GPU buffers | mesh build | upload | mesh frame | ray-marched frame |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(f"| {r['level']} | {r['vertices']:,} | {r['triangles']:,} | {r['buffer_bytes'] / 1e6:.1f} MB | "
                     f"{r['build_s']:.2f} s | {r['upload_s']:.2f} s | {r['frame_ms']:.1f} ms | {r['marched_ms']:.1f} ms |")
    lines += ["", "For comparison, the paper behind this project reported 17.1 M vertices and 329.6 MB of mesh "
              "memory for the level-5 sponge, against about 1 MB for the ray marcher.", "",
              f"Level {last['level']}, mesh (left) and ray-marched (right):", "",
              f"![mesh](mesh/mesh_level{last['level']}.png) ![ray-marched](mesh/marched_level{last['level']}.png)", "",
              "Rerun: `fractalview bench mesh` (levels 1-4) or `--full` (adds level 5, about 1.5 GB of RAM)."]
    (folder / "mesh.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {folder / 'mesh.md'}")
    return 0
