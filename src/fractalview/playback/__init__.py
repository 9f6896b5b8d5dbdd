"""Playing an animation: the scenes it gives. scene_at(scene, t) (evaluate.py) is the plain Scene at
time t, each track evaluated there; shutter.py spreads a frame's samples over the open shutter; and
flight.py turns a recorded flight into a scene's camera keys. These build Scenes, so they import
model/ and animation/ (the data); nothing below them imports this package.

Motion blur (shutter.py): the shutter is open for shutter / fps seconds centred on the frame's time, and
a frame's quality.aa samples are spread over that interval, each drawn from the scene at its own time (sample
0, which gives the depth and normals, at the frame's time itself). The blur costs nothing beyond the
samples the antialiasing takes anyway, and with aa = 1 there is none. Before 0 and after the duration
the keyed tracks hold, as scene_at does, so the first and last frames blur only on one side.

The API: scene_at(scene, t); frame_times(scene), t = i / fps for the duration * fps frames;
animation_of(scene) (or scene.animation): duration, fps, frame_count, shutter, keys, periodic ... or None
for a still scene, for which scene_at gives the scene itself and frame_times [0.0];
sample_times(animation, t, samples), each sample's time, and sample_scenes(scene, t, samples), sample k's
scene, for Renderer.render(..., sample_scene=...); blurs(animation, samples), whether such a frame is blurred
at all (an open shutter and more than one sample).
"""

from .evaluate import animation_of, frame_times, scene_at
from .shutter import blurs, sample_scenes, sample_times

__all__ = ["animation_of", "blurs", "frame_times", "sample_scenes", "sample_times", "scene_at"]
