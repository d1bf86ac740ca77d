"""Noise on the mapping, ``N: [0, 1] -> [0, 1]`` applied as ``Phi(N(c))`` (paper §6.3).

Every noise keeps ``N(0) = 0`` and ``N(1) = 1``; ``local`` and ``global`` are monotone.

- ``local`` ("short") and ``global`` ("long") (docs/design.md): ``n`` increments drawn from a
  normal truncated to [0, 1] (mean 0.5, std ``sigma``); their cumulative sums give the
  points ``(k, sum_{j<=k} l_j)``, both axes scaled to end at (1, 1), joined by a monotone
  cubic (PCHIP, after Hyman 1983). Chosen here: ``local`` n = 40, sigma = 1.0 (many,
  widely varying increments: sharp local bumps around the diagonal); ``global`` n = 4,
  sigma = 1.0 (few knots: a smooth curve that strays far from the diagonal).
- ``random``: ``n`` = 8 knots equally spaced in x, y uniform in [0, 1], ends pinned to
  0 and 1, an ordinary (not-a-knot) cubic spline, clipped to [0, 1] (clipping keeps the
  pinned ends, a min-max rescale would not when the cubic overshoots).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline, PchipInterpolator
from scipy.stats import truncnorm

from curriculum._check import one_of

NOISE_KINDS = ("none", "local", "global", "random")
# the parameters each kind takes, and their values in the runs (conf/noise/<kind>.yaml
# holds the same, tested), the defaults of make_noise
PARAMS = {"none": (), "local": ("n", "sigma"), "global": ("n", "sigma"), "random": ("n",)}
DEFAULTS = {"none": {}, "local": {"n": 40, "sigma": 1.0}, "global": {"n": 4, "sigma": 1.0},
            "random": {"n": 8}}


class Noise:
    """A callable ``[0, 1] -> [0, 1]`` built from knots; ``knots`` keeps them for plots."""

    def __init__(self, kind: str, interpolant=None, knots=None):
        self.kind = kind
        self._f = interpolant
        self.knots = knots

    def __call__(self, c):
        scalar = np.ndim(c) == 0
        c = np.asarray(c, dtype=float)
        if np.any((c < 0) | (c > 1)) or not np.isfinite(c).all():
            raise ValueError(f"c must lie in [0, 1], got {c!r}")
        y = c if self._f is None else np.clip(self._f(c), 0.0, 1.0)
        # Pin the ends exactly, whatever rounding the interpolant did.
        y = np.where(c == 0.0, 0.0, np.where(c == 1.0, 1.0, y))
        return float(y) if scalar else y

    def __repr__(self):
        return f"Noise({self.kind!r})"


def _monotone(rng, n: int, sigma: float):
    a, b = (0.0 - 0.5) / sigma, (1.0 - 0.5) / sigma
    steps = truncnorm.rvs(a, b, loc=0.5, scale=sigma, size=n, random_state=rng)
    y = np.concatenate([[0.0], np.cumsum(steps)])
    x = np.arange(n + 1, dtype=float)
    x, y = x / x[-1], y / y[-1]
    return PchipInterpolator(x, y), (x, y)


def _random(rng, n: int):
    x = np.linspace(0.0, 1.0, n)
    y = rng.uniform(0.0, 1.0, size=n)
    y[0], y[-1] = 0.0, 1.0
    return CubicSpline(x, y), (x, y)


def make_noise(kind: str = "none", seed=None, **params) -> Noise:
    """Build a noise function of the given kind, with its own seeded generator:
    ``make_noise("local", seed)`` with the runs' values (:data:`DEFAULTS`), or
    ``make_noise("local", seed, n=40, sigma=1.0)``, ``make_noise("random", seed, n=8)``."""
    one_of("noise kind", kind, NOISE_KINDS)
    if not set(params) <= set(PARAMS[kind]):
        raise ValueError(f"noise {kind!r} takes {list(PARAMS[kind])}, got {sorted(params)}")
    params = {**DEFAULTS[kind], **params}
    if kind == "none":
        return Noise("none")
    p = params
    n = int(p["n"])
    if n < (1 if kind != "random" else 2):
        raise ValueError(f"n must be >= {1 if kind != 'random' else 2}, got {n}")
    rng = np.random.default_rng(seed)
    if kind == "random":
        f, knots = _random(rng, n)
    else:
        if p["sigma"] <= 0:
            raise ValueError(f"sigma must be > 0, got {p['sigma']!r}")
        f, knots = _monotone(rng, n, float(p["sigma"]))
    return Noise(kind, f, knots)
