"""The camera's frame, written once: from position, target and up, the unit forward, right and frame-up
vectors that core/camera.glsl spans the image with (the renderer's uniforms), and that the mesh benchmark
and the animation's camera path use too. (The explorer's camera moves keep their own, which tolerates a
camera flown onto its target.)"""

from __future__ import annotations

import math
from typing import Sequence

TYPE_CHECKING = False
if TYPE_CHECKING:
    import numpy as np


class FrameError(ValueError):
    """The camera has no frame: `key` ("target" or "up") says which value is at fault."""

    def __init__(self, key: str, message: str):
        super().__init__(message)
        self.key = key


def check_view(position: Sequence[float], target: Sequence[float], up: Sequence[float]) -> None:
    """The one rule for a camera that has a frame, in plain floats (a scene checks it without numpy): a
    FrameError when the target is (next to) the position, or up is parallel to the view (or zero)."""
    forward = [t - p for t, p in zip(target, position)]
    length = math.sqrt(sum(c * c for c in forward))
    if not 1e-9 * max(1.0, max(abs(c) for c in position)) < length < math.inf:
        raise FrameError("target", "must differ from the position")
    cross = (up[1] * forward[2] - up[2] * forward[1], up[2] * forward[0] - up[0] * forward[2],
             up[0] * forward[1] - up[1] * forward[0])
    if not math.sqrt(sum(c * c for c in cross)) > 1e-9 * length * math.sqrt(sum(c * c for c in up)):
        raise FrameError("up", "must not be parallel to the view direction (or zero)")


def view_frame(position: Sequence[float], target: Sequence[float], up: Sequence[float]
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(forward, right, frame_up), unit float64 vectors: right = forward x up, frame_up = right x forward.
    A FrameError where check_view finds none."""
    import numpy as np

    check_view(position, target, up)
    position = np.asarray(position, np.float64)
    forward = np.asarray(target, np.float64) - position
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(up, np.float64))
    right /= np.linalg.norm(right)
    return forward, right, np.cross(right, forward)
