"""A domain's quick budget from the Uniform reference's long runs (docs/design.md,
"Budgets"), a rule that looks at none of the compared curricula:

    python train.py -m +experiment=calibrate_budget domain=<d> hydra/launcher=joblib hydra.launcher.n_jobs=2
    python scripts/calibrate_budget.py calibration/<d>/uniform

quick = 2 x the first env step at which Uniform's mean evaluation (over its seeds)
reaches 90% of its own final level (the mean of its last 3 evaluations), rounded up to
a multiple of ``--round`` steps; the run length (the cap) where Uniform's final level is
not above its first evaluation (nothing it learned lasted)."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from analysis.stats import curves  # noqa: E402
from runner.folder import run_folders  # noqa: E402


def budget(mean: pd.Series, cap: int, factor: float = 2.0, share: float = 0.9,
           last: int = 3, round_to: int = 50_000) -> dict:
    """The rule on one mean evaluation curve (index: env steps)."""
    final = float(mean.iloc[-last:].mean())
    first = float(mean.iloc[0])
    if not final > first:
        return {"final": final, "first": first, "reached": None, "quick": cap,
                "why": "Uniform's final level is not above its first evaluation: the cap"}
    reached = int(mean.index[(mean >= share * final).to_numpy().argmax()])
    quick = int(math.ceil(factor * reached / round_to) * round_to)
    why = f"{factor:g} x the first step at {share:.0%} of the final level"
    if quick > cap:
        why += f" ({quick:,}) is past the calibration's length: the cap"
    return {"final": final, "first": first, "reached": reached, "quick": min(quick, cap),
            "why": why}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", type=Path, help="calibration/<domain>/uniform")
    ap.add_argument("--round", type=int, default=50_000, dest="round_to")
    args = ap.parse_args(argv)
    frames, caps = [], []
    for run in run_folders(args.folder, "seed=*"):
        meta = pd.read_json(run / "meta.json", typ="series")
        if meta.get("status") != "finished":
            print(f"skipped {run}: not finished", file=sys.stderr)
            continue
        frames.append(pd.read_csv(run / "eval.csv").assign(seed=run.name))
        caps.append(int(meta["total_steps"]))
    if not frames:
        sys.exit(f"no finished calibration run under {args.folder}")
    df = pd.concat(frames)
    mean = curves(df).mean(axis=1)
    res = budget(mean, cap=max(caps), round_to=args.round_to)
    print(f"{args.folder}: {len(frames)} seeds ({', '.join(f.seed.iloc[0] for f in frames)}), "
          f"{max(caps):,} steps each")
    print(f"  mean evaluation: first {res['first']:.3f}, final level {res['final']:.3f} "
          f"(mean of the last 3), peak {mean.max():.3f} at {int(mean.idxmax()):,}")
    if res["reached"] is not None:
        print(f"  90% of the final level first reached at {res['reached']:,} steps")
    print(f"quick budget: {res['quick']:,} ({res['why']})")
    return res


if __name__ == "__main__":
    main()
