"""HFO's difficulty along the mapping: goal rate of a random policy and of a scripted one
(GO_TO_BALL until kickable, then SHOOT) at several complexities.

    python scripts/hfo_difficulty.py [--episodes 500]
"""

from __future__ import annotations

import argparse

import numpy as np

import envs
from envs._task import rollout
from envs.hfo import GO_TO_BALL, HFO, SHOOT


def goal_rate(policy, c: float, episodes: int) -> float:
    env = HFO()
    env.set_task(envs.domain_mapping("hfo")(c))
    return sum(rollout(env, lambda obs: policy(env), k)["success"]
               for k in range(episodes)) / episodes


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=500)
    args = ap.parse_args(argv)
    rng = np.random.default_rng(0)
    policies = {"random": lambda e: int(rng.integers(5)),
                "scripted": lambda e: SHOOT if e._kickable(e.attackers[e.controlled]) else GO_TO_BALL}
    print(f"{'c':>5}  {'random':>8}  {'scripted':>8}   ({args.episodes} episodes each)")
    for c in (0.0, 0.5, 1.0):
        r = {k: goal_rate(p, c, args.episodes) for k, p in policies.items()}
        print(f"{c:>5.1f}  {r['random']:>8.3f}  {r['scripted']:>8.3f}")


if __name__ == "__main__":
    main()
