"""PPO training in a run folder: the workers (Monitor -> env -> CurriculumWrapper), the
vec env, PPO's settings, the evaluation, checkpoints and the callback that logs them.

``train_ppo(cfg, out)`` trains (or resumes from ``out/ckpt``) and returns the final
evaluation metric; it writes ``curriculum.csv`` (one row per finished episode),
``eval.csv``, SB3's ``progress.csv`` and TensorBoard events, ``ckpt/`` and
``model.zip``. The folder's lifecycle (``config.yaml``, ``meta.json``, skipping a
finished run) is ``runner.folder``'s.
"""

from __future__ import annotations

import functools
import pickle
import random
import shutil
import sys
import zipfile
from pathlib import Path

import numpy as np
from omegaconf import DictConfig, OmegaConf

import envs
from curriculum.mapping import Mapping
from curriculum.wrapper import CurriculumWrapper
from runner.config import (ConfigError, eval_interval, noise_for, ppo_settings,
                           progression_class, seeds, worker_progressions)
from runner.folder import record_wall
from runner.io import CsvLog, write_atomic

# 2: every worker pickled mid-episode with PPO's last observations, taken after the
# update (an exact resume); 1 (read still): progressions and counters only, the
# episodes in flight restarted
CHECKPOINT_VERSION = 2
KEEP_CHECKPOINTS = 2      # the latest and the one before it (a damaged latest falls back)
CURRICULUM_FIELDS = ["step", "worker", "episode", "worker_step", "complexity",
                     "mapped_complexity", "performance", "return", "length"]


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


def worker_factories(cfg: DictConfig):
    d = cfg.domain
    env_kwargs = OmegaConf.to_container(d.env, resolve=True)
    mapping = OmegaConf.to_container(d.mapping, resolve=True)
    noise = noise_for(cfg)
    env_seeds = seeds(cfg.seed, cfg.workers)["env"]
    entry = {"entry_point": d.get("entry_point"), "evaluate": d.get("evaluate")}
    return [functools.partial(make_worker, d.name, env_kwargs, prog, mapping, d.performance,
                              noise, s, entry)
            for prog, s in zip(worker_progressions(cfg), env_seeds)]


def build_venv(cfg: DictConfig, fns, normalize_from: Path | None = None):
    """The workers' vec env, with reward normalisation when configured: fresh, or its
    statistics loaded from ``normalize_from`` (a checkpoint's ``VecNormalize.save``)."""
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecNormalize
    if cfg.vec_env == "subproc":
        import multiprocessing
        # Inside a joblib (loky) job the default start method is 'loky', which
        # multiprocessing cannot find a context for (docs/design.md, Platform): force forkserver.
        multiprocessing.set_start_method("forkserver", force=True)
        venv = SubprocVecEnv(fns, start_method="forkserver")
    else:
        venv = DummyVecEnv(fns)
    algo = ppo_settings(cfg)  # the domain's own discount, where it sets one
    if algo["normalize_reward"]:
        if normalize_from is not None and normalize_from.exists():
            return VecNormalize.load(str(normalize_from), venv)
        venv = VecNormalize(venv, norm_obs=False, norm_reward=True, gamma=algo["gamma"])
    return venv


def ppo_kwargs(cfg: DictConfig) -> dict:
    import torch.nn as nn
    algo = ppo_settings(cfg)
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

    def __init__(self, cfg: DictConfig):
        self.domain = cfg.domain.name
        self.episodes = int(cfg.eval_episodes)
        self.deterministic = bool(cfg.domain.eval.deterministic)
        self.seed = seeds(cfg.seed, cfg.workers)["eval"]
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


