"""Applying one panel edit to the Scene: every edit goes through the Scene's validation."""

from __future__ import annotations

from typing import Any

from ..model.scene import Scene, scene_from_dict


def set_value(scene: Scene, where: tuple[str, ...], key: str, value: Any) -> Scene:
    """`where` is ("params",), ("camera",), a section such as ("lighting",), or ("effects", NAME).
    Raises SceneError, naming the key, if the value does not fit."""
    if where[0] == "effects":
        data = scene.to_dict()
        data["effects"][where[1]][key] = value
        return scene_from_dict(data, "<edit>")
    return scene.edited(where[0], key, value)
