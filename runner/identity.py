"""A run's identity: what it trains with, and nothing else.

A run folder is resumed or skipped by a request of the same identity: a hash of the
values its training reads (:func:`training_view`) and the config schema they are read
in (:data:`SCHEMA`), both recorded in ``meta.json``. Labels, titles, table order,
thresholds, bench targets, calibration settings, the budget's name and the folder's
location are reporting, never identity: a finished run whose reporting keys changed
is skipped (the tables read those from the current config), and a folder that was
moved or copied resumes where it is.

An older run's ``config.yaml`` is brought to the current schema by :data:`MIGRATIONS`,
one small function per schema change (a key added with the value older runs used, a
group renamed), before its view is compared: there are no lists of keys to ignore."""

from __future__ import annotations

import copy
import hashlib
import json
from typing import Callable

from omegaconf import OmegaConf

SCHEMA = 3


def _v1_added_keys(c: dict) -> None:
    """Schema 1: keys added after the first runs, with the values those runs used."""
    c.setdefault("eval_from", None)
    c.setdefault("algo", {}).setdefault("features_extractor", None)
    if c.get("baseline", {}).get("name") == "rcg":
        for key, value in (("replay_keep_low", 0.02), ("replay_keep_high", 0.98),
                           ("replay_alpha", 0.3)):
            c["baseline"].setdefault(key, value)


def _v2_renames(c: dict) -> None:
    """Schema 2: the group ``algo`` (PPO's settings) is ``ppo``; the budget ``paper``
    (ours: the paper gives no budgets) is ``long``."""
    if "algo" in c:
        c["ppo"] = c.pop("algo")
    if c.get("budget", {}).get("name") == "paper":
        c["budget"]["name"] = "long"
    budgets = c.get("domain", {}).get("budgets") or {}
    if "paper" in budgets:
        budgets["long"] = budgets.pop("paper")


def _v3_hts_cr_final(c: dict) -> None:
    """Schema 3: HTS-CR's final-run phases (the runs before: each source s T, the target
    the rest) and the scale of its scores (1: the search's phases as they were)."""
    if c.get("baseline", {}).get("name") == "hts_cr":
        c["baseline"].setdefault("final_phases", "fixed")
        c["baseline"].setdefault("score_scale", 1)


# MIGRATIONS[k] turns a config of schema k into one of schema k + 1, in place; a config
# without a ``schema`` key is schema 0 (every run made before identities existed)
MIGRATIONS: list[Callable[[dict], None]] = [_v1_added_keys, _v2_renames, _v3_hts_cr_final]
assert len(MIGRATIONS) == SCHEMA


def schema_of(config: dict) -> int:
    return int(config.get("schema") or 0)


def migrate(config: dict) -> dict:
    """A resolved, plain config of any earlier schema as one of :data:`SCHEMA` (a copy)."""
    c = copy.deepcopy(config)
    start = schema_of(c)
    if start > SCHEMA:
        raise ValueError(f"a config of schema {start}, newer than this code's {SCHEMA}: "
                         "update the repository")
    for step in MIGRATIONS[start:]:
        step(c)
    c["schema"] = SCHEMA
    return c


# the domain keys every method trains with (its env, mapping, performance measure and
# evaluation mode); its budgets, workers and ppo block enter through total_steps, workers
# and the merged PPO settings, and a method adds the blocks it alone reads (DOMAIN_READS)
DOMAIN_KEYS = ("name", "entry_point", "evaluate", "env", "mapping", "performance",
               "initial_performance", "target_performance")
# the run's own keys it trains with (checkpoint_every, torch_threads, progress_bar and
# replace change nothing it computes; a resumed run writes the same logs)
RUN_KEYS = ("seed", "workers", "vec_env", "total_steps", "eval_episodes", "eval_from")
# a progression's or baseline's keys that only name it, or that train a run of its own
# folder, identified there by its own config (HTS-CR's final run, in final/: its phases)
ASIDE = ("title", "label", "final_phases")
# baseline name -> the domain's blocks that this method alone trains with, declared by
# its registration (``runner.methods.register(..., reads=...)``: RCG's ``domain.rcg``)
DOMAIN_READS: dict[str, tuple[str, ...]] = {}


def _named(node) -> dict:
    return {k: v for k, v in (node or {}).items() if k not in ASIDE}


def training_view(config: dict) -> dict:
    """The values a run of ``config`` (resolved, plain, schema :data:`SCHEMA`) trains
    with: every run's keys, the domain's, the merged PPO settings, the noise, the
    progression's and the baseline's settings (their classes read all but their names),
    and the domain blocks its method declares it reads (:data:`DOMAIN_READS`)."""
    d = config["domain"]
    baseline = config.get("baseline") or {"name": "none"}
    evals = (config.get("budget") or {}).get("evals")
    view = {k: config.get(k) for k in RUN_KEYS}
    view.update(
        domain={k: d[k] for k in (*DOMAIN_KEYS, *DOMAIN_READS.get(baseline["name"], ()))
                if k in d},
        eval_deterministic=d.get("eval", {}).get("deterministic"),
        # the evaluation grid: eval_every, or the budget's number of evaluations
        eval_interval=config.get("eval_every")
        or (max(1, int(config["total_steps"]) // int(evals)) if evals else None),
        # merged as training merges them (runner.config.ppo_settings)
        ppo=OmegaConf.to_container(OmegaConf.merge(config.get("ppo") or {},
                                                   d.get("ppo") or {})),
        noise=config.get("noise") or {"kind": "none"},
        progression=_named(config.get("progression")), baseline=_named(baseline))
    return view


def digest(view: dict) -> str:
    text = json.dumps({"schema": SCHEMA, "view": view}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def identity(config: dict) -> dict:
    """``{"schema", "identity"}`` of a resolved, plain config of any schema, for
    ``meta.json``."""
    return {"schema": SCHEMA, "identity": digest(training_view(migrate(config)))}


def _flat(d, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v:
            out.update(_flat(v, key + "."))
        else:
            out[key] = v
    return out


def differences(saved: dict, requested: dict) -> list[str]:
    """``key: old -> new`` for every value trained with that differs between two
    resolved, plain configs of any schemas (a folder's ``config.yaml``, a request)."""
    a = _flat(training_view(migrate(saved)))
    b = _flat(training_view(migrate(requested)))
    return [f"{k}: {a.get(k, '<absent>')!r} -> {b.get(k, '<absent>')!r}"
            for k in sorted(set(a) | set(b)) if a.get(k, "<absent>") != b.get(k, "<absent>")]

