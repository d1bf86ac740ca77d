"""The trace figures the notes quote, one row per run: the evaluation curve's peak (and
its step) and last value; the training episodes' mean complexity and mean performance in
each quarter of the budget; and, from ``analysis/target_episodes.py``, the first step at
the target and the episodes played there. It reads ``eval.csv``, ``curriculum.csv`` and
``meta.json`` only, so it works on the thinned archive as on ``outputs/``; for a seed the
archive keeps without its log, the training figures are those the archive computed from
the log in ``curriculum_summary.json`` (by quarter; none with other ``--parts``).

    python -m analysis.traces results/runs/ant_maze/friction_sampling/seed=*
    python -m analysis.traces outputs/predator_prey/*/seed=* --parts 5
    make traces    # every archived run, by quarter, with its wall time: results/traces.csv
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from analysis.collect import eval_path, run_file
from analysis.target_episodes import target_columns
from runner.folder import wall_whole
from runner.io import read_json


# the figures of curriculum_figures by QUARTERS, kept by the archive where it keeps no log
SUMMARY = "curriculum_summary.json"
QUARTERS = 4   # make traces' spans of the budget, and the summary's


def budget_part(step: pd.Series, total: int, parts: int) -> pd.Series:
    """Which of ``parts`` equal spans of a ``total``-step budget each env step falls in
    (0-based; a step at the budget's end counts in the last)."""
    return np.minimum((step * parts // total).astype(int), parts - 1)


def run_where(run: Path) -> dict:
    """A run folder's domain, method and seed, from its path (``<domain>/<method>/seed=N``)."""
    return {"domain": run.parent.parent.name, "method": run.parent.name,
            "seed": int(run.name.split("=")[1])}


def run_traces(run: Path, parts: int = QUARTERS) -> dict:
    """One run's row. The budget is the run's ``total_steps`` (``meta.json``), cut into
    ``parts`` equal spans by the env step an episode ended at."""
    ev = pd.read_csv(eval_path(run))
    peak = ev.loc[ev.metric.idxmax()]
    meta = read_json(run / "meta.json")
    row = {"run": str(run), "peak": float(peak.metric), "peak_step": int(peak.step),
           "end": float(ev.metric.iloc[-1]), "wall_seconds": meta.get("wall_seconds"),
           "wall_whole": wall_whole(meta), "attempts": meta.get("attempts"),
           "commit": str(meta.get("git_commit", ""))[:7]}
    cur_file = run_file(run, "curriculum.csv")
    if cur_file is not None:
        row.update(curriculum_figures(pd.read_csv(cur_file), meta["total_steps"], parts))
        return row
    kept = run_file(run, SUMMARY)   # a seed archived without its log (analysis/archive.py)
    if kept is not None:
        figures = read_json(kept)
        if figures.pop("parts") == parts:
            row.update(figures)
    return row


def curriculum_figures(cur: pd.DataFrame, total: int, parts: int = QUARTERS) -> dict:
    """A run's training figures from its ``curriculum.csv`` (read) and ``total_steps``:
    the mean complexity and performance of the episodes in each of ``parts`` equal spans
    of the budget (None where a span has none) and the target's figures
    (``analysis/target_episodes.py``)."""
    row = {}
    by_part = cur.groupby(budget_part(cur.step, total, parts))
    for name, col in (("c", "complexity"), ("perf", "performance")):
        means = by_part[col].mean().reindex(range(parts))
        row.update({f"{name}_{i + 1}": None if np.isnan(v) else float(v)
                    for i, v in means.items()})
    target = target_columns(cur)
    row.update({k: target[k] for k in ("episodes", "target_episodes", "first_target_step",
                                       "target_performance")})
    return row


def main(argv=None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path,
                    help="run folders (with eval.csv and meta.json), under outputs/ or archived")
    ap.add_argument("--parts", type=int, default=QUARTERS,
                    help="equal spans of the budget for the training means (default: quarters)")
    ap.add_argument("--out", type=Path, default=None,
                    help="write every run's row to this CSV (domain, method, seed first) "
                         "instead of printing the runs side by side")
    args = ap.parse_args(argv)
    if args.parts < 1:
        ap.error("--parts must be at least 1")
    runs = [r for r in args.runs if eval_path(r).is_file() and (r / "meta.json").is_file()]
    if not runs:
        raise SystemExit("no run folder with eval.csv and meta.json among those given")
    df = pd.DataFrame([run_traces(r, args.parts) for r in runs])
    if "first_target_step" in df:
        df = df.astype({"first_target_step": "Int64"})
    if args.out is not None:
        where = pd.DataFrame([run_where(r) for r in runs])
        table = pd.concat([where, df.drop(columns="run")], axis=1)
        table.sort_values(["domain", "method", "seed"]).to_csv(args.out, index=False,
                                                                float_format="%.4g")
        print(f"{len(table)} runs -> {args.out}")
        return df
    shown = df.astype(object).where(df.notna(), "—")
    shown.index = [f"{r.parent.name}/{r.name}" for r in runs]
    print(shown.drop(columns="run").T.to_string(float_format=lambda v: f"{v:.3f}"))
    return df


if __name__ == "__main__":
    main()
