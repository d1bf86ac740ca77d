"""Robust PLR's update: a rollout buffer whose PPO minibatches hold the steps of replayed
levels only, and the PPO that trains from it (``runner.scoring``; imported when a robust
run asks for it, with SB3)."""

from __future__ import annotations

import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.buffers import RolloutBuffer


class MaskedRolloutBuffer(RolloutBuffer):
    """SB3's rollout buffer with ``keep`` (steps x workers, set after each rollout): the
    samples PPO's update sees. A left-out sample enters no minibatch, so no loss (policy,
    value, entropy) and no advantage normalisation reads it; with ``keep`` None the buffer
    is SB3's own. Zeroing advantages would not do: advantages are normalised per
    minibatch, and the value and entropy losses remain."""

    keep: np.ndarray | None = None

    def reset(self) -> None:
        super().reset()
        self.keep = None

    def get(self, batch_size=None):
        if self.keep is None:
            yield from super().get(batch_size)
            return
        kept = np.flatnonzero(self.swap_and_flatten(self.keep[..., None]).ravel())
        indices = kept[np.random.permutation(len(kept))]
        if not self.generator_ready:
            for name in ("observations", "actions", "values", "log_probs", "advantages",
                         "returns"):
                self.__dict__[name] = self.swap_and_flatten(self.__dict__[name])
            self.generator_ready = True
        size = batch_size or len(indices)
        for start in range(0, len(indices), size):
            yield self._get_samples(indices[start:start + size])


class RobustPPO(PPO):
    """PPO on a :class:`MaskedRolloutBuffer`: the update logs the kept share and is
    skipped when the rollout kept no sample (every episode a new level), since PPO's
    update over no minibatch is undefined."""

    def train(self) -> None:
        keep = getattr(self.rollout_buffer, "keep", None)
        if keep is not None:
            self.logger.record("train/kept_share", float(keep.mean()))
            if not keep.any():
                return
        super().train()
