"""Issue 24, item 3: a picture renders again as it was. `fractalview render OUT.png -o again.png` takes the
size, region, bit depth and passes OUT.png records beside its scene (render_record.py); a flag given
overrides its field, and a damaged or forged record is one line naming the file and the field."""

from __future__ import annotations

import io
import struct
import zlib

import numpy as np
import pytest
from PIL import Image

from fractalview import cli
from fractalview.outputs import render_record
from fractalview.outputs.image_io import save_png
from fractalview.formats.png_stream import PngStream
from fractalview.model.scene_io import PNG_SCENE_KEY, embedded_scene_text, load_scene
from fractalview.formats.tiff_stream import MARKER, RECORD_TAG, TiffStream
from conftest import ROOT, scene_of

MENGER = str(ROOT / "scenes" / "menger.toml")


def render(*args) -> int:
    return cli.main(["render", *map(str, args)])


def png_samples(path) -> tuple[tuple, np.ndarray]:
    """IHDR and the samples of an RGB PNG of 8 or 16 bits, unfiltered by the spec (Pillow reads 16-bit
    RGB as 8 bits)."""
    data = path.read_bytes()
    pos, idat, ihdr = 8, b"", None
    while data[pos + 4:pos + 8] != b"IEND":
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        ihdr = struct.unpack(">IIBBBBB", body) if kind == b"IHDR" else ihdr
        idat += body if kind == b"IDAT" else b""
        pos += 12 + length
    width, height, depth = ihdr[:3]
    bpp = 3 * depth // 8
    stride, raw = width * bpp, zlib.decompress(idat)
    prior, rows = bytearray(stride), []
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a, b = line[i - bpp] if i >= bpp else 0, prior[i]
            c = prior[i - bpp] if i >= bpp else 0
            p = a + b - c
            predicted = [0, a, b, (a + b) // 2,
                         a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else b if abs(p - b) <= abs(p - c)
                         else c][kind]
            line[i] = (line[i] + predicted) & 0xFF
        rows.append(bytes(line))
        prior = line
    dtype = ">u2" if depth == 16 else np.uint8
    return ihdr, np.frombuffer(b"".join(rows), dtype).reshape(height, width, 3)


def test_a_16bit_png_renders_again_to_the_same_16bit_pixels_with_no_flags(tmp_path):
    first, again = tmp_path / "out.png", tmp_path / "again.png"
    assert render(MENGER, "-o", first, "--size", "200x120", "--bit-depth", "16") == 0
    assert render(first, "-o", again) == 0  # no flags: not 1280x720 at 8 bits
    (ihdr, samples), (ihdr_again, samples_again) = png_samples(first), png_samples(again)
    assert ihdr[:3] == ihdr_again[:3] == (200, 120, 16)
    assert samples.std() > 0 and np.array_equal(samples, samples_again)
    assert load_scene(again) == load_scene(first)


def test_flags_override_the_record_and_a_size_alone_is_all_of_the_image(tmp_path, capsys):
    first, again, whole = tmp_path / "out.png", tmp_path / "again.png", tmp_path / "whole.png"
    assert render(MENGER, "-o", first, "--size", "40x24", "--region", "8,4,16,12", "--bit-depth", "16") == 0
    assert render(first, "-o", again, "--bit-depth", "8") == 0  # the recorded size and region, 8 bits
    assert png_samples(again)[0][:3] == (16, 12, 8)
    assert render(first, "-o", whole, "--size", "20x12") == 0  # the recorded region is of 40x24: not used
    assert png_samples(whole)[0][:3] == (20, 12, 16)
    assert "wrote" in capsys.readouterr().out
    assert render(first, "-o", tmp_path / "farmed.png", "--workers", "2") == 2
    err = capsys.readouterr().err
    assert f"{first}: was rendered at 16 bits a channel" in err and "--bit-depth 8" in err and err.count("\n") == 1


def test_an_exr_renders_again_with_its_passes_and_passes_none_drops_them(tmp_path):
    OpenEXR = pytest.importorskip("OpenEXR")

    def channels(path):
        with OpenEXR.File(str(path), separate_channels=True) as exr:
            return {name: c.pixels.copy() for name, c in exr.channels().items()}

    first, again, plain = tmp_path / "out.exr", tmp_path / "again.exr", tmp_path / "plain.exr"
    assert render(MENGER, "-o", first, "--size", "32x20", "--passes", "depth,normal") == 0
    assert render(first, "-o", again) == 0
    had, has = channels(first), channels(again)
    assert set(had) == set(has) == {"R", "G", "B", "depth.Z", "normal.X", "normal.Y", "normal.Z"}
    assert all(np.array_equal(had[name], has[name]) for name in had) and had["R"].shape == (20, 32)
    assert render(first, "-o", plain, "--passes", "none") == 0
    assert set(channels(plain)) == {"R", "G", "B"} and channels(plain)["R"].shape == (20, 32)


