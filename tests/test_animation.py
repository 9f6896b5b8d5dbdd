"""Keyframes, periodic tracks and camera paths (issue 11): the interpolation's promises (keys hit,
smooth is C1, eases monotone, constant holds), the camera's (no flip through an orbit, constant speed),
scene_at's (a plain, valid scene of the same structure), the format's round trip, and one line for every
bad input. Without GL: everything here is Python."""

from __future__ import annotations

import math
import pickle
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from fractalview.playback import animation_of, frame_times, scene_at
from fractalview.animation.curves import EASES, Curve, eased
from fractalview.animation.rotations import RotationCurve, exp, to_matrix
from fractalview.library.paths import scenes_dir
from fractalview.reference import mandelbulb as mandelbulb_reference
from fractalview.model.scene import SceneError, scene_from_dict
from fractalview.model.scene_io import load_scene, scene_from_toml, scene_to_toml
from fractalview.compose.shader_build import structure_key

BULB = 'fractal = "mandelbulb"\n[effects]\nfog = { density = 0.1 }\norbit_trap = {}\n'
OBJECTS = """
[[objects]]
fractal = "menger"
params = { iterations = 3 }
[[objects]]
shape = "sphere"
params = { radius = 0.75 }
op = "smooth_union"
k = 0.35
material = { base = [0.2, 0.4, 0.8] }
"""
SHIPPED = ("anim_mandelbulb_flight", "anim_power_morph", "anim_menger_orbit")


def animated(body, base: str = BULB, duration: float = 8.0, head: str = ""):
    """A scene with an [animation]; body is [[keys]] text, or keys() entries (put in time order)."""
    if not isinstance(body, str):
        body = "".join(text for _, text in sorted(body, key=lambda entry: entry[0]))
    return scene_from_toml(f"{base}\n[animation]\nduration = {duration}\nfps = 30\n{head}\n{body}", "a.toml")


def value(scene, path: str, t: float):
    """The value at `path` (params.power, effects.fog.density, objects[1].params.radius) of scene_at."""
    node = scene_at(scene, t).to_dict()
    for part in path.split("."):
        m = re.fullmatch(r"(\w+)\[(\d+)\]", part)
        node = node[m.group(1)][int(m.group(2))] if m else node[part]
    return node


def keys(path: str, pairs, **setting) -> list[tuple[float, str]]:
    """A [[keys]] table per (time, value), each keying path (and giving the setting)."""
    given = "".join(f'{k} = "{s}"\n' for k, s in setting.items())
    return [(time, f"[[keys]]\ntime = {time}\n{given}{path} = {v}\n") for time, v in pairs]


def camera(t_scene, t: float) -> dict:
    return scene_at(t_scene, t).camera


def basis(cam) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """forward, right, up as the renderer builds them (renderer._camera_uniforms)."""
    forward = np.subtract(cam["target"], cam["position"])
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, cam["up"])
    right /= np.linalg.norm(right)
    return forward, right, np.cross(right, forward)


# --- tracks -------------------------------------------------------------------------------------------

POWER_KEYS = [(0.0, 2.5), (1.5, 9.0), (4.0, 5.0), (7.0, 12.0)]


@pytest.mark.parametrize("interpolation, ease", [("constant", "none")]
                         + [(kind, ease) for kind in ("linear", "smooth") for ease in EASES])
def test_a_track_is_its_key_values_exactly_at_key_times(interpolation, ease):
    """(A constant track has no ease.)"""
    scene = animated(keys("params.power", POWER_KEYS, interpolation=interpolation, ease=ease)
                     + keys("colouring.base", [(0.0, [0.1, 0.2, 0.3]), (4.0, [0.9, 0.5, 0.25])]))
    for time, power in POWER_KEYS:
        assert value(scene, "params.power", time) == power
    assert value(scene, "colouring.base", 4.0) == [0.9, 0.5, 0.25]
    assert value(scene, "params.power", -5.0) == 2.5 and value(scene, "params.power", 99.0) == 12.0  # held


def test_constant_holds_until_the_next_key():
    scene = animated(keys("params.power", POWER_KEYS, interpolation="constant"))
    for (t0, p0), (t1, _) in zip(POWER_KEYS, POWER_KEYS[1:]):
        for t in np.linspace(t0, t1, 7, endpoint=False):
            assert value(scene, "params.power", float(t)) == p0


