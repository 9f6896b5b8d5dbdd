"""Tasks submitted a window ahead and their results handed back in order, so the client writes frames
(and encodes a video) in order while the workers render the next ones and the results of the finished
ones are fetched in the background; at most `window` results are held in memory. Each run's keys are
its own (a uuid): Dask hands back a held future for a key it knows, with that earlier run's pixels.

A task that fails on every try (Dask retries it `retries` times; a worker that dies mid-task does not
count as the task's failure, its tasks simply run again elsewhere, up to the scheduler's allowed-failures)
comes back as a Failed with its number and error; the others go on.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass
from typing import Any, Callable, Iterable, Iterator

RETRIES = 2


@dataclass(frozen=True)
class Failed:
    index: int
    error: str


def in_order(client, tasks: Iterable[tuple[int, Callable, tuple]], window: int,
             resources: dict[str, float] | None = None, retries: int = RETRIES) -> Iterator[tuple[int, Any]]:
    """(index, result or Failed) for each (index, function, args) of tasks, in their order."""
    from .cluster import distributed

    as_completed = distributed().as_completed
    pending = iter(tasks)
    futures: dict[int, Any] = {}
    order: list[int] = []
    done: dict[int, Any] = {}
    run = uuid.uuid4().hex  # a key of its own: a key held from an earlier run would hand back its result
    running = as_completed(with_results=True, raise_errors=False)  # results fetched while we write

    def submit_more() -> None:
        while len(futures) < window:
            task = next(pending, None)
            if task is None:
                return
            index, function, args = task
            future = client.submit(function, *args, key=f"fractalview-{run}-{index}",
                                   retries=retries, resources=resources, pure=False)
            futures[index] = future
            order.append(index)
            running.add(future)

    try:
        submit_more()
        while order:
            head = order[0]
            while head not in done:
                future, result = next(running)
                index = next(i for i, f in futures.items() if f is future)
                done[index] = _outcome(index, future, result)
            order.pop(0)
            futures.pop(head)
            yield head, done.pop(head)
            submit_more()
    finally:
        for future in futures.values():  # an error or a Ctrl-C here: nothing more is rendered for us
            future.cancel()


def _outcome(index: int, future, result: Any) -> Any:
    if future.status == "finished":
        return result
    error = result if isinstance(result, BaseException) else future.exception()
    if error is not None:  # the task's own error, or KilledWorker after too many dead workers
        return Failed(index, f"{type(error).__name__}: {error}".splitlines()[0][:300])
    return Failed(index, f"the task ended as {future.status}")
