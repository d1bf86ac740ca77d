"""Each finished episode's score from PPO's advantages, for a progression that learns from
scores (PLR's ``record(level, score)``, ``curriculum.plr``).

After every rollout, before PPO's update, the rollout buffer holds each worker's GAE
advantages and episode starts. An episode's score is the mean over its steps of
``max(A, 0)`` (the positive value loss) or ``|A|`` (the mean absolute advantage, the
paper's L1 value loss). An episode cut by a rollout boundary is scored once: its parts'
sums and step counts carry over to the next rollout and merge there, weighted by steps.
Each episode's level (the ``c`` it was played at) comes from its finished-episode record,
in the order the worker's episodes ended.

Robust PLR trains on replayed levels only: :meth:`EpisodeScorer.drawn` hands the scorer
whether each level a worker was handed was a replay, in order, so that :meth:`rollout`
also marks each step of the rollout (kept: its episode is a replay), and
:class:`runner.robust.MaskedRolloutBuffer` gives PPO's update those steps alone."""

from __future__ import annotations

from collections import deque

import numpy as np

TERMS = {"positive_value_loss": lambda a: np.maximum(a, 0.0), "l1_value_loss": np.abs}


class EpisodeScorer:
    """The in-flight episodes' partial scores, one per worker."""

    def __init__(self, workers: int, score: str):
        if score not in TERMS:
            raise ValueError(f"score must be one of {sorted(TERMS)}, got {score!r}")
        self.score = score
        self.sums = np.zeros(workers)
        self.steps = np.zeros(workers, dtype=np.int64)
        self.levels = [deque() for _ in range(workers)]   # finished, not yet scored
        self.replays = [deque() for _ in range(workers)]  # handed out, not yet begun
        self.replay = [False] * workers                    # the running episode's

    def finished(self, worker: int, level: float) -> None:
        """A worker's episode ended, played at ``level``."""
        self.levels[worker].append(float(level))

    def drawn(self, worker: int, replays: list[bool]) -> None:
        """Whether each level handed to ``worker`` since the last call was a replay."""
        self.replays[worker].extend(bool(r) for r in replays)

    def rollout(self, advantages: np.ndarray, episode_starts: np.ndarray):
        """``(scores, keep)``: ``(worker, level, score)`` of every episode whose last step
        this rollout (or the one before) holds, and per step whether its episode is a
        replay (steps x workers; all false unless :meth:`drawn` is fed);
        ``advantages`` and ``episode_starts``: steps x workers."""
        terms = TERMS[self.score](np.asarray(advantages, dtype=float))
        starts = np.asarray(episode_starts, dtype=bool)
        out, keep = [], np.zeros(terms.shape, dtype=bool)
        for w in range(terms.shape[1]):
            for t in range(terms.shape[0]):
                if starts[t, w]:
                    if self.steps[w] > 0:
                        out.append((w, self.levels[w].popleft(), self.sums[w] / self.steps[w]))
                        self.sums[w], self.steps[w] = 0.0, 0
                    if self.replays[w]:
                        self.replay[w] = self.replays[w].popleft()
                self.sums[w] += terms[t, w]
                self.steps[w] += 1
                keep[t, w] = self.replay[w]
        return out, keep

    def state_dict(self) -> dict:
        return {"sums": self.sums.copy(), "steps": self.steps.copy(),
                "levels": [list(q) for q in self.levels],
                "replays": [list(q) for q in self.replays], "replay": list(self.replay)}

    def load_state_dict(self, state: dict) -> None:
        self.sums = np.array(state["sums"], dtype=float)
        self.steps = np.array(state["steps"], dtype=np.int64)
        self.levels = [deque(q) for q in state["levels"]]
        self.replays = [deque(q) for q in state["replays"]]
        self.replay = list(state["replay"])