def _slopes(f, t: float, h: float = 1e-4):
    """One-sided derivatives at t from the left and from the right (second-order differences)."""
    return (3 * f(t) - 4 * f(t - h) + f(t - 2 * h)) / (2 * h), (-3 * f(t) + 4 * f(t + h) - f(t + 2 * h)) / (2 * h)


@pytest.mark.parametrize("ease_at_1_5", ["none", "in", "out", "in_out"])
def test_smooth_is_c1_across_every_key(ease_at_1_5):
    text = keys("params.power", POWER_KEYS[:1]) + keys("params.power", POWER_KEYS[1:2], ease=ease_at_1_5) \
        + keys("params.power", POWER_KEYS[2:])
    scene = animated(text)
    power = lambda t: value(scene, "params.power", t)  # noqa: E731
    for time, _ in POWER_KEYS[1:-1]:
        left, right = _slopes(power, time)
        assert abs(left - right) < 1e-3 * max(1.0, abs(left)), (time, left, right)
    if ease_at_1_5 in ("in", "in_out"):  # the track comes to rest at the key the ease is on
        assert max(map(abs, _slopes(power, 1.5))) < 1e-3
    # C1, not C0 only: the slope is not the same everywhere
    assert abs(_slopes(power, 0.75)[1] - _slopes(power, 3.0)[1]) > 0.5


def test_smooth_is_c1_in_curves_with_uneven_times_and_vectors():
    times = [0.0, 0.3, 2.0, 2.2, 5.0]
    values = [[0, 0, 0], [1, 2, -1], [-3, 0.5, 2], [0, 0, 4], [2, 2, 2]]
    curve = Curve(times, values, [("smooth", "none")] * 5)
    for t in times[1:-1]:
        left, right = _slopes(curve.at, t)
        assert np.allclose(left, right, rtol=1e-5, atol=1e-5), (t, left, right)
        assert not np.allclose(_slopes(curve.at, t - 0.05)[0], _slopes(curve.at, t + 0.05)[1], atol=1e-3)


@pytest.mark.parametrize("ease", EASES)
def test_eases_are_monotone(ease):
    u = np.linspace(0.0, 1.0, 1001)
    e = np.array([eased(float(x), ease) for x in u])
    assert e[0] == 0.0 and e[-1] == 1.0 and (np.diff(e) >= 0).all()
    for interpolation in ("linear", "smooth"):
        scene = animated(keys("params.power", [(0.0, 3.0), (2.0, 11.0)], interpolation=interpolation, ease=ease))
        track = [value(scene, "params.power", float(t)) for t in np.linspace(0.0, 2.0, 201)]
        assert all(b >= a for a, b in zip(track, track[1:])), (interpolation, ease)
        assert 3.0 <= min(track) and max(track) <= 11.0


def test_ints_round_after_interpolation():
    scene = animated(keys("params.iterations", [(0.0, 4), (2.0, 9)], interpolation="linear"))
    values = [value(scene, "params.iterations", float(t)) for t in np.linspace(0, 2, 41)]
    assert all(isinstance(v, int) for v in values)
    assert value(scene, "params.iterations", 0.9) == 6 and value(scene, "params.iterations", 1.1) == 7
    assert sorted(set(values)) == list(range(4, 10))


def test_a_smooth_overshoot_is_clamped_to_the_declared_range():
    scene = animated(keys("params.power", [(0.0, 2.0), (1.0, 16.0), (2.0, 16.0), (3.0, 2.0)]))
    track = [value(scene, "params.power", float(t)) for t in np.linspace(0, 3, 301)]
    assert min(track) >= 2.0 and max(track) <= 16.0


def test_a_choice_or_a_bool_is_keyed_on_a_constant_track():
    text = keys("effects.orbit_trap.shape", [(0.0, '"point"'), (2.0, '"circle"')], interpolation="constant") \
        + keys("params.julia", [(0.0, "false"), (3.0, "true")], interpolation="constant")
    scene = animated(text)
    assert value(scene, "effects.orbit_trap.shape", 1.99) == "point"
    assert value(scene, "effects.orbit_trap.shape", 2.0) == "circle"
    assert value(scene, "params.julia", 2.9) is False and value(scene, "params.julia", 3.0) is True