def _callback_class():
    from stable_baselines3.common.callbacks import BaseCallback

    class RunMonitor(BaseCallback):
        """Logs finished episodes, evaluates, checkpoints and shows progress."""

        def __init__(self, run: "Run"):
            super().__init__()
            self.run = run
            self.rows: list[dict] = []

        def _on_step(self) -> bool:
            for i, info in enumerate(self.locals["infos"]):
                rec = info.get("curriculum")
                if rec and "performance" in rec:
                    row = {"step": self.num_timesteps, "worker": i, "episode": rec["episode"],
                           "worker_step": rec["step"], "complexity": rec["complexity"],
                           "mapped_complexity": rec["mapped_complexity"],
                           "performance": rec["performance"], "return": rec["return"],
                           "length": rec["length"]}
                    row.update({f"task.{k}": v for k, v in rec["task"].items()})
                    self.rows.append(row)
                    if self.run.plugin:
                        self.run.plugin.on_episode(i, rec)
            self.run.bar.update(self.num_timesteps - self.run.bar.n)
            return True

        def _on_rollout_start(self) -> None:
            # PPO has trained on the last rollout: a checkpoint here loses nothing
            self.run.before_rollout(self.model)

        def _on_rollout_end(self) -> None:
            self.run.curriculum_log.append(self.rows)
            self.rows = []
            if self.run.teacher_log is not None:
                # a shared teacher is one state, logged once (worker "shared")
                shared = bool(self.run.cfg.progression.get("shared"))
                summaries = self.run.venv.env_method("progression_summary",
                                                     indices=[0] if shared else None)
                self.run.teacher_log.append(
                    [{"step": self.num_timesteps, "worker": "shared" if shared else i, **s}
                     for i, s in enumerate(summaries)])
            if self.run.plugin:
                self.run.plugin.after_rollout(self.model, self.run.venv)
            self.run.after_rollout(self.model)

    return RunMonitor


