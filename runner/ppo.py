"""PPO training in a run folder: the workers (Monitor -> env -> CurriculumWrapper), the
vec env, PPO's settings, and :class:`Run`, which trains and wires the parts: the
evaluation (``runner.evaluation``), checkpoints (``runner.checkpoint``) and the SB3
callback (``runner.callback``).

``train_ppo(cfg, out)`` trains (or resumes from ``out/ckpt``) and returns the final
evaluation metric; it writes ``curriculum.csv`` (one row per finished episode),
``eval.csv``, SB3's ``progress.csv`` and TensorBoard events, ``ckpt/`` and
``model.zip``. The folder's lifecycle (``config.yaml``, ``meta.json``, skipping a
finished run) is ``runner.folder``'s.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path
from typing import Protocol

from omegaconf import DictConfig, OmegaConf

import envs
from curriculum.mapping import Mapping
from curriculum.wrapper import CurriculumWrapper
from runner import checkpoint
from runner.checkpoint import CheckpointError  # noqa: F401 - raised by Run.train
from runner.config import Setup, validate
from runner.evaluation import Evaluations, Evaluator
from runner.io import CsvLog
from runner.scoring import EpisodeScorer

CURRICULUM_FIELDS = ["step", "worker", "episode", "worker_step", "complexity",
                     "mapped_complexity", "performance", "return", "length"]


def episode_row(step: int, worker: int, rec: dict) -> dict:
    """A finished episode's line of ``curriculum.csv``: :data:`CURRICULUM_FIELDS`, then
    the task's parameters as ``task.<name>``."""
    row = {"step": step, "worker": worker, "episode": rec["episode"],
           "worker_step": rec["step"], "complexity": rec["complexity"],
           "mapped_complexity": rec["mapped_complexity"], "performance": rec["performance"],
           "return": rec["return"], "length": rec["length"]}
    row.update({f"task.{k}": v for k, v in rec["task"].items()})
    return row


def make_worker(domain: str, env_kwargs: dict, progression, mapping: dict,
                performance: str, noise, seed: int, entry: dict | None = None):
    """One worker's env inside its own curriculum (module level: SubprocVecEnv pickles it).
    ``entry``: the domain's ``entry_point`` and ``evaluate`` when it comes from outside
    ``envs`` (a subprocess worker registers it again)."""
    from stable_baselines3.common.monitor import Monitor
    if entry and entry.get("entry_point"):
        envs.register(domain, entry["entry_point"], entry.get("evaluate"))
    env = Monitor(envs.make(domain, **env_kwargs))
    wrapped = CurriculumWrapper(env, progression,
                                Mapping.from_config(mapping), performance, noise)
    wrapped.reset(seed=seed)  # seeds the env's generator once; later resets continue it
    return wrapped


def worker_factories(cfg: DictConfig, setup: Setup | None = None):
    """Each worker's factory, on the setup's progressions (``validate(cfg)``'s when none
    is given)."""
    setup = setup or validate(cfg)
    d = cfg.domain
    env_kwargs = OmegaConf.to_container(d.env, resolve=True)
    entry = {"entry_point": d.get("entry_point"), "evaluate": d.get("evaluate")}
    return [functools.partial(make_worker, d.name, env_kwargs, prog, setup.mapping,
                              d.performance, setup.noise, s, entry)
            for prog, s in zip(setup.progressions, setup.seeds["env"])]


def build_venv(cfg: DictConfig, fns, normalize_from: Path | None = None,
               settings: dict | None = None):
    """The workers' vec env, with reward normalisation when PPO's ``settings`` (the run's
    ``Setup.ppo``; read from ``cfg`` when not given) ask for it: fresh, or its statistics
    loaded from ``normalize_from`` (a checkpoint's ``VecNormalize.save``)."""
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecNormalize
    if cfg.vec_env == "subproc":
        import multiprocessing
        # Inside a joblib (loky) job the default start method is 'loky', which
        # multiprocessing cannot find a context for (docs/design.md, Platform): force forkserver.
        multiprocessing.set_start_method("forkserver", force=True)
        venv = SubprocVecEnv(fns, start_method="forkserver")
    else:
        venv = DummyVecEnv(fns)
    if settings is None:
        from runner.config import ppo_settings
        settings = ppo_settings(cfg)
    if settings["normalize_reward"]:  # with the domain's own discount, where it sets one
        if normalize_from is not None and normalize_from.exists():
            return VecNormalize.load(str(normalize_from), venv)
        venv = VecNormalize(venv, norm_obs=False, norm_reward=True, gamma=settings["gamma"])
    return venv


def ppo_kwargs(settings: dict) -> dict:
    """PPO's keyword arguments from the run's PPO settings (``Setup.ppo``)."""
    import torch.nn as nn
    algo = dict(settings)
    algo.pop("normalize_reward")
    act = {"tanh": nn.Tanh, "relu": nn.ReLU}[algo.pop("activation")]
    net = algo.pop("net_arch")
    policy = {"net_arch": net, "activation_fn": act}
    features = algo.pop("features_extractor")
    if features is not None:  # else SB3's default: the observation flattened
        from runner.networks import FEATURES
        policy.update(features_extractor_class=FEATURES[features["name"]],
                      features_extractor_kwargs={k: v for k, v in features.items()
                                                 if k != "name"})
    return {**algo, "policy_kwargs": policy}


