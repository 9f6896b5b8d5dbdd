"""What a render returns: colour plus the arrays (AOVs) that tests and benchmarks read. A render asked
for its colour alone (render(..., aovs=False): the CLI, animate, the farm) leaves the AOVs None."""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np


@dataclass
class Frame:
    color: np.ndarray     # float32 H x W x 3, sRGB in [0, 1], row 0 at the top
    depth: np.ndarray | None = None     # float32 H x W, ray length to the hit, +inf where the ray missed
    steps: np.ndarray | None = None     # int32 H x W, march steps of the primary ray
    de_evals: np.ndarray | None = None  # int32 H x W, every DE evaluation of the pixel (march, normals, AO, shadows)
    iterations: np.ndarray | None = None  # int32 H x W, fractal iterations summed over all the pixel's DE evaluations
    normal: np.ndarray | None = None    # float32 H x W x 3, unit surface normal, 0 where the ray missed
    stage_evals: np.ndarray | None = None  # int32 H x W x 4, DE evaluations by stage: march, normal, shadows, occlusion
    samples: np.ndarray | None = None   # int32 H x W, anti-aliasing samples the pixel's colour averages
    # Only from render(..., linear=True), which reads two more outputs (EXR files):
    linear: np.ndarray | None = None    # float32 H x W x 3, the colour as shaded: linear, unclamped (HDR)
    occlusion: np.ndarray | None = None  # float32 H x W, ambient occlusion, 1 = none (and where AO is off or the ray missed)
    object_id: np.ndarray | None = None  # int32 H x W, the object hit (scenes of objects: depth first, from 0), -1 on a miss

    STAGES = ("march", "normal", "shadows", "occlusion")

    def crop(self, top: int, bottom: int, left: int, right: int) -> "Frame":
        """Rows top:bottom and columns left:right of every array the frame has."""
        return Frame(**{f.name: None if getattr(self, f.name) is None else getattr(self, f.name)[top:bottom, left:right]
                        for f in fields(self)})

    @property
    def hit(self) -> np.ndarray:
        return np.isfinite(self.depth)
