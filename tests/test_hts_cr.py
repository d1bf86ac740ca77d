from itertools import permutations

import pytest

from baselines.hts_cr import BudgetSpent, search

SOURCES = ("a", "b", "c", "d")


def fake_score(c):
    """Deterministic, distinct: favours curricula that end in 'd' and start with 'a'."""
    return 10 * (c[-1] == "d") + 5 * (c[0] == "a") + len(c) + 0.01 * sum(map(ord, c))


def test_scores_all_60_distinct_curricula_pairs_first():
    seen = []
    best, log = search(SOURCES, 4, lambda c: seen.append(c) or fake_score(c))
    curricula = [c for c, _ in log]
    assert len(curricula) == 60 == len(set(curricula)) == len(seen)
    assert all(2 <= len(c) <= 4 and len(set(c)) == len(c) for c in curricula)
    assert set(curricula[:12]) == set(permutations(SOURCES, 2))
    lengths = [len(c) for c in curricula]
    assert lengths.count(3) == 24 and lengths.count(4) == 24
    assert best == max(log, key=lambda cs: cs[1])[0]
    assert best[0] == "a" and best[-1] == "d" and len(best) == 4


def test_heads_and_tails_by_pair_rank_come_first():
    _, log = search(SOURCES, 4, fake_score)
    first_long = log[12][0]
    # the best head by pair rank is 'a', the best tail 'd'
    assert first_long[0] == "a" and first_long[-1] == "d"


def test_max_evaluations_stops_with_best_so_far():
    best, log = search(SOURCES, 4, fake_score, max_evaluations=7)
    assert len(log) == 7 and best == max(log, key=lambda cs: cs[1])[0]
    assert search(SOURCES, 4, fake_score, max_evaluations=0) == (None, [])


def test_budget_spent_from_scorer_is_anytime():
    calls = []

    def scorer(c):
        if len(calls) == 20:
            raise BudgetSpent
        calls.append(c)
        return fake_score(c)

    best, log = search(SOURCES, 4, scorer)
    assert len(log) == 20 and best in [c for c, _ in log]


def test_bad_arguments():
    with pytest.raises(ValueError) as e:
        search(("a", "a"), 3, fake_score)
    assert str(e.value) == "sources must be at least 2 distinct tasks, got ['a', 'a']"
    with pytest.raises(ValueError) as e:
        search(SOURCES, 1, fake_score)
    assert str(e.value) == "max_length must be >= 2, got 1"
