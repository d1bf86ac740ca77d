"""The SB3 callback that connects a PPO run to its trainer: each finished episode, the
progress, and the two moments between rollouts (before one starts, after one ends),
handed to the trainer's :class:`Hooks`."""

from __future__ import annotations

from typing import Protocol

from stable_baselines3.common.callbacks import BaseCallback


class Hooks(Protocol):
    """What the callback calls on (``runner.ppo.Run``)."""

    def on_episode(self, step: int, worker: int, rec: dict) -> None:
        """A worker's episode ended at the run's env ``step``: ``rec`` is the wrapper's
        record (``info["curriculum"]``)."""

    def on_progress(self, steps: int) -> None:
        """The run's env steps so far."""

    def before_rollout(self, model) -> None:
        """PPO has trained on the last rollout: a checkpoint here loses nothing."""

    def after_rollout(self, model) -> None:
        """A rollout is collected, before PPO trains on it."""


class RunMonitor(BaseCallback):
    """Hands a run's episodes and rollout boundaries to its :class:`Hooks`."""

    def __init__(self, hooks: Hooks):
        super().__init__()
        self.hooks = hooks

    def _on_step(self) -> bool:
        for i, info in enumerate(self.locals["infos"]):
            rec = info.get("curriculum")
            if rec and "performance" in rec:
                self.hooks.on_episode(self.num_timesteps, i, rec)
        self.hooks.on_progress(self.num_timesteps)
        return True

    def _on_rollout_start(self) -> None:
        self.hooks.before_rollout(self.model)

    def _on_rollout_end(self) -> None:
        self.hooks.after_rollout(self.model)
