"""Config checks, run naming, and the per-worker curriculum built from a config.

Everything here takes a plain OmegaConf ``DictConfig`` and knows nothing of Hydra's
runtime, so tests and notebooks call it directly."""

from __future__ import annotations

import difflib
import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from curriculum.mapping import Mapping
from curriculum.noise import NOISE_KINDS, make_noise
from curriculum.performance import PERFORMANCE
from curriculum.progression import PROGRESSIONS

VEC_ENVS = ("dummy", "subproc")


class ConfigError(ValueError):
    """A bad configuration value, reported as one line naming the key."""


class NotApplicable(ConfigError):
    """A method that does not apply to the domain (RCG with an opponent): a sweep over
    the paper's matrix skips the job, a single run stops."""


def method_name(label: str, baseline: str, noise: str, workers, default_workers,
                budget_suffix: str = "") -> str:
    """The run's method folder, derived from what it trains: the baseline's label (its
    name where it has none), or the progression's label with ``_noise-<kind>`` and
    ``_w<workers>`` (when not the domain's default) appended; then the budget's
    ``folder_suffix`` (``_long``; the tables' ``quick`` and the tests' ``smoke`` add
    none), so one method at two budgets has two folders. A named method
    (``conf/method/<name>.yaml``) derives its own name (tested)."""
    if baseline != "none":
        name = str(baseline)
    else:
        name = str(label)
        if noise != "none":
            name += f"_noise-{noise}"
        if int(workers) != int(default_workers):
            name += f"_w{int(workers)}"
    return name + str(budget_suffix or "")


def register_resolvers() -> None:
    if not OmegaConf.has_resolver("method"):
        OmegaConf.register_new_resolver("method", method_name)


def _fail(key, value, allowed) -> None:
    raise ConfigError(f"config error: {key}={value!r} is invalid; allowed: {allowed}")


@functools.lru_cache(maxsize=1)
def known_keys() -> frozenset:
    """The top-level keys a run's config may hold: ``conf/config.yaml``'s own and its
    defaults' groups (an experiment file sets these, it adds none)."""
    base = OmegaConf.load(Path(__file__).resolve().parents[1] / "conf" / "config.yaml")
    groups = {next(iter(d)) if isinstance(d, dict) else d
              for d in OmegaConf.to_container(base.defaults)}
    return frozenset({*base.keys(), *groups} - {"defaults", "hydra", "_self_"})


@dataclass(frozen=True)
class Setup:
    """What one run trains with, built from its config once (:func:`validate`) and passed
    on to the trainer: its random streams, each worker's progression (its own objects:
    a setup serves one run), the noise, the mapping and PPO's settings."""
    seeds: dict
    progressions: list
    noise: object
    mapping: dict         # domain.mapping as plain data (each worker builds its Mapping)
    ppo: dict             # ppo_settings(cfg)
    eval_every: int       # env steps between evaluations


def budget_steps(cfg: DictConfig):
    """The run's ``total_steps`` (its budget's steps, unless given on the command line),
    or ``None`` where its budget gives the domain none."""
    try:
        return cfg.total_steps
    except Exception:   # (omegaconf: the domain has no such budget)
        return None


def validate(cfg: DictConfig) -> Setup:
    """Stop at start-up, before any env is built, with one clear line; else the run's
    :class:`Setup`, built in checking it."""
    from envs import DOMAINS, register_from_config
    unknown = sorted(set(cfg.keys()) - known_keys())
    if unknown:
        near = difflib.get_close_matches(unknown[0], sorted(known_keys()), n=1)
        raise ConfigError(f"config error: {unknown[0]!r} is not a key of the config"
                          + (f"; did you mean {near[0]!r}?" if near else "")
                          + " (a group is chosen without +: progression=friction)")
    try:
        register_from_config(cfg.domain)
    except (ValueError, ImportError, AttributeError) as e:
        raise ConfigError(f"config error: domain.entry_point: {e}") from None
    if cfg.domain.name not in DOMAINS:
        _fail("domain.name", cfg.domain.name, sorted(DOMAINS))
    budgets = cfg.domain.get("budgets") or {}
    if budget_steps(cfg) is None:
        raise ConfigError(f"config error: budget={cfg.budget.name}: domain {cfg.domain.name} "
                          f"gives it no steps (domain.budgets.{cfg.budget.name}; its budgets: "
                          f"{', '.join(k for k, v in budgets.items() if v is not None)}); "
                          "or give total_steps=<n>")
    for key in ("total_steps", "workers", "eval_episodes"):
        v = cfg[key]
        if not isinstance(v, int) or isinstance(v, bool) or v < 1:
            _fail(key, v, "an integer >= 1")
    if not isinstance(cfg.seed, int) or cfg.seed < 0:
        _fail("seed", cfg.seed, "an integer >= 0")
    if cfg.vec_env not in VEC_ENVS:
        _fail("vec_env", cfg.vec_env, list(VEC_ENVS))
    for key in ("eval_every", "checkpoint_every"):
        v = cfg.get(key)
        if v is not None and (not isinstance(v, int) or v < 1):
            _fail(key, v, "null or an integer >= 1")
    d = cfg.domain
    if d.target_performance <= d.initial_performance:
        _fail("domain.target_performance", d.target_performance,
              f"a number > domain.initial_performance ({d.initial_performance})")
    cls = progression_class(cfg.progression)
    if cfg.progression.get("shared") and cfg.vec_env != "dummy":
        _fail("progression.shared", True, "false with vec_env=subproc (a shared teacher "
              "lives in one process: vec_env=dummy)")
    run_seeds = seeds(cfg.seed, int(cfg.workers))
    try:  # the progression checks its own config: the workers' instances, built once
        progressions = worker_progressions(cfg, run_seeds)
    except (ValueError, TypeError, KeyError) as e:
        raise ConfigError(f"config error: progression={cfg.progression.name} "
                          f"({cls.__name__}): {e}") from None
    ppo = ppo_settings(cfg)
    features = ppo.get("features_extractor")
    if features is not None:
        from runner.networks import FEATURES  # torch, only when one is asked for
        if not isinstance(features, dict) or features.get("name") not in FEATURES:
            _fail("ppo.features_extractor", features,
                  f"null or {{name: one of {sorted(FEATURES)}, ...}}")
    if cfg.noise.kind not in NOISE_KINDS:
        _fail("noise.kind", cfg.noise.kind, list(NOISE_KINDS))
    try:  # its parameters, from conf/noise/<kind>.yaml
        noise = noise_for(cfg, run_seeds)
    except (ValueError, TypeError) as e:
        raise ConfigError(f"config error: noise={cfg.noise.kind}: {e}") from None
    if cfg.domain.performance not in PERFORMANCE:
        _fail("domain.performance", cfg.domain.performance, sorted(PERFORMANCE))
    mapping = OmegaConf.to_container(cfg.domain.mapping, resolve=True)
    try:
        Mapping.from_config(mapping)
    except ValueError as e:
        raise ConfigError(f"config error: domain.mapping: {e}") from None
    return Setup(run_seeds, progressions, noise, mapping, ppo,
                 eval_interval(cfg, int(cfg.total_steps)))


