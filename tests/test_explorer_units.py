"""The explorer's logic without a window: camera maths, undo, the progressive scheduler, effect timing,
screenshots, bookmarks, settings and hot reload; and, on the headless context, the window's drawing
path (tiles accumulated in place) against Renderer.render."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import fractalview
from fractalview.library import catalog
from fractalview.explorer import bookmarks as bookmarks_module
from fractalview.explorer import hot_reload, screenshots, settings
from fractalview.explorer.camera_controller import MIN_DISTANCE, ORBIT, CameraController, Movement, basis
from fractalview.explorer.effect_costs import WITH, EffectCosts
from fractalview.explorer.progressive import CONVERGED, MOVING, REFINING, Scheduler, plan_tiles
from fractalview.explorer.undo import UndoStack
from fractalview.formats.files import OutputError
from fractalview.rendering.renderer import _jitter
from fractalview.model.scene import SceneError
from conftest import ROOT, scene_of

EXPLORER = ROOT / "src" / "fractalview" / "explorer"


# --- camera ---------------------------------------------------------------------------------------------

def sphere(point) -> float:
    """Distance to the unit sphere: an exact DE to test against."""
    return float(np.linalg.norm(point)) - 1.0


CAMERA = {"position": (0.0, -4.0, 0.0), "target": (0.0, 0.0, 0.0), "up": (0.0, 0.0, 1.0), "fov": 45.0}


def test_fly_forward_moves_along_the_view_at_a_speed_set_by_the_distance():
    controller = CameraController(sphere)
    far = controller.move(CAMERA, Movement(forward=1), dt=0.1)
    assert far["position"] == pytest.approx((0.0, -4.0 + 0.1 * 3.0, 0.0))  # speed 1 x distance 3
    assert np.subtract(far["target"], far["position"]) == pytest.approx((0.0, 4.0, 0.0))  # target travels along
    near = controller.move({**CAMERA, "position": (0.0, -1.5, 0.0)}, Movement(forward=1), dt=0.1)
    assert near["position"][1] - -1.5 == pytest.approx(0.05)  # a tenth of the distance 0.5
    fast = controller.move(CAMERA, Movement(forward=1), dt=0.1, fast=True)
    assert fast["position"][1] - -4.0 == pytest.approx(4 * 0.3)


def test_strafe_and_vertical_follow_the_camera_and_the_world_up():
    controller = CameraController(sphere)
    right = controller.move(CAMERA, Movement(right=1), dt=0.1)
    assert right["position"][0] > 0 and right["position"][1] == pytest.approx(-4.0)
    up = controller.move(CAMERA, Movement(up=1), dt=0.1)
    assert up["position"][2] > 0 and up["position"][0] == pytest.approx(0.0)
    down = controller.move(CAMERA, Movement(up=-1), dt=0.1)
    assert down["position"][2] < 0


def test_flying_into_the_surface_never_passes_through_it():
    controller = CameraController(sphere, speed=1000.0)
    camera = CAMERA
    for _ in range(200):
        camera = controller.move(camera, Movement(forward=1), dt=0.25, fast=True)
        assert sphere(np.array(camera["position"])) >= MIN_DISTANCE
    assert sphere(np.array(camera["position"])) < 1e-3  # and it does get close


def test_without_stop_at_surface_the_camera_can_pass_through():
    controller = CameraController(sphere, speed=20.0, stop_at_surface=False)
    camera = CAMERA
    for _ in range(20):
        camera = controller.move(camera, Movement(forward=1), dt=0.25)
    assert sphere(np.array(camera["position"])) < 0 or camera["position"][1] > 1.0


def test_speed_steps_and_limits():
    controller = CameraController(sphere)
    controller.change_speed(2)
    assert controller.speed == pytest.approx(1.5625)
    controller.change_speed(-1000)
    assert controller.speed == pytest.approx(1e-3)


def test_look_turns_by_one_pixel_angle_per_pixel_and_stops_short_of_the_zenith():
    controller = CameraController(sphere)
    turned = controller.look(CAMERA, dx=100, dy=0, height_px=450)
    _, forward, _, _ = basis(turned)
    assert forward[0] > 0  # dragging right looks right
    assert math.degrees(math.atan2(forward[0], forward[1])) == pytest.approx(10.0)  # 45 deg per 450 px
    assert turned["position"] == CAMERA["position"]
    up = controller.look(CAMERA, dx=0, dy=-10_000, height_px=450)
    _, forward, _, world_up = basis(up)
    assert 88.9 < math.degrees(math.asin(forward @ world_up)) < 89.01


def test_orbit_keeps_the_distance_to_the_target_and_dragging_down_shows_the_top():
    controller = CameraController(sphere, mode=ORBIT)
    turned = controller.orbit(CAMERA, dx=50, dy=0, height_px=400)
    assert np.linalg.norm(turned["position"]) == pytest.approx(4.0)
    assert turned["target"] == CAMERA["target"]
    assert turned["position"][0] != pytest.approx(0.0)
    over = controller.orbit(CAMERA, dx=0, dy=50, height_px=400)
    assert over["position"][2] > 0 and np.linalg.norm(over["position"]) == pytest.approx(4.0)


def test_orbit_close_to_the_surface_moves_less_than_the_distance():
    controller = CameraController(sphere, mode=ORBIT)
    close = {**CAMERA, "position": (0.0, -1.01, 0.0), "target": (0.0, 3.0, 0.0)}
    moved = controller.orbit(close, dx=400, dy=0, height_px=400)
    step = np.linalg.norm(np.subtract(moved["position"], close["position"]))
    assert 0 < step <= 0.5 * 0.01 + 1e-9


def test_zoom_approaches_the_target_and_stops_at_the_surface():
    controller = CameraController(sphere, mode=ORBIT)
    zoomed = controller.zoom(CAMERA, 1)
    assert zoomed["position"][1] == pytest.approx(-4.0 * 0.85)
    camera = CAMERA
    for _ in range(100):
        camera = controller.zoom(camera, 5)
    assert MIN_DISTANCE <= sphere(np.array(camera["position"])) < 1e-3
    out = controller.zoom(CAMERA, -1)
    assert out["position"][1] < -4.0


def test_orbit_keys_swing_and_zoom():
    controller = CameraController(sphere, mode=ORBIT)
    right = controller.move(CAMERA, Movement(right=1), dt=0.1)
    assert right["position"][0] > 0 and np.linalg.norm(right["position"]) == pytest.approx(4.0)
    closer = controller.move(CAMERA, Movement(forward=1), dt=0.1)
    assert np.linalg.norm(closer["position"]) < 4.0


def test_pick_target_finds_the_surface_in_the_middle_of_the_view():
    controller = CameraController(sphere)
    picked = controller.pick_target({**CAMERA, "target": (0.0, 10.0, 0.0)})
    assert picked["target"] == pytest.approx((0.0, -1.0, 0.0), abs=1e-3)
    away = {**CAMERA, "target": (0.0, -10.0, 0.0)}
    assert controller.pick_target(away) == away  # looking away: the target stays


def test_no_reference_distance_still_flies():
    controller = CameraController(lambda p: math.nan)
    moved = controller.move(CAMERA, Movement(forward=1), dt=0.1)
    assert moved["position"][1] > -4.0


def test_the_reference_distance_of_a_real_scene(renderer):
    from fractalview.explorer.surface import distance_function

    scene = scene_of("mandelbulb")
    de = distance_function(scene)
    assert 0.5 < de(np.array(scene.camera["position"])) < 4.0


# --- undo -----------------------------------------------------------------------------------------------

def test_undo_and_redo_walk_the_history():
    stack = UndoStack("a")
    assert stack.push("b") and stack.push("c") and not stack.push("c")
    assert stack.undo() == "b" and stack.undo() == "a" and stack.undo() is None
    assert stack.redo() == "b"
    stack.push("d")  # a new edit forgets what redo had
    assert stack.redo() is None and stack.current == "d" and len(stack) == 3


def test_undo_pushes_the_edit_in_progress_first():
    stack = UndoStack("a")
    assert stack.undo(live="b") == "a"
    assert stack.redo() == "b"


def test_settle_makes_one_step_of_a_gesture():
    stack = UndoStack(0)
    t = 0.0
    for value in range(1, 20):  # a slider drag: a new value every frame, then held
        t += 0.05
        assert not stack.settle(value, t, busy=True)
    assert not stack.settle(19, t + 1.0, busy=True)  # still held
    assert stack.settle(19, t + 1.1, busy=False)
    assert stack.undo() == 0  # the whole drag is one step


def test_a_drag_in_slow_frames_is_one_step():
    stack = UndoStack(0)
    for value in range(1, 6):  # a loaded machine: a second a frame, a new value in each
        assert not stack.settle(value, float(value), busy=True)
    assert stack.settle(5, 6.0, busy=False)
    assert stack.undo() == 0


def test_settle_waits_for_quiet():
    stack = UndoStack(0)
    assert not stack.settle(1, 0.0, busy=False)
    assert not stack.settle(1, 0.1, busy=False)
    assert stack.settle(1, 0.4, busy=False)


def test_a_gesture_starting_before_the_quiet_makes_the_edit_before_it_a_step():
    stack = UndoStack(0)
    assert not stack.settle(1, 0.0, busy=False)  # a key set (I), not yet quiet for long
    assert not stack.settle(2, 0.1, busy=True)  # a flight starts at once
    assert not stack.settle(3, 0.2, busy=True)
    assert stack.settle(3, 0.6, busy=False)
    assert stack.undo() == 1 and stack.undo() == 0  # the flight, then the key


def test_an_edit_before_a_gesture_is_a_step_of_its_own():
    stack = UndoStack(0)
    stack.settle(1, 0.0, busy=False)  # a key set (I)
    for t in (0.1, 0.5, 1.5):
        assert not stack.settle(1, t, busy=True)  # a keyed camera flown: the scene waits for the end
    stack.settle(2, 1.6, busy=False)  # W let go and F pressed within one frame: the flight's keys
    assert stack.settle(2, 2.0, busy=False)
    assert stack.undo() == 1 and stack.undo() == 0


def test_a_drag_with_a_pause_in_the_middle_is_one_step():
    stack = UndoStack(0)
    t = 0.0
    for value in (1, 2, 3, 3, 3, 3, 3, 3, 4, 5):  # held still for 1.5 s halfway, the button down
        t += 0.25
        assert not stack.settle(value, t, busy=True)
    assert stack.settle(5, t + 0.5, busy=False)
    assert stack.undo() == 0 and stack.undo() is None


def test_history_is_bounded():
    stack = UndoStack(0, limit=5)
    for v in range(1, 20):
        stack.push(v)
    assert len(stack) == 6


# --- progressive drawing --------------------------------------------------------------------------------

def run_frame(scheduler, now, size, changed, samples, seconds_per_pixel, log=None):
    """One frame with a fake GPU: each job takes pixels x seconds_per_pixel."""
    scheduler.begin_frame(now, size, changed, samples)
    spent, jobs = 0.0, []
    while (job := scheduler.next_job(spent)) is not None:
        took = job.pixels * seconds_per_pixel
        scheduler.finished(job, took)
        spent += took
        jobs.append(job)
    if log is not None:
        log.append((scheduler.status.phase, spent, jobs))
    return spent, jobs


def test_a_pass_whose_pixels_cost_far_more_than_the_previews_cuts_its_tiles_after_the_first():
    """The hybrid near its surface: previews at the draft quality cost a twentieth of a refined pixel, so
    the first pass's tiles were sized for pixels 20 times cheaper, and each took 150-200 ms of a 66 ms
    budget. After the first tile over the budget, the rest are cut to what the measured cost asks for."""
    scheduler = Scheduler(budget_s=0.066, settle_s=0.0)
    size, preview_cost = (1280, 720), 0.022 / 128 ** 2  # the first pass's tiles: 128 a side
    refined = 20 * preview_cost
    run_frame(scheduler, 0.0, size, True, 1, preview_cost)  # a preview: what the cost model learns
    frames, t, over = [], 0.1, 0
    while scheduler.status.phase != CONVERGED and t < 1000:
        _, jobs = run_frame(scheduler, t, size, False, 1, refined)
        over += sum(j.pixels * refined > 2 * 0.066 for j in jobs if j.kind == "tile")
        frames += jobs
        t += 0.1
    tiles = [j.region for j in frames if j.kind == "tile"]
    covered = np.zeros(size[::-1], int)
    for x, y, w, h in tiles:
        covered[y:y + h, x:x + w] += 1
    assert (covered == 1).all()  # every pixel drawn once in the pass, however its tiles were cut
    assert over == 1  # the first tile, before anything of the pass was measured; none after it


def test_moving_draws_one_preview_a_frame_sized_to_the_budget():
    scheduler = Scheduler(budget_s=0.05)
    size, cost = (1280, 720), 0.25 / (1280 * 720)  # a full frame takes 250 ms
    for frame in range(6):
        spent, jobs = run_frame(scheduler, frame * 0.05, size, True, 4, cost)
        assert [j.kind for j in jobs] == ["preview"] and scheduler.status.phase == MOVING
    w, h = jobs[0].image
    assert spent <= 0.05 * 1.05 and spent > 0.05 * 0.6  # holds the budget, without wasting it
    assert w / h == pytest.approx(1280 / 720, rel=0.02)


def test_still_view_refines_in_tiles_then_accumulates_to_convergence():
    scheduler = Scheduler(budget_s=0.05, settle_s=0.1)
    size, cost = (320, 200), 0.25 / (320 * 200)
    run_frame(scheduler, 0.0, size, True, 3, cost)
    coverage = np.zeros((3, 200, 320), int)
    jitters, restarts, frames, t = set(), 0, [], 0.2
    while scheduler.status.phase != CONVERGED:
        spent, jobs = run_frame(scheduler, t, size, False, 3, cost)
        t += 0.06
        frames.append(spent)
        for job in jobs:
            assert job.kind == "tile"
            x, y, w, h = job.region
            coverage[job.sample, y:y + h, x:x + w] += 1
            jitters.add((job.sample, job.jitter))
            restarts += job.restart
        assert len(frames) < 500
    assert (coverage == 1).all()  # every pixel once per pass
    assert jitters == {(s, _jitter(s)) for s in range(3)} and restarts == 1
    assert max(frames) <= 0.05 * 1.3  # tiles fit the budget
    assert scheduler.accumulated == 3 and not scheduler.busy
    assert scheduler.status.describe() == "converged (3 samples)"


def test_refining_reports_progress_and_a_change_goes_back_to_moving():
    scheduler = Scheduler(budget_s=0.05, settle_s=0.0)
    size, cost = (640, 400), 1.0 / (640 * 400)
    run_frame(scheduler, 0.0, size, True, 2, cost)
    run_frame(scheduler, 0.1, size, False, 2, cost)
    status = scheduler.status
    assert status.phase == REFINING and 0 < status.progress < 1
    assert status.describe().startswith("refining ") and status.describe().endswith("%")
    _, jobs = run_frame(scheduler, 0.2, size, True, 2, cost)
    assert [j.kind for j in jobs] == ["preview"] and scheduler.accumulated == 0


def test_a_fast_gpu_converges_at_once():
    scheduler = Scheduler(budget_s=0.05, settle_s=0.0)
    size, cost = (1280, 720), 0.002 / (1280 * 720)  # 2 ms a frame
    for frame in range(3):
        run_frame(scheduler, frame * 0.01, size, True, 4, cost)
    _, jobs = run_frame(scheduler, 0.04, size, True, 4, cost)
    assert jobs[0].image == size  # the preview is full size
    _, jobs = run_frame(scheduler, 0.05, size, False, 4, cost)
    assert scheduler.status.phase == CONVERGED
    assert [j.region for j in jobs] == [(0, 0, 1280, 720)] * 4  # one tile per pass, all in one frame


def test_more_samples_continue_from_a_converged_view():
    scheduler = Scheduler(budget_s=1.0, settle_s=0.0)
    size, cost = (64, 64), 1e-6
    run_frame(scheduler, 0.0, size, True, 1, cost)
    run_frame(scheduler, 0.1, size, False, 1, cost)
    assert scheduler.status.phase == CONVERGED
    _, jobs = run_frame(scheduler, 0.2, size, False, 3, cost)
    assert [j.sample for j in jobs] == [1, 2] and not any(j.restart for j in jobs)


def test_a_resize_restarts():
    scheduler = Scheduler(budget_s=1.0, settle_s=0.0)
    run_frame(scheduler, 0.0, (64, 64), True, 1, 1e-6)
    run_frame(scheduler, 0.1, (64, 64), False, 1, 1e-6)
    _, jobs = run_frame(scheduler, 0.2, (80, 50), False, 1, 1e-6)
    assert jobs[0].kind == "preview" and jobs[0].image == (80, 50)


def test_previews_and_tiles_keep_separate_costs():
    """Previews may be drawn at a draft quality, cheaper per pixel: that must not make tiles too big."""
    scheduler = Scheduler(budget_s=0.05, settle_s=0.0)
    size = (640, 400)
    run_frame(scheduler, 0.0, size, True, 1, 1e-8)  # cheap previews
    run_frame(scheduler, 0.1, size, True, 1, 1e-8)
    scheduler.begin_frame(0.2, size, False, 1)
    job = scheduler.next_job(0.0)
    scheduler.finished(job, job.pixels * 1e-6)  # full quality is a hundred times dearer
    assert scheduler.cost.per_pixel == pytest.approx(1e-6) and scheduler.preview_cost.per_pixel == pytest.approx(1e-8)
    spent, _ = run_frame(scheduler, 0.3, size, False, 1, 1e-6)
    assert spent <= 0.05 * 1.1


def test_tiles_cover_the_image_centre_first():
    tiles = plan_tiles((100, 70), 32)
    covered = np.zeros((70, 100), int)
    for x, y, w, h in tiles:
        covered[y:y + h, x:x + w] += 1
    assert (covered == 1).all()
    x, y, w, h = tiles[0]
    assert x <= 50 <= x + w and y <= 35 <= y + h


def test_the_jit_of_a_new_program_is_not_taken_as_its_cost():
    scheduler = Scheduler(budget_s=0.05)
    scheduler.cost.record(1000, 0.001)
    scheduler.cost.skip_next()
    scheduler.cost.record(1000, 5.0)
    assert scheduler.cost.per_pixel == pytest.approx(1e-6)


# --- effect costs ---------------------------------------------------------------------------------------

def test_effect_costs_time_each_effect_against_the_scene_without_it():
    scene = scene_of("mandelbulb")
    assert set(scene.effects) == {"ao", "soft_shadows"}
    costs = EffectCosts(repeats=3, warmups=1)
    per_pixel = {"ao": 2e-8, "soft_shadows": 5e-8}  # what each effect costs per pixel
    drawn = {}
    while (m := costs.next(scene, (1280, 720), 1280 * 720 // 4, 128)) is not None:
        x, y, w, h = m.region
        assert 0 <= x and x + w <= 1280 and 0 <= y and y + h <= 720
        seconds = m.pixels * (1e-7 + sum(c for name, c in per_pixel.items() if name in m.scene.effects))
        costs.record(m, seconds + (1.0 if m.warmup else 0.0))  # warm-ups pay the JIT: ignored
        drawn.setdefault((m.variant, m.round), []).append(m.region)
    assert len({tuple(regions) for regions in drawn.values()}) == 1  # every variant: the same tiles
    assert set(drawn) == {(v, r) for v in (WITH, "ao", "soft_shadows") for r in range(4)}
    assert 0.2 < costs.measured_pixels / (1280 * 720) < 0.35  # about the pixels asked for, not all
    assert costs.costs_ms == pytest.approx({"ao": 1280 * 720 * 2e-5, "soft_shadows": 1280 * 720 * 5e-5})
    assert costs.next(scene, (1280, 720), 1, 128) is None  # measured: nothing more until the scene changes
    assert costs.next(scene.with_effect("fog", True), (1280, 720), 1000, 128).variant == WITH


def test_an_effect_cost_within_the_noise_is_never_shown_negative():
    scene = scene_of("mandelbulb")
    costs = EffectCosts(repeats=5, warmups=1)
    noise = iter([0.0, 3e-4, -3e-4, 1e-4, -1e-4, 2e-4] * 100)  # the machine's, per draw
    while (m := costs.next(scene, (1280, 720), 1280 * 720 // 4, 128)) is not None:
        dear = 4e-8 if "soft_shadows" in m.scene.effects else 0.0  # ao costs nothing; shadows a lot
        costs.record(m, m.pixels * (1e-7 + dear) + next(noise))
    assert costs.noise_ms["ao"] > 0.0
    assert costs.shown("ao").startswith("< ") and "-" not in costs.shown("ao")
    assert costs.shown("soft_shadows") == f"{costs.costs_ms['soft_shadows']:.1f} ms"
    assert costs.costs_ms["soft_shadows"] == pytest.approx(1280 * 720 * 4e-5, rel=0.3)
    assert costs.shown("fog") == ""


def test_no_effects_nothing_to_measure():
    scene = scene_of("mandelbulb").with_effect("ao", False).with_effect("soft_shadows", False)
    assert EffectCosts().next(scene, (100, 100), 1000, 32) is None


# --- screenshots ----------------------------------------------------------------------------------------

def test_screenshot_names_are_unique_and_nothing_is_overwritten(tmp_path):
    scene = scene_of("menger")
    colour = np.full((4, 6, 3), 0.5, np.float32)
    now = 1_800_000_000.123
    first = screenshots.write(tmp_path / "shots", colour, scene, now)
    second = screenshots.write(tmp_path / "shots", colour, scene, now)
    assert first != second and first.exists() and second.exists()
    assert re.fullmatch(r"menger-\d{8}-\d{6}-123\.png", first.name) and second.name.endswith("-123-2.png")
    assert fractalview.load_scene(first) == scene


def test_a_dangling_link_keeps_its_screenshot_name(tmp_path):
    scene, colour, now = scene_of("menger"), np.full((4, 6, 3), 0.5, np.float32), 1_800_000_000.123
    taken = screenshots.write(tmp_path, colour, scene, now)
    taken.unlink()
    taken.symlink_to(tmp_path / "nowhere.png")
    written = screenshots.write(tmp_path, colour, scene, now)
    assert written.name.endswith("-123-2.png") and taken.is_symlink() and not (tmp_path / "nowhere.png").exists()


def test_screenshot_folder_that_cannot_be_made_is_one_clear_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(OutputError, match="screenshots folder"):
        screenshots.write(blocker / "shots", np.zeros((2, 2, 3)), scene_of("menger"))


# --- bookmarks and settings -----------------------------------------------------------------------------

def test_bookmarks_persist_per_fractal(tmp_path):
    path = tmp_path / "marks" / "bookmarks.toml"
    marks = bookmarks_module.Bookmarks(path)
    camera = scene_of("mandelbulb").camera
    marks.add("", "mandelbulb", camera)
    marks.add("close", "mandelbulb", {**camera, "fov": 30.0})
    marks.add("close", "mandelbulb", {**camera, "fov": 20.0})  # same name: replaced
    marks.add("other", "menger", camera)
    again = bookmarks_module.Bookmarks(path)
    names = [(b.name, b.camera["fov"]) for b in again.for_fractal("mandelbulb")]
    assert names == [("view 1", 45.0), ("close", 20.0)] and not again.problem
    assert [b.name for b in again.for_fractal("menger")] == ["other"]


def test_unusable_bookmarks_file_is_reported_not_fatal(tmp_path):
    bad = tmp_path / "bookmarks.toml"
    bad.write_text("this is [not toml")
    marks = bookmarks_module.Bookmarks(bad)
    assert "bookmarks not read" in marks.problem and marks.items == []
    blocked = bookmarks_module.Bookmarks(tmp_path / "file" / "b.toml")
    (tmp_path / "file").write_text("")
    blocked.add("x", "menger", scene_of("menger").camera)
    assert "bookmarks not saved" in blocked.problem and len(blocked.items) == 1


@pytest.mark.parametrize("content", [b"\x80\x81 not text", b'[[bookmark]]\nname = "a"\nfractal = "menger"\n'
                                     b'camera = { position = [1, 2, 3], target = [1, 2, 3] }\n',
                                     b"bookmark = 3\n", b"bookmark = " + b"[" * 3000 + b"]" * 3000])
def test_a_bookmarks_file_that_cannot_be_read_is_never_written_over(tmp_path, content):
    path = tmp_path / "bookmarks.toml"
    path.write_bytes(content)
    marks = bookmarks_module.Bookmarks(path)
    assert "bookmarks not read" in marks.problem and "\n" not in marks.problem and marks.items == []
    marks.add("mine", "menger", scene_of("menger").camera)  # this session's views live in memory
    assert path.read_bytes() == content and [m.name for m in marks.items] == ["mine"]


def test_settings_from_the_environment(tmp_path):
    s = settings.from_environment({"FRACTALVIEW_SCREENSHOTS": str(tmp_path), "FRACTALVIEW_WINDOW": "640x400",
                                   "FRACTALVIEW_BUDGET_MS": "80", "FRACTALVIEW_SAMPLES": "2",
                                   "XDG_DATA_HOME": str(tmp_path / "data")})
    assert s.screenshots == tmp_path and s.window == (640, 400) and s.budget_s == pytest.approx(0.08)
    assert s.samples == 2 and s.bookmarks == tmp_path / "data" / "fractalview" / "bookmarks.toml"
    default = settings.from_environment({})
    assert default.screenshots == Path("screenshots") and default.window == (1280, 720)
    assert default.frame_log is None and default.ui_map is None and default.idle_work
    assert not settings.from_environment({"FRACTALVIEW_IDLE_WORK": "0"}).idle_work
    with pytest.raises(SceneError, match="FRACTALVIEW_IDLE_WORK: expected 0 or 1"):
        settings.from_environment({"FRACTALVIEW_IDLE_WORK": "no"})
    with pytest.raises(SceneError, match="FRACTALVIEW_WINDOW"):
        settings.from_environment({"FRACTALVIEW_WINDOW": "big"})
    with pytest.raises(SceneError, match="FRACTALVIEW_BUDGET_MS"):
        settings.from_environment({"FRACTALVIEW_BUDGET_MS": "0"})


# --- hot reload -----------------------------------------------------------------------------------------

def test_watcher_sees_edits_additions_and_removals(tmp_path):
    (tmp_path / "fractals").mkdir()
    one = tmp_path / "fractals" / "one.glsl"
    one.write_text("// one\n")
    watcher = hot_reload.ShaderWatcher(tmp_path, interval_s=0.0)
    assert watcher.changed() == []
    one.write_text("// one, edited and longer\n")
    two = tmp_path / "fractals" / "two.glsl"
    two.write_text("// two\n")
    assert watcher.changed() == sorted([one, two])
    two.unlink()
    assert watcher.changed() == [two]


def test_watcher_sees_a_folder_made_after_it_started_and_only_glsl_files(tmp_path):
    watcher = hot_reload.ShaderWatcher(tmp_path / "user", interval_s=0.0)  # `new` makes it later
    assert watcher.changed() == []
    (tmp_path / "user" / "fractals" / "deep").mkdir(parents=True)
    (tmp_path / "user" / "fractals" / "notes.txt").write_text("not a shader")
    bulb = tmp_path / "user" / "fractals" / "deep" / "bulb.glsl"
    bulb.write_text("// bulb\n")
    (tmp_path / "user" / "fractals" / "deep" / "up").symlink_to(tmp_path / "user")  # a loop, not followed
    assert watcher.changed() == [bulb]
    assert watcher.changed() == []


def test_a_sleeping_window_waits_until_the_work_due_and_looks_again_at_the_files_or_the_pad():
    from fractalview.explorer import wake

    assert wake.wait_s(10.0, None, pad=False) == wake.LOOK_S  # the hot reload's next look
    assert wake.wait_s(10.0, None, pad=True) == wake.PAD_S  # sticks send no events
    assert wake.wait_s(10.0, 10.2, pad=False) == pytest.approx(0.2)  # the idle work's time
    assert wake.wait_s(10.0, 30.0, pad=False) == wake.LOOK_S
    assert wake.wait_s(10.0, 9.0, pad=False) > 0.0  # overdue: a short wait (GLFW takes only a positive timeout)


def test_a_sleeping_window_is_told_when_the_idle_work_is_due_and_that_none_is_left(renderer):
    """The window sleeps until idle_work_due: the effect costs MEASURE_AFTER_S after the last input, the
    neighbours' programs PRECOMPILE_AFTER_S after it, then None (no more waking for it)."""
    from fractalview.explorer.viewer import MEASURE_AFTER_S, PRECOMPILE_AFTER_S, Viewer

    scene = scene_of("menger")
    size = (24, 16)
    screen = renderer.ctx.framebuffer(color_attachments=[renderer.ctx.texture(size, 4)])
    viewer = Viewer(renderer.ctx, renderer, budget_s=1.0, screen=screen)
    now, touched = 0.0, -0.5
    viewer.draw(now, size, scene, 1, last_input=touched)
    assert viewer.idle_work_due(scene, size, touched) is None  # refining: the window draws anyway
    for _ in range(400):
        now += 0.05
        viewer.draw(now, size, scene, 1, last_input=touched)
        if not viewer.scheduler.busy:
            break
    assert viewer.idle_work_due(scene, size, touched) == touched + MEASURE_AFTER_S
    assert viewer.idle_work_due(scene, size, touched, measure_effects=False) is None
    for _ in range(400):
        now += 0.05
        viewer.draw(now, size, scene, 1, last_input=touched)
        if not viewer.effect_costs.due(scene, size):
            break
    assert set(viewer.effect_costs.costs_ms) == set(scene.effects)
    due = viewer.idle_work_due(scene, size, touched)
    assert due is not None and due >= touched + PRECOMPILE_AFTER_S
    for _ in range(len(catalog.effects()) + 1):
        now = max(now + 0.05, due)
        viewer.draw(now, size, scene, 1, last_input=touched)
        due = viewer.idle_work_due(scene, size, touched)
        if due is None:
            break
    assert due is None
    assert viewer.idle_work_due(scene.with_effect("fog", "fog" not in scene.effects), size, touched) is not None


