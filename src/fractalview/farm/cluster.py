"""A Dask client for the farm: on a local cluster of N worker processes started here (the default), or
on a cluster already running (--scheduler tcp://HOST:PORT), whose workers were started elsewhere with
`dask worker tcp://HOST:PORT --nthreads 1` (and `--resources GPU=1` on a machine with a GPU).

Local workers are processes with one thread each: each keeps its own renderer and GL context, and on
this machine's llvmpipe each already spreads a draw over every core. A worker that declares a GPU
resource gets tasks that ask for one GPU each, so a GPU renders one frame at a time (task_resources).

Local workers share this machine's GPU (or its software renderer) with each other and the client, so
they are slower than rendering in this process (docs/farm.md): `fractalview render` and `animate` say
so once (LOCAL_NOTE). A terminal's Ctrl-C goes to every process of the job, the local workers included,
where Dask would print a traceback each: they start with SIGINT blocked, and the client alone answers
it (its tasks cancelled, the cluster closed, then one line).
"""

from __future__ import annotations

import contextlib
import logging
import signal
import threading
import warnings
from typing import Callable, Iterator

from ..formats.files import OutputError
from ..messages import shown_value

MAX_WORKERS = 256
CONNECT_TIMEOUT_S = 10  # seconds: Dask retries a refused connection until then (a scheduler may be starting)
LOCAL_NOTE = ("fractalview: note: local workers share this machine's GPU (or its software renderer): rendering in "
              "this process (without --workers) is likely faster; the farm pays where it adds machines (--scheduler, "
              "docs/farm.md)")


class FarmError(OutputError):
    """The farm could not be had (no Dask, no scheduler at that address): one line, exit 2."""


def distributed():
    try:
        import distributed
    except ImportError:
        raise FarmError("--workers and --scheduler need Dask distributed: pip install 'fractalview[farm]' "
                        "(make test installs it)") from None
    return distributed


@contextlib.contextmanager
def client(workers: int | None = None, scheduler: str | None = None,
           tell: Callable[[str], None] | None = None) -> Iterator:
    """A Client: on the cluster at `scheduler`, else on a local cluster of `workers` processes, both
    closed on the way out (a Ctrl-C included: its tasks are cancelled, its worker processes ended).
    tell(line): what the user is told, if given: once that local workers share this machine, and how a
    run that a Ctrl-C or SIGTERM stopped left the farm."""
    dask = distributed()
    logging.getLogger("distributed").setLevel(logging.ERROR)  # its warnings are for the cluster's admin
    if scheduler is not None:
        try:
            made = dask.Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError, ValueError) as exc:
            raise FarmError(f"--scheduler {shown_value(scheduler)}: cannot connect: {exc}") from None
        with _told_when_stopped(tell, f"this run's tasks on {scheduler} are cancelled (its workers go on)"):
            with made:
                yield made
        return
    if not isinstance(workers, int) or not 1 <= workers <= MAX_WORKERS:
        raise FarmError(f"--workers: expected 1 to {MAX_WORKERS} worker processes, got {shown_value(workers)}")
    cluster = None
    with _told_when_stopped(tell, f"the farm's tasks are cancelled and its {_local_workers(workers)} stopped"):
        try:
            with warnings.catch_warnings(), _sigint_blocked():
                warnings.filterwarnings("ignore", message="Port .* is already in use")  # nothing to tell the user
                cluster = dask.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                            dashboard_address=None, silence_logs=logging.CRITICAL)  # we report failures
            if tell:
                tell(LOCAL_NOTE)
            with dask.Client(cluster) as made:
                yield made
        finally:
            logging.getLogger("distributed").setLevel(logging.CRITICAL)  # a Ctrl-C's shutdown: ours to report
            if cluster is not None:
                with _sigint_ignored(), contextlib.suppress(Exception):  # a second Ctrl-C: still closed
                    cluster.close()


def _local_workers(count: int) -> str:
    return "1 local worker" if count == 1 else f"{count} local workers"


@contextlib.contextmanager
def _sigint_blocked() -> Iterator[None]:
    """SIGINT blocked on this thread meanwhile: the threads started meanwhile (Dask's event loop) block
    it too, and so do the worker processes they start, now or later (one restarted), as a blocked signal
    stays blocked through fork and exec. A Ctrl-C pressed meanwhile is raised on the way out."""
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "pthread_sigmask"):
        yield  # Windows; or called off the main thread, whose signals are not ours
        return
    from multiprocessing import resource_tracker

    # multiprocessing starts its resource tracker with the first process it starts, and then unblocks
    # SIGINT on the thread that started it (Dask's loop): started here first, it leaves that thread alone
    resource_tracker.ensure_running()
    before = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, before)


@contextlib.contextmanager
def _sigint_ignored() -> Iterator[None]:
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    before = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, before)


@contextlib.contextmanager
def _told_when_stopped(tell: Callable[[str], None] | None, what: str) -> Iterator[None]:
    """tell(one line) after the farm's shutdown, when a Ctrl-C or a stop signal (the command line's
    Stopped: a SystemExit of 128 + the signal) ends the run."""
    try:
        yield
    except KeyboardInterrupt:
        _tell_quietly(tell, f"fractalview: interrupted: {what}")
        raise
    except SystemExit as exc:
        if isinstance(exc.code, int) and exc.code > 128:
            try:
                name = signal.Signals(exc.code - 128).name
            except ValueError:
                name = f"signal {exc.code - 128}"
            _tell_quietly(tell, f"fractalview: stopped by {name}: {what}")
        raise


def _tell_quietly(tell: Callable[[str], None] | None, line: str) -> None:
    if tell:
        with contextlib.suppress(OSError):  # a terminal gone (SIGHUP): the exit status says it
            tell(line)


def task_resources(client) -> dict[str, float] | None:
    """{"GPU": 1} when any worker declares a GPU resource (then each task holds one), else None."""
    workers = client.scheduler_info().get("workers", {})
    if any("GPU" in (info.get("resources") or {}) for info in workers.values()):
        return {"GPU": 1}
    return None


def worker_count(client) -> int:
    return len(client.scheduler_info().get("workers", {}))


def window(client) -> int:
    """Tasks to keep in flight: two per worker keeps each busy while its last result travels, and the
    client holds a few results, not the whole job."""
    return 2 * max(1, worker_count(client)) + 2
