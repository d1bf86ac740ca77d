"""What the teachers trained on, quarter by quarter: per run and quarter of its budget, the
training episodes, their mean complexity, the share played near the target (``c`` at
least ``--high``, 0.9 by default; Uniform's share is 1 - high) and the domain's
performance measure there; and, where the run's ``teacher.csv`` logs PLR's buffer, the
share of episodes that were replays, the buffer's spread in ``c`` at the quarter's end and
the median level score. So where PLR (or ALP-GMM, SPDL) spent its episodes, and when the
target-like levels were played, is read from the runs, not guessed:

    python -m analysis.teacher_report results/runs/*/{plr_shared,alp_gmm,spdl,uniform}/seed=*
    make traces    # the archived runs of every teacher and of friction: results/teachers.csv

Printed (without ``--out``): the mean over seeds per domain, method and quarter."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from analysis.collect import at_archive_precision, run_file
from analysis.traces import budget_part, run_where
from runner.io import read_json

# PLR's buffer columns of ``teacher.csv`` -> this report's names
BUFFER = {"mean_c": "buffer_c", "sd_c": "buffer_sd_c", "score_q50": "score_median"}


def run_quarters(run: Path, parts: int = 4, high: float = 0.9) -> list[dict]:
    """One row per span of the run's budget (``total_steps`` in ``meta.json``)."""
    total = read_json(run / "meta.json")["total_steps"]
    cur = pd.read_csv(run_file(run, "curriculum.csv"))
    cur["part"] = budget_part(cur.step, total, parts)
    near = at_archive_precision(cur.complexity) >= high
    log = run_file(run, "teacher.csv")
    teacher = pd.read_csv(log) if log is not None else pd.DataFrame()
    plr = "replayed_share" in teacher
    if plr:
        teacher["part"] = budget_part(teacher.step, total, parts)
        # ``episodes`` counts a teacher's finished episodes so far; those finished in a
        # rollout are the levels it drew there (a reset draws as an episode ends), the
        # weights of its ``replayed_share`` (empty for a rollout that drew none)
        teacher["drawn"] = teacher.groupby("worker").episodes.diff().fillna(teacher.episodes)
    rows = []
    for part in range(parts):
        here = cur.part == part
        row = {"quarter": part + 1, "episodes": int(here.sum()),
               "mean_c": float(cur.complexity[here].mean()),
               "near_share": float(near[here].mean()) if here.any() else np.nan,
               "near_performance": float(cur.performance[here & near].mean())
               if (here & near).any() else np.nan}
        if plr:
            t = teacher[teacher.part == part]
            # the buffer's figures at the quarter's last logged rollout (one row per teacher)
            last = t[t.step == t.step.max()] if len(t) else t
            drew = t[t.replayed_share.notna() & (t.drawn > 0)]
            row["replayed"] = float(np.average(drew.replayed_share, weights=drew.drawn)) \
                if len(drew) else np.nan
            for col, name in BUFFER.items():
                row[name] = float(last[col].mean()) if len(last) else np.nan
        rows.append(row)
    return rows


def report(runs: list[Path], parts: int = 4, high: float = 0.9) -> pd.DataFrame:
    rows = []
    for run in runs:
        rows += [{**run_where(run), **r} for r in run_quarters(run, parts, high)]
    return pd.DataFrame(rows).sort_values(["domain", "method", "seed", "quarter"])


def main(argv=None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path,
                    help="run folders (with curriculum.csv and meta.json), archived or not")
    ap.add_argument("--parts", type=int, default=4, help="equal spans of the budget")
    ap.add_argument("--high", type=float, default=0.9,
                    help="complexities at least this count as near the target (default 0.9)")
    ap.add_argument("--out", type=Path, default=None, help="write every run's rows to this CSV")
    args = ap.parse_args(argv)
    if args.parts < 1:
        ap.error("--parts must be at least 1")
    if not 0.0 < args.high <= 1.0:
        ap.error("--high must be in (0, 1]")
    runs = [r for r in args.runs
            if (r / "meta.json").is_file() and run_file(r, "curriculum.csv") is not None]
    if not runs:
        raise SystemExit("no run folder with curriculum.csv and meta.json among those given")
    df = report(runs, args.parts, args.high)
    if args.out is not None:
        df.to_csv(args.out, index=False, float_format="%.4g")
        print(f"{df[['domain', 'method', 'seed']].drop_duplicates().shape[0]} runs -> {args.out}")
        return df
    means = df.drop(columns="seed").groupby(["domain", "method", "quarter"]).mean()
    print(means.to_string(float_format=lambda v: f"{v:.3f}"))
    return df


if __name__ == "__main__":
    main()
