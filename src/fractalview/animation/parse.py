"""[animation] and [[keys]] of a scene file, validated into an Animation against the scene they animate.

Every problem is one line naming the file, the table (keys[i] for the i-th [[keys]], counting from 0) and
the key or path: keys out of time order, closer than MIN_GAP or outside [0, duration], a path keyed twice
at one time, an unknown path, a value that does not fit its parameter (the parameter's own check), a
non-number on a track that is not constant, a timing of 0 or less, a shutter outside [0, 1], a camera
key whose view has no direction.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any, Mapping

from ..library.declarations import Param, ValueProblem
from ..messages import shown_name, shown_value
from ..model.tables import SceneError, check, no_unknown, table
from .camera import VIEW, CameraPath, FrameProblem
from .curves import EASES, INTERPOLATIONS
from .model import SETTINGS, Animation, Key, Periodic
from .paths import PathProblem, Place, resolve

if TYPE_CHECKING:  # model/scene.py calls animation_from_data: the Scene is a type here alone
    from ..model.scene import Scene

MAX_DURATION = 3600.0  # seconds: at 240 fps, under a million frames
TIMING = (Param("duration", "float", None, 0.0, MAX_DURATION, help="Length, seconds"),
          Param("fps", "float", 30.0, 0.0, 240.0, help="Frames per second"))
SHUTTER = Param("shutter", "float", 0.0, 0.0, 1.0, help="Fraction of a frame's 1 / fps the shutter is open")
SETTING_PARAMS = (Param("interpolation", "choice", "smooth", choices=INTERPOLATIONS),
                  Param("ease", "choice", "none", choices=EASES))
CAMERA_PATH = (Param("constant_speed", "bool", False, help="The camera's speed along its path is constant"),)
ANIMATION_KEYS = ("duration", "fps", "shutter") + SETTINGS + ("camera_path", "tracks", "periodic")
PERIODIC_KEYS = ("path", "shape", "period", "min", "max", "phase")
SHAPE = Param("shape", "choice", "sine", choices=("sine", "triangle"))
PERIOD = Param("period", "float", None, 0.0, 1e6)
PHASE = Param("phase", "float", 0.0, -1e6, 1e6)
NUMERIC = ("float", "int", "vec3")
MAX_DEPTH = 8  # tables within a [[keys]] table: objects[0].objects[1].params.radius is 4
MIN_GAP = 1e-6  # seconds between keys at different times: closer, their slopes mean nothing (or overflow)


def animation_from_data(data: Mapping[str, Any], scene: Scene, source: str) -> Animation:
    """The Animation of a scene file's plain data (its [animation] table and [[keys]] tables)."""
    given = data.get("animation")
    if given is None:
        raise SceneError(f"{source}: keys: an animated scene needs an [animation] table (duration = SECONDS, fps)")
    if not isinstance(given, Mapping):
        raise SceneError(f"{source}: [animation]: expected a table (duration, fps, ...), got {shown_value(given)}")
    no_unknown(given, ANIMATION_KEYS, source, "animation")
    if "duration" not in given:
        raise SceneError(f"{source}: [animation] duration: missing (the animation's length, in seconds)")
    timing = table({"animation": {k: given[k] for k in ("duration", "fps") if k in given}}, "animation", TIMING, source)
    for name, unit in (("duration", "seconds"), ("fps", "frames per second")):
        if timing[name] == 0.0:
            raise SceneError(f"{source}: [animation] {name}: must be more than 0 {unit}")
    shutter = check(SHUTTER, given["shutter"], source, "animation", "shutter") if "shutter" in given else 0.0
    defaults = table({"animation": {k: given[k] for k in SETTINGS if k in given}}, "animation", SETTING_PARAMS, source)
    camera_path = table({"animation.camera_path": given.get("camera_path", {})}, "animation.camera_path",
                        CAMERA_PATH, source)
    keys = _keys(data.get("keys", []), scene, timing["duration"], source)
    animation = Animation(timing["duration"], timing["fps"], keys, defaults["interpolation"], defaults["ease"],
                          _tracks(given.get("tracks", {}), scene, source), (), camera_path["constant_speed"], shutter)
    _check_constant(animation, scene, source)
    periodic = _periodic(given.get("periodic", []), scene, animation, source)
    animation = replace(animation, periodic=periodic)
    try:
        CameraPath(animation, scene.camera)
    except FrameProblem as exc:
        index, path, why = exc.args
        raise SceneError(f"{source}: keys[{index}] {path}: {why}") from None
    return animation


