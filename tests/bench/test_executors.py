"""bench on Dask: a local 2-worker cluster on 127.0.0.1 gives the rows of the local executor; a worker
killed mid-run loses no task."""

from __future__ import annotations

import os

import numpy as np
import pytest

from conftest import shared_data

distributed = pytest.importorskip(
    "distributed", reason="Dask distributed is not installed (pip install 'pickplace[dask]')"
)

KEY = ("problem", "seed", "solved", "states_before", "collision_checks")


def _opts(**kw):
    from pickplace.bench.mbm import MbmBenchOptions

    base = dict(
        planners=("rrtconnect",), time_s=30.0, seed=3, simplify=False, max_problems=4, save_paths=True
    )
    return MbmBenchOptions(**(base | kw))


def test_dask_local_cluster_gives_the_local_rows():
    from pickplace.bench.mbm import run_mbm_bench

    sd = shared_data("mbm", "problems", "panda", "table_pick_panda")
    rd = shared_data("mbm", "robots")
    local = run_mbm_bench([sd], rd, _opts(jobs=1), progress=False)
    dask = run_mbm_bench([sd], rd, _opts(jobs=2, executor="dask"), progress=False)
    assert [tuple(getattr(r, k) for k in KEY) for r in dask.runs] == [
        tuple(getattr(r, k) for k in KEY) for r in local.runs
    ]
    assert len(local.runs) == 4 and all(r.solved for r in local.runs)
    for k in local.paths:
        assert np.array_equal(np.array(local.paths[k][1]), np.array(dask.paths[k][1]))


def _slow_square(x):
    import time

    time.sleep(0.2)
    return x * x, os.getpid()


# the killed worker's closed stream is reported by a Dask thread: expected here
@pytest.mark.filterwarnings("ignore::pytest.PytestUnhandledThreadExceptionWarning")
def test_a_lost_worker_loses_no_task():
    """Kill one of two workers while tasks run: every task still comes back, each exactly once."""
    import threading

    from distributed import Client, LocalCluster

    from pickplace.bench.parallel import map_tasks

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None)
    client = Client(cluster)
    try:
        victim = sorted(client.scheduler_info()["workers"])[0]

        def kill_soon():
            import time

            time.sleep(1.0)
            client.run(os._exit, 1, workers=[victim])

        threading.Thread(target=kill_soon, daemon=True).start()
        out = map_tasks(_slow_square, list(range(24)), executor="dask", address=cluster.scheduler_address)
    finally:
        client.close()
        cluster.close()
    assert [r[0] for r in out] == [x * x for x in range(24)]
    assert len({r[1] for r in out}) >= 2  # more than one worker process did the work


def test_unknown_executor_is_one_line():
    from pickplace.bench.parallel import map_tasks
    from pickplace.errors import InputError

    with pytest.raises(InputError, match="executor"):
        map_tasks(abs, [1], executor="slurm")
