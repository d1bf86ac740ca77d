"""Progression functions: ``complexity(t) -> c in [0, 1]`` and ``update(performance)``.

``t`` counts the environment steps of the worker holding the progression; ``update`` is
called once per finished episode of that worker. Fixed progressions (``Linear``,
``Exponential``, ``Constant``) ignore ``update``; the adaptive ``Friction`` ignores ``t``;
``Uniform`` ignores both (a fresh random complexity per episode).
Every progression round-trips through ``state_dict()`` / ``load_state_dict()`` and pickles.

Each kind registers once, under the name its config uses (``@register("friction")``),
and builds its per-worker instances from that config with ``from_config`` (plain
dicts: nothing here imports omegaconf). ``make_progression(name, **kwargs)`` builds one.
"""

from __future__ import annotations

import math

import numpy as np

from curriculum._check import finite, one_of, positive
from curriculum.parallel import exponential_slopes, friction_intervals

# name -> class; filled by @register, read by make_progression and the runner
PROGRESSIONS: dict[str, type] = {}


def register(name: str):
    """Class decorator: ``name`` becomes the progression's config name
    (``progression.name`` in a run's config) and ``make_progression``'s kind."""
    def deco(cls):
        if PROGRESSIONS.get(name, cls) is not cls:
            raise ValueError(f"progression {name!r} is registered already "
                             f"({PROGRESSIONS[name].__qualname__})")
        cls.name = name
        PROGRESSIONS[name] = cls
        return cls
    return deco


class Progression:
    """Interface of every progression function.

    ``from_config(cfg, n_workers, seeds, **run)`` builds one instance per worker from the
    progression's config (a plain dict, its ``name`` and ``label`` included), a seed per
    worker, and what the run knows: ``worker_steps`` (each worker's share of the budget),
    ``initial_performance`` and ``target_performance`` (the domain's). The default passes
    the config's other keys to the constructor, the same for every worker; a kind whose
    workers differ (spread slopes or intervals, own seeds) overrides it."""

    name = None  # set by @register
    # config keys that describe the run rather than build the progression
    META_KEYS = ("name", "label", "title", "_target_")

    @classmethod
    def from_config(cls, cfg: dict, n_workers: int, seeds: list, **run) -> list:
        kwargs = {k: v for k, v in cfg.items() if k not in cls.META_KEYS}
        return [cls(**kwargs) for _ in range(n_workers)]

    def complexity(self, t: int) -> float:
        raise NotImplementedError

    def update(self, performance: float) -> None:
        finite("performance", performance)

    def state_dict(self) -> dict:
        return {}

    def load_state_dict(self, state: dict) -> None:
        pass

    @staticmethod
    def _check_t(t) -> None:
        if t < 0:
            raise ValueError(f"t must be >= 0, got {t!r}")


@register("none")
class Constant(Progression):
    """Always the same complexity; ``Constant()`` is the target task alone (c = 1)."""

    def __init__(self, value: float = 1.0):
        value = finite("value", value)
        if not 0.0 <= value <= 1.0:
            raise ValueError(f"value must lie in [0, 1], got {value!r}")
        self.value = value

    def complexity(self, t: int) -> float:
        self._check_t(t)
        return self.value


@register("linear")
class Linear(Progression):
    """``c = min(t / t_end, 1)`` (paper Eq. 4.5). From a config: ``t_end_fraction`` of
    each worker's steps."""

    def __init__(self, t_end: float):
        self.t_end = positive("t_end", t_end)

    @classmethod
    def from_config(cls, cfg, n_workers, seeds, *, worker_steps, **run):
        return [cls(t_end=_t_end(cfg, worker_steps)) for _ in range(n_workers)]

    def complexity(self, t: int) -> float:
        self._check_t(t)
        return min(t / self.t_end, 1.0)


def _t_end(cfg: dict, worker_steps: float) -> float:
    fraction = finite("t_end_fraction", cfg["t_end_fraction"])
    if not 0 < fraction <= 1:
        raise ValueError(f"t_end_fraction must lie in (0, 1], got {fraction!r}")
    return fraction * worker_steps


