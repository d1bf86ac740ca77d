"""``CurriculumWrapper``: one worker's curriculum around one environment.

At every ``reset()`` (SB3's auto-reset included, which passes no options) the wrapper
asks its progression for ``c``, applies ``mapping(noise(c))`` through
``env.unwrapped.set_task(params)``, and at every episode end feeds the performance of
the finished episode to ``progression.update``. What it applied and measured is put in
``info["curriculum"]`` so a main process can log it.

The env needs only ``set_task(params: dict)`` on its unwrapped instance; it knows
nothing else of curricula.
"""

from __future__ import annotations

import gymnasium as gym

from curriculum.performance import Episode, get_performance
from curriculum.progression import Progression


class CurriculumWrapper(gym.Wrapper):
    def __init__(self, env: gym.Env, progression: Progression, mapping, performance,
                 noise=None):
        super().__init__(env)
        if not hasattr(env.unwrapped, "set_task"):
            raise ValueError(f"{env.unwrapped!r} has no set_task(params); cannot hold a curriculum")
        self.progression = progression
        self.mapping = mapping
        self.performance = get_performance(performance) if isinstance(performance, str) else performance
        self.noise = noise
        self.t = 0  # environment steps taken by this worker
        self.episodes = 0
        self._ret = 0.0
        self._len = 0
        self._applied: dict = {}

    def reset(self, *, seed=None, options=None):
        c = float(self.progression.complexity(self.t))
        mapped = float(self.noise(c)) if self.noise is not None else c
        params = self.mapping(mapped)
        self.env.unwrapped.set_task(params)
        obs, info = self.env.reset(seed=seed, options=options)
        self._ret, self._len = 0.0, 0
        self._applied = {"complexity": c, "mapped_complexity": mapped, "task": params}
        info["curriculum"] = dict(self._applied)
        return obs, info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.t += 1
        self._ret += float(reward)
        self._len += 1
        if terminated or truncated:
            episode = Episode(self._ret, self._len, bool(info.get("is_success", False)))
            perf = float(self.performance(episode))
            self.progression.update(perf)
            self.episodes += 1
            info["curriculum"] = {**self._applied, "performance": perf,
                                  "success": episode.success, "return": self._ret,
                                  "length": self._len, "step": self.t,
                                  "episode": self.episodes}
        return obs, reward, terminated, truncated, info

    def state_dict(self) -> dict:
        """Step and episode counters, the progression, and the env's random generator
        (so a resumed worker draws the tasks it would have drawn)."""
        return {"t": self.t, "episodes": self.episodes,
                "progression": self.progression.state_dict(),
                "env_rng": self.env.unwrapped.np_random.bit_generator.state}

    def load_state_dict(self, state: dict) -> None:
        self.t = int(state["t"])
        self.episodes = int(state["episodes"])
        self.progression.load_state_dict(state["progression"])
        if state.get("env_rng") is not None:
            self.env.unwrapped.np_random.bit_generator.state = state["env_rng"]
