"""Reference pictures: which scenes, at what size, and how close a render must come.

Regenerate after an intended change of the picture with `make reference-images`, look at them, commit.
They were made on Mesa llvmpipe; on other drivers the tolerance absorbs rounding, not changed pictures.
"""

from pathlib import Path

import numpy as np

FOLDER = Path(__file__).resolve().parent / "reference_images"
SCENES = ("mandelbulb", "menger")
SIZE = (96, 54)
MEAN_TOLERANCE = 0.01  # mean absolute difference per channel, colour in [0, 1]
PIXEL_TOLERANCE = 0.25  # no more than 1% of pixels may differ by more than this


def compare(actual: np.ndarray, expected: np.ndarray) -> tuple[float, float]:
    """Mean absolute difference, and the share of pixels that differ by more than PIXEL_TOLERANCE."""
    difference = np.abs(actual.astype(np.float32) - expected.astype(np.float32))
    return float(difference.mean()), float((difference.max(axis=2) > PIXEL_TOLERANCE).mean())


if __name__ == "__main__":
    import sys

    sys.path.insert(0, str(FOLDER.parent))
    import fractalview
    from conftest import scene_of

    for name in SCENES:
        frame = fractalview.render(scene_of(name), *SIZE)
        path = fractalview.save_png(FOLDER / f"{name}.png", frame.color, scene_of(name), overwrite=True)
        print(f"wrote {path}")
