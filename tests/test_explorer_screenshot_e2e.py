"""A screenshot of a view that is still refining (issue 26: it took minutes, and the view stopped
sharpening meanwhile): P takes the view's own picture once it has all its samples, the view refining
as it would, and the file is that picture. The real explorer under Xvfb, waits on its state."""

from __future__ import annotations

import numpy as np

from e2e_x11 import image, wait_for
from test_explorer_layout_e2e import SLOW, converged


def test_p_while_refining_writes_the_views_own_picture_when_it_is_sharp(explorers):
    app = explorers()
    converged(app)
    before = set(app.shots_taken())
    app.key("o")  # orbit picks a target ahead: the camera moves, the view refines anew
    wait_for(lambda: app.ui()["phase"] != "converged", SLOW, "the view to refine after the move")
    app.key("p")
    wait_for(lambda: "written when the view has" in app.ui()["message"], SLOW, "the screenshot to wait for the view")
    shot = wait_for(lambda: sorted(set(app.shots_taken()) - before), SLOW, "the screenshot, once the view is sharp")
    assert len(shot) == 1
    ui = converged(app)  # the view went on to convergence: the screenshot did not hold it back
    app.wait(lambda: not app.ui()["fading"], 30, "the refined picture to have faded in")
    app.frames_pass(1)
    ax, ay, aw, ah = ui["area"]
    window = app.window_pixels()[ay:ay + ah, ax:ax + aw]
    assert image(shot[0]).shape == (ah, aw, 3)
    assert np.abs(window.astype(np.int16) - image(shot[0])).mean() < 1.0  # the view's own picture
    assert app.close() == 0, app.text_output()
