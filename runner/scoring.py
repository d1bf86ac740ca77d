"""Each finished episode's score from PPO's advantages, for a progression that learns from
scores (PLR's ``record(level, score)``, ``curriculum.plr``).

After every rollout, before PPO's update, the rollout buffer holds each worker's GAE
advantages and episode starts. An episode's score is the mean over its steps of
``max(A, 0)`` (the positive value loss) or ``|A|`` (the mean absolute advantage, the
paper's L1 value loss). An episode cut by a rollout boundary is scored once: its parts'
sums and step counts carry over to the next rollout and merge there, weighted by steps.
Each episode's level (the ``c`` it was played at) comes from its finished-episode record,
in the order the worker's episodes ended."""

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

    def finished(self, worker: int, level: float) -> None:
        """A worker's episode ended, played at ``level``."""
        self.levels[worker].append(float(level))

    def rollout(self, advantages: np.ndarray, episode_starts: np.ndarray) -> list:
        """``(worker, level, score)`` of every episode whose last step this rollout (or
        the one before) holds; ``advantages`` and ``episode_starts``: steps x workers."""
        terms = TERMS[self.score](np.asarray(advantages, dtype=float))
        starts = np.asarray(episode_starts, dtype=bool)
        out = []
        for w in range(terms.shape[1]):
            for t in range(terms.shape[0]):
                if starts[t, w] and self.steps[w] > 0:
                    out.append((w, self.levels[w].popleft(), self.sums[w] / self.steps[w]))
                    self.sums[w], self.steps[w] = 0.0, 0
                self.sums[w] += terms[t, w]
                self.steps[w] += 1
        return out

    def state_dict(self) -> dict:
        return {"sums": self.sums.copy(), "steps": self.steps.copy(),
                "levels": [list(q) for q in self.levels]}

    def load_state_dict(self, state: dict) -> None:
        self.sums = np.array(state["sums"], dtype=float)
        self.steps = np.array(state["steps"], dtype=np.int64)
        self.levels = [deque(q) for q in state["levels"]]
