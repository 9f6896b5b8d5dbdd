"""Image error of a render against a converged reference render of the same view."""

from __future__ import annotations

import math

import numpy as np

from ..rendering.frame import Frame
from .edges import edge_error
from .perceptual import flip_map, flip_summary


def image_error(frame: Frame, reference: Frame) -> dict[str, float]:
    """Colour error (mean absolute, PSNR), depth error where both hit, silhouette mismatch."""
    difference = np.abs(frame.color.astype(np.float64) - reference.color)
    mse = float((difference ** 2).mean())
    both = frame.hit & reference.hit
    depth = (np.abs(frame.depth[both] - reference.depth[both]) / reference.depth[both]) if both.any() else np.zeros(1)
    return {
        "colour_mae": float(difference.mean()),
        "psnr_db": 99.0 if mse == 0 else min(99.0, 10.0 * math.log10(1.0 / mse)),
        "depth_rel_error": float(depth.mean()),
        "silhouette_mismatch": float((frame.hit != reference.hit).mean()),
    }


def seen_error(colour: np.ndarray, reference: np.ndarray, edges: np.ndarray) -> dict[str, float]:
    """What a person sees of the difference: FLIP's mean and high percentile, and the colour error on the
    reference's edges (edges.edge_mask of its depth), where aliasing shows."""
    return {**flip_summary(flip_map(colour, reference)), "edge_mae": edge_error(colour, reference, edges)}


def pareto_front(times: list[float], errors: list[float]) -> list[bool]:
    """True for each point that no other point beats in both time and error."""
    front = []
    for i, (t, e) in enumerate(zip(times, errors)):
        dominated = any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for j, (t2, e2) in enumerate(zip(times, errors)) if j != i)
        front.append(not dominated)
    return front