def test_a_malformed_declaration_is_named_by_file_and_line(tmp_path):
    (tmp_path / "effects").mkdir()
    bad = tmp_path / "effects" / "bad.glsl"
    bad.write_text('// @effect "x"\nuniform float bad_k; // @param min=1 max=2 "no default"\n')
    assert hot_reload.check_declarations([bad], tmp_path) == "shaders/effects/bad.glsl:2: k has no default="
    good = tmp_path / "effects" / "good.glsl"
    good.write_text('// @effect "x"\nuniform float good_k; // @param min=1 max=2 default=1 "fine"\n')
    assert hot_reload.check_declarations([good], tmp_path) == ""


def test_reload_keeps_the_scene_and_fits_it_to_the_declarations():
    scene = scene_of("mandelbulb")
    data = scene.to_dict()
    data["params"]["gone"] = 1.0  # as if a parameter had been removed from the file
    fitted = hot_reload._fit(data)
    assert "gone" not in fitted["params"] and fitted["params"]["power"] == scene.params["power"]
    reloaded, problem = hot_reload.reload([], scene)
    assert problem == "" and reloaded == scene


# --- the window's drawing path, headless ----------------------------------------------------------------

def test_programs_keep_the_last_good_one_when_a_shader_breaks(renderer, monkeypatch):
    from fractalview.explorer.programs import Programs

    programs = Programs(renderer)
    scene = scene_of("menger")
    good = programs.get(scene)
    assert good is not None and programs.error == ""
    original = catalog.read_shader

    def broken(name):
        text = original(name)
        return text.replace("{", "{ this is not glsl;", 1) if name == "core/lighting.glsl" else text

    monkeypatch.setattr(catalog, "read_shader", broken)
    catalog.reload()  # as a hot reload does: the library's next generation
    compiled = renderer.compilations
    assert programs.get(scene) is good
    assert re.search(r"shaders/core/lighting\.glsl:\d+", programs.error), programs.error
    assert programs.get(scene) is good and renderer.compilations == compiled  # not retried every frame
    monkeypatch.setattr(catalog, "read_shader", original)
    catalog.reload()
    assert programs.get(scene) is not None and programs.error == ""