def _shown(path: Any) -> str:
    """A path for a message: plain if it is printable and short, else quoted and escaped."""
    return path if isinstance(path, str) and path.isprintable() and len(path) <= 60 else shown_name(path)


def _resolved(scene: Scene, path: Any, where: str, source: str) -> Place:
    try:
        return resolve(scene, path)
    except PathProblem as exc:
        raise SceneError(f"{source}: {where} {_shown(path)}: {exc}") from None


def _setting(entry: Mapping[str, Any], where: str, source: str) -> dict[str, str]:
    """The interpolation and ease a table gives (only those it gives), checked."""
    out = {}
    for param in SETTING_PARAMS:
        if param.key in entry:
            try:
                out[param.key] = param.check(entry[param.key])
            except ValueProblem as exc:
                raise SceneError(f"{source}: {where} {param.key}: {exc}") from None
    if out.get("interpolation") == "constant" and out.get("ease", "none") != "none":
        raise SceneError(f"{source}: {where} ease: a constant track does not move, so it has no ease")
    return out


def _keys(given: Any, scene: Scene, duration: float, source: str) -> tuple[Key, ...]:
    if not isinstance(given, list):
        raise SceneError(f"{source}: keys: expected an array of tables ([[keys]]), got {shown_value(given)}")
    keys: list[Key] = []
    for i, entry in enumerate(given):
        where = f"keys[{i}]"
        if not isinstance(entry, Mapping):
            raise SceneError(f"{source}: {where}: expected a table (time = SECONDS and values such as "
                             f"params.power = 6), got {shown_value(entry)}")
        if "time" not in entry:
            raise SceneError(f"{source}: {where} time: missing (the key's time, in seconds)")
        try:
            time = Param("time", "float", None).check(entry["time"])
        except ValueProblem as exc:
            raise SceneError(f"{source}: {where} time: {exc}") from None
        if not 0.0 <= time <= duration:
            raise SceneError(f"{source}: {where} time: {time:g} is outside the animation "
                             f"(0 to its duration, {duration:g})")
        if keys and time < keys[-1].time:
            raise SceneError(f"{source}: {where} time: {time:g} is before keys[{i - 1}]'s {keys[-1].time:g} "
                             "(keys go in time order)")
        if keys and 0.0 < time - keys[-1].time < MIN_GAP:
            raise SceneError(f"{source}: {where} time: {time:g} is within a microsecond of keys[{i - 1}]'s "
                             f"{keys[-1].time:g} (a key is at another's time, or at least {MIN_GAP:g} s after it)")
        setting = _setting(entry, where, source)
        values = {}
        for path, value in _flattened({k: v for k, v in entry.items() if k not in ("time",) + SETTINGS},
                                      "", where, source, 0).items():
            place = _resolved(scene, path, where, source)
            try:
                values[path] = place.param.check(value)
            except ValueProblem as exc:
                raise SceneError(f"{source}: {where} {path}: {exc}") from None
            twice = [j for j, key in enumerate(keys) if key.time == time and path in key.values]
            if twice:
                raise SceneError(f"{source}: {where} {path}: keyed twice at {time:g} (keys[{twice[0]}] too)")
        if not values:
            raise SceneError(f"{source}: {where}: keys no value (add one such as params.power = 6)")
        keys.append(Key(time, values, setting.get("interpolation"), setting.get("ease")))
    return tuple(keys)


def _flattened(given: Mapping[str, Any], prefix: str, where: str, source: str, depth: int) -> dict[str, Any]:
    """{"params": {"power": 6}} and {"params.power": 6} alike as {"params.power": 6}."""
    out: dict[str, Any] = {}
    for name, value in given.items():
        if not isinstance(name, str):
            raise SceneError(f"{source}: {where} {shown_name(name)}: expected a dotted path such as params.power")
        path = f"{prefix}.{name}" if prefix else name
        if isinstance(value, Mapping):
            if depth >= MAX_DEPTH:
                raise SceneError(f"{source}: {where} {_shown(path)}: nested too deep for a path")
            inner = _flattened(value, path, where, source, depth + 1)
        else:
            inner = {path: value}
        for p, v in inner.items():
            if p in out:
                raise SceneError(f"{source}: {where} {_shown(p)}: given twice")
            out[p] = v
    return out


def _tracks(given: Any, scene: Scene, source: str) -> dict[str, dict[str, str]]:
    """[animation.tracks]: each path's own interpolation and ease ("params.power" = { ... }, or dotted)."""
    if not isinstance(given, Mapping):
        raise SceneError(f"{source}: [animation.tracks]: expected a table such as "
                         f"\"params.power\" = {{ interpolation = \"linear\" }}, got {shown_value(given)}")
    out = {}
    for path, setting in _settings_tables(given, "", source, 0).items():
        where = f"[animation.tracks] {_shown(path)}"
        _resolved(scene, path, "[animation.tracks]", source)
        no_unknown(setting, SETTINGS, source, f"animation.tracks {_shown(path)}")
        out[path] = _setting(setting, where, source)
    return out


