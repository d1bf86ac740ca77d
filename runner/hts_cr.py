"""HTS-CR in the runner: scores curricula by training PPO through them (each score a
set of ordinary sub-runs with a ``schedule`` progression), then trains the best one
once more for the learning curve. ``conf/baseline/hts_cr.yaml`` gives the step split
and its arithmetic; ``python -m runner.hts_cr_plan`` prints what a budget buys, with the
same :class:`Split` as the search.

Everything counts against ``budget_multiplier * T`` (T = ``total_steps``, one run of the
other methods; times ``score_scale`` for the search, whose scores that scales): the
scores, and the final run of the best curriculum, which spends T in all, its sources
included, and is evaluated from step 0 on the same grid as every other method. With
``final_phases: scored`` (the default) the final run gives its sources and its target the
proportions a score gave them, scaled to T; with ``fixed`` (the runs before it) each
source the score's s T and the target the rest.

A score is ``(mean final evaluation, mean training performance on the target)`` over
``runs_per_evaluation`` sub-runs: the second item only breaks ties between equal
evaluations (short scores tie often); still-equal scores go to the curriculum scored
first (pairs in enumeration order, shorter curricula before longer).

Layout and resume: every sub-run is a run folder of its own under ``search/``, and so is
the final run, ``final/``; a finished one is skipped with its stored result and an
interrupted one resumes, so a killed search replays its scored curricula for free and
continues from the next one, and a final run of other phases is retrained alone
(:func:`pending`), the search's scores untouched."""

from __future__ import annotations

import functools
import json
import math
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from omegaconf import DictConfig, OmegaConf

from baselines.hts_cr import BudgetSpent, search
from runner.config import eval_interval, rollout_steps, validate
from runner.folder import record_wall, run_in_folder
from runner.identity import differences
from runner.io import CsvLog, read_json
from runner.ppo import train_ppo

FINAL = "final"           # the final run's folder, inside the HTS-CR run's
# what the final run left in the HTS-CR run's own folder before it had one (moved into
# final.fixed/ when a final run of today's phases replaces it)
LEGACY_FINAL = ("eval.csv", "curriculum.csv", "curriculum.csv.gz", "model.zip", "ckpt")
FIELDS = ["evaluation", "curriculum", "score", "tiebreak", "env_steps", "best_so_far",
          "best_curriculum"]


@dataclass(frozen=True)
class Split:
    """HTS-CR's step accounting for one config (the search and the planner share it)."""

    total: int           # T
    source_steps: int    # per source task in a curriculum, in a score's sub-run
    target_steps: int    # on the target, after the sources, in a score's sub-run
    runs: int            # sub-runs per score
    rollout: int         # PPO trains in whole rollouts of n_steps x workers env steps
    budget: int          # the search and the final run together: budget_multiplier x T,
                         # the search's share times score_scale
    final_phases: str = "scored"   # the final run's phases: scored | fixed

    @classmethod
    def from_config(cls, cfg: DictConfig) -> "Split":
        b, total = cfg.baseline, int(cfg.total_steps)
        k = int(b.get("score_scale", 1))   # a whole number of times a score's phases
        if k < 1 or k != b.get("score_scale", 1):
            raise ValueError(f"baseline.score_scale={b.get('score_scale')!r}: an integer >= 1")
        final = math.ceil(total / rollout_steps(cfg)) * rollout_steps(cfg)
        return cls(total=total, source_steps=k * max(1, int(b.source_fraction * total)),
                   target_steps=k * max(1, int(b.target_fraction * total)),
                   runs=int(b.runs_per_evaluation),
                   rollout=rollout_steps(cfg),
                   budget=final + int(k * (float(b.budget_multiplier) * total - final)),
                   final_phases=str(b.get("final_phases", "scored")))

    def final_split(self, length: int) -> tuple[int, int]:
        """``(steps per source, steps on the target)`` of the final run of a curriculum of
        ``length`` sources, T in all: scored, each source s / (L s + g) of T and the
        target the rest (g / (L s + g)), the proportions of a score; fixed, each source
        the score's own s T."""
        if self.final_phases == "fixed":
            source = self.source_steps
        elif self.final_phases == "scored":
            source = int(self.total * self.source_steps
                         / (length * self.source_steps + self.target_steps))
        else:
            raise ValueError(f"baseline.final_phases={self.final_phases!r}: scored or fixed")
        return source, self.total - length * source

    def _whole(self, steps: int) -> int:
        return math.ceil(steps / self.rollout) * self.rollout

    def score_cost(self, length: int) -> int:
        """Env steps of one score of a curriculum of ``length`` sources."""
        return self.runs * self._whole(length * self.source_steps + self.target_steps)

    @property
    def final_cost(self) -> int:
        return self._whole(self.total)

    @property
    def search_budget(self) -> int:
        return self.budget - self.final_cost


