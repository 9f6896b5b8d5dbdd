"""The camera's frame, written once: from position, target and up, the unit forward, right and frame-up
vectors that core/camera.glsl spans the image with (the renderer's uniforms), and that the mesh benchmark
and the animation's camera path use too. (The explorer's camera moves keep their own, which tolerates a
camera flown onto its target.)"""

from __future__ import annotations

from typing import Sequence

import numpy as np


class FrameError(ValueError):
    """The camera has no frame: `key` ("target" or "up") says which value is at fault."""

    def __init__(self, key: str, message: str):
        super().__init__(message)
        self.key = key


def view_frame(position: Sequence[float], target: Sequence[float], up: Sequence[float]
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(forward, right, frame_up), unit float64 vectors: right = forward x up, frame_up = right x forward.
    A FrameError when the target is (next to) the position or up is parallel to the view (or zero)."""
    position = np.asarray(position, np.float64)
    forward = np.asarray(target, np.float64) - position
    length = float(np.linalg.norm(forward))
    if not 1e-9 * max(1.0, float(np.abs(position).max())) < length < np.inf:
        raise FrameError("target", "must differ from the position")
    forward /= length
    up = np.asarray(up, np.float64)
    right = np.cross(forward, up)
    norm = float(np.linalg.norm(right))
    if not norm > 1e-9 * float(np.linalg.norm(up)):
        raise FrameError("up", "must not be parallel to the view direction (or zero)")
    right /= norm
    return forward, right, np.cross(right, forward)
