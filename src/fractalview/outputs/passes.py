"""The passes an EXR can carry beside its colour (`render --passes`), and the channels each one becomes.

Channel names follow what Blender's and Nuke's EXR readers make of them:
- the colour is R, G, B with no layer: Nuke reads it as rgba, Blender as the "Combined" pass (its reader
  puts one-letter R, G, B, A into the unnamed layer's Combined pass and shows that one first);
- depth is depth.Z: Nuke's own depth layer is depth with the one channel Z, which ZDefocus and the
  other depth-reading nodes take by default; Blender splits it into pass "depth", channel Z;
- normal is normal.X, normal.Y, normal.Z: Blender orders a three-channel pass of X, Y, Z as a vector,
  Nuke makes a layer normal of those channels (one dot only: Nuke turns further dots into underscores);
- ao, steps and object_id are single grey channels, named Y, OpenEXR's name for a grey value: Blender
  reads a one-channel pass as a value, Nuke gets the layer with its one channel.
"""

from __future__ import annotations

import numpy as np

# pass: (its channels, the Frame field it comes from)
PASSES = {
    "depth": (("depth.Z",), "depth"),
    "normal": (("normal.X", "normal.Y", "normal.Z"), "normal"),
    "ao": (("ao.Y",), "occlusion"),
    "steps": (("steps.Y",), "steps"),
    "object_id": (("object_id.Y",), "object_id"),
}
# Where the ray missed, depth is Cycles' background depth, not the Frame's +inf: a compositor filters and
# blends depth, and inf - inf or inf * 0 there is NaN.
MISS_DEPTH = 1e10
MISS_OBJECT = -1  # object_id where the ray missed (objects count from 0)


def parse(text: str) -> tuple[str, ...]:
    """'depth,normal' as ('depth', 'normal'), each once, in the order given; ValueError names an unknown one."""
    names = [name.strip() for name in text.split(",") if name.strip()]
    if not names:
        raise ValueError(f"no pass named (known: {', '.join(PASSES)})")
    for name in names:
        if name not in PASSES:
            raise ValueError(f"unknown pass {ascii(name)} (known: {', '.join(PASSES)})")
    return tuple(dict.fromkeys(names))


def channels(frame, passes: tuple[str, ...]) -> dict[str, np.ndarray]:
    """The float32 H x W array of each channel of `passes`, by channel name, from a Frame."""
    out: dict[str, np.ndarray] = {}
    for name in passes:
        if name not in PASSES:
            raise ValueError(f"unknown pass {ascii(name)} (known: {', '.join(PASSES)})")
        names, field = PASSES[name]
        values = getattr(frame, field)
        if values is None:
            raise ValueError(f"pass {name}: the frame has no {field} (render with aovs=True, linear=True)")
        values = np.asarray(values, np.float32)
        if name == "depth":
            values = np.where(np.isfinite(values), values, np.float32(MISS_DEPTH))
        values = values.reshape(values.shape[:2] + (len(names),))
        out.update({channel: np.ascontiguousarray(values[..., k]) for k, channel in enumerate(names)})
    return out
