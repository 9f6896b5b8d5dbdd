"""Final renders (issue 14's outputs): 16-bit PNGs and EXRs of linear colour with passes as layers, each
carrying its scene, so that `fractalview render OUT -o again.png` and load_scene reopen it; and every
mistake (a pass, a bit depth, a damaged or hostile file) one line, with nothing the user had lost."""

from __future__ import annotations

import os
import struct
import subprocess
import sys
import threading
import zlib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import fractalview
from fractalview.outputs import passes as pass_names
from fractalview.formats import png16, png_stream
from fractalview.model.camera_frame import view_frame
from fractalview.outputs.exr_io import save_exr
from fractalview.rendering.frame import Frame
from fractalview.outputs.image_io import save_png
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_io import EXR_SCENE_KEY, PNG_SCENE_KEY, load_scene, scene_to_toml
from conftest import ROOT, cli, scene_of

OpenEXR = pytest.importorskip("OpenEXR")
W, H = 24, 14
ALL_PASSES = ("depth", "normal", "ao", "steps", "object_id")
CHANNELS = {"R", "G", "B", "depth.Z", "normal.X", "normal.Y", "normal.Z", "ao.Y", "steps.Y", "object_id.Y"}


def run(*args):
    return cli(*args)  # in this process: conftest.cli


def one_line_error(result, *expected: str) -> None:
    assert result.returncode == 2, result.stderr
    assert result.stderr.count("\n") == 1 and result.stderr.startswith("fractalview: error: "), result.stderr
    for text in expected:
        assert text in result.stderr, result.stderr


def refused(path: Path, *expected: str) -> str:
    with pytest.raises(SceneError) as caught:
        load_scene(path)
    message = str(caught.value)
    assert message.isprintable() and len(message) < 500, message
    for text in expected:
        assert text in message, message
    return message


def exr_channels(path: Path) -> tuple[dict, dict[str, np.ndarray]]:
    with OpenEXR.File(str(path), separate_channels=True) as exr:
        return dict(exr.header()), {name: channel.pixels for name, channel in exr.channels().items()}


def encode_srgb(linear: np.ndarray) -> np.ndarray:
    """core/lighting.glsl's encode_srgb, in NumPy."""
    c = np.clip(linear, 0.0, 1.0)
    return np.where(c < 0.0031308, 12.92 * c, 1.055 * c ** (1.0 / 2.4) - 0.055)


# --- 16-bit PNG -----------------------------------------------------------------------------------------

