"""What HTS-CR's budget buys for a config, without training:

    python -m runner.hts_cr_plan domain=point_maze [budget=quick] [baseline.source_fraction=0.02 ...]

It composes the config as ``train.py`` would, with ``baseline=hts_cr`` selected, and runs
the search's own step accounting (``runner.hts_cr.Split``) with the pairs assumed to rank
in enumeration order. The last line reads
``hts_cr plan: pairs=<k>/12 len3=<k>/24 len4=<k>/24 steps=<spent>/<budget>``, the final
run included in ``<spent>``; the line before it,
``hts_cr final: L=2 source=<steps> target=<steps> L=3 ...``, the final run's phases."""

from __future__ import annotations

import sys
from math import perm

from runner.compose import compose
from runner.config import validate
from runner.hts_cr import plan


def main(argv=None) -> str:
    cfg = compose("baseline=hts_cr", "progression=none", *(sys.argv[1:] if argv is None else argv))
    validate(cfg)
    p = plan(cfg)
    s = p["split"]
    n = len(cfg.baseline.sources)
    counts = {L: perm(n, L) for L in range(2, int(cfg.baseline.max_length) + 1)}
    print(f"{cfg.domain.name}: T = {s.total:,} env steps, budget {s.budget:,} "
          f"({s.budget / s.total:.3g} T; scores at {cfg.baseline.score_scale} x their phases); "
          f"rollout {s.rollout:,} steps")
    print(f"  per source {s.source_steps:,}, on the target {s.target_steps:,}; "
          f"{s.runs} runs per score")
    for L in counts:
        print(f"  a score of length {L} costs {s.score_cost(L):,}")
    print(f"  final run {s.final_cost:,}; search budget {s.search_budget:,}; "
          f"{p['scored']} curricula scored")
    print("hts_cr final: " + " ".join(
        "L={} source={} target={}".format(L, *s.final_split(L)) for L in counts))
    line = (f"hts_cr plan: pairs={p['pairs']}/{counts[2]} len3={p['len3']}/{counts.get(3, 0)} "
            f"len4={p['len4']}/{counts.get(4, 0)} steps={p['spent']}/{s.budget}")
    print(line)
    return line


if __name__ == "__main__":
    main()
