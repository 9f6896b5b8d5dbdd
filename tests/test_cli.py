"""The command line as a user runs it: a real process, its exit status, its files and its one-line errors."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fractalview.library import catalog
from conftest import ROOT, cli


def run(*args, cwd=None):
    return cli(*args, cwd=cwd)  # in this process: conftest.cli


def run_process(*args, cwd=None):
    """The real entry point, `python -m fractalview` (a few tests keep it)."""
    return subprocess.run([sys.executable, "-m", "fractalview", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, timeout=120)


def test_render_writes_a_png_that_reproduces_itself(tmp_path):
    first, again = tmp_path / "m.png", tmp_path / "again.png"
    result = run_process("render", ROOT / "scenes/menger.toml", "-o", first, "--size", "32x18")  # the real entry
    assert result.returncode == 0, result.stderr
    assert f"wrote {first}" in result.stdout
    assert Image.open(first).size == (32, 18)
    assert run("render", first, "-o", again, "--size", "32x18").returncode == 0
    a, b = (np.asarray(Image.open(p), np.int16) for p in (first, again))
    assert np.abs(a - b).max() <= 1


def test_existing_output_is_kept_unless_overwrite(tmp_path):
    out = tmp_path / "m.png"
    out.write_bytes(b"precious")
    result = run("render", ROOT / "scenes/menger.toml", "-o", out, "--size", "8x8")
    assert result.returncode == 2 and "already exists (pass --overwrite" in result.stderr
    assert out.read_bytes() == b"precious"
    assert run("render", ROOT / "scenes/menger.toml", "-o", out, "--size", "8x8", "--overwrite").returncode == 0
    assert out.read_bytes().startswith(b"\x89PNG")


@pytest.mark.parametrize("text, message", [
    ('fractal = "nope"\n', "fractal: unknown fractal 'nope'"),
    ('fractal = "menger"\n[params]\nsize = 1\n', "[params] 'size': unknown key"),
    ('fractal = "menger"\n[params]\niterations = "five"\n', "[params] iterations: expected a number"),
    ('fractal = "menger"\n[params]\niterations = 99\n', "[params] iterations: 99 is above the maximum 12"),
    ('fractal = "menger"\n[camera]\nfov = nan\n', "[camera] fov: expected a finite number"),
    ('fractal = "menger"\n[lighting]\nambient = inf\n', "[lighting] ambient: expected a finite number"),
    ('fractal = "menger\n', "malformed TOML"),
])
def test_bad_scene_is_one_line_and_exit_2(tmp_path, text, message):
    scene = tmp_path / "bad.toml"
    scene.write_text(text)
    result = run("render", scene, "-o", tmp_path / "x.png", "--size", "8x8")
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert str(scene) in result.stderr and message in result.stderr
    assert not (tmp_path / "x.png").exists()


def test_unwritable_folder_is_one_line(tmp_path):
    # sysfs refuses new files even to root; a 0500 folder does so for everyone else.
    folder = Path("/sys") if os.geteuid() == 0 else tmp_path / "ro"
    folder.mkdir(mode=0o500, exist_ok=True)
    result = run("render", ROOT / "scenes/menger.toml", "-o", folder / "x.png", "--size", "8x8")
    assert result.returncode == 2 and "cannot write in" in result.stderr
    assert result.stderr.count("\n") == 1


def test_missing_folder_and_bad_size(tmp_path):
    result = run("render", ROOT / "scenes/menger.toml", "-o", tmp_path / "no/such/x.png", "--size", "8x8")
    assert result.returncode == 2 and "does not exist" in result.stderr
    result = run("render", ROOT / "scenes/menger.toml", "-o", tmp_path / "x.png", "--size", "big")
    assert result.returncode == 2 and "expected WIDTHxHEIGHT" in result.stderr


def test_list_shows_every_fractal_and_effect_with_parameters():
    result = run("list")
    assert result.returncode == 0
    for name, unit in {**catalog.fractals(), **catalog.effects()}.items():
        assert f"  {name}: {unit.help}" in result.stdout
        for param in unit.params:
            assert param.key in result.stdout and param.help in result.stdout
    assert "power          float  2..16            default 8.0" in result.stdout


def test_output_must_be_a_png_and_counts_positive(tmp_path):
    result = run("render", ROOT / "scenes/menger.toml", "-o", tmp_path / "x.jpg", "--size", "8x8")
    assert result.returncode == 2 and "give it a .png, .exr or .tif name" in result.stderr
    assert not (tmp_path / "x.jpg").exists()
    result = run("bench", "effects", "--runs", "0", "--out", tmp_path)
    assert result.returncode == 2 and "--runs: expected a whole number of at least 1" in result.stderr
    result = run("bench", "accuracy", "--fractal", "nope", "--out", tmp_path)
    assert result.returncode == 2 and "unknown fractal 'nope'" in result.stderr


def test_bench_objects_and_scenes_against_a_baseline_write_their_tables(tmp_path):
    result = run("bench", "objects", "--size", "16x16", "--runs", "1", "--out", tmp_path)
    assert result.returncode == 0, result.stderr
    report = (tmp_path / "objects.md").read_text()
    assert "## menger_and_sphere" in report and "| objects[1] | sphere, smooth_union |" in report
    result = run("bench", "scenes", "--size", "16x16", "--runs", "1", "--baseline", ROOT / "shaders", "--out", tmp_path)
    assert result.returncode == 0, result.stderr
    row = next(line for line in (tmp_path / "scenes.md").read_text().splitlines() if line.startswith("| menger |"))
    assert float(row.split("|")[5]) > 0  # the ratio against the same shaders: about 1
    result = run("bench", "scenes", "--baseline", tmp_path, "--out", tmp_path)
    assert result.returncode == 2 and "is not a shaders/ folder" in result.stderr


def test_bench_writes_into_docs_only_in_fractalviews_checkout(tmp_path):
    from fractalview.bench import default_folder

    assert default_folder(tmp_path) == ROOT / "docs"  # these tests run from the checkout
    other = tmp_path / "other"
    (other / "docs").mkdir(parents=True)
    assert default_folder(tmp_path, other) == tmp_path / "fractalview-bench"  # no pyproject.toml
    (other / "pyproject.toml").write_text('[project]\nname = "someone-else"\n')
    assert default_folder(tmp_path, other) == tmp_path / "fractalview-bench"
    (other / "pyproject.toml").write_text('[project]\nname = "fractalview"\n')
    assert default_folder(tmp_path, other) == other / "docs"
    (other / "docs").rmdir()
    assert default_folder(tmp_path, other) == tmp_path / "fractalview-bench"


@pytest.mark.parametrize("installed", [False, True])
def test_bench_says_where_it_wrote(tmp_path, monkeypatch, capsys, installed):
    import fractalview.bench
    from fractalview import cli
    from fractalview.bench import deep_zoom

    folders = []
    monkeypatch.setattr(deep_zoom, "run", lambda folder: folders.append(folder) or 0)  # no benchmark run
    monkeypatch.chdir(tmp_path)
    if installed:  # the package as a wheel puts it, with no checkout around it
        monkeypatch.setattr(fractalview.bench, "_REPOSITORY", tmp_path / "site-packages")
    assert cli.main(["bench", "zoom"]) == 0
    expected = tmp_path / "fractalview-bench" if installed else ROOT / "docs"
    assert folders == [expected]
    assert capsys.readouterr().out.splitlines()[-1] == f"wrote the zoom report to {expected}"


def test_the_readme_lists_every_benchmark():
    from fractalview.commands.bench import BENCHMARKS

    readme = (ROOT / "README.md").read_text()
    synopsis = next(line for line in readme.splitlines() if line.startswith("    fractalview bench "))
    assert synopsis.split()[2].split("|") == list(BENCHMARKS), "README: the bench synopsis lacks a benchmark"
    rows = [line.split("`")[1].split()[2] for line in readme.splitlines() if line.startswith("| `fractalview bench ")]
    assert sorted(rows) == sorted(BENCHMARKS), "README: the Benchmarks table lacks a benchmark"


def test_render_refuses_a_dangling_link_before_rendering(tmp_path):
    link = tmp_path / "out.png"
    link.symlink_to(tmp_path / "elsewhere.png")
    result = run("render", ROOT / "scenes/menger.toml", "-o", link, "--size", "4096x4096")
    assert result.returncode == 2 and "already exists" in result.stderr and "rendering" not in result.stderr
    assert link.is_symlink() and not (tmp_path / "elsewhere.png").exists()


def test_aa_sets_every_pixels_samples_and_is_embedded(tmp_path):
    from fractalview import load_scene

    out = tmp_path / "t.png"
    result = run("render", ROOT / "scenes/tree.toml", "-o", out, "--size", "32x18", "--quality", "final", "--aa", "3")
    assert result.returncode == 0, result.stderr
    quality = load_scene(out).quality
    assert quality["aa"] == 3 and quality["aa_max"] == 0  # the preset's adaptivity is off: 3 for each pixel
    for bad in ("0", "257", "x"):
        result = run("render", ROOT / "scenes/tree.toml", "-o", tmp_path / "b.png", "--aa", bad)
        assert result.returncode == 2 and "--aa: expected a whole number from 1 to 256" in result.stderr
        assert not (tmp_path / "b.png").exists()


@pytest.mark.parametrize("word, nearest", [("rendr", "render"), ("anmate", "animate"), ("lsit", "list"),
                                           ("chek", "check")])
def test_a_mistyped_subcommand_is_named(tmp_path, monkeypatch, capsys, word, nearest):
    from fractalview import cli

    monkeypatch.chdir(tmp_path)
    assert cli.main([word, "x.toml", "-o", "x.png"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"did you mean {nearest}?" in err and repr(word) in err


@pytest.mark.parametrize("word", ["menger", "bogus", "./rendr"])
def test_a_missing_scene_is_not_taken_for_a_subcommand(tmp_path, monkeypatch, capsys, word):
    from fractalview import cli

    monkeypatch.chdir(tmp_path)
    assert cli.main([word]) == 2
    assert capsys.readouterr().err.strip() == f"fractalview: error: {word.removeprefix('./')}: no such file"


def test_a_file_named_like_a_slip_opens_as_a_scene(tmp_path, monkeypatch):
    from fractalview import cli

    monkeypatch.chdir(tmp_path)
    (tmp_path / "rendr").write_text("not a scene")
    assert cli._mistyped_subcommand("rendr") is None


def test_one_frame_is_one_frame(tmp_path, capsys):
    from fractalview import cli

    scene = ROOT / "scenes/anim_menger_orbit.toml"
    assert cli.main(["animate", str(scene), "-o", f"{tmp_path}/", "--size", "8x8", "--frames", "0:1"]) == 0
    out = capsys.readouterr().out
    assert f"wrote 1 frame to {tmp_path}{os.sep} (" in out, out
