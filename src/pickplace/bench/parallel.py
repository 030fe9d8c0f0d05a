"""Running benchmark tasks in parallel processes, with seeds that do not depend on the job count.

Each task carries its own seed, derived from ``(seed, task index)`` by :func:`task_seed`, and each
worker process builds its own planning context once (:func:`map_tasks`'s ``init``), so a run gives
the same task results with ``--jobs 1`` and ``--jobs N`` wherever the planner itself is deterministic
for a fixed seed (timing-limited planners are not: a PRM built for a fixed time gets more milestones on
an idle machine).
"""

from __future__ import annotations

import multiprocessing as mp
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

__all__ = ["task_seed", "map_tasks", "worker_state", "EXECUTORS"]

EXECUTORS = ("local", "dask")
"""Where ``map_tasks`` runs: this machine's process pool, or a Dask distributed cluster."""

_STATE: dict[str, Any] = {}


def task_seed(seed: int, *index: int) -> int:
    """A 31-bit, non-zero seed for task ``index`` of a benchmark seeded with ``seed``.

    OMPL's seed must be a non-zero unsigned 32-bit value; numpy's ``SeedSequence`` mixes the entropy
    so that neighbouring indices give unrelated streams.
    """
    s = int(np.random.SeedSequence([int(seed), *map(int, index)]).generate_state(1, np.uint32)[0])
    return (s & 0x7FFFFFFF) or 1


def worker_state() -> dict[str, Any]:
    """The per-process state that ``init`` filled (e.g. a loaded workcell)."""
    return _STATE


def _init(init: Callable[..., dict[str, Any]] | None, args: tuple) -> None:
    _STATE.clear()
    if init is not None:
        _STATE.update(init(*args))


class _Guarded:
    """``fn`` whose exceptions become results: ``on_error(task, exception)`` runs in the worker, so one
    bad task is reported in its own result and the map goes on (KeyboardInterrupt still stops it).
    """

    def __init__(self, fn: Callable[[Any], Any], on_error: Callable[[Any, Exception], Any]) -> None:
        self.fn, self.on_error = fn, on_error

    def __call__(self, task: Any) -> Any:
        try:
            return self.fn(task)
        except Exception as e:
            return self.on_error(task, e)


def _call(payload: tuple[Callable[[Any], Any], int, Any]) -> tuple[int, Any]:
    fn, i, task = payload
    return i, fn(task)


def _cluster_call(
    fn: Callable[[Any], Any], init: Callable[..., dict[str, Any]] | None, init_args: tuple, task: Any
):
    """One task on a cluster worker: the worker's state is built on its first task (and again only
    when another benchmark's ``init`` comes along), then reused, as the local pool's initializer does.
    """
    key = (getattr(init, "__module__", None), getattr(init, "__qualname__", None), repr(init_args))
    if _STATE.get("__init_key__") != key:
        _init(init, init_args)
        _STATE["__init_key__"] = key
    return fn(task)


def _dask_client(jobs: int, address: str | None):
    """A Dask client: to the scheduler at ``address``, or to a local cluster of ``jobs`` worker
    processes on 127.0.0.1 (started here, closed with the client).
    """
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        from pickplace.errors import InputError

        raise InputError("`executor` dask needs Dask distributed: pip install 'pickplace[dask]'") from None
    if address:
        return Client(address, timeout="30s"), None
    cluster = LocalCluster(
        n_workers=max(1, jobs), threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    )
    return Client(cluster), cluster


