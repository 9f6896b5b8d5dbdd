"""Hostile and careless input (issue 9): each problem a user can cause is one line and exit status 2, at a
bounded cost, and nothing the user had is lost; the ways a user stops the program are quiet.

PNGs are built chunk by chunk here, so that they can claim what no encoder would write (13000x13000
pixels, a gigabyte of text, a chunk past the end of the file) without costing what they claim.
"""

from __future__ import annotations

import os
import re
import signal
import struct
import subprocess
import sys
import threading
import time
import zlib
from pathlib import Path

import numpy as np
import pytest

import fractalview
from fractalview.outputs.image_io import save_png
from fractalview.model.scene import SceneError
from fractalview.model.scene_io import PNG_SCENE_KEY, load_scene, scene_from_toml, scene_to_toml
from conftest import ROOT, scene_of

PACKAGE = Path(fractalview.__file__).parent
SIGNATURE = b"\x89PNG\r\n\x1a\n"


def chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def ihdr(width: int, height: int) -> bytes:
    return chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))


def itxt(text: str, key: str = PNG_SCENE_KEY, compressed: bool = False) -> bytes:
    body = zlib.compress(text.encode()) if compressed else text.encode()
    return chunk(b"iTXt", key.encode() + b"\0" + bytes([compressed, 0]) + b"\0\0" + body)