@pytest.mark.parametrize("cone_k", [0, 8])
def test_tiles_accumulated_in_place_match_a_render(renderer, cone_k):
    """What the window accumulates (tiles drawn at their place, added with blending, divided by the
    sample count) is what Renderer.render gives for the same scene and samples, with the cone pre-pass
    drawn before each tile (unblended) where the scene asks for it."""
    from fractalview.explorer.gl_view import GLView
    from fractalview.explorer.programs import Programs

    scene = scene_of("mandelbulb").edited("quality", "aa", 2).edited("quality", "cone", cone_k)
    size = (48, 30)
    view = GLView(renderer.ctx, renderer)
    view.resize(size)
    pair = Programs(renderer).get(scene)
    scheduler = Scheduler(budget_s=10.0, settle_s=0.0, min_tile=16)
    scheduler.cost.record(1, 1.0)  # pretend draws are slow, so that the image is cut into tiles
    for frame, changed in enumerate([True, False, False, False]):
        scheduler.begin_frame(frame, size, changed, 2)
        while (job := scheduler.next_job(0.0)) is not None:
            view.run(job, pair, scene)
            scheduler.finished(job, 1e-3)
            if frame == 0:
                assert job.kind == "preview"
            else:
                assert job.kind == "tile" and job.region != (0, 0, *size)
                scheduler.cost.record(1, 1.0)
    assert scheduler.status.phase == CONVERGED
    if cone_k:  # the view drew the tiles' pre-pass itself (the image alone hardly tells: equal error)
        assert renderer._cone_drawn is not None and renderer._cone_drawn[0][1] == scene
    expected = renderer.render(scene, *size).color
    assert np.abs(view.read_accumulation() - expected).max() < 1e-4
    shot = view.draw_offscreen(pair, scene, size, (8, 4, 20, 10), _jitter(0))
    single = renderer.render(scene.edited("quality", "aa", 1), *size).color
    assert np.abs(shot - single[4:14, 8:28]).max() < 1e-4


