"""A benchmark's rows as CSV beside its Markdown report, for plots and for comparing runs."""

from __future__ import annotations

import csv
import io
from pathlib import Path


def write_csv(rows: list[dict], path: Path) -> None:
    """rows (dicts with the same keys, in column order) to path, written whole."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    path.write_text(buffer.getvalue())