def decode_png16(data: bytes) -> tuple[tuple, np.ndarray, dict[str, str]]:
    """IHDR, the pixels and the iTXt texts of an RGB PNG, decoded by the spec (all five filters),
    independently of png16 (and of Pillow, which reads 16-bit RGB as 8 bits)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, texts, ihdr = 8, b"", {}, None
    while True:
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        assert zlib.crc32(kind + body) == struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])[0]
        pos += 12 + length
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"iTXt":
            keyword, rest = body.split(b"\0", 1)
            assert rest[:2] == b"\0\0"
            texts[keyword.decode()] = rest[2:].split(b"\0", 2)[2].decode()
        elif kind == b"IEND":
            break
    width, height = ihdr[:2]
    raw, stride, bpp = zlib.decompress(idat), width * 6, 6
    prior, rows = bytearray(stride), []
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prior[i], (prior[i - bpp] if i >= bpp else 0)
            if kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                predicted = a if pa <= pb and pa <= pc else b if pb <= pc else c
            else:
                predicted = [0, a, b, (a + b) // 2][kind]
            line[i] = (line[i] + predicted) & 0xFF
        rows.append(bytes(line))
        prior = line
    return ihdr, np.frombuffer(b"".join(rows), ">u2").reshape(height, width, 3), texts


def test_a_16bit_png_holds_every_sample_and_its_scene(tmp_path, monkeypatch):
    """Bands and IDAT chunks cut small, so that a row's filter reaches across a band's edge and the
    zlib stream spans many chunks; values outside [0, 1] and NaN are clamped as in 8-bit PNGs."""
    monkeypatch.setattr(png16, "BAND_ROWS", 7)
    monkeypatch.setattr(png_stream, "IDAT_BYTES", 100)
    rng = np.random.default_rng(14)
    colour = rng.uniform(-0.1, 1.1, (23, 9, 3)).astype(np.float32)
    colour[:, :4] = np.linspace(0.2, 0.21, 4 * 23 * 3).reshape(23, 4, 3)  # a gradient 8 bits cannot hold
    colour[3, 3] = np.nan
    scene = scene_of("menger")
    path = save_png(tmp_path / "m16.png", colour, scene, bit_depth=16)
    ihdr, samples, texts = decode_png16(path.read_bytes())
    assert ihdr == (9, 23, 16, 2, 0, 0, 0)
    expected = (np.clip(np.nan_to_num(colour), 0, 1) * 65535 + 0.5).astype(np.uint16)
    assert (samples == expected).all()
    assert len(np.unique(samples[:, :4])) > len(np.unique(samples[:, :4] >> 8)) * 4  # more than 8 bits' worth
    assert texts == {PNG_SCENE_KEY: scene_to_toml(scene)}
    assert load_scene(path) == scene
    with Image.open(path) as image:  # another decoder: Pillow keeps the high byte of each sample
        assert image.size == (9, 23)
        assert (np.asarray(image.convert("RGB")) == expected >> 8).all()


def test_16bit_needs_float_pixels_and_8_or_16_bits(tmp_path):
    with pytest.raises(ValueError, match="16-bit PNG needs float pixels"):
        save_png(tmp_path / "x.png", np.zeros((2, 2, 3), np.uint8), bit_depth=16)
    with pytest.raises(ValueError, match="bit depth is 8 or 16, got 12"):
        save_png(tmp_path / "x.png", np.zeros((2, 2, 3), np.float32), bit_depth=12)
    assert not (tmp_path / "x.png").exists()


def test_a_damaged_16bit_png_is_one_line(tmp_path):
    good = save_png(tmp_path / "good.png", np.full((6, 5, 3), 0.5, np.float32), scene_of("kifs"), bit_depth=16)
    raw = good.read_bytes()
    bad = tmp_path / "bad.png"
    bad.write_bytes(raw[:-12])  # no IEND
    refused(bad, f"{bad}: unreadable PNG: no IEND chunk")
    at = raw.index(b"iTXt") + 30
    bad.write_bytes(raw[:at] + bytes([raw[at] ^ 1]) + raw[at + 1:])
    refused(bad, "bad CRC in chunk iTXt")


def test_render_bit_depth_16_from_the_command_line(tmp_path):
    eight, sixteen = tmp_path / "m8.png", tmp_path / "m16.png"
    assert run("render", ROOT / "scenes/menger.toml", "-o", eight, "--size", "16x9").returncode == 0
    result = run("render", ROOT / "scenes/menger.toml", "-o", sixteen, "--size", "16x9", "--bit-depth", "16")
    assert result.returncode == 0 and "16-bit" in result.stdout, result.stderr
    ihdr, samples, _ = decode_png16(sixteen.read_bytes())
    assert ihdr[2:4] == (16, 2)
    assert np.abs(samples / 257.0 - np.asarray(Image.open(eight), np.float64)).max() <= 0.51
    again = tmp_path / "again.png"
    assert run("render", sixteen, "-o", again, "--size", "16x9").returncode == 0
    assert load_scene(again) == load_scene(sixteen) == scene_of("menger")


# --- the linear colour and the new passes from the renderer --------------------------------------------------

def test_linear_colour_is_what_the_shader_encodes_unclamped(renderer):
    scene = scene_of("mandelbulb").edited("lighting", "sun_colour", [4.0, 4.0, 4.0])
    frame = renderer.render(scene, W, H, linear=True)
    assert frame.linear.shape == (H, W, 3) and frame.linear.dtype == np.float32
    assert np.abs(encode_srgb(frame.linear) - frame.color).max() < 1e-5
    assert frame.linear.max() > 1.5 and frame.color.max() <= 1.0  # HDR: the PNG's colour clamps, this does not
    assert (renderer.render(scene, W, H).color == frame.color).all()  # the colour is as it was


def test_plain_renders_neither_attach_nor_read_the_new_outputs(renderer):
    frame = renderer.render(scene_of("menger"), 13, 7, aovs=False)
    assert frame.linear is None and frame.occlusion is None and frame.object_id is None
    assert (13, 7) in renderer._targets and not any(key[:2] == (13, 7) and len(key) == 3 for key in renderer._targets)
    frame = renderer.render(scene_of("menger"), 13, 7, aovs=False, linear=True)
    assert frame.linear is not None and frame.occlusion is None and frame.depth is None


def test_adaptive_anti_aliasing_averages_the_linear_colour_over_the_same_samples(renderer):
    """A pixel that adaptive anti-aliasing gave n samples holds, in its linear colour too, the mean of
    samples 0 .. n-1: what a plain render of aa = n gives there."""
    scene = scene_of("menger").edited("quality", "aa_threshold", 0.002)
    adaptive = renderer.render(scene.edited("quality", "aa", 2).edited("quality", "aa_max", 8), W, H, linear=True)
    counts = set(np.unique(adaptive.samples))
    assert 2 in counts and len(counts) > 1, counts  # some pixels were refined, some not
    for n in counts:
        plain = renderer.render(scene.edited("quality", "aa", int(n)), W, H, linear=True)
        where = adaptive.samples == n
        assert np.abs(adaptive.linear[where] - plain.linear[where]).max() < 1e-5, n
        assert np.abs(adaptive.color[where] - plain.color[where]).max() < 1e-5, n


def test_occlusion_is_1_without_ao_and_on_misses(renderer):
    scene = scene_of("menger")
    assert "ao" in scene.effects
    frame = renderer.render(scene, W, H, linear=True)
    assert frame.occlusion.shape == (H, W) and frame.occlusion.dtype == np.float32
    assert (frame.occlusion[~frame.hit] == 1.0).all() and frame.hit.any() and (~frame.hit).any()
    assert frame.occlusion[frame.hit].min() < 0.9 and (frame.occlusion >= 0).all()
    bare = renderer.render(scene.with_effect("ao", False), W, H, linear=True)
    assert (bare.occlusion == 1.0).all()
    assert (frame.object_id[frame.hit] == 0).all() and (frame.object_id[~frame.hit] == -1).all()


def test_object_id_is_the_object_hit_numbered_depth_first_with_hidden_ones(renderer):
    """Two spheres side by side: objects[0], and the sphere inside the group objects[2] (which is node 2,
    its member node 3); objects[1], hidden, still counts. The camera's right vector says which is where."""
    scene = scene_from_dict({
        "objects": [
            {"shape": "sphere", "params": {"radius": 0.6}, "transform": {"position": [0.0, -1.0, 0.0]}},
            {"shape": "box", "hidden": True},
            {"objects": [{"shape": "sphere", "params": {"radius": 0.6}}],
             "transform": {"position": [0.0, 1.0, 0.0]}},
        ],
        "camera": {"position": [5.0, 0.0, 0.0], "target": [0.0, 0.0, 0.0], "up": [0.0, 0.0, 1.0], "fov": 40.0},
    }, "two.toml")
    frame = renderer.render(scene, 32, 18, linear=True)
    _, right, _ = view_frame(np.array(scene.camera["position"]), scene.camera["target"], scene.camera["up"])
    first_on_right = np.dot([0.0, -1.0, 0.0], right) > 0
    left, right_half = frame.object_id[:, :16], frame.object_id[:, 16:]
    hit_left, hit_right = frame.hit[:, :16], frame.hit[:, 16:]
    assert hit_left.sum() > 10 and hit_right.sum() > 10
    assert set(left[hit_left]) == {0 if not first_on_right else 3}
    assert set(right_half[hit_right]) == {3 if not first_on_right else 0}
    assert (frame.object_id[~frame.hit] == -1).all()


