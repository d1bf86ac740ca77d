"""Prioritized Level Replay (Jiang, Grefenstette, Rocktaschel, "Prioritized Level Replay",
ICML 2021) over a continuous level space: a level is a complexity ``c`` in [0, 1].

The teacher keeps a buffer of scored levels. At each episode start it replays a level
from the buffer with probability ``replay_prob`` once the buffer holds ``min_fill``
levels, else it draws a new ``c ~ U(0, 1)``. A replayed level is drawn from

    P = (1 - staleness) P_S + staleness P_C,

``P_S`` the rank prioritisation ``h_i = (1 / rank_i) ** (1 / temperature)`` normalised
(rank 1 the highest score; tied scores ranked in random order, so in expectation they
share the weight), ``P_C`` the staleness term: episodes since the level was last
sampled, normalised. Only scored levels are in the buffer, so an unseen level is never
replayed. The paper's proportionate replay schedule needs a finite training set; a
continuous space has none, hence the fixed ``replay_prob``.

Scores arrive through :meth:`PLR.record`, once per finished episode with the ``c`` it
was played at: a replayed level's score replaces its old one (the paper's alpha = 1); a
new level joins the buffer, and once the buffer is full it takes the place of the
lowest-scoring level when its score is higher (else it is dropped). Robust PLR
(``robust=True``, Jiang et al., "Replay-Guided Adversarial Environment Design", 2021)
trains PPO on replayed levels only: new levels are played to be scored, not trained on
(the runner's ``MaskedRolloutBuffer``). Which score (the
positive value loss, the mean absolute advantage) is the runner's to compute from the
episode's advantages; ``update(performance)``, the progression interface's per-episode
call, only counts the episode.

Defaults: the authors' continuous-parameter (BipedalWalker) settings for the buffer
(1,000) and the staleness coefficient (0.5); their MiniGrid ones for the temperature
(0.1), the replay probability (0.5) and the minimum fill (half the buffer), which the
BipedalWalker runs do not set apart.
"""

from __future__ import annotations

import numpy as np

from curriculum._check import finite, one_of, positive
from curriculum.progression import register
from curriculum.teachers import Teacher

SCORES = ("positive_value_loss", "l1_value_loss")


