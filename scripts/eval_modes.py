"""A trained policy's evaluation, greedy against stochastic, over several evaluation seeds:

    python scripts/eval_modes.py outputs/point_maze/friction_sampling/seed=0 [--repeats 5]

Loads the run's ``model.zip`` (or its latest checkpoint while it trains) and runs the
domain's evaluation on the target task with ``deterministic`` true and false, each with
``--repeats`` evaluation seeds: how much each mode's value moves between evaluations of
one policy (the basis of ``domain.eval.deterministic``, docs/design.md)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import envs  # noqa: E402


def model_path(run: Path) -> Path:
    if (run / "model.zip").exists():
        return run / "model.zip"
    latest = run / "ckpt" / "latest"
    if latest.exists():
        return run / "ckpt" / latest.read_text().strip() / "model.zip"
    sys.exit(f"{run}: no model.zip and no checkpoint")


def main(argv=None) -> dict:
    import torch
    from omegaconf import OmegaConf
    from stable_baselines3 import PPO
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--episodes", type=int, default=None, help="default: the run's own")
    args = ap.parse_args(argv)
    cfg = OmegaConf.load(args.run / "config.yaml")
    path = model_path(args.run)
    model = PPO.load(path, device="cpu")
    episodes = args.episodes or int(cfg.eval_episodes)
    env_kwargs = OmegaConf.to_container(cfg.domain.env, resolve=True)
    out = {}
    print(f"{path} ({cfg.domain.name}, {episodes} episodes per evaluation)")
    for det in (True, False):
        values = []
        for k in range(args.repeats):
            torch.manual_seed(1000 + k)
            values.append(envs.evaluate(
                cfg.domain.name, lambda obs: model.predict(obs, deterministic=det)[0],
                episodes, 1000 + k, **env_kwargs)["metric"])
        out[det] = np.array(values)
        print(f"  {'greedy    ' if det else 'stochastic'}: {' '.join(f'{v:.3f}' for v in values)}"
              f"  (mean {np.mean(values):.3f}, sd {np.std(values):.3f})")
    return out


if __name__ == "__main__":
    main()
