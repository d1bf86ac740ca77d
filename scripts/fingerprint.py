"""Train a fixed matrix of small runs and print the sha256 of each run's
``curriculum.csv`` and ``eval.csv``: the check that a refactor changed no result.

    python scripts/fingerprint.py OUT [--steps 4096] > before.txt   # on the old commit
    python scripts/fingerprint.py OUT2 > after.txt                   # on the new one
    diff before.txt after.txt                                        # nothing: unchanged

Every domain with friction, and the grid world and point maze with every other method
(RCG, HTS-CR, noise, one worker), each a few thousand steps with two evaluations; then
predator-prey for 100k steps (``LONG``), which two machines whose CNN kernels differ do
not reproduce alike (``scripts/kernel_check.py``).
"""

from __future__ import annotations

import argparse
import hashlib
from pathlib import Path

MATRIX = [
    *[(d, "method=friction_sampling") for d in ("gridworld", "point_maze", "directional_point_maze",
                                          "ant_maze", "hfo", "predator_prey")],
    *[(d, f"method={a}") for d in ("gridworld", "point_maze")
      for a in ("target", "uniform", "exponential", "rcg")],
    ("gridworld", "progression=linear"),
    ("gridworld", "method=friction_sampling noise=local"),
    ("gridworld", "method=friction_sampling noise=random"),
    ("point_maze", "method=exponential workers=1"),
    ("gridworld", "method=hts_cr"),
    *[("gridworld", f"method={t}") for t in ("alp_gmm", "spdl", "plr")],   # the teachers
]
# runs of their own length: predator-prey's CNN long enough for runs on two machines whose
# kernels differ (scripts/kernel_check.py) to part (100k steps: two evaluations past the
# first, where an archived run and a rerun elsewhere first differed)
LONG = [("predator_prey", "method=friction_sampling eval_every=51200", 102400)]


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16] if path.exists() else "absent"


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--steps", type=int, default=4096, help="total env steps per run")
    args = ap.parse_args(argv)
    from analysis.collect import eval_path, run_file
    from runner.compose import compose
    from runner.run import run
    for domain, overrides, steps in [(d, o, None) for d, o in MATRIX] + LONG:
        extra = overrides.split()
        # HTS-CR's search spends 10 runs: keep it a few seconds
        steps = steps or (args.steps // 2 if "method=hts_cr" in extra else args.steps)
        cfg = compose(f"domain={domain}", *extra, "budget=smoke", f"total_steps={steps}",
                      "progress_bar=false", "seed=3")
        out = args.out / domain / "_".join(o.replace("=", "-") for o in extra)
        run(cfg, out, quiet=True)
        # an HTS-CR run's logs are its final run's (final/)
        curriculum = run_file(out, "curriculum.csv") or out / "curriculum.csv"
        print(f"{domain:24s} {overrides:34s} curriculum {digest(curriculum)} "
              f"eval {digest(eval_path(out))}", flush=True)


if __name__ == "__main__":
    main()
