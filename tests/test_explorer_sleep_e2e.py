"""An idle explorer sleeps (explorer/wake.py), in the real window (Xvfb, xdotool), read from its frame
log: converged and untouched it draws no frames, a key press wakes it and its first frame moves, and an
unmapped (hidden or minimised) window draws nothing while the view still has refining to do.

Seeing that nothing happens takes watching for a while: QUIET_S, four of the sleeping loop's looks at
the shader files (wake.LOOK_S), each of which would show as a frame if it drew one."""

from __future__ import annotations

import time

from e2e_x11 import wait_for


QUIET_S = 2.0


def test_a_converged_untouched_explorer_draws_nothing_and_wakes_to_the_first_key(explorers):
    app = explorers()
    asleep = app.wait(lambda: app.ui()["asleep"], 120, "the explorer to converge and fall asleep")
    assert app.ui()["phase"] == "converged"
    logged, shown = len(app.frames()), app.ui()["frame"]
    time.sleep(QUIET_S)  # watching: nothing may be drawn meanwhile
    assert len(app.frames()) == logged and app.ui()["frame"] == shown, \
        f"{len(app.frames()) - logged} frames drawn while asleep"
    assert app.ui()["asleep"] == asleep  # it did not wake and fall asleep again either

    app.key("w")
    wait_for(lambda: len(app.frames()) > logged, 30, "a frame after the key press")
    first = app.frames()[logged]
    assert first["phase"] == "moving", first  # the very first frame drawn after the key moved the view


def test_a_hidden_window_draws_nothing_though_its_view_is_refining(explorers):
    app = explorers(samples=16)  # sixteen passes: refining for a long while after the first frame
    wait_for(lambda: any(f["phase"] == "anti-aliasing" for f in app.frames()), 120, "the view to refine")
    app.x.xdotool("windowunmap", "--sync", app.window)
    hidden_at = len(app.frames())
    time.sleep(QUIET_S)  # watching: nothing may be drawn meanwhile but the frame under way at the unmap
    assert len(app.frames()) <= hidden_at + 1, f"{len(app.frames()) - hidden_at} frames drawn while hidden"
    assert app.frames()[-1]["phase"] != "converged"  # it had drawing left to do

    app.x.xdotool("windowmap", "--sync", app.window)
    wait_for(lambda: len(app.frames()) > hidden_at, 60, "frames once the window is shown again")
