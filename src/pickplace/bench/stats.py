"""Summary statistics of benchmark runs: median, quartiles, IQR, p95, rates.

Percentiles use numpy's default (linear interpolation between order statistics, type 7 of
Hyndman & Fan), so the numbers match ``numpy.percentile``, pandas and R's default ``quantile``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

__all__ = ["Stats", "describe", "percent", "fmt_num"]


@dataclass(frozen=True)
class Stats:
    """Order statistics of one sample (NaN everywhere when the sample is empty)."""

    n: int
    median: float
    q25: float
    q75: float
    iqr: float
    p95: float
    mean: float
    min: float
    max: float

    def to_dict(self) -> dict[str, Any]:
        """The statistics as a plain dict."""
        return asdict(self)


def describe(values: Iterable[float]) -> Stats:
    """Median, quartiles, IQR (= q75 - q25), 95th percentile, mean, min and max of finite values.

    Parameters
    ----------
    values : iterable of float
        NaN and infinite values are dropped (they mark "not measured", e.g. no path).
    """
    a = np.asarray([float(v) for v in values], dtype=np.float64)
    a = a[np.isfinite(a)]
    if a.size == 0:
        nan = math.nan
        return Stats(0, nan, nan, nan, nan, nan, nan, nan, nan)
    q25, med, q75, p95 = np.percentile(a, [25, 50, 75, 95])
    return Stats(
        int(a.size),
        float(med),
        float(q25),
        float(q75),
        float(q75 - q25),
        float(p95),
        float(a.mean()),
        float(a.min()),
        float(a.max()),
    )


def percent(flags: Iterable[bool]) -> float:
    """Percentage of true values (NaN for an empty sample)."""
    f = [bool(x) for x in flags]
    return 100.0 * sum(f) / len(f) if f else math.nan


def fmt_num(x: float, digits: int = 3) -> str:
    """A number for a Markdown table: ``digits`` significant digits, ``-`` for NaN."""
    if x is None or not math.isfinite(x):
        return "-"
    if x == 0:
        return "0"
    if abs(x) >= 10**digits:
        return f"{x:.0f}"
    return f"{x:.{digits}g}"
