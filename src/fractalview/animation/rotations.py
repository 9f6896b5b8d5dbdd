"""Orientations: unit quaternions (w, x, y, z), and a C1 curve through keyed ones.

A segment from q_i to q_i+1 is q(t) = q_i exp(v(t)): v is a rotation vector in key i's own frame, and
r_i = log(q_i^-1 q_i+1) the whole turn (at most half a turn: each key's sign is chosen next to the one
before it, so no segment takes the long way round). constant holds q_i; linear is slerp, v = e(u) r_i;
smooth is a cubic Hermite in v (Park and Ravani's construction): v(0) = 0, v(1) = r_i, v'(0) = omega_i and
v'(1) = J_r(r_i)^-1 omega_i+1, where omega_k is the angular velocity at key k in its own frame and J_r
the right Jacobian of SO(3). The angular velocity of q(t) is J_r(v) v', so at both ends it is the key's
omega: the orientation is C1 across every key. The omegas are the tangents of curves.py taken on the
turns per second r_j / h_j (a turn's vector is the same in both its end frames, since it is its axis).
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from .curves import Setting, eased, hermite_weights, segment, tangents


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw])


def conjugate(q: np.ndarray) -> np.ndarray:
    return np.array([q[0], -q[1], -q[2], -q[3]])


def exp(v: np.ndarray) -> np.ndarray:
    """The rotation by |v| radians about v."""
    angle = float(np.linalg.norm(v))
    if angle < 1e-12:
        return np.array([1.0, *(0.5 * v)]) / math.sqrt(1.0 + 0.25 * angle * angle)
    return np.array([math.cos(angle / 2), *(math.sin(angle / 2) / angle * v)])


def log(q: np.ndarray) -> np.ndarray:
    """The rotation vector of q, at most pi long (q and -q are one rotation)."""
    if q[0] < 0:
        q = -q
    s = float(np.linalg.norm(q[1:]))
    if s < 1e-12:
        return 2.0 * q[1:]
    return 2.0 * math.atan2(s, q[0]) / s * q[1:]


def from_matrix(m: np.ndarray) -> np.ndarray:
    """The unit quaternion of a rotation matrix (Shepperd: from its largest diagonal term)."""
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    elif m[0, 0] >= m[1, 1] and m[0, 0] >= m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [(m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s]
    elif m[1, 1] >= m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s]
    q = np.array(q)
    return q / np.linalg.norm(q)


def to_matrix(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _hat(v: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def right_jacobian_inverse(v: np.ndarray) -> np.ndarray:
    """J_r(v)^-1 = I + [v]/2 + (1/a^2 - cot(a/2) / (2a)) [v]^2, a = |v| (at most pi here)."""
    a = float(np.linalg.norm(v))
    k = 1.0 / 12.0 + a * a / 720.0 if a < 1e-4 else 1.0 / (a * a) - 1.0 / (2.0 * a * math.tan(a / 2.0))
    hat = _hat(v)
    return np.eye(3) + 0.5 * hat + k * hat @ hat


class RotationCurve:
    """Orientations keyed at strictly increasing times, each key's setting shaping the segment after it."""

    def __init__(self, times: Sequence[float], quaternions: Sequence[np.ndarray], settings: Sequence[Setting]):
        self.times, self.settings = list(times), list(settings)
        keyed = []
        for q in quaternions:
            q = np.asarray(q, np.float64) / np.linalg.norm(q)
            keyed.append(-q if keyed and float(np.dot(keyed[-1], q)) < 0 else q)
        self.quaternions = keyed
        self.turns = [log(multiply(conjugate(a), b)) for a, b in zip(keyed, keyed[1:])]
        rates = [r / (t1 - t0) for r, t0, t1 in zip(self.turns, self.times, self.times[1:])]
        self.rates = tangents(self.times, rates, self.settings) if rates else []
        self.ends = [right_jacobian_inverse(r) @ self.rates[j + 1] for j, r in enumerate(self.turns)]

    def at(self, t: float) -> np.ndarray:
        place = segment(self.times, t)
        if place is None:
            return self.quaternions[0] if t < self.times[0] else self.quaternions[-1]
        i, u = place
        interpolation, ease = self.settings[i]
        if interpolation == "constant":
            return self.quaternions[i]
        if interpolation == "linear":
            v = eased(u, ease) * self.turns[i]
        else:
            h = self.times[i + 1] - self.times[i]
            _, h10, h01, h11 = hermite_weights(u)
            v = h10 * h * self.rates[i] + h01 * self.turns[i] + h11 * h * self.ends[i]
        return multiply(self.quaternions[i], exp(v))
