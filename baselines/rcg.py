"""Reverse Curriculum Generation (Florensa et al. 2017), adapted to PPO; docs/design.md, "Reverse curriculum".

Pure Python and numpy over abstract start states (hashable tuples); the runner
(``runner/rcg.py``) supplies the random walks and the measured successes::

    starts_seed = SampleNearby([goal])
    repeat:
        starts = SampleNearby(starts_seed) + replay.sample(N_old)
        train some PPO updates from uniform draws of `starts`
        R(s) = success rate of the episodes started at s (>= min_rollouts each)
        good = {s : low < R(s) < high};  replay.add(good)
        starts_seed = good if good else (replay.sample(300) if most were too hard
                                         else the starts just tried, with a walk twice
                                         as long)

Choices: "a longer random walk" when most starts were too easy walks from the starts just
tried (all too easy, and farther out than the seeds they came from), so the frontier
moves out; walking again from the same seeds left RCG stuck next to the goal in the
point maze (every start too easy, iteration after iteration). When most were too hard
and the replay is still empty, the seeds go back to the goal itself. The doubled walk is
capped at ``max_walk_length``; one SampleNearby never collects more than ``n_states``
states (a long walk is cut there).
"""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np

State = tuple


def sample_nearby(seeds: Sequence[State], walk: Callable, n_states: int, n_new: int,
                  walk_length: int, rng: np.random.Generator) -> list[State]:
    """Random walks of ``walk_length`` random actions from the seeds in turn until
    ``n_states`` states are collected; ``n_new`` of them drawn with replacement.
    ``walk(seed, length, rng) -> [states visited]`` returns only valid (non-terminal)
    starts."""
    if not seeds:
        raise ValueError("sample_nearby needs at least one seed state")
    visited: list[State] = []
    k, empty_rounds = 0, 0
    while len(visited) < n_states:
        got = walk(seeds[k % len(seeds)], min(walk_length, n_states - len(visited)), rng)
        visited.extend(got)
        k += 1
        empty_rounds = 0 if got else empty_rounds + 1
        if empty_rounds > 10 * len(seeds):
            break  # every seed is stuck: keep what there is
    if not visited:
        return list(seeds)
    idx = rng.integers(len(visited), size=n_new)
    return [visited[i] for i in idx]


def success_rates(results: dict, min_rollouts: int) -> dict:
    """``{state: [successes]}`` -> ``{state: R}`` for the states with enough episodes."""
    return {s: float(np.mean(v)) for s, v in results.items() if len(v) >= min_rollouts}


def select_good(rates: dict, low: float = 0.1, high: float = 0.9):
    """Split measured starts: good (``low < R < high``), too easy, too hard."""
    good = [s for s, r in rates.items() if low < r < high]
    easy = [s for s, r in rates.items() if r >= high]
    hard = [s for s, r in rates.items() if r <= low]
    return good, easy, hard


class PlainReplay:
    """The good starts seen so far, near-duplicates skipped, sampled uniformly."""

    def __init__(self, key: Callable[[State], tuple] = tuple):
        self.key = key
        self.items: dict = {}

    def __len__(self):
        return len(self.items)

    def add(self, good: Sequence[State], rates: dict | None = None) -> None:
        for s in good:
            self.items.setdefault(self.key(s), s)  # a near-duplicate is skipped

    def sample(self, n: int, rng) -> list[State]:
        if not self.items:
            return []
        states = list(self.items.values())
        return [states[i] for i in rng.integers(len(states), size=n)]


class ProgressReplay(PlainReplay):
    """RCG's ant replay: keeps starts with ``keep_low <= R <= keep_high`` and ranks them by
    a running learning-progress score ``Q <- 0.3 (R_new - R_old) + 0.7 Q``. A new start
    enters with ``R_old = 0`` (it was unsolved before). ``sample`` draws with probability
    proportional to ``1 / rank`` (rank 1 the highest Q)."""

    def __init__(self, key, keep_low: float, keep_high: float, alpha: float):
        super().__init__(key)
        self.keep_low, self.keep_high, self.alpha = keep_low, keep_high, alpha
        self.score: dict = {}  # key -> [R_old, Q]

    def add(self, good: Sequence[State], rates: dict | None = None) -> None:
        for s, r in (rates or {}).items():
            k = self.key(s)
            r_old, q = self.score.get(k, (0.0, 0.0))
            q = self.alpha * (r - r_old) + (1 - self.alpha) * q
            if self.keep_low <= r <= self.keep_high:
                self.items.setdefault(k, s)
                self.score[k] = [r, q]
            else:
                self.items.pop(k, None)
                self.score.pop(k, None)

    def ranked(self) -> list[State]:
        return [self.items[k] for k in sorted(self.items, key=lambda k: -self.score[k][1])]

    def sample(self, n: int, rng) -> list[State]:
        ranked = self.ranked()
        if not ranked:
            return []
        p = 1.0 / np.arange(1, len(ranked) + 1)
        idx = rng.choice(len(ranked), size=n, p=p / p.sum())
        return [ranked[i] for i in idx]


