"""A stop signal that reaches the thread compiling a program waits until the compile has returned
(rendering/held_signals.py: llvmpipe crashed when one landed mid-compile), then unwinds as ever."""

import signal
import threading

import pytest

from fractalview.rendering import held_signals


@pytest.mark.parametrize("name", ["SIGINT", "SIGTERM", "SIGHUP"])
def test_a_stop_sent_to_the_compiling_thread_is_raised_once_the_block_ends(name):
    signum = getattr(signal, name)
    raised = type("Raised", (Exception,), {})

    def handler(number, frame):
        raise raised(number)

    previous = signal.signal(signum, handler)
    reached = []
    try:
        with pytest.raises(raised):
            with held_signals.held():
                signal.pthread_kill(threading.get_ident(), signum)  # to this thread: pending while held
                reached.append(signum in signal.pthread_sigmask(signal.SIG_BLOCK, []))
    finally:
        signal.signal(signum, previous)
    assert reached == [True]  # the block ran to its end with the signal held
    assert signum not in signal.pthread_sigmask(signal.SIG_BLOCK, [])  # and the mask is as it was
