"""The layout of the paper's four tables: each table's rows (method folder names, with
their labels) and domains, and which runs make up the comparison. Read by
``analysis.tables`` (which fills and writes them), ``analysis.figures`` and
``analysis.aggregate``."""

from __future__ import annotations

import pandas as pd

from analysis.paper_values import DOMAINS

# The paper's four tables: their rows (method folder names; a label of None takes the
# method's title from its runs' config.yaml) and the paper's domains. Domain labels and
# units come from the runs' config (``domain.table``). Methods and domains of the runs
# that no table lists join the comparison table ("sota") after the paper's.
TABLES = {
    "sota": {
        "title": "Comparison with the state of the art (paper Table 5), plus two teachers "
                 "(ALP-GMM, SPDL), Uniform and target only",
        "rows": [("friction_sampling", None), ("exponential", None),
                 ("hts_cr", "HTS-CR (final)"), ("rcg", None), ("alp_gmm", None), ("spdl", None),
                 ("uniform", None), ("target", None)],
        "domains": DOMAINS, "groups": None, "open": True},
    "formulations": {
        "title": "Friction formulations (paper Table 2)",
        "rows": [("friction_speed", "Speed"), ("friction_sampling", "Sampling"),
                 ("friction_monotonic", "Monotonic")],
        "domains": DOMAINS, "groups": None},
    "multiprocessing": {
        "title": "Multiprocessing (paper Table 3): bold within each method's pair",
        "rows": [("friction_sampling", "Friction multi"), ("friction_sampling_w1", "Friction single"),
                 ("exponential", "Exponential multi"), ("exponential_w1", "Exponential single")],
        "domains": [d for d in DOMAINS if d != "hfo"],
        "groups": [("friction_sampling", "friction_sampling_w1"), ("exponential", "exponential_w1")],
        "caption": "Single: `workers=1`, trained for the same total env steps T as the "
                   "domain's workers together (4 in the grid world, 8 elsewhere). PPO keeps "
                   "its rollout length per worker and its batch size, so it takes the same "
                   "gradient steps per sample, on rollouts as many times shorter, in as many "
                   "times more update phases (8 times with one worker instead of eight). A "
                   "single friction worker uses the minimum interval "
                   "(`domain.friction.min_interval`), a single exponential worker s = 1."},
    "noise": {
        "title": "Noise on the mapping (paper Table 4)",
        "rows": [("friction_sampling", "Standard"), ("friction_sampling_noise-local", "Short (local) noise"),
                 ("friction_sampling_noise-global", "Long (global) noise"),
                 ("friction_sampling_noise-random", "Random noise")],
        "domains": DOMAINS, "groups": None},
}


def unlisted(methods) -> list:
    """The methods (of some runs) that no table lists as a row: they join the open
    comparison table after its own rows."""
    listed = {m for t in TABLES.values() for m, _ in t["rows"]}
    return sorted(set(methods) - listed)


def comparison_runs(df: pd.DataFrame) -> pd.DataFrame:
    """The runs of the comparison table's methods (the paper's, the teachers, and any
    method no table lists, as the open comparison table takes them): what is aggregated
    across domains. The ablations' variants of friction (its formulations, one worker,
    noise) are not methods of the comparison."""
    comparison = {m for m, _ in TABLES["sota"]["rows"]}
    return df[df.method.isin(comparison) | df.method.isin(unlisted(df.method))]
