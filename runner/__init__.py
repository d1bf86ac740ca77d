"""The one runner: wires stable-baselines3 PPO, the domains (envs/) and the curriculum
framework (curriculum/). ``train.py`` hands it the composed Hydra config."""

from runner.config import ConfigError, NotApplicable, register_resolvers

register_resolvers()

__all__ = ["ConfigError", "NotApplicable", "register_resolvers"]