def test_track_settings_come_from_the_key_then_the_track_then_the_animation():
    text = keys("params.power", [(0.0, 2.0), (2.0, 10.0), (4.0, 4.0)])
    text = [(t, body.replace("time = 2.0\n", 'time = 2.0\ninterpolation = "constant"\n')) for t, body in text]
    scene = animated(text, head='interpolation = "linear"\n[animation.tracks]\n"params.power" = { ease = "in" }\n')
    assert value(scene, "params.power", 1.0) == pytest.approx(2.0 + 8.0 * 0.25)  # linear (animation), in (track)
    assert value(scene, "params.power", 3.0) == 10.0  # constant (the key's own)


# --- periodic tracks --------------------------------------------------------------------------------

@pytest.mark.parametrize("shape", ["sine", "triangle"])
def test_a_periodic_track_stays_in_its_range_with_its_period(shape):
    body = f'[[animation.periodic]]\npath = "params.power"\nshape = "{shape}"\nperiod = 2.5\nmin = 4.0\nmax = 10.0\n'
    scene = animated("", head=body)
    times = np.linspace(-20.0, 40.0, 1201)  # unclamped: before 0 and past the duration
    track = np.array([value(scene, "params.power", float(t)) for t in times])
    assert track.min() >= 4.0 and track.max() <= 10.0
    assert track.min() < 4.01 and track.max() > 9.99
    later = np.array([value(scene, "params.power", float(t) + 2.5) for t in times])
    assert np.allclose(track, later, atol=1e-9)
    assert value(scene, "params.power", 0.0) == 4.0 and value(scene, "params.power", 1.25) == pytest.approx(10.0)


def test_a_periodic_vec3_with_phases_turns_in_a_circle():
    body = ('[[animation.periodic]]\npath = "lighting.sun_direction"\nperiod = 4.0\nmin = [-0.8, -0.8, 0.6]\n'
            'max = [0.8, 0.8, 0.6]\nphase = [0.0, 0.25, 0.0]\n')
    scene = animated("", head=body)
    for t in np.linspace(0, 4, 17):
        x, y, z = value(scene, "lighting.sun_direction", float(t))
        assert math.hypot(x, y) == pytest.approx(0.8) and z == pytest.approx(0.6)


# --- the camera --------------------------------------------------------------------------------------

def _orbit(degrees, radius=3.0, height=1.0, head="", extra=""):
    text = ""
    for i, angle in enumerate(degrees):
        a = math.radians(angle)
        text += f"[[keys]]\ntime = {i * 1.0}\ncamera.position = [{radius * math.cos(a)}, {radius * math.sin(a)}, {height}]\n"
        text += "camera.target = [0.0, 0.0, 0.0]\ncamera.up = [0.0, 0.0, 1.0]\n" if i == 0 else ""
        text += extra
    return animated(text, duration=len(degrees) - 1.0, head=head)


def _assert_turns_smoothly(scene, times, world_up=(0.0, 0.0, 1.0)):
    previous = None
    for t in times:
        cam = camera(scene, float(t))
        forward, right, up = basis(cam)
        assert float(np.dot(cam["up"], world_up)) > 0.0, t
        if previous is not None:
            angle = math.degrees(math.acos(min(1.0, float(np.dot(forward, previous[0])))))
            assert angle < 3.0, (t, angle)  # no jump between close times
            assert float(np.dot(right, previous[1])) > 0.99, t  # the view never rolls over
        previous = forward, right


@pytest.mark.parametrize("interpolation", ["linear", "smooth"])
def test_the_camera_does_not_flip_through_a_half_orbit(interpolation):
    scene = _orbit([0, 60, 120, 180], head=f'interpolation = "{interpolation}"\n')
    _assert_turns_smoothly(scene, np.linspace(0.0, 3.0, 601))
    for t in np.linspace(0.0, 3.0, 61):  # an orbit about the world up keeps it as up (the sky's zenith)
        assert np.allclose(camera(scene, float(t))["up"], (0, 0, 1), atol=1e-9)


