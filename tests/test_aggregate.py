"""The cross-domain aggregate's statistics on crafted inputs, by hand."""

import numpy as np
import pandas as pd
import pytest

from analysis.aggregate import (aggregate_table, improvement_ci, iqm, iqm_ci,
                                performance_profile, probability_of_improvement, profiles,
                                run_scores)


def test_iqm_is_the_mean_of_the_middle_half():
    assert iqm([1, 2, 3, 4, 5, 6, 7, 8]) == 4.5          # (3 + 4 + 5 + 6) / 4
    assert iqm([0, 0, 0, 0, 1, 1, 1, 100]) == 0.5        # an outlier does not move it


def test_probability_of_improvement_counts_ties_half():
    # pairs: 1>0, 1<2, 2>0, 2=2: (1 + 0 + 1 + 0.5) / 4
    assert probability_of_improvement([1, 2], [0, 2]) == 0.625
    assert probability_of_improvement([1, 1], [1, 1]) == 0.5
    # averaged over domains: 1 on the first, 0 on the second
    p, lo, hi = improvement_ci([[1, 1], [0, 0]], [[0, 0], [1, 1]])
    assert p == 0.5 and lo == hi == 0.5


def test_bootstrap_interval_holds_the_estimate_and_repeats():
    rng = np.random.default_rng(0)
    by_domain = [rng.uniform(0, 1, 10), rng.uniform(0.5, 1, 10)]
    point, lo, hi = iqm_ci(by_domain, seed=3)
    assert lo <= point <= hi and 0 <= lo < hi <= 1
    assert iqm_ci(by_domain, seed=3) == (point, lo, hi)
    assert np.isnan(iqm_ci([[0.5]], seed=3)[1])           # one run: no interval


def test_performance_profile_is_the_share_above_tau():
    assert list(performance_profile([0.2, 0.5, 0.9], [0.0, 0.5, 0.95])) == \
        pytest.approx([1.0, 1 / 3, 0.0])


def _frame():
    rows = []
    for d in ("gridworld", "point_maze"):
        for m, base, vals in (("friction_sampling", "none", [1.0, 0.9]),
                              ("uniform", "none", [0.2, 0.6]),
                              ("hts_cr", "hts_cr", [0.7])):
            if m == "hts_cr" and d == "point_maze":
                continue
            for seed, v in enumerate(vals):
                for step, metric in ((0, 0.0), (10, v), (20, v / 2)):
                    rows.append({"domain": d, "method": m, "baseline": base, "run": f"{d}{m}{seed}",
                                 "seed": seed, "step": step, "metric": metric, "unit": "%",
                                 "label": m})
    return pd.DataFrame(rows)


def test_scores_take_the_best_evaluation_and_hts_crs_final():
    scores, left_out = run_scores(_frame())
    assert left_out == []
    got = scores.set_index("run").score
    assert got["gridworldfriction_sampling0"] == 1.0   # best of 0, 1.0, 0.5
    assert got["gridworldhts_cr0"] == 0.35             # HTS-CR: its last, 0.7 / 2


def test_the_table_aggregates_complete_methods_and_names_the_rest():
    text = aggregate_table(_frame(), "make tables")
    assert "## All methods: gridworld, point_maze" in text
    row = next(line for line in text.splitlines() if line.startswith("| uniform |"))
    # friction beats uniform in every pair on both domains
    assert row.split(" | ")[1] == "4" and row.endswith("| 1.00 [1.00, 1.00] |")
    assert "Not aggregated, runs missing on: hts_cr (point_maze)." in text
    # while a sweep fills point_maze, every method is compared where all have runs
    assert "## Every method, on the domains all of them have runs on: gridworld" in text
    part = text.split("## Every method")[1]
    assert "| hts_cr | 1 |" in part and "| uniform | 2 |" in part


def test_the_ablations_variants_are_not_aggregated():
    from analysis.layout import comparison_runs
    df = _frame()
    speed = df[df.method == "friction_sampling"].assign(
        method="friction_speed", run=lambda d: d.run + "speed", label="Speed")
    # nor is a row run on some domains only (HTS-CR's other reading, a sensitivity check)
    x5 = df[df.method == "hts_cr"].assign(method="hts_cr_scores_x5", run=lambda d: d.run + "x5")
    kept = comparison_runs(pd.concat([df, speed, x5]))
    assert set(kept.method) == {"friction_sampling", "uniform", "hts_cr"}
    assert "Speed" not in aggregate_table(kept, "make tables")
    # the aggregate filters them itself, for the table and the profiles alike
    assert "Speed" not in aggregate_table(pd.concat([df, speed]), "make tables")
    # (speed has runs on both domains, as sampling: only the filter leaves it out)
    assert set(profiles(pd.concat([df, speed]))) == {"friction_sampling", "uniform"}


def test_seeds_the_seed_plan_added_to_some_cells_do_not_weigh_their_domain_more():
    """Friction with 20 more seeds on one domain (seeds 5-24, all at 1.0) would tilt its
    pool toward that domain; the aggregate reads seeds 0-4 of every cell."""
    df = _frame()
    extra = df[(df.method == "friction_sampling") & (df.domain == "point_maze") & (df.seed == 0)]
    more = pd.concat([df, *(extra.assign(seed=s, run=f"point_mazefriction_sampling{s}")
                            for s in range(5, 25))])
    assert aggregate_table(more, "make tables") == aggregate_table(df, "make tables")
    assert profiles(more).keys() == profiles(df).keys()
    assert all((profiles(more)[k] == profiles(df)[k]).all() for k in profiles(df))
