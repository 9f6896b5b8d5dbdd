"""The interactive explorer: `fractalview [SCENE]` opens a window with a panel and the fractal beside it.

    app.py                the window, the context and the sleep/wake loop; it decides nothing itself
    intents.py            what the user can ask for, one frozen dataclass per kind
    state.py              the document and view state: scene, saved scene, history, timeline, jobs, tuning
    reducer.py            apply(state, intent, world): the one place the state changes (no GLFW, no GL)
    view_report.py        what the window and the viewer report in a frame, for the panel to show
    input.py              keys and mouse from GLFW, shared with imgui, and the intents they ask for
    camera_controller.py  fly and orbit maths (no GL)
    surface.py            distance to the surface from the float64 reference DE
    progressive.py        what to draw each frame within the budget (no GL)
    gl_view.py            preview, accumulation and the picture on the screen
    reprojection.py       the last accumulated picture reprojected across a small camera move
    blit.py, back_buffer.py  scaled copies between framebuffers; whether the window keeps its pixels
    panel_cache.py        imgui's draw, the docked windows drawn again only when they change
    frame_parts.py        where a frame's time goes, for the frame log
    object_pick.py        the object drawn at a pixel (a click on the view selects it)
    layout.py             where the panel, the splitter, the fractal area and the status bar go (no imgui, no GL)
    dock.py               the panel docked on the left and the splitter that sets its width
    status_bar.py         the status bar under the fractal: what it says (no imgui) and drawing it
    popups.py             Escape and outside clicks close dropdowns without losing the click
    programs.py           programs per scene structure, the last good one kept on a compile error
    panel.py, widgets.py  the imgui panel, generated from the shader declarations: state in, intents out
    edits.py, undo.py     editing the Scene, and undo / redo over Scenes
    screenshots.py        PNGs with the scene embedded: the view's own picture, or a background render
    effect_costs.py       timing each enabled effect
    hot_reload.py         watching shaders/ and reloading the catalog
    bookmarks.py          named views, kept in a file
    settings.py           the environment variables it reads

docs/explorer.md describes the keys, the panel and the settings.

It sits above everything but the command line: it imports the model, playback, compose, rendering,
outputs, formats, formulas and the references (the camera's distance to the surface); nothing below
imports it.
"""

from __future__ import annotations


def explore(scene_path: str | None, **overrides) -> int:
    """Open the explorer; `overrides` (screenshots, window, budget_s, samples: from the command line)
    take the place of the environment's settings."""
    import dataclasses

    from ..library.paths import default_scene
    from ..model.scene_io import load_scene
    from . import settings

    config = dataclasses.replace(settings.from_environment(),
                                 **{k: v for k, v in overrides.items() if v is not None})
    from ..formulas.embed import EmbeddedCodeError

    try:
        scene, ask = load_scene(scene_path or default_scene()), None  # a broken scene ends here: one line
    except EmbeddedCodeError as exc:  # a picture with code of its own: the window opens and asks first
        scene, ask = load_scene(default_scene()), (scene_path, exc.names)
    from .app import run

    return run(scene, None if ask else scene_path, config, ask)
