"""Tasks submitted a window ahead and their results handed back in order, so the client writes frames
(and encodes a video) in order while the workers render the next ones, and holds at most `window`
results in memory.

A task that fails on every try (Dask retries it `retries` times; a worker that dies mid-task does not
count as the task's failure, its tasks simply run again elsewhere, up to the scheduler's allowed-failures)
comes back as a Failed with its number and error; the others go on.
"""

from __future__ import annotations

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
    running = as_completed()

    def submit_more() -> None:
        while len(futures) < window:
            task = next(pending, None)
            if task is None:
                return
            index, function, args = task
            future = client.submit(function, *args, key=f"fractalview-{index}-{id(order)}",
                                   retries=retries, resources=resources, pure=False)
            futures[index] = future
            order.append(index)
            running.add(future)

    try:
        submit_more()
        while order:
            head = order[0]
            while head not in done:
                future = next(running)
                index = next(i for i, f in futures.items() if f is future)
                done[index] = _outcome(index, future)
            order.pop(0)
            futures.pop(head)
            yield head, done.pop(head)
            submit_more()
    finally:
        for future in futures.values():  # an error or a Ctrl-C here: nothing more is rendered for us
            future.cancel()


def _outcome(index: int, future) -> Any:
    if future.status == "finished":
        return future.result()
    try:
        future.result()
    except Exception as exc:  # the task's own error, or KilledWorker after too many dead workers
        return Failed(index, f"{type(exc).__name__}: {exc}".splitlines()[0][:300])
    return Failed(index, f"the task ended as {future.status}")
