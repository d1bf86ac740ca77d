import math

import pytest
from scipy import stats

from analysis import claims
from analysis.claims import (BEATS, CONFIRMED, NO_WORSE, NOT_SEPARABLE, NOT_SHOWN, OPEN,
                             PAPER_SEEDS, PAPER_SEEDS_DEFAULT, REFUTED, SATURATED, Cells,
                             verdict)
from analysis.paper_values import DOMAINS, PAPER
from analysis.stats import order, seeds_needed, welch

# The paper's own values, read by the rules (50 seeds a cell, 20 on predator-prey): every
# claim it makes holds, except that its intervals do not separate speed from monotonic on
# HFO or predator-prey (65.7 ± 6.1 vs 68.0 ± 5.0; 216.8 ± 13.3 vs 238.2 ± 15.6), and that
# global noise is non-inferior on only three domains of six (HFO and predator-prey drop
# 8.8 points and 30.9 steps; the grid world's difference, +0.4 ± 5.7, is wider than the
# margin), whatever its text says.
PAPER_VERDICTS = {"1a": CONFIRMED, "1b": NOT_SEPARABLE, "2a": CONFIRMED, "2b": CONFIRMED,
                  "2c": CONFIRMED, "3a": CONFIRMED, "3b": NOT_SHOWN, "3c": CONFIRMED,
                  "3d": CONFIRMED}


def paper_cells() -> Cells:
    values = {(t, m, d): v for t in ("formulations", "multiprocessing", "noise")
              for m, row in PAPER[t].items() for d, v in zip(DOMAINS, row) if v}
    return Cells(values, {}, {}, {d: PAPER_SEEDS.get(d, PAPER_SEEDS_DEFAULT) for d in DOMAINS})


def cell(mean, sd, n):
    """(mean, 95% half-width, n) of n seeds with this standard deviation."""
    return (mean, stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n), n)


def test_order_compares_intervals_inclusively():
    assert order((10, 1), (7, 1)) == "above" and order((7, 1), (10, 1)) == "below"
    assert order((9, 1), (7, 1)) == "overlap"            # 8 touches 8
    assert order((99.8, 0.2), (100.0, 0.0)) == "overlap"
    assert order((5, float("nan")), (3, 1)) == "above"   # no interval: the mean alone


def test_the_welch_interval_is_scipys():
    a, b = cell(80.0, 6.0, 5), cell(70.0, 9.0, 5)
    d, lo, hi = welch(a, b)
    se = math.sqrt(36 / 5 + 81 / 5)
    df = (36 / 5 + 81 / 5) ** 2 / ((36 / 5) ** 2 / 4 + (81 / 5) ** 2 / 4)
    assert d == pytest.approx(10.0)
    assert (lo, hi) == pytest.approx((10 - stats.t.ppf(0.975, df) * se, 10 + stats.t.ppf(0.975, df) * se))


def test_verdicts_on_hand_computed_cells():
    # separable at n = 5: 20 points apart, sd 5
    assert verdict(cell(90, 5, 5), cell(70, 5, 5), "point_maze", BEATS)[0] == CONFIRMED
    assert verdict(cell(70, 5, 5), cell(90, 5, 5), "point_maze", BEATS)[0] == REFUTED
    # 5 points apart, sd 8: not separable at 5 seeds; about 40 a cell would decide it
    v, line = verdict(cell(75, 8, 5), cell(70, 8, 5), "point_maze", BEATS)
    n = seeds_needed(5.0, 8.0, 8.0)
    assert v == NOT_SEPARABLE and 38 <= n <= 44 and f"{n} seeds a cell" in line
    # non-inferiority: 1 point below, tight: confirmed; the same wide: not shown
    assert verdict(cell(89, 1, 5), cell(90, 1, 5), "point_maze", NO_WORSE)[0] == CONFIRMED
    v, line = verdict(cell(89, 10, 5), cell(90, 10, 5), "point_maze", NO_WORSE)
    assert v == NOT_SHOWN and "seeds a cell would decide it" in line
    # far below the margin: refuted; an observed difference beyond the margin: no n
    assert verdict(cell(70, 1, 5), cell(90, 1, 5), "point_maze", NO_WORSE)[0] == REFUTED
    assert "no n" in verdict(cell(80, 10, 5), cell(90, 10, 5), "point_maze", NO_WORSE)[1]
    # predator-prey's margin: 5% of the reference's mean
    assert verdict(cell(245, 5, 20), cell(250, 5, 20), "predator_prey", NO_WORSE)[0] == CONFIRMED
    assert verdict(cell(240, 5, 20), cell(250, 5, 20), "predator_prey", NO_WORSE)[0] == NOT_SHOWN
    # both at 100 with no spread
    assert verdict((100.0, 0.0, 5), (100.0, 0.0, 5), "gridworld", BEATS)[0] == SATURATED


