"""Big renders in bounded memory (issue 17): PNGs and tiled EXRs streamed band by band (png_stream.py,
exr_stream.py, big_render.py),
the same pixels as one render of the whole image across band and tile borders, crops that match the
whole, the disk's space checked up front, and an interrupted render leaving nothing behind."""

from __future__ import annotations

import io
import shutil
from collections import namedtuple

import numpy as np
import pytest
from PIL import Image

import fractalview
from fractalview.outputs import band_files, big_render, exr_io
from fractalview.library import catalog
from fractalview.formats.exr_stream import FLOAT, HALF, ExrStream
from fractalview.formats.files import OutputError
from fractalview.outputs.image_io import to_8bit
from fractalview.formats.png_stream import PngStream, quantized
from fractalview.model.presets import with_preset
from conftest import scene_of
from test_outputs import decode_png16


def streamed(colour: np.ndarray, bit_depth: int, band: int) -> bytes:
    buffer = io.BytesIO()
    stream = PngStream(buffer, colour.shape[1], colour.shape[0], bit_depth, [("note", "a text first")])
    for top in range(0, len(colour), band):
        stream.write(colour[top:top + band])
    stream.close()
    return buffer.getvalue()


@pytest.mark.parametrize("band", [1, 7, 64])
def test_a_streamed_png_holds_its_rows_whatever_the_bands(band):
    rng = np.random.default_rng(1)
    colour = rng.uniform(-0.1, 1.1, (23, 17, 3)).astype(np.float32)
    colour[3, 4] = np.nan
    eight = np.asarray(Image.open(io.BytesIO(streamed(colour, 8, band))))
    assert (eight == to_8bit(colour)).all()
    ihdr, sixteen, texts = decode_png16(streamed(colour, 16, band))
    assert ihdr[:3] == (17, 23, 16) and texts == {"note": "a text first"}
    assert (sixteen == (np.clip(np.nan_to_num(colour), 0, 1) * 65535 + 0.5).astype(np.uint16)).all()


def test_a_stream_refuses_rows_that_do_not_fit():
    stream = PngStream(io.BytesIO(), 4, 2)
    with pytest.raises(ValueError, match="rows of 4 x 3"):
        stream.write(np.zeros((1, 5, 3)))
    stream.write(np.zeros((2, 4, 3)))
    with pytest.raises(ValueError, match="3 rows for a PNG of 2"):
        stream.write(np.zeros((1, 4, 3)))
    with pytest.raises(ValueError, match="1 of 3 rows written"):
        other = PngStream(io.BytesIO(), 4, 3)
        other.write(np.zeros((1, 4, 3)))
        other.close()


@pytest.fixture
def small_bands(monkeypatch):
    """Bands of one 16-pixel tile row at 64 px wide: a 64x44 image takes three bands, the last short."""
    monkeypatch.setattr(big_render, "BAND_BYTES", 64 * 12 * 16)


@pytest.mark.parametrize("preset", ["draft", "final"])
def test_bands_give_the_pixels_of_one_render_across_their_borders(renderer, tmp_path, small_bands, preset):
    """final: adaptive anti-aliasing and the cone pre-pass, whose decisions must not see the bands."""
    scene = with_preset(scene_of("menger"), preset)
    whole = to_8bit(renderer.render(scene, 64, 44, tile=16).color)
    done = []
    path = big_render.render_png(renderer, scene, 64, 44, tmp_path / "big.png", tile=16,
                                 progress=lambda d, t: done.append((d, t)))
    assert (np.asarray(Image.open(path)) == whole).all()
    assert done[-1] == (12, 12) and [d for d, _ in done] == sorted(d for d, _ in done)
    assert fractalview.load_scene(path) == scene
    assert whole.std() > 10  # a picture, not a blank


def test_a_crop_is_the_whole_images_pixels_there(renderer, tmp_path, small_bands):
    scene = with_preset(scene_of("menger"), "final")
    whole = to_8bit(renderer.render(scene, 64, 44, tile=16).color)
    crop = big_render.render_png(renderer, scene, 64, 44, tmp_path / "crop.png", tile=16, region=(13, 7, 30, 29))
    assert (np.asarray(Image.open(crop)) == whole[7:36, 13:43]).all()
    with pytest.raises(OutputError, match="region 60,0,10,10 is not within the 64x44 image"):
        big_render.render_png(renderer, scene, 64, 44, tmp_path / "x.png", region=(60, 0, 10, 10))