# --- the rule of the house ------------------------------------------------------------------------------

def test_explorer_code_names_no_fractal_and_no_effect():
    names = set(catalog.fractals()) | set(catalog.effects())
    for path in EXPLORER.glob("*.py"):
        text = path.read_text()
        for name in names:
            assert not re.search(rf"\b{re.escape(name)}\b", text), f"{path.name} names {name!r}"


# --- input ----------------------------------------------------------------------------------------------

class FakeBackend:
    """Stands in for imgui_bundle's GlfwRenderer: records what was forwarded to imgui."""

    def __init__(self):
        self.forwarded = []

    def __getattr__(self, name):
        return lambda *args: self.forwarded.append(name)


@pytest.fixture
def gathered_input():
    from imgui_bundle import imgui

    from fractalview.explorer.input import Input

    context = imgui.create_context()
    yield Input(FakeBackend())
    imgui.destroy_context(context)


def test_a_tap_within_one_slow_frame_still_moves(gathered_input):
    import glfw

    keys = gathered_input
    keys._key(None, glfw.KEY_W, 0, glfw.PRESS, 0)
    keys._key(None, glfw.KEY_W, 0, glfw.RELEASE, 0)
    frame = keys.take()
    assert frame.movement.forward == 1 and [p.key for p in frame.presses] == [glfw.KEY_W]
    assert not keys.take().movement  # and only for that frame
    assert "keyboard_callback" in keys.backend.forwarded  # imgui saw it too


