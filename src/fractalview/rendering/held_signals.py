"""The stop signals held off the thread that compiles a program.

Mesa's llvmpipe compiles a program with LLVM on the calling thread, and a SIGHUP, SIGTERM or SIGINT that
lands on that thread in the middle of it can crash the process (SIGSEGV: 1 stop in about 15 during a
compile, here). Blocked on that thread meanwhile, the signal goes to another thread of the process, where
Python's handler only notes it, or waits; either way the main thread raises it as ever once the compile
has returned, so a stop still unwinds and cleans up as before, a compile later.
"""

from __future__ import annotations

import contextlib
import signal
from typing import Iterator

HELD = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))


@contextlib.contextmanager
def held() -> Iterator[None]:
    if not hasattr(signal, "pthread_sigmask"):  # Windows: no signal masks, nor these signals' problem
        yield
        return
    before = signal.pthread_sigmask(signal.SIG_BLOCK, HELD)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, before)