# --- EXR -----------------------------------------------------------------------------------------------------

def test_an_exr_holds_the_frame_its_passes_and_its_scene(renderer, tmp_path):
    scene = scene_of("menger_and_sphere")
    frame = renderer.render(scene, W, H, linear=True)
    path = save_exr(tmp_path / "m.exr", frame, scene, ALL_PASSES)
    header, channels = exr_channels(path)
    assert set(channels) == CHANNELS
    assert header[EXR_SCENE_KEY] == scene_to_toml(scene)
    assert load_scene(path) == scene
    for k, name in enumerate("RGB"):
        assert channels[name].dtype == np.float16
        assert (channels[name] == frame.linear[..., k].astype(np.float16)).all()
    assert channels["depth.Z"].dtype == np.float32
    assert (channels["depth.Z"] == np.where(frame.hit, frame.depth, np.float32(1e10))).all()
    for k, axis in enumerate("XYZ"):
        assert (channels[f"normal.{axis}"] == frame.normal[..., k]).all()
    assert (channels["ao.Y"] == frame.occlusion).all()
    assert (channels["steps.Y"] == frame.steps).all()
    assert (channels["object_id.Y"] == frame.object_id).all()
    assert set(np.unique(frame.object_id)) == {-1, 0, 1}  # sky, sponge, sphere


