"""Undo and redo over whole Scenes (a Scene is immutable, so a history is a list of them).

Edits arrive continuously (a slider drag, a flight), so the app does not push every frame: it calls
`settle` each frame and an edit becomes one step of history once the scene has stopped changing and
nothing is being held (no key, no drag). A gesture is one step from press to release, whatever pauses
it has in the middle: nothing is pushed while something is held. What changed before a gesture starts
is a step of its own (a key set with I, then at once a flight), or undoing the gesture would take both.
"""

from __future__ import annotations

from typing import Generic, TypeVar

T = TypeVar("T")


class UndoStack(Generic[T]):
    def __init__(self, initial: T, limit: int = 500):
        self._past: list[T] = []
        self._future: list[T] = []
        self.current = initial
        self.limit = limit
        self._pending: T | None = None
        self._pending_since = 0.0
        self._busy = False  # whether a gesture was going on at the last settle

    def push(self, state: T) -> bool:
        """Record a new state (a no-op if it equals the current one); clears what redo had."""
        self._pending = None
        if state == self.current:
            return False
        self._past.append(self.current)
        del self._past[:-self.limit]
        self._future.clear()
        self.current = state
        return True

    def settle(self, state: T, now: float, busy: bool, quiet_s: float = 0.3) -> bool:
        """Push `state` once it has stayed the same for `quiet_s` with nothing held. True if pushed."""
        starting, self._busy = busy and not self._busy, busy
        if starting and self._pending is not None:
            self.push(self._pending)  # what came before the gesture is a step of its own
        if state == self.current:
            self._pending = None
            return False
        if self._pending is None or state != self._pending:
            self._pending, self._pending_since = state, now
            return False
        if busy or now - self._pending_since < quiet_s:
            return False
        return self.push(state)

    def undo(self, live: T | None = None) -> T | None:
        """The state before the current one (None if there is none). `live`, an edit in progress
        that was not pushed yet, is pushed first so that undo returns to where it started."""
        if live is not None:
            self.push(live)
        if not self._past:
            return None
        self._future.append(self.current)
        self.current = self._past.pop()
        return self.current

    def redo(self) -> T | None:
        self._pending = None
        if not self._future:
            return None
        self._past.append(self.current)
        self.current = self._future.pop()
        return self.current

    def __len__(self) -> int:
        return len(self._past) + 1 + len(self._future)
