"""The explorer's timeline without a window: the clock (advance, loop, stop at the end), the scene drawn
at the current time, keys set and deleted through the Scene, and undo seeing those edits."""

from __future__ import annotations

import pytest

import fractalview
from fractalview.playback import scene_at
from fractalview.explorer.progressive import MOVING, Scheduler
from fractalview.playback.shutter import offset
from fractalview.explorer.timeline import NEW_DURATION, Timeline
from fractalview.explorer.undo import UndoStack
from fractalview.model.scene import SceneError, scene_from_dict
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


# --- edits at the current time ------------------------------------------------------------------------

def test_a_driven_value_is_edited_at_this_time_only_and_dropped_when_the_time_moves(morph):
    timeline = Timeline()
    timeline.seek(morph, 3.0)
    assert timeline.drives(morph, "params.power") and not timeline.drives(morph, "params.bailout")
    assert timeline.drives(morph, "camera.target")  # the camera's view is keyed: all of it is driven
    timeline.edit(morph, "params.power", 5.5)
    assert timeline.scene_now(morph).params["power"] == 5.5
    assert timeline.state(morph, "params.power") == "edited"
    assert scene_at(morph, 3.0).params["power"] != 5.5  # the Scene itself is unchanged
    timeline.seek(morph, 3.0)  # no move: kept
    assert timeline.scene_now(morph).params["power"] == 5.5 and not timeline.dropped
    timeline.seek(morph, 4.0)
    assert timeline.dropped == ["params.power"] and not timeline.edits
    assert timeline.scene_now(morph) == scene_at(morph, 4.0)


def test_an_edit_that_does_not_fit_is_refused_and_changes_nothing(morph):
    timeline = Timeline()
    with pytest.raises(SceneError, match="power"):
        timeline.edit(morph, "params.power", 1e9)
    with pytest.raises(SceneError, match="quality.aa"):
        timeline.edit(morph, "quality.aa", 4)
    assert not timeline.edits


def test_set_key_keeps_the_edit_and_keys_the_values_edited_in_the_scene(morph):
    timeline = Timeline()
    timeline.seek(morph, 3.0)
    timeline.edit(morph, "params.power", 5.5)
    edited = morph.edited("lighting", "sun_direction", (0.1, 0.2, 0.9))  # no track drives it
    timeline.touch("lighting.sun_direction")
    timeline.touch("quality.aa")  # a renderer setting: not keyable, left to the Scene
    keyed = timeline.set_key(edited)
    key = next(k for k in keyed.animation.keys if k.time == 3.0)
    assert key.values["params.power"] == 5.5
    assert key.values["lighting.sun_direction"] == (0.1, 0.2, 0.9)
    assert "quality.aa" not in key.values
    assert not timeline.edits and not timeline.touched
    assert timeline.state(keyed, "params.power") == "key"
    timeline.seek(keyed, 4.0)
    assert timeline.state(keyed, "params.power") == "driven" and timeline.state(keyed, "params.bailout") is None
    assert scene_at(keyed, 3.0).params["power"] == pytest.approx(5.5)


def test_keying_a_flown_view_keeps_the_other_camera_keys_views(morph):
    """morph keys only camera.position: a flown view also keys the target, and the other camera keys get
    theirs as they showed it, so that their views do not move."""
    timeline = Timeline()
    timeline.seek(morph, 3.0)
    timeline.edit(morph, "camera.position", (1.0, 2.5, 1.5))
    timeline.edit(morph, "camera.target", (0.3, 0.0, 0.0))
    keyed = timeline.set_key(morph)
    assert all("camera.target" in k.values for k in keyed.animation.keys)
    for t in (0.0, 6.0, 12.0):
        before, after = scene_at(morph, t).camera, scene_at(keyed, t).camera
        for name in ("position", "target", "up"):
            assert after[name] == pytest.approx(before[name], abs=1e-6), (t, name)
    now = scene_at(keyed, 3.0).camera
    assert now["position"] == pytest.approx((1.0, 2.5, 1.5)) and now["target"] == pytest.approx((0.3, 0.0, 0.0))


def test_a_still_scene_keyed_gets_an_animation_and_a_view_key():
    still = fractalview.load_scene(ROOT / "scenes" / "mandelbulb.toml")
    timeline = Timeline()
    assert not timeline.drives(still, "camera.position")
    keyed = timeline.set_key(still)
    assert keyed.animation.duration == NEW_DURATION and len(keyed.animation.keys) == 1
    assert set(keyed.animation.keys[0].values) == {"camera.position", "camera.target", "camera.up"}
    later = scene_at(keyed, 5.0).camera  # one key: the view it holds, at every time
    for name in ("position", "target"):
        assert later[name] == pytest.approx(still.camera[name], abs=1e-9)


def test_a_recorded_flight_becomes_camera_keys_and_the_timeline_grows_to_fit():
    still = fractalview.load_scene(ROOT / "scenes" / "mandelbulb.toml")
    timeline = Timeline()
    scene = timeline.start_flight(still)
    assert timeline.recording and timeline.playing and scene.animation.duration == NEW_DURATION
    x, y, z = still.camera["position"]
    step = 0.04
    for i in range(1, 400):  # 16 s of flight at 25 frames a second, past the 10 s timeline
        timeline.advance(scene, step)
        timeline.edit(scene, "camera.position", (x, y - 0.05 * i * step, z))
        timeline.edit(scene, "camera.target", (0.0, -0.05 * i * step, -0.1))
        timeline.sample(scene)
    assert timeline.time == pytest.approx(399 * step)
    assert timeline.scene_now(scene).camera["position"][1] == pytest.approx(y - 0.05 * 399 * step)
    timeline.play(scene, False)  # pause does not stop a recording
    assert timeline.recording
    flown, made = timeline.stop_flight(scene)
    assert not timeline.recording and not timeline.playing and not timeline.edits
    assert flown.animation.duration >= 399 * step and made >= 10
    middle = scene_at(flown, 8.0).camera["position"]
    assert middle == pytest.approx((x, y - 0.05 * 8.0, z), abs=1e-3)


def test_a_still_view_accumulates_its_samples_over_the_shutter(morph):
    data = morph.to_dict()
    data["animation"]["shutter"] = 1.0
    blurred = scene_from_dict(data, "<shutter>")
    timeline = Timeline()
    timeline.seek(blurred, 3.0)
    assert timeline.sample_scene(blurred, 0) is timeline.scene_now(blurred)  # sample 0: the frame's time
    powers = [timeline.sample_scene(blurred, k).params["power"] for k in range(8)]
    at = [scene_at(blurred, 3.0 + offset(k) / blurred.animation.fps).params["power"] for k in range(8)]
    assert powers == pytest.approx(at) and len(set(powers)) == 8
    timeline.edit(blurred, "params.power", 4.0)  # held at this time: in every sample
    assert {timeline.sample_scene(blurred, k).params["power"] for k in range(8)} == {4.0}
    frozen = timeline.sampler(blurred)
    timeline.seek(blurred, 9.0)  # a screenshot's sampler keeps the time it was taken at
    assert frozen(3).params["power"] == 4.0
    still = Timeline()
    assert still.sample_scene(morph, 5) is still.scene_now(morph)  # no shutter: every sample is the frame