class ReverseCurriculum:
    """The RCG loop's state: current starts, seeds, replay, walk length. Every parameter
    is given (their values and sources: ``conf/baseline/rcg.yaml``); ``replay_keep``
    (low, high) and ``replay_alpha`` are the progress buffer's."""

    STATE_VERSION = 1

    def __init__(self, goal: State, walk: Callable, *, n_states: int, n_new: int, n_old: int,
                 walk_length: int, max_walk_length: int, replay: str, low: float,
                 high: float, min_rollouts: int, n_replay_seeds: int,
                 replay_keep: tuple[float, float], replay_alpha: float, key=tuple,
                 seed=None):
        if replay not in ("plain", "progress"):
            raise ValueError(f"replay must be 'plain' or 'progress', got {replay!r}")
        self.walk = walk
        self.n_states, self.n_new, self.n_old = n_states, n_new, n_old
        self.base_walk_length = self.walk_length = walk_length
        self.max_walk_length = max_walk_length
        self.goal = goal
        self.low, self.high, self.min_rollouts = low, high, min_rollouts
        self.n_replay_seeds = n_replay_seeds
        self.rng = np.random.default_rng(seed)
        self.replay = (ProgressReplay(key, *replay_keep, replay_alpha) if replay == "progress"
                       else PlainReplay(key))
        self.iteration = 0
        self.seeds = sample_nearby([goal], walk, n_states, n_new, walk_length, self.rng)
        self.starts = self._new_starts()

    def _new_starts(self) -> list[State]:
        near = sample_nearby(self.seeds, self.walk, self.n_states, self.n_new,
                             self.walk_length, self.rng)
        return near + self.replay.sample(self.n_old, self.rng)

    def iterate(self, results: dict) -> dict:
        """Take ``{start: [success, ...]}`` from the last training phase; prepare the next
        start list. Returns the iteration's counts for the log."""
        rates = success_rates(results, self.min_rollouts)
        good, easy, hard = select_good(rates, self.low, self.high)
        # the plain buffer takes the good starts; the progress buffer scores every
        # measured start and keeps those within its wider band
        self.replay.add(good, rates)
        if good:
            self.seeds, self.walk_length, fallback = good, self.base_walk_length, "good"
        elif len(hard) > len(easy) and len(self.replay):
            self.seeds, fallback = self.replay.sample(self.n_replay_seeds, self.rng), "replay"
        elif len(hard) > len(easy):
            self.seeds, self.walk_length, fallback = [self.goal], self.base_walk_length, "goal"
        else:
            self.seeds = list(dict.fromkeys(easy)) or self.seeds
            self.walk_length = min(2 * self.walk_length, self.max_walk_length)
            fallback = "longer_walk"
        self.iteration += 1
        self.starts = self._new_starts()
        return {"iteration": self.iteration, "measured": len(rates), "good": len(good),
                "too_easy": len(easy), "too_hard": len(hard), "replay": len(self.replay),
                "fallback": fallback, "walk_length": self.walk_length,
                "starts": len(self.starts)}

    def state_dict(self) -> dict:
        """What changes as RCG runs (its parameters come from its config)."""
        replay = {"items": self.replay.items}
        if isinstance(self.replay, ProgressReplay):
            replay["score"] = self.replay.score
        return {"version": self.STATE_VERSION, "iteration": self.iteration,
                "seeds": self.seeds, "starts": self.starts, "walk_length": self.walk_length,
                "replay": replay, "rng": self.rng.bit_generator.state}

    def load_state_dict(self, state: dict) -> None:
        state = dict(state)
        if "version" not in state:  # written before the state had a version: the
            state["replay"] = vars(state["replay"])  # whole object, its buffer inside
        self.iteration, self.seeds = state["iteration"], list(state["seeds"])
        self.starts, self.walk_length = list(state["starts"]), state["walk_length"]
        self.replay.items = dict(state["replay"]["items"])
        if isinstance(self.replay, ProgressReplay):
            self.replay.score = dict(state["replay"]["score"])
        self.rng.bit_generator.state = state["rng"]
