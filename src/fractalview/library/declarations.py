"""Parameters are declared once, in the GLSL that uses them; this module reads those declarations.

    uniform float mandelbulb_power; // @param min=2 max=16 default=8 group=Shape "Exponent n"
    uniform vec3 menger_rotation;   // @param min=-180 max=180 default=0,0,0 unit=degrees "Turn per iteration"
    // @option normals choices=tetra|central default=tetra "Normal estimator"
    // @fractal "Power-n Mandelbulb"            (a file's header; @effect, @section, @shape, @operator,
                                                @deform, @domain and @light likewise)

A @param is a uniform named PREFIX_KEY, where PREFIX is the file's unit (its stem, or a section's name) and
KEY is the name a scene file uses. An @option is a compile-time choice: it becomes a #define
PREFIX_KEY_CHOICE (upper case) and so selects code without a uniform. Types: float, int, bool, vec3,
and int with choices= (an enumeration the scene spells by name). unit= says what a number measures
(UNITS: degrees), so the panel can give an angle a fine drag rather than a slider over its whole range.
"""

from __future__ import annotations

import math
import re
import shlex
import sys
from dataclasses import dataclass, field
from typing import Any

from ..messages import shown_value

_PARAM = re.compile(r"^\s*uniform\s+(float|int|bool|vec3)\s+(\w+)\s*;\s*//\s*@param\b(.*)$")
_OPTION = re.compile(r"^\s*//\s*@option\s+(\w+)\b(.*)$")
_HEADER = re.compile(r"^\s*//\s*@(fractal|effect|section|shape|operator|deform|domain|light)\b(.*)$")
_FLOAT_MAX = sys.float_info.max
UNITS = ("degrees",)  # what unit= may say


class DeclarationError(Exception):
    """A malformed @param/@option/@header line in a shader file."""


class ValueProblem(ValueError):
    """A value that does not fit its declaration; the message says why, without naming the key."""


@dataclass(frozen=True)
class Param:
    key: str
    type: str  # float | int | bool | vec3 | choice
    default: Any
    min: float | None = None
    max: float | None = None
    choices: tuple[str, ...] = ()
    group: str = ""
    help: str = ""
    uniform: str | None = None  # None for an @option (a #define) or a renderer setting
    define_prefix: str | None = None  # for @option: NAME_ in #define NAME_CHOICE
    unit: str = ""  # one of UNITS, or "" (a plain number)

    def check(self, value: Any) -> Any:
        """Return the value in canonical form (float, int, bool, tuple of 3 floats, str) or raise ValueProblem."""
        if self.type == "bool":
            if not isinstance(value, bool):
                raise ValueProblem(f"expected true or false, got {shown_value(value)}")
            return value
        if self.choices:
            if not isinstance(value, str) or value not in self.choices:
                raise ValueProblem(f"expected one of {', '.join(self.choices)}, got {shown_value(value)}")
            return value
        if self.type == "vec3":
            if not isinstance(value, (list, tuple)) or len(value) != 3:
                raise ValueProblem(f"expected a list of 3 numbers, got {shown_value(value)}")
            return tuple(self._number(v, float) for v in value)
        if self.type == "int":
            return self._number(value, int)
        return self._number(value, float)

    def _number(self, value: Any, kind: type) -> Any:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueProblem(f"expected a number, got {shown_value(value)}")
        if isinstance(value, int) and abs(value) > _FLOAT_MAX:  # math.isfinite would raise OverflowError
            raise ValueProblem(f"out of range: {shown_value(value)} is beyond any float (about 1.8e308)")
        if kind is int and isinstance(value, float):
            if not value.is_integer():
                raise ValueProblem(f"expected a whole number, got {shown_value(value)}")
        if not math.isfinite(value):
            raise ValueProblem(f"expected a finite number, got {shown_value(value)}")
        value = kind(value)
        if self.min is not None and value < self.min:
            raise ValueProblem(f"{shown_value(value)} is below the minimum {_fmt(self.min)}")
        if self.max is not None and value > self.max:
            raise ValueProblem(f"{shown_value(value)} is above the maximum {_fmt(self.max)}")
        return value

    def uniform_value(self, value: Any) -> Any:
        """What to hand moderngl for this value."""
        if self.choices:
            return self.choices.index(value)
        return value

    def describe_range(self) -> str:
        if self.choices:
            return "|".join(self.choices)
        if self.type == "bool":
            return "true|false"
        if self.min is None and self.max is None:
            return "any"
        return f"{_fmt(self.min) if self.min is not None else '-inf'}..{_fmt(self.max) if self.max is not None else 'inf'}"


