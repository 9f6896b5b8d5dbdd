"""Quality presets: named sets of [quality] values (quality_presets.toml), applied over a scene's own."""

from __future__ import annotations

import tomllib
from functools import cache
from pathlib import Path

from .scene import Scene, SceneError, scene_from_dict

PRESETS_FILE = Path(__file__).resolve().parent / "quality_presets.toml"


@cache
def presets() -> dict[str, dict]:
    return tomllib.loads(PRESETS_FILE.read_text())


def with_preset(scene: Scene, name: str) -> Scene:
    table = presets().get(name)
    if table is None:
        raise SceneError(f"--quality: unknown preset {name!r} (known: {', '.join(presets())})")
    data = scene.to_dict()
    data["quality"].update(table)
    return scene_from_dict(data, f"quality preset {name!r}")


def with_samples(scene: Scene, samples: int) -> Scene:
    """--aa N: N jittered samples for every pixel, adaptive anti-aliasing off (a preset's included)."""
    data = scene.to_dict()
    data["quality"].update(aa=samples, aa_max=0)
    return scene_from_dict(data, f"--aa {samples}")