def test_the_camera_does_not_flip_over_the_top():
    """A half orbit over the pole: a look-at with a fixed up would roll over at the top."""
    text = ""
    for i, angle in enumerate([10, 50, 90, 130, 170]):
        a = math.radians(angle)
        text += f"[[keys]]\ntime = {float(i)}\ncamera.position = [{3 * math.cos(a)}, 0.0, {3 * math.sin(a)}]\n"
        up = [0.0, 0.0, 1.0] if angle < 90 else [-1.0, 0.0, 0.0] if angle == 90 else [-1.0, 0.0, -0.2]
        text += f"camera.up = {up}\n"
    scene = animated(text, duration=4.0)
    previous = None
    for t in np.linspace(0.0, 4.0, 801):
        forward, right, _ = basis(camera(scene, float(t)))
        if previous is not None:
            assert math.degrees(math.acos(min(1.0, float(np.dot(forward, previous[0]))))) < 3.0
            assert float(np.dot(right, previous[1])) > 0.99, t
        previous = forward, right


def test_the_camera_hits_its_keyed_views_at_key_times():
    scene = _orbit([0, 90, 180])
    for i, angle in enumerate([0, 90, 180]):
        cam = camera(scene, float(i))
        a = math.radians(angle)
        assert cam["position"] == pytest.approx((3 * math.cos(a), 3 * math.sin(a), 1.0), abs=1e-12)
        assert cam["target"] == pytest.approx((0.0, 0.0, 0.0), abs=1e-9)
        assert cam["up"] == pytest.approx((0.0, 0.0, 1.0), abs=1e-9)


def test_the_orientation_is_c1():
    times = [0.0, 0.7, 2.0, 2.5]
    quaternions = [exp(np.array(v)) for v in ([0, 0, 0], [0.4, 1.0, 0.0], [1.2, -0.3, 2.0], [0.0, 0.2, 3.0])]
    curve = RotationCurve(times, quaternions, [("smooth", "none")] * 4)
    h = 1e-6

    def velocity(t0, t1):  # angular velocity in the world frame, from two close orientations
        r0, r1 = to_matrix(curve.at(t0)), to_matrix(curve.at(t1))
        w = (r1 @ r0.T - np.eye(3)) / (t1 - t0)
        return np.array([w[2, 1], w[0, 2], w[1, 0]])
    for t, q in zip(times, quaternions):
        assert np.allclose(to_matrix(curve.at(t)), to_matrix(q), atol=1e-12)
    for t in times[1:-1]:
        assert np.allclose(velocity(t - h, t), velocity(t, t + h), atol=1e-4), t


def test_constant_speed_gives_equal_lengths_in_equal_times():
    # keys unevenly spaced: a slow start, a long fast leg, a bend
    path = [(0.0, [3, 0, 1]), (1.0, [2.9, 0.3, 1]), (2.0, [0, 3, 1.5]), (6.0, [-3, 0.5, 1])]
    text = "".join(f"[[keys]]\ntime = {t}\ncamera.position = {p}\n" for t, p in path)
    steps = np.linspace(0.0, 6.0, 61)

    def legs(scene):
        points = [np.array(camera(scene, float(t))["position"]) for t in np.linspace(0.0, 6.0, 61 * 20 - 19)]
        fine = np.linalg.norm(np.diff(points, axis=0), axis=1)
        return fine.reshape(len(steps) - 1, 20).sum(axis=1)
    even = legs(animated(text, duration=6.0, head="camera_path = { constant_speed = true }\n"))
    assert even.max() / even.min() < 1.01, (even.min(), even.max())
    uneven = legs(animated(text, duration=6.0))
    assert uneven.max() / uneven.min() > 2.0
    constant = animated(text, duration=6.0, head="camera_path = { constant_speed = true }\n")
    for t, p in (path[0], path[-1]):  # the ends are kept, and every keyed position is on the path
        assert camera(constant, t)["position"] == pytest.approx(tuple(map(float, p)))


# --- scene_at ----------------------------------------------------------------------------------------

def test_scene_at_keeps_the_structure_and_gives_a_still_scene():
    text = keys("params.power", POWER_KEYS) + keys("effects.fog.density", [(0.0, 0.0), (5.0, 2.0)]) \
        + keys("camera.position", [(0.0, [2, 2, 1]), (3.0, [1, 2.5, 0.5]), (8.0, [0, 1.5, 0.2])]) \
        + keys("quality.epsilon", [(0.0, 1.0), (8.0, 4.0)]) + keys("lighting.sun_direction", [(0, [0, 0, 1]), (8, [1, 0, 0.2])])
    scene = animated(text)
    for t in np.linspace(-1.0, 9.0, 23):
        still = scene_at(scene, float(t))
        assert structure_key(still) == structure_key(scene)
        assert still.animation is None and scene_at(still, 3.0) is still
        assert scene_from_dict(still.to_dict(), "x") == still


