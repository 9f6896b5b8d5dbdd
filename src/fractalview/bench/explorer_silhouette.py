"""The preview's silhouette against the true picture's (issue 26): does the coarse picture drawn while
moving show the shape where the converged picture will? Two intersection-over-union figures of hit masks:

    sampled   against the true picture's hit mask at the preview's own pixel centres (Renderer.render at
              the preview's size with footprint_height = the area's height: the same rays at the true
              threshold). The preview is meant to be a sparse sampling of the true picture: near 1.0.
    coverage  against the true full-size hit mask reduced to the preview's size by coverage (a preview
              pixel is covered where at least half its block is hit): how well the coarse picture shows
              the shape at its resolution. Thin scenes score lower: their detail is finer than a pixel.

The preview's hit mask is not in its 8-bit texture (colour only), so the preview job is drawn again with
the same program, scene, image and footprint into a framebuffer that also takes the shader's aux output
(ray length, -1 on a miss); its colour must match the texture the Viewer drew, which `same` records.
References are one sample (aa=1, aa_max=0), the preview's own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import moderngl
import numpy as np

from ..model.scene import Scene
from .accuracy import with_quality

SIZES = ((320, 180), (640, 360))  # the explorer's typical flying previews of 1280x720: a quarter and half the side
AREA = (1280, 720)


@dataclass
class Capture:
    """A preview the Viewer drew while moving: what it was of, and its colour as read back."""

    phase: str
    scene: Scene  # the scene of the frame (the reference is rendered from it)
    drawn: Scene  # what the preview job drew: the draft of it (Viewer.draft)
    image: tuple[int, int]  # the preview's size
    area: tuple[int, int]  # the fractal area's size
    colour: np.ndarray  # H x W x 3 uint8, row 0 at the top


def iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of two boolean masks of one shape; 1.0 where both are empty."""
    if a.shape != b.shape:
        raise ValueError(f"masks of different shapes: {a.shape} and {b.shape}")
    union = np.count_nonzero(a | b)
    return 1.0 if union == 0 else np.count_nonzero(a & b) / union


