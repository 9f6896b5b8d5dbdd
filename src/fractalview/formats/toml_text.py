"""TOML as people write it: tomli_w's text with each short array on one line.

tomli_w puts every item of an array on a line of its own, so a camera is 15 lines and a saved scene with
one edit is a hundred. People write `position = [3.0, 0.0, 1.0]`: dumps() joins each array of one-line items
whose line then fits in MAX_LINE (innermost first, so a palette becomes one row per stop). The text inside
a multi-line string is left as it is.
"""

from __future__ import annotations

from typing import Any, Mapping

import tomli_w

MAX_LINE = 100  # tomli_w's own limit for an inline table


def dumps(data: Mapping[str, Any], multiline_strings: bool = False) -> str:
    return inline_arrays(tomli_w.dumps(data, multiline_strings=multiline_strings))


def inline_arrays(text: str) -> str:
    lines = text.split("\n")
    while True:
        joined = _join_innermost(lines)
        if joined == lines:
            return "\n".join(lines)
        lines = joined


def _join_innermost(lines: list[str]) -> list[str]:
    """One pass: each array whose items are all single lines becomes one line, where it fits."""
    out: list[str] = []
    in_string = False
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.count('"""') % 2 or line.count("'''") % 2:
            in_string = not in_string
        if in_string or not line.endswith("["):
            out.append(line)
            i += 1
            continue
        items, j = [], i + 1
        while j < len(lines) and _is_item(lines[j]):
            items.append(lines[j].strip()[:-1])
            j += 1
        closing = lines[j].strip() if j < len(lines) else ""
        one_line = f"{line}{', '.join(items)}]{',' if closing == '],' else ''}"
        if items and closing in ("]", "],") and len(one_line) <= MAX_LINE:
            out.append(one_line)
            i = j + 1
        else:
            out.append(line)
            i += 1
    return out


def _is_item(line: str) -> bool:
    """A whole item of an array on its own line, as tomli_w writes one: a value and a comma."""
    stripped = line.strip()
    return (stripped.endswith(",") and not stripped.startswith("]") and not stripped.endswith("[")
            and '"""' not in stripped and "'''" not in stripped)
