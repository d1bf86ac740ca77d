"""HTS-CR in the runner: scores curricula by training PPO through them (each score a
set of ordinary sub-runs with a ``schedule`` progression), then trains the best one
once more for the learning curve. ``conf/baseline/hts_cr.yaml`` gives the step split
and its arithmetic; ``python -m runner.hts_cr_plan`` prints what a budget buys, with the
same :class:`Split` as the search.

Everything counts against ``budget_multiplier * T`` (T = ``total_steps``, one run of the
other methods): the scores, and the final run of the best curriculum, which spends T in
all (its sources included, so its target phase starts later) and is evaluated from step
0 on the same grid as every other method.

A score is ``(mean final evaluation, mean training performance on the target)`` over
``runs_per_evaluation`` sub-runs: the second item only breaks ties between equal
evaluations (short scores tie often); still-equal scores go to the curriculum scored
first (pairs in enumeration order, shorter curricula before longer).

Resume: every sub-run is a run folder of its own under ``search/``; a finished one is
skipped with its stored result and an interrupted one resumes, so a killed search
replays its scored curricula for free and continues from the next one."""

from __future__ import annotations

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
from runner.io import CsvLog
from runner.ppo import train_ppo

FIELDS = ["evaluation", "curriculum", "score", "tiebreak", "env_steps", "best_so_far",
          "best_curriculum"]


@dataclass(frozen=True)
class Split:
    """HTS-CR's step accounting for one config (the search and the planner share it)."""

    total: int           # T
    source_steps: int    # per source task in a curriculum
    target_steps: int    # on the target, after the sources, in a score's sub-run
    runs: int            # sub-runs per score
    rollout: int         # PPO trains in whole rollouts of n_steps x workers env steps
    budget: int          # budget_multiplier x T: the search and the final run together

    @classmethod
    def from_config(cls, cfg: DictConfig) -> "Split":
        b, total = cfg.baseline, int(cfg.total_steps)
        return cls(total=total, source_steps=max(1, int(b.source_fraction * total)),
                   target_steps=max(1, int(b.target_fraction * total)),
                   runs=int(b.runs_per_evaluation),
                   rollout=rollout_steps(cfg),
                   budget=int(float(b.budget_multiplier) * total))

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
            validate(sub)
            scores.append(run_in_folder(sub, folder / f"run_{k}", train_ppo, quiet=True))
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
    # The learning curve of the best curriculum: T steps in all, its sources first,
    # evaluated as every other method is. Written into this run's own folder.
    final = schedule_cfg(cfg, best, split.source_steps,
                         split.total - len(best) * split.source_steps, cfg.seed,
                         eval_interval(cfg, split.total))
    return train_ppo(final, out)