def test_an_exr_of_colour_alone_and_frames_that_lack_a_pass(tmp_path):
    linear = np.array([[[0.5, 2.0, 100000.0]]], np.float32)
    path = save_exr(tmp_path / "c.exr", Frame(color=np.zeros((1, 1, 3), np.float32), linear=linear))
    header, channels = exr_channels(path)
    assert set(channels) == {"R", "G", "B"} and EXR_SCENE_KEY not in header
    assert (channels["R"][0, 0], channels["G"][0, 0], channels["B"][0, 0]) == (0.5, 2.0, 65504.0)  # half's largest
    refused(path, f"{path}: this EXR carries no fractalview scene")
    with pytest.raises(ValueError, match="no linear colour: render it with linear=True"):
        save_exr(tmp_path / "x.exr", Frame(color=linear))
    with pytest.raises(ValueError, match="pass ao: the frame has no occlusion"):
        save_exr(tmp_path / "x.exr", Frame(color=linear, linear=linear), passes=("ao",))
    assert not (tmp_path / "x.exr").exists()
    assert fractalview.save_exr is save_exr


def test_passes_are_parsed_with_their_names():
    assert pass_names.parse("normal, depth,normal") == ("normal", "depth")
    with pytest.raises(ValueError, match=r"unknown pass 'albedo' \(known: depth, normal, ao, steps, object_id\)"):
        pass_names.parse("depth,albedo")
    with pytest.raises(ValueError, match="no pass named"):
        pass_names.parse(" , ")


def test_render_an_exr_with_passes_and_reopen_it(renderer, tmp_path):
    """The command line's EXR against the same render in this process, channel by channel; then the EXR
    is a scene to render again, and the explorer's way in (load_scene) reads it."""
    out, again = tmp_path / "m.exr", tmp_path / "again.png"
    result = run("render", ROOT / "scenes/csg_on_ground.toml", "-o", out, "--size", f"{W}x{H}",
                 "--passes", "object_id,depth,ao")
    assert result.returncode == 0, result.stderr
    assert "passes object_id, depth, ao" in result.stdout
    scene = scene_of("csg_on_ground")
    frame = renderer.render(scene, W, H, linear=True)
    header, channels = exr_channels(out)
    assert set(channels) == {"R", "G", "B", "object_id.Y", "depth.Z", "ao.Y"}
    assert np.abs(channels["G"].astype(np.float32) - frame.linear[..., 1]).max() < 1e-2
    assert np.abs(channels["ao.Y"] - frame.occlusion).max() < 1e-4
    assert (channels["object_id.Y"] == frame.object_id).mean() > 0.97  # a driver may differ at an edge
    assert len(np.unique(channels["object_id.Y"])) > 3
    assert load_scene(out) == scene
    assert run("render", out, "-o", again, "--size", f"{W}x{H}").returncode == 0
    assert load_scene(again) == scene
    rgb = np.stack([channels[name] for name in "RGB"], axis=-1).astype(np.float32)
    assert np.abs(np.asarray(Image.open(again), np.float32) / 255.0 - encode_srgb(rgb)).max() < 3 / 255


