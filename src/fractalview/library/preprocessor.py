"""A small GLSL preprocessor: #include, #ifdef, injected #defines and #line markers.

It resolves what the driver's preprocessor cannot: files. It also evaluates #ifdef/#ifndef so that the
source handed to the driver holds only the code a scene asked for (an effect that is off is not in the
text at all). Expression conditionals (#if, #elif) are refused: every switch here is a plain name.

Each file gets a number N; a `#line` marker is written wherever the output stops following its input
line by line, so a driver message about a line maps back to file N, line L (see LINE_BASE).
A file is spliced in at most once (include-once), so shared helpers may be included from anywhere.

`#include "shapes/box.glsl" as o3` splices a file once more under another name: every identifier that
starts with the file's stem and an underscore (box_size, box_de) starts with o3_ instead. That is how one
shape, fractal or operator file serves several objects of a scene, each with its own uniforms. The rename
reaches the file's directives too, so a template spliced once per node (core/tree_node.glsl) tests
`#ifdef tree_node_GROUP` and so reads its own node's `#define o3_GROUP`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Callable, Mapping

_DIRECTIVE = re.compile(r"^\s*#\s*(\w+)\s*(.*?)\s*$")
_INCLUDE_ARG = re.compile(r'^"([^"]+)"(?:\s+as\s+([A-Za-z_]\w*))?$')

# Some drivers (Mesa) report every message as source string 0, ignoring #line's second number; so the
# line number itself carries the file too: #line N*LINE_BASE+L N marks line L of file N.
LINE_BASE = 100000


class PreprocessError(Exception):
    """A problem in the shader sources, reported as one line naming file:line."""


@dataclass(frozen=True)
class Composed:
    source: str
    files: tuple[str, ...]  # index = GLSL source-string number used in #line markers

    def where(self, string_number: int, line: int) -> str:
        if line >= LINE_BASE:
            string_number, line = divmod(line, LINE_BASE)
        if 0 <= string_number < len(self.files):
            return f"{self.files[string_number]}:{line}"
        return f"<source {string_number}>:{line}"


def compose(
    root: str,
    root_name: str,
    load: Callable[[str], str],
    defines: Mapping[str, str | None] | None = None,
) -> Composed:
    """Expand `root` (whose first line must be #version) into one source string.

    load(name) returns the text of an included file or raises FileNotFoundError; `defines` are written
    right after #version and also steer #ifdef evaluation.
    """
    state = _State(load, dict(defines or {}))
    state.expand(root, root_name, stack=())
    return Composed("".join(state.out), tuple(state.files))


class _State:
    def __init__(self, load: Callable[[str], str], defines: dict[str, str | None]):
        self.load = load
        self.defined = {name.split("(")[0] for name in defines}  # a function-like macro by its name
        self.injected = defines
        self.files: list[str] = []
        self.included: set[tuple[str, str | None]] = set()  # (file, the prefix it was renamed to)
        self.out: list[str] = []
        self.version_seen = False
        self.next_pos: tuple[int, int] | None = (0, 1)  # (file, line) the driver expects next

    def emit(self, text: str, file_no: int, line_no: int) -> None:
        if self.next_pos != (file_no, line_no):
            self.out.append(f"#line {file_no * LINE_BASE + line_no} {file_no}\n")
        self.out.append(text + "\n")
        self.next_pos = (file_no, line_no + 1)

    def expand(self, text: str, name: str, stack: tuple[str, ...], rename: str | None = None) -> None:
        file_no = len(self.files)
        self.files.append(name)
        self.included.add((name, rename))
        if rename is not None:
            stem = name.rsplit("/", 1)[-1].split(".", 1)[0]
            text = re.sub(rf"\b{re.escape(stem)}_(?=\w)", f"{rename}_", text)
        conditions: list[list[bool]] = []  # [active, else_seen] per open #ifdef

        def active() -> bool:
            return all(c[0] for c in conditions)

        for line_no, line in enumerate(text.splitlines(), start=1):
            where = f"{name}:{line_no}"
            m = _DIRECTIVE.match(line)
            directive, arg = (m.group(1), m.group(2)) if m else (None, "")
            if directive in ("ifdef", "ifndef"):
                if not arg.isidentifier():
                    raise PreprocessError(f"{where}: #{directive} needs one name, got {arg!r}")
                truth = (arg in self.defined) == (directive == "ifdef")
                conditions.append([truth, False])
                continue
            if directive == "else":
                if not conditions or conditions[-1][1]:
                    raise PreprocessError(f"{where}: #else without #ifdef")
                conditions[-1] = [not conditions[-1][0], True]
                continue
            if directive == "endif":
                if not conditions:
                    raise PreprocessError(f"{where}: #endif without #ifdef")
                conditions.pop()
                continue
            if directive in ("if", "elif"):
                raise PreprocessError(f"{where}: #{directive} is not supported; use #ifdef/#ifndef on a name")
            if not active():
                continue
            if directive == "version":
                if self.version_seen or stack or any(o.strip() for o in self.out):
                    raise PreprocessError(f"{where}: #version must be the first line of the root source")
                self.version_seen = True
                self.emit(line, file_no, line_no)
                for key, value in self.injected.items():
                    self.out.append(f"#define {key}{'' if value is None else ' ' + str(value)}\n")
                self.next_pos = None
                continue
            if directive == "include":
                inc = _INCLUDE_ARG.match(arg)
                if not inc:
                    raise PreprocessError(f'{where}: #include needs a quoted path, like #include "core/x.glsl"'
                                          ' (or "shapes/x.glsl" as NAME)')
                target, rename = inc.group(1), inc.group(2)
                if target in stack or target == name:
                    chain = " -> ".join(stack + (name, target))
                    raise PreprocessError(f"{where}: include cycle: {chain}")
                if (target, rename) in self.included:
                    continue
                try:
                    body = self.load(target)
                except FileNotFoundError:
                    raise PreprocessError(f"{where}: cannot find included file {target!r}") from None
                self.expand(body, target, stack + (name,), rename)
                continue
            if directive == "define":
                self.defined.add(arg.split("(")[0].split()[0] if arg else arg)
            elif directive == "undef":
                self.defined.discard(arg)
            self.emit(line, file_no, line_no)
        if conditions:
            raise PreprocessError(f"{name}: #ifdef without #endif at end of file")
