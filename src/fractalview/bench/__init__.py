"""Benchmarks: what each knob and effect costs in time, written as tables into a report folder: docs/ in
fractalview's own checkout (the reports are its documentation there), else a new fractalview-bench/ in the
current folder. Only this __init__ is light: the benchmarks import the renderer and are imported one at a time.
They may import anything of the package (the explorer's viewer included); only the command line imports them."""

from __future__ import annotations

import tomllib
from pathlib import Path

_REPOSITORY = Path(__file__).resolve().parents[3]  # src/fractalview/bench/ sits three below a checkout's top
OUTSIDE_CHECKOUT = "fractalview-bench"


def default_folder(cwd: Path, repository: Path | None = None) -> Path:
    """Where a benchmark writes without --out: the checkout's docs/ when fractalview runs from its checkout,
    else cwd/fractalview-bench, so that an installed fractalview never writes into someone's docs/."""
    repository = _REPOSITORY if repository is None else repository
    return repository / "docs" if is_checkout(repository) else cwd / OUTSIDE_CHECKOUT


def is_checkout(root: Path) -> bool:
    """root is fractalview's source checkout: its pyproject.toml names fractalview and docs/ is beside it."""
    try:
        project = tomllib.loads((root / "pyproject.toml").read_text(encoding="utf-8")).get("project")
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
        return False
    return isinstance(project, dict) and project.get("name") == "fractalview" and (root / "docs").is_dir()
