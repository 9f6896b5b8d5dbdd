"""The maths of a track: eases, tangents, and curves through keyed values (numbers and vectors).

A track is keyed at strictly increasing times t_0 < t_1 < ...; each key's setting (interpolation, ease)
shapes the segment leaving it. On a segment [t_i, t_i+1], with u = (t - t_i) / h_i and h_i = t_i+1 - t_i:

- constant: the key's value, up to the next key.
- linear: p_i + e(u) (p_i+1 - p_i), e the ease: none u, in u^2, out 1 - (1 - u)^2, in_out 3u^2 - 2u^3;
  each is monotone on [0, 1] with e(0) = 0 and e(1) = 1, so an eased linear segment is monotone too.
- smooth: the cubic Hermite through p_i and p_i+1 with tangents m_i and m_i+1 (per second). Each key has
  one tangent, shared by the two segments that meet there, so a smooth track is C1. It is Catmull-Rom's,
  (p_i+1 - p_i-1) / (t_i+1 - t_i-1), keys unevenly spaced in time included: h m stays within the two
  neighbouring steps of value, so a key a moment after another cannot fling the curve far off (a tangent
  of the three-point kind would). At the first and last key, the slope of the one segment there. An ease
  on a smooth segment sets a tangent to zero instead (in: at the segment's start, out: at its end, in_out:
  both): the track comes to rest at that key from both sides, still C1. A constant segment next to a key
  is a jump, not a slope: the tangent there takes only the other side's.

Before the first key a track holds the first value, after the last the last; at a key's time it is that
key's value exactly (u = 0 there: the Hermite and the lerp then reduce to p_i, with no rounding).
"""

from __future__ import annotations

import math
from bisect import bisect_right
from typing import Any, Sequence

import numpy as np

Setting = tuple[str, str]  # (interpolation, ease) of the segment leaving a key

# e(u) and its slope at u = 0 and u = 1
_EASES = {
    "none": (lambda u: u, 1.0, 1.0),
    "in": (lambda u: u * u, 0.0, 2.0),
    "out": (lambda u: 1.0 - (1.0 - u) * (1.0 - u), 2.0, 0.0),
    "in_out": (lambda u: u * u * (3.0 - 2.0 * u), 0.0, 0.0),
}
EASES = tuple(_EASES)
INTERPOLATIONS = ("constant", "linear", "smooth")


def eased(u: float, ease: str) -> float:
    return _EASES[ease][0](u)


def hermite_weights(u: float) -> tuple[float, float, float, float]:
    """h00, h10, h01, h11: p(u) = h00 p0 + h10 h m0 + h01 p1 + h11 h m1."""
    u2, u3 = u * u, u * u * u
    return 2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u, -2 * u3 + 3 * u2, u3 - u2


def tangents(times: Sequence[float], slopes: Sequence[np.ndarray], settings: Sequence[Setting]) -> list[np.ndarray]:
    """One tangent per key (module docstring): slopes[j] is segment j's (p_j+1 - p_j) / h_j, or for a
    rotation its rotation vector per second; settings[j] is key j's."""
    n = len(times)
    zero = np.zeros_like(slopes[0]) if slopes else np.zeros(1)
    out = []
    for i in range(n):
        left = settings[i - 1] if i > 0 else None  # the segment arriving at key i
        right = settings[i] if i < n - 1 else None  # the segment leaving it
        sides = [j for j, side in ((i - 1, left), (i, right)) if side and side[0] != "constant"]  # a jump has no slope
        if (right and right[0] == "smooth" and right[1] in ("in", "in_out")) or \
                (left and left[0] == "smooth" and left[1] in ("out", "in_out")) or not sides:
            out.append(zero)
        elif len(sides) == 2:
            h0, h1 = times[i] - times[i - 1], times[i + 1] - times[i]
            out.append((h0 * slopes[i - 1] + h1 * slopes[i]) / (h0 + h1))
        else:
            out.append(slopes[sides[0]])
    return out


def segment(times: Sequence[float], t: float) -> tuple[int, float] | None:
    """(i, u) of the segment holding t, or None before the first key or from the last one on."""
    if t < times[0] or t >= times[-1]:
        return None
    i = bisect_right(times, t) - 1
    return i, (t - times[i]) / (times[i + 1] - times[i])


class Curve:
    """A numeric track: values (numbers or vectors, as float64 arrays) at strictly increasing times."""

    def __init__(self, times: Sequence[float], values: Sequence[Any], settings: Sequence[Setting]):
        self.times = list(times)
        self.values = [np.asarray(v, np.float64).reshape(-1) for v in values]
        self.settings = list(settings)
        slopes = [(self.values[j + 1] - self.values[j]) / (self.times[j + 1] - self.times[j])
                  for j in range(len(self.times) - 1)]
        self.tangents = tangents(self.times, slopes, self.settings) if slopes else []

    def at(self, t: float) -> np.ndarray:
        place = segment(self.times, t)
        if place is None:
            return self.values[0] if t < self.times[0] else self.values[-1]
        i, u = place
        interpolation, ease = self.settings[i]
        p0, p1 = self.values[i], self.values[i + 1]
        if interpolation == "constant":
            return p0
        if interpolation == "linear":
            return p0 + eased(u, ease) * (p1 - p0)
        h = self.times[i + 1] - self.times[i]
        h00, h10, h01, h11 = hermite_weights(u)
        return h00 * p0 + h10 * h * self.tangents[i] + h01 * p1 + h11 * h * self.tangents[i + 1]


def held(times: Sequence[float], values: Sequence[Any], t: float) -> Any:
    """A constant track of any values (a choice, a bool): the last key's at or before t, else the first."""
    return values[max(0, bisect_right(times, t) - 1)]


def wave(shape: str, x: float) -> float:
    """A periodic track's shape over one period (x in periods), from 0 at x = 0 up to 1 at x = 1/2."""
    x = x - math.floor(x)
    if shape == "sine":
        return 0.5 - 0.5 * math.cos(2.0 * math.pi * x)
    return 1.0 - abs(1.0 - 2.0 * x)  # triangle