def test_held_keys_shift_and_ctrl(gathered_input):
    import glfw

    keys = gathered_input
    for key in (glfw.KEY_D, glfw.KEY_SPACE, glfw.KEY_LEFT_SHIFT):
        keys._key(None, key, 0, glfw.PRESS, 0)
    frame = keys.take()
    assert (frame.movement.right, frame.movement.up, frame.fast, frame.holding) == (1, 1, True, True)
    assert keys.take().movement.right == 1  # still held
    keys._key(None, glfw.KEY_LEFT_CONTROL, 0, glfw.PRESS, 0)
    keys._key(None, glfw.KEY_S, 0, glfw.PRESS, glfw.MOD_CONTROL)
    frame = keys.take()
    assert not frame.movement  # Ctrl+S saves, it does not fly backwards
    assert frame.presses[-1].key == glfw.KEY_S and frame.presses[-1].ctrl


def test_drags_scrolls_and_drops(gathered_input):
    import glfw

    mouse = gathered_input
    mouse._cursor_pos(None, 100, 100)
    mouse._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.PRESS, 0)
    mouse._cursor_pos(None, 110, 95)
    mouse._cursor_pos(None, 130, 90)
    mouse._scroll_event(None, 0, 2)
    mouse._drop(None, ["/some/scene.toml"])
    frame = mouse.take()
    assert frame.look == (30, -10) and frame.scroll == 2 and frame.drops == ["/some/scene.toml"]
    mouse._button(None, glfw.MOUSE_BUTTON_LEFT, glfw.RELEASE, 0)
    mouse._cursor_pos(None, 200, 200)
    frame = mouse.take()
    assert frame.look == (0, 0) and not frame.holding and frame.drops == []


