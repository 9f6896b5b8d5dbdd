"""What the shader library offers, read from its files: fractals, effects and engine sections, the
nodes of a scene of objects (shapes, operators, deformations, domain operations) and the kinds of light.

Each list is a folder's listing (shaders/fractals/*.glsl, shaders/shapes/*.glsl, ...); engine sections
(lighting, colouring, quality) are core files with an @section header. Nothing here names a fractal, a
shape or an effect.

Fractals and shapes also come from the user's folders (paths.formula_roots: $XDG_DATA_HOME/fractalview
and FRACTALVIEW_PATH, each with fractals/ and shapes/), under the same contract: a user's file is included
as if it were in shaders/, and its messages name its own path. A name given twice is an error naming both
files, so a user's file never shadows a shipped one unseen; only a file a scene names by its path (register)
stands before a user folder's file of its name, as the scene said which one it means.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from .declarations import DeclarationError, Unit, parse_unit
from .paths import formula_roots, shaders_dir

USER_FOLDERS = ("fractals", "shapes")  # what a user's folder may add to
_user_files: dict[str, Path] = {}  # "fractals/NAME.glsl" -> the user's file it is
_registered: dict[str, dict[str, Path]] = {folder: {} for folder in USER_FOLDERS}  # named by a scene's path
_generation = 0  # reload() bumps it (generation())


class CatalogError(DeclarationError):
    """Two files give the same name."""


def _units(folder: str, kind: str) -> dict[str, Unit]:
    units, where = {}, {}
    roots = [shaders_dir()] + (list(formula_roots()) if folder in USER_FOLDERS else [])
    listed = [(root, path) for root in roots
              for path in (sorted((root / folder).glob("*.glsl")) if (root / folder).is_dir() else ())]
    for root, path in _with_registered(listed, folder):
        if path.stem in where:
            raise CatalogError(f"{kind} {path.stem!r} is given twice, by {where[path.stem]} and by {path}: "
                               "rename one of them")
        name = f"{folder}/{path.name}"
        users = root != shaders_dir()
        where[path.stem] = path.resolve() if users else f"shaders/{name}"
        if users:
            _user_files[name] = path.resolve()
        units[path.stem] = parse_unit(path.read_text(), kind, path.stem, str(path.resolve()) if users else name)
    return units


def _with_registered(listed: list[tuple[Path, Path]], folder: str) -> list[tuple[Path, Path]]:
    """listed (root, file) with the files scenes named by their paths, each in place of a user folder's
    file of its name; a shipped file of its name stays, and so the clash is refused."""
    named = _registered.get(folder, {})
    kept = [(root, path) for root, path in listed
            if root == shaders_dir() or named.get(path.stem, path.resolve()) == path.resolve()]
    there = {path.resolve() for _, path in kept}
    return kept + [(path.parent, path) for path in named.values() if path.is_file() and path not in there]


def register(kind_folder: str, path: Path) -> str:
    """A formula file a scene names by its path (scene_formulas.py): listed from now on under its stem,
    as a user's file, before a user folder's file of that name. The stem, or CatalogError where another
    file a scene named, or a shipped one, has it (and then the catalogue stays as it was)."""
    path = Path(path).resolve()
    known = _registered[kind_folder].get(path.stem)
    if known is not None and known != path:
        raise CatalogError(f"{path.stem!r} is given twice, by {known} and by {path}: rename one of them")
    _registered[kind_folder][path.stem] = path
    reload()
    try:
        (fractals if kind_folder == "fractals" else lambda: nodes("shape"))()  # a clash shows now
    except CatalogError:
        del _registered[kind_folder][path.stem]  # not listed: the rest of the session keeps its catalogue
        reload()
        raise
    return path.stem


def forget_registered() -> None:
    """Forget the files scenes named by their paths (they stay listed for the session otherwise)."""
    for files in _registered.values():
        files.clear()


def registered_path(kind_folder: str, name: str) -> Path | None:
    """The file a scene named by its path for this formula, if it is one of those."""
    return _registered[kind_folder].get(name)


def shown_path(name: str) -> str:
    """How messages name a library file: shaders/NAME for the package's, the full path for a user's."""
    return str(_user_files[name]) if name in _user_files else f"shaders/{name}"


def is_users(name: str, folder: str = "fractals") -> bool:
    """Whether a fractal (or, with folder "shapes", a shape) comes from the user rather than the package:
    the two are named apart, so a user's shape may share a shipped fractal's name."""
    return f"{folder}/{name}.glsl" in _user_files


@cache
def fractals() -> dict[str, Unit]:
    return _units("fractals", "fractal")


@cache
def effects() -> dict[str, Unit]:
    return _units("effects", "effect")


# The folder and header of each kind of scene node.
NODE_KINDS = {"shape": "shapes", "operator": "operators", "deform": "deform", "domain": "domain"}


@cache
def nodes(kind: str) -> dict[str, Unit]:
    """The shapes, operators, deformations or domain operations: `kind` is a key of NODE_KINDS."""
    folder = shaders_dir() / NODE_KINDS[kind]
    return _units(NODE_KINDS[kind], kind) if folder.is_dir() else {}


@cache
def lights() -> dict[str, Unit]:
    """The kinds of light a scene's [[lights]] may have: shaders/lights/*.glsl."""
    return _units("lights", "light") if (shaders_dir() / "lights").is_dir() else {}


@cache
def sections() -> dict[str, Unit]:
    found = {}
    for path in sorted((shaders_dir() / "core").glob("*.glsl")):
        text = path.read_text()
        for line in text.splitlines():
            if line.lstrip().startswith("// @section"):
                name = line.split()[2]
                found[name] = parse_unit(text, "section", name, f"core/{path.name}")
                break
    return found


@cache
def declared(path: str, kind: str, name: str) -> Unit:
    """The declaration of a shader file that is no catalogue entry (core/hybrid_slot.glsl's slot keys)."""
    return parse_unit(read_shader(path), kind, name, path)


def generation() -> int:
    """How many times the library was read again: what was composed or compiled from its files keys on
    this (the composer's sources, the renderer's programs, the explorer's), so that one reload()
    makes all of them stale without this module knowing them."""
    return _generation


def reload() -> None:
    """Forget what was read, after shader files changed on disk (hot reload)."""
    global _generation
    for fn in (fractals, effects, sections, nodes, lights, declared):
        fn.cache_clear()
    _user_files.clear()
    _generation += 1


def read_shader(name: str) -> str:
    """Text of shaders/NAME, or of the user's file that stands there, for the preprocessor's #include."""
    path = shaders_dir() / name
    if not path.is_file():
        if name.split("/")[0] in USER_FOLDERS:
            fractals(), nodes("shape")  # listed: the user's files are known
        path = _user_files.get(name, path)
    if not path.is_file():
        raise FileNotFoundError(name)
    return path.read_text()