class Plugin(Protocol):
    """A method that sets the workers' tasks itself (``runner.rcg.RCGPlugin``): it supplies
    the worker factories, sees every finished episode, acts after each rollout and
    checkpoints with the run."""

    task_fields: list[str]   # its columns of curriculum.csv (``task.<name>``)

    def factories(self) -> list:
        """The workers' env factories, in place of the progressions'."""

    def open_logs(self, keep_rows=None) -> None:
        """Open its own logs, afresh (None) or keeping what a checkpoint counted."""

    def on_episode(self, worker: int, rec: dict) -> None:
        """A worker's episode ended (``info["curriculum"]``)."""

    def after_rollout(self, model, venv) -> None:
        """After each rollout, before PPO trains on it."""

    def state_dict(self) -> dict:
        """Its checkpointed state, with ``log_rows``: its logs' row counts."""

    def load_state_dict(self, state: dict) -> None:
        ...


class Run:
    """One PPO training in ``out_dir`` on ``setup`` (``validate(cfg)``'s when none is
    given). ``plugin``: a method that sets the workers' tasks itself (:class:`Plugin`).
    The callback's hooks (``runner.callback.Hooks``) are its ``on_*`` and ``*_rollout``
    methods."""

    def __init__(self, cfg: DictConfig, out_dir: Path, plugin: Plugin | None = None,
                 setup: Setup | None = None):
        self.cfg = cfg
        self.setup = setup or validate(cfg)
        self.out = Path(out_dir)
        self.plugin = plugin
        task_keys = (plugin.task_fields if plugin
                     else [f"task.{k}" for k in cfg.domain.mapping])
        self.curriculum_log = CsvLog(self.out / "curriculum.csv", CURRICULUM_FIELDS + task_keys)
        # a teacher's state after every rollout, per worker (ALP-GMM's mixture, SPDL's Beta)
        summary = getattr(self.setup.progressions[0], "SUMMARY_FIELDS", ())
        self.teacher_log = (CsvLog(self.out / "teacher.csv", ["step", "worker", *summary])
                            if summary and plugin is None else None)
        self.shared_teacher = bool(cfg.progression.get("shared"))
        # a progression that learns from each episode's score (PLR): its scorer
        learner = getattr(self.setup.progressions[0], "teacher", self.setup.progressions[0])
        self.scorer = (EpisodeScorer(int(cfg.workers), learner.score)
                       if plugin is None and hasattr(learner, "record") else None)
        self.robust = self.scorer is not None and bool(getattr(learner, "robust", False))
        self.evals = Evaluations(Evaluator(cfg, self.setup.seeds["eval"]),
                                 CsvLog(self.out / "eval.csv", None),
                                 self.setup.eval_every, int(cfg.eval_from or 0))
        self.ckpt_every = int(cfg.checkpoint_every or self.setup.eval_every)
        self.next_ckpt = self.ckpt_every
        self.rows: list[dict] = []   # the rollout's finished episodes, written at its end
        self.bar = None
        self.venv = None

    # -- checkpoints ------------------------------------------------------------------
    def save_checkpoint(self, model) -> None:
        checkpoint.save(self.out, model, self.venv, {
            "rows": {"curriculum": self.curriculum_log.rows, "eval": self.evals.log.rows,
                     "teacher": self.teacher_log.rows if self.teacher_log else None},
            "next_eval": self.evals.next, "last_eval": self.evals.last,
            "plugin": self.plugin.state_dict() if self.plugin else None,
            "scorer": self.scorer.state_dict() if self.scorer else None})

    def _resume(self, model, state: dict) -> None:
        """Logs, schedule and plugin as the checkpoint left them; the workers, PPO's
        view of them and the random generators last (``checkpoint.restore``)."""
        self.curriculum_log.open(keep_rows=state["rows"]["curriculum"])
        if self.teacher_log is not None:
            self.teacher_log.open(keep_rows=state["rows"].get("teacher") or 0)
        self.evals.resume(state)
        if self.scorer is not None:
            self.scorer.load_state_dict(state["scorer"])
        if self.plugin:
            self.plugin.load_state_dict(state["plugin"])
            self.plugin.open_logs(keep_rows=state["plugin"]["log_rows"])
        self.next_ckpt = model.num_timesteps + self.ckpt_every
        checkpoint.restore(model, self.venv, state)

    def _start(self) -> None:
        self.curriculum_log.open()
        if self.teacher_log is not None:
            self.teacher_log.open()
        if self.plugin:
            self.plugin.open_logs()

    # -- the callback's hooks ---------------------------------------------------------
    def on_episode(self, step: int, worker: int, rec: dict) -> None:
        self.rows.append(episode_row(step, worker, rec))
        if self.scorer is not None:
            self.scorer.finished(worker, rec["complexity"])
        if self.plugin:
            self.plugin.on_episode(worker, rec)

    def on_progress(self, steps: int) -> None:
        self.bar.update(steps - self.bar.n)

    def before_rollout(self, model) -> None:
        if model.num_timesteps >= self.next_ckpt:
            self.save_checkpoint(model)
            self.next_ckpt = model.num_timesteps + self.ckpt_every

    def after_rollout(self, model) -> None:
        self.curriculum_log.append(self.rows)
        self.rows = []
        if self.scorer is not None:  # each finished episode's score, before PPO's update
            if self.robust:          # which levels were replays: the steps PPO trains on
                draws = self.venv.env_method("call_progression", "take_draws")
                for worker, replays in enumerate(draws):
                    self.scorer.drawn(worker, replays)
            buffer = model.rollout_buffer
            scores, keep = self.scorer.rollout(buffer.advantages, buffer.episode_starts)
            for worker, level, score in scores:
                self.venv.env_method("call_progression", "record", level, score,
                                     indices=[worker])
            if self.robust:
                buffer.keep = keep
        if self.teacher_log is not None:
            # a shared teacher is one state, logged once (worker "shared")
            shared = self.shared_teacher
            summaries = self.venv.env_method("progression_summary",
                                             indices=[0] if shared else None)
            self.teacher_log.append(
                [{"step": model.num_timesteps, "worker": "shared" if shared else i, **s}
                 for i, s in enumerate(summaries)])
        if self.plugin:
            self.plugin.after_rollout(model, self.venv)
        if self.evals.due(model.num_timesteps):
            self.evaluate(model)

    def evaluate(self, model) -> None:
        row = self.evals.run(model)
        self.bar.set_postfix(eval=f"{row['metric']:.3g}", refresh=False)

    # -- the run ----------------------------------------------------------------------
    def _algorithm(self):
        """SB3's PPO, or robust PLR's (``runner.robust.RobustPPO``)."""
        if not self.robust:
            from stable_baselines3 import PPO
            return PPO
        from runner.robust import RobustPPO
        return RobustPPO

    def train(self) -> float:
        import torch
        from stable_baselines3.common.logger import configure
        from stable_baselines3.common.utils import set_random_seed
        from tqdm import tqdm

        from runner.callback import RunMonitor

        cfg = self.cfg
        total = int(cfg.total_steps)
        torch.set_num_threads(int(cfg.torch_threads))
        torch.backends.mkldnn.enabled = bool(cfg.get("torch_mkldnn", True))
        resumed = checkpoint.load(self.out)
        self.venv = build_venv(cfg, self.plugin.factories() if self.plugin
                               else worker_factories(cfg, self.setup),
                               resumed[0] / "vecnormalize.pkl" if resumed else None,
                               self.setup.ppo)
        if (self.out / "progress.csv").exists():  # SB3 rewrites it: keep the old segment
            k = len(list(self.out.glob("progress.*.csv")))
            (self.out / "progress.csv").rename(self.out / f"progress.{k}.csv")
        logger = configure(str(self.out), ["csv", "tensorboard"])
        if resumed:
            path, state = resumed
            print(f"{self.out}: resuming from step {int(state['num_timesteps']):,}",
                  file=sys.stderr)
            model = self._algorithm().load(path / "model.zip", env=self.venv, device="cpu")
            self._resume(model, state)
        else:
            set_random_seed(self.setup.seeds["torch"])
            extra = {}
            if self.robust:
                from runner.robust import MaskedRolloutBuffer
                extra["rollout_buffer_class"] = MaskedRolloutBuffer
                # the levels the workers' construction drew are never played (PPO resets)
                self.venv.env_method("call_progression", "take_draws")
            model = self._algorithm()("MlpPolicy", self.venv, device="cpu", verbose=0,
                                       **ppo_kwargs(self.setup.ppo), **extra)
            self._start()
        model.set_logger(logger)
        self.bar = tqdm(total=total, initial=model.num_timesteps, unit="step",
                        desc=f"{cfg.domain.name}/{cfg.method}/seed={cfg.seed}",
                        disable=not cfg.progress_bar, mininterval=1.0, dynamic_ncols=True)
        try:
            if model.num_timesteps == 0 and self.evals.next == 0:
                self.evaluate(model)
            remaining = total - model.num_timesteps
            if remaining > 0:
                model.learn(total_timesteps=remaining, reset_num_timesteps=False,
                            callback=RunMonitor(self))
            if self.evals.behind(model.num_timesteps):
                self.evaluate(model)
            self.save_checkpoint(model)
            model.save(self.out / "model.zip")
        finally:
            self.bar.close()
            self.venv.close()
        return float(self.evals.last["metric"])


def train_ppo(cfg: DictConfig, out: Path, setup: Setup | None = None) -> float:
    """The plain method: PPO on the workers' own progressions."""
    return Run(cfg, out, setup=setup).train()
