"""The explorer's timeline without a window: the clock (advance, loop, stop at the end), the scene drawn
at the current time, keys set and deleted through the Scene, and undo seeing those edits."""

from __future__ import annotations

import pytest

import fractalview
from fractalview.animation import scene_at
from fractalview.explorer.progressive import MOVING, Scheduler
from fractalview.explorer.timeline import Timeline
from fractalview.explorer.undo import UndoStack
from fractalview.scene import scene_from_dict
from conftest import ROOT

MORPH = ROOT / "scenes" / "anim_power_morph.toml"


@pytest.fixture(scope="module")
def morph():
    return fractalview.load_scene(MORPH)


def test_advance_moves_by_wall_time_only_while_playing(morph):
    timeline = Timeline()
    timeline.advance(morph, 1.0)
    assert timeline.time == 0.0  # paused
    timeline.play(morph, True)
    timeline.advance(morph, 0.25)
    timeline.advance(morph, 0.5)
    assert timeline.time == pytest.approx(0.75)  # the sum of the frames' dt, however many frames
    timeline.play(morph, False)
    timeline.advance(morph, 3.0)
    assert timeline.time == pytest.approx(0.75)


def test_loop_wraps_and_no_loop_stops_at_the_end(morph):
    timeline = Timeline()
    timeline.seek(morph, 11.5)
    timeline.play(morph, True)
    timeline.advance(morph, 1.0)
    assert timeline.playing and timeline.time == pytest.approx(0.5)
    timeline.loop = False
    timeline.seek(morph, 11.5)
    timeline.advance(morph, 1.0)
    assert not timeline.playing and timeline.time == morph.animation.duration
    timeline.play(morph, True)  # played again from the end: from the start
    assert timeline.playing and timeline.time == 0.0


def test_seek_clamps_and_a_still_scene_never_plays():
    still = fractalview.load_scene(ROOT / "scenes" / "mandelbulb.toml")
    timeline = Timeline()
    timeline.play(still, True)
    assert not timeline.playing
    timeline.seek(still, 5.0)
    assert timeline.time == 0.0 and timeline.scene_now(still) is still


def test_scene_now_is_the_scene_at_the_time_and_changes_as_time_moves(morph):
    timeline = Timeline()
    timeline.seek(morph, 3.0)
    now = timeline.scene_now(morph)
    assert now == scene_at(morph, 3.0) and now.animation is None
    assert timeline.scene_now(morph) is now  # one per (scene, time): a still view stays still
    timeline.play(morph, True)
    timeline.advance(morph, 0.1)
    assert timeline.scene_now(morph) != now
    # a new scene each frame counts as a change for the progressive scheduler: previews, not stills
    scheduler = Scheduler(budget_s=0.03)
    scheduler.begin_frame(0.0, (64, 40), True, 1)
    scheduler.begin_frame(10.0, (64, 40), False, 1)  # long still: it settles and starts refining
    assert scheduler.phase != MOVING
    scheduler.begin_frame(10.1, (64, 40), timeline.scene_now(morph) != now, 1)
    assert scheduler.phase == MOVING


def test_previous_and_next_key(morph):
    timeline = Timeline()
    timeline.seek(morph, 3.0)
    assert (timeline.previous_key(morph), timeline.next_key(morph)) == (0.0, 6.0)
    timeline.seek(morph, 6.0)
    assert timeline.key_here(morph)
    assert (timeline.previous_key(morph), timeline.next_key(morph)) == (0.0, 12.0)
    timeline.seek(morph, 12.0)
    assert timeline.next_key(morph) is None


def test_set_key_keys_the_tracked_values_as_shown_and_delete_key_takes_it_away(morph):
    timeline = Timeline()
    timeline.seek(morph, 3.0)
    shown = timeline.scene_now(morph)
    keyed = timeline.set_key(morph)
    times = [key.time for key in keyed.animation.keys]
    assert times == [0.0, 3.0, 6.0, 12.0]
    key = keyed.animation.keys[1]
    assert set(key.values) == {"params.power", "colouring.base", "camera.position"}
    assert key.values["params.power"] == shown.params["power"]
    assert key.values["camera.position"] == shown.camera["position"]
    assert timeline.key_here(keyed)
    # the key is in the file's data: it saves and loads back
    assert scene_from_dict(keyed.to_dict(), "<again>") == keyed
    # set again after an edit of the key: replaced, not doubled
    assert [k.time for k in timeline.set_key(keyed).animation.keys] == times
    assert timeline.delete_key(keyed) == morph
    timeline.seek(morph, 4.0)
    assert timeline.delete_key(morph) is morph  # no key here: nothing to delete


def test_undo_walks_key_edits(morph):
    timeline = Timeline()
    undo = UndoStack(morph)
    timeline.seek(morph, 9.0)
    keyed = timeline.set_key(morph)
    undo.push(keyed)
    timeline.seek(keyed, 6.0)
    fewer = timeline.delete_key(keyed)
    undo.push(fewer)
    assert [k.time for k in fewer.animation.keys] == [0.0, 9.0, 12.0]
    assert undo.undo() == keyed
    assert undo.undo() == morph
    assert undo.redo() == keyed
