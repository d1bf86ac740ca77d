"""How each run's training fared on the target task itself: the highest complexity any
worker trained at, the first env step at complexity 1, how many training episodes were
on the target, and their mean performance (the domain's performance measure; success in
the mazes). It reads only ``curriculum.csv``, so it tells apart a method that never
reaches the target from one that reaches it and fails there. For RCG the complexity is
the start's path distance over the target start's (``runner/rcg.py``).

    python -m analysis.target_episodes outputs/point_maze/*/seed=*
    python -m analysis.target_episodes results/runs/point_maze/*/seed=*   # the archive
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd


def target_episodes(run: Path, at: float = 0.999) -> dict:
    from analysis.collect import run_file
    return {"run": str(run), **target_columns(pd.read_csv(run_file(run, "curriculum.csv")), at)}


def target_columns(cur: pd.DataFrame, at: float = 0.999) -> dict:
    """:func:`target_episodes`'s figures from a ``curriculum.csv`` already read. The
    complexity is compared at the archive's precision, so a run and its archived copy
    count the same episodes (a continuous teacher's draw at 0.99895 is 0.999 there)."""
    from analysis.collect import at_archive_precision
    t = cur[at_archive_precision(cur.complexity) >= at]
    return {"episodes": len(cur), "max_complexity": float(cur.complexity.max()),
            "target_episodes": len(t),
            "first_target_step": int(t.step.min()) if len(t) else None,
            "target_performance": float(t.performance.mean()) if len(t) else None}


def main(argv=None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path,
                    help="run folders (with curriculum.csv), under outputs/ or archived")
    args = ap.parse_args(argv)
    from analysis.collect import run_file
    rows = [target_episodes(r) for r in args.runs if run_file(r, "curriculum.csv")]
    if not rows:
        raise SystemExit("no curriculum.csv in the folders given")
    df = pd.DataFrame(rows).astype({"first_target_step": "Int64"})
    shown = df.astype(object).where(df.notna(), "never")
    print(shown.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    return df


if __name__ == "__main__":
    main()
