"""Flight recording (animation/flight.py): a noisy hand-flown path replays calm and on course, the camera
never flips, the keys run from t0 to t1 at the spacing, the scene's other keys survive, and every bad
recording is one line. Without GL."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from fractalview.playback import scene_at
from fractalview.playback.flight import MIN_UP_ANGLE, SPACING, Sample, smoothed_keys, with_flight
from fractalview.model.camera_frame import view_frame
from fractalview.model.scene import SceneError
from fractalview.model.scene_io import load_scene, scene_from_toml, scene_to_toml

OMEGA = 2 * math.pi / 6  # one turn of the circle in 6 s
UP = (0.0, 0.0, 1.0)


@pytest.fixture(scope="module")
def still():
    return load_scene("scenes/mandelbulb.toml")


@pytest.fixture(scope="module")
def morph():
    return load_scene("scenes/anim_power_morph.toml")  # params.power and camera.position keyed at 0, 6, 12


def frame_times(rng, start: float, end: float, low: float = 0.015, high: float = 0.06) -> np.ndarray:
    """Drawn frames' times: irregular steps from start, the last one at end exactly."""
    steps = rng.uniform(low, high, int((end - start) / low) + 2)
    t = start + np.concatenate([[0.0], np.cumsum(steps)])
    return np.append(t[t < end - low / 2], end)


def circle(rng, start=0.5, end=6.5, noise=0.02, roll=None):
    """Round the origin at radius 3 (height 0.5), looking at it; noise on the positions; up the world's,
    or rolled about the view by roll(t) radians."""
    t = frame_times(rng, start, end)
    true = np.column_stack([3 * np.cos(OMEGA * t), 3 * np.sin(OMEGA * t), np.full_like(t, 0.5)])
    noisy = true + rng.normal(0.0, noise, true.shape)
    samples = []
    for ti, p in zip(t, noisy):
        up = np.array(UP)
        if roll is not None:
            forward = -p / np.linalg.norm(p)
            across = up - (up @ forward) * forward
            across /= np.linalg.norm(across)
            angle = roll(ti)
            up = math.cos(angle) * across + math.sin(angle) * np.cross(forward, across)
        samples.append(Sample(float(ti), tuple(map(float, p)), (0.0, 0.0, 0.0), tuple(map(float, up))))
    return samples


def replayed(scene, times):
    cameras = [scene_at(scene, float(t)).camera for t in times]
    return {name: np.array([c[name] for c in cameras]) for name in ("position", "target", "up")}


def acceleration(t, p):
    """Divided second differences at uneven times: the path's acceleration, where noise shows most."""
    h0, h1 = np.diff(t)[:-1, None], np.diff(t)[1:, None]
    return np.linalg.norm(2 * ((p[2:] - p[1:-1]) / h1 - (p[1:-1] - p[:-2]) / h0) / (h0 + h1), axis=1)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def test_a_noisy_circle_replays_calm_and_on_the_circle(still):
    rng = np.random.default_rng(1)
    samples = circle(rng)
    scene = with_flight(still, samples)
    t = np.array([s.t for s in samples])
    raw = np.array([s.position for s in samples])
    camera = replayed(scene, t)
    radius = np.hypot(camera["position"][:, 0], camera["position"][:, 1])
    # a Gaussian rounds a turn off by about exp(-(omega sigma)^2 / 2), 3.4% here: well within 0.15
    assert np.abs(radius - 3.0).max() < 0.15
    assert np.abs(camera["position"][:, 2] - 0.5).max() < 0.03
    # roughness: the raw samples' acceleration is noise (tens), the replay's about the circle's own, 3.3
    raw_rough, calm = acceleration(t, raw), acceleration(t, camera["position"])
    assert np.sqrt((calm ** 2).mean()) < 0.1 * np.sqrt((raw_rough ** 2).mean())
    assert calm.max() < 2.5 * 3 * OMEGA ** 2
    # still looking at the origin, and the target near it
    forward = unit(camera["target"] - camera["position"])
    assert (np.einsum("ij,ij->i", forward, unit(-camera["position"])) > math.cos(math.radians(2))).all()
    assert np.linalg.norm(camera["target"], axis=1).max() < 0.2
    assert np.allclose(camera["up"], UP, atol=1e-3)  # keyed as flown; camera.py carries it between keys


