"""Adaptive anti-aliasing, without GL: which pixels of a tile get further samples.

Every pixel gets the scene's `aa` samples; with `aa_max` above it, a pixel whose mean colour is still
uncertain gets more, in rounds that double its count, until the standard error of its mean is under
`aa_threshold` in every channel (sRGB, the values a person sees) or it has `aa_max`. Edges, thin
branches and penumbrae take the samples; flat surface and sky stop at `aa`.

A pixel that stops is done for good (each round's mask lies inside the last), so every pixel's samples
are a prefix of the one jitter sequence and stay stratified. The mask takes whole 4x4 blocks (BLOCK).
The renderer draws a round's samples with MASK_DEFINE compiled in: masked-out pixels discard at once.
"""

from __future__ import annotations

import numpy as np

MASK_DEFINE = "SAMPLE_MASK"  # core/main.glsl discards pixels whose u_sample_mask texel is 0


def adaptive(quality) -> bool:
    return int(quality["aa_max"]) > int(quality["aa"])


def most_samples(quality) -> int:
    """The most samples any pixel of a render gets: what a motion-blurred render needs scenes for."""
    return max(int(quality["aa"]), int(quality["aa_max"]))


class PixelStats:
    """Running sum, sum of squares and count of each pixel's samples, for one tile (h x w x 3)."""

    def __init__(self, height: int, width: int):
        self.sum = np.zeros((height, width, 3), np.float64)
        self.sum_sq = np.zeros((height, width, 3), np.float64)
        self.count = np.zeros((height, width), np.int32)

    def add(self, colour: np.ndarray, mask: np.ndarray | None = None) -> None:
        """One sample's colour (h x w x 3); only where `mask` is True, if given."""
        colour = np.nan_to_num(colour.astype(np.float64))  # a NaN would poison the pixel for good
        if mask is None:
            self.sum += colour
            self.sum_sq += colour * colour
            self.count += 1
            return
        self.sum[mask] += colour[mask]
        self.sum_sq[mask] += colour[mask] ** 2
        self.count[mask] += 1

    def mean(self) -> np.ndarray:
        return (self.sum / np.maximum(self.count, 1)[..., None]).astype(np.float32)

    def standard_error(self) -> np.ndarray:
        """Per pixel, the largest channel's standard error of the mean (0 for fewer than 2 samples)."""
        n = np.maximum(self.count, 1)[..., None].astype(np.float64)
        variance = np.maximum(self.sum_sq - self.sum * self.sum / n, 0.0) / np.maximum(n - 1.0, 1.0)
        return np.sqrt(variance / n).max(axis=2) * (self.count >= 2)


def needs_more(stats: PixelStats, threshold: float, most: int, previous: np.ndarray | None,
               origin: tuple[int, int] = (0, 0)) -> np.ndarray:
    """The pixels that get the next round: every BLOCK x BLOCK block of the whole image (the tile's
    top-left pixel is `origin`, x and y from the top) that holds a noisy pixel, where under `most`
    samples, and (after the first round) only among those that had the last. A block's verdict depends
    on its own pixels alone, so a render's tiles, or a farm's, refine each block as the whole image would
    (where their edges fall on block edges)."""
    noisy = stats.standard_error() > threshold
    mask = _in_blocks(noisy, origin) & (stats.count < most)
    return mask if previous is None else mask & previous


# A pixel refined alone costs about as much as its whole 4x4 block: llvmpipe shades 4x4 blocks together
# (256x256 tile of the Mandelbulb, 20% of pixels masked in: 45 ms scattered, 20 in 2x2 blocks, 14 in
# 4x4, 14 in 8x8, against 49 for all and 5 for none), and a GPU its 2x2 quads and 8x4 warps. So the
# mask takes whole blocks, and every pixel of a block gets the samples its cost pays for (a noisy
# pixel's neighbours too, where a thin feature may have escaped all of their first samples alike).
BLOCK = 4


def _in_blocks(mask: np.ndarray, origin: tuple[int, int]) -> np.ndarray:
    h, w = mask.shape
    oy, ox = origin[1] % BLOCK, origin[0] % BLOCK  # the tile's first pixel within its block
    padded = np.zeros((-(-(h + oy) // BLOCK) * BLOCK, -(-(w + ox) // BLOCK) * BLOCK), bool)
    padded[oy:oy + h, ox:ox + w] = mask
    blocks = padded.reshape(padded.shape[0] // BLOCK, BLOCK, padded.shape[1] // BLOCK, BLOCK).any(axis=(1, 3))
    return np.repeat(np.repeat(blocks, BLOCK, axis=0), BLOCK, axis=1)[oy:oy + h, ox:ox + w]


def round_size(count: int, most: int) -> int:
    """Samples in the next round for pixels at `count`: as many again (the count doubles), up to `most`."""
    return max(0, min(count, most - count))
