"""A run's checkpoints, ``ckpt/step_<n>/``: what an exact resume needs, written whole or
not at all, the newest two kept.

A checkpoint is taken between PPO's update and its next rollout, so nothing trained is
lost: ``model.zip`` (SB3's own save), ``vecnormalize.pkl`` (reward normalisation's
statistics, where the run normalises) and ``state.pkl``: every worker pickled
mid-episode, PPO's view of those episodes, the global random generators and what the
trainer adds (its logs' row counts, its evaluation schedule, a plugin's state).
``ckpt/latest`` names the newest; :func:`load` falls back to the one before it when
that one is damaged."""

from __future__ import annotations

import pickle
import random
import shutil
import sys
import zipfile
from pathlib import Path

import numpy as np

from runner.config import ConfigError
from runner.folder import record_wall
from runner.io import write_atomic

# 2: every worker pickled mid-episode with PPO's last observations, taken after the
# update (an exact resume). Version 1 (progressions and counters only) no longer resumes.
CHECKPOINT_VERSION = 2
KEEP_CHECKPOINTS = 2      # the latest and the one before it (a damaged latest falls back)
# PPO's rollout state between two calls of learn(), which SB3 keeps in private attributes
# and has no public way to save (state.pkl's key -> PPO's attribute): saved and restored
# from this table alone, and tests/test_resume.py checks that PPO still has them
PPO_IN_FLIGHT = {"last_obs": "_last_obs", "last_episode_starts": "_last_episode_starts",
                 "last_original_obs": "_last_original_obs", "episode_num": "_episode_num",
                 "ep_info_buffer": "ep_info_buffer", "ep_success_buffer": "ep_success_buffer"}


class CheckpointError(ConfigError):
    """No checkpoint of a run loads: one line saying which and what to run."""


def _inner(venv):
    return getattr(venv, "venv", venv)  # under VecNormalize, if any


def _in_process(venv) -> bool:
    from stable_baselines3.common.vec_env import DummyVecEnv
    return isinstance(_inner(venv), DummyVecEnv)


def save(out: Path, model, venv, extra: dict) -> None:
    """Checkpoint the run in ``out`` at the model's step; ``extra``: the trainer's own
    entries of ``state.pkl``."""
    import torch
    from stable_baselines3.common.vec_env import VecNormalize
    ckpt = Path(out) / "ckpt"
    ckpt.mkdir(exist_ok=True)
    name = f"step_{model.num_timesteps:012d}"
    tmp = ckpt / f".{name}.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    model.save(tmp / "model.zip")
    normalize = isinstance(venv, VecNormalize)
    if normalize:  # its statistics; its per-worker returns are in flight (below)
        venv.save(str(tmp / "vecnormalize.pkl"))
    state = {"version": CHECKPOINT_VERSION, "num_timesteps": model.num_timesteps,
             # the episodes in flight: every worker whole, and what PPO holds of them; in
             # one process pickled together, so objects they share stay shared
             "snapshots": (pickle.dumps(_inner(venv).envs) if _in_process(venv)
                           else venv.env_method("snapshot")),
             **{key: getattr(model, attr, None) for key, attr in PPO_IN_FLIGHT.items()},
             "normalize_returns": venv.returns if normalize else None,
             **extra,
             "torch_rng": torch.get_rng_state(), "numpy_rng": np.random.get_state(),
             "python_rng": random.getstate()}
    with open(tmp / "state.pkl", "wb") as f:
        pickle.dump(state, f)
    final = ckpt / name
    shutil.rmtree(final, ignore_errors=True)
    tmp.rename(final)
    record_wall(out)  # the time to here counts, should the run be killed now
    write_atomic(ckpt / "latest", name + "\n")
    # this checkpoint and the one before it: a damaged latest falls back to that one
    for old in sorted(ckpt.glob("step_*"), reverse=True)[KEEP_CHECKPOINTS:]:
        shutil.rmtree(old, ignore_errors=True)


def load(out: Path):
    """``(folder, state)`` of the newest checkpoint that loads: the one ``latest`` names,
    else the one before it, saying so in one line; None when the run has none;
    :class:`CheckpointError` when none of them loads."""
    ckpt = Path(out) / "ckpt"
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
            print(f"{out}: checkpoint {failed[0]}; resuming from {path.name} instead",
                  file=sys.stderr)
        return path, state
    raise CheckpointError(
        f"{out}: no checkpoint loads ({'; '.join(failed)}); rerun with replace=true "
        f"to move the run aside and train it afresh")


def restore(model, venv, state: dict) -> None:
    """The workers, PPO's view of them and the global random generators as the
    checkpoint left them, so training continues as if never stopped (the last step of
    a resume: building the model draws from the generators)."""
    import torch
    if isinstance(state["snapshots"], bytes):
        for worker, saved in zip(_inner(venv).envs, pickle.loads(state["snapshots"])):
            worker.__dict__.update(saved.__dict__)
    else:
        for i, blob in enumerate(state["snapshots"]):
            venv.env_method("restore", blob, indices=[i])
    for key, attr in PPO_IN_FLIGHT.items():
        if state[key] is not None:   # _last_original_obs: only under VecNormalize
            setattr(model, attr, state[key])
    if state["normalize_returns"] is not None:
        venv.returns = state["normalize_returns"]
    torch.set_rng_state(state["torch_rng"])
    np.random.set_state(state["numpy_rng"])
    if "python_rng" in state:  # checkpoints written before it was saved
        random.setstate(state["python_rng"])


def _loadable(path: Path) -> dict:
    """A checkpoint folder's state, once its files are whole: ``state.pkl`` unpickles (a
    current version) and ``model.zip`` (and ``vecnormalize.pkl``, where there is one)
    are intact. Raises on a missing folder or a truncated or damaged file."""
    if not path.is_dir():
        raise FileNotFoundError(f"{path.name} is missing")
    with open(path / "state.pkl", "rb") as f:
        state = pickle.load(f)
    if state.get("version", 1) != CHECKPOINT_VERSION:
        raise ValueError(f"version {state.get('version', 1)} (this code resumes version "
                         f"{CHECKPOINT_VERSION} only)")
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
