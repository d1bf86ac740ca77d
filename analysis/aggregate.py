"""Beyond the paper's per-domain tables: one comparison across domains, after Agarwal et
al. 2021 ("Deep RL at the edge of the statistical precipice"), on scipy.

A run's score is its value in the tables (its best evaluation; HTS-CR's final one)
normalised to [0, 1]: rates (unit %) as they are, another unit through its domain's
``table.range: [low, high]`` (predator-prey: a random policy's survival on the target
to the episode cap, 9.41 to 1000); a domain without one is left out and named.
Aggregated over the comparison table's methods (``analysis.layout.comparison_runs``: not
the ablations' variants of friction), on the domains where every one of them has runs,
seeds 0-4 of each (``AGGREGATE_SEEDS``: the seeds every cell is run on; the seeds the
seed plan adds to some cells, 5 on, decide the claims' differences, and pooled here they
would weigh a method's domains otherwise than another's):

- the interquartile mean (IQM) of all runs' scores, with a stratified bootstrap 95% CI
  (``scipy.stats.bootstrap``, resampling runs within each domain);
- the probability of improvement P(X > Y) of friction over each other method (ties
  count half), averaged over domains, with its bootstrap CI;
- performance profiles: the share of runs whose score exceeds tau, per method.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from scipy import stats

from analysis.collect import repo_config
from analysis.layout import SEEDS as AGGREGATE_SEEDS   # seeds 0-4 (the module's docstring)
from analysis.layout import comparison_runs

REFERENCE = "friction_sampling"


def iqm(x) -> float:
    """The mean of the middle 50% of the values (25% trimmed from each end)."""
    return float(stats.trim_mean(np.asarray(x, dtype=float), 0.25))


def probability_of_improvement(x, y) -> float:
    """P(X > Y) + P(X = Y) / 2 for one draw of each: the Mann-Whitney U over n m."""
    x, y = np.asarray(x, float)[:, None], np.asarray(y, float)[None, :]
    return float(np.mean((x > y) + 0.5 * (x == y)))


def _bootstrap(samples: list, statistic, seed: int, resamples: int) -> tuple[float, float]:
    """A 95% percentile interval, each sample (one domain's runs) resampled by itself."""
    if any(len(s) < 2 for s in samples):
        return math.nan, math.nan
    res = stats.bootstrap(tuple(np.asarray(s, float) for s in samples), statistic,
                          n_resamples=resamples, vectorized=False, paired=False,
                          method="percentile", random_state=np.random.default_rng(seed))
    return float(res.confidence_interval.low), float(res.confidence_interval.high)


def iqm_ci(by_domain: list, seed: int = 0, resamples: int = 2000) -> tuple:
    """``(IQM, low, high)`` over the runs of every domain (a list of score arrays)."""
    point = iqm(np.concatenate(by_domain))
    return (point, *_bootstrap(by_domain, lambda *s: iqm(np.concatenate(s)), seed, resamples))


def improvement_ci(x_by_domain: list, y_by_domain: list, seed: int = 0,
                   resamples: int = 2000) -> tuple:
    """``(P(X > Y), low, high)``, the probability averaged over domains."""
    d = len(x_by_domain)

    def stat(*s):
        return float(np.mean([probability_of_improvement(s[i], s[d + i]) for i in range(d)]))

    point = stat(*x_by_domain, *y_by_domain)
    return (point, *_bootstrap([*x_by_domain, *y_by_domain], stat, seed, resamples))


def performance_profile(scores, taus) -> np.ndarray:
    """The share of ``scores`` above each tau."""
    s = np.asarray(scores, float)[:, None]
    return np.mean(s > np.asarray(taus, float)[None, :], axis=0)


def domain_range(domain: str, unit: str):
    """``(low, high)`` of a domain's normalisation, or None where it has none yet."""
    if unit == "%":
        return 0.0, 1.0
    rng = (repo_config("domain", domain).get("table") or {}).get("range")
    return tuple(map(float, rng)) if rng else None


def run_scores(df: pd.DataFrame) -> tuple[pd.DataFrame, list[str]]:
    """One row per run of the comparison table's methods: domain, method, score in
    [0, 1]; and the domains left out for want of a normalisation."""
    rows, left_out = [], set()
    runs = comparison_runs(df)
    runs = runs[runs.seed < AGGREGATE_SEEDS]
    for (domain, method, run), g in runs.groupby(["domain", "method", "run"]):
        unit = g.unit.iloc[0] if "unit" in g and pd.notna(g.unit.iloc[0]) else ""
        rng = domain_range(domain, unit)
        if rng is None:
            left_out.add(domain)
            continue
        g = g.sort_values("step")
        value = g.metric.iloc[-1] if (g.baseline == "hts_cr").all() else g.metric.max()
        lo, hi = rng
        rows.append({"domain": domain, "method": method, "run": run,
                     "label": g.label.iloc[0] if "label" in g else method,
                     "score": min(max((value - lo) / (hi - lo), 0.0), 1.0)})
    return pd.DataFrame(rows, columns=["domain", "method", "run", "label", "score"]), \
        sorted(left_out)


def _interval(lo: float, hi: float, fmt: str) -> str:
    """``[lo, hi]``, or why there is none (a domain with a single run)."""
    if math.isnan(lo):
        return "[no CI: one run on a domain]"
    return f"[{lo:{fmt}}, {hi:{fmt}}]"


def aggregate_table(df: pd.DataFrame, command: str, applies=lambda method, domain: True,
                    seed: int = 0) -> str:
    """The aggregate over the domains friction has runs on: every method with runs on
    all of them (and, while a sweep fills a domain, every method on the domains all of
    them have runs on); RCG, where it does not apply to all of them, in a second table on
    the domains it applies to (``applies(method, domain)``); the others named."""
    scores, left_out = run_scores(df)
    methods = sorted(set(scores.method))
    labels = scores.drop_duplicates("method").set_index("method").label.to_dict()
    domains = sorted(set(scores[scores.method == REFERENCE].domain))
    out = ["# Across domains (beyond the paper)", "",
           f"Generated by `{command}`. A run's score is its table value (best evaluation; "
           f"HTS-CR's final one) normalised to [0, 1], seeds 0-{AGGREGATE_SEEDS - 1} of each cell (the "
           "seed plan's added seeds would weigh a method's domains unlike another's); IQM = "
           "interquartile mean over all runs "
           "and domains, 95% CI by a stratified bootstrap (runs resampled within each "
           "domain, 2,000 resamples); P(friction > X): the probability that a friction run "
           "scores above a run of X (ties half), averaged over domains. Profiles: "
           "`figures/performance_profiles.png`.", ""]
    if left_out:
        out += [f"Left out (no normalisation yet): {', '.join(left_out)}.", ""]
    partial = [m for m in methods if not all(applies(m, d) for d in domains)]
    tables = [("All methods", domains, [m for m in methods if m not in partial])]
    common = [d for d in domains
              if all(d in set(scores[scores.method == m].domain) for m in tables[0][2])]
    if common and common != domains:  # a sweep under way: every method where all have runs
        tables.append(("Every method, on the domains all of them have runs on", common,
                       tables[0][2]))
    for m in partial:
        tables.append((f"With {labels.get(m, m)}, on its domains",
                       [d for d in domains if applies(m, d)],
                       [x for x in methods if x not in partial or x == m]))
    for title, doms, group in tables:
        have = {m: set(scores[scores.method == m].domain) for m in group}
        complete = [m for m in group if set(doms) <= have[m]]
        if not doms or REFERENCE not in complete:
            continue
        out += [f"## {title}: {', '.join(doms)}", "",
                "| Method | Runs | IQM [95% CI] | P(friction > method) [95% CI] |",
                "|---|---|---|---|"]
        ref = [scores[(scores.method == REFERENCE) & (scores.domain == d)].score.to_numpy()
               for d in doms]
        for m in complete:
            by = [scores[(scores.method == m) & (scores.domain == d)].score.to_numpy()
                  for d in doms]
            point, lo, hi = iqm_ci(by, seed)
            poi = "—"
            if m != REFERENCE:
                p, plo, phi = improvement_ci(ref, by, seed)
                poi = f"{p:.2f} {_interval(plo, phi, '.2f')}"
            out.append(f"| {labels.get(m, m)} | {sum(map(len, by))} | "
                       f"{point:.3f} {_interval(lo, hi, '.3f')} | {poi} |")
        missing = [f"{labels.get(m, m)} ({', '.join(sorted(set(doms) - have[m]))})"
                   for m in group if m not in complete]
        if missing:
            out += ["", f"Not aggregated, runs missing on: {'; '.join(missing)}."]
        out.append("")
    return "\n".join(out)


def profiles(df: pd.DataFrame, taus=np.linspace(0, 1, 101)) -> dict:
    """``{label: share of runs above each tau}`` over the domains friction has runs on,
    for every method with runs on all of them (RCG on its own)."""
    scores, _ = run_scores(df)
    domains = set(scores[scores.method == REFERENCE].domain)
    out = {}
    for m, g in scores.groupby("method"):
        if domains <= set(g.domain) or m == "rcg":
            out[g.label.iloc[0]] = performance_profile(g[g.domain.isin(domains)].score, taus)
    return out