def _run_on_dask(fn, tasks, jobs, init, init_args, address, finished) -> None:
    from distributed import as_completed

    client, cluster = _dask_client(jobs, address)
    try:
        futures = client.map(
            _cluster_call,
            [fn] * len(tasks),
            [init] * len(tasks),
            [init_args] * len(tasks),
            list(tasks),
            pure=False,
        )
        index = {f.key: i for i, f in enumerate(futures)}
        for fut, r in as_completed(futures, with_results=True):
            finished(index[fut.key], r)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def map_tasks(
    fn: Callable[[Any], Any],
    tasks: Sequence[Any],
    jobs: int = 1,
    init: Callable[..., dict[str, Any]] | None = None,
    init_args: tuple = (),
    desc: str = "bench",
    progress: bool | None = None,
    on_result: Callable[[int, Any], None] | None = None,
    executor: str = "local",
    address: str | None = None,
    on_error: Callable[[Any, Exception], Any] | None = None,
) -> list[Any]:
    """``[fn(t) for t in tasks]``, in ``jobs`` processes or on a Dask cluster, results in task order.

    Parameters
    ----------
    fn : callable
        A module-level function (it is pickled by reference); it reads what ``init`` built through
        :func:`worker_state`.
    init : callable, optional
        Builds the per-process state (returns a dict); run once per worker (once in-process for
        ``jobs == 1``), so heavy objects (Pinocchio models, OMPL spaces) are never pickled.
    progress : bool or None
        A tqdm progress bar on stderr; ``None`` shows it only on a terminal, after 2 s (elsewhere,
        e.g. under nohup, a plain progress line every 60 s).
    on_result : callable, optional
        Called as ``on_result(index, result)`` in the parent as each task finishes (e.g. to append
        to a partial CSV that survives an interrupted run).
    executor : str
        ``"local"`` (this machine: in-process for ``jobs == 1``, else a spawn pool) or ``"dask"``: the
        tasks go to the Dask scheduler at ``address``, or, without one, to a local cluster of ``jobs``
        worker processes on 127.0.0.1 started and stopped here. Each worker builds ``init``'s state on
        its first task and reuses it; a task of a lost worker is run again elsewhere (Dask's
        rescheduling); every task carries its own seed, so the results equal the local executor's
        wherever the planner is deterministic.
    address : str, optional
        The scheduler of an existing Dask cluster (``tcp://host:8786``), with ``executor="dask"``.
    on_error : callable, optional
        A module-level function: an exception of ``fn(task)`` becomes the result
        ``on_error(task, exception)``, made in the worker (a bad task among thousands is reported in
        its result, never the end of the map). Without it the exception ends the map.
    """
    if executor not in EXECUTORS:
        from pickplace.errors import InputError

        raise InputError(f"`executor`: unknown executor '{executor}' (one of {', '.join(EXECUTORS)})")
    from tqdm import tqdm

    if on_error is not None:
        fn = _Guarded(fn, on_error)

    bar = tqdm(
        total=len(tasks),
        desc=desc,
        file=sys.stderr,
        delay=2.0,
        unit="task",
        disable=(None if progress is None else not progress),
        leave=False,
    )
    out: list[Any] = [None] * len(tasks)
    t_start = last = time.monotonic()
    done = 0

    def finished(i: int, r: Any) -> None:
        nonlocal last, done
        out[i] = r
        done += 1
        bar.update(1)
        if on_result is not None:
            on_result(i, r)
        now = time.monotonic()
        if bar.disable and progress is None and now - last >= 60.0:
            last = now
            print(f"{desc}: {done}/{len(tasks)} tasks, {now - t_start:.0f} s", file=sys.stderr, flush=True)

    try:
        if executor == "dask":
            _run_on_dask(fn, tasks, jobs, init, init_args, address, finished)
        elif jobs <= 1 or len(tasks) <= 1:
            _init(init, init_args)
            for i, t in enumerate(tasks):
                finished(i, fn(t))
        else:
            # spawn, not fork: OMPL and Pinocchio hold threads and native state that fork may not copy
            ctx = mp.get_context("spawn")
            with ctx.Pool(min(jobs, len(tasks)), initializer=_init, initargs=(init, init_args)) as pool:
                for i, r in pool.imap_unordered(_call, [(fn, i, t) for i, t in enumerate(tasks)]):
                    finished(i, r)
    finally:
        bar.close()
    return out
