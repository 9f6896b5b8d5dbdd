"""Switching fractal from the panel's list: the new fractal with the view its own scene is drawn in
(scenes/NAME.toml's camera, lighting and parameters), so that the Mandelbox does not open inside a wall
from where the Mandelbulb was seen. No imgui, no GL."""

from __future__ import annotations

from pathlib import Path

from ..library.paths import formula_roots, scenes_dir
from ..model.scene import Scene, scene_from_dict
from ..model.scene_io import load_scene


def own_scene(fractal: str, folder: Path | None = None) -> Path | None:
    """scenes/NAME.toml, the scene a fractal is shown in (the package's, else a user folder's, where
    `fractalview new` writes one), or None (a fractal added without one)."""
    folders = [Path(folder)] if folder is not None else [scenes_dir()] + [root / "scenes" for root in formula_roots()]
    return next((f / f"{fractal}.toml" for f in folders if (f / f"{fractal}.toml").is_file()), None)


def switched(scene: Scene, fractal: str, keep_camera: bool = False,
             folder: Path | None = None) -> tuple[Scene, dict | None, str]:
    """(the scene with `fractal`, the view R should go back to or None for the one it had, a message).

    The fractal's own scene gives its parameters and lighting, and its camera unless `keep_camera`; the
    rest (colouring, effects, quality, lights) stays the user's. A fractal without a scene of its own
    takes its declared defaults under the same camera. A broken own scene raises SceneError, naming it."""
    plain = scene.with_fractal(fractal)
    path = own_scene(fractal, folder)
    if path is None:
        return plain, None, f"{fractal}: its defaults (no scenes/{fractal}.toml to take a view from)"
    own = load_scene(path)
    if own.fractal != fractal or own.objects:  # a file of that name showing something else: no view in it
        return plain, None, f"{fractal}: its defaults ({path.name} shows something else)"
    data = plain.to_dict()
    theirs = own.to_dict()
    data["params"], data["lighting"] = theirs["params"], theirs["lighting"]
    if not keep_camera:
        data["camera"] = theirs["camera"]
    kept = "kept the camera" if keep_camera else "its view"
    return scene_from_dict(data, "<edit>"), dict(own.camera), f"{fractal}: {kept} from {path.name}"
