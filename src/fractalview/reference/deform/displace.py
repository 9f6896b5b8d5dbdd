"""Float64 reference for shaders/deform/displace.glsl: d + amplitude g(frequency p), g a sine lattice
or value noise whose integer hash is computed in uint32 as the shader computes it."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

FIELDS = ("sine", "noise")
NOISE_SLOPE = 2.0 * np.sqrt(3.0)  # |grad| of the value noise per lattice unit (see the GLSL file)


def _corner(cell: np.ndarray) -> np.ndarray:
    u = (cell + 65536).astype(np.uint32)
    h = (u[:, 0] * np.uint32(0x8DA6B343)) ^ (u[:, 1] * np.uint32(0xD8163841)) ^ (u[:, 2] * np.uint32(0xCB1AB31F))
    h ^= h >> np.uint32(16)
    h *= np.uint32(0x7FEB352D)
    h ^= h >> np.uint32(15)
    h *= np.uint32(0x846CA68B)
    h ^= h >> np.uint32(16)
    return (h >> np.uint32(8)).astype(np.float64) * (2.0 / 16777215.0) - 1.0


def noise(q: np.ndarray) -> np.ndarray:
    q = np.clip(q, -60000.0, 60000.0)
    cell = np.floor(q)
    t = q - cell
    w = t * t * (3.0 - 2.0 * t)
    c = cell.astype(np.int64)
    value = np.zeros(len(q))
    for corner in np.ndindex(2, 2, 2):
        weight = np.prod(np.where(np.array(corner, bool), w, 1.0 - w), axis=1)
        value += weight * _corner(c + np.array(corner))
    return value


def field(points, params: Mapping[str, Any]) -> np.ndarray:
    q = float(params["frequency"]) * np.array(points, np.float64).reshape(-1, 3)
    if params["field"] == "noise":
        return noise(q)
    return np.sin(q[:, 0]) * np.sin(q[:, 1]) * np.sin(q[:, 2])


def displace(points, d, params: Mapping[str, Any]) -> np.ndarray:
    return np.asarray(d, np.float64) + float(params["amplitude"]) * field(points, params)


def lipschitz(radius: float, params: Mapping[str, Any]) -> float:
    slope = NOISE_SLOPE if params["field"] == "noise" else 1.0
    return 1.0 + abs(float(params["amplitude"])) * float(params["frequency"]) * slope


def bound(radius: float, params: Mapping[str, Any]) -> float:
    return radius + abs(float(params["amplitude"]))