class Run:
    """One PPO training in ``out_dir``. ``plugin``: a method that sets the workers' tasks
    itself (RCG): it supplies the worker factories, sees every finished episode and
    acts after each rollout, and checkpoints with the run."""

    def __init__(self, cfg: DictConfig, out_dir: Path, plugin=None):
        self.cfg = cfg
        self.out = Path(out_dir)
        self.eval_every = eval_interval(cfg, int(cfg.total_steps))
        self.ckpt_every = int(cfg.checkpoint_every or self.eval_every)
        self.next_eval = int(cfg.eval_from or 0)
        self.next_ckpt = self.ckpt_every
        self.last_eval: dict | None = None
        self.evaluate = Evaluator(cfg)
        self.plugin = plugin
        task_keys = (plugin.task_fields if plugin
                     else [f"task.{k}" for k in cfg.domain.mapping])
        self.curriculum_log = CsvLog(self.out / "curriculum.csv", CURRICULUM_FIELDS + task_keys)
        # a teacher's state after every rollout, per worker (ALP-GMM's mixture, SPDL's Beta)
        summary = getattr(progression_class(cfg.progression), "SUMMARY_FIELDS", ())
        self.teacher_log = (CsvLog(self.out / "teacher.csv", ["step", "worker", *summary])
                            if summary and plugin is None else None)
        self.eval_log = CsvLog(self.out / "eval.csv", None)
        self.bar = None
        self.venv = None

    # -- checkpoints ------------------------------------------------------------------
    def save_checkpoint(self, model) -> None:
        import torch
        from stable_baselines3.common.vec_env import VecNormalize
        ckpt = self.out / "ckpt"
        ckpt.mkdir(exist_ok=True)
        name = f"step_{model.num_timesteps:012d}"
        tmp = ckpt / f".{name}.tmp"
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir()
        model.save(tmp / "model.zip")
        normalize = isinstance(self.venv, VecNormalize)
        if normalize:  # its statistics; its per-worker returns are in flight (below)
            self.venv.save(str(tmp / "vecnormalize.pkl"))
        state = {"version": CHECKPOINT_VERSION, "num_timesteps": model.num_timesteps,
                 # the episodes in flight: every worker whole, and what PPO holds of them
                 # in one process, pickled together: objects they share stay shared
                 "snapshots": (pickle.dumps(self._inner_venv().envs) if self._in_process()
                               else self.venv.env_method("snapshot")),
                 "last_obs": model._last_obs,
                 "last_episode_starts": model._last_episode_starts,
                 "last_original_obs": getattr(model, "_last_original_obs", None),
                 "normalize_returns": self.venv.returns if normalize else None,
                 "ep_info_buffer": model.ep_info_buffer,
                 "ep_success_buffer": model.ep_success_buffer,
                 "episode_num": model._episode_num,
                 "rows": {"curriculum": self.curriculum_log.rows, "eval": self.eval_log.rows,
                          "teacher": self.teacher_log.rows if self.teacher_log else None},
                 "next_eval": self.next_eval, "last_eval": self.last_eval,
                 "plugin": self.plugin.state_dict() if self.plugin else None,
                 "torch_rng": torch.get_rng_state(), "numpy_rng": np.random.get_state(),
                 "python_rng": random.getstate()}
        with open(tmp / "state.pkl", "wb") as f:
            pickle.dump(state, f)
        final = ckpt / name
        shutil.rmtree(final, ignore_errors=True)
        tmp.rename(final)
        record_wall(self.out)  # the time to here counts, should the run be killed now
        write_atomic(ckpt / "latest", name + "\n")
        # this checkpoint and the one before it: a damaged latest falls back to that one
        for old in sorted(ckpt.glob("step_*"), reverse=True)[KEEP_CHECKPOINTS:]:
            shutil.rmtree(old, ignore_errors=True)

    def _inner_venv(self):
        return getattr(self.venv, "venv", self.venv)  # under VecNormalize, if any

    def _in_process(self) -> bool:
        from stable_baselines3.common.vec_env import DummyVecEnv
        return isinstance(self._inner_venv(), DummyVecEnv)

    def _restore_in_flight(self, model, path: Path, state: dict) -> None:
        """The workers and PPO's view of them as the checkpoint left them, so training
        continues as if never stopped. A version-1 checkpoint restores the progressions
        and counters only; its episodes in flight restart from a reset."""
        if state.get("version", 1) >= 2:
            if isinstance(state["snapshots"], bytes):
                for worker, saved in zip(self._inner_venv().envs, pickle.loads(state["snapshots"])):
                    worker.__dict__.update(saved.__dict__)
            else:
                for i, blob in enumerate(state["snapshots"]):
                    self.venv.env_method("restore", blob, indices=[i])
            model._last_obs = state["last_obs"]
            model._last_episode_starts = state["last_episode_starts"]
            if state["last_original_obs"] is not None:
                model._last_original_obs = state["last_original_obs"]
            if state["normalize_returns"] is not None:
                self.venv.returns = state["normalize_returns"]
            model.ep_info_buffer = state["ep_info_buffer"]
            model.ep_success_buffer = state["ep_success_buffer"]
            model._episode_num = state["episode_num"]
            return
        if (path / "reward_norm.pkl").exists():
            with open(path / "reward_norm.pkl", "rb") as f:
                norm = pickle.load(f)
            self.venv.ret_rms, self.venv.returns = norm["ret_rms"], norm["returns"]
        for i, w in enumerate(state["workers"]):
            self.venv.env_method("load_state_dict", w, indices=[i])

    def load_checkpoint(self):
        """``(folder, state)`` of the newest checkpoint that loads: the one ``latest``
        names, else the one before it, saying so in one line; None when the run has none;
        :class:`CheckpointError` when none of them loads."""
        ckpt = self.out / "ckpt"
        latest = ckpt / "latest"
        if not latest.exists():
            return None
        named = ckpt / latest.read_text().strip()
        candidates = [named, *sorted((p for p in ckpt.glob("step_*") if p != named),
                                     reverse=True)]
        failed = []
        for path in candidates:
            try:
                state = _loadable(path)
            except (OSError, EOFError, pickle.UnpicklingError, zipfile.BadZipFile, ValueError,
                    KeyError, AttributeError) as e:
                failed.append(f"{path.name}: {type(e).__name__}: {e}".rstrip(": "))
                continue
            if failed:
                print(f"{self.out}: checkpoint {failed[0]}; resuming from {path.name} instead",
                      file=sys.stderr)
            return path, state
        raise CheckpointError(
            f"{self.out}: no checkpoint loads ({'; '.join(failed)}); rerun with replace=true "
            f"to move the run aside and train it afresh")

    # -- evaluation -------------------------------------------------------------------
    def run_eval(self, model) -> None:
        res = self.evaluate(model)
        row = {"step": model.num_timesteps, "metric": res["metric"], "episodes": res["episodes"],
               **{k: v for k, v in res.items() if k not in ("metric", "episodes")}}
        if self.eval_log.fields is None:
            self.eval_log.fields = list(row)
            self.eval_log.open()
        self.eval_log.append([row])
        self.last_eval = row
        self.next_eval = model.num_timesteps + self.eval_every
        self.bar.set_postfix(eval=f"{res['metric']:.3g}", refresh=False)

    def after_rollout(self, model) -> None:
        if model.num_timesteps >= self.next_eval:
            self.run_eval(model)

    def before_rollout(self, model) -> None:
        if model.num_timesteps >= self.next_ckpt:
            self.save_checkpoint(model)
            self.next_ckpt = model.num_timesteps + self.ckpt_every

    # -- the run ----------------------------------------------------------------------
    def train(self) -> float:
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.logger import configure
        from stable_baselines3.common.utils import set_random_seed
        from tqdm import tqdm

        cfg = self.cfg
        total = int(cfg.total_steps)
        torch.set_num_threads(int(cfg.torch_threads))
        resumed = self.load_checkpoint()
        self.venv = build_venv(cfg, self.plugin.factories() if self.plugin
                               else worker_factories(cfg),
                               resumed[0] / "vecnormalize.pkl" if resumed else None)
        if (self.out / "progress.csv").exists():  # SB3 rewrites it: keep the old segment
            k = len(list(self.out.glob("progress.*.csv")))
            (self.out / "progress.csv").rename(self.out / f"progress.{k}.csv")
        logger = configure(str(self.out), ["csv", "tensorboard"])
        if resumed:
            path, state = resumed
            print(f"{self.out}: resuming from step {int(state['num_timesteps']):,}",
                  file=sys.stderr)
            model = PPO.load(path / "model.zip", env=self.venv, device="cpu")
            self._restore_in_flight(model, path, state)
            self.curriculum_log.open(keep_rows=state["rows"]["curriculum"])
            if self.teacher_log is not None:
                self.teacher_log.open(keep_rows=state["rows"].get("teacher") or 0)
            if self.eval_log.path.exists():
                self.eval_log.open(keep_rows=state["rows"]["eval"])
            self.next_eval, self.last_eval = state["next_eval"], state["last_eval"]
            if self.plugin:
                self.plugin.load_state_dict(state["plugin"])
                self.plugin.open_logs(keep_rows=state["plugin"]["log_rows"])
            self.next_ckpt = model.num_timesteps + self.ckpt_every
            torch.set_rng_state(state["torch_rng"])
            np.random.set_state(state["numpy_rng"])
            if "python_rng" in state:
                random.setstate(state["python_rng"])
        else:
            set_random_seed(seeds(cfg.seed, cfg.workers)["torch"])
            model = PPO("MlpPolicy", self.venv, device="cpu", verbose=0, **ppo_kwargs(cfg))
            self.curriculum_log.open()
            if self.teacher_log is not None:
                self.teacher_log.open()
            if self.plugin:
                self.plugin.open_logs()
        model.set_logger(logger)
        self.bar = tqdm(total=total, initial=model.num_timesteps, unit="step",
                        desc=f"{cfg.domain.name}/{cfg.method}/seed={cfg.seed}",
                        disable=not cfg.progress_bar, mininterval=1.0, dynamic_ncols=True)
        try:
            if model.num_timesteps == 0 and self.next_eval == 0:
                self.run_eval(model)
            remaining = total - model.num_timesteps
            if remaining > 0:
                model.learn(total_timesteps=remaining, reset_num_timesteps=False,
                            callback=_callback_class()(self))
            if self.last_eval is None or self.last_eval["step"] < model.num_timesteps:
                self.run_eval(model)
            self.save_checkpoint(model)
            model.save(self.out / "model.zip")
        finally:
            self.bar.close()
            self.venv.close()
        return float(self.last_eval["metric"])


class CheckpointError(ConfigError):
    """No checkpoint of a run loads: one line saying which and what to run."""


def _loadable(path: Path) -> dict:
    """A checkpoint folder's state, once its files are whole: ``state.pkl`` unpickles and
    ``model.zip`` (and ``vecnormalize.pkl``, where there is one) are intact. Raises on a
    missing folder or a truncated or damaged file."""
    if not path.is_dir():
        raise FileNotFoundError(f"{path.name} is missing")
    with open(path / "state.pkl", "rb") as f:
        state = pickle.load(f)
    with zipfile.ZipFile(path / "model.zip") as z:
        # a truncated model.zip may still open as the zip of the policy it stores
        missing = {"data", "policy.pth"} - set(z.namelist())
        bad = z.testzip()
        if missing or bad is not None:
            raise zipfile.BadZipFile(f"model.zip is damaged ({', '.join(sorted(missing)) or bad}"
                                     f"{' missing' if missing else ''})")
    if (path / "vecnormalize.pkl").exists():
        with open(path / "vecnormalize.pkl", "rb") as f:
            pickle.load(f)
    return state


def train_ppo(cfg: DictConfig, out: Path) -> float:
    """The plain method: PPO on the workers' own progressions."""
    return Run(cfg, out).train()
