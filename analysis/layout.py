"""The paper's four tables, each written once: its rows (named methods,
``conf/method/<name>.yaml``, which are also their runs' folder names, with the row's
label), its domains and seeds, and which runs make up the comparison. Read by
``analysis.tables`` (which fills and writes them), ``analysis.figures``,
``analysis.aggregate`` and ``analysis.plans`` (which writes each table's sweeps:
``results/plans/<table>.txt`` and ``conf/experiment/table_<table>.yaml``)."""

from __future__ import annotations

import functools
from pathlib import Path

import pandas as pd
from omegaconf import OmegaConf

from analysis.paper_values import DOMAINS

CONF = Path(__file__).resolve().parents[1] / "conf"

# An HTS-CR method's runs give two rows: its final run (the method's name) and its
# search's best score, the level HTS-CR reports of itself (the name and this suffix; a
# row derived from the method's runs, never swept of its own)
BEST_SCORE = "_best_score"


def runs_of(row: str) -> str:
    """The method whose runs a table row reads (a best-score row: its HTS-CR method's)."""
    return row[:-len(BEST_SCORE)] if row.endswith(BEST_SCORE) else row


# The paper's four tables (and one beyond it): their rows (named methods; a label of
# None takes the method's title from the config files), the paper's domains, and the
# seeds per domain where not SEEDS (a domain name, or (method, domain), as the key). A
# row that an earlier table of the same budget lists is that table's run, reused. Domain
# labels and units come from the domains' config (``domain.table``). Methods and domains
# of the runs that no table lists join the comparison table ("sota") after the paper's.
# Optional keys: ``only`` (a row run on those domains alone, not aggregated), ``budget``
# (a table's runs at another budget, in their own folders) and ``paper`` (the table whose
# paper values it sits beside).
TABLES = {
    "sota": {
        "title": "Comparison with the state of the art (paper Table 5), plus three teachers "
                 "(ALP-GMM, SPDL, PLR), Uniform and target only",
        "rows": [("friction_sampling", None), ("exponential", None),
                 ("hts_cr_best_score", "HTS-CR (best score)"), ("hts_cr", "HTS-CR (final run)"),
                 ("hts_cr_scores_x5_best_score", "HTS-CR, scores x5 (best score)"),
                 ("hts_cr_scores_x5", "HTS-CR, scores x5 (final run)"),
                 ("rcg", None), ("alp_gmm", None), ("spdl", None),
                 ("plr_shared", "PLR (shared)"), ("uniform", None), ("target", None)],
        "domains": DOMAINS, "groups": None, "open": True,
        # HTS-CR's search and final run cost 10 runs: 3 seeds where that is over 3 hours
        # of one core (results/README.md)
        "seeds": {("hts_cr", "predator_prey"): 3, ("hts_cr", "ant_maze"): 3,
                  ("hts_cr_scores_x5", "gridworld"): 3, ("hts_cr_scores_x5", "point_maze"): 3},
        # the other reading of HTS-CR's "10 times" (every score 5 times longer, 46 T a
        # search): a sensitivity check where it is affordable, not a method of the
        # comparison (not aggregated, not in the every-domain experiment)
        "only": {"hts_cr_scores_x5": ("gridworld", "point_maze")},
        "caption": "HTS-CR, scores x5: the other reading of the paper's \"trained 10 times "
                   "the amount\", per run of a score's five (every score's phases 5 times "
                   "longer, the same curricula scored, 46 T a search), run on the grid world "
                   "and the point maze at 3 seeds as a sensitivity check; not aggregated."},
    "formulations": {
        "title": "Friction formulations (paper Table 2)",
        "rows": [("friction_speed", "Speed"), ("friction_sampling", "Sampling"),
                 ("friction_monotonic", "Monotonic")],
        "domains": DOMAINS, "groups": None, "seeds": {"ant_maze": 3}},
    "multiprocessing": {
        "title": "Multiprocessing (paper Table 3): bold within each method's pair",
        "rows": [("friction_sampling", "Friction multi"), ("friction_sampling_w1", "Friction single"),
                 ("exponential", "Exponential multi"), ("exponential_w1", "Exponential single")],
        "domains": [d for d in DOMAINS if d != "hfo"],
        "groups": [("friction_sampling", "friction_sampling_w1"), ("exponential", "exponential_w1")],
        "seeds": {"ant_maze": 3},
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
        "domains": DOMAINS, "groups": None, "seeds": {"ant_maze": 3}},
    "ant_plateau": {
        "title": "The ant at its plateau budget (beyond the paper): Table 5's methods "
                 "trained to the length at which Uniform's calibration plateaus",
        "rows": [("friction_sampling", None), ("exponential", None), ("rcg", None),
                 ("uniform", None)],
        "domains": ["ant_maze"], "groups": None, "seeds": {"ant_maze": 3},
        # its runs: the rows' methods at this budget (their own folders, <method>_plateau);
        # the paper's values beside them: its Table 5's
        "budget": "plateau", "paper": "sota",
        "caption": "Trained for `domain.budgets.plateau` env steps (`budget=plateau`), the "
                   "length at which Uniform's budget calibration plateaus or its cap "
                   "(`results/calibration/budgets.txt`); Table 5's ant cells stay at the "
                   "quick budget. HTS-CR at this budget (its search is 10 T) is out of "
                   "reach here."},
}
SEEDS = 5  # a cell's seeds where a table's "seeds" does not say otherwise


