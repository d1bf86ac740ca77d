from analysis import claims
from analysis.claims import CONFIRMED, NOT_SEPARABLE, OPEN, REFUTED, Cells, order
from analysis.paper_values import DOMAINS, PAPER

# The paper's own values, read by the rules: every claim it makes holds, except that
# its intervals do not separate speed from monotonic on HFO or predator-prey (65.7 ± 6.1
# vs 68.0 ± 5.0; 216.8 ± 13.3 vs 238.2 ± 15.6), whatever its text says.
PAPER_VERDICTS = {"1a": CONFIRMED, "1b": NOT_SEPARABLE, "2a": CONFIRMED, "2b": CONFIRMED,
                  "2c": CONFIRMED, "3a": CONFIRMED, "3b": CONFIRMED, "3c": CONFIRMED,
                  "3d": CONFIRMED}


def paper_cells() -> Cells:
    values = {(t, m, d): v for t in ("formulations", "multiprocessing", "noise")
              for m, row in PAPER[t].items() for d, v in zip(DOMAINS, row) if v}
    return Cells(values, {}, {})


def test_order_compares_intervals_inclusively():
    assert order((10, 1), (7, 1)) == "above" and order((7, 1), (10, 1)) == "below"
    assert order((9, 1), (7, 1)) == "overlap"            # 8 touches 8
    assert order((99.8, 0.2), (100.0, 0.0)) == "overlap"
    assert order((5, float("nan")), (3, 1)) == "above"   # no interval: the mean alone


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


def test_most_domains_takes_the_majority_and_a_tie_is_not_separable():
    c = paper_cells()  # local noise: below the standard on predator-prey only
    local = "friction_sampling_noise-local"
    assert claims.decide(c)["3a"].verdict == CONFIRMED          # 5 of 6
    for d in ("gridworld", "point_maze"):
        c.values["noise", local, d] = (0.0, 0.0)
    assert claims.decide(c)["3a"].verdict == NOT_SEPARABLE      # 3 of 6 each way
    c.values["noise", local, "hfo"] = (50.0, 1.0)
    assert claims.decide(c)["3a"].verdict == REFUTED            # 4 of 6 below