@pytest.mark.parametrize("args, message", [
    (("-o", "{tmp}/x.jpg"), "x.jpg: the output is a PNG, an EXR or a TIFF; give it a .png, .exr or .tif name"),
    (("-o", "{tmp}/x.tif", "--passes", "depth"), "x.tif: --passes needs an .exr output; a TIFF holds colour only"),
    (("-o", "{tmp}/x.tiff", "--workers", "2"), "x.tiff: the farm assembles 8-bit PNGs only"),
    (("-o", "{tmp}/x.png", "--passes", "depth"), "x.png: --passes needs an .exr output"),
    (("-o", "{tmp}/x.exr", "--passes", "depth,albedo"),
     "--passes: unknown pass 'albedo' (known: depth, normal, ao, steps, object_id)"),
    (("-o", "{tmp}/x.png", "--bit-depth", "12"), "--bit-depth: expected 8 or 16, got '12'"),
    (("-o", "{tmp}/x.exr", "--bit-depth", "16"), "x.exr: --bit-depth is for a PNG"),
    (("-o", "{tmp}/x.exr", "--workers", "2"), "x.exr: the farm assembles 8-bit PNGs only"),
    (("-o", "{tmp}/x.png", "--bit-depth", "16", "--workers", "2"), "the farm assembles 8-bit PNGs only"),
    (("-o", "{tmp}/nowhere/x.exr"), "folder"),
])
def test_output_mistakes_are_one_line_before_rendering(tmp_path, args, message):
    result = run("render", ROOT / "scenes/menger.toml", "--size", "8x8", *(a.format(tmp=tmp_path) for a in args))
    one_line_error(result, message)
    assert list(tmp_path.iterdir()) == []


def test_an_existing_exr_is_kept_unless_overwrite(tmp_path):
    out = tmp_path / "m.exr"
    out.write_bytes(b"precious")
    one_line_error(run("render", ROOT / "scenes/menger.toml", "-o", out, "--size", "8x8"), "already exists")
    assert out.read_bytes() == b"precious"
    assert run("render", ROOT / "scenes/menger.toml", "-o", out, "--size", "8x8", "--overwrite").returncode == 0
    assert load_scene(out) == scene_of("menger")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.exr"]  # no temporary left


