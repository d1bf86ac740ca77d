"""The starting performance of friction's window, measured: for every domain at c = 0,
the performance (in the domain's own units) of an agent that takes no action, with a
random policy's beside it for reference, and the configured ``initial_performance``:

    python scripts/initial_performance.py [--domains gridworld ...] [--episodes 100]

"No action" is the zero action in the three mazes (no force, no torque). The grid world,
predator-prey and HFO have no such action; there the env holds the agent
(``hold_agent=True``): it stays in its cell, as a blocked move leaves it (grid world and
predator-prey), and the controlled attacker neither dashes nor kicks (HFO). A random
policy is not the reference: at c = 0 it often solves the easiest task (the point maze,
the grid world), so it would start the window at or past the target."""

from __future__ import annotations

import argparse

import numpy as np

import envs
from analysis.policy import measure

# deterministic no-action episodes: one episode measures them exactly
EXACT = {"gridworld", "point_maze", "directional_point_maze", "ant_maze", "hfo"}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--domains", nargs="+", default=list(envs.BUILT_IN))
    ap.add_argument("--episodes", type=int, default=100,
                    help="episodes per measurement (1 where no-action episodes are exact)")
    ap.add_argument("--c", type=float, default=0.0,
                    help="the complexity measured at (1: the target task, where predator-prey's "
                         "random survival is the low end of its table.range)")
    args = ap.parse_args(argv)
    out = {}
    print(f"at c = {args.c:g}")
    print(f"{'domain':<24}{'no action':>18}{'random policy':>20}{'configured':>12}  target")
    for d in args.domains:
        cfg = envs.domain_config(d)
        n_still = 1 if d in EXACT else args.episodes
        still = measure(d, "still", n_still, c=args.c)
        rand = measure(d, "random", args.episodes if d != "ant_maze" else min(args.episodes, 10),
                       c=args.c)
        out[d] = {"still": still, "random": rand}

        def fmt(v):
            return f"{v[0]:.2f}" + ("" if np.isnan(v[1]) else f" ± {v[1]:.2f}") + f" ({v[2]})"
        print(f"{d:<24}{fmt(still):>18}{fmt(rand):>20}{cfg.initial_performance:>12g}"
              f"  {cfg.target_performance:g}")
    return out


if __name__ == "__main__":
    main()