def test_scene_at_drives_a_scene_of_objects_without_changing_its_structure():
    text = keys('"objects[1]".params.radius', [(0.0, 0.5), (4.0, 1.0)]) \
        + keys('"objects[0]".transform.position', [(0.0, [0, 0, 0]), (4.0, [0.5, 0, 0])]) \
        + keys('"objects[1].k"', [(0.0, 0.1), (4.0, 0.6)]) + keys('"objects[1]".material.base', [(0, [1, 0, 0]), (4, [0, 1, 0])])
    scene = animated(text, base=OBJECTS)
    assert value(scene, "objects[1].params.radius", 2.0) == pytest.approx(0.75)
    assert value(scene, "objects[0].transform.position", 4.0) == [0.5, 0.0, 0.0]
    assert value(scene, "objects[1].k", 4.0) == 0.6
    for t in (0.0, 1.3, 4.0):
        assert structure_key(scene_at(scene, t)) == structure_key(scene)


def test_frame_times_and_timing():
    scene = animated(keys("params.power", POWER_KEYS))
    times = frame_times(scene)
    assert len(times) == 240 and times[0] == 0.0 and times[1] == pytest.approx(1 / 30)
    assert times[-1] == pytest.approx(239 / 30)
    timing = animation_of(scene)
    assert (timing.duration, timing.fps, timing.frame_count) == (8.0, 30.0, 240)
    still = scene_from_toml('fractal = "menger"\n', "s")
    assert animation_of(still) is None and frame_times(still) == [0.0] and scene_at(still, 2.0) is still
    assert len(frame_times(scene.edited("animation", "fps", 24))) == 192


@pytest.mark.parametrize("t", [math.nan, math.inf, "1", None, True])
def test_scene_at_wants_a_finite_time(t):
    with pytest.raises(SceneError, match="t: expected a finite number"):
        scene_at(animated(keys("params.power", POWER_KEYS)), t)


# --- the format -------------------------------------------------------------------------------------

def test_an_animation_round_trips_through_toml():
    text = keys("params.power", POWER_KEYS, interpolation="linear", ease="in_out") \
        + keys("params.julia", [(1.0, "true")], interpolation="constant") \
        + keys("camera.position", [(0.0, [2, 2, 1]), (3.0, [1, 2.5, 0.5])])
    head = ('ease = "out"\ncamera_path = { constant_speed = true }\n[animation.tracks]\n"params.power" = { interpolation = '
            '"smooth" }\ncamera.target = { ease = "in" }\n[[animation.periodic]]\npath = "colouring.cycles"\n'
            'shape = "triangle"\nperiod = 3.0\nmin = 1\nmax = 4\nphase = 0.5\n')
    for scene in (animated(text, head=head), animated(keys('"objects[1]".params.radius', [(0, 0.5), (1, 1)]), base=OBJECTS)):
        again = scene_from_toml(scene_to_toml(scene), "again.toml")
        assert again == scene and again.animation == scene.animation
        assert hash(again) == hash(scene) and pickle.loads(pickle.dumps(scene)) == scene  # scenes travel to workers


@pytest.mark.parametrize("name", SHIPPED)
def test_the_shipped_animations_load_play_and_round_trip(name):
    scene = load_scene(scenes_dir() / f"{name}.toml")
    assert animation_of(scene) is not None and len(frame_times(scene)) == animation_of(scene).frame_count
    for t in frame_times(scene)[::7]:
        assert structure_key(scene_at(scene, t)) == structure_key(scene)
    assert scene_from_toml(scene_to_toml(scene), "again") == scene


def test_the_flight_approaches_the_mandelbulb_without_passing_through_it():
    scene = load_scene(scenes_dir() / "anim_mandelbulb_flight.toml")
    times = np.linspace(0.0, animation_of(scene).duration, 1201)
    points = np.array([camera(scene, float(t))["position"] for t in times])
    distances = mandelbulb_reference.de(points, dict(scene_at(scene, 0.0).params))
    assert (distances > 0.0).all() and not mandelbulb_reference.inside(points, dict(scene.params)).any()
    assert distances[-1] < 0.1 * distances[0]  # it does get close


