"""HTS-CR (Foglino et al. 2019): heuristic search over curricula of source tasks.

``search`` works over abstract, hashable tasks and a scorer, with nothing of SB3, so it
can be tested with a fake scorer. The algorithm (Foglino et al. 2019):

1. score every ordered pair ``(a, b)`` of distinct sources (``n (n - 1)`` curricula);
2. rank the pairs best first; ``head_score[x]`` is the sum of the ranks of the pairs
   starting with ``x``, ``tail_score[x]`` of those ending with ``x`` (lower is better);
3. ``H`` and ``T`` are the sources sorted by head and by tail score; ``h = t = 1``; for
   ``k = 1 .. 2 (n - 1)``: grow ``h`` when ``k`` is odd, else ``t``; for each length
   ``l = 3 .. L``, each head in ``H[:h]`` and tail in ``T[:t]`` (distinct), and each
   ordering of ``l - 2`` distinct tasks from ``(H[:h] | T[:t]) - {head, tail}``, score
   ``head + middle + tail`` unless already scored.

It never scores a curriculum twice and is anytime: it stops after ``max_evaluations``
scores, or when ``evaluate`` raises ``BudgetSpent``, returning the best so far. A score is
any comparable value (a number, or a tuple whose later items break ties); among equal
scores the curriculum scored first wins, and tied pairs rank in enumeration order.
"""

from __future__ import annotations

from itertools import permutations
from typing import Callable, Hashable, Sequence


class BudgetSpent(Exception):
    """Raised by a scorer when the search's budget is spent."""


def candidates(sources: Sequence[Hashable], max_length: int, pair_scores: dict):
    """The curricula of length 3 .. ``max_length`` in HTS-CR's order, given the scores of
    every pair (duplicates possible; ``search`` skips them)."""
    n = len(sources)
    # best first; stable, so tied pairs keep their enumeration order
    ranked = sorted(pair_scores, key=pair_scores.__getitem__, reverse=True)
    rank = {c: r for r, c in enumerate(ranked, start=1)}
    head = {x: sum(r for c, r in rank.items() if c[0] == x) for x in sources}
    tail = {x: sum(r for c, r in rank.items() if c[-1] == x) for x in sources}
    H = sorted(sources, key=lambda x: head[x])
    T = sorted(sources, key=lambda x: tail[x])
    h = t = 1
    for k in range(1, 2 * (n - 1) + 1):
        if k % 2:
            h = min(h + 1, n)
        else:
            t = min(t + 1, n)
        for length in range(3, max_length + 1):
            for hd in H[:h]:
                for tl in T[:t]:
                    if hd == tl:
                        continue
                    pool = [x for x in dict.fromkeys(H[:h] + T[:t]) if x not in (hd, tl)]
                    for middle in permutations(pool, length - 2):
                        yield (hd, *middle, tl)


def search(sources: Sequence[Hashable], max_length: int,
           evaluate: Callable[[tuple], float], max_evaluations: int | None = None):
    """Returns ``(best, log)``: the best curriculum found (a tuple of sources) and
    ``[(curriculum, score), ...]`` in evaluation order."""
    if len(set(sources)) != len(sources) or len(sources) < 2:
        raise ValueError(f"sources must be at least 2 distinct tasks, got {list(sources)!r}")
    if max_length < 2:
        raise ValueError(f"max_length must be >= 2, got {max_length!r}")
    if max_evaluations is not None and max_evaluations < 0:
        raise ValueError(f"max_evaluations must be >= 0, got {max_evaluations!r}")
    scores: dict[tuple, float] = {}
    log: list[tuple[tuple, float]] = []

    def score(c: tuple) -> None:
        if c in scores:
            return
        if max_evaluations is not None and len(log) >= max_evaluations:
            raise BudgetSpent
        s = evaluate(c)
        scores[c] = s
        log.append((c, s))

    try:
        for pair in permutations(sources, 2):
            score(pair)
        for c in candidates(sources, max_length, {p: scores[p] for p in permutations(sources, 2)}):
            score(c)
    except BudgetSpent:
        pass
    best = max(log, key=lambda cs: cs[1])[0] if log else None
    return best, log
