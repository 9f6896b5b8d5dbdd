"""TIFFs (issue 17: BigTIFF past 4 GB): tiff_stream writes tiled TIFFs and BigTIFFs that libtiff (through
Pillow) reads back sample for sample, and tiff_text reads the scene back from the description, in one
line for any hostile file."""

from __future__ import annotations

import io
import struct
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from fractalview import load_scene
from fractalview.formats import tiff_text
from fractalview.model.scene import SceneError
from fractalview.formats.tiff_stream import MARKER, TiffStream, needs_big
from conftest import ROOT, scene_of


def tiff(samples: np.ndarray, bit_depth: int, big: bool, description: str = "", rows: int = 100) -> bytes:
    buffer = io.BytesIO()
    stream = TiffStream(buffer, samples.shape[1], samples.shape[0], bit_depth, description, big=big)
    for top in range(0, len(samples), rows):
        stream.write_samples(samples[top:top + rows])
    stream.close()
    return buffer.getvalue()


@pytest.mark.parametrize("big", [False, True])
@pytest.mark.parametrize("bit_depth", [8, 16])
def test_libtiff_reads_every_sample_of_a_tiled_tiff_and_bigtiff(big, bit_depth):
    rng = np.random.default_rng(4)
    samples = rng.integers(0, 2**bit_depth, (270, 300, 3)).astype(np.uint16 if bit_depth == 16 else np.uint8)
    samples[:90] = 7  # tiles that compress, beside ones that do not; 300x270 leaves padded edge tiles
    data = tiff(samples, bit_depth, big, MARKER + "fractal = 'menger'\n", rows=37)
    assert data[:4] == (b"II+\0" if big else b"II*\0")
    image = Image.open(io.BytesIO(data))
    assert image.size == (300, 270) and image.tag_v2[270] == MARKER + "fractal = 'menger'\n"
    assert image.tag_v2[322] == 256 and image.tag_v2[259] == 8 and image.tag_v2[258] == (bit_depth,) * 3
    assert image.tag_v2[282] == 300 and image.tag_v2[283] == 300 and image.tag_v2[296] == 2  # 300 dpi
    read = np.asarray(image)
    # Pillow gives a 16-bit RGB TIFF as 8 bits, the high byte of each sample
    assert (read == (samples if bit_depth == 8 else (samples >> 8).astype(np.uint8))).all()


def test_a_file_that_could_pass_4_gb_is_a_bigtiff():
    assert not needs_big(16384, 9216, 8) and not needs_big(16384, 9216, 16)  # 0.45 and 0.9 GB at most
    assert needs_big(40000, 36000, 8) and needs_big(30000, 30000, 16)  # 4.3 and 5.4 GB


def test_a_tiff_stream_refuses_rows_that_do_not_fit():
    stream = TiffStream(io.BytesIO(), 4, 2)
    with pytest.raises(ValueError, match="rows of 4 x 3"):
        stream.write_samples(np.zeros((1, 5, 3)))
    with pytest.raises(ValueError, match="3 rows for a TIFF of 2"):
        stream.write_samples(np.zeros((3, 4, 3)))
    stream.write_samples(np.zeros((1, 4, 3)))
    with pytest.raises(ValueError, match="1 rows written of 2"):
        stream.close()


@pytest.mark.parametrize("big", [False, True])
def test_the_scene_comes_back_from_the_description(tmp_path, big):
    scene = scene_of("menger")
    from fractalview.model.scene_io import embedded_scene_text

    path = tmp_path / "s.tif"
    path.write_bytes(tiff(np.zeros((20, 30, 3), np.uint8), 8, big, MARKER + embedded_scene_text(scene)))
    assert load_scene(path) == scene


def big_endian_tiff(description: bytes) -> bytes:
    """A minimal big-endian classic TIFF with one tag, the description, stored apart (as another program
    might write one)."""
    header = b"MM\0*" + struct.pack(">I", 8)
    directory = struct.pack(">H", 1) + struct.pack(">HHII", 270, 2, len(description), 26) + struct.pack(">I", 0)
    return header + directory + description


def test_a_big_endian_tiff_is_read_too_and_another_programs_description_is_no_scene(tmp_path):
    path = tmp_path / "other.tif"
    path.write_bytes(big_endian_tiff((MARKER + "fractal = 'sierpinski'\n").encode() + b"\0"))
    assert load_scene(path).fractal == "sierpinski"
    path.write_bytes(big_endian_tiff(b"Created with GIMP\0"))
    with pytest.raises(SceneError, match=r"other\.tif: this TIFF carries no fractalview scene$"):
        load_scene(path)