def zeros_idat(width: int, height: int) -> bytes:
    """A valid zlib stream of every row of an RGB image (filter byte and pixels all zero), in about
    height * 4 bytes: one full-flushed segment of 100 rows, repeated, then the stream's end. Blocks
    after a full flush refer to nothing before them, so the repeats are valid deflate; the Adler-32 of
    n zero bytes is (n mod 65521) << 16 | 1."""
    row = width * 3 + 1
    assert height % 100 == 0
    packer = zlib.compressobj(9)
    segment = (packer.compress(bytes(row * 100)) + packer.flush(zlib.Z_FULL_FLUSH))[2:]  # without the header
    total = row * height
    stream = b"\x78\xda" + segment * (height // 100) + b"\x03\x00" + struct.pack(">I", (total % 65521) << 16 | 1)
    return chunk(b"IDAT", stream)


def small_png(tmp_path: Path, name: str = "x.png") -> Path:
    return save_png(tmp_path / name, np.zeros((4, 6, 3), np.float32), scene_of("menger"))


def chunk_offsets(raw: bytes) -> dict[bytes, int]:
    """Where each chunk type first starts in a PNG."""
    offsets, pos = {}, 8
    while pos < len(raw):
        length, kind = struct.unpack(">I4s", raw[pos:pos + 8])
        offsets.setdefault(kind, pos)
        pos += 12 + length
    return offsets


def run(*args, timeout=60, **kwargs):
    return subprocess.run([sys.executable, "-m", "fractalview", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, **kwargs)


def one_line_error(result, *expected: str) -> None:
    assert result.returncode == 2, result.stderr
    assert result.stderr.count("\n") == 1 and result.stderr.startswith("fractalview: error: "), result.stderr
    for text in expected:
        assert text in result.stderr


# --- 1. a PNG's scene without its pixels -----------------------------------------------------------------

MEASURE = """
import resource, sys, time
from fractalview.model.scene_io import load_scene
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
start = time.perf_counter()
scene = load_scene(sys.argv[1])
print(time.perf_counter() - start, (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024, scene.fractal)
"""


def test_a_huge_claimed_image_gives_its_scene_fast_and_small(tmp_path):
    """13000x13000 pixels in 0.5 MB, the scene after the pixel data: Pillow decoded all 507 MB of it (and
    warned of a decompression bomb in several lines) to reach the text."""
    path = tmp_path / "bomb.png"
    toml = scene_to_toml(scene_of("menger"))
    path.write_bytes(SIGNATURE + ihdr(13000, 13000) + zeros_idat(13000, 13000) + itxt(toml) + chunk(b"IEND", b""))
    assert path.stat().st_size < 1 << 20
    result = subprocess.run([sys.executable, "-W", "error", "-c", MEASURE, str(path)], capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0 and not result.stderr, result.stderr
    seconds, grown_mb, fractal = result.stdout.split()
    assert fractal == "menger"
    assert float(seconds) < 0.5 and float(grown_mb) < 50, result.stdout


def test_every_kind_of_text_chunk_and_many_frames(tmp_path):
    """tEXt, zTXt and iTXt (plain or compressed) are read, wherever they are, past other texts and 150
    frames of an animation; 64 MB of another text (a sparse file here) is stepped over, not read."""
    toml = scene_to_toml(scene_of("kifs"))
    frames = b"".join(chunk(b"fcTL", bytes(26)) + chunk(b"fdAT", bytes(4 + 20000)) for _ in range(150))
    kinds = {
        "iTXt": itxt(toml),
        "iTXt compressed": itxt(toml, compressed=True),
        "tEXt": chunk(b"tEXt", PNG_SCENE_KEY.encode() + b"\0" + toml.encode("latin-1")),
        "zTXt": chunk(b"zTXt", PNG_SCENE_KEY.encode() + b"\0\0" + zlib.compress(toml.encode("latin-1"))),
    }
    for name, scene_chunk in kinds.items():
        path = tmp_path / f"{name}.png"
        path.write_bytes(SIGNATURE + ihdr(8, 8) + itxt("other", key="Comment") + chunk(b"acTL", struct.pack(
            ">II", 151, 0)) + chunk(b"IDAT", zlib.compress(bytes(25 * 8))) + frames + scene_chunk + chunk(b"IEND", b""))
        start = time.perf_counter()
        assert load_scene(path) == scene_of("kifs"), name
        assert time.perf_counter() - start < 0.5, name

    big = tmp_path / "big_text.png"
    other = b"Comment\0"
    with open(big, "wb") as handle:
        handle.write(SIGNATURE + ihdr(8, 8) + struct.pack(">I", len(other) + (64 << 20)) + b"tEXt" + other)
        handle.seek(64 << 20, os.SEEK_CUR)  # a hole: the reader must not need these bytes
        handle.write(b"\0\0\0\0" + itxt(toml) + chunk(b"IEND", b""))  # that chunk's CRC goes unchecked
    start = time.perf_counter()
    assert load_scene(big) == scene_of("kifs")
    assert time.perf_counter() - start < 0.5


def test_damaged_pngs_are_one_line_each(tmp_path):
    raw = small_png(tmp_path).read_bytes()
    at = chunk_offsets(raw)
    scene_at, iend_at = at[b"iTXt"], at[b"IEND"]
    cases = {
        "truncated in the pixels": (raw[:at[b"IDAT"] + 12], "past the end of the file"),
        "truncated in a header": (raw[:iend_at + 3], "truncated inside the chunk header"),
        "missing IEND": (raw[:iend_at], "no IEND chunk"),
        "only the signature": (raw[:8], "no IEND chunk"),
        "bad CRC in the scene": (raw[:scene_at + 60] + bytes([raw[scene_at + 60] ^ 1]) + raw[scene_at + 61:],
                                 "bad CRC in chunk iTXt"),
        "bad CRC in IHDR": (raw[:20] + b"\xff" + raw[21:], "bad CRC in chunk IHDR"),
        "length past the end": (raw[:at[b"IDAT"]] + b"\x7f\xff\xff\xff" + raw[at[b"IDAT"] + 4:],
                                "claims 2147483647 bytes, past the end"),
        "impossible length": (raw[:at[b"IDAT"]] + b"\xff\xff\xff\xff" + raw[at[b"IDAT"] + 4:], "impossible length"),
        "garbage chunk": (raw[:iend_at] + b"\0\0\0\0\0\x01\x02\x03" + raw[iend_at:], "no PNG chunk at byte"),
        "no IHDR first": (SIGNATURE + chunk(b"IEND", b""), "first chunk is not IHDR"),
        "a zip bomb of a scene": (SIGNATURE + ihdr(1, 1) + itxt("#" * (8 << 20), compressed=True)
                                  + chunk(b"IEND", b""), "embedded scene is larger than 1 MB"),
        "a huge plain scene": (SIGNATURE + ihdr(1, 1) + itxt("#" * (2 << 20)) + chunk(b"IEND", b""),
                               "embedded scene is larger than 1 MB"),
        "cut-off compressed scene": (SIGNATURE + ihdr(1, 1) + chunk(b"zTXt", PNG_SCENE_KEY.encode() + b"\0\0"
                                     + zlib.compress(b"fractal = 'menger'")[:-6]) + chunk(b"IEND", b""), "cut short"),
        "not UTF-8": (SIGNATURE + ihdr(1, 1) + chunk(b"iTXt", PNG_SCENE_KEY.encode() + b"\0\0\0\0\0\xff\xfe")
                      + chunk(b"IEND", b""), "not UTF-8"),
    }
    for name, (data, message) in cases.items():
        path = tmp_path / "bad.png"
        path.write_bytes(data)
        with pytest.raises(SceneError) as caught:
            load_scene(path)
        text = str(caught.value)
        assert "\n" not in text and text.startswith(f"{path}: unreadable PNG: ") and message in text, (name, text)
    one_line_error(run("render", path, "-o", tmp_path / "out.png"), "not UTF-8")
    assert not (tmp_path / "out.png").exists()


# --- 2. unbounded and unusual files ------------------------------------------------------------------------

def _limit_memory():  # if the stream were read to its end, fail fast rather than take the machine's memory
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))


def test_an_endless_stream_is_refused_in_one_line(tmp_path):
    start = time.perf_counter()
    result = run("render", "/dev/zero", "-o", tmp_path / "x.png", preexec_fn=_limit_memory)
    one_line_error(result, "/dev/zero: larger than 1 MB; not a scene")
    assert time.perf_counter() - start < 20
    big = tmp_path / "big.toml"
    big.write_bytes(b"#" * ((1 << 20) + 1))
    with pytest.raises(SceneError, match="big.toml: larger than 1 MB"):
        load_scene(big)
    with pytest.raises(SceneError, match=f"{tmp_path}: is a folder, not a scene"):
        load_scene(tmp_path)


def _through_fifo(tmp_path: Path, data: bytes):
    fifo = tmp_path / "scene.fifo"
    os.mkfifo(fifo)

    def write():
        try:
            with open(fifo, "wb") as handle:
                handle.write(data)
        except BrokenPipeError:  # the reader stopped at its limit
            pass

    writer = threading.Thread(target=write, daemon=True)
    writer.start()
    try:
        return load_scene(fifo)
    finally:
        writer.join(10)
        fifo.unlink()


def test_a_pipe_is_read_with_the_same_limits(tmp_path):
    """A FIFO (or /dev/stdin) is allowed: a scene in TOML or in a PNG, read as a stream, never seeked."""
    scene = scene_of("hopf")
    assert _through_fifo(tmp_path, scene_to_toml(scene).encode()) == scene
    png = save_png(tmp_path / "h.png", np.zeros((64, 64, 3), np.float32), scene).read_bytes()
    assert _through_fifo(tmp_path, png) == scene
    with pytest.raises(SceneError, match="scene.fifo: larger than 1 MB"):
        _through_fifo(tmp_path, b"#" * (3 << 20))
    with pytest.raises(SceneError, match="no IEND chunk"):
        _through_fifo(tmp_path, png[:-12])


# --- 3. hostile TOML -----------------------------------------------------------------------------------------

@pytest.mark.parametrize("text, message", [
    ("a = " + "[" * 2000 + "]" * 2000, "x.toml: nesting too deep"),
    ("a = " + "{b = " * 2000 + "1" + "}" * 2000, "x.toml: nesting too deep"),
    ('fractal = "menger"\n[params]\niterations = ' + "9" * 5000, "x.toml: malformed TOML: Exceeds the limit"),
])
def test_hostile_toml_is_a_scene_error(text, message):
    with pytest.raises(SceneError) as caught:
        scene_from_toml(text, "x.toml")
    assert message in str(caught.value) and "\n" not in str(caught.value)


def test_deep_nesting_from_the_command_line_and_a_byte_order_mark(tmp_path):
    deep = tmp_path / "deep.toml"
    deep.write_text("a = " + "[" * 100000)
    one_line_error(run("render", deep, "-o", tmp_path / "x.png"), "deep.toml: nesting too deep")
    marked = tmp_path / "bom.toml"
    marked.write_bytes(b"\xef\xbb\xbf" + scene_to_toml(scene_of("menger")).encode())
    assert load_scene(marked) == scene_of("menger")  # what Windows editors write is still the user's scene
    (tmp_path / "nul.toml").write_bytes(b'fractal = "menger"\0\n')
    with pytest.raises(SceneError, match="nul.toml: malformed TOML"):
        load_scene(tmp_path / "nul.toml")
    latin = tmp_path / "latin.toml"
    latin.write_bytes(b'fractal = "m\xe9nger"\n')
    with pytest.raises(SceneError, match="latin.toml: not a TOML scene or a fractalview PNG"):
        load_scene(latin)


# --- 4. a closed pipe ----------------------------------------------------------------------------------------

def test_a_closed_pipe_ends_quietly():
    """`fractalview list | head -0`: the reader is gone before the first write."""
    reader, writer = os.pipe()
    os.close(reader)
    try:
        result = subprocess.run([sys.executable, "-m", "fractalview", "list"], stdout=writer,
                                stderr=subprocess.PIPE, text=True, timeout=60)
    finally:
        os.close(writer)
    assert result.returncode == 141 and result.stderr == ""


# --- 5. Ctrl-C at any moment -----------------------------------------------------------------------------

def test_importing_fractalview_and_its_cli_is_cheap():
    code = ("import sys, fractalview, fractalview.cli; heavy = {'numpy', 'moderngl', 'PIL', 'argparse', "
            "'tomllib', 'fractalview.model.scene'}; print(sorted(heavy & set(sys.modules)))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert result.stdout.strip() == "[]", result.stdout + result.stderr
    assert fractalview.__all__ == ["Frame", "Scene", "SceneError", "load_scene", "save_scene", "save_png",
                                   "save_exr", "render", "default_renderer", "scene_at", "frame_times",
                                   "sample_scenes", "object_edits"]
    from fractalview import Frame, SceneError as Error, load_scene as load, object_edits, scene_at
    from fractalview.model import object_edits as its_module
    from fractalview.playback import scene_at as its_function

    assert Error is SceneError and load is load_scene and fractalview.Frame is Frame
    assert object_edits is its_module and scene_at is its_function
    assert set(fractalview.__all__) <= set(dir(fractalview))
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        fractalview.nope


def _own_frames(stderr: str) -> list[str]:
    """The files of this package in a traceback. The interpreter's own start (site, runpy and the import
    system, before any line of fractalview runs) can still print a KeyboardInterrupt traceback; no
    program written in Python can stop that, so only frames of fractalview count."""
    return [f for f in re.findall(r'File "([^"]+)"', stderr) if f.startswith(str(PACKAGE))]


def _as_at_a_terminal() -> None:
    """Ctrl-C as a terminal delivers it: a shell that starts jobs in the background (CI under nohup, say)
    hands them SIGINT ignored, and a Python started so never raises KeyboardInterrupt at all."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_ctrl_c_at_any_moment_is_quiet():
    command = [sys.executable, "-m", "fractalview", "list"]
    start = time.perf_counter()
    subprocess.run(command, capture_output=True, timeout=60, check=True)
    whole = time.perf_counter() - start
    endings = set()

    def interrupted_after(delay: float) -> int:
        child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                 preexec_fn=_as_at_a_terminal)
        time.sleep(delay)
        child.send_signal(signal.SIGINT)
        _, stderr = child.communicate(timeout=60)
        assert not _own_frames(stderr), stderr
        if "Traceback" not in stderr:
            assert stderr == "" and child.returncode in (0, 130, -signal.SIGINT), (child.returncode, stderr)
        endings.add(child.returncode)
        return child.returncode

    for step in range(24):  # moments spread over a whole run
        interrupted_after(whole * step / 24)
    # Some must reach fractalview's imports and main, not only the interpreter's start. On a loaded machine
    # one run's length says little of the next's: search for that moment, earlier after a run that
    # finished first, later after one the interpreter ended.
    delay = whole / 2
    for _ in range(60):
        if 130 in endings:
            break
        status = interrupted_after(delay)
        delay *= 0.7 if status == 0 else 1.25
    assert 130 in endings, endings


# --- 6. SIGTERM and SIGHUP leave nothing behind --------------------------------------------------------

HELD = """
import os, sys, time
from fractalview.cli import main

def held(real):
    def publish(*args, **kwargs):  # the temporary file is written; hold here, as a slow disk would
        time.sleep(float(os.environ["HOLD_S"]))
        return real(*args, **kwargs)
    return publish

os.replace, os.rename, os.link = held(os.replace), held(os.rename), held(os.link)
sys.exit(main(sys.argv[1:]))
"""


def _render_held(out: Path, hold_s: float, **kwargs) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-c", HELD, "render", ROOT / "scenes/menger.toml", "-o", out,
                             "--size", "64x64"], env={**os.environ, "HOLD_S": str(hold_s)},
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kwargs)


def _wait_for(predicate, child: subprocess.Popen, what: str, timeout: float = 60) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        assert child.poll() is None, f"ended before {what}: {child.communicate()}"
        assert time.monotonic() < deadline, f"no {what} after {timeout} s"
        time.sleep(0.01)


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP])
def test_a_stop_signal_during_the_write_leaves_nothing(tmp_path, signum):
    out = tmp_path / "out.png"
    child = _render_held(out, hold_s=60, preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_DFL))
    _wait_for(lambda: list(tmp_path.glob(".*.tmp")), child, "temporary file")
    child.send_signal(signum)
    stdout, stderr = child.communicate(timeout=60)
    assert child.returncode == 128 + signum and "Traceback" not in stderr, stderr
    assert list(tmp_path.iterdir()) == []


def test_a_sigterm_during_a_render_ends_quietly(tmp_path):
    out = tmp_path / "out.png"
    child = subprocess.Popen([sys.executable, "-m", "fractalview", "render", ROOT / "scenes/mandelbulb.toml",
                              "-o", out, "--size", "2048x2048"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    seen = b""
    while b"rendering" not in seen:  # the progress bar: the render is under way
        block = os.read(child.stderr.fileno(), 4096)
        assert block, f"ended before its progress bar: {child.communicate()}"
        seen += block
    child.send_signal(signal.SIGTERM)
    _, rest = child.communicate(timeout=60)
    assert child.returncode == 143 and b"Traceback" not in seen + rest, (seen + rest)[-2000:]
    assert list(tmp_path.iterdir()) == []


def test_an_ignored_hangup_stays_ignored(tmp_path):
    """Under nohup, SIGHUP is ignored before we start; the render goes on and writes its file."""
    out = tmp_path / "out.png"
    child = _render_held(out, hold_s=1, preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_IGN))
    _wait_for(lambda: list(tmp_path.glob(".*.tmp")), child, "temporary file")
    child.send_signal(signal.SIGHUP)
    stdout, stderr = child.communicate(timeout=60)
    assert child.returncode == 0 and f"wrote {out}" in stdout, stderr
    assert load_scene(out) == scene_of("menger")