def test_the_menger_orbit_does_not_flip():
    scene = load_scene(scenes_dir() / "anim_menger_orbit.toml")
    _assert_turns_smoothly(scene, np.linspace(0.0, animation_of(scene).duration, 961), world_up=(0.0, 1.0, 0.0))
    lights = {value(scene, "lighting.sun_direction", t) == value(scene, "lighting.sun_direction", 0.0)
              for t in (0.0, 3.0, 6.0)}
    assert lights == {True, False}  # the light moves


# --- bad input: one line, naming the file, the key's index and the key --------------------------------

K = "[[keys]]\ntime = {t}\n{line}\n"


def bad(*entries: tuple[float, str], head: str = "", base: str = BULB, duration: str = "8.0") -> str:
    return (f"{base}\n[animation]\nduration = {duration}\n{head}\n"
            + "".join(K.format(t=t, line=line) for t, line in entries))


@pytest.mark.parametrize("text, message", [
    (bad((2.0, "params.power = 3"), (1.0, "params.power = 4")), r"keys\[1\] time: 1 is before keys\[0\]'s 2 \(keys go in time order\)"),
    (bad((2.0, "params.power = 3"), (2.0, "params.power = 4")), r"keys\[1\] params.power: keyed twice at 2 \(keys\[0\] too\)"),
    (bad((9.0, "params.power = 3")), r"keys\[0\] time: 9 is outside the animation \(0 to its duration, 8\)"),
    (bad((-1.0, "params.power = 3")), r"keys\[0\] time: -1 is outside the animation"),
    (bad((0.0, 'params.power = 3'), (1.0, "params.powr = 3")), r"keys\[1\] params.powr: unknown key 'powr' of params"),
    (bad((0.0, "paramz.power = 3")), r"keys\[0\] paramz.power: unknown path \(known: params.KEY"),
    (bad((0.0, "camera.zoom = 3")), r"keys\[0\] camera.zoom: unknown key 'zoom' of camera"),
    (bad((0.0, "effects.glow.intensity = 3")), r"keys\[0\] effects.glow.intensity: the scene has no glow on"),
    (bad((0.0, "effects.bloom.x = 3")), r"keys\[0\] effects.bloom.x: unknown effect 'bloom'"),
    (bad((0.0, 'quality.normals = "central"')), r"keys\[0\] quality.normals: .*compiled into the shader"),
    (bad((0.0, "quality.aa = 4")), r"keys\[0\] quality.aa: .*a renderer setting"),
    (bad((0.0, "params.power = 99")), r"keys\[0\] params.power: 99.0 is above the maximum 16"),
    (bad((0.0, 'params.power = "8"')), r"keys\[0\] params.power: expected a number"),
    (bad((0.0, "camera.position = [0, 0]")), r"keys\[0\] camera.position: expected a list of 3"),
    (bad((0.0, "params.iterations = 2.5")), r"keys\[0\] params.iterations: expected a whole number"),
    (bad((0.0, "params.julia = true")), r'keys\[0\] params.julia: True is not a number, so its track cannot be smooth'),
    (bad((0.0, 'effects.orbit_trap.shape = "line"'), head='interpolation = "linear"', base=BULB),
     r"keys\[0\] effects.orbit_trap.shape: 'line' is not a number, so its track cannot be linear"),
    (bad((0.0, "params.power = 3"), head="fps = 0"), r"\[animation\] fps: must be more than 0 frames per second"),
    (bad((0.0, "params.power = 3"), head="fps = -5"), r"\[animation\] fps: -5.0 is below the minimum 0"),
    (bad((0.0, "params.power = 3"), duration="0"), r"\[animation\] duration: must be more than 0 seconds"),
    (bad((0.0, "params.power = 3"), duration="-2"), r"\[animation\] duration: -2.0 is below the minimum 0"),
    (bad((0.0, "params.power = 3"), head="lenght = 3"), r"\[animation\] 'lenght': unknown key"),
    (BULB + "[[keys]]\ntime = 0\nparams.power = 3\n", r"keys: an animated scene needs an \[animation\] table"),
    (BULB + "[animation]\nfps = 30\n", r"\[animation\] duration: missing"),
    ("animation = 3\n" + BULB, r"\[animation\]: expected a table"),
    ("keys = 3\n" + BULB + "[animation]\nduration = 1\n", r"keys: expected an array of tables"),
    ("keys = [3]\n" + BULB + "[animation]\nduration = 1\n", r"keys\[0\]: expected a table"),
    (bad((0.0, "")), r"keys\[0\]: keys no value"),
    (BULB + "[animation]\nduration = 1\n[[keys]]\nparams.power = 3\n", r"keys\[0\] time: missing"),
    (bad((0.0, 'params.power = 3\ninterpolation = "constant"\nease = "in"')), r"keys\[0\] ease: a constant track"),
    (bad((0.0, 'params.power = 3\ninterpolation = "cubic"')), r"keys\[0\] interpolation: expected one of constant"),
    (bad((0.0, 'params.power = 3\nease = "bounce"')), r"keys\[0\] ease: expected one of none, in, out, in_out"),
    (bad((0.0, 'params.power = 3\n"params.power" = 4')), r"keys\[0\] params.power: given twice"),
    (bad((0.0, "camera.position = [0, 0, 0]")), r"keys\[0\] camera.target: must differ from the position"),
    (bad((0.0, "camera.up = [0, 0, -1]")), r"keys\[0\] camera.up: must not be parallel"),
    (bad((0.0, '"objects[3]".params.radius = 1'), base=OBJECTS), r"keys\[0\] objects\[3\].params.radius: no such object"),
    (bad((0.0, '"objects[0]".material.base = [1, 0, 0]'), base=OBJECTS), r"objects\[0\].material.base: the object has no material"),
    (bad((0.0, "params.power = 3"), base=OBJECTS), r"keys\[0\] params.power: a scene of objects has no params"),
    (bad((0.0, "params.power = 3"), head='[animation.tracks]\n"params.powr" = { interpolation = "linear" }'),
     r"\[animation.tracks\] params.powr: unknown key 'powr'"),
    (bad((0.0, "params.power = 3"), head='[animation.tracks]\n"params.power" = { speed = 1 }'),
     r"\[animation.tracks\] params.power: expected a table of settings"),
    (bad((0.0, "params.power = 3"), head="camera_path = { constant_speed = 1 }"),
     r"\[animation.camera_path\] constant_speed: expected true or false"),
    (bad(head='[[animation.periodic]]\npath = "params.power"\nperiod = 0\nmin = 3\nmax = 4'),
     r"\[animation.periodic\[0\]\] period: must be more than 0"),
    (bad(head='[[animation.periodic]]\npath = "params.power"\nperiod = 1\nmin = 5\nmax = 4'),
     r"\[animation.periodic\[0\]\] max: below min"),
    (bad(head='[[animation.periodic]]\npath = "params.power"\nperiod = 1\nmin = 1\nmax = 4'),
     r"\[animation.periodic\[0\]\] min: 1.0 is below the minimum 2"),
    (bad(head='[[animation.periodic]]\npath = "params.power"\nperiod = 1\nmax = 4'), r"\[animation.periodic\[0\]\] min: missing"),
    (bad(head='[[animation.periodic]]\npath = "params.power"\nperiod = 1\nmin = 3\nmax = 4\nwobble = 1'),
     r"\[animation.periodic\[0\]\] 'wobble': unknown key"),
    (bad((0.0, "params.power = 3"), head='[[animation.periodic]]\npath = "params.power"\nperiod = 1\nmin = 3\nmax = 4'),
     r"\[animation.periodic\[0\]\] path: params.power is also driven by keys\[0\]"),
    (bad(head='[[animation.periodic]]\npath = "camera.position"\nperiod = 1\nmin = 3\nmax = 4'),
     r"\[animation.periodic\[0\]\] path: camera.position cannot be periodic"),
    (bad(head='[[animation.periodic]]\npath = "params.julia"\nperiod = 1\nmin = 3\nmax = 4'),
     r"params.julia cannot be periodic \(not a number\)"),
])
def test_bad_animations_give_one_line_naming_file_and_key(text, message):
    with pytest.raises(SceneError, match=message) as info:
        scene_from_toml(text, "a.toml")
    assert str(info.value).startswith("a.toml: ") and str(info.value).isprintable(), str(info.value)


