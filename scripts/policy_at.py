"""A trained policy on the tasks of given complexities, beside a random policy: its
performance there with its own stochastic actions and, where actions are continuous,
its mean action at the episodes' start observations, before the env clips it to the
action space. It tells a policy that has not yet learned the easy tasks from one that
has lost them, such as one whose mean pushes the same way wherever it starts:

    python scripts/policy_at.py outputs/point_maze/friction_sampling_w1/seed=0 --c 0 0.1 0.2

The run's ``model.zip`` or its latest checkpoint (in ``outputs/``: ``results/runs`` keeps
no model); the domain's configured env and mapping; episode seeds 0, 1, ... for both
policies (the same starts), torch seeded with 0."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from analysis.policy import env_at, load_policy, measure, model_path


def mean_actions(domain: str, model, c: float, episodes: int, seed: int = 0):
    """The policy's mean action (before clipping) at the start of each of ``episodes``
    episodes at complexity ``c``, one row each; None for a discrete action space."""
    import torch
    from gymnasium import spaces
    env = env_at(domain, c)
    if not isinstance(env.action_space, spaces.Box):
        return None
    obs = np.stack([env.reset(seed=seed + k)[0] for k in range(episodes)])
    with torch.no_grad():
        dist = model.policy.get_distribution(model.policy.obs_to_tensor(obs)[0])
    return dist.distribution.mean.numpy()


def main(argv=None) -> dict:
    import torch
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--c", type=float, nargs="+", default=[0.0, 0.5, 1.0])
    ap.add_argument("--episodes", type=int, default=30)
    args = ap.parse_args(argv)
    cfg, model = load_policy(args.run)
    domain = cfg.domain.name
    torch.manual_seed(0)

    def policy(obs):
        return model.predict(obs, deterministic=False)[0]

    def fmt(v):
        return f"{v[0]:.2f} ± {v[1]:.2f} ({v[2]})"

    print(f"{model_path(args.run)} ({domain}, {args.episodes} episodes at each c)")
    print(f"{'c':>6}{'policy':>20}{'random policy':>20}  mean action at the starts, per dimension")
    out = {}
    for c in args.c:
        row = out[c] = {"policy": measure(domain, policy, args.episodes, c=c),
                        "random": measure(domain, "random", args.episodes, c=c),
                        "mean_action": mean_actions(domain, model, c, args.episodes)}
        acts = row["mean_action"]
        spans = "n/a (discrete)" if acts is None else "  ".join(
            f"[{lo:.2f}, {hi:.2f}]" for lo, hi in zip(acts.min(0), acts.max(0)))
        print(f"{c:>6g}{fmt(row['policy']):>20}{fmt(row['random']):>20}  {spans}")
    return out


if __name__ == "__main__":
    main()