def test_a_size_the_disk_cannot_hold_is_refused_before_rendering(renderer, tmp_path, monkeypatch):
    Usage = namedtuple("Usage", "total used free")
    monkeypatch.setattr(shutil, "disk_usage", lambda path: Usage(10**9, 10**9 - 10**6, 10**6))
    with pytest.raises(OutputError) as refused:
        big_render.render_png(renderer, scene_of("menger"), 16384, 9216, tmp_path / "poster.png")
    assert "a 16384x9216 PNG and its checkpoint may take up to 0.9 GB; the disk has 0.0 GB free" in str(refused.value)
    assert list(tmp_path.iterdir()) == []


def test_an_interrupted_render_leaves_no_file_and_resumes_where_it_stopped(renderer, tmp_path, small_bands,
                                                                          monkeypatch):
    scene = scene_of("menger")
    whole = to_8bit(renderer.render(scene, 64, 44, tile=16).color)

    def stop(done, total):
        if done == 6:  # in the second band
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        big_render.render_png(renderer, scene, 64, 44, tmp_path / "big.png", tile=16, progress=stop)
    assert [p.name for p in tmp_path.iterdir()] == ["big.png.parts"]  # nothing under the output's name
    regions, draw = [], renderer.render
    monkeypatch.setattr(renderer, "render", lambda *a, **k: regions.append(k["region"]) or draw(*a, **k))
    path = big_render.render_png(renderer, scene, 64, 44, tmp_path / "big.png", tile=16)
    assert regions == [(0, 16, 64, 16), (0, 32, 64, 12)]  # the first band was kept
    assert (np.asarray(Image.open(path)) == whole).all() and [p.name for p in tmp_path.iterdir()] == ["big.png"]


def test_a_checkpoint_of_another_render_is_not_used(renderer, tmp_path, small_bands):
    def stop(done, total):
        if done == 6:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        big_render.render_png(renderer, scene_of("menger"), 64, 44, tmp_path / "big.png", tile=16, progress=stop)
    sierpinski = scene_of("sierpinski")
    path = big_render.render_png(renderer, sierpinski, 64, 44, tmp_path / "big.png", tile=16)
    assert (np.asarray(Image.open(path)) == to_8bit(renderer.render(sierpinski, 64, 44, tile=16).color)).all()


# --- EXR: tiled, streamed (exr_stream.py), read back with the openexr package ------------------------------

def exr_channels(path) -> tuple[dict[str, np.ndarray], dict]:
    import OpenEXR

    with OpenEXR.File(str(path), separate_channels=True) as exr:
        return {name: c.pixels.copy() for name, c in exr.channels().items()}, dict(exr.header())


@pytest.mark.parametrize("rows", [(29,), (5, 11, 13), (1,) * 29])
def test_a_streamed_exr_holds_its_channels_whatever_rows_come_at_a_time(tmp_path, rows):
    rng = np.random.default_rng(2)
    types = {"R": HALF, "G": HALF, "B": HALF, "depth.Z": FLOAT, "a.channel.named.longer.than.31.bytes": FLOAT}
    data = {name: rng.uniform(-5, 5, (29, 37)).astype(np.float32) for name in types}
    data["G"][:] = 0.25  # a tile that compresses, beside ones that do not
    path = tmp_path / "s.exr"
    with open(path, "wb") as handle:
        stream = ExrStream(handle, 37, 29, types, tile=8, strings={"note": "a text"})
        top = 0
        for count in rows:
            stream.write({name: values[top:top + count] for name, values in data.items()})
            top += count
        stream.close()
    read, header = exr_channels(path)
    assert header["note"] == "a text" and header["tiles"].xSize == 8
    for name, kind in types.items():
        assert (read[name] == data[name].astype(np.float16 if kind == HALF else np.float32)).all(), name


def test_an_exr_stream_refuses_rows_that_do_not_fit():
    stream = ExrStream(io.BytesIO(), 4, 2, {"Y": FLOAT}, tile=2)
    with pytest.raises(ValueError, match=r"channels \['Y'\] of 1 x 4"):
        stream.write({"Y": np.zeros((1, 5))})
    with pytest.raises(ValueError, match="3 rows for an EXR of 2"):
        stream.write({"Y": np.zeros((3, 4))})
    stream.write({"Y": np.zeros((1, 4))})
    with pytest.raises(ValueError, match="1 rows written of 2"):
        stream.close()