def test_an_edit_that_breaks_a_key_is_refused():
    scene = animated(keys("effects.fog.density", [(0.0, 0.1), (2.0, 1.0)]))
    with pytest.raises(SceneError, match=r"keys\[0\] effects.fog.density: the scene has no fog on"):
        scene.with_effect("fog", False)
    with pytest.raises(SceneError, match=r"\[animation\]: this scene does not move"):
        scene_from_toml(BULB, "s").edited("animation", "fps", 24)


# --- properties ---------------------------------------------------------------------------------------

TRACKS = {"params.power": "float", "params.iterations": "int", "colouring.base": "vec3", "camera.fov": "float",
          "lighting.sun_direction": "vec3", "quality.epsilon": "float", "effects.fog.density": "float",
          "quality.max_steps": "int"}
PROPERTY = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _param(scene, path):
    from fractalview.animation.paths import resolve
    return resolve(scene, path).param


def _values_for(param):
    lo, hi = param.min, param.max
    number = st.integers(int(lo), int(hi)) if param.type == "int" else st.floats(lo, hi, allow_nan=False)
    return st.lists(number, min_size=3, max_size=3) if param.type == "vec3" else number


@st.composite
def animations(draw):
    base = animated("")
    duration = draw(st.floats(0.1, 100.0))
    times: list[float] = []
    for t in sorted(draw(st.lists(st.floats(0.0, duration), min_size=1, max_size=6))):
        if not times or t - times[-1] >= 1e-6:  # closer keys are refused (parse.MIN_GAP)
            times.append(t)
    entries = []
    for t in times:
        entry = {"time": t}
        for path in draw(st.sets(st.sampled_from(sorted(TRACKS)), min_size=1, max_size=3)):
            section, key = path.rsplit(".", 1)
            table = entry
            for part in section.split("."):
                table = table.setdefault(part, {})
            table[key] = draw(_values_for(_param(base, path)))
        if draw(st.booleans()):  # a camera key, around the target and never straight above it
            a, e, r = draw(st.floats(0, 2 * math.pi)), draw(st.floats(-1.2, 1.2)), draw(st.floats(0.5, 20.0))
            entry.setdefault("camera", {})["position"] = [r * math.cos(a) * math.cos(e), r * math.sin(a) * math.cos(e),
                                                          r * math.sin(e)]
        entry["interpolation"] = draw(st.sampled_from(["constant", "linear", "smooth"]))
        if entry["interpolation"] != "constant":
            entry["ease"] = draw(st.sampled_from(EASES))
        entries.append(entry)
    data = {**base.to_dict(), "camera": {"position": [0, 3, 1], "target": [0, 0, 0], "up": [0, 0, 1]},
            "animation": {"duration": duration, "fps": 30, "camera_path": {"constant_speed": draw(st.booleans())}},
            "keys": entries}
    return scene_from_dict(data, "random")