def _settings_tables(given: Mapping[str, Any], prefix: str, source: str, depth: int) -> dict[str, Mapping]:
    """The settings tables of [animation.tracks] by path ("params.power" = { ... }, or params.power = { ... }):
    a table giving interpolation or ease is one."""
    out: dict[str, Mapping] = {}
    for name, value in given.items():
        path = f"{prefix}.{name}" if prefix and isinstance(name, str) else name
        if isinstance(value, Mapping) and any(k in SETTINGS for k in value):
            out[path] = value
        elif isinstance(name, str) and isinstance(value, Mapping) and value and depth < MAX_DEPTH:
            out.update(_settings_tables(value, path, source, depth + 1))
        else:
            raise SceneError(f"{source}: [animation.tracks] {_shown(prefix or path)}: expected a table of settings "
                             "such as { interpolation = \"linear\", ease = \"in_out\" }")
    return out


def _check_constant(animation: Animation, scene: Scene, source: str) -> None:
    """A value that is not a number (a choice, a bool) takes a constant track."""
    for path in dict.fromkeys(p for key in animation.keys for p in key.values):
        if resolve(scene, path).param.type in NUMERIC:
            continue
        for index, key in animation.track(path):
            interpolation = animation.setting(key, path)[0]
            if interpolation != "constant":
                raise SceneError(f"{source}: keys[{index}] {path}: {shown_value(key.values[path])} is not a number, so "
                                 f"its track cannot be {interpolation}; set interpolation = \"constant\" on the key "
                                 "or on the track ([animation.tracks])")


def _periodic(given: Any, scene: Scene, animation: Animation, source: str) -> tuple[Periodic, ...]:
    if not isinstance(given, list) or not all(isinstance(entry, Mapping) for entry in given):
        raise SceneError(f"{source}: [animation] periodic: expected an array of tables ([[animation.periodic]]), "
                         f"got {shown_value(given)}")
    out: list[Periodic] = []
    for j, entry in enumerate(given):
        where = f"animation.periodic[{j}]"
        no_unknown(entry, PERIODIC_KEYS, source, where)
        for key in ("path", "period", "min", "max"):
            if key not in entry:
                raise SceneError(f"{source}: [{where}] {key}: missing")
        path = entry["path"]
        place = _resolved(scene, path, f"[{where}] path:", source)
        if place.param.type not in NUMERIC or path in VIEW:
            why = "camera.position, target and up are keyed ([[keys]])" if path in VIEW else "not a number"
            raise SceneError(f"{source}: [{where}] path: {path} cannot be periodic ({why})")
        keyed = animation.track(path)
        if keyed or any(p.path == path for p in out):
            also = f"keys[{keyed[0][0]}]" if keyed else "another [[animation.periodic]]"
            raise SceneError(f"{source}: [{where}] path: {path} is also driven by {also}; give it one track")
        values = {}
        for key, param in (("shape", SHAPE), ("period", PERIOD)):
            values[key] = _checked(param, entry.get(key, param.default), where, key, source)
        if values["period"] == 0.0:
            raise SceneError(f"{source}: [{where}] period: must be more than 0 seconds")
        ends = [_per_component(place.param, entry[key], where, key, source) for key in ("min", "max")]
        if any(a > b for a, b in zip(*(e if isinstance(e, tuple) else (e,) for e in ends))):
            raise SceneError(f"{source}: [{where}] max: below min")
        phase = _per_component(PHASE if place.param.type != "vec3" else Param("phase", "vec3", None, -1e6, 1e6),
                               entry.get("phase", 0.0), where, "phase", source)
        out.append(Periodic(path, values["shape"], values["period"], ends[0], ends[1], phase))
    return tuple(out)


def _checked(param: Param, value: Any, where: str, key: str, source: str) -> Any:
    try:
        return param.check(value)
    except ValueProblem as exc:
        raise SceneError(f"{source}: [{where}] {key}: {exc}") from None


def _per_component(param: Param, value: Any, where: str, key: str, source: str) -> Any:
    """A number, or for a vec3 a number for all three components or a list of three, by param's check."""
    if param.type == "vec3" and (isinstance(value, (int, float)) and not isinstance(value, bool)):
        value = [value] * 3
    return _checked(param, value, where, key, source)