@register("exponential")
class Exponential(Progression):
    """``c = (1 - exp(-x/s)) / (1 - exp(-1/s))`` with ``x = min(t / t_end, 1)``.

    The paper's Eq. 4.6 with the sign of ``s`` flipped (docs/design.md): positive ``s`` rises
    steeply first and slows later, negative ``s`` starts slowly; ``|s| -> inf`` tends to
    the linear progression. From a config: ``t_end_fraction`` of each worker's steps,
    the workers' slopes spread over ``[s_min, s_max]`` (``exponential_slopes``).
    """

    def __init__(self, t_end: float, s: float):
        self.t_end = positive("t_end", t_end)
        self.s = finite("s", s)
        if self.s == 0:
            raise ValueError("s must be non-zero, got 0")

    @classmethod
    def from_config(cls, cfg, n_workers, seeds, *, worker_steps, **run):
        t_end = _t_end(cfg, worker_steps)
        return [cls(t_end=t_end, s=s)
                for s in exponential_slopes(n_workers, cfg["s_min"], cfg["s_max"])]

    def complexity(self, t: int) -> float:
        self._check_t(t)
        x = min(t / self.t_end, 1.0)
        # expm1 keeps full precision when |s| is large (the linear limit).
        c = math.expm1(-x / self.s) / math.expm1(-1.0 / self.s)
        return min(max(c, 0.0), 1.0)


@register("schedule")
class Schedule(Progression):
    """Piecewise-constant complexity: ``complexities[k]`` from worker step ``starts[k]``
    on (``starts[0]`` must be 0). Not in the paper: HTS-CR's curricula, a sequence of
    source tasks followed by the target, are such schedules. From a config, ``starts``
    count total env steps, shared evenly by the workers."""

    def __init__(self, complexities, starts):
        self.complexities = [finite("complexities", c) for c in complexities]
        self.starts = [finite("starts", t) for t in starts]
        if not self.complexities or len(self.complexities) != len(self.starts):
            raise ValueError("complexities and starts must be non-empty and of equal length")
        if self.starts[0] != 0 or any(b <= a for a, b in zip(self.starts, self.starts[1:])):
            raise ValueError(f"starts must begin at 0 and increase, got {self.starts!r}")
        if not all(0 <= c <= 1 for c in self.complexities):
            raise ValueError(f"complexities must lie in [0, 1], got {self.complexities!r}")

    @classmethod
    def from_config(cls, cfg, n_workers, seeds, **run):
        starts = [0.0, *(float(t) / n_workers for t in cfg["starts"][1:])]
        return [cls(list(cfg["complexities"]), starts) for _ in range(n_workers)]

    def complexity(self, t: int) -> float:
        self._check_t(t)
        k = int(np.searchsorted(self.starts, t, side="right")) - 1
        return self.complexities[k]


@register("uniform")
class Uniform(Progression):
    """``c ~ U(0, 1)`` drawn afresh at every episode start: domain randomisation over the
    mapping, the standard reference of automatic-curriculum work (not in the paper).
    From a config: each worker its own seed."""

    def __init__(self, seed=None):
        self._rng = np.random.default_rng(seed)

    @classmethod
    def from_config(cls, cfg, n_workers, seeds, **run):
        return [cls(seed=s) for s in seeds]

    def complexity(self, t: int = 0) -> float:
        self._check_t(t)
        return float(self._rng.uniform(0.0, 1.0))

    def state_dict(self) -> dict:
        return {"rng": self._rng.bit_generator.state}

    def load_state_dict(self, state: dict) -> None:
        self._rng.bit_generator.state = state["rng"]


FORMULATIONS = ("sampling", "monotonic", "speed")


