"""When the explorer's loop sleeps rather than draws (issue 18: a laptop left with the explorer open
should not keep its CPU and GPU awake), and for how long it waits for events.

Awake, the loop draws a frame whenever anything is under way (the view refining or fading, a key held,
an animation playing, a render to file or a file dialog open), and at least every IDLE_FRAME_S after
the user touched the input. It sleeps, drawing nothing, once the view has converged and nothing was
touched for AWAKE_AFTER_INPUT_S: imgui shows a tooltip after its hover delay (0.4 s at most) and opens
a popup the frame after a click, which need frames without new events. Asleep it waits for events, but
no longer than LOOK_S, the hot reload's interval between looks at the shader files, or the time the
idle work (effect costs, then the neighbours' programs) is due, or PAD_S where a gamepad is connected
(GLFW has no events for a gamepad's sticks).
"""

from __future__ import annotations

AWAKE_AFTER_INPUT_S = 1.0
IDLE_FRAME_S = 0.25
LOOK_S = 0.5
PAD_S = 0.05


def wait_s(now: float, due: float | None, pad: bool) -> float:
    """How long a sleeping loop waits for events before it looks again: until the work due (a
    perf_counter time, or None for none), at most LOOK_S, or PAD_S with a gamepad to read."""
    longest = PAD_S if pad else LOOK_S
    return longest if due is None else max(0.001, min(due - now, longest))
