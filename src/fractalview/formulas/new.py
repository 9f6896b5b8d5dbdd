"""`fractalview new fractal NAME` and `new shape NAME`: a commented template (shaders/templates/) written
into the user's folder of formulas, with a scene that shows it, so that it renders as it stands.

The user's folder is the first of paths.formula_roots() ($XDG_DATA_HOME/fractalview): the catalogue
reads fractals/ and shapes/ there, so the new name is in `fractalview list`, the panel and renders at
once. Nothing is overwritten, and a name the catalogue already has is refused: it would clash.
"""

from __future__ import annotations

import re
from pathlib import Path

from ..formats.files import OutputError, write_atomically
from ..library import catalog
from ..library.paths import formula_roots, shaders_dir
from ..model.scene import SceneError

KINDS = {"fractal": "fractals", "shape": "shapes"}
NAME = re.compile(r"[a-z][a-z0-9_]*$")  # a GLSL prefix: every global name of the file starts with NAME_
# the scene written beside it: the fractal, or one object of the shape, seen from a corner at a distance
# that frames the template's bound (sqrt(3) and 1.3)
VIEW = "\n[camera]\nposition = [3.0, 2.2, 3.8]\ntarget = [0.0, 0.0, 0.0]\n"
SCENES = {"fractal": 'fractal = "{name}"\n' + VIEW, "shape": VIEW + '\n[[objects]]\nshape = "{name}"\n'}


def create(kind: str, name: str, root: Path | None = None) -> tuple[Path, Path]:
    """Write the template as root/FOLDER/NAME.glsl and a scene root/scenes/NAME.toml; their paths."""
    if kind not in KINDS:
        raise SceneError(f"new: expected fractal or shape, got {kind!r}")
    if not NAME.match(name):
        raise SceneError(f"new {kind} {name!r}: a name is lower-case letters, digits and _, starting with a letter")
    known = catalog.fractals() if kind == "fractal" else catalog.nodes("shape")
    if name in known:
        raise SceneError(f"new {kind} {name!r}: that name is taken by {catalog.shown_path(f'{KINDS[kind]}/{name}.glsl')}")
    root = Path(root or formula_roots()[0])
    for folder in (root / KINDS[kind], root / "scenes"):
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OutputError(f"{folder}: cannot create the folder: {exc.strerror}") from None
    template = (shaders_dir() / "templates" / f"{kind}.glsl").read_text()
    source = write_atomically(root / KINDS[kind] / f"{name}.glsl", template.replace("NAME", name).encode())
    header = f"# A scene for {source}, written by `fractalview new {kind} {name}`.\n"
    try:
        scene = write_atomically(root / "scenes" / f"{name}.toml",
                                 (header + SCENES[kind].format(name=name)).encode())
    except OutputError:
        source.unlink()  # one without the other would leave a name that `new` then refuses
        raise
    catalog.reload()
    return source, scene


def run(argv: list[str]) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="fractalview new", description="Start a formula of your own: a "
                                     "commented template in your folder of formulas, and a scene showing it.")
    parser.add_argument("kind", choices=tuple(KINDS), help="a fractal (a DE with iterations) or a shape")
    parser.add_argument("name", help="its name: lower-case letters, digits and _ (the prefix of its names)")
    args = parser.parse_args(argv)
    source, scene = create(args.kind, args.name)
    print(f"wrote {source}\n  and {scene}\n"
          f"explore it:  fractalview {scene}\n"
          f"check it:    fractalview check {source}")
    return 0