def test_the_papers_values_give_the_papers_claims():
    got = {k: f.verdict for k, f in claims.decide(paper_cells()).items()}
    assert got == PAPER_VERDICTS


def test_a_separated_reversal_refutes_and_a_missing_cell_leaves_a_claim_open():
    c = paper_cells()
    c.values["multiprocessing", "friction_sampling_w1", "gridworld"] = (99.0, 0.5)
    assert claims.decide(c)["2a"].verdict == REFUTED
    c.values["multiprocessing", "friction_sampling_w1", "gridworld"] = (94.0, 3.0)
    assert claims.decide(c)["2a"].verdict == NOT_SEPARABLE
    del c.values["noise", "friction_sampling_noise-random", "hfo"]
    found = claims.decide(c)
    assert found["3c"].verdict == OPEN and found["3d"].verdict == OPEN


def test_most_domains_takes_the_majority_and_else_is_undecided():
    c = paper_cells()  # local noise: non-inferior on four domains of six
    local = "friction_sampling_noise-local"
    assert claims.decide(c)["3a"].verdict == CONFIRMED
    for d in ("gridworld", "point_maze"):
        c.values["noise", local, d] = (0.0, 0.0)
    assert claims.decide(c)["3a"].verdict == NOT_SHOWN           # 3 of 6 confirmed
    for d in ("directional_point_maze", "hfo"):
        c.values["noise", local, d] = (50.0, 1.0)
    assert claims.decide(c)["3a"].verdict == REFUTED             # 4 of 6 below the margin


def _decided_archive(root):
    """Fake runs of every cell the claims and Table 5 compare (the grid world aside), each
    cell's seeds all at one level, the levels apart: every comparison decided."""
    from analysis.layout import TABLES, runs_of
    from tests.test_analysis import fake_run
    methods = sorted({runs_of(m) for t in TABLES.values() for m, _ in t["rows"]})
    for k, method in enumerate(methods):
        for domain in DOMAINS[1:]:
            if method == "rcg" and domain in ("hfo", "predator_prey"):
                continue
            level = 0.1 + 0.05 * k if domain != "predator_prey" else 100.0 + 40 * k
            for seed in range(3 if domain == "ant_maze" or method == "hts_cr" else 5):
                run = fake_run(root, domain, method, seed, [level, level],
                               baseline="hts_cr" if method == "hts_cr" else "none",
                               workers=1 if method.endswith("_w1") else 8,
                               noise=method.split("noise-")[1] if "noise-" in method else "none")
                if method == "hts_cr":  # its best score at a level of its own too
                    (run / "hts_cr_search.csv").write_text(
                        "evaluation,curriculum,score,tiebreak,env_steps,best_so_far,best_curriculum\n"
                        f"0,0-0.5,{level / 2},0,4000,{level / 2},0-0.5\n")


def test_the_seed_plan_plans_removed_cells_back_and_nothing_else(tmp_path):
    import shutil
    import pandas as pd
    from analysis.collect import collect
    from analysis.seed_plan import plan
    _decided_archive(tmp_path)
    traces = pd.DataFrame({"domain": ["point_maze", "hfo", "predator_prey"] * 2,
                           "method": ["uniform"] * 3 + ["hts_cr"] * 3,
                           "wall_seconds": [600.0, 900.0, 1500.0, 6000.0, 9000.0, 15000.0]})
    full = plan(collect(tmp_path)[0], traces)
    assert full["add"] == {}
    shutil.rmtree(tmp_path / "hfo" / "friction_speed")
    shutil.rmtree(tmp_path / "point_maze" / "exponential_w1")
    gone = plan(collect(tmp_path)[0], traces)
    assert gone["add"] == {("friction_speed", "hfo"): (0, 5), ("exponential_w1", "point_maze"): (0, 5)}