def seeds(table: str, method: str, domain: str) -> int:
    """How many seeds (0 .. n-1) ``table`` runs ``method`` on ``domain`` with (0 off the
    domains a row runs on ``only``)."""
    only = TABLES[table].get("only", {}).get(runs_of(method))
    if only is not None and domain not in only:
        return 0
    given = TABLES[table].get("seeds") or {}
    return int(given.get((runs_of(method), domain), given.get(domain, SEEDS)))


TABLE_BUDGET = "quick"  # the budget a table is run at where it names none


def budget(table: str) -> str:
    return TABLES[table].get("budget", TABLE_BUDGET)


@functools.lru_cache(maxsize=None)
def _budget_suffix(name: str) -> str:
    return str(OmegaConf.load(CONF / "budget" / f"{name}.yaml").get("folder_suffix") or "")


def folder_suffix(table: str) -> str:
    """What the table's budget appends to its runs' method folders (``conf/budget/``)."""
    return _budget_suffix(budget(table))


def swept(table: str) -> list[str]:
    """The methods whose runs ``table`` sweeps: its rows that no earlier table of its
    budget lists (those are the earlier table's runs, reused), each once (a best-score
    row is its HTS-CR method's runs)."""
    names = list(TABLES)
    earlier = {runs_of(m) for t in names[:names.index(table)] if budget(t) == budget(table)
               for m, _ in TABLES[t]["rows"]}
    own = dict.fromkeys(runs_of(m) for m, _ in TABLES[table]["rows"])
    return [m for m in own if m not in earlier]


def table_runs(df: pd.DataFrame, table: str) -> pd.DataFrame:
    """The runs ``table`` reads: all of them, or for a table at a budget with a folder
    suffix, its rows' runs at that budget under the rows' own names."""
    suffix = folder_suffix(table)
    if not suffix:
        return df
    rows = {f"{runs_of(m)}{suffix}" for m, _ in TABLES[table]["rows"]}
    own = df[df.method.isin(rows)]
    return own.assign(method=own.method.str.slice(stop=-len(suffix)))


def unlisted(methods) -> list:
    """The methods (of some runs) that no table lists as a row (at its budget): they join
    the open comparison table after its own rows."""
    listed = {f"{m}{folder_suffix(t)}" for t, spec in TABLES.items() for m, _ in spec["rows"]}
    return sorted(set(methods) - listed)


def comparison_runs(df: pd.DataFrame) -> pd.DataFrame:
    """The runs of the comparison table's methods (the paper's, the teachers, and any
    method no table lists, as the open comparison table takes them): what is aggregated
    across domains. The ablations' variants of friction (its formulations, one worker,
    noise) are not methods of the comparison, nor is a row run on some domains ``only``
    (a sensitivity check); an HTS-CR method's final run gives way to its best score."""
    partial = {m for t in TABLES.values() for m in t.get("only", {})}
    comparison = {m for m, _ in TABLES["sota"]["rows"] if runs_of(m) not in partial}
    kept = df[df.method.isin(comparison) | df.method.isin(unlisted(df.method))]
    # an HTS-CR method counts by its best score, the level it reports of itself
    reported = {runs_of(m) for m in kept.method if m.endswith(BEST_SCORE)}
    return kept[~kept.method.isin(reported)]
