"""Colour spaces for palettes: sRGB (what a colour picker shows), linear RGB (what the shader lights) and
OKLab (Björn Ottosson, 2020), where gradients are mixed.

Why OKLab: its lightness is perceptual, so between two stops a gradient's lightness moves evenly. Mixed
in linear RGB, navy -> white is already at OKLab lightness 0.63 a quarter of the way (0.39 in OKLab, of
0.18 -> 1) and most of the segment looks pale; black -> white is 0.74 in sRGB halfway. Mixed in sRGB, the
steps look more even but hue and saturation dip between saturated stops. OKLab keeps lightness and hue
moving steadily between the stops a palette's designer placed. core/oklab.glsl is the shader's copy of
to_linear; the shader gets the stops already in OKLab, so it pays one conversion per lookup.
"""

from __future__ import annotations

import numpy as np

# Ottosson's matrices: linear sRGB -> LMS, and cube-rooted LMS -> Lab; and their inverses.
_LMS = np.array([[0.4122214708, 0.5363325363, 0.0514459929],
                 [0.2119034982, 0.6806995451, 0.1073969566],
                 [0.0883024619, 0.2817188376, 0.6299787005]])
_LAB = np.array([[0.2104542553, 0.7936177850, -0.0040720468],
                 [1.9779984951, -2.4285922050, 0.4505937099],
                 [0.0259040371, 0.7827717662, -0.8086757660]])
_LAB_INV = np.array([[1.0, 0.3963377774, 0.2158037573],
                     [1.0, -0.1055613458, -0.0638541728],
                     [1.0, -0.0894841775, -1.2914855480]])
_LMS_INV = np.array([[4.0767416621, -3.3077115913, 0.2309699292],
                     [-1.2684380046, 2.6097574011, -0.3413193965],
                     [-0.0041960863, -0.7034186147, 1.7076147010]])


def srgb_to_linear(c) -> np.ndarray:
    c = np.asarray(c, np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def linear_to_srgb(c) -> np.ndarray:
    """As the shader's encode_srgb: clamped to 0..1 first."""
    c = np.clip(np.asarray(c, np.float64), 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1.0 / 2.4) - 0.055)


def from_linear(rgb) -> np.ndarray:
    """Linear RGB (..., 3) -> OKLab (..., 3)."""
    lms = np.asarray(rgb, np.float64) @ _LMS.T
    return np.cbrt(lms) @ _LAB.T


def to_linear(lab) -> np.ndarray:
    """OKLab (..., 3) -> linear RGB (..., 3); out-of-gamut mixes may leave 0..1 (the shader clamps)."""
    lms = np.asarray(lab, np.float64) @ _LAB_INV.T
    return (lms ** 3) @ _LMS_INV.T