def coverage(hit: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """A full-size mask (H x W) reduced to `size` (w, h): a pixel is set where at least half of the full
    pixels whose centres fall in it are set (the preview scaled up covers that block)."""
    h_full, w_full = hit.shape
    w, h = size
    ix = np.minimum(((np.arange(w_full) + 0.5) * w / w_full).astype(int), w - 1)
    iy = np.minimum(((np.arange(h_full) + 0.5) * h / h_full).astype(int), h - 1)
    index = (iy[:, None] * w + ix[None, :]).ravel()
    hits = np.bincount(index, weights=hit.ravel().astype(np.float64), minlength=w * h)
    total = np.bincount(index, minlength=w * h)
    return (2.0 * hits >= total).reshape(h, w) & (total > 0).reshape(h, w)


def read_preview(view) -> np.ndarray:
    """GLView's preview as the Viewer drew it: the image's region only (not the column and row beyond),
    H x W x 3 uint8, row 0 at the top."""
    w, h = view.preview_size
    raw = view.preview_fbo.read(viewport=(0, 0, w, h), components=3)
    return np.frombuffer(raw, np.uint8).reshape(h, w, 3)[::-1]


def redraw(ctx: moderngl.Context, view, pair, drawn: Scene, image: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """(colour, hit) of the preview job of `image` size drawn again as GLView.run draws it (one more
    column and row, the area's footprint), into an 8-bit colour and a float aux attachment."""
    w, h = image
    colour = ctx.texture((w + 1, h + 1), 4)
    aux = ctx.texture((w + 1, h + 1), 4, dtype="f4")
    fbo = ctx.framebuffer(color_attachments=[colour, aux])
    try:
        ctx.disable(moderngl.BLEND)
        view.draw(pair, drawn, image, (0, -1, w + 1, h + 1), fbo, (0, 0), footprint_height=view.size[1])
        rgb = np.frombuffer(fbo.read(viewport=(0, 0, w, h), components=3), np.uint8).reshape(h, w, 3)[::-1]
        ray = np.frombuffer(fbo.read(viewport=(0, 0, w, h), components=4, attachment=1, dtype="f4"),
                            np.float32).reshape(h, w, 4)[::-1, :, 0]
    finally:
        view.renderer.target(1, 1).use()  # never release a bound framebuffer (Mesa leaves an error)
        fbo.release()
        colour.release()
        aux.release()
    return rgb.copy(), ray >= 0.0


def full_hit(renderer, scene: Scene, area: tuple[int, int]) -> np.ndarray:
    """The true picture's hit mask at the area's full size, one sample a pixel."""
    return renderer.render(with_quality(scene, aa=1, aa_max=0), *area, aovs=True).hit


def score(ctx, view, pair, renderer, capture: Capture, full: np.ndarray | None = None) -> dict:
    """A capture's two IoUs, and how much of its colour the redraw reproduced. `full`: full_hit of the
    capture's scene, where the caller has it already."""
    colour, hit = redraw(ctx, view, pair, capture.drawn, capture.image)
    sampled = renderer.render(with_quality(capture.scene, aa=1, aa_max=0), *capture.image, aovs=True,
                              footprint_height=capture.area[1]).hit
    covered = coverage(full if full is not None else full_hit(renderer, capture.scene, capture.area), capture.image)
    return {"phase": capture.phase, "image": capture.image, "iou_sampled": iou(hit, sampled),
            "iou_coverage": iou(hit, covered), "same": float(np.mean(np.all(colour == capture.colour, axis=-1))),
            "hit_share": float(hit.mean()), "hit": hit, "sampled": sampled, "covered": covered}


def median(values) -> float:
    values = [v for v in values if math.isfinite(v)]
    return float(np.median(values)) if values else math.nan


# --- every shipped scene --------------------------------------------------------------------------------

def shipped(ctx: moderngl.Context, paths, sizes=SIZES, area=AREA) -> list[dict]:
    """Each scene at t=0 in its own view, previewed as the Viewer previews (its draft, GLView.run) at each
    of `sizes` of an `area`: a row per scene and size."""
    from ..explorer.progressive import Job
    from ..explorer.viewer import Viewer
    from ..model.scene_io import load_scene
    from ..playback.evaluate import scene_at
    from ..rendering.renderer import Renderer

    rows = []
    renderer = Renderer(ctx)
    viewer = Viewer(ctx, renderer, 0.07)  # its programs and draft; the budget is not used
    try:
        for path in paths:
            scene = load_scene(path)
            scene = scene_at(scene, 0.0) if path.stem.startswith("anim_") else scene
            viewer.view.resize(area)
            pair = viewer.programs.get(scene)
            drawn = viewer.draft(scene)
            full = full_hit(renderer, scene, area)
            for size in sizes:
                viewer.view.run(Job("preview", size, (0, 0, *size)), pair, drawn)
                capture = Capture("still", scene, drawn, size, area, read_preview(viewer.view))
                got = score(ctx, viewer.view, pair, renderer, capture, full)
                rows.append({"scene": path.stem, "preview": f"{size[0]}x{size[1]}",
                             "iou_sampled": round(got["iou_sampled"], 3), "iou_coverage": round(got["iou_coverage"], 3),
                             "hit_share": round(got["hit_share"], 3), "same_colour": round(got["same"], 4)})
                print(f"  silhouette {path.stem:<34} {size[0]}x{size[1]}  sampled {got['iou_sampled']:.3f}  "
                      f"coverage {got['iou_coverage']:.3f}", flush=True)
    finally:
        viewer.view.resize((1, 1))
        renderer.target(1, 1).use()
    return rows


def report(rows: list[dict], machine: str) -> str:
    """The section "every shipped scene" of explorer-bench.md."""
    lines = [
        "## Preview silhouettes, every shipped scene",
        "",
        f"Each scene of scenes/ at t=0 in its own view, previewed as the Viewer previews while moving (its "
        f"draft, GLView.run, the area's footprint) at {' and '.join(f'{w}x{h}' for w, h in SIZES)} of a "
        f"{AREA[0]}x{AREA[1]} area (a quarter and a half of its side: the explorer's typical flying previews), "
        "against one sample of the true picture: IoU *sampled* (at the preview's pixel centres) and "
        "*coverage* (the full-size mask reduced), as in the sessions' column above. *hit*: the preview's "
        "share of pixels on the surface; *same colour*: the share of the redrawn preview's pixels equal to "
        f"the texture the Viewer drew (the hit mask is the redraw's). Machine: {machine}.",
        "",
        "| scene | preview | IoU sampled | IoU coverage | hit | same colour |",
        "|---|---|---:|---:|---:|---:|",
        *[f"| {r['scene']} | {r['preview']} | {r['iou_sampled']} | {r['iou_coverage']} | {r['hit_share']} | "
          f"{r['same_colour']} |" for r in rows],
        "",
    ]
    return "\n".join(lines)
