"""HTS-CR's runs, read from their files: per run, the search's best curriculum and score
beside its final run's last and best evaluation, the first layout's final run (fixed
phases, kept in ``results/archive/hts_cr_final_fixed/``) beside today's (``finals``); and
its final run phase by phase (``phases``): for each source of the chosen curriculum and
the target, the training episodes played there and their mean performance (the domain's
measure: success in the mazes and HFO, survival in predator-prey, the clipped return in
the grid world) over the phase's first and last fifth, so which jumps between sources PPO
bridges within a phase, and which it does not, is read, not guessed:

    python -m analysis.hts_cr_report results/runs/*/hts_cr/seed=* --out results/hts_cr

writes ``results/hts_cr_finals.csv`` and ``results/hts_cr_phases.csv``. A search that has
scored no curriculum yet (an unfinished one, archived with its first scoring runs) has no
row: it is named and left out."""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from analysis.collect import best_scored, run_file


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
        rows.append({"domain": run.parent.parent.name, "method": run.parent.name,
                     "seed": int(run.name.split("=")[1]),
                     "phase": k + 1, "complexity": float(g.complexity.iloc[0]),
                     "from_step": int(g.step.iloc[0]), "to_step": int(g.step.iloc[-1]),
                     "episodes": len(g), "first_fifth": float(g.performance.iloc[:fifth].mean()),
                     "last_fifth": float(g.performance.iloc[-fifth:].mean())})
    return rows


FIXED = Path("results/archive/hts_cr_final_fixed")


def finals(run: Path, fixed_root: Path = FIXED) -> dict:
    """One run's search result and its final runs' evaluations (NaN where absent)."""
    log = pd.read_csv(Path(run) / "hts_cr_search.csv")
    best = best_scored(log)
    rel = Path(*Path(run).parts[-3:])
    row = {"domain": rel.parts[0], "method": rel.parts[1], "seed": int(rel.parts[2].split("=")[1]),
           "best_curriculum": best.curriculum, "best_score": float(best.score),
           "scores": len(log)}
    for name, ev in (("fixed", fixed_root / rel / "eval.csv"), ("scored", Path(run) / "final" / "eval.csv")):
        if not ev.exists() and name == "fixed" and not (Path(run) / "final").exists():
            ev = Path(run) / "eval.csv"   # not replaced yet: the first layout's, in place
        got = pd.read_csv(ev) if ev.exists() else None
        row[f"{name}_last"] = float(got.metric.iloc[-1]) if got is not None else float("nan")
        row[f"{name}_best"] = float(got.metric.max()) if got is not None else float("nan")
    return row


def has_score(run: Path) -> bool:
    """Whether the run's search has scored a curriculum (its log has a choice)."""
    try:
        best_scored(pd.read_csv(Path(run) / "hts_cr_search.csv"))
    except ValueError:
        return False
    return True


def main(argv=None) -> tuple[pd.DataFrame, pd.DataFrame]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path, help="HTS-CR run folders")
    ap.add_argument("--out", type=Path, help="write <out>_finals.csv and <out>_phases.csv")
    args = ap.parse_args(argv)
    runs = [r for r in args.runs if (r / "hts_cr_search.csv").exists()]
    if not runs:
        raise SystemExit("no HTS-CR run (hts_cr_search.csv) among those given")
    unscored = [r for r in runs if not has_score(r)]
    if unscored:
        print(f"left out {len(unscored)} searches that have scored no curriculum yet: "
              + ", ".join("/".join(r.parts[-3:]) for r in unscored))
    runs = [r for r in runs if r not in unscored]
    if not runs:
        raise SystemExit("no HTS-CR search among those given has scored a curriculum")
    table = pd.DataFrame([finals(r) for r in runs])
    steps = pd.DataFrame([r for run in runs for r in phases(run)])
    if args.out:
        for name, df in (("finals", table), ("phases", steps)):
            path = args.out.with_name(f"{args.out.name}_{name}.csv")
            df.to_csv(path, index=False, float_format="%.4g")
            print(f"{len(df)} rows -> {path}")
    else:
        print(table.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
        if not steps.empty:
            print(steps.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    return table, steps


if __name__ == "__main__":
    main()