def ppo_settings(cfg: DictConfig) -> dict:
    """``ppo`` with the domain's ``ppo`` overrides, as a plain dict."""
    return OmegaConf.to_container(OmegaConf.merge(cfg.ppo, cfg.domain.get("ppo") or {}),
                                  resolve=True)


def rollout_steps(cfg: DictConfig) -> int:
    """Env steps of one PPO rollout over every worker: PPO trains in whole rollouts."""
    return int(ppo_settings(cfg)["n_steps"]) * int(cfg.workers)


def eval_interval(cfg: DictConfig, total_steps: int) -> int:
    """``eval_every``, or the budget's number of evaluations spread over the run."""
    return int(cfg.eval_every or max(1, total_steps // int(cfg.budget.evals)))


def seeds(seed: int, workers: int) -> dict:
    """Every random stream of a run from one SeedSequence: no overlap between runs
    with adjacent seeds (SB3's seed + i would overlap)."""
    children = np.random.SeedSequence(seed).spawn(2 * workers + 3)
    ints = [int(c.generate_state(1)[0]) for c in children]
    return {"env": ints[:workers], "progression": ints[workers:2 * workers],
            "noise": ints[-3], "eval": ints[-2], "torch": ints[-1]}


def progression_class(p: DictConfig):
    """The class a progression config names: ``_target_`` (a dotted path, for a class
    defined outside this repository) or ``name``, registered in
    ``curriculum.progression.PROGRESSIONS``."""
    target = p.get("_target_")
    if target:
        from hydra.utils import get_class
        try:
            return get_class(target)
        except Exception as e:  # noqa: BLE001 - Hydra wraps the import error
            raise ConfigError(f"config error: progression._target_={target!r} cannot be "
                              f"imported: {e}".splitlines()[0]) from None
    if p.name not in PROGRESSIONS:
        _fail("progression.name", p.name, sorted(PROGRESSIONS))
    return PROGRESSIONS[p.name]


def worker_progressions(cfg: DictConfig, run_seeds: dict | None = None) -> list:
    """Each worker's progression, built by its class from the run's config (``run_seeds``:
    the run's :func:`seeds`, when the caller has them)."""
    n = int(cfg.workers)
    cls = progression_class(cfg.progression)
    d = cfg.domain
    return cls.from_config(OmegaConf.to_container(cfg.progression, resolve=True), n,
                           (run_seeds or seeds(cfg.seed, n))["progression"],
                           worker_steps=cfg.total_steps / n,
                           initial_performance=float(d.initial_performance),
                           target_performance=float(d.target_performance))


def noise_for(cfg: DictConfig, run_seeds: dict | None = None):
    """The run's noise (None without), seeded from the run's :func:`seeds`."""
    kind = cfg.noise.kind
    if kind == "none":
        return None
    params = {k: v for k, v in OmegaConf.to_container(cfg.noise).items() if k != "kind"}
    from curriculum.noise import PARAMS
    if set(params) != set(PARAMS.get(kind, params)):  # a run spells every value out
        raise ValueError(f"noise {kind!r} takes {list(PARAMS[kind])}, got {sorted(params)}")
    return make_noise(kind, (run_seeds or seeds(cfg.seed, int(cfg.workers)))["noise"], **params)
