"""A run's evaluation on the target task: the episodes (:class:`Evaluator`) and their
schedule and log, ``eval.csv`` (:class:`Evaluations`)."""

from __future__ import annotations

import numpy as np
from omegaconf import DictConfig, OmegaConf

import envs
from runner.io import CsvLog


class Evaluator:
    """The domain's evaluation on the target task, with the run's fixed eval seed.

    ``domain.eval.deterministic`` picks the policy's mode (its greedy action) or its own
    stochastic actions. Stochastic actions are drawn from torch's global generator, so
    the evaluation forks it: it runs on a generator seeded from the run's eval seed and
    the step, and training's random stream continues as if no evaluation had run. The
    episodes run side by side, one ``predict`` per step for all of them
    (``envs.BatchPolicy``; docs/design.md, "Evaluation"); ``batched = False`` plays
    them one after another, as before (``scripts/bench_eval.py`` times the two)."""

    batched = True

    def __init__(self, cfg: DictConfig, seed: int):
        self.domain = cfg.domain.name
        self.episodes = int(cfg.eval_episodes)
        self.deterministic = bool(cfg.domain.eval.deterministic)
        self.seed = int(seed)
        self.env_kwargs = OmegaConf.to_container(cfg.domain.env, resolve=True)

    def __call__(self, model) -> dict:
        import torch

        def predict(obs):
            return model.predict(obs, deterministic=self.deterministic)[0]
        policy = envs.BatchPolicy(predict) if self.batched else predict
        torch_seed = int(np.random.SeedSequence([self.seed, int(model.num_timesteps)])
                         .generate_state(1)[0])
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(torch_seed)
            return envs.evaluate(self.domain, policy, self.episodes, self.seed,
                                 **self.env_kwargs)


class Evaluations:
    """When the run evaluates (from ``first``, then every ``every`` env steps, checked
    after each rollout) and ``eval.csv``, one row per evaluation (its columns: the
    first evaluation's results)."""

    def __init__(self, evaluate: Evaluator, log: CsvLog, every: int, first: int = 0):
        self.evaluate, self.log, self.every = evaluate, log, int(every)
        self.next = int(first)
        self.last: dict | None = None

    def due(self, step: int) -> bool:
        return step >= self.next

    def run(self, model) -> dict:
        """Evaluate now and log the row; the next one is ``every`` steps on."""
        res = self.evaluate(model)
        row = {"step": model.num_timesteps, "metric": res["metric"], "episodes": res["episodes"],
               **{k: v for k, v in res.items() if k not in ("metric", "episodes")}}
        if self.log.fields is None:
            self.log.fields = list(row)
            self.log.open()
        self.log.append([row])
        self.last = row
        self.next = model.num_timesteps + self.every
        return row

    def behind(self, step: int) -> bool:
        """No evaluation yet at ``step`` (the run's end evaluates once more)."""
        return self.last is None or self.last["step"] < step

    def resume(self, state: dict) -> None:
        """As a checkpoint's ``state`` left them: the log's rows, the schedule."""
        if self.log.path.exists():
            self.log.open(keep_rows=state["rows"]["eval"])
        self.next, self.last = state["next_eval"], state["last_eval"]
