"""A folder of frames from `fractalview animate OUT_DIR/` as one looping GIF (make clip): for showing an
animation where a video does not play, such as the README."""

from __future__ import annotations

import sys
from pathlib import Path

from PIL import Image


def main(folder: str, output: str, fps: float) -> int:
    frames = sorted(Path(folder).glob("frame_*.png"))
    if not frames:
        print(f"frames_to_gif: no frame_*.png in {folder}", file=sys.stderr)
        return 2
    images = [Image.open(path).convert("RGB").quantize(colors=64, method=Image.Quantize.MEDIANCUT)
              for path in frames]
    images[0].save(output, save_all=True, append_images=images[1:], duration=round(1000 / fps), loop=0,
                   optimize=True)
    print(f"wrote {output}: {len(images)} frames, {Path(output).stat().st_size / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1], sys.argv[2], float(sys.argv[3])))
