"""``run(cfg, out_dir)``: one training run, from a composed config to a run folder.

The entry point of ``train.py``, the sweeps and HTS-CR's final run: it checks the
config, dispatches to the method ``baseline.name`` registers (``runner.methods``) and
trains it inside the folder's lifecycle (``runner.folder``: ``config.yaml``,
``meta.json``, resume, skip). The PPO training itself is ``runner.ppo``.
"""

from __future__ import annotations

import functools
from pathlib import Path

from omegaconf import DictConfig

from runner.config import ConfigError, NotApplicable, validate
from runner.folder import run_in_folder
from runner.methods import METHODS
from runner.ppo import Run  # noqa: F401 - the trainer, for callers of this module

__all__ = ["Run", "check_out_dir", "method_for", "run"]


def method_for(cfg: DictConfig):
    """The registered method of ``cfg``; NotApplicable where it does not apply."""
    if cfg.baseline.name not in METHODS:
        raise ConfigError(f"config error: baseline.name={cfg.baseline.name!r} is invalid; "
                          f"allowed: {sorted(METHODS)}")
    method = METHODS[cfg.baseline.name]
    reason = method.applies(cfg.domain)
    if reason:
        raise NotApplicable(f"config error: baseline={cfg.baseline.name} does not apply to "
                            f"domain={cfg.domain.name}: {reason}")
    return method


def check_out_dir(out: Path) -> None:
    """ConfigError (one line) where ``out`` is a file or lies under one."""
    for place in (Path(out), *Path(out).parents):
        if place.exists() and not place.is_dir():
            raise ConfigError(f"config error: out_dir={out}: {place} is a file, not a "
                              f"folder; choose another out_dir")


def run(cfg: DictConfig, out_dir: Path, quiet: bool = False) -> float:
    """Train one run into ``out_dir`` (or resume it, or skip it when finished); returns
    the final evaluation metric."""
    setup = validate(cfg)
    out = Path(out_dir)
    check_out_dir(out)
    method = method_for(cfg)
    return run_in_folder(cfg, out, functools.partial(method.train, setup=setup), quiet,
                         method.pending)