def test_the_ends_stay_where_the_flight_began_and_ended(still):
    samples = circle(np.random.default_rng(2), noise=0.005)
    keys = smoothed_keys(samples)
    for key, sample in ((keys[0], samples[0]), (keys[-1], samples[-1])):
        # the local linear fit does not lag behind the moving camera (a plain average would, ~0.6 here)
        assert np.linalg.norm(np.subtract(key["camera"]["position"], sample.position)) < 0.1


def test_a_rolling_flight_never_flips(still):
    samples = circle(np.random.default_rng(3), roll=lambda t: 2 * math.pi * (t - 0.5) / 6)  # a whole roll
    scene = with_flight(still, samples)
    t = np.arange(0.5, 6.5, 1 / 60)
    camera = replayed(scene, t)
    forward = unit(camera["target"] - camera["position"])
    frame_up = np.array([view_frame(p, q, u)[2] for p, q, u in zip(camera["position"], camera["target"], camera["up"])])
    for v in (camera["up"], frame_up):
        assert (np.einsum("ij,ij->i", v[1:], v[:-1]) > math.cos(math.radians(5))).all()
    assert (np.einsum("ij,ij->i", forward[1:], forward[:-1]) > math.cos(math.radians(2))).all()
    # it turns smoothly: no step of the view's turn is far off its neighbours'
    turn = np.diff(forward, axis=0)
    assert np.linalg.norm(np.diff(turn, axis=0), axis=1).max() < 0.2 * np.linalg.norm(turn, axis=1).mean()
    # and up did roll with the flight: half way, upside down
    half = np.argmin(np.abs(t - 3.5))
    assert camera["up"][half] @ np.array(UP) < -0.9


def test_looking_straight_down_keeps_up_off_the_view(still):
    """A view within a hair of the world up, noisy (the explorer stops at 89 degrees; a hand-built
    recording need not): each key's up at least MIN_UP_ANGLE off the view, on one side (no flip)."""
    rng = np.random.default_rng(4)
    t = frame_times(rng, 0.0, 3.0)
    samples = [Sample(float(ti), (0.01 * ti, 0.0, 4.0), tuple(rng.normal(0.0, 1e-4, 2)) + (0.0,), UP) for ti in t]
    keys = smoothed_keys(samples)
    across = []
    for key in keys:
        c = key["camera"]
        forward = unit(np.subtract(c["target"], c["position"]))
        assert abs(forward @ np.array(c["up"])) <= math.cos(MIN_UP_ANGLE) + 1e-9
        across.append(view_frame(c["position"], c["target"], c["up"])[2])
    assert (np.einsum("ij,ij->i", np.array(across[1:]), np.array(across[:-1])) > 0).all()
    with_flight(still, samples)  # a valid scene


def test_keys_run_from_t0_to_t1_at_the_spacing():
    samples = circle(np.random.default_rng(5), start=1.23456, end=5.6789)
    for spacing in (SPACING, 0.3, 1.0):
        keys = smoothed_keys(samples, spacing=spacing)
        times = np.array([k["time"] for k in keys])
        assert times[0] == round(samples[0].t, 4) and times[-1] == round(samples[-1].t, 4)
        assert (np.diff(times) > 0).all()
        assert np.allclose(np.diff(times)[:-1], spacing, atol=2e-4)
        assert spacing / 2 - 2e-4 <= times[-1] - times[-2] < 1.5 * spacing + 2e-4
        assert all(t == round(t, 4) for t in times)
        for key in keys:
            assert set(key) == {"time", "camera"} and set(key["camera"]) == {"position", "target", "up"}
            assert all(type(x) is float for v in key["camera"].values() for x in v) and all(
                type(v) is list and len(v) == 3 for v in key["camera"].values())


def test_samples_in_any_order_with_repeats_give_the_same_keys():
    samples = circle(np.random.default_rng(6))
    shuffled = list(samples) + samples[10:20]
    np.random.default_rng(0).shuffle(shuffled)
    assert smoothed_keys(shuffled) == smoothed_keys(samples)