def test_another_programs_long_description_is_no_scene_and_ours_that_long_is_refused(tmp_path):
    path = tmp_path / "ome.tif"
    for text, said in (("<OME>" + "x" * (2 << 20), "this TIFF carries no fractalview scene"),
                       (MARKER + "#" * (2 << 20), "unreadable TIFF: embedded scene is larger than 1 MB")):
        path.write_bytes(tiff(np.zeros((16, 16, 3), np.uint8), 8, False, text))
        with pytest.raises(SceneError, match=said):
            load_scene(path)


HOSTILE = {
    "cut short": (b"II*\0\x10", "the file ends inside the header"),
    "directory past the end": (b"II*\0" + struct.pack("<I", 10**6) + b"\0" * 8, "its directory at 1000000 lies outside"),
    "a billion tags": (b"II*\0" + struct.pack("<IH", 8, 60000) + b"\0" * 8, "a directory of 60000 tags"),
    "description past the end": (b"II*\0" + struct.pack("<IH", 8, 1) + struct.pack("<HHII", 270, 2, 500, 10**6)
                                 + b"\0" * 4, "its ImageDescription at 1000000 runs past the end"),
    "description of a gigabyte": (b"II*\0" + struct.pack("<IH", 8, 1) + struct.pack("<HHII", 270, 2, 2**30, 30)
                                  + b"\0" * 4, "its ImageDescription at 30 runs past the end"),
    "description not text": (b"II*\0" + struct.pack("<IH", 8, 1) + struct.pack("<HHII", 270, 3, 1, 0)
                             + b"\0" * 4, "ImageDescription is of type 3"),
    "description not utf-8": (b"II*\0" + struct.pack("<IH", 8, 1) + struct.pack("<HHI", 270, 2, 3) + b"\xff\xfe\0\0"
                              + b"\0" * 4, "not UTF-8"),
    "bigtiff cut short": (b"II+\0\x08\0\0\0\x10", "the file ends inside the header"),
    "bigtiff of 4-byte offsets": (b"II+\0" + struct.pack("<HHQ", 4, 0, 16), "a BigTIFF header with offsets of 4"),
}


@pytest.mark.parametrize("case", sorted(HOSTILE))
def test_hostile_tiffs_are_one_line_each(tmp_path, case):
    data, message = HOSTILE[case]
    path = tmp_path / "h.tif"
    path.write_bytes(data)
    with pytest.raises(SceneError) as refused:
        load_scene(path)
    assert message in str(refused.value) and "\n" not in str(refused.value), str(refused.value)
    assert str(refused.value).startswith(f"{path}: unreadable TIFF: ") or "carries no" in str(refused.value)


def test_a_tiff_through_a_pipe_is_one_line_asking_for_the_file(tmp_path):
    data = tiff(np.zeros((8, 8, 3), np.uint8), 8, False, MARKER + "fractal = 'menger'\n")
    code = "import sys; from fractalview.cli import main; sys.exit(main(['render', '/dev/stdin', '-o', sys.argv[1]]))"
    result = subprocess.run([sys.executable, "-c", code, str(tmp_path / "x.png")], input=data, capture_output=True,
                            timeout=60, cwd=ROOT)
    assert result.returncode == 2
    assert result.stderr.decode().strip().endswith("unreadable TIFF: its scene is at the end of the file: give "
                                                   "the file itself, not a stream"), result.stderr
    assert not tiff_text.find_scene(io.BytesIO(data), len(data)) is None


def test_render_writes_a_tiff_and_renders_again_from_it(tmp_path):
    out = tmp_path / "m.tif"
    run = lambda *args: subprocess.run([sys.executable, "-m", "fractalview", *map(str, args)],  # noqa: E731
                                       capture_output=True, text=True, timeout=120, cwd=ROOT)
    done = run("render", ROOT / "scenes/menger.toml", "-o", out, "--size", "40x24", "--bit-depth", "16")
    assert done.returncode == 0 and "tiled TIFF, 16-bit" in done.stdout, done.stderr
    assert Image.open(out).size == (40, 24) and load_scene(out) == scene_of("menger")
    again = run("render", out, "-o", tmp_path / "again.png", "--size", "40x24")
    assert again.returncode == 0, again.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["again.png", "m.tif"]
