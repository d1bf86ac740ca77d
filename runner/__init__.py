"""The one runner: wires stable-baselines3 PPO, the domains (envs/) and the curriculum
framework (curriculum/). ``train.py`` hands it the composed Hydra config."""

from runner.config import ConfigError, NotApplicable, register_resolvers
from runner.folder import FolderBusy

register_resolvers()

__all__ = ["ConfigError", "FolderBusy", "NotApplicable", "register_resolvers"]
