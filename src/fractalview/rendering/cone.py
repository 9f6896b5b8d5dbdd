"""The cone pre-pass's decisions, without GL: whether a scene's render gets one, and which blocks a draw
needs. The pre-pass (shaders/core/cone_main.glsl) marches one cone per K x K block of pixels and hands
every ray of the block a start distance; the main pass, compiled with DEFINE, starts there.

Renderer.draw draws it before a region's main pass; the explorer's view (explorer/gl_view.py) before each
preview, tile and scratch draw, through Renderer.cone_pass, with programs asked for with passes(scene)."""

from __future__ import annotations

from ..compose.shader_build import effect_stages
from ..library import catalog

DEFINE = "CONE_PREPASS"  # compiled into the main pass: core/march.glsl starts at the pre-pass's distance
ENTRY = "core/cone_main.glsl"


def block_size(scene) -> int:
    """K of the scene's pre-pass, 0 for none: [quality] cone, unless an effect watches every march step
    (glow keeps the ray's closest approach: a ray that starts late, or not at all, would lose it) or
    marches rays of its own (`// @effect marches=true`)."""
    k = int(scene.quality["cone"])
    if scene.camera["aperture"] > 0.0:  # the cone holds rays from the eye; a lens starts them off it
        return 0
    effects = [catalog.effects()[name] for name in scene.effects]
    # march() starts every ray at the camera ray's start: wrong for rays an effect marches from a hit
    if k and any("march_step" in effect_stages(unit) or unit.attrs.get("marches") == "true" for unit in effects):
        return 0
    return k


def passes(scene) -> tuple[str, ...]:
    """The #defines of the renderer's passes the scene's main program reads (Renderer.program's passes)."""
    return (DEFINE,) if block_size(scene) else ()


def blocks(x: int, y: int, w: int, h: int, k: int) -> tuple[int, int, int, int]:
    """The blocks (first x, first y, count x, count y) that hold the pixels of a draw whose lower-left
    pixel is (x, y) in the whole image, counted from its lower left as GL and u_tile_origin count: block
    b holds the pixels b*K .. b*K+K-1, so a block is the same whatever the tiling."""
    bx, by = x // k, y // k
    return bx, by, (x + w - 1) // k - bx + 1, (y + h - 1) // k - by + 1