@register("friction")
class Friction(Progression):
    """The friction-based progression (paper Eqs. fbp, fbp.sp, fbp.fr).

    A box slides with speed ``s`` (starting at 1); each finished episode brings the
    friction coefficient ``mu = (p - p_oldest) / interval``, where ``p_oldest`` is the
    performance ``interval`` updates ago, and ``s <- clip(s - m g mu, 0, 1)``. The window
    starts filled with ``initial_performance`` (the performance of an agent that does
    nothing), so the progression moves from the first episode on.

    ``m g = 1 / (target_performance - initial_performance)``, from the paper's theorem:
    without clipping, the speed reaches 0 exactly when the mean of the last ``interval``
    performances exceeds ``initial_performance`` by ``target - initial`` (docs/design.md).

    Formulations: ``sampling`` ``c = 1 - U(min_speed, speed)`` (the paper's default),
    ``monotonic`` ``c = 1 - min_speed``, ``speed`` ``c = 1 - speed``.
    O(1) time per update, O(interval) memory (a ring buffer).

    From a config: ``formulation``, the workers' intervals spread from ``min_interval``
    by ``ratio`` (``friction_intervals``), the domain's performances, each worker its
    own seed.
    """

    def __init__(
        self,
        interval: int,
        target_performance: float,
        initial_performance: float = 0.0,
        formulation: str = "sampling",
        seed=None,
    ):
        if int(interval) != interval or interval < 1:
            raise ValueError(f"interval must be an integer >= 1, got {interval!r}")
        self.interval = int(interval)
        self.target_performance = finite("target_performance", target_performance)
        self.initial_performance = finite("initial_performance", initial_performance)
        if self.target_performance <= self.initial_performance:
            raise ValueError(
                f"target_performance must be > initial_performance, got "
                f"{self.target_performance!r} <= {self.initial_performance!r}"
            )
        self.formulation = one_of("formulation", formulation, FORMULATIONS)
        self.mg = 1.0 / (self.target_performance - self.initial_performance)
        self.speed = 1.0
        self.min_speed = 1.0
        self._window = np.full(self.interval, self.initial_performance, dtype=float)
        self._head = 0  # index of the oldest value, the one `interval` updates ago
        self._rng = np.random.default_rng(seed)

    @classmethod
    def from_config(cls, cfg, n_workers, seeds, *, initial_performance, target_performance,
                    **run):
        return [cls(interval=i, target_performance=float(target_performance),
                    initial_performance=float(initial_performance),
                    formulation=cfg["formulation"], seed=s)
                for i, s in zip(friction_intervals(n_workers, cfg["min_interval"],
                                                   cfg.get("ratio")), seeds)]

    def update(self, performance: float) -> None:
        p = finite("performance", performance)
        mu = (p - self._window[self._head]) / self.interval
        self.speed = min(max(self.speed - self.mg * mu, 0.0), 1.0)
        self.min_speed = min(self.min_speed, self.speed)
        self._window[self._head] = p
        self._head = (self._head + 1) % self.interval

    def complexity(self, t: int = 0) -> float:
        self._check_t(t)
        if self.formulation == "speed":
            return 1.0 - self.speed
        if self.formulation == "monotonic":
            return 1.0 - self.min_speed
        return 1.0 - self._rng.uniform(self.min_speed, self.speed)

    @property
    def window(self) -> np.ndarray:
        """The last ``interval`` performances, oldest first."""
        return np.roll(self._window, -self._head)

    def state_dict(self) -> dict:
        return {
            "speed": self.speed,
            "min_speed": self.min_speed,
            "window": self.window.tolist(),
            "rng": self._rng.bit_generator.state,
        }

    def load_state_dict(self, state: dict) -> None:
        window = np.asarray(state["window"], dtype=float)
        if window.shape != (self.interval,):
            raise ValueError(
                f"state window has {window.size} values, interval is {self.interval}"
            )
        self.speed = float(state["speed"])
        self.min_speed = float(state["min_speed"])
        self._window = window.copy()
        self._head = 0
        self._rng.bit_generator.state = state["rng"]


def make_progression(kind: str, **kwargs) -> Progression:
    """Build a progression by its registered name (``none``, ``linear``, ``exponential``,
    ``friction``, ``uniform``, ``schedule``, and any class registered with
    :func:`register`) and constructor arguments."""
    one_of("progression", kind, PROGRESSIONS)
    return PROGRESSIONS[kind](**kwargs)
