"""Scenes that move: keyframes, periodic tracks and camera paths, as a scene file gives them.
playback.scene_at(scene, t) is the plain Scene at time t; the renderer never learns about time.

A scene file animates with an [animation] table and [[keys]] tables:

    [animation]
    duration = 8.0                  # seconds, more than 0 (at most 3600)
    fps = 30                        # frames per second, more than 0, at most 240 (default 30)
    shutter = 0.5                   # motion blur: the fraction of 1 / fps the shutter is open, 0 to 1 (default 0)
    interpolation = "smooth"        # every track's: "constant", "linear" or "smooth" (the default)
    ease = "none"                   # every track's: "none" (the default), "in", "out" or "in_out"
    camera_path = { constant_speed = true }     # the camera at one speed along its path (default false)

    [animation.tracks]              # a track's own settings, by path
    "params.power" = { interpolation = "linear", ease = "in_out" }

    [[animation.periodic]]          # endless motion: a track that runs for any t, never clamped
    path = "lighting.sun_direction"
    shape = "sine"                  # or "triangle"; both start at min (phase 0), reach max at half a period
    period = 8.0                    # seconds
    min = [-0.8, -0.8, 0.6]         # within the parameter's range; for a vec3 a number or one per component
    max = [0.8, 0.8, 0.6]
    phase = [0.0, 0.25, 0.0]        # in periods (per component for a vec3): a circle here

    [[keys]]                        # in time order (two may share a time, not a path), 0 <= time <= duration
    time = 0.0
    params.power = 2.0              # dotted paths, each a value of a partial scene
    camera.position = [2.1, 2.3, 1.2]

    [[keys]]
    time = 8.0
    interpolation = "linear"        # this key's own setting, for the segments leaving it
    params.power = 8.0
    "objects[1]".params.radius = 0.5            # a scene of objects (a path part with [ ] is quoted)

Paths (paths.py): params.KEY, camera.KEY, lighting.KEY, colouring.KEY, quality.KEY, effects.NAME.KEY (an
effect the scene has on), hybrid.slots[k].params.KEY, and objects[i].params.KEY, .transform.KEY,
.material.KEY, .deform[j].KEY, .domain[j].KEY, objects[i].KEY (its operator's), objects[i].objects[j]...
Keys drive uniforms only, so playing never recompiles: an @option (quality.normals), a renderer setting
(quality.aa), an effect that is off or an object's missing material cannot be keyed.

A track is one path's keys. Between two of them the segment takes the first key's interpolation and ease,
each looked up on its own: the key's, else the track's ([animation.tracks]), else [animation]'s. Before its
first key a track holds the first value, after its last the last, and at a key's time it is that key's
value. Only numbers (floats, ints, vec3s) interpolate; a choice or a bool needs a constant track. An int
is rounded, and every value is clamped to its declared range (a smooth track can overshoot its keys).
constant holds a key's value up to the next; linear is a lerp through an ease; smooth is a C1 cubic
Hermite with Catmull-Rom tangents, where an ease brings the track to rest at the key (curves.py).

The camera (camera.py): the positions follow their track (smooth: a C1 spline through them); the
orientation interpolates the keys' view frames as quaternions (rotations.py), so it never flips, through
a half orbit or over the top; target and up are given back from it, up as the keyed one carried by the
view (an orbit about the world up keeps it). camera.fov is a track like any.

This package is the animation's data: its model (model.py), its curves and rotations, its camera
paths, its paths into a scene and the parsing of [animation] and [[keys]] (parse.py, which
model/scene.py calls). It reads a scene's schema through model/sections.py and never imports the
Scene's module; playing it, which builds scenes (scene_at, the shutter's samples, a recorded flight),
is playback/. Motion blur and the API are described there.
"""

from .model import Animation, Key, Periodic
from .parse import animation_from_data

__all__ = ["Animation", "Key", "Periodic", "animation_from_data"]
