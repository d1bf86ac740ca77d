"""HTS-CR in the runner: scores curricula by training PPO through them (each score a
set of ordinary sub-runs with a ``schedule`` progression), then trains the best one
once more for the learning curve. See ``conf/baseline/hts_cr.yaml`` for the step split.

Resume: every sub-run is a run folder of its own under ``search/``; a finished one is
skipped with its stored result and an interrupted one resumes, so a killed search
replays its scored curricula for free and continues from the next one."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

from baselines.hts_cr import BudgetSpent, search
from runner.config import eval_interval, ppo_settings
from runner.io import CsvLog

FIELDS = ["evaluation", "curriculum", "score", "env_steps", "best_so_far", "best_curriculum"]


def _name(curriculum) -> str:
    return "-".join(f"{c:g}" for c in curriculum)


def schedule_cfg(cfg: DictConfig, curriculum, source_steps: int, target_steps: int,
                 seed: int, eval_every: int | None) -> DictConfig:
    """A sub-run: the sources in turn, then the target, as a schedule progression."""
    sub = OmegaConf.to_container(cfg, resolve=True)
    n = len(curriculum)
    sub["progression"] = {"name": "schedule", "label": "schedule",
                          "complexities": [*map(float, curriculum), 1.0],
                          "starts": [k * source_steps for k in range(n + 1)]}
    sub["baseline"] = {"name": "none"}
    sub["total_steps"] = n * source_steps + target_steps
    sub["seed"] = int(seed)
    sub["eval_from"] = n * source_steps if eval_every else sub["total_steps"]
    sub["eval_every"] = int(eval_every or sub["total_steps"])
    sub["checkpoint_every"] = None
    return OmegaConf.create(sub)


def run_seed(seed: int, k: int) -> int:
    """Run k of every score uses the same seed, whatever the curriculum."""
    return int(np.random.SeedSequence([seed, k]).generate_state(1)[0] % (2**31))


def run_hts_cr(cfg: DictConfig, out: Path) -> float:
    from runner.run import run
    b = cfg.baseline
    total = int(cfg.total_steps)
    source_steps = max(1, int(b.source_fraction * total))
    target_steps = max(1, int(b.target_fraction * total))
    budget = float(b.budget_multiplier) * total
    runs = int(b.runs_per_evaluation)
    rollout = int(ppo_settings(cfg)["n_steps"]) * int(cfg.workers)  # PPO trains in whole rollouts
    log = CsvLog(out / "hts_cr_search.csv", FIELDS).open()
    state = {"spent": 0, "best": -np.inf, "best_c": None}

    def evaluate(curriculum: tuple) -> float:
        steps = len(curriculum) * source_steps + target_steps
        cost = runs * int(np.ceil(steps / rollout)) * rollout
        if state["spent"] + cost > budget:
            raise BudgetSpent
        folder = out / "search" / f"{log.rows:03d}_{_name(curriculum)}"
        scores = []
        for k in range(runs):
            sub = schedule_cfg(cfg, curriculum, source_steps, target_steps,
                               run_seed(cfg.seed, k), None)
            sub.progress_bar = False
            scores.append(run(sub, folder / f"run_{k}", quiet=True))
            # keep the sub-run's logs, drop its weights
            shutil.rmtree(folder / f"run_{k}" / "ckpt", ignore_errors=True)
            (folder / f"run_{k}" / "model.zip").unlink(missing_ok=True)
        score = float(np.mean(scores))
        state["spent"] += cost
        if score > state["best"]:
            state["best"], state["best_c"] = score, curriculum
        log.append([{"evaluation": log.rows, "curriculum": _name(curriculum), "score": score,
                     "env_steps": state["spent"], "best_so_far": state["best"],
                     "best_curriculum": _name(state["best_c"])}])
        print(f"HTS-CR {log.rows:>2}: {_name(curriculum):<22} score {score:.4g}  "
              f"(best {state['best']:.4g}, {state['spent']:,}/{budget:,.0f} steps)")
        return score

    best, _ = search(tuple(float(s) for s in b.sources), int(b.max_length), evaluate)
    if best is None:
        raise RuntimeError(
            f"HTS-CR: the budget ({budget:,.0f} steps) cannot pay for one score "
            f"({runs} runs); raise baseline.budget_multiplier or lower the fractions")
    # The learning curve of the best curriculum: its sources, then a full run's steps on
    # the target, evaluated as usual. Written into this run's own folder.
    final = schedule_cfg(cfg, best, source_steps, total, cfg.seed, eval_interval(cfg, total))
    return run(final, out, quiet=True, check_finished=False)
