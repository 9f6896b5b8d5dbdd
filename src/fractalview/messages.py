"""User-supplied text in error messages: a message is one line on a terminal, so whatever a user (or an
attacker) put into a key, a value or a file name is escaped, bounded and, for names, quoted."""

from __future__ import annotations

import math
import reprlib
from typing import Any

NAME_WIDTH = 60  # characters of a user-supplied name that a message shows; real keys are far shorter


class _BoundedRepr(reprlib.Repr):
    """repr() for messages: reprlib cuts long strings before repr-ing them and stops at a nesting depth
    (the builtin repr of a deeply nested list recurses until RecursionError); a huge integer is
    described, since printing its digits is slow, long, and past 4300 digits refused by int.__repr__."""

    def __init__(self) -> None:
        super().__init__()
        self.maxlevel, self.maxlist, self.maxtuple, self.maxdict, self.maxset = 3, 4, 4, 3, 3

    def repr_int(self, x: int, level: int) -> str:
        if x.bit_length() <= 100:
            return repr(x)
        return f"an integer of about {int(x.bit_length() * math.log10(2)) + 1} digits"


_BOUNDED = _BoundedRepr()


def _printable(text: str) -> str:
    """Control and other unprintable characters escaped as repr escapes them, so a message stays one line
    and nothing a user typed reaches the terminal as an escape sequence."""
    return text if text.isprintable() else "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def shown_value(value: Any) -> str:
    """A user-supplied value for a message: bounded, one line, at most 40 characters."""
    text = _printable(_BOUNDED.repr(value))
    return text if len(text) < 40 else text[:37] + "..."


def shown_name(name: Any) -> str:
    """A user-supplied name (a key, a section, a fractal, effect or formula name) for a message: quoted,
    with control characters escaped as repr escapes them (a newline in a key cannot forge a second line,
    nor an escape sequence reach the terminal), and cut to about NAME_WIDTH characters (a 50 MB key is
    not echoed). Names that are ours (the known ones a message lists) are shown plain."""
    if not isinstance(name, str):
        return shown_value(name)
    head = str.__getitem__(name, slice(0, NAME_WIDTH))
    while len(repr(head)) > NAME_WIDTH + 2:  # escaping widens it: "\x00" is four characters
        head = head[:-1]
    return repr(head) + ("..." if len(head) < len(name) else "")


def shown_source(source: Any) -> str:
    """The file (or "<edit>") that starts a message: as given, unless a hostile file name would break
    the message's one line or fill the screen."""
    text = str(source)
    return text if text.isprintable() and len(text) <= 300 else shown_name(text)
