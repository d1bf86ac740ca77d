"""A trained run's policy and a scripted agent, each measured on a task: the helpers of
the measurement scripts (``scripts/eval_modes.py``, ``eval_agreement.py``,
``policy_at.py``, ``initial_performance.py``)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import envs
from analysis.stats import mean_ci
from curriculum.performance import Episode, get_performance
from envs._task import rollout

HELD = {"gridworld", "predator_prey", "hfo"}   # held by the env; the mazes: zero action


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


def env_at(domain: str, c: float, **overrides):
    """The domain's configured env (with ``overrides``) set to the task of complexity ``c``."""
    env = envs.make(domain, **{**dict(envs.domain_config(domain).env), **overrides})
    env.set_task(envs.domain_mapping(domain)(c))
    return env


def measure(domain: str, agent="still", episodes: int = 100, seed: int = 0,
            c: float = 0.0):
    """``(mean, half-width, n)`` of the performance at complexity ``c`` (friction's
    window: 0) of ``agent`` (``still``, ``random``, or a policy: observation -> action)
    over ``episodes`` episodes."""
    cfg = envs.domain_config(domain)
    env = env_at(domain, c, **({"hold_agent": True} if agent == "still" and domain in HELD else {}))
    perf = get_performance(cfg.performance)
    space = env.action_space
    space.seed(seed)
    if callable(agent):
        policy = agent
    elif agent == "random":
        def policy(obs):
            return space.sample()
    elif domain in HELD:
        def policy(obs):
            return 0  # ignored: the env holds the agent
    else:
        zero = np.zeros(space.shape, space.dtype)

        def policy(obs):
            return zero
    values = []
    for k in range(episodes):
        r = rollout(env, policy, seed + k)
        values.append(perf(Episode(r["return"], r["length"], r["success"])))
    return mean_ci(values)
