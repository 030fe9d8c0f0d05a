"""Summarize a bench runs.csv (or an interrupted run's OUT.partial.csv) as the Markdown table.

Usage: python scripts/bench_summarize.py RUNS.csv [--mbm]
A complete run writes summary.md itself; this is for partial CSVs and for re-reading old runs.
"""

import argparse

from pickplace.bench import MbmRun, QueryRun, read_runs_csv
from pickplace.bench.summary import (
    interpret_planners,
    mbm_table_md,
    planners_table_md,
    summarize_mbm,
    summarize_planners,
)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("--mbm", action="store_true", help="a bench mbm CSV (default: detect from the header)")
    a = ap.parse_args()
    with open(a.csv, encoding="utf-8") as f:
        header = f.readline()
    if a.mbm or header.startswith("set,"):
        runs = read_runs_csv(a.csv, MbmRun)
        print(f"{len(runs)} rows, {len({(r.set, r.problem) for r in runs})} problems\n")
        print(mbm_table_md(summarize_mbm(runs)))
    else:
        runs = read_runs_csv(a.csv, QueryRun)
        s = summarize_planners(runs)
        print(planners_table_md(s))
        print("\n" + "\n".join(interpret_planners(s)))


if __name__ == "__main__":
    main()
