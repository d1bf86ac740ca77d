"""Reverse Curriculum Generation in the runner: every worker starts its episodes from a
uniform draw of the shared start list; every ``rollouts_per_iteration`` PPO rollouts the
main process measures each start's success from those episodes, runs one RCG iteration
(``baselines.rcg``) and hands the new list to every worker.

Logged like a progression: each episode's row in ``curriculum.csv`` carries the start
used (``task.start``) and, as the complexity, its path distance to the goal over the
target start's; ``rcg.csv`` holds one row per iteration (good / too easy / too hard
counts, replay size, fallback)."""

from __future__ import annotations

import functools

import numpy as np
from omegaconf import DictConfig, OmegaConf

import envs
from baselines.rcg import ReverseCurriculum
from curriculum.progression import Constant
from curriculum.wrapper import CurriculumWrapper
from envs.protocols import StartStateEnv
from runner.config import Setup, rollout_steps, validate
from runner.io import CsvLog
from runner.ppo import Run



def applies(domain: DictConfig) -> str | None:
    """RCG needs start states that can be set and reached by random actions."""
    kwargs = OmegaConf.to_container(domain.env, resolve=True)
    if envs.supports(domain.name, StartStateEnv, **kwargs):
        return None
    return ("it needs start states that random actions can reach "
            "(envs.protocols.StartStateEnv), which this env does not offer")


def train_rcg(cfg: DictConfig, out, setup: Setup | None = None) -> float:
    """PPO on the starts RCG hands the workers (a plugin of the PPO run)."""
    setup = setup or validate(cfg)
    s = setup.seeds
    return Run(cfg, out, plugin=RCGPlugin(cfg, out, s["env"], s["progression"][0]),
               setup=setup).train()


class StartList:
    """A worker's task source (``curriculum.wrapper.TaskSource``): a start state drawn
    uniformly from the list RCG shares with every worker; its complexity is the start's
    distance to the goal over the target start's."""

    def __init__(self, starts, seed):
        self.starts = list(starts)
        self.rng = np.random.default_rng(seed)

    def set_starts(self, starts) -> None:
        self.starts = list(starts)

    def next_task(self, env) -> dict:
        start = self.starts[int(self.rng.integers(len(self.starts)))]
        c = min(1.0, env.state_distance(start) / env.d_max)
        return {"params": {env.start_key: start}, "task": {"start": start},
                "complexity": c, "mapped_complexity": c}

    def state_dict(self) -> dict:
        return {"starts": self.starts, "rng": self.rng.bit_generator.state}

    def load_state_dict(self, state: dict) -> None:
        self.starts = list(state["starts"])
        self.rng.bit_generator.state = state["rng"]


def make_rcg_worker(domain: str, env_kwargs: dict, performance: str, starts, seed: int):
    from stable_baselines3.common.monitor import Monitor
    env = CurriculumWrapper(Monitor(envs.make(domain, **env_kwargs)), Constant(1.0),
                            mapping=None, performance=performance,
                            task_source=StartList(starts, seed))
    env.reset(seed=seed)
    return env


class Walker:
    """Random walks of uniformly random actions in a private env of the main process.

    ``action_repeat``: each of the walk's decisions (T_B of them) holds one random action
    for that many env steps, and the state after the decision is collected; in the
    damped mazes single-step random pushes cancel out and barely move the agent
    (``scripts/rcg_walks.py`` measures it)."""

    def __init__(self, domain: str, env_kwargs: dict, action_repeat: int = 1):
        if int(action_repeat) != action_repeat or action_repeat < 1:
            raise ValueError(f"action_repeat must be an integer >= 1, got {action_repeat!r}")
        self.env = envs.make(domain, **env_kwargs)
        self.space = self.env.action_space
        self.action_repeat = int(action_repeat)

    def _action(self, rng):
        if hasattr(self.space, "n"):
            return int(rng.integers(self.space.n))
        return rng.uniform(self.space.low, self.space.high).astype(self.space.dtype)

    def __call__(self, seed_state, length: int, rng) -> list:
        env = self.env
        env.reset(seed=int(rng.integers(2**31)))
        env.place(seed_state)
        out = []
        for _ in range(length):
            action = self._action(rng)
            for _ in range(self.action_repeat):
                _, _, terminated, _, info = env.step(action)
                if terminated and not info.get("is_success"):
                    return out  # a failure ends the walk (the grid world's pits)
            state = env.agent_state()
            if env.valid_start(state):
                out.append(state)
        return out