def test_no_smoothing_keys_the_samples_themselves():
    samples = [Sample(0.5 * i, (3.0 + (-1) ** i * 0.1, float(i), 0.0), (0.0, float(i), 0.0), UP) for i in range(7)]
    keys = smoothed_keys(samples, smoothing=0.0)
    assert [k["time"] for k in keys] == [s.t for s in samples]
    for key, sample in zip(keys, samples):
        for name in ("position", "target", "up"):
            assert np.allclose(key["camera"][name], getattr(sample, name), atol=1e-12)


def test_the_scene_keeps_its_other_keys_and_camera_keys_outside(morph):
    samples = circle(np.random.default_rng(7), start=2.0, end=8.2)
    scene = with_flight(morph, samples)
    animation = scene.animation
    assert animation.duration == 12.0
    power = animation.track("params.power")
    assert [(k.time, k.values["params.power"]) for _, k in power] == [(0.0, 3.0), (6.0, 12.0), (12.0, 3.0)]
    assert [k.time for _, k in animation.track("colouring.base")] == [0.0, 6.0, 12.0]
    positions = [(k.time, k.values["camera.position"]) for _, k in animation.track("camera.position")]
    assert positions[0] == (0.0, (2.1, 2.3, 1.2)) and positions[-1] == (12.0, (2.1, 2.3, 1.2))
    flown = [t for t, _ in positions[1:-1]]
    assert flown[0] == 2.0 and flown[-1] == 8.2 and all(2.0 <= t <= 8.2 for t in flown)
    assert scene.camera == morph.camera
    assert scene_at(scene, 6.0).params["power"] == 12.0
    # [animation] eases in_out: the flight's keys say ease = "none", or the camera would halt at each one
    flight = [k for k in animation.keys if "camera.up" in k.values]
    assert all(k.ease == "none" for k in flight[:-1]) and flight[-1].ease is None
    t = np.arange(2.5, 7.5, 1 / 60)
    speed = np.linalg.norm(np.diff(replayed(scene, t)["position"], axis=0), axis=1) * 60
    assert speed.min() > 0.5 * 3 * OMEGA
    # at 6.0 a regular flight key meets the power's key: merged, it would change one track's setting or
    # the other's, so the camera key stands beside it, at that time
    at_six = [k for k in animation.keys if k.time == 6.0]
    assert len(at_six) == 2 and {p for k in at_six for p in k.values} >= {"params.power", "camera.position"}
    assert scene_from_toml(scene_to_toml(scene), "again.toml") == scene


def test_a_flight_ending_at_a_key_goes_into_it(morph):
    samples = circle(np.random.default_rng(8), start=3.0, end=6.0)
    scene = with_flight(morph, samples)
    at_six = [k for k in scene.animation.keys if k.time == 6.0]
    assert len(at_six) == 1
    assert {"params.power", "colouring.base", "camera.position", "camera.target", "camera.up"} <= set(at_six[0].values)
    assert at_six[0].values["camera.position"] != (1.5, 2.75, 1.2)


def test_a_flight_past_the_end_lengthens_the_animation(morph):
    samples = circle(np.random.default_rng(9), start=10.0, end=14.25)
    scene = with_flight(morph, samples)
    assert scene.animation.duration == 14.3
    positions = [k.time for _, k in scene.animation.track("camera.position")]
    assert positions[:2] == [0.0, 6.0] and positions[2] == 10.0 and positions[-1] == 14.25
    twelve = [k for k in scene.animation.keys if k.time == 12.0]
    assert any("params.power" in k.values for k in twelve)
    assert not any(k.values.get("camera.position") == (2.1, 2.3, 1.2) for k in twelve)


def test_a_still_scene_gets_an_animation(still):
    samples = circle(np.random.default_rng(10), start=0.0, end=4.03)
    scene = with_flight(still, samples)
    assert still.animation is None
    assert scene.animation.fps == 30.0 and scene.animation.duration == 4.1
    assert scene.camera == still.camera and scene.params == still.params
    first = scene_at(scene, 0.0).camera
    assert np.linalg.norm(np.subtract(first["position"], samples[0].position)) < 0.1