def test_an_idle_viewer_compiles_the_programs_one_effect_toggle_away(renderer):
    """Once converged and its effect costs measured, each idle frame compiles (and draws a pixel with)
    one neighbour, so that a toggle later costs no compile: the programs are the session's."""
    from fractalview.explorer.viewer import PRECOMPILE_AFTER_S, Viewer

    scene = scene_of("menger")
    screen = renderer.ctx.framebuffer(color_attachments=[renderer.ctx.texture((24, 16), 4)])
    viewer = Viewer(renderer.ctx, renderer, budget_s=1.0, screen=screen)
    now = 0.0
    for _ in range(400):  # converge and measure what the effects cost
        viewer.draw(now, (24, 16), scene, 1)
        now += 0.05
        if not viewer.scheduler.busy and not viewer.effect_costs.measuring:
            break
    assert not viewer.scheduler.busy
    now += PRECOMPILE_AFTER_S
    neighbours = [scene.with_effect(name, name not in scene.effects) for name in catalog.effects()
                  if not (set(catalog.effects()[name].attrs.get("excludes", "").split(",")) & set(scene.effects))]
    for _ in range(len(neighbours) + 5):
        viewer.draw(now, (24, 16), scene, 1)
        now += 0.05
    compiled = renderer.compilations
    for neighbour in neighbours:
        assert viewer.programs.get(neighbour) is not None
    assert renderer.compilations == compiled  # every toggle's program was there already