class Ledger:
    """The search's spending: ``charge`` raises BudgetSpent before a score it cannot
    pay for, so the final run always fits."""

    def __init__(self, split: Split):
        self.split, self.spent = split, 0

    def charge(self, curriculum) -> None:
        cost = self.split.score_cost(len(curriculum))
        if self.spent + cost > self.split.search_budget:
            raise BudgetSpent
        self.spent += cost


def plan(cfg: DictConfig) -> dict:
    """What the config's budget buys, assuming the pairs rank in enumeration order:
    curricula scored per length and env steps spent, the final run included."""
    split = Split.from_config(cfg)
    ledger = Ledger(split)
    order = []

    def fake(curriculum):
        ledger.charge(curriculum)
        order.append(curriculum)
        return -len(order)  # the first scored ranks best

    b = cfg.baseline
    search(tuple(float(s) for s in b.sources), int(b.max_length), fake)
    lengths = [len(c) for c in order]
    return {"split": split, "scored": len(order), "pairs": lengths.count(2),
            "len3": lengths.count(3), "len4": lengths.count(4),
            "spent": ledger.spent + split.final_cost}


def _name(curriculum) -> str:
    return "-".join(f"{c:g}" for c in curriculum)


def schedule_cfg(cfg: DictConfig, curriculum, source_steps: int, target_steps: int,
                 seed: int, eval_every: int | None) -> DictConfig:
    """A sub-run: the sources in turn, then the target, as a schedule progression.
    ``eval_every`` None: one evaluation at the end (a score); else evaluated from step 0."""
    sub = OmegaConf.to_container(cfg, resolve=True)
    n = len(curriculum)
    sub["progression"] = {"name": "schedule", "label": "schedule",
                          "complexities": [*map(float, curriculum), 1.0],
                          "starts": [k * source_steps for k in range(n + 1)]}
    sub["baseline"] = {"name": "none"}
    sub["total_steps"] = n * source_steps + target_steps
    sub["seed"] = int(seed)
    sub["eval_from"] = 0 if eval_every else sub["total_steps"]
    sub["eval_every"] = int(eval_every or sub["total_steps"])
    sub["checkpoint_every"] = None
    return OmegaConf.create(sub)


def run_seed(seed: int, k: int) -> int:
    """Run k of every score uses the same seed, whatever the curriculum."""
    return int(np.random.SeedSequence([seed, k]).generate_state(1)[0] % (2**31))


def target_training_performance(run_dir: Path) -> float:
    """Mean performance of a sub-run's training episodes on the target (c = 1): from its
    ``meta.json`` where an archived run carries it, else from its ``curriculum.csv``."""
    meta = Path(run_dir) / "meta.json"
    if meta.exists():
        saved = json.loads(meta.read_text()).get("target_training_performance")
        if saved is not None:
            return float(saved)
    log = pd.read_csv(run_dir / "curriculum.csv")
    target = log.performance[log.complexity >= 1.0]
    return float(target.mean()) if len(target) else -math.inf


def final_config(cfg: DictConfig, best) -> DictConfig:
    """The final run of the best curriculum: T steps in all, evaluated as every other
    method is."""
    split = Split.from_config(cfg)
    source, target = split.final_split(len(best))
    return schedule_cfg(cfg, best, source, target, cfg.seed, eval_interval(cfg, split.total))


