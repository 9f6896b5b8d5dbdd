"""The explorer's settings from the environment; `fractalview [SCENE] --window/--screenshots/--budget/
--samples` override the first four.

    FRACTALVIEW_SCREENSHOTS   folder for screenshots (default ./screenshots)
    FRACTALVIEW_WINDOW        initial window size, WIDTHxHEIGHT (default 1280x720)
    FRACTALVIEW_BUDGET_MS     frame time to hold while moving, ms (default 66)
    FRACTALVIEW_SAMPLES       jittered samples accumulated when the view is still (default 4)
    FRACTALVIEW_BOOKMARKS     bookmarks file (default $XDG_DATA_HOME/fractalview/bookmarks.toml)
    FRACTALVIEW_RECENT        the recent files' list (default $XDG_STATE_HOME/fractalview/recent.toml)
    FRACTALVIEW_FRAME_LOG     if set, a file that gets one JSON line per frame (timings, state)
    FRACTALVIEW_UI_MAP        if set, a JSON file with the screen rectangle of each panel widget
    FRACTALVIEW_IDLE_WORK     1 (default): when left alone, time the effects' costs and compile the programs
                              one toggle away; 0: not (each compile blocks a frame, seconds on a busy CPU)
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from ..messages import shown_value
from ..model.scene import SceneError


@dataclass(frozen=True)
class Settings:
    screenshots: Path
    window: tuple[int, int]
    budget_s: float
    samples: int
    bookmarks: Path | None
    frame_log: Path | None
    ui_map: Path | None
    recent: Path | None = None  # the recent files' list; None: kept for the session only
    idle_work: bool = True  # effect costs and precompiling when the user leaves the input alone


def from_environment(env: dict[str, str] | None = None) -> Settings:
    env = os.environ if env is None else env
    data_home = Path(env.get("XDG_DATA_HOME") or Path.home() / ".local" / "share")
    state_home = Path(env.get("XDG_STATE_HOME") or Path.home() / ".local" / "state")
    return Settings(
        screenshots=Path(env.get("FRACTALVIEW_SCREENSHOTS") or "screenshots"),
        window=_size(env.get("FRACTALVIEW_WINDOW", "1280x720")),
        budget_s=_number(env, "FRACTALVIEW_BUDGET_MS", 66.0, 5.0, 1000.0) / 1000.0,
        samples=int(_number(env, "FRACTALVIEW_SAMPLES", 4, 1, 256)),
        bookmarks=Path(env["FRACTALVIEW_BOOKMARKS"]) if env.get("FRACTALVIEW_BOOKMARKS")
        else data_home / "fractalview" / "bookmarks.toml",
        frame_log=Path(env["FRACTALVIEW_FRAME_LOG"]) if env.get("FRACTALVIEW_FRAME_LOG") else None,
        ui_map=Path(env["FRACTALVIEW_UI_MAP"]) if env.get("FRACTALVIEW_UI_MAP") else None,
        recent=Path(env["FRACTALVIEW_RECENT"]) if env.get("FRACTALVIEW_RECENT")
        else state_home / "fractalview" / "recent.toml",
        idle_work=_switch(env, "FRACTALVIEW_IDLE_WORK", True),
    )


def _switch(env, name: str, default: bool) -> bool:
    text = env.get(name, "").strip()
    if not text:
        return default
    if text not in ("0", "1"):
        raise SceneError(f"{name}: expected 0 or 1, got {shown_value(text)}")
    return text == "1"


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise SceneError(f"FRACTALVIEW_WINDOW: expected WIDTHxHEIGHT like 1280x720, got {shown_value(text)}") from None
    if not (64 <= w <= 16384 and 64 <= h <= 16384):
        raise SceneError(f"FRACTALVIEW_WINDOW: size must be between 64x64 and 16384x16384, got {shown_value(text)}")
    return w, h


def _number(env, name: str, default: float, lo: float, hi: float) -> float:
    text = env.get(name)
    if not text:
        return default
    try:
        value = float(text)
    except ValueError:
        raise SceneError(f"{name}: expected a number, got {shown_value(text)}") from None
    if not lo <= value <= hi:
        raise SceneError(f"{name}: expected {lo:g}..{hi:g}, got {shown_value(text)}")
    return value
