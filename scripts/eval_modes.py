"""A trained policy's evaluation, greedy against stochastic, over several evaluation seeds:

    python scripts/eval_modes.py outputs/point_maze/friction_sampling/seed=0 [--repeats 5]

Loads the run's ``model.zip`` (or its latest checkpoint while it trains) and runs the
domain's evaluation on the target task with ``deterministic`` true and false, each with
``--repeats`` evaluation seeds: how much each mode's value moves between evaluations of
one policy (the basis of ``domain.eval.deterministic``, docs/design.md)."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from analysis.policy import evaluations, load_policy, model_path


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--episodes", type=int, default=None, help="default: the run's own")
    args = ap.parse_args(argv)
    cfg, model = load_policy(args.run)
    episodes = args.episodes or int(cfg.eval_episodes)
    out = {}
    print(f"{model_path(args.run)} ({cfg.domain.name}, {episodes} episodes per evaluation)")
    for det in (True, False):
        values = out[det] = evaluations(
            cfg, lambda obs: model.predict(obs, deterministic=det)[0], episodes, args.repeats)
        print(f"  {'greedy    ' if det else 'stochastic'}: {' '.join(f'{v:.3f}' for v in values)}"
              f"  (mean {np.mean(values):.3f}, sd {np.std(values):.3f})")
    return out


if __name__ == "__main__":
    main()
