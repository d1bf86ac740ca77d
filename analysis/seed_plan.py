"""The seeds to add where a number can still change a verdict:

    python -m analysis.seed_plan [--runs results/runs] [--cap 40]     # make seed-plan

For every comparison the claims make (``analysis.claims``) that is open, not separable
or not shown, and every pair of Table 5 methods the paper separates and this
reproduction does not, the seeds per cell that would decide it at 80% power (from the
observed spreads and difference). Cheapest first, each comparison's two cells are
raised to that count while the plan's cost stays within ``--cap`` core-hours (a run's
cost: the median wall time of its cell's archived runs, or of its domain's per budget
T); an open comparison (a cell with no run) gets the table's own seeds. The grid world
is left out: its cells go to the paper's 50 seeds at its recalibrated budget, a plan of
its own. Seeds are added in order (5, 6, 7, ...): none is chosen by its result.

Writes ``results/plans/seeds.txt``: one sweep per cell, ``method=<m> domain=<d>
seed=range(<have>,<want>) budget=quick``, which ``make status`` reads like every plan,
and, as comments, the comparisons the cap leaves undecided with the seeds they need."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import pandas as pd

from analysis.claims import BEATS, NOT_SEPARABLE, NOT_SHOWN, OPEN, decide, needed
from analysis.collect import add_runs_argument, default_sources, load_for_cli
from analysis.layout import TABLES, runs_of, seeds
from analysis.stats import order, welch

REPO = Path(__file__).resolve().parents[1]
PLAN = REPO / "results" / "plans" / "seeds.txt"
CAP_HOURS = 40.0           # beyond the grid world's 50 seeds
LEFT_OUT = ("gridworld",)  # planned apart, at the paper's 50 seeds


def comparisons(df: pd.DataFrame) -> list[dict]:
    """Every comparison still undecided: the claims' and Table 5's orderings the paper
    separates, each with its cells (table, method, domain) and the seeds they need."""
    from analysis.tables import cells, claim_cells, paper_cells, resolve
    ours, _, _ = claim_cells(df)
    decide(ours)
    out = []
    for table, a, b, domain, verdict, n in ours.compared:
        if verdict in (OPEN, NOT_SEPARABLE, NOT_SHOWN):
            out.append({"what": f"{table}: {a} vs {b} on {domain}", "verdict": verdict,
                        "cells": [(table, a, domain), (table, b, domain)], "n": n})
    spec = resolve(df, TABLES["sota"])
    mine, theirs = cells(df, spec), paper_cells("sota", spec)
    rows = [m for m, _ in spec["rows"]]
    for domain in spec["domains"]:
        for i, a in enumerate(rows):
            for b in rows[i + 1:]:
                pa, pb, va, vb = theirs.get((a, domain)), theirs.get((b, domain)), \
                    mine.get((a, domain)), mine.get((b, domain))
                if not (isinstance(pa, tuple) and isinstance(pb, tuple)) or order(pa, pb) == "overlap":
                    continue
                if not (isinstance(va, tuple) and isinstance(vb, tuple)):
                    n, verdict = None, OPEN
                else:
                    _, lo, hi = welch(va, vb)
                    if not (math.isnan(lo) or lo <= 0 <= hi):
                        continue   # decided
                    n, verdict = needed(va, vb, domain, BEATS), NOT_SEPARABLE
                out.append({"what": f"sota: {a} vs {b} on {domain} (the paper separates them)",
                            "verdict": verdict, "cells": [("sota", a, domain), ("sota", b, domain)],
                            "n": n})
    return out


def run_hours(df_traces: pd.DataFrame, method: str, domain: str) -> float:
    """One run's core-hours: its cell's median wall time, else its domain's per budget T
    (HTS-CR's 10 T)."""
    got = df_traces[(df_traces.domain == domain) & (df_traces.method == method)].wall_seconds
    if got.notna().any():
        return float(got.median()) / 3600
    dom = df_traces[(df_traces.domain == domain) & ~df_traces.method.str.startswith("hts_cr")]
    scale = 10.0 if method.startswith("hts_cr") else 1.0
    return scale * float(dom.wall_seconds.median()) / 3600 if dom.wall_seconds.notna().any() else math.inf


def plan(df: pd.DataFrame, traces: pd.DataFrame, cap: float = CAP_HOURS) -> dict:
    """``{"add": {(method, domain): (have, want)}, "hours": ..., "left": [...]}``."""
    have = df.groupby(["method", "domain"]).seed.nunique().to_dict()
    want: dict = {}
    hours, left = 0.0, []

    def cost(targets: dict) -> float:
        return sum(max(0, n - max(want.get(k, 0), have.get(k, 0))) * run_hours(traces, *k)
                   for k, n in targets.items())

    todo = []
    for c in comparisons(df):
        keys = [(runs_of(m), d) for t, m, d in c["cells"] if d not in LEFT_OUT]
        if len(keys) < len(c["cells"]):
            continue
        if c["verdict"] == OPEN:
            n = {k: seeds(t, runs_of(m), d) for (t, m, d), k in zip(c["cells"], keys)}
        elif c["n"] is None:
            left.append((c["what"], "no n: at the observed difference no seed count decides it"))
            continue
        else:
            n = {k: c["n"] for k in keys}
        todo.append((cost(n), c, n))
    for _, c, n in sorted(todo, key=lambda x: x[0]):
        extra = cost(n)
        if hours + extra <= cap:
            hours += extra
            for k, v in n.items():
                want[k] = max(want.get(k, 0), v)
        else:
            left.append((c["what"], f"{max(n.values())} seeds a cell, {extra:.1f} core-hours"))
    add = {k: (have.get(k, 0), v) for k, v in want.items() if v > have.get(k, 0)}
    return {"add": add, "hours": hours, "left": left}


def text(p: dict, cap: float) -> str:
    lines = ["# Seeds to add where a verdict can still change (analysis/seed_plan.py; make seed-plan)",
             f"# Cap: {cap:g} core-hours beyond the grid world's 50 seeds (planned apart); "
             f"this plan: {p['hours']:.1f}.",
             "# Each line is one sweep: python train.py -m <line> progress_bar=false "
             "hydra/launcher=joblib hydra.launcher.n_jobs=2"]
    for (method, domain), (a, b) in sorted(p["add"].items(), key=lambda kv: (kv[0][1], kv[0][0])):
        lines.append(f"method={method} domain={domain} seed=range({a},{b}) budget=quick")
    if p["left"]:
        lines.append("# Undecided within the cap:")
        lines += [f"#   {what}: {why}" for what, why in p["left"]]
    return "\n".join(lines) + "\n"


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_runs_argument(ap)
    ap.add_argument("--cap", type=float, default=CAP_HOURS, help="core-hours the plan may cost")
    ap.add_argument("--traces", type=Path, default=REPO / "results" / "traces.csv")
    ap.add_argument("--out", type=Path, default=PLAN)
    args = ap.parse_args(argv)
    df, _ = load_for_cli(args.runs or default_sources(), "make seed-plan")
    p = plan(df, pd.read_csv(args.traces), args.cap)
    args.out.write_text(text(p, args.cap))
    print(f"{len(p['add'])} cells to raise, {p['hours']:.1f} core-hours -> {args.out}; "
          f"{len(p['left'])} comparisons undecided within the cap")
    return p


if __name__ == "__main__":
    main()
