"""Tables of values checked against declared parameters: what every part of a scene file is made of.

A problem is a SceneError in one line naming the source, the table and the key; a checked table is kept
as a ReadOnly mapping, so that a value, once validated, cannot change behind the validation's back.
"""

from __future__ import annotations

from typing import Any, Iterator, Mapping

from ..library.declarations import Param, ValueProblem
from ..messages import shown_name, shown_value


class SceneError(Exception):
    """A scene that cannot be used, said in one line that names the file and the key."""


class ReadOnly(Mapping):
    """A dict that cannot be changed: a Scene's tables. Not types.MappingProxyType, which cannot be
    pickled (scenes travel to worker processes); equal to a plain dict with the same items."""

    __slots__ = ("_data",)

    def __init__(self, data: Mapping[str, Any] = ()) -> None:
        object.__setattr__(self, "_data", dict(data))  # a copy: the caller's dict cannot reach in later

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __getitem__(self, key: str) -> Any:
        return self._data[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._data)

    def __len__(self) -> int:
        return len(self._data)

    def __contains__(self, key: object) -> bool:
        return key in self._data

    def __eq__(self, other: object) -> bool:
        if isinstance(other, ReadOnly):
            other = other._data
        return self._data == other if isinstance(other, Mapping) else NotImplemented

    def __hash__(self) -> int:  # values are canonical (numbers, strings, tuples, ReadOnly): hashable
        return hash(frozenset(self._data.items()))

    def __reduce__(self) -> tuple:
        return ReadOnly, (self._data,)

    def __repr__(self) -> str:
        return f"ReadOnly({self._data!r})"


def table(data: Mapping[str, Any], section: str, params: tuple[Param, ...], source: str) -> dict[str, Any]:
    given = data.get(section, {})
    if not isinstance(given, Mapping):
        raise SceneError(f"{source}: [{section}]: expected a table, got {shown_value(given)}")
    no_unknown(given, tuple(p.key for p in params), source, section)
    return {p.key: check(p, given[p.key], source, section, p.key) if p.key in given else p.default
            for p in params}


def check(param: Param, value: Any, source: str, section: str, key: str) -> Any:
    try:
        return param.check(value)
    except ValueProblem as exc:
        raise SceneError(f"{source}: [{section}] {key}: {exc}") from None


def no_unknown(given: Mapping[str, Any], known: tuple[str, ...], source: str, section: str) -> None:
    for key in given:
        if key not in known:
            where = f"[{section}] {shown_name(key)}" if section else shown_name(key)
            raise SceneError(f"{source}: {where}: unknown key (known: {', '.join(known)})")
