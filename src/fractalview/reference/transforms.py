"""Float64 twins of shaders/core/transforms.glsl, shared by the reference DEs."""

from __future__ import annotations

import numpy as np


def rotation_xyz(degrees) -> np.ndarray:
    """The same matrix as rotation_xyz() in shaders/core/transforms.glsl (column vectors, Rz Ry Rx)."""
    ax, ay, az = np.radians(degrees)
    rx = np.array([[1, 0, 0], [0, np.cos(ax), -np.sin(ax)], [0, np.sin(ax), np.cos(ax)]])
    ry = np.array([[np.cos(ay), 0, np.sin(ay)], [0, 1, 0], [-np.sin(ay), 0, np.cos(ay)]])
    rz = np.array([[np.cos(az), -np.sin(az), 0], [np.sin(az), np.cos(az), 0], [0, 0, 1]])
    return rz @ ry @ rx