def test_a_16bit_tiff_crop_renders_again_as_the_same_crop(tmp_path):
    first, again = tmp_path / "out.tif", tmp_path / "again.tif"
    assert render(MENGER, "-o", first, "--size", "48x32", "--region", "12,8,24,16", "--bit-depth", "16") == 0
    assert render(first, "-o", again) == 0
    with Image.open(first) as a, Image.open(again) as b:
        assert a.size == b.size == (24, 16) and a.tag_v2[258] == b.tag_v2[258] == (16, 16, 16)
        assert np.array_equal(np.asarray(a), np.asarray(b))  # Pillow: the high byte of each sample
    assert first.read_bytes() == again.read_bytes()  # every sample, the scene and the record


def forged_png(path, record: str | None, width: int = 8, height: int = 4):
    """A picture of the menger scene with `record` as its render record (None: none, as before it)."""
    texts = [(PNG_SCENE_KEY, embedded_scene_text(scene_of("menger")))]
    texts += [(render_record.PNG_KEY, record)] if record is not None else []
    with open(path, "wb") as handle:
        stream = PngStream(handle, width, height, 8, texts)
        stream.write(np.full((height, width, 3), 0.5, np.float32))
        stream.close()
    return path


@pytest.mark.parametrize("record, output, field", [
    ("size = [0, 120]", "x.png", "its render record's size: expected [WIDTH, HEIGHT] from 1 to 65535, got [0, 120] "
     "(give --size"),
    ("size = 'huge'", "x.png", "size: expected [WIDTH, HEIGHT]"),
    ("size = [8, 4.5]", "x.png", "size: expected"),
    ("size = [8, 4]\nregion = [6, 0, 4, 4]", "x.png", "region: expected [X, Y, W, H] within the 8x4 image"),
    ("size = [8, 4]\nbit_depth = 12", "x.png", "bit_depth: expected 8 or 16, got 12 (give --bit-depth"),
    ("size = [8, 4]\nbit_depth = true", "x.tif", "bit_depth: expected 8 or 16, got True"),
    ("size = [8, 4]\npasses = ['depth', '../x\\u001b[2J']", "x.exr", "passes: expected a list of depth, normal"),
    ("size = [", "x.png", "its render record is not TOML"),
    ("a = " + "[" * 3000, "x.png", "its render record is not TOML"),
    ("# " + "x" * 5000, "x.png", "its render record is larger than 4096 bytes"),
])
def test_a_forged_record_is_one_line_naming_the_file_and_the_field(tmp_path, capsys, record, output, field):
    picture = forged_png(tmp_path / "forged.png", record)
    assert render(picture, "-o", tmp_path / output) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"fractalview: error: {picture}: ") and field in err, err
    assert err.count("\n") == 1 and "\x1b" not in err
    assert not (tmp_path / output).exists()


def test_a_field_a_flag_replaces_is_not_used_and_an_unknown_key_is_ignored(tmp_path):
    picture = forged_png(tmp_path / "forged.png", "size = [0, 0]\nbit_depth = 99\nlater = {what = 'more'}")
    assert render(picture, "-o", tmp_path / "x.png", "--size", "8x4", "--bit-depth", "8") == 0
    future = forged_png(tmp_path / "future.png", "size = [12, 8]\nlater = {what = 'more'}")
    assert render(future, "-o", tmp_path / "y.png") == 0
    assert png_samples(tmp_path / "y.png")[0][:3] == (12, 8, 8)


def test_a_damaged_record_chunk_is_one_line(tmp_path, capsys):
    raw = forged_png(tmp_path / "ok.png", "size = [8, 4]").read_bytes()
    at = raw.index(render_record.PNG_KEY.encode()) + 30
    (tmp_path / "bad.png").write_bytes(raw[:at] + bytes([raw[at] ^ 1]) + raw[at + 1:])
    assert render(tmp_path / "bad.png", "-o", tmp_path / "x.png") == 2
    err = capsys.readouterr().err
    assert f"{tmp_path / 'bad.png'}: its render record cannot be read: bad CRC in chunk iTXt" in err


def test_an_older_picture_and_another_programs_tag_have_no_record(tmp_path):
    """Without a record a picture keeps today's defaults (1280x720, 8 bits): nothing is taken from it."""
    old = save_png(tmp_path / "old.png", np.zeros((4, 6, 3), np.float32), scene_of("menger"))
    assert render_record.read(old) is None and render_record.read(MENGER) is None
    buffer = io.BytesIO()
    stream = TiffStream(buffer, 16, 16, 8, MARKER + "fractal = 'menger'\n", record="another program's tag\n")
    stream.write_samples(np.zeros((16, 16, 3), np.uint8))
    stream.close()
    (tmp_path / "other.tif").write_bytes(buffer.getvalue())
    assert render_record.read(tmp_path / "other.tif") is None  # its text lacks the marker
    entry = struct.pack("<HH", RECORD_TAG, 2)  # the tag as ASCII: made another type, as another program's may be
    (tmp_path / "other.tif").write_bytes(buffer.getvalue().replace(entry, struct.pack("<HH", RECORD_TAG, 7)))
    assert render_record.read(tmp_path / "other.tif") is None
