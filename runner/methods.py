"""The methods a run can train, by ``baseline.name``: one registration each.

A method is a ``train(cfg, out, setup) -> final metric`` run inside its folder's lifecycle
(``runner.folder``; ``setup``: what ``runner.config.validate`` built from ``cfg``, None to
build it again), a test of whether it applies to a domain (``None`` when it does,
else the reason it does not) and, for a method made of run folders of its own, a test of
whether a finished run must be entered again (``pending(cfg, out)``: why, or ``None``).
``none`` is PPO on the progression the config names; a baseline that replaces the
progression registers here with :func:`register`."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from omegaconf import DictConfig

from runner.folder import Train
from runner.identity import DOMAIN_READS


@dataclass(frozen=True)
class Method:
    train: Train
    # domain config -> None when the method applies, else why it does not
    applies: Callable[[DictConfig], str | None]
    # (cfg, folder of a finished run) -> why it must be entered again, else None
    pending: Callable[[DictConfig, Path], str | None] | None = None


METHODS: dict[str, Method] = {}


def register(name: str, train: Train, applies=lambda domain: None,
             reads: tuple[str, ...] = (), pending=None) -> None:
    """``reads``: the domain's blocks that this method alone trains with (beyond every
    method's, ``runner.identity.DOMAIN_KEYS``), part of its runs' identity."""
    if name in METHODS:
        raise ValueError(f"method {name!r} is registered already")
    METHODS[name] = Method(train, applies, pending)
    DOMAIN_READS[name] = tuple(reads)


def _ppo(cfg: DictConfig, out: Path, setup=None) -> float:
    from runner.ppo import train_ppo
    return train_ppo(cfg, out, setup)


def _rcg(cfg: DictConfig, out: Path, setup=None) -> float:
    from runner.rcg import train_rcg
    return train_rcg(cfg, out, setup)


def _rcg_applies(domain: DictConfig) -> str | None:
    from runner.rcg import applies
    return applies(domain)


def _hts_cr(cfg: DictConfig, out: Path, setup=None) -> float:  # its runs build their own
    from runner.hts_cr import run_hts_cr
    return run_hts_cr(cfg, out)


def _hts_cr_pending(cfg: DictConfig, out: Path) -> str | None:
    from runner.hts_cr import pending
    return pending(cfg, out)


register("none", _ppo)
register("rcg", _rcg, _rcg_applies, reads=("rcg",))
register("hts_cr", _hts_cr, pending=_hts_cr_pending)
