"""Mean and 95% confidence interval over seeds (Student t, scipy), the paper's "best
performance", the bolding rule, and steps to reach 80% of the best."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy import stats


def mean_ci(values, confidence: float = 0.95) -> tuple[float, float, int]:
    """``(mean, half-width, n)``; the half-width is NaN with fewer than two values."""
    x = np.asarray(values, dtype=float)
    n = x.size
    if n == 0:
        return math.nan, math.nan, 0
    m = float(x.mean())
    if n < 2:
        return m, math.nan, 1
    sem = stats.sem(x)
    if sem == 0:
        return m, 0.0, n
    lo, hi = stats.t.interval(confidence, n - 1, loc=m, scale=sem)
    return m, float(hi - lo) / 2, n


def curves(df: pd.DataFrame) -> pd.DataFrame:
    """step x seed table of one method on one domain, the steps every seed has."""
    return df.pivot_table(index="step", columns="seed", values="metric").dropna()


def best_performance(df: pd.DataFrame) -> tuple[float, float, int, int]:
    """The highest point of the across-seed mean curve: ``(mean, half-width, n, step)``."""
    table = curves(df)
    if table.empty:
        return math.nan, math.nan, 0, -1
    step = int(table.mean(axis=1).idxmax())
    m, hw, n = mean_ci(table.loc[step].to_numpy())
    return m, hw, n, step


def steps_to_fraction_of_best(df: pd.DataFrame, fraction: float = 0.8):
    """Env steps for each seed to first reach ``fraction`` of the method's best mean
    performance: ``(mean, half-width, n reached, n seeds)``. Undefined (NaN, 0 reached)
    when the mean curve is flat: a method that learned nothing has no level to reach,
    and "reached at the first evaluation" would read as the fastest."""
    table = curves(df)
    if table.empty:
        return math.nan, math.nan, 0, 0
    mean = table.mean(axis=1)
    if not mean.max() > mean.min():
        return math.nan, math.nan, 0, table.shape[1]
    threshold = fraction * mean.max()
    reached = [int(col.index[np.argmax(col.to_numpy() >= threshold)])
               for _, col in table.items() if (col >= threshold).any()]
    m, hw, n = mean_ci(reached)
    return m, hw, n, table.shape[1]


def bold(cells: dict) -> set:
    """The paper's rule: every entry whose mean lies within the best entry's 95%
    interval. ``cells`` maps a key to ``(mean, half-width)``; NaN means are ignored."""
    valid = {k: v for k, v in cells.items() if v is not None and not math.isnan(v[0])}
    if not valid:
        return set()
    best = max(valid, key=lambda k: valid[k][0])
    m, hw = valid[best]
    hw = 0.0 if math.isnan(hw) else hw
    return {k for k, (mk, _) in valid.items() if m - hw <= mk <= m + hw}