def test_an_exr_is_written_without_the_openexr_package(tmp_path):
    """exr_stream puts the file together itself (the package cannot stream tiles): only reading it back
    here uses the package."""
    out = tmp_path / "x.exr"
    code = ("import sys; sys.modules['OpenEXR'] = None; from fractalview.cli import main; "
            f"sys.exit(main(['render', {str(ROOT / 'scenes/menger.toml')!r}, '-o', {str(out)!r}, '--size', '40x24', "
            "'--passes', 'depth']))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    with OpenEXR.File(str(out), separate_channels=True) as exr:
        assert sorted(exr.channels()) == ["B", "G", "R", "depth.Z"]
        assert exr.channels()["R"].pixels.shape == (24, 40)
    assert load_scene(out) == scene_of("menger")


# --- hostile EXRs: the header walk --------------------------------------------------------------------------

MAGIC = b"v/1\x01"


def attribute(name: bytes, kind: bytes, value: bytes) -> bytes:
    return name + b"\0" + kind + b"\0" + struct.pack("<i", len(value)) + value


def exr_file(*attributes: bytes, version: int = 2, end: bytes = b"\0") -> bytes:
    return MAGIC + struct.pack("<I", version) + b"".join(attributes) + end


SCENE = attribute(EXR_SCENE_KEY.encode(), b"string", b'fractal = "menger"\n')
OTHER = attribute(b"compression", b"compression", b"\x03")


HOSTILE = {
    "no scene": (exr_file(OTHER), "this EXR carries no fractalview scene"),
    "cut in the scene": (exr_file(OTHER, SCENE)[:-8], "attribute 'fractalview.model.scene' at byte 37 claims 19 bytes, "
                         "past the end of the file"),
    "no end of header": (exr_file(OTHER, SCENE, end=b""), "the header ends inside an attribute name"),
    "cut in a type": (exr_file(OTHER)[:23], "the header ends inside the type of attribute 'compression'"),
    "cut in the version": (MAGIC + b"\x02\x00", "the header ends inside the version field"),
    "version 3": (exr_file(SCENE, version=3), "unknown OpenEXR version field 0x3"),
    "unknown flag": (exr_file(SCENE, version=2 | 0x10000), "unknown OpenEXR version field 0x10002"),
    "endless name": (exr_file(b"a" * 40 + b"\0string\0\0\0\0\0"), "runs past 31 bytes"),
    "huge size": (exr_file(OTHER[:-5] + struct.pack("<i", 0x7FFFFFFF) + b"\x03"), "claims 2147483647 bytes, past the end"),
    "negative size": (exr_file(OTHER[:-5] + struct.pack("<i", -5) + b"\x03"), "claims a negative size"),
    "not a string": (exr_file(attribute(EXR_SCENE_KEY.encode(), b"int", b"\0\0\0\0")), "is a 'int', not a string"),
    "2 MB scene": (exr_file(attribute(EXR_SCENE_KEY.encode(), b"string", b"#" * (2 << 20))),
                   "embedded scene is larger than 1 MB"),
    "not UTF-8": (exr_file(attribute(EXR_SCENE_KEY.encode(), b"string", b"\xff\xfe")), "embedded scene is not UTF-8"),
    "many attributes": (exr_file(*[attribute(b"a", b"b", b"")] * 10_001), "more than 10000 header attributes"),
    "bad TOML": (exr_file(attribute(EXR_SCENE_KEY.encode(), b"string", b"fractal = [")),
                 "(embedded scene): malformed TOML"),
}


@pytest.mark.parametrize("case", HOSTILE)
def test_hostile_exrs_are_one_line_each(tmp_path, case):
    data, message = HOSTILE[case]
    path = tmp_path / "bad.exr"
    path.write_bytes(data)
    refused(path, str(path), message)


def test_an_exr_header_is_found_past_long_names_and_through_a_pipe(tmp_path):
    long_name = attribute(b"n" * 200, b"string", b"x" * 70_000)  # long names: version flag 0x400
    data = exr_file(long_name, OTHER, SCENE, version=2 | 0x400) + b"pixels follow" * 1000
    path = tmp_path / "long.exr"
    path.write_bytes(data)
    assert load_scene(path).fractal == "menger"
    refused_long = tmp_path / "short.exr"
    refused_long.write_bytes(exr_file(long_name, SCENE))
    refused(refused_long, "runs past 31 bytes")
    fifo = tmp_path / "scene.fifo"
    os.mkfifo(fifo)

    def write():
        try:
            fifo.write_bytes(data)
        except BrokenPipeError:  # the reader stopped at the header's end
            pass
    writer = threading.Thread(target=write, daemon=True)
    writer.start()
    assert load_scene(fifo).fractal == "menger"
    writer.join(10)
    data = exr_file(OTHER, SCENE)[:-8]  # a stream cannot be measured first: it ends inside the value
    writer = threading.Thread(target=write, daemon=True)
    writer.start()
    refused(fifo, "scene.fifo: unreadable EXR: the header ends inside attribute 'fractalview.model.scene'")
    writer.join(10)


def test_a_hostile_exr_on_the_command_line_is_one_line(tmp_path):
    bad = tmp_path / "bad.exr"
    bad.write_bytes(exr_file(OTHER, SCENE)[:-8])
    one_line_error(run("render", bad, "-o", tmp_path / "out.png", "--size", "8x8"), f"{bad}: unreadable EXR")
    assert not (tmp_path / "out.png").exists()