def iteration_plan(cfg: DictConfig) -> dict:
    """How RCG's iterations fit the budget (docs/design.md, "Reverse curriculum"): PPO
    rollouts per iteration so that ``baseline.iterations`` fit in ``total_steps``; the
    episodes an iteration holds if every one ran to the cap
    (``domain.rcg.episode_length``); and the starts per iteration (N_new + N_old, 2:1,
    at most the configured values) that keep the expected share of measured starts with
    ``min_rollouts`` episodes (Poisson, uniform draws of the starts) at ``min_share``."""
    from scipy import stats
    b = cfg.baseline
    rollout = rollout_steps(cfg)
    total = int(cfg.total_steps)
    rollouts = max(1, total // (int(b.iterations) * rollout))
    episodes = rollouts * rollout / float(cfg.domain.rcg.episode_length)

    def share(n_starts: int) -> float:  # P(Poisson(episodes / n_starts) >= min_rollouts)
        return float(stats.poisson.sf(int(b.min_rollouts) - 1, episodes / n_starts))

    n_new, n_old = int(b.n_new), int(b.n_old)
    while n_new > 2 and share(n_new + n_old) < float(b.min_share):
        n_new -= 2
        n_old = min(int(b.n_old), n_new // 2)
    return {"rollout": rollout, "rollouts_per_iteration": rollouts,
            "iterations": total // (rollouts * rollout), "episodes": episodes,
            "n_new": n_new, "n_old": n_old, "share": share(n_new + n_old)}


def _round_key(state, tol: float) -> tuple:
    return tuple(np.round(np.asarray(state, float) / tol).astype(int).tolist())


class RCGPlugin:
    """What the runner asks of a baseline that sets the workers' tasks itself."""

    task_fields = ["task.start"]

    def __init__(self, cfg: DictConfig, out, worker_seeds, algo_seed: int):
        b = cfg.baseline
        d = cfg.domain
        self.env_kwargs = OmegaConf.to_container(d.env, resolve=True)
        self.domain, self.performance = d.name, d.performance
        self.walker = Walker(d.name, self.env_kwargs, int(b.walk_action_repeat))
        self.plan = iteration_plan(cfg)
        tol = float(b.dedup_tol) * float(self.walker.env.state_scale)
        self.algo = ReverseCurriculum(
            self.walker.env.goal_state(), self.walker, n_states=int(b.n_states),
            n_new=self.plan["n_new"], n_old=self.plan["n_old"], walk_length=int(b.walk_length),
            replay=b.replay, low=float(b.low), high=float(b.high),
            min_rollouts=int(b.min_rollouts), n_replay_seeds=int(b.n_replay_seeds),
            replay_keep=(float(b.replay_keep_low), float(b.replay_keep_high)),
            replay_alpha=float(b.replay_alpha),
            key=functools.partial(_round_key, tol=tol), seed=algo_seed,
            max_walk_length=int(b.max_walk_length))
        self.every = self.plan["rollouts_per_iteration"]
        self.worker_seeds = worker_seeds
        self.rollouts = 0
        self.results: dict = {}
        self.log = CsvLog(out / "rcg.csv", ["step", "iteration", "measured", "good", "too_easy",
                                            "too_hard", "replay", "fallback", "walk_length",
                                            "starts"])

    def factories(self):
        return [functools.partial(make_rcg_worker, self.domain, self.env_kwargs,
                                  self.performance, self.algo.starts, s)
                for s in self.worker_seeds]

    def open_logs(self, keep_rows=None):
        self.log.open(keep_rows)

    def on_episode(self, worker: int, rec: dict) -> None:
        self.results.setdefault(tuple(rec["task"]["start"]), []).append(float(rec["success"]))

    def after_rollout(self, model, venv) -> None:
        self.rollouts += 1
        if self.rollouts % self.every:
            return
        stats = self.algo.iterate(self.results)
        self.results = {}
        venv.env_method("call_task_source", "set_starts", self.algo.starts)
        self.log.append([{"step": model.num_timesteps, **stats}])

    def state_dict(self) -> dict:
        return {"algo": self.algo.state_dict(), "rollouts": self.rollouts,
                "results": self.results, "log_rows": self.log.rows}

    def load_state_dict(self, state: dict) -> None:
        self.algo.load_state_dict(dict(state["algo"]))
        self.rollouts, self.results = state["rollouts"], state["results"]
