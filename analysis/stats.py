"""Mean and 95% confidence interval over seeds (Student t, scipy), the paper's "best
performance" and HTS-CR's final performance, the bolding rule, and two sample-efficiency
measures: the area under the evaluation curve and the steps to a fixed threshold."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy import stats


def pm(m: float, hw: float, fmt: str = ".1f") -> str:
    """``mean ± half-width``, the mean alone where there is no interval."""
    return f"{m:{fmt}}" if math.isnan(hw) else f"{m:{fmt}} ± {hw:{fmt}}"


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
    """step x seed table of one method on one domain, on one step grid: the union of
    every seed's evaluation steps. A seed's curve is interpolated linearly (in env steps)
    between its own evaluations and held at its first and last value outside them, so
    seeds evaluated at different steps (HTS-CR's curricula of different lengths) are
    averaged at every step and no row is dropped."""
    table = df.pivot_table(index="step", columns="seed", values="metric").sort_index()
    return table.interpolate(method="index", limit_area="inside").ffill().bfill()


def best_performance(df: pd.DataFrame) -> tuple[float, float, int, int]:
    """The highest point of the across-seed mean curve: ``(mean, half-width, n, step)``."""
    table = curves(df)
    if table.empty:
        return math.nan, math.nan, 0, -1
    step = int(table.mean(axis=1).idxmax())
    m, hw, n = mean_ci(table.loc[step].to_numpy())
    return m, hw, n, step


def final_performance(df: pd.DataFrame) -> tuple[float, float, int, int]:
    """Each seed's last evaluation (HTS-CR's reported value, as in the paper):
    ``(mean, half-width, n, the latest of those steps)``."""
    last = df.sort_values("step").groupby("seed").tail(1)
    if last.empty:
        return math.nan, math.nan, 0, -1
    m, hw, n = mean_ci(last.metric.to_numpy())
    return m, hw, n, int(last.step.max())


def last_evaluations(df: pd.DataFrame, k: int = 3) -> tuple[float, float, int]:
    """Each seed's mean over its last ``k`` evaluations, so one evaluation's spike shows
    against the best performance: ``(mean, half-width, n)``."""
    last = df.sort_values("step").groupby("seed").tail(k)
    return mean_ci(last.groupby("seed").metric.mean().to_numpy())


def area_under_curve(df: pd.DataFrame) -> tuple[float, float, int]:
    """The evaluation curve's mean over the run (trapezoids in env steps, divided by the
    steps covered), in the metric's units, per seed: ``(mean, half-width, n)``."""
    values = []
    for _, run in df.sort_values("step").groupby("seed"):
        x, y = run.step.to_numpy(float), run.metric.to_numpy(float)
        values.append(float(y.mean()) if x[-1] == x[0]
                      else float(np.trapezoid(y, x) / (x[-1] - x[0])))
    return mean_ci(values)


def steps_to_threshold(df: pd.DataFrame, threshold: float):
    """Env steps for each seed to first reach ``threshold`` (a fixed level per domain):
    ``(mean, half-width, n reached, n seeds)``; the seeds that never reach it are
    counted, not averaged in."""
    reached, seeds = [], 0
    for _, run in df.sort_values("step").groupby("seed"):
        seeds += 1
        hit = run.metric.to_numpy() >= threshold
        if hit.any():
            reached.append(int(run.step.to_numpy()[np.argmax(hit)]))
    m, hw, n = mean_ci(reached)
    return m, hw, n, seeds


def bold(cells: dict) -> set:
    """The paper's rule: every entry whose 95% interval overlaps the best entry's
    interval, inclusive (intervals that touch overlap; a missing half-width counts as
    0). ``cells`` maps a key to ``(mean, half-width)``; NaN means are ignored. This rule
    gives exactly the bold cells of the paper's four tables (tested)."""
    valid = {}
    for k, v in cells.items():
        if v is not None and not math.isnan(v[0]):
            valid[k] = (v[0], 0.0 if math.isnan(v[1]) else v[1])
    if not valid:
        return set()
    best = max(valid, key=lambda k: valid[k][0])
    return {k for k, v in valid.items() if order(v, valid[best]) != "below"}


def cell_sd(cell) -> float:
    """A cell's standard deviation over seeds from its ``(mean, half-width, n)``: the
    half-width is t(0.975, n - 1) sd / sqrt(n); NaN without an interval."""
    _, hw, n = cell[:3]
    if n is None or n < 2 or hw is None or math.isnan(hw):
        return math.nan
    return float(hw) * math.sqrt(n) / float(stats.t.ppf(0.975, n - 1))


def welch(a, b, confidence: float = 0.95) -> tuple[float, float, float]:
    """``(difference, low, high)``: ``a``'s mean less ``b``'s with the Welch interval of
    the difference, each cell ``(mean, half-width, n)``; NaN bounds where a cell has no
    interval."""
    (ma, na), (mb, nb) = (float(a[0]), a[2]), (float(b[0]), b[2])
    sa, sb = cell_sd(a), cell_sd(b)
    d = ma - mb
    if math.isnan(sa) or math.isnan(sb):
        return d, math.nan, math.nan
    va, vb = sa * sa / na, sb * sb / nb
    se = math.sqrt(va + vb)
    if se == 0:
        return d, d, d
    df = (va + vb) ** 2 / (va * va / (na - 1) + vb * vb / (nb - 1))
    half = float(stats.t.ppf(0.5 + confidence / 2, df)) * se
    return d, d - half, d + half


def seeds_needed(effect: float, sd_a: float, sd_b: float, power: float = 0.8,
                 confidence: float = 0.95, cap: int = 100_000) -> int | None:
    """The seeds per cell (equal in both) at which a true difference ``effect`` (beyond a
    margin, for a non-inferiority claim) puts the Welch interval clear of it with
    probability ``power``: the smallest n with effect >= (t_{conf} + t_{power}) se(n), df
    by Welch-Satterthwaite. None where there is nothing to detect (effect <= 0, or no
    spread to estimate) or past ``cap``."""
    if not effect > 0 or math.isnan(sd_a) or math.isnan(sd_b):
        return None
    var = sd_a * sd_a + sd_b * sd_b
    if var == 0:
        return 2
    n = 2
    while n <= cap:
        df = (var / n) ** 2 / ((sd_a ** 4 + sd_b ** 4) / (n * n * (n - 1)))
        need = (stats.t.ppf(0.5 + confidence / 2, df) + stats.t.ppf(power, df)) * math.sqrt(var / n)
        if effect >= need:
            return n
        n = n + 1 if n < 200 else int(n * 1.05) + 1
    return None


def order(a, b) -> str:
    """``above`` / ``below`` / ``overlap``: ``a``'s 95% interval against ``b``'s, each
    ``(mean, half-width, ...)`` (a missing half-width counts as 0; intervals that touch
    overlap, whatever the rounding: 99.8 + 0.2 touches 100)."""
    (ma, ha), (mb, hb) = [(float(v[0]), 0.0 if math.isnan(v[1]) else float(v[1]))
                          for v in (a, b)]
    eps = 1e-9 * max(1.0, abs(ma), abs(mb))
    if ma - ha > mb + hb + eps:
        return "above"
    if ma + ha < mb - hb - eps:
        return "below"
    return "overlap"
