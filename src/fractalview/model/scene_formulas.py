"""Formulas a scene file names by their path: `fractal = "./my_bulb.glsl"`, or `fractal = ...` and
`shape = ...` in [[objects]] and `formula = ...` in [[hybrid.slots]], a file beside the scene or anywhere
(relative to the scene's folder, or absolute). Loading registers each such file with the catalogue
under its stem, as a user's formula that stands before a user folder's file of that name (catalog.register);
saving writes the path again, relative to the folder the scene is saved in, so the scene and its file can
move together.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Callable

from ..library import catalog
from .scene import SceneError

FOLDERS = {"fractal": "fractals", "shape": "shapes", "formula": "fractals"}  # the key, and what it names


def is_path(value: Any) -> bool:
    """A GLSL file's path rather than a catalogued name (only .glsl files: a scene cannot point the
    compiler at any other file)."""
    return isinstance(value, str) and value.endswith(".glsl")


def resolve(data: dict[str, Any], scene_file: Path) -> dict[str, Any]:
    """The scene's data with each formula path replaced by the registered file's name."""
    folder = Path(scene_file).resolve().parent

    def named(key: str, value: str) -> str:
        path = Path(value).expanduser()
        path = path if path.is_absolute() else folder / path
        if not path.is_file():
            raise SceneError(f"{scene_file}: {key} = {value!r}: no such file ({path})")
        try:
            return catalog.register(FOLDERS[key], path)
        except catalog.CatalogError as exc:  # it names both files; the scene is what the user opened
            raise SceneError(f"{scene_file}: {key} = {value!r}: {exc}") from None

    return _mapped(data, lambda key, value: named(key, value) if is_path(value) else value)


def relink(data: dict[str, Any], target: Path) -> dict[str, Any]:
    """The scene's data as saved at `target`: each formula a scene named by its path named so again,
    relative to target's folder."""
    folder = Path(target).resolve().parent

    def linked(key: str, value: Any) -> Any:
        path = catalog.registered_path(FOLDERS[key], value) if isinstance(value, str) else None
        if path is None:
            return value
        relative = os.path.relpath(path, folder)
        return relative if relative.startswith("..") else f"./{relative}"

    return _mapped(data, linked)


def _mapped(data: dict[str, Any], change: Callable[[str, Any], Any]) -> dict[str, Any]:
    """data with change(key, value) applied to every formula-naming key, at the top, in [[objects]]
    (nested groups too) and in [[hybrid.slots]]."""
    data = dict(data)
    if "fractal" in data:
        data["fractal"] = change("fractal", data["fractal"])
    hybrid = data.get("hybrid")
    if isinstance(hybrid, dict):
        data["hybrid"] = dict(hybrid)
        if "formula" in hybrid:
            data["hybrid"]["formula"] = change("formula", hybrid["formula"])
        if isinstance(hybrid.get("slots"), list):
            data["hybrid"]["slots"] = [_keys(slot, ("formula",), change) for slot in hybrid["slots"]]
    if isinstance(data.get("objects"), list):
        data["objects"] = [_object(obj, change) for obj in data["objects"]]
    return data


def _object(obj: Any, change) -> Any:
    obj = _keys(obj, ("fractal", "shape"), change)
    if isinstance(obj, dict) and isinstance(obj.get("objects"), list):
        obj["objects"] = [_object(member, change) for member in obj["objects"]]
    return obj


def _keys(table: Any, keys: tuple[str, ...], change) -> Any:
    if not isinstance(table, dict):
        return table  # the scene's own validation says what is wrong with it
    table = dict(table)
    for key in keys:
        if key in table:
            table[key] = change(key, table[key])
    return table
