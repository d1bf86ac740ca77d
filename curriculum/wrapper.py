"""``CurriculumWrapper``: one worker's curriculum around one environment.

At every ``reset()`` (SB3's auto-reset included, which passes no options) the wrapper
asks its progression for ``c``, applies ``mapping(noise(c))`` through
``env.unwrapped.set_task(params)``, and at every episode end feeds the performance of
the finished episode to ``progression.update``. What it applied and measured is put in
``info["curriculum"]`` so a main process can log it.

The env needs only ``set_task(params: dict)`` on its unwrapped instance; it knows
nothing else of curricula.

A method that chooses tasks some other way (Reverse Curriculum Generation's start
states) plugs in a ``task_source`` (:class:`TaskSource`) instead of subclassing: the
wrapper then asks it for each episode's task and still logs, measures and counts.
"""

from __future__ import annotations

import pickle
import weakref
from typing import Protocol, runtime_checkable

import gymnasium as gym

from curriculum.performance import Episode, get_performance
from curriculum.progression import Progression


@runtime_checkable
class TaskSource(Protocol):
    """Chooses each episode's task in place of progression + mapping."""

    def next_task(self, env) -> dict:
        """The next episode's task for ``env`` (the unwrapped env): ``params`` (what
        ``set_task`` receives), ``task`` (what ``info["curriculum"]["task"]`` records),
        ``complexity`` and ``mapped_complexity``."""

    def state_dict(self) -> dict:
        """Everything needed to continue choosing as before (its random state)."""

    def load_state_dict(self, state: dict) -> None:
        ...


# id(progression) -> the live wrapper that holds it (a progression drives one worker)
_HOLDERS: "weakref.WeakValueDictionary[int, CurriculumWrapper]" = weakref.WeakValueDictionary()


class CurriculumWrapper(gym.Wrapper):
    def __init__(self, env: gym.Env, progression: Progression, mapping, performance,
                 noise=None, task_source: TaskSource | None = None):
        super().__init__(env)
        if not hasattr(env.unwrapped, "set_task"):
            raise ValueError(f"{env.unwrapped!r} has no set_task(params); cannot hold a curriculum")
        holder = _HOLDERS.get(id(progression))
        if holder is not None and holder.progression is progression:
            raise ValueError(
                "this progression already drives another CurriculumWrapper: each worker needs "
                "its own (curriculum.worker_progressions builds them, spread and seeded apart; "
                "curriculum.env_fns, a vectorised env's workers)")
        _HOLDERS[id(progression)] = self
        self.progression = progression
        self.mapping = mapping
        self.performance = get_performance(performance) if isinstance(performance, str) else performance
        self.noise = noise
        self.task_source = task_source
        self.t = 0  # environment steps taken by this worker
        self.episodes = 0
        self._ret = 0.0
        self._len = 0
        self._applied: dict = {}

    def _next_task(self) -> dict:
        if self.task_source is not None:
            return self.task_source.next_task(self.env.unwrapped)
        c = float(self.progression.complexity(self.t))
        mapped = float(self.noise(c)) if self.noise is not None else c
        params = self.mapping(mapped)
        return {"complexity": c, "mapped_complexity": mapped, "params": params, "task": params}

    def reset(self, *, seed=None, options=None):
        nxt = self._next_task()
        self.env.unwrapped.set_task(nxt["params"])
        obs, info = self.env.reset(seed=seed, options=options)
        self._ret, self._len = 0.0, 0
        self._applied = {"complexity": float(nxt["complexity"]),
                         "mapped_complexity": float(nxt["mapped_complexity"]),
                         "task": nxt["task"]}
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

    @property
    def complexity(self) -> float | None:
        """The complexity of the episode under way (the last one drawn; None before the
        first reset), read without drawing: asking the progression itself
        (``progression.complexity(t)``) draws anew under friction's sampling formulation
        and moves the curriculum's random stream."""
        return self._applied.get("complexity")

    def progression_summary(self) -> dict:
        """The progression's ``summary()`` (a teacher's state), for the run's log."""
        return self.progression.summary()

    def call_progression(self, method: str, *args):
        """``progression.<method>(*args)``: how a vec env reaches a worker's progression
        (``venv.env_method("call_progression", "record", level, score)``, PLR's scores)."""
        return getattr(self.progression, method)(*args)

    def call_task_source(self, method: str, *args):
        """``task_source.<method>(*args)``: how a vec env reaches a worker's source
        (``venv.env_method("call_task_source", "set_starts", starts)``)."""
        return getattr(self.task_source, method)(*args)

    def snapshot(self) -> bytes:
        """This worker mid-episode, env and all (its physics, its episode accumulators,
        the progression, the generators): :meth:`restore` continues it exactly."""
        return pickle.dumps(self)

    def restore(self, blob: bytes) -> None:
        """Become the worker :meth:`snapshot` saved, in place (a vec env keeps holding
        this object, in its own process too)."""
        self.__dict__.update(pickle.loads(blob).__dict__)

    def state_dict(self) -> dict:
        """Step and episode counters, the progression, and the env's random generator
        (so a resumed worker draws the tasks it would have drawn)."""
        state = {"t": self.t, "episodes": self.episodes,
                 "progression": self.progression.state_dict(),
                 "env_rng": self.env.unwrapped.np_random.bit_generator.state}
        if self.task_source is not None:
            state["task_source"] = self.task_source.state_dict()
        return state

    def load_state_dict(self, state: dict) -> None:
        self.t = int(state["t"])
        self.episodes = int(state["episodes"])
        self.progression.load_state_dict(state["progression"])
        if state.get("env_rng") is not None:
            self.env.unwrapped.np_random.bit_generator.state = state["env_rng"]
        if self.task_source is not None:
            self.task_source.load_state_dict(state["task_source"])
