"""A picture carries the user's own formulas it was drawn with: the PNG or EXR of a scene that uses a
fractal or shape from the user's folders holds that file's source beside the scene, as a table
[formulas.NAME] with its kind and source, so the picture reopens on a machine without the file.

GLSL cannot touch files, but it can hang a GPU, so code from a picture is never compiled unasked:
loading a scene whose formula is known here only from the picture needs allow() (the command line's
--allow-embedded-code, the explorer's "Run its code?"), and without it fails in one line saying why. A
formula this machine has under the same name is used as it is here. An allowed one is written to
$XDG_CACHE_HOME/fractalview/embedded/HASH/ and read from there for the rest of the session.

A farm task carries the same table (carried()), for workers that need not share the client's files: a
worker uses each formula as sent (use_sent), before any of its own of that name. It asks no consent: the
client did where one was due (a picture's code needs --allow-embedded-code there, the user's own files
none), and a Dask worker runs what its client sends.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
from pathlib import Path
from typing import Any

from ..formats.files import OutputError, write_atomically
from ..library import catalog
from ..library.declarations import DeclarationError, parse_unit
from ..library.paths import add_session_root
from ..model.scene import Scene, SceneError

KEY = "formulas"
FOLDERS = {"fractal": "fractals", "shape": "shapes"}
_allowed = False


class EmbeddedCodeError(SceneError):
    """A scene needs code it carries, and running it was not allowed."""

    def __init__(self, message: str, names: tuple[str, ...]):
        super().__init__(message)
        self.names = names


def allow(yes: bool = True) -> None:
    """Whether loading may compile code that a picture carries (for this process)."""
    global _allowed
    _allowed = yes


@contextlib.contextmanager
def allowed_once():
    """Allowed within the block (the explorer's yes to one picture), then as it was before."""
    before = _allowed
    allow()
    try:
        yield
    finally:
        allow(before)


def carried(scene: Scene) -> dict[str, dict[str, str]]:
    """The table an image embeds: each user formula the scene uses, by name, with its kind and source."""
    found = {}
    for kind, name in sorted(_used(scene)):
        if catalog.is_users(name, FOLDERS[kind]):
            path = catalog.shown_path(f"{FOLDERS[kind]}/{name}.glsl")
            found[name] = {"kind": kind, "source": Path(path).read_text()}
    return found


def take(data: dict[str, Any], source: str) -> dict[str, Any]:
    """The scene's data without its [formulas] table, once each formula in it is known here: this
    machine's own of that name, or the picture's where that is allowed. Raises EmbeddedCodeError."""
    table = data.pop(KEY, None)
    if table is None:
        return data
    if not isinstance(table, dict):
        raise SceneError(f"{source}: [{KEY}] must be a table of formulas by name")
    missing = []
    for name, entry in table.items():
        kind, text = _entry(name, entry, source)
        known = catalog.fractals() if kind == "fractal" else catalog.nodes("shape")
        if name not in known:
            missing.append((name, kind, text))
    if missing and not _allowed:
        names = tuple(name for name, _, _ in missing)
        raise EmbeddedCodeError(f"{source}: carries the GLSL of {', '.join(names)}, not installed here; compiling "
                                "it runs its code on your GPU: pass --allow-embedded-code (or install it into "
                                f"{_user_folder()}/) to open it", names)
    for name, kind, text in missing:
        _install(name, kind, text, source)
    return data


def _entry(name: str, entry: Any, source: str) -> tuple[str, str]:
    from .new import NAME

    if not isinstance(name, str) or not NAME.match(name):
        raise SceneError(f"{source}: [{KEY}] {name!r}: a formula's name is lower-case letters, digits and _")
    if not isinstance(entry, dict) or entry.get("kind") not in FOLDERS or not isinstance(entry.get("source"), str):
        raise SceneError(f"{source}: [{KEY}.{name}] needs kind = \"fractal\" or \"shape\" and its source")
    return entry["kind"], entry["source"]


def use_sent(table: dict[str, Any], source: str) -> None:
    """A farm worker's: the formulas a task carries (carried() on the client), kept in the cache and
    registered as a scene's own files are, so that each stands before this machine's of that name and
    the worker composes the client's shader. Nothing changes where each is here as sent already (the
    last task's, or a worker in the client's own process)."""
    sent = [(name, *_entry(name, entry, source)) for name, entry in sorted(table.items())]
    if all(_source_here(name, kind) == text for name, kind, text in sent):
        return
    catalog.forget_registered()  # the last job's: a worker's catalogue holds one job's formulas
    catalog.reload()
    for name, kind, text in sent:
        catalog.register(FOLDERS[kind], _kept(name, kind, text, source))


def _source_here(name: str, kind: str) -> str | None:
    """The text of the user's formula this catalogue has under that name, if it has one."""
    (catalog.fractals if kind == "fractal" else lambda: catalog.nodes("shape"))()  # lists the user's files
    if not catalog.is_users(name, FOLDERS[kind]):
        return None
    try:
        return Path(catalog.shown_path(f"{FOLDERS[kind]}/{name}.glsl")).read_text()
    except OSError:
        return None


def _install(name: str, kind: str, text: str, source: str) -> None:
    add_session_root(_kept(name, kind, text, source).parents[1])
    catalog.reload()


def _kept(name: str, kind: str, text: str, source: str) -> Path:
    """The formula's file in the cache (HASH/FOLDER/NAME.glsl), its declarations read first."""
    try:
        parse_unit(text, kind, name, f"<{source} [{KEY}.{name}]>")  # its declarations, before it joins the catalogue
    except DeclarationError as exc:
        raise SceneError(str(exc)) from None
    digest = hashlib.sha256(f"{kind}\0{name}\0{text}".encode()).hexdigest()[:16]
    root = _cache() / digest
    path = root / FOLDERS[kind] / f"{name}.glsl"
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.is_file() or path.read_text() != text:
            write_atomically(path, text.encode(), overwrite=True)  # two workers here may keep it at once
    except OutputError as exc:
        raise SceneError(f"{source}: cannot keep its {kind} {name}: {exc}") from None
    except OSError as exc:
        raise SceneError(f"{source}: cannot keep its {kind} {name} in {root}: {exc.strerror}") from None
    return path


def _used(scene: Scene) -> set[tuple[str, str]]:
    from ..compose.hybrid_build import chain

    used = set()
    if scene.objects:
        used |= _in_objects(scene.objects)
    elif scene.fractal:
        used.add(("fractal", scene.fractal))
        if scene.hybrid:
            used |= {("fractal", formula) for formula, _, _ in chain(scene)}
    return used


def _in_objects(objects) -> set[tuple[str, str]]:
    used = set()
    for obj in objects:
        if obj.kind == "group":
            used |= _in_objects(obj.objects)
        elif obj.kind in FOLDERS:
            used.add((obj.kind, obj.name))
    return used


def _cache() -> Path:
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "fractalview" / "embedded"


def _user_folder() -> Path:
    from ..library.paths import formula_roots

    return formula_roots()[0]
