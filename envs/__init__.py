"""The paper's domains as gymnasium environments whose task a mapping can set.

``envs.make(name, **overrides)`` builds one; every env offers
``env.unwrapped.set_task(params)`` and nothing else of curricula.
``envs.evaluate(name, policy, ...)`` runs the evaluation the paper reports for it.
"""

from __future__ import annotations

import importlib
import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "disable")  # nothing renders on a headless machine

# name -> (module, constructor, fixed keyword arguments)
DOMAINS = {
    "gridworld": ("envs.gridworld", "GridWorldMaze", {}),
    "predator_prey": ("envs.predator_prey", "PredatorPrey", {}),
    "point_maze": ("envs.maze", "MujocoMaze", {"agent": "point"}),
    "directional_point_maze": ("envs.maze", "MujocoMaze", {"agent": "directional"}),
    "ant_maze": ("envs.ant_maze", "AntMaze", {}),
    "hfo": ("envs.hfo", "make", {}),  # backend=builtin (default) | real
}
CONF_DIR = Path(__file__).resolve().parents[1] / "conf" / "domain"


def _check_name(name: str) -> None:
    if name not in DOMAINS:
        raise ValueError(f"unknown domain {name!r}; known: {', '.join(sorted(DOMAINS))}")


def make(name: str, **overrides):
    """Build the domain ``name`` with constructor ``overrides``."""
    _check_name(name)
    module, cls, fixed = DOMAINS[name]
    return getattr(importlib.import_module(module), cls)(**{**fixed, **overrides})


def evaluate(name: str, policy, episodes: int, seed: int = 0, task=None, **overrides) -> dict:
    """The paper's metric for ``name``: ``policy`` maps one observation to one action.
    Returns ``{"metric": float, "episodes": n, ...}``; deterministic for a given seed."""
    _check_name(name)
    module, _, fixed = DOMAINS[name]
    fn = importlib.import_module(module).evaluate
    return fn(policy, episodes=episodes, seed=seed, task=task, **{**fixed, **overrides})


def domain_config(name: str):
    """The domain's config file (``conf/domain/<name>.yaml``) as an OmegaConf object."""
    from omegaconf import OmegaConf
    _check_name(name)
    return OmegaConf.load(CONF_DIR / f"{name}.yaml")


def domain_mapping(name: str):
    """The paper's mapping for ``name``, built from its config."""
    from curriculum.mapping import Mapping
    return Mapping.from_config(domain_config(name).mapping)


def _register() -> None:
    import gymnasium as gym
    for name, (module, cls, fixed) in DOMAINS.items():
        if name == "hfo":
            cls = "HFO"  # the builtin backend
        env_id = "curriculum/" + "".join(p.title() for p in name.split("_")) + "-v0"
        if env_id not in gym.registry:
            gym.register(env_id, entry_point=f"{module}:{cls}", kwargs=dict(fixed))


_register()
