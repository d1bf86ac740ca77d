"""Per-worker parameters for parallel workers (paper §6.2; docs/design.md, "Parallel
workers")."""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq


def _check_workers(n_workers) -> int:
    if int(n_workers) != n_workers or n_workers < 1:
        raise ValueError(f"n_workers must be an integer >= 1, got {n_workers!r}")
    return int(n_workers)


def area_above_diagonal(s: float) -> float:
    """``D(s) = integral_0^1 (c(x) - x) dx = 1/(1 - exp(-1/s)) - s - 1/2``."""
    return -1.0 / math.expm1(-1.0 / s) - s - 0.5


# the slopes' range in the runs (conf/progression/exponential.yaml holds the same, tested)
S_MIN, S_MAX = 0.2, 2.0


def exponential_slopes(n_workers: int, s_min: float = S_MIN, s_max: float = S_MAX) -> list[float]:
    """Slopes of the workers' exponential progressions.

    The ends go to two workers; the rest are spaced evenly in ``D(s)``, the area between
    the curve and the diagonal. One worker alone uses ``s = 1``.
    """
    n = _check_workers(n_workers)
    if not 0 < s_min < s_max:
        raise ValueError(f"need 0 < s_min < s_max, got s_min={s_min!r}, s_max={s_max!r}")
    if n == 1:
        return [1.0]
    areas = np.linspace(area_above_diagonal(s_min), area_above_diagonal(s_max), n)
    inner = [brentq(lambda s, a=a: area_above_diagonal(s) - a, s_min, s_max, xtol=1e-12)
             for a in areas[1:-1]]
    return [float(s_min), *map(float, inner), float(s_max)]


def default_ratio(n_workers: int) -> float:
    """The paper's ratio of largest to smallest interval: 10 with more than 4 workers,
    3 otherwise (its grid world, with 4 workers, used 3)."""
    return 10.0 if _check_workers(n_workers) > 4 else 3.0


def friction_intervals(n_workers: int, min_interval: int, ratio: float | None = None) -> list[int]:
    """Intervals from ``min_interval`` to ``ratio * min_interval``, spaced geometrically
    and rounded to whole episodes. One worker alone uses ``min_interval``."""
    n = _check_workers(n_workers)
    if int(min_interval) != min_interval or min_interval < 1:
        raise ValueError(f"min_interval must be an integer >= 1, got {min_interval!r}")
    ratio = default_ratio(n) if ratio is None else ratio
    if not math.isfinite(ratio) or ratio < 1:
        raise ValueError(f"ratio must be >= 1, got {ratio!r}")
    if n == 1:
        return [int(min_interval)]
    return [int(round(v)) for v in np.geomspace(min_interval, ratio * min_interval, n)]
