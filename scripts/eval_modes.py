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


def load_policy(run: Path):
    """A run's config and its trained (or latest checkpointed) PPO model."""
    from omegaconf import OmegaConf
    from stable_baselines3 import PPO
    return OmegaConf.load(run / "config.yaml"), PPO.load(model_path(run), device="cpu")


def evaluations(cfg, policy, episodes: int, repeats: int) -> np.ndarray:
    """The run's evaluation metric of ``policy`` with evaluation seeds 1000, 1001, ...
    (``repeats`` of them, torch seeded alike for each), never a run's own eval seed."""
    import torch
    from omegaconf import OmegaConf
    env_kwargs = OmegaConf.to_container(cfg.domain.env, resolve=True)
    values = []
    for k in range(repeats):
        torch.manual_seed(1000 + k)
        values.append(envs.evaluate(cfg.domain.name, policy, episodes, 1000 + k,
                                    **env_kwargs)["metric"])
    return np.array(values)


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