def test_standing_still_keys_that_camera(still):
    camera = ((2.1, 2.3, 1.2), (0.0, 0.0, -0.1), (0.0, 0.0, 1.0))
    samples = [Sample(float(t), *camera) for t in frame_times(np.random.default_rng(11), 1.0, 3.0)]
    scene = with_flight(still, samples)
    keys = scene.animation.keys
    assert keys[0].time == 1.0 and keys[-1].time == 3.0 and len(keys) == 5
    for key in keys:
        for name, value in zip(("position", "target", "up"), camera):
            assert np.allclose(key.values[f"camera.{name}"], value, atol=1e-9)
    now = scene_at(scene, 2.2).camera
    assert np.allclose(now["position"], camera[0], atol=1e-9) and np.allclose(now["target"], camera[1], atol=1e-7)


def sample(t=0.0, position=(3.0, 0.0, 0.0), target=(0.0, 0.0, 0.0), up=UP):
    return Sample(t, position, target, up)


BAD = {
    "nan position": ([sample(0.0), sample(1.0, position=(math.nan, 0.0, 0.0))], "samples[1] position"),
    "infinite time": ([sample(0.0), sample(math.inf)], "samples[1] t"),
    "before the start": ([sample(-1.0), sample(1.0)], "samples[0] t"),
    "two numbers": ([sample(0.0, up=(0.0, 1.0)), sample(1.0)], "samples[0] up"),
    "on its target": ([sample(0.0, target=(3.0, 0.0, 0.0)), sample(1.0)], "samples[0] target"),
    "up along the view": ([sample(0.0, up=(1.0, 0.0, 0.0)), sample(1.0)], "samples[0] up"),
    "one sample": ([sample(0.0)], "too short to record"),
    "no samples": ([], "too short to record"),
    "one time twice": ([sample(2.0), sample(2.0)], "too short to record"),
    "a blink": ([sample(2.0), sample(2.05)], "too short to record"),
}


@pytest.mark.parametrize("name", BAD)
def test_a_bad_recording_is_one_line(still, name):
    samples, says = BAD[name]
    for call in (smoothed_keys, lambda s: with_flight(still, s)):
        with pytest.raises(SceneError) as caught:
            call(samples)
        message = str(caught.value)
        assert message.startswith("<flight>: ") and says in message and "\n" not in message


@pytest.mark.parametrize("spacing, smoothing, says", [(0.0, 0.25, "spacing"), (math.nan, 0.25, "spacing"),
                                                      (0.5, -1.0, "smoothing"), (0.5, math.inf, "smoothing")])
def test_bad_settings_are_one_line(spacing, smoothing, says):
    with pytest.raises(SceneError, match=f"^<flight>: {says}: "):
        smoothed_keys([sample(0.0), sample(1.0)], spacing, smoothing)


vectors = st.tuples(*[st.floats(-10.0, 10.0)] * 3)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.tuples(st.floats(0.0, 20.0), vectors, vectors), min_size=2, max_size=25),
       st.sampled_from([0.0, 0.1, 0.25, 1.0]))
def test_any_recording_gives_ordered_keys_and_a_valid_scene(morph, raw, smoothing):
    samples = [Sample(t, p, tuple(np.add(p, d) + np.array([0.0, 0.0, 0.5])), (0.3, -0.2, 1.0))
               for t, p, d in raw if np.linalg.norm(np.add(d, (0.0, 0.0, 0.5))) > 0.1
               and abs(unit(np.add(d, (0.0, 0.0, 0.5))) @ unit(np.array([0.3, -0.2, 1.0]))) < 0.99]
    times = sorted({s.t for s in samples})
    if len(times) < 2 or times[-1] - times[0] < 0.1:
        with pytest.raises(SceneError, match="too short"):
            smoothed_keys(samples, smoothing=smoothing)
        return
    keys = smoothed_keys(samples, smoothing=smoothing)
    key_times = [k["time"] for k in keys]
    assert key_times[0] == round(times[0], 4) and key_times[-1] == round(times[-1], 4)
    assert all(a < b for a, b in zip(key_times, key_times[1:]))
    scene = with_flight(morph, samples, smoothing=smoothing)
    assert scene.animation.duration >= max(12.0, key_times[-1])
    assert [k.values["params.power"] for _, k in scene.animation.track("params.power")] == [3.0, 12.0, 3.0]