def test_the_idle_work_waits_while_the_user_touches_the_input(renderer):
    """Timing the effects and compiling the neighbours block frames (over 10 s each with the cores busy):
    none of it runs in a frame within MEASURE_AFTER_S of a key, pointer or wheel event."""
    from fractalview.explorer.viewer import MEASURE_AFTER_S, PRECOMPILE_AFTER_S, Viewer

    scene = scene_of("menger")
    screen = renderer.ctx.framebuffer(color_attachments=[renderer.ctx.texture((24, 16), 4)])
    viewer = Viewer(renderer.ctx, renderer, budget_s=1.0, screen=screen)
    now = 0.0
    for _ in range(400):  # converged, with the pointer moving over the panel all along
        viewer.draw(now, (24, 16), scene, 1, last_input=now - 0.1)
        now += 0.05
        if not viewer.scheduler.busy:
            break
    compiled = renderer.compilations
    for _ in range(20):
        viewer.draw(now, (24, 16), scene, 1, last_input=now - 0.5 * MEASURE_AFTER_S)
        now += PRECOMPILE_AFTER_S
    assert not viewer.scheduler.busy and not viewer.effect_costs.measuring and not viewer.effect_costs.costs_ms
    assert renderer.compilations == compiled
    viewer.draw(now, (24, 16), scene, 1, last_input=now - MEASURE_AFTER_S)  # then left alone: it starts
    assert viewer.effect_costs.measuring or set(viewer.effect_costs.costs_ms) == set(scene.effects)


