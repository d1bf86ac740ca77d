"""Does this machine train an archived run as the machine that ran it did? Rerun the run
(today's config of its method, domain, seed and budget, refused where the archived
``config.yaml`` trained with other values) into a scratch folder up to its evaluation at
``--until`` env steps, stop it there, and set each evaluation beside the archived one.

    python scripts/rerun_check.py results/runs/predator_prey/friction_sampling/seed=0
    python scripts/rerun_check.py results/runs/point_maze/uniform/seed=2 --until 400000

Same numbers at every evaluation and the same training episodes (``curriculum.csv``, as
the archive keeps it): this machine computes the run as its own did (a full rerun would
then be the archived run). A first evaluation alike and a later one not, with training
episodes that part: the training diverged, as it does where two machines' numerical
kernels differ (``scripts/kernel_check.py``; predator-prey's CNN under oneDNN). The same
training with other evaluations: the evaluation changed (runs evaluated before batched
evaluation, ``scripts/eval_agreement.py``). The last lines are the
machine each ran on (``runner.io.machine``; runs archived before it was recorded: unknown).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[1]
# the child: the config to rerun, trained by the runner into the scratch folder
CHILD = ("import sys; from omegaconf import OmegaConf; from runner.run import run; "
         "run(OmegaConf.load(sys.argv[1]), out_dir=sys.argv[2], quiet=True)")


def todays_config(run: Path, scratch: Path):
    """Today's config of the archived run's method, domain, seed and budget, out_dir the
    scratch folder; SystemExit naming the values where the archived run trained with
    others (an earlier budget, a changed default): its rerun would be another run."""
    from omegaconf import OmegaConf

    from runner.compose import compose
    from runner.folder import trained_otherwise
    from runner.identity import migrate
    saved = migrate(OmegaConf.to_container(OmegaConf.load(run / "config.yaml"), resolve=True))
    budget = (saved.get("budget") or {}).get("name")
    cfg = compose(f"method={saved['method']}", f"domain={saved['domain']['name']}",
                  f"seed={saved['seed']}", *([f"budget={budget}"] if budget else []),
                  f"out_dir={scratch}", "progress_bar=false")
    changed = trained_otherwise(cfg, run)
    if changed:
        raise SystemExit(f"{run} trained with values today's config does not give "
                         f"({'; '.join(changed[:6])}): a rerun would be another run")
    return cfg


def _evals(path: Path) -> pd.DataFrame | None:
    try:
        return pd.read_csv(path)
    except (OSError, pd.errors.EmptyDataError):
        return None


def rerun(run: Path, until: int, scratch: Path, poll: float = 2.0) -> pd.DataFrame:
    """The rerun's evaluations up to the first at ``until`` steps or past it (the child
    stopped there), or all of them where the run ends first."""
    from omegaconf import OmegaConf
    scratch.mkdir(parents=True, exist_ok=True)
    request = scratch.with_name(f"{scratch.name}.yaml")
    OmegaConf.save(todays_config(run, scratch), request, resolve=True)
    env = {**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "disable")}
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(request), str(scratch)],
                             cwd=REPO, env=env)
    try:
        while child.poll() is None:
            got = _evals(scratch / "eval.csv")
            if got is not None and len(got) and got.step.max() >= until:
                break
            time.sleep(poll)
    finally:
        if child.poll() is None:
            child.terminate()
            child.wait()
    got = _evals(scratch / "eval.csv")
    if got is None:
        raise SystemExit(f"{run}: the rerun wrote no evaluation (exit {child.returncode})")
    return got[got.step <= max(until, got.step.min())] if len(got) else got


def compare(archived: pd.DataFrame, rerun: pd.DataFrame) -> pd.DataFrame:
    """Each evaluation of the rerun beside the archived one at the same step."""
    both = rerun[["step", "metric"]].merge(archived[["step", "metric"]], on="step",
                                           how="left", suffixes=("_rerun", "_archived"))
    both["same"] = both.metric_rerun == both.metric_archived
    return both[["step", "metric_archived", "metric_rerun", "same"]]


def same_training(archived_log: Path, rerun_log: Path) -> tuple[int, int, int | None]:
    """The rerun's training episodes (``curriculum.csv``, the columns and precision the
    archive keeps) against the archived run's: (episodes alike, episodes compared, the
    env step of the first that differs or None). Evaluations can differ where training
    does not (evaluated before evaluation was batched; ``scripts/eval_agreement.py``)."""
    from analysis.archive import THIN
    from analysis.collect import at_archive_precision
    columns = THIN["curriculum.csv"]
    a, b = (pd.read_csv(f)[columns] for f in (archived_log, rerun_log))
    n = min(len(a), len(b))
    a, b = (d.iloc[:n].apply(at_archive_precision).reset_index(drop=True) for d in (a, b))
    differs = ~(a == b).all(axis=1)
    first = int(b.step[differs].iloc[0]) if differs.any() else None
    return int(n - differs.sum()), n, first


def main(argv=None) -> pd.DataFrame:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path, help="an archived (or finished) run folder")
    ap.add_argument("--until", type=int, default=None,
                    help="env steps to rerun to (default: the run's second evaluation after 0)")
    ap.add_argument("--keep", type=Path, default=None, help="rerun here, kept (default: a "
                    "temporary folder, removed)")
    args = ap.parse_args(argv)
    archived = pd.read_csv(args.run / "eval.csv")
    until = args.until if args.until is not None else int(archived.step.iloc[min(2, len(archived) - 1)])
    from analysis.collect import run_file
    with tempfile.TemporaryDirectory() as tmp:
        scratch = args.keep or Path(tmp) / "rerun"
        table = compare(archived, rerun(args.run, until, scratch))
        log = run_file(args.run, "curriculum.csv")
        training = (same_training(log, scratch / "curriculum.csv")
                    if log and (scratch / "curriculum.csv").exists() else None)
    print(table.to_string(index=False))
    parted = table[~table.same]
    print(f"{len(table) - len(parted)} of {len(table)} evaluations the same"
          + (f"; first differs at step {int(parted.step.iloc[0])}" if len(parted) else ""))
    if training is None:
        print("training episodes: no curriculum.csv to compare")
    else:
        alike, n, first = training
        print(f"training episodes: {alike} of {n} the same (step, worker, complexity, "
              "performance)" + (f"; first differs at step {first}" if first is not None else ""))
    from runner.io import machine
    meta = json.loads((args.run / "meta.json").read_text())
    print(f"archived on: {json.dumps(meta.get('machine') or 'unknown (not recorded then)')}")
    print(f"rerun on:    {json.dumps(machine())}")
    return table


if __name__ == "__main__":
    main()
