"""Overhead per task of the benchmark executors: a no-op task through ``map_tasks`` with the local
2-process pool and with a local 2-worker Dask cluster (start-up included; run two sizes and take the
difference for the marginal cost per task).

    python scripts/bench_executors.py 100
    python scripts/bench_executors.py 400
"""

import statistics
import sys
import time

from pickplace.bench.parallel import map_tasks


def noop(x):
    return x


def run(executor: str, n: int) -> float:
    t = time.perf_counter()
    out = map_tasks(noop, list(range(n)), jobs=2, executor=executor, progress=False)
    assert out == list(range(n))
    return time.perf_counter() - t


if __name__ == "__main__":
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 400
    res: dict[str, list[float]] = {"local": [], "dask": []}
    for _ in range(3):  # interleaved
        for ex in res:
            res[ex].append(run(ex, n))
    for ex, ts in res.items():
        med = statistics.median(ts)
        runs = [round(t, 2) for t in ts]
        print(f"{ex}: {n} tasks, median {med:.2f} s, {1000 * med / n:.2f} ms/task (runs {runs})")
