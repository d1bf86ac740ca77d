"""A domain's quick budget from the Uniform reference's long runs (docs/design.md,
"Budgets"), a rule that looks at none of the compared curricula:

    python train.py -m +experiment=calibrate_budget domain=<d> hydra/launcher=joblib hydra.launcher.n_jobs=2
    python -m analysis.calibrate_budget calibration/<d>/uniform

The calibration runs train to the domain's ``calibration.cap``. The calibration's length
is the shortest of ``calibration.steps``, twice that, four times ..., and the cap, at
which Uniform has learned something and its evaluations have plateaued (``plateau``); a
prefix of a longer Uniform run is the shorter run, since nothing Uniform or PPO does
depends on the run's length. On that length, quick = 2 x the first env step at which
Uniform's mean evaluation (over its seeds) reaches 90% of its own final level (the mean
of its last 3 evaluations), rounded up to a multiple of ``--round`` steps; the length
itself where Uniform's final level is not above its first evaluation (nothing it learned
lasted). A calibration that never plateaus gives its budget at the cap, and says so.

A calibration still training (or stopped) is decided on the lengths it has reached: its
evaluations up to a length are those its finished run would have, so a length that
plateaus gives the finished run's budget; one that has not yet plateaued leaves it
undecided until the run reaches the next length (``steps`` of the config: the cap).

Calibrations whose training code (meta.json's ``code_hash``) is not today's are refused:
``--any-code`` reports on them without setting a budget."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from omegaconf import OmegaConf
from scipy import stats

from analysis.stats import curves
from runner.folder import REPO, run_folders
from runner.io import code_hash, read_json

TAIL = 1 / 3     # the plateau test's window: the last third of the calibration's steps
RISE = 0.10      # plateaued: the rise over that window, at its 95% upper bound, is at most
                 # this share of the final level
MIN_DOF = 5      # fewer evaluations in the window than seeds + 6: too few to tell, not passed


def plateau(table: pd.DataFrame, tail: float = TAIL, rise: float = RISE) -> dict:
    """Whether Uniform has stopped rising: the slope of its evaluations over the last
    ``tail`` of the steps, fitted within seeds (each seed's points less their own mean,
    so one seed's higher level is not a slope) on every seed's evaluations, and the
    window's rise at the slope's one-sided 95% upper bound (t, n - seeds - 1 degrees of
    freedom) held against ``rise`` x the final level. Noise widens the bound, so a noisy
    curve does not pass by chance, and a window of many evaluations keeps one evaluation
    from deciding it (one of fewer than :data:`MIN_DOF` degrees of freedom never
    passes). ``table``: step x seed evaluations (``analysis.stats.curves``)."""
    steps = table.index.to_numpy(dtype=float)
    window = table[steps >= steps[0] + (1 - tail) * (steps[-1] - steps[0])]
    x = window.index.to_numpy(dtype=float)[:, None] - window.index.to_numpy(dtype=float).mean()
    y = window.to_numpy(dtype=float)
    y = y - y.mean(axis=0)
    x = np.broadcast_to(x, y.shape)
    slope = float((x * y).sum() / (x * x).sum())
    dof = y.size - y.shape[1] - 1
    resid = y - slope * x
    se = math.sqrt(float((resid ** 2).sum()) / max(dof, 1) / float((x * x).sum()))
    span = float(window.index[-1] - window.index[0])
    upper = (slope + stats.t.ppf(0.95, dof) * se) * span if dof >= MIN_DOF else math.inf
    final = float(table.mean(axis=1).iloc[-3:].mean())
    return {"slope": slope, "rise": slope * span, "rise_upper": upper, "final": final,
            "points": int(y.size), "passed": upper <= rise * abs(final)}


def budget(mean: pd.Series, cap: int, factor: float = 2.0, share: float = 0.9,
           last: int = 3, round_to: int = 50_000) -> dict:
    """The rule on one mean evaluation curve (index: env steps)."""
    final = float(mean.iloc[-last:].mean())
    first = float(mean.iloc[0])
    if not final > first:
        return {"final": final, "first": first, "reached": None, "quick": cap,
                "why": "Uniform's final level is not above its first evaluation: the length"}
    reached = int(mean.index[(mean >= share * final).to_numpy().argmax()])
    quick = int(math.ceil(factor * reached / round_to) * round_to)
    why = f"{factor:g} x the first step at {share:.0%} of the final level"
    if quick > cap:
        why += f" ({quick:,}) is past the calibration's length: the length"
    return {"final": final, "first": first, "reached": reached, "quick": min(quick, cap),
            "why": why}


def lengths(first: int, cap: int) -> list[int]:
    """first, 2 first, 4 first, ... below the cap, then the cap."""
    out = []
    while first < 0.99 * cap:   # a cap a rollout past a doubled length is that length
        out.append(first)
        first *= 2
    return [*out, cap]


def calibrate(table: pd.DataFrame, first: int, cap: int, round_to: int = 50_000,
              reach: int | None = None) -> dict:
    """The shortest length at which Uniform has learned (its final level above its first
    evaluation) and plateaued, or the cap; the rule's budget on it. ``reach``: the step
    every seed's evaluations have reached when the calibration is unfinished (default:
    the cap); a length past it is not tested and, if none before it passes, the result
    is undecided (``quick`` None, ``next`` the length that would decide it)."""
    reach = cap if reach is None else reach
    test = None
    for n in lengths(first, cap):
        if n > reach:
            return {"quick": None, "length": None, "next": n, "plateau": test,
                    "why": f"undecided: trained to {reach:,} of {cap:,} steps, the next "
                           f"length tested {n:,}"}
        part = table[table.index <= n]
        test = plateau(part)
        mean = part.mean(axis=1)
        test["passed"] &= bool(mean.iloc[-3:].mean() > mean.iloc[0])  # not a flat start
        if test["passed"]:
            break
    res = budget(table[table.index <= n].mean(axis=1), cap=n, round_to=round_to)
    res.update(length=n, plateau=test)
    if not test["passed"]:
        res["why"] += "; no plateau by the cap: a budget from a failed calibration"
    return res


def load(folder: Path, any_code: bool) -> tuple[pd.DataFrame, dict, int | None]:
    """The calibration runs' evaluations (step x seed), their shared meta, and the step
    every seed has reached if one of them is unfinished (None when all are finished; the
    table is then cut there, so no seed's curve is held past its last evaluation)."""
    frames, configs, today, reach = [], [], code_hash(REPO), None
    for run in run_folders(folder, "seed=*"):
        meta = read_json(run / "meta.json")
        if meta.get("code_hash") != today and not any_code:
            sys.exit(f"{run} trained with other code (code_hash {meta.get('code_hash')}, today "
                     f"{today}): rerun the calibration, or report on it with --any-code")
        evals = pd.read_csv(run / "eval.csv")
        if meta.get("status") != "finished":
            last = int(evals.step.max()) if len(evals) else 0
            print(f"{run}: not finished, decided on its first {last:,} steps", file=sys.stderr)
            reach = last if reach is None else min(reach, last)
        frames.append(evals.assign(seed=run.name))
        configs.append(meta)
    if not frames:
        sys.exit(f"no calibration run under {folder}")
    table = curves(pd.concat(frames))
    return (table if reach is None else table[table.index <= reach]), configs[0], reach


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", type=Path, help="calibration/<domain>/uniform")
    ap.add_argument("--first", type=int, help="the first length tested (default: the domain's "
                    "calibration.steps, read from the runs' config.yaml)")
    ap.add_argument("--round", type=int, default=50_000, dest="round_to")
    ap.add_argument("--any-code", action="store_true",
                    help="report on runs of other training code (sets no budget)")
    args = ap.parse_args(argv)
    table, meta, reach = load(args.folder, args.any_code)
    cap = int(table.index[-1])
    config = run_folders(args.folder, "seed=*")[0] / "config.yaml"
    config = OmegaConf.load(config) if config.exists() else None
    if reach is not None:   # unfinished: the lengths run to the cap it trains to
        cap = int(config.total_steps) if config is not None else cap
    first = args.first
    if first is None:
        first = int(config.domain.calibration.steps) if config is not None else cap
    res = calibrate(table, first=first, cap=cap, round_to=args.round_to, reach=reach)
    mean, test = table.mean(axis=1), res["plateau"]
    print(f"{args.folder}: {table.shape[1]} seeds ({', '.join(table.columns)}), to "
          f"{int(table.index[-1]):,} steps{'' if reach is None else f' of {cap:,}, unfinished'}"
          f", code {meta.get('code_hash')}, commit {meta.get('git_commit')}")
    tested = [n for n in lengths(first, cap) if reach is None or n <= reach]
    said = "" if test is None else (
        f"{'plateaus' if test['passed'] else 'does not plateau'} (rise over its last third "
        f"{test['rise']:+.3f}, 95% upper {test['rise_upper']:+.3f}, against {RISE:.0%} of the "
        f"final level {test['final']:.3f}; {test['points']} evaluations)")
    if res["length"] is None:
        print(f"  lengths tested {', '.join(f'{n:,}' for n in tested) or 'none yet'}"
              f"{f': {tested[-1]:,} ' + said if tested else ''}")
        print(f"quick budget: {res['why']}")
        return res
    print(f"  lengths tested {', '.join(f'{n:,}' for n in tested)}: {res['length']:,} {said}")
    print(f"  mean evaluation: first {res['first']:.3f}, final level {res['final']:.3f} "
          f"(mean of the last 3), peak {mean.max():.3f} at {int(mean.idxmax()):,}")
    if res["reached"] is not None:
        print(f"  90% of the final level first reached at {res['reached']:,} steps")
    verdict = "(other code: no budget)" if meta.get("code_hash") != code_hash(REPO) else ""
    print(f"quick budget: {res['quick']:,} ({res['why']}) {verdict}".rstrip())
    return res


if __name__ == "__main__":
    main()