def test_anti_aliasing_passes_plan_by_what_each_tile_took_and_hold_the_budget():
    """A dear centre (ten times the cost per pixel of the rest): the first pass learns each tile's time,
    the next ones cut the dear tiles and stop a frame before a tile that would not fit."""
    scheduler = Scheduler(budget_s=0.05, settle_s=0.0, min_tile=16)
    size = (640, 360)

    def took(job):
        x, y, w, h = job.region
        dear = max(0, min(x + w, 400) - max(x, 240)) * max(0, min(y + h, 260) - max(y, 100))
        return (job.pixels - dear) * 2e-7 + dear * 2e-6

    frames = []
    now = 0.0
    for _ in range(2000):
        scheduler.begin_frame(now, size, now == 0.0, 4)
        spent, jobs = 0.0, []
        while (job := scheduler.next_job(spent)) is not None:
            seconds = job.pixels * 1e-9 if job.kind == "preview" else took(job)
            if job.kind == "tile" and job.sample >= 1:  # what it took in the last pass, or its whole's
                assert scheduler.expected(job.region) >= seconds * (1 - 1e-9), job
            scheduler.finished(job, seconds)
            spent += seconds
            jobs.append(job)
        frames.append((scheduler.status.sample, spent, jobs))
        now += 0.1
        if scheduler.phase == CONVERGED:
            break
    assert scheduler.phase == CONVERGED
    later = [(spent, jobs) for sample, spent, jobs in frames if sample >= 1 and jobs]
    assert later
    over = [spent for spent, jobs in later if spent > 0.05 * 1.05 and len(jobs) > 1]
    assert not over, over  # several tiles packed past the budget: a tile's expected time was too low


def test_refined_pixels_fade_in_over_the_preview(renderer):
    """Issue 15: the picture popped where refined tiles replaced the preview. A pixel the first pass
    reaches shows the preview at once, half of each after FADE_S / 2, the refined colour from FADE_S."""
    from fractalview.explorer.gl_view import FADE_S, GLView
    from fractalview.explorer.programs import Programs
    from fractalview.explorer.progressive import Job

    size = (32, 20)
    clock = [100.0]
    screen = renderer.ctx.framebuffer(color_attachments=[renderer.ctx.texture(size, 4)])
    view = GLView(renderer.ctx, renderer, screen, clock=lambda: clock[0])
    view.resize(size)
    scene = scene_of("mandelbulb")
    pair = Programs(renderer).get(scene)
    tilted = scene.edited("camera", "fov", 20.0)  # a preview of another picture, to tell the two apart

    def shown() -> np.ndarray:
        view.present(size)
        return np.frombuffer(screen.read(components=3), np.uint8).reshape(size[1], size[0], 3).astype(float)

    view.run(Job("preview", (8, 5), (0, 0, 8, 5)), pair, tilted)
    preview = shown()
    view.run(Job("tile", size, (0, 0, *size)), pair, scene)
    assert np.abs(shown() - preview).max() <= 1 and view.fading
    clock[0] += FADE_S / 2
    halfway = shown()
    clock[0] += FADE_S
    refined = shown()
    assert not view.fading and np.abs(refined - preview).mean() > 10  # a picture of its own
    assert np.abs(halfway - (preview + refined) / 2).max() <= 2
    view.run(Job("tile", size, (0, 0, *size), sample=1, jitter=(0.25, 0.25)), pair, scene)
    assert not view.fading  # a later pass changes pixels too little to fade