def best_curriculum(out: Path):
    """The search's choice, from its log (None before it scored anything)."""
    log = pd.read_csv(Path(out) / "hts_cr_search.csv")
    return tuple(float(c) for c in str(log.best_curriculum.iloc[-1]).split("-")) \
        if len(log) else None


def pending(cfg: DictConfig, out: Path) -> str | None:
    """Why a finished HTS-CR run must be entered again (its search replays for free):
    its final run is missing, unfinished, or of other phases than ``cfg`` gives it."""
    final = Path(out) / FINAL
    if not (Path(out) / "hts_cr_search.csv").exists():
        return None
    if not (final / "meta.json").exists() or read_json(final / "meta.json").get("status") != "finished":
        return "its final run is not finished"
    saved = OmegaConf.to_container(OmegaConf.load(final / "config.yaml"), resolve=True)
    wanted = OmegaConf.to_container(final_config(cfg, best_curriculum(out)), resolve=True)
    changed = differences(saved, wanted)
    return f"its final run trained with other values ({changed[0]})" if changed else None


def _set_aside_legacy(out: Path) -> None:
    """A final run from before ``final/`` trained in the HTS-CR run's own folder: its
    files go to ``final.fixed/``, so the run's curve is the new final run's alone."""
    old = [out / name for name in LEGACY_FINAL if (out / name).exists()]
    if old and not (out / FINAL).exists():
        aside = out / f"{FINAL}.fixed"
        aside.mkdir(exist_ok=True)
        for path in old:
            path.rename(aside / path.name)


def run_hts_cr(cfg: DictConfig, out: Path) -> float:
    b = cfg.baseline
    split = Split.from_config(cfg)
    ledger = Ledger(split)
    log = CsvLog(out / "hts_cr_search.csv", FIELDS).open()
    state = {"best": None, "best_c": None}

    def evaluate(curriculum: tuple) -> tuple:
        ledger.charge(curriculum)
        folder = out / "search" / f"{log.rows:03d}_{_name(curriculum)}"
        scores, ties = [], []
        for k in range(split.runs):
            sub = schedule_cfg(cfg, curriculum, split.source_steps, split.target_steps,
                               run_seed(cfg.seed, k), None)
            sub.progress_bar = False
            train = functools.partial(train_ppo, setup=validate(sub))
            scores.append(run_in_folder(sub, folder / f"run_{k}", train, quiet=True))
            ties.append(target_training_performance(folder / f"run_{k}"))
            # keep the sub-run's logs, drop its weights
            shutil.rmtree(folder / f"run_{k}" / "ckpt", ignore_errors=True)
            (folder / f"run_{k}" / "model.zip").unlink(missing_ok=True)
        score = (float(np.mean(scores)), float(np.mean(ties)))
        if state["best"] is None or score > state["best"]:
            state["best"], state["best_c"] = score, curriculum
        log.append([{"evaluation": log.rows, "curriculum": _name(curriculum),
                     "score": score[0], "tiebreak": score[1], "env_steps": ledger.spent,
                     "best_so_far": state["best"][0],
                     "best_curriculum": _name(state["best_c"])}])
        record_wall(out)
        print(f"HTS-CR {log.rows:>2}: {_name(curriculum):<22} score {score[0]:.4g} "
              f"(train {score[1]:.4g}; best {_name(state['best_c'])}, "
              f"{ledger.spent:,}/{split.search_budget:,} search steps)")
        return score

    best, _ = search(tuple(float(s) for s in b.sources), int(b.max_length), evaluate)
    if best is None:
        raise RuntimeError(
            f"HTS-CR: the search budget ({split.search_budget:,} steps, after the final "
            f"run's {split.final_cost:,}) cannot pay for one score ({split.runs} runs); "
            f"raise baseline.budget_multiplier or lower the fractions")
    # The learning curve of the best curriculum, a run folder of its own
    _set_aside_legacy(out)
    final = final_config(cfg, best)
    final.progress_bar = cfg.get("progress_bar", True)
    final.replace = True    # a final run of other phases: moved aside (final.replaced-<time>)
    value = run_in_folder(final, out / FINAL, functools.partial(train_ppo, setup=validate(final)),
                          quiet=True)
    record_wall(out)
    return value
