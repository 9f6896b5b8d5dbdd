"""A Dask client for the farm: on a local cluster of N worker processes started here (the default), or
on a cluster already running (--scheduler tcp://HOST:PORT), whose workers were started elsewhere with
`dask worker tcp://HOST:PORT --nthreads 1` (and `--resources GPU=1` on a machine with a GPU).

Local workers are processes with one thread each: each keeps its own renderer and GL context, and on
this machine's llvmpipe each already spreads a draw over every core. A worker that declares a GPU
resource gets tasks that ask for one GPU each, so a GPU renders one frame at a time (task_resources).
"""

from __future__ import annotations

import contextlib
import logging
import warnings
from typing import Iterator

from ..files import OutputError
from ..messages import shown_value

MAX_WORKERS = 256
CONNECT_TIMEOUT_S = 10  # seconds: Dask retries a refused connection until then (a scheduler may be starting)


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
def client(workers: int | None = None, scheduler: str | None = None) -> Iterator:
    """A Client: on the cluster at `scheduler`, else on a local cluster of `workers` processes, both
    closed on the way out (a Ctrl-C included: its tasks are cancelled, its worker processes ended)."""
    dask = distributed()
    logging.getLogger("distributed").setLevel(logging.ERROR)  # its warnings are for the cluster's admin
    if scheduler is not None:
        try:
            made = dask.Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError, ValueError) as exc:
            raise FarmError(f"--scheduler {shown_value(scheduler)}: cannot connect: {exc}") from None
        with made:
            yield made
        return
    if not isinstance(workers, int) or not 1 <= workers <= MAX_WORKERS:
        raise FarmError(f"--workers: expected 1 to {MAX_WORKERS} worker processes, got {shown_value(workers)}")
    with warnings.catch_warnings():  # its HTTP server moves on from a port in use: nothing to tell the user
        warnings.filterwarnings("ignore", message="Port .* is already in use")
        cluster = dask.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                    dashboard_address=None, silence_logs=logging.CRITICAL)  # we report failures
    try:
        with dask.Client(cluster) as made:
            yield made
    finally:
        logging.getLogger("distributed").setLevel(logging.CRITICAL)  # a Ctrl-C's shutdown: ours to report
        with contextlib.suppress(Exception):
            cluster.close()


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
