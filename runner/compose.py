"""The repository's Hydra config composed outside ``train.py`` (planners, scripts,
notebooks): ``compose("domain=point_maze", "baseline=rcg")``."""

from __future__ import annotations

from pathlib import Path

from omegaconf import DictConfig

from runner.config import register_resolvers

CONF = Path(__file__).resolve().parents[1] / "conf"


def compose(*overrides: str) -> DictConfig:
    return compose_all([overrides])[0]


def compose_all(override_lists) -> list[DictConfig]:
    """One config per list of overrides, under a single Hydra initialisation (far faster
    than :func:`compose` in a loop when a whole sweep's configs are wanted)."""
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    register_resolvers()
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return [hydra_compose("config", overrides=list(o)) for o in override_lists]
