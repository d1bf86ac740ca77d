"""Reverse Curriculum Generation's random walks and iterations, per maze:

    python scripts/rcg_walks.py [--domains point_maze ...] [--walks 200] [--repeats 1 4 8]

For each maze, walks of T_B = ``baseline.walk_length`` random decisions (SampleNearby's,
through the runner's own ``Walker``) from starts drawn uniformly over the free space,
each decision held for ``action_repeat`` env steps: the mean, spread and quartiles of a
walk's farthest path distance from its start, in cells (continuous, along the corridor).
Then the iteration arithmetic at the quick budget (``runner.rcg.iteration_plan``)."""

from __future__ import annotations

import argparse

import numpy as np

from runner.compose import compose as compose_config
from runner.rcg import Walker, iteration_plan

MAZES = ("point_maze", "directional_point_maze", "ant_maze")


def compose(domain: str, *overrides):
    """The maze's config with RCG selected."""
    return compose_config(f"domain={domain}", "baseline=rcg", "progression=none", *overrides)


def farthest(domain: str, repeat: int, walks: int, length: int, seed: int = 0) -> np.ndarray:
    """Each walk's farthest path distance (cells) from its start."""
    walker = Walker(domain, {}, repeat)
    env = walker.env
    lay = env.layout
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(walks):
        start = tuple(env.sample_uniform_start(rng))
        d0 = lay.path_distance(start)
        states = walker(start, length, rng)
        out.append(max((abs(lay.path_distance(s) - d0) for s in states), default=0.0))
    return np.array(out)


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--domains", nargs="+", default=list(MAZES), choices=MAZES)
    ap.add_argument("--walks", type=int, default=200)
    ap.add_argument("--repeats", type=int, nargs="*", default=None,
                    help="action repeats to compare (default: 1 and the configured one)")
    args = ap.parse_args(argv)
    res = {}
    for d in args.domains:
        cfg = compose(d)
        b = cfg.baseline
        configured = int(b.walk_action_repeat)
        repeats = args.repeats or sorted({1, configured})
        print(f"{d}: walks of T_B = {b.walk_length} random decisions from uniform starts "
              f"({args.walks} walks); farthest path distance from the start, cells")
        for k in repeats:
            far = farthest(d, k, args.walks, int(b.walk_length))
            q = np.percentile(far, [25, 50, 75])
            tag = " (configured)" if k == configured else ""
            print(f"  action repeat {k:>2}{tag:<13}: mean {far.mean():.2f}, sd {far.std():.2f}, "
                  f"quartiles {q[0]:.2f} / {q[1]:.2f} / {q[2]:.2f}")
            res[d, k] = far
        p = iteration_plan(cfg)
        print(f"  iterations at the quick budget ({cfg.total_steps:,} steps): "
              f"{p['rollouts_per_iteration']} rollouts of {p['rollout']:,} steps each = "
              f"{p['rollouts_per_iteration'] * p['rollout']:,} steps; {p['iterations']} "
              f"iterations (>= {b.iterations}); >= {p['episodes']:.0f} episodes each at "
              f"{cfg.domain.rcg.episode_length} steps; N_new + N_old = {p['n_new']} + "
              f"{p['n_old']}: P(a start gets >= {b.min_rollouts} episodes) = {p['share']:.2f}")
        res[d, "plan"] = p
    return res


if __name__ == "__main__":
    main()