@dataclass(frozen=True)
class Unit:
    """One declaring file: a fractal, an effect or an engine section."""

    kind: str
    name: str
    path: str  # relative to the shaders folder, as #include spells it
    help: str = ""
    attrs: dict[str, str] = field(default_factory=dict)
    params: tuple[Param, ...] = ()

    def param(self, key: str) -> Param | None:
        return next((p for p in self.params if p.key == key), None)

    def defaults(self) -> dict[str, Any]:
        return {p.key: p.default for p in self.params}


def parse_unit(text: str, kind: str, name: str, path: str) -> Unit:
    """Read the header, @params and @options of one file whose uniforms are prefixed `name_`."""
    help_text, attrs, params = "", {}, []
    prefix = name + "_"
    shown = path if path.startswith(("/", "<")) else f"shaders/{path}"  # a user's file by its own path
    for line_no, line in enumerate(text.splitlines(), start=1):
        where = f"{shown}:{line_no}"
        if m := _HEADER.match(line):
            if m.group(1) == kind:
                attrs, help_text = _attributes(m.group(2), where)
        elif m := _PARAM.match(line):
            glsl_type, uniform, rest = m.groups()
            if not uniform.startswith(prefix):
                raise DeclarationError(f"{where}: uniform {uniform} must be named {prefix}<key>")
            params.append(_param(uniform[len(prefix):], glsl_type, rest, where, uniform=uniform))
        elif m := _OPTION.match(line):
            key, rest = m.groups()
            params.append(_param(key, "choice", rest, where, define_prefix=f"{prefix}{key}_".upper()))
        elif "@param" in line or "@option" in line:
            raise DeclarationError(f"{where}: cannot read this declaration: {line.strip()}")
    keys = [p.key for p in params]
    if len(set(keys)) != len(keys):
        raise DeclarationError(f"{shown}: a parameter is declared twice: {keys}")
    return Unit(kind, name, path, help_text, attrs, tuple(params))


def _attributes(rest: str, where: str) -> tuple[dict[str, str], str]:
    try:
        words = shlex.split(rest, comments=False, posix=True)
    except ValueError as exc:
        raise DeclarationError(f"{where}: {exc}") from None
    attrs, help_words = {}, []
    for word in words:
        if "=" in word and not help_words and " " not in word:
            k, v = word.split("=", 1)
            attrs[k] = v
        else:
            help_words.append(word)
    return attrs, " ".join(help_words)


def _param(key: str, glsl_type: str, rest: str, where: str, **kw: Any) -> Param:
    attrs, help_text = _attributes(rest, where)
    unknown = set(attrs) - {"min", "max", "default", "group", "choices", "unit"}
    if unknown:
        raise DeclarationError(f"{where}: unknown attribute(s) {sorted(unknown)}")
    if "default" not in attrs:
        raise DeclarationError(f"{where}: {key} has no default=")
    choices = tuple(attrs["choices"].split("|")) if "choices" in attrs else ()
    unit = attrs.get("unit", "")
    if unit and (unit not in UNITS or glsl_type not in ("float", "vec3")):
        raise DeclarationError(f"{where}: unit={unit}: a float or vec3 may say unit={'|'.join(UNITS)}")
    if glsl_type == "choice" and not choices:
        raise DeclarationError(f"{where}: @option {key} needs choices=a|b")
    if choices and glsl_type not in ("int", "choice"):
        raise DeclarationError(f"{where}: choices= needs an int uniform")
    try:
        lo = float(attrs["min"]) if "min" in attrs else None
        hi = float(attrs["max"]) if "max" in attrs else None
    except ValueError:
        raise DeclarationError(f"{where}: min/max must be numbers") from None
    ptype = "choice" if choices else glsl_type
    probe = Param(key, ptype, None, lo, hi, choices)
    try:
        default = probe.check(_literal(attrs["default"], ptype))
    except (ValueProblem, ValueError) as exc:
        raise DeclarationError(f"{where}: default of {key}: {exc}") from None
    return Param(key, ptype, default, lo, hi, choices, attrs.get("group", ""), help_text, unit=unit, **kw)


def _literal(text: str, ptype: str) -> Any:
    if ptype == "choice":
        return text
    if ptype == "bool":
        return {"true": True, "false": False}.get(text, text)
    if ptype == "vec3":
        return [float(v) for v in text.split(",")]
    return int(text) if ptype == "int" else float(text)


def _fmt(x: float | None) -> str:
    return "" if x is None else (str(int(x)) if float(x).is_integer() and abs(x) < 1e15 else repr(x))
