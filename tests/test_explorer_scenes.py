"""The explorer's scene browser and fractal switching, without a window: the listing of shipped scenes
and their thumbnails, the recent files' list, the view a switch of fractal takes, and the file dialogs'
bookkeeping (explorer/scene_list.py, recent_files.py, fractal_switch.py, file_dialogs.py)."""

from __future__ import annotations

import os
import time

import pytest

import fractalview
from fractalview.explorer import file_dialogs, settings
from fractalview.explorer.fractal_switch import own_scene, switched
from fractalview.explorer.recent_files import LIMIT, RecentFiles
from fractalview.explorer.scene_list import about, shipped_scenes
from fractalview.model.scene import SceneError
from conftest import ROOT

SCENES = ROOT / "scenes"


# --- the listing -----------------------------------------------------------------------------------------

def test_every_shipped_scene_is_listed_with_its_gallery_picture():
    entries = shipped_scenes()
    assert [e.name for e in entries] == sorted(p.stem for p in SCENES.glob("*.toml"))
    names = {e.name: e for e in entries}
    assert "hybrid_mandelbox_mandelbulb" in names and "menger_and_sphere" in names  # not NAME.toml of a fractal
    for entry in entries:
        picture = ROOT / "docs" / "gallery" / f"{entry.name}.png"
        assert entry.thumbnail == (picture if picture.exists() else None), entry.name
        assert entry.path == SCENES / f"{entry.name}.toml"
    assert names["tree"].thumbnail is not None
    assert names["tree"].about.startswith("A fractal tree: nine levels of forks")


def test_any_name_is_listed_and_a_scene_without_a_picture_has_none(tmp_path):
    folder, gallery = tmp_path / "scenes", tmp_path / "docs" / "gallery"
    folder.mkdir()
    gallery.mkdir(parents=True)
    (folder / "my view 2.toml").write_text("# mine\n#\n# two lines\nfractal = 'menger'\n")
    (folder / "b.toml").write_bytes(b"\xff\xfe not text")
    (folder / "notes.txt").write_text("not a scene")
    (gallery / "b.png").write_bytes(b"")
    entries = shipped_scenes(folder)
    assert [(e.name, e.about, e.thumbnail) for e in entries] == [
        ("b", "", gallery / "b.png"), ("my view 2", "mine two lines", None)]
    assert shipped_scenes(folder, gallery=tmp_path / "elsewhere")[0].thumbnail is None
    assert about(tmp_path / "missing.toml") == ""


# --- recent files ----------------------------------------------------------------------------------------

def test_recent_files_newest_first_once_each_and_kept(tmp_path):
    path = tmp_path / "state" / "recent.toml"
    recent = RecentFiles(path)
    for name in ("a.toml", "b.toml", "a.toml", "c.png"):
        recent.add(tmp_path / name)
    assert recent.items == [str(tmp_path / n) for n in ("c.png", "a.toml", "b.toml")]
    assert RecentFiles(path).items == recent.items  # read back from the file