@register("plr")
class PLR(Teacher):
    """PLR's level buffer over c (module docstring)."""

    SUMMARY_FIELDS = ("episodes", "levels", "replayed_share", "score_q10", "score_q50",
                      "score_q90", "mean_c", "sd_c")

    def __init__(self, buffer_size: int = 1000, replay_prob: float = 0.5,
                 min_fill: int = 500, temperature: float = 0.1, staleness: float = 0.5,
                 score: str = "positive_value_loss", robust: bool = False,
                 initial_performance: float = 0.0,
                 target_performance: float = 1.0, seed=None):
        super().__init__(initial_performance, target_performance, seed)
        for name, v, lo in (("buffer_size", buffer_size, 1), ("min_fill", min_fill, 1)):
            if int(v) != v or v < lo:
                raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
        if min_fill > buffer_size:
            raise ValueError(f"min_fill must be <= buffer_size ({buffer_size}), got {min_fill!r}")
        for name, v in (("replay_prob", replay_prob), ("staleness", staleness)):
            if not 0.0 <= finite(name, v) <= 1.0:
                raise ValueError(f"{name} must lie in [0, 1], got {v!r}")
        self.buffer_size, self.min_fill = int(buffer_size), int(min_fill)
        self.replay_prob, self.staleness = float(replay_prob), float(staleness)
        self.temperature = positive("temperature", temperature)
        self.score = one_of("score", score, SCORES)
        if not isinstance(robust, bool):
            raise ValueError(f"robust must be true or false, got {robust!r}")
        self.robust = robust            # PPO trains on replayed levels only (the runner's)
        self.last_replayed = False      # whether the last level handed out was a replay
        self.levels = np.empty(0)       # the buffer's levels (c), scores and the draw count
        self.scores = np.empty(0)       # at which each was last sampled
        self.last_sampled = np.empty(0, dtype=np.int64)
        self.draws = 0                  # episodes started (levels handed out)
        self.episodes = 0               # episodes finished (update calls)
        self._window = [0, 0]           # draws and replays since the last summary

    # -- the replay distribution -------------------------------------------------------
    def replay_weights(self) -> np.ndarray:
        """P over the buffer's levels, in buffer order (empty buffer: empty)."""
        n = len(self.levels)
        if n == 0:
            return np.empty(0)
        order = np.lexsort((self._rng.random(n), -self.scores))  # ties in random order
        ranks = np.empty(n)
        ranks[order] = np.arange(1, n + 1)
        h = (1.0 / ranks) ** (1.0 / self.temperature)
        p_s = h / h.sum()
        stale = (self.draws - self.last_sampled).astype(float)
        p_c = stale / stale.sum() if stale.sum() > 0 else np.full(n, 1.0 / n)
        return (1.0 - self.staleness) * p_s + self.staleness * p_c

    def _sample(self) -> float:
        self.draws += 1
        self._window[0] += 1
        if len(self.levels) >= self.min_fill and self._rng.random() < self.replay_prob:
            i = int(self._rng.choice(len(self.levels), p=self.replay_weights()))
            self.last_sampled[i] = self.draws     # its staleness starts again
            self._window[1] += 1
            self.last_replayed = True
            return float(self.levels[i])
        self.last_replayed = False
        return float(self._rng.uniform(0.0, 1.0))

    def _observe(self, c: float, p: float) -> None:
        self.episodes += 1

    # -- scores ------------------------------------------------------------------------
    def record(self, level: float, score: float) -> None:
        """An episode played at ``level`` scored ``score``: a replayed level's score is
        replaced; a new one joins the buffer (when full, in place of the lowest score,
        if it beats it)."""
        level, score = float(level), finite("score", score)
        if not 0.0 <= level <= 1.0:
            raise ValueError(f"level must lie in [0, 1], got {level!r}")
        hit = np.flatnonzero(self.levels == level)
        if hit.size:
            self.scores[hit[0]] = score
            return
        if len(self.levels) < self.buffer_size:
            self.levels = np.append(self.levels, level)
            self.scores = np.append(self.scores, score)
            self.last_sampled = np.append(self.last_sampled, self.draws)
            return
        low = int(np.argmin(self.scores))
        if score > self.scores[low]:
            self.levels[low], self.scores[low], self.last_sampled[low] = level, score, self.draws

    # -- state -------------------------------------------------------------------------
    def summary(self) -> dict:
        q = (np.quantile(self.scores, [0.1, 0.5, 0.9]) if len(self.scores)
             else [float("nan")] * 3)
        drawn, replayed = self._window
        self._window = [0, 0]
        return {"episodes": self.episodes, "levels": len(self.levels),
                "replayed_share": replayed / drawn if drawn else float("nan"),
                "score_q10": float(q[0]), "score_q50": float(q[1]), "score_q90": float(q[2]),
                "mean_c": float(self.levels.mean()) if len(self.levels) else float("nan"),
                "sd_c": float(self.levels.std()) if len(self.levels) else float("nan")}

    def state_dict(self) -> dict:
        return {**self._base_state(), "levels": self.levels.copy(), "scores": self.scores.copy(),
                "last_sampled": self.last_sampled.copy(), "draws": self.draws,
                "episodes": self.episodes, "window": list(self._window),
                "last_replayed": self.last_replayed}

    def load_state_dict(self, state: dict) -> None:
        self._load_base(state)
        self.levels = np.array(state["levels"], dtype=float)
        self.scores = np.array(state["scores"], dtype=float)
        self.last_sampled = np.array(state["last_sampled"], dtype=np.int64)
        self.draws, self.episodes = int(state["draws"]), int(state["episodes"])
        self._window = list(state["window"])
        self.last_replayed = bool(state["last_replayed"])
