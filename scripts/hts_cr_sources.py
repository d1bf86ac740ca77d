"""HTS-CR's final runs, phase by phase: for each source of the chosen curriculum and the
target, the training episodes played there and their mean performance (the domain's
measure: success in the mazes and HFO, survival in predator-prey, the clipped return in
the grid world) over the phase's first and last fifth, so which jumps between sources PPO
bridges within a phase, and which it does not, is read, not guessed:

    python scripts/hts_cr_sources.py results/runs/*/hts_cr/seed=* --out results/hts_cr_sources.csv

It reads each run's final run (``final/curriculum.csv``, or its archived ``.gz``)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from analysis.collect import run_file  # noqa: E402


def phases(run: Path) -> list[dict]:
    """One row per phase of the run's final run, in training order."""
    log = run_file(run, "curriculum.csv")
    if log is None or not (Path(run) / "final").is_dir():
        return []
    cur = pd.read_csv(log).sort_values("step")
    rows = []
    # a schedule's phases follow each other: a new phase starts where the complexity changes
    phase = (cur.complexity != cur.complexity.shift()).cumsum()
    for k, (_, g) in enumerate(cur.groupby(phase, sort=True)):
        fifth = max(1, len(g) // 5)
        rows.append({"domain": run.parent.parent.name, "seed": int(run.name.split("=")[1]),
                     "phase": k + 1, "complexity": float(g.complexity.iloc[0]),
                     "from_step": int(g.step.iloc[0]), "to_step": int(g.step.iloc[-1]),
                     "episodes": len(g), "first_fifth": float(g.performance.iloc[:fifth].mean()),
                     "last_fifth": float(g.performance.iloc[-fifth:].mean())})
    return rows


def main(argv=None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path, help="HTS-CR run folders")
    ap.add_argument("--out", type=Path, help="write the rows to this CSV")
    args = ap.parse_args(argv)
    df = pd.DataFrame([r for run in args.runs for r in phases(run)])
    if df.empty:
        raise SystemExit("no HTS-CR final run (final/curriculum.csv) among those given")
    if args.out:
        df.to_csv(args.out, index=False, float_format="%.4g")
        print(f"{len(df)} phases of {df.groupby(['domain', 'seed']).ngroups} final runs -> {args.out}")
    else:
        print(df.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    return df


if __name__ == "__main__":
    main()