def test_recent_files_are_capped_absolute_and_missing_ones_skipped(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    recent = RecentFiles(tmp_path / "recent.toml")
    for n in range(LIMIT + 5):
        recent.add(f"s{n}.toml")
    assert len(recent.items) == LIMIT and recent.items[0] == str(tmp_path / f"s{LIMIT + 4}.toml")
    (tmp_path / "s13.toml").write_text("")
    assert recent.existing() == [tmp_path / "s13.toml"]
    assert len(RecentFiles(tmp_path / "recent.toml", limit=3).items) == 3


@pytest.mark.parametrize("content", [b"\xff\xfe\x00", b"files = [", b"files = 3", b'files = [1, "a\\u0007"]',
                                     b"files = [" + b"'x'," * 40000 + b"]"])
def test_a_broken_recent_files_list_is_an_empty_list_written_afresh(tmp_path, content):
    path = tmp_path / "recent.toml"
    path.write_bytes(content)
    recent = RecentFiles(path)
    assert recent.items == []
    recent.add(tmp_path / "a.toml")
    assert RecentFiles(path).items == [str(tmp_path / "a.toml")]


def test_recent_files_that_cannot_be_written_live_in_memory(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    recent = RecentFiles(blocker / "recent.toml")  # its folder is a file
    recent.add(tmp_path / "a.toml")
    assert recent.items == [str(tmp_path / "a.toml")]
    RecentFiles(None).add("a.toml")


def test_the_recent_files_setting():
    assert settings.from_environment({"FRACTALVIEW_RECENT": "/x/r.toml"}).recent.as_posix() == "/x/r.toml"
    assert settings.from_environment({"XDG_STATE_HOME": "/s"}).recent.as_posix() == "/s/fractalview/recent.toml"


# --- switching fractal -----------------------------------------------------------------------------------

def test_switching_fractal_takes_its_own_scenes_view_and_keeps_the_rest():
    scene = fractalview.load_scene(SCENES / "mandelbulb.toml").with_effect("fog", True)
    box = fractalview.load_scene(SCENES / "mandelbox.toml")
    new, home, message = switched(scene, "mandelbox")
    assert new.fractal == "mandelbox" and new.camera == box.camera and home == dict(box.camera)
    assert new.params == box.params and new.lighting == box.lighting
    assert new.colouring == scene.colouring and "fog" in new.effects
    assert "mandelbox.toml" in message


def test_keep_camera_keeps_the_camera_and_r_still_knows_the_fractals_view():
    scene = fractalview.load_scene(SCENES / "mandelbulb.toml")
    new, home, message = switched(scene, "tree", keep_camera=True)
    assert new.fractal == "tree" and new.camera == scene.camera and "kept the camera" in message
    assert home == dict(fractalview.load_scene(SCENES / "tree.toml").camera)


def test_a_hybrid_switches_to_a_plain_fractal_in_its_view():
    hybrid = fractalview.load_scene(SCENES / "hybrid_mandelbox_mandelbulb.toml")
    new, _, _ = switched(hybrid, "menger")
    assert not new.hybrid and new.camera == fractalview.load_scene(SCENES / "menger.toml").camera


def test_a_fractal_without_a_scene_of_its_own_takes_its_defaults(tmp_path):
    scene = fractalview.load_scene(SCENES / "mandelbulb.toml")
    assert own_scene("menger", tmp_path) is None
    new, home, message = switched(scene, "menger", folder=tmp_path)
    assert new == scene.with_fractal("menger") and home is None and "no scenes/menger.toml" in message
    (tmp_path / "menger.toml").write_text((SCENES / "kifs.toml").read_text())  # shows another fractal
    assert switched(scene, "menger", folder=tmp_path)[0] == scene.with_fractal("menger")


def test_a_broken_own_scene_is_one_line_naming_it(tmp_path):
    (tmp_path / "menger.toml").write_text("fractal = 'menger'\n[params]\nscale = 'big'\n")
    with pytest.raises(SceneError, match="menger.toml") as caught:
        switched(fractalview.load_scene(SCENES / "mandelbulb.toml"), "menger", folder=tmp_path)
    assert "\n" not in str(caught.value)


# --- file dialogs ----------------------------------------------------------------------------------------

class Answered:
    def __init__(self, answer, ready=True):
        self.answer, self.is_ready = answer, ready

    def ready(self, timeout=20):
        return self.is_ready

    def result(self):
        return self.answer


def test_without_a_helper_there_is_one_line_and_no_dialog(monkeypatch):
    monkeypatch.setattr(file_dialogs.sys, "platform", "linux")
    monkeypatch.setattr(file_dialogs.shutil, "which", lambda name: None)
    dialogs = file_dialogs.FileDialogs()
    assert dialogs.helper is None and "zenity or kdialog" in dialogs.missing and "\n" not in dialogs.missing
    dialogs.open("/tmp/")
    assert not dialogs.busy and dialogs.poll() is None
    monkeypatch.setattr(file_dialogs.shutil, "which", lambda name: "/usr/bin/kdialog" if name == "kdialog" else None)
    assert file_dialogs.helper() == "kdialog"


def test_a_dialog_is_polled_until_answered():
    dialogs = file_dialogs.FileDialogs()
    waiting = Answered(["/a/b.toml"], ready=False)
    dialogs._asked = ("open", waiting)
    assert dialogs.poll() is None and dialogs.busy
    waiting.is_ready = True
    assert dialogs.poll() == ("open", "/a/b.toml") and not dialogs.busy
    dialogs._asked = ("open", Answered([]))  # cancelled
    assert dialogs.poll() is None and not dialogs.busy
    dialogs._asked = ("save", Answered("/a/c.toml"))
    assert dialogs.poll() == ("save", "/a/c.toml")


def fake_zenity(folder, answer: str):
    """A stand-in for zenity on PATH: it records its arguments and answers `answer` (nothing: cancelled)."""
    script = folder / "zenity"
    script.write_text(f'#!/bin/sh\necho "$@" >> "{folder}/asked"\n' +
                      (f'echo "{answer}"\n' if answer else "exit 1\n"))
    script.chmod(0o755)
    return folder / "asked"


def poll_until_answered(dialogs, timeout=20.0):
    deadline = time.monotonic() + timeout
    while dialogs.busy and time.monotonic() < deadline:
        answer = dialogs.poll()
        if answer is not None:
            return answer
        time.sleep(0.02)
    assert not dialogs.busy, "the dialog never answered"
    return None


def test_pfd_runs_the_helper_without_blocking_and_gives_its_answer(tmp_path, monkeypatch):
    asked = fake_zenity(tmp_path, str(tmp_path / "picked.toml"))
    monkeypatch.setenv("PATH", f"{tmp_path}:{os.environ['PATH']}")
    monkeypatch.setattr(file_dialogs.sys, "platform", "linux")
    dialogs = file_dialogs.FileDialogs()
    assert dialogs.helper == "zenity"
    dialogs.open(str(tmp_path) + "/")
    assert dialogs.busy  # started, not waited for
    assert poll_until_answered(dialogs) == ("open", str(tmp_path / "picked.toml"))
    dialogs.save(str(tmp_path / "a.toml"))
    assert poll_until_answered(dialogs) == ("save", str(tmp_path / "picked.toml"))
    said = asked.read_text()
    assert "--file-selection" in said and "--save" in said and "*.toml" in said
    fake_zenity(tmp_path, "")  # the user cancels
    dialogs.open(str(tmp_path))
    assert poll_until_answered(dialogs) is None