def test_an_exr_in_bands_and_its_crop_hold_the_whole_frames_colour_and_passes(renderer, tmp_path, small_bands):
    """The passes asked for, and only those, at final quality (adaptive anti-aliasing, the cone pre-pass)."""
    scene = with_preset(scene_of("menger"), "final")
    passes = ("depth", "normal")
    whole = exr_io.channels(renderer.render(scene, 64, 44, tile=16, aovs=True, linear=True), passes)
    kind = band_files.ExrBands(passes)
    path = big_render.render_streamed(renderer, scene, 64, 44, tmp_path / "big.exr", kind, tile=16)
    read, header = exr_channels(path)
    assert sorted(read) == sorted(whole) == ["B", "G", "R", "depth.Z", "normal.X", "normal.Y", "normal.Z"]
    assert all((read[name] == whole[name]).all() for name in whole)
    assert fractalview.load_scene(path) == scene and header["tiles"].xSize == 64
    crop = big_render.render_streamed(renderer, scene, 64, 44, tmp_path / "crop.exr", kind, tile=16,
                                      region=(13, 7, 30, 29))
    read, _ = exr_channels(crop)
    assert all((read[name] == whole[name][7:36, 13:43]).all() for name in whole)
    assert np.ptp(whole["R"].astype(np.float32)) > 0.1  # a picture, not a blank


def test_an_interrupted_exr_resumes_from_its_checkpoint(renderer, tmp_path, small_bands):
    scene = scene_of("menger")
    kind = band_files.ExrBands(("depth",))

    def stop(done, total):
        if done == 6:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        big_render.render_streamed(renderer, scene, 64, 44, tmp_path / "big.exr", kind, tile=16, progress=stop)
    assert [p.name for p in tmp_path.iterdir()] == ["big.exr.parts"]
    path = big_render.render_streamed(renderer, scene, 64, 44, tmp_path / "big.exr", kind, tile=16)
    whole = exr_io.channels(renderer.render(scene, 64, 44, tile=16, aovs=True, linear=True), ("depth",))
    read, _ = exr_channels(path)
    assert all((read[name] == whole[name]).all() for name in whole)
    assert [p.name for p in tmp_path.iterdir()] == ["big.exr"]


def test_an_exr_the_disk_cannot_hold_is_refused_with_the_space_it_needs(renderer, tmp_path, monkeypatch):
    Usage = namedtuple("Usage", "total used free")
    monkeypatch.setattr(shutil, "disk_usage", lambda path: Usage(10**9, 10**9 - 10**6, 10**6))
    with pytest.raises(OutputError, match=r"a 16384x9216 EXR and its checkpoint may take up to 1\.8 GB; the disk "
                                          r"has 0\.0 GB free"):
        big_render.render_streamed(renderer, scene_of("menger"), 16384, 9216, tmp_path / "poster.exr",
                                   band_files.ExrBands())
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("shadows, colouring", [("soft_shadows", "orbit_trap"), ("hard_shadows", "iteration_colour")])
def test_every_effect_depth_of_field_and_anti_aliasing_are_seamless_across_tiles_and_bands(
        renderer, tmp_path, small_bands, shadows, colouring):
    """Every effect (two scenes: each holds one of the pairs that exclude each other), an aperture and the
    final preset's adaptive samples: in 16-pixel tiles and bands, the pixels of one tile of the whole."""
    scene = with_preset(scene_of("menger"), "final").edited("camera", "aperture", 0.05)
    paired = {"soft_shadows", "hard_shadows", "orbit_trap", "iteration_colour"}
    for name in sorted(paired & set(scene.effects)):
        scene = scene.with_effect(name, False)
    for name in sorted(set(catalog.effects()) - paired | {shadows, colouring}):
        scene = scene.with_effect(name, True)
    assert set(scene.effects) == set(catalog.effects()) - paired | {shadows, colouring}
    scene = scene.edited("effects", "glow", {"colour": [0.2, 0.14, 0.07]})  # at its default it whites out the rest
    whole = to_8bit(renderer.render(scene, 64, 44, tile=64).color)
    path = big_render.render_png(renderer, scene, 64, 44, tmp_path / "banded.png", tile=16)
    assert (np.asarray(Image.open(path)) == whole).all()
    assert whole.std() > 10


@pytest.mark.parametrize("bit_depth", [8, 16])
def test_a_tiff_in_bands_and_its_crop_hold_the_whole_images_pixels_and_scene(renderer, tmp_path, small_bands,
                                                                             bit_depth):
    scene = with_preset(scene_of("menger"), "final")
    colour = renderer.render(scene, 64, 44, tile=16).color
    whole = to_8bit(colour) if bit_depth == 8 else (quantized(colour, 16) >> 8).astype(np.uint8)
    kind = band_files.TiffBands(bit_depth)
    path = big_render.render_streamed(renderer, scene, 64, 44, tmp_path / "big.tif", kind, tile=16)
    assert (np.asarray(Image.open(path)) == whole).all()  # libtiff's reading (16 bits: Pillow keeps the high byte)
    assert fractalview.load_scene(path) == scene
    crop = big_render.render_streamed(renderer, scene, 64, 44, tmp_path / "crop.tiff", kind, tile=16,
                                      region=(13, 7, 30, 29))
    assert (np.asarray(Image.open(crop)) == whole[7:36, 13:43]).all()
