"""Vectorised use, each worker with its own progression, as the paper's parallel PPO:

    from stable_baselines3.common.vec_env import SubprocVecEnv
    from curriculum import env_fns, worker_progressions
    progs = worker_progressions("friction", 8, seed=0, min_interval=10,
                                target_performance=0.8)
    venv = SubprocVecEnv(env_fns(make_env, progs, mapping, "return"))

:func:`worker_progressions` spreads the workers' parameters as the runs do (friction's
intervals, exponential's slopes: ``curriculum.parallel``) and seeds them apart;
:func:`env_fns` gives one env factory per worker, each holding its own progression, for
``DummyVecEnv`` or ``SubprocVecEnv`` (each process then unpickles a progression of its
own). Handing SB3's ``make_vec_env(..., wrapper_class=CurriculumWrapper,
wrapper_kwargs={"progression": p})`` one progression object gives every worker that same
object (or, in subprocesses, identical clones): the wrapper refuses a progression that
another live wrapper holds, naming these helpers."""

from __future__ import annotations

from typing import Callable

import numpy as np

from curriculum.progression import PROGRESSIONS, Progression
from curriculum._check import one_of

# what each kind reads from its settings where the caller gives nothing: the runs' values
# (conf/progression/<kind>.yaml), but friction's min_interval, which is the domain's
DEFAULTS = {"friction": {"formulation": "sampling"},
            "exponential": {"s_min": 0.2, "s_max": 2.0, "t_end_fraction": 0.8},
            "linear": {"t_end_fraction": 0.8}}


def worker_seeds(seed: int, n_workers: int) -> list[int]:
    """``n_workers`` independent seeds from one (``numpy.random.SeedSequence.spawn``)."""
    return [int(s.generate_state(1)[0]) for s in np.random.SeedSequence(seed).spawn(n_workers)]


def worker_progressions(kind: str, n_workers: int, seed: int = 0, *,
                        worker_steps: float | None = None, initial_performance: float = 0.0,
                        target_performance: float = 1.0, **settings) -> list[Progression]:
    """One progression per worker, built by the registered class ``kind`` from its
    settings (``min_interval`` for friction; ``worker_steps``, each worker's env steps,
    for the schedules), spread over the workers and seeded apart."""
    one_of("progression", kind, PROGRESSIONS)
    cfg = {**DEFAULTS.get(kind, {}), **settings}
    try:
        return PROGRESSIONS[kind].from_config(
            cfg, int(n_workers), worker_seeds(seed, int(n_workers)),
            worker_steps=worker_steps, initial_performance=float(initial_performance),
            target_performance=float(target_performance))
    except KeyError as e:
        raise ValueError(f"progression {kind!r} needs the setting {e.args[0]!r}") from None
    except TypeError as e:
        if worker_steps is None:
            raise ValueError(f"progression {kind!r} needs worker_steps (each worker's env "
                             f"steps)") from None
        raise


def env_fns(make_env: Callable, progressions: list, mapping, performance, noise=None) -> list:
    """One factory per progression, each building ``make_env()`` wrapped with its own
    progression: the list a ``DummyVecEnv`` or ``SubprocVecEnv`` takes."""
    def factory(progression):
        def build():
            from curriculum.wrapper import CurriculumWrapper
            return CurriculumWrapper(make_env(), progression, mapping, performance, noise)
        return build
    if len({id(p) for p in progressions}) != len(progressions):
        raise ValueError("give each worker a progression of its own (worker_progressions)")
    return [factory(p) for p in progressions]