@PROPERTY
@given(scene=animations(), t=st.floats(-10.0, 120.0))
def test_scene_at_is_always_accepted_and_within_the_declared_ranges(scene, t):
    still = scene_at(scene, t)
    assert structure_key(still) == structure_key(scene)
    for path, kind in TRACKS.items():
        param, got = _param(scene, path), value(scene, path, t)
        numbers = got if kind == "vec3" else [got]
        assert all(param.min <= v <= param.max for v in numbers), (path, got)
        assert isinstance(got, int) if kind == "int" else True


TOML_VALUES = st.recursive(st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
                           lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=8), inner, max_size=3),
                           max_leaves=8)


@PROPERTY
@given(animation=st.dictionaries(st.sampled_from(["duration", "fps", "interpolation", "ease", "camera_path",
                                                  "tracks", "periodic", "junk"]), TOML_VALUES, max_size=4),
       entries=st.lists(st.dictionaries(st.sampled_from(["time", "params", "camera", "interpolation", "objects[0]",
                                                         "effects", "ease"]), TOML_VALUES, max_size=4), max_size=3))
def test_any_animation_tables_are_a_scene_or_one_line(animation, entries):
    data = {"fractal": "mandelbulb", "animation": {"duration": 2.0, **animation}, "keys": entries}
    try:
        scene = scene_from_dict(data, "h.toml")
    except SceneError as exc:
        assert str(exc).startswith("h.toml: ") and str(exc).isprintable() and len(str(exc)) < 1000, str(exc)
        return
    for t in (0.0, 1.0, 5.0):
        scene_at(scene, t)
