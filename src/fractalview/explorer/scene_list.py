"""The scenes the browser offers, without imgui: every shipped scene (any scenes/*.toml, hybrids and
scenes of objects alike, whatever its name), its gallery picture where the checkout has one
(docs/gallery/NAME.png, the animated scenes' at t=0 too; an installed wheel has none, and the browser
draws a placeholder), the opening comment of its file, which says what it shows, and its name laid out in
lines under its thumbnail (whole, never cut: two scenes differ only at the end of a long name)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ..library.paths import scenes_dir

ABOUT_BYTES = 4096  # an opening comment is a few lines; the rest of the file is not read
BREAKS = "_ -"      # a name's lines end after one of these where they can, so its words stay whole


@dataclass(frozen=True)
class SceneEntry:
    name: str                 # the file's stem, as the gallery names its picture
    path: Path
    about: str                # the file's opening comment as one paragraph ("" if it has none)
    thumbnail: Path | None    # a picture of it, or None


def shipped_scenes(folder: Path | None = None, gallery: Path | None = None) -> list[SceneEntry]:
    """Every .toml of `folder` (the shipped scenes/), by name. `gallery` defaults to docs/gallery/ beside it."""
    folder = scenes_dir() if folder is None else Path(folder)
    gallery = gallery_dir(folder) if gallery is None else Path(gallery)
    entries = []
    for path in sorted(folder.glob("*.toml")):
        picture = gallery / f"{path.stem}.png" if gallery is not None else None
        entries.append(SceneEntry(path.stem, path, about(path),
                                  picture if picture is not None and picture.is_file() else None))
    return entries


def gallery_dir(folder: Path | None = None) -> Path | None:
    """docs/gallery/ of the checkout that holds `folder` (scenes/), or None where there is none."""
    candidate = (scenes_dir() if folder is None else Path(folder)).parent / "docs" / "gallery"
    return candidate if candidate.is_dir() else None


def about(path: Path) -> str:
    """The comment lines a scene file opens with, joined into one paragraph; "" if it cannot be read."""
    try:
        with open(path, "rb") as handle:
            head = handle.read(ABOUT_BYTES).decode("utf-8", errors="replace")
    except OSError:
        return ""
    lines = []
    for line in head.splitlines():
        if not line.startswith("#"):
            break
        lines.append(line.lstrip("#").strip())
    return " ".join(part for part in lines if part)


def label_lines(name: str, width: float, measure: Callable[[str], float]) -> list[str]:
    """`name` in lines of at most `width` (as `measure` sizes a text): each line as long as fits, ending
    after its last underscore, space or hyphen where it has one, else cut within the word. The lines
    joined are the name, each break kept on the line before it ("my_long_" / "scene"), so nothing of the
    name is lost; a line holds one character at least, however narrow `width`."""
    lines = []
    rest = name
    while rest:
        if measure(rest) <= width:
            lines.append(rest)
            break
        fits = 1
        while fits < len(rest) and measure(rest[:fits + 1]) <= width:
            fits += 1
        cut = max(rest.rfind(mark, 0, fits) for mark in BREAKS) + 1
        if cut <= 0:
            cut = fits
        lines.append(rest[:cut])
        rest = rest[cut:]
    return lines
