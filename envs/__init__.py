"""The paper's domains as gymnasium environments whose task a mapping can set.

``envs.make(name, **overrides)`` builds one; every env offers
``env.unwrapped.set_task(params)`` and nothing else of curricula
(``envs.protocols.TaskEnv``; the start-state envs RCG needs are
``envs.protocols.StartStateEnv``, asked with :func:`supports`).
``envs.evaluate(name, policy, ...)`` runs the evaluation the paper reports for it.
"""

from __future__ import annotations

import functools
import importlib
import json
import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "disable")  # nothing renders on a headless machine


def _quiet_imports() -> None:
    """What the MuJoCo stack prints on import says nothing about a run: gymnasium-
    robotics' notice about its Adroit hand envs (not used here) and dm_control's absl
    INFO lines on the MuJoCo version and the GL backend. Warnings still show."""
    import logging
    logging.getLogger("absl").setLevel(logging.WARNING)
    try:
        from farama_notifications import notifications
    except ImportError:
        return
    notifications.pop("gymnasium_robotics", None)


_quiet_imports()

from envs._task import BatchPolicy, play, pool_key  # noqa: E402, F401 (BatchPolicy: public)

# name -> (module, constructor, fixed keyword arguments); the module's ``evaluate`` is
# the domain's metric. A domain from outside this package: :func:`register`.
DOMAINS = {
    "gridworld": ("envs.gridworld", "GridWorldMaze", {}),
    "predator_prey": ("envs.predator_prey", "PredatorPrey", {}),
    "point_maze": ("envs.maze", "MujocoMaze", {"agent": "point"}),
    "directional_point_maze": ("envs.maze", "MujocoMaze", {"agent": "directional"}),
    "ant_maze": ("envs.ant_maze", "AntMaze", {}),
    "hfo": ("envs.hfo", "make", {}),  # backend=builtin (default) | real
}
BUILT_IN = tuple(DOMAINS)
# name -> (constructor, evaluate or None) of the domains added by register()
_ADDED: dict = {}
CONF_DIR = Path(__file__).resolve().parents[1] / "conf" / "domain"


def _resolve(path: str):
    """``"package.module:attribute"`` -> the attribute."""
    module, _, attr = str(path).partition(":")
    if not attr:
        raise ValueError(f"an entry point is 'module:attribute', got {path!r}")
    return getattr(importlib.import_module(module), attr)


def register(name: str, entry_point: str, evaluate: str | None = None) -> None:
    """Add the domain ``name``: ``entry_point`` (``"module:attribute"``) builds its env
    from keyword arguments; ``evaluate`` (``"module:function"``, called as
    ``evaluate(policy, episodes, seed, **env_kwargs)``) is its metric, or None for the
    success rate (``info["is_success"]``) of the env on its own task, which, as for
    the built-in domains, is the target task. A domain config names
    them as ``entry_point`` and ``evaluate``; the runner registers it from there. Adding
    the same domain again is a no-op; another entry point under a known name fails."""
    entry = (str(entry_point), None if evaluate is None else str(evaluate))
    _resolve(entry_point)  # importable, or fail here naming it
    if name in BUILT_IN or _ADDED.get(name, entry) != entry:
        raise ValueError(f"domain {name!r} is registered already")
    _ADDED[name] = entry
    DOMAINS[name] = (*entry_point.split(":", 1), {})


def register_from_config(domain) -> None:
    """Register ``domain`` (a domain config) when it names an ``entry_point``."""
    if domain.get("entry_point"):
        register(str(domain.name), domain.entry_point, domain.get("evaluate"))


def _check_name(name: str) -> None:
    if name not in DOMAINS:
        raise ValueError(f"unknown domain {name!r}; known: {', '.join(sorted(DOMAINS))}")


def make(name: str, **overrides):
    """Build the domain ``name`` with constructor ``overrides``."""
    _check_name(name)
    module, cls, fixed = DOMAINS[name]
    return getattr(importlib.import_module(module), cls)(**{**fixed, **overrides})


def success_rate(make_env, policy, episodes: int, seed: int = 0, key=None) -> dict:
    """The share of ``episodes`` of ``policy`` on the task of the env ``make_env()``
    builds that end in success (``key``: :func:`envs._task.play`'s)."""
    runs = play(make_env, policy, range(seed, seed + episodes), key=key)
    wins = [float(r["success"]) for r in runs]
    rate = sum(wins) / episodes
    return {"metric": rate, "success": rate, "episodes": episodes}


def evaluate(name: str, policy, episodes: int, seed: int = 0, **overrides) -> dict:
    """The paper's metric for ``name`` on its target task, by the domain's own protocol
    (from the grid world's designated start, from uniform starts in the mazes, HFO's and
    predator-prey's target task): ``policy`` maps one observation to one action, or,
    wrapped in :class:`BatchPolicy`, a batch of them to a batch of actions: its
    episodes then run side by side, one policy call per step.
    Returns ``{"metric": float, "episodes": n, ...}``; deterministic for a given seed."""
    _check_name(name)
    if name in _ADDED:
        fn = _ADDED[name][1]
        if fn is None:
            return success_rate(lambda: make(name, **overrides), policy, episodes, seed,
                                pool_key(name, **overrides))
        return _resolve(fn)(policy, episodes=episodes, seed=seed, **overrides)
    module, _, fixed = DOMAINS[name]
    fn = importlib.import_module(module).evaluate
    return fn(policy, episodes=episodes, seed=seed, **{**fixed, **overrides})


def supports(name: str, protocol, **overrides) -> bool:
    """Whether the domain's env (built with ``overrides``) offers ``protocol``, one of
    ``envs.protocols``' capabilities."""
    return _supports(name, protocol, json.dumps(overrides, sort_keys=True, default=str))


@functools.lru_cache(maxsize=None)
def _supports(name: str, protocol, overrides: str) -> bool:
    env = make(name, **json.loads(overrides))
    try:
        return isinstance(env.unwrapped, protocol)
    finally:
        env.close()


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
    for name in BUILT_IN:
        module, cls, fixed = DOMAINS[name]
        if name == "hfo":
            cls = "HFO"  # the builtin backend
        env_id = "curriculum/" + "".join(p.title() for p in name.split("_")) + "-v0"
        if env_id not in gym.registry:
            gym.register(env_id, entry_point=f"{module}:{cls}", kwargs=dict(fixed))


_register()
