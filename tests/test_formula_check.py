"""`fractalview check FILE.glsl` (issue 16): a good formula passes, an overshooting DE is flagged with a
lower step factor and the line to change, NaN at a hard point is named, and a file it cannot check is
one line with exit status 2. Few rays: the template's DE is exact, so even 48 rays discriminate."""

from __future__ import annotations

import os
import re

import pytest

from fractalview.library import catalog
from fractalview import cli
from fractalview.formulas.new import create
from fractalview.library.paths import shaders_dir

RAYS = ["--rays", "48"]


@pytest.fixture
def folder(tmp_path, monkeypatch):
    """A FRACTALVIEW_PATH folder of this test's own; the catalogue read afresh, and again after."""
    root = tmp_path / "f"
    monkeypatch.setenv("FRACTALVIEW_PATH", str(root))
    catalog.reload()
    yield root
    monkeypatch.undo()
    catalog.reload()


def edited(source, old: str, new: str) -> int:
    """Replace a line's text in the formula's file; the line's number."""
    lines = source.read_text().splitlines()
    at = next(i for i, line in enumerate(lines) if old in line)
    lines[at] = lines[at].replace(old, new)
    source.write_text("\n".join(lines) + "\n")
    catalog.reload()
    return at + 1


def line_of(source, text: str) -> int:
    return next(i for i, line in enumerate(source.read_text().splitlines(), 1) if text in line)


def test_a_new_fractal_passes(folder, renderer, capsys):
    source, _ = create("fractal", "goodone", root=folder)
    assert cli.main(["check", str(source), *RAYS]) == 0
    out = capsys.readouterr().out
    assert "fractal goodone" in out and "safe:" in out
    assert f"declared 1 ({source}:{line_of(source, 'const float goodone_step_factor')})" in out


def test_an_overshooting_de_gets_a_lower_step_factor_and_the_line_to_change(folder, renderer, capsys):
    source, _ = create("fractal", "overshoot", root=folder)
    edited(source, "return fBox(p, vec3(1.0)) / scale;", "return 3.0 * fBox(p, vec3(1.0)) / scale;")
    assert cli.main(["check", str(source), *RAYS]) == 1
    out = capsys.readouterr().out
    line = line_of(source, "const float overshoot_step_factor = 1.0;")
    problem = next(row for row in out.splitlines() if row.strip().startswith(f"{source}:{line}:"))
    assert "overshoots" in problem and float(re.search(r"set it to ([0-9.]+)", problem).group(1)) == 0.3


def test_nan_at_the_origin_is_named(folder, renderer, capsys):
    source, _ = create("fractal", "divides", root=folder)
    edited(source, "orbit.degree = divides_scale;", "orbit.degree = divides_scale; vec3 towards = p / length(p);")
    edited(source, "return fBox(p, vec3(1.0)) / scale;", "return fBox(p, vec3(1.0)) / scale * dot(towards, towards);")
    assert cli.main(["check", str(source), *RAYS]) == 1
    assert f"{source}: the DE is NaN at the origin" in capsys.readouterr().out


def test_a_shipped_fractal_and_a_new_shape_pass(folder, renderer, capsys):
    assert cli.main(["check", str(shaders_dir() / "fractals" / "menger.glsl"), *RAYS]) == 0
    source, _ = create("shape", "goodshape", root=folder)
    assert cli.main(["check", str(source), *RAYS]) == 0
    out = capsys.readouterr().out
    assert "fractal menger" in out and "shape goodshape" in out and out.count("safe:") == 2


def test_a_file_in_a_fractals_folder_outside_the_path_is_checked_and_the_path_left_as_it_was(
        folder, tmp_path, renderer, capsys):
    source, _ = create("fractal", "visiting", root=tmp_path / "elsewhere")
    before = os.environ["FRACTALVIEW_PATH"]
    assert cli.main(["check", str(source), *RAYS]) == 0
    assert "safe:" in capsys.readouterr().out
    assert os.environ["FRACTALVIEW_PATH"] == before and "visiting" not in catalog.fractals()


def test_a_file_outside_any_formula_folder_is_one_line_and_status_2(tmp_path, capsys):
    loose = tmp_path / "loose.glsl"
    loose.write_text((shaders_dir() / "templates" / "fractal.glsl").read_text().replace("NAME", "loose"))
    assert cli.main(["check", str(loose)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("fractalview: error: check:") and "fractals/" in err


def test_a_file_that_does_not_compile_is_one_line_naming_its_line_and_status_2(folder, renderer, capsys):
    source, _ = create("fractal", "broken", root=folder)
    line = edited(source, "scale *= s;", "scale *= undeclared_thing;")
    assert cli.main(["check", str(source)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{source}:{line}:" in err
