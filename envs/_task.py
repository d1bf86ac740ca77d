"""Task-parameter checks and the episode loop shared by the environments."""

from __future__ import annotations

import json

import numpy as np


def check_task(params: dict, allowed: dict) -> dict:
    """``allowed`` maps each key to a check ``value -> bool`` and a description.

    Raises ValueError naming unknown keys or values out of range."""
    unknown = sorted(set(params) - set(allowed))
    if unknown:
        raise ValueError(f"unknown task parameter(s) {unknown}; known: {sorted(allowed)}")
    for key, value in params.items():
        ok, what = allowed[key]
        try:
            good = ok(value)
        except (TypeError, ValueError):
            good = False
        if not good:
            raise ValueError(f"task parameter {key}={value!r} out of range: expected {what}")
    return dict(params)


def rollout(env, policy, seed=None) -> dict:
    """One episode of ``policy`` (observation -> action): its return, length and last
    info (the evaluations and the scripted checks all run episodes this way)."""
    obs, _ = env.reset(seed=seed)
    total, steps, done, info = 0.0, 0, False, {}
    while not done:
        obs, r, term, trunc, info = env.step(policy(obs))
        total, steps, done = total + r, steps + 1, term or trunc
    return {"return": total, "length": steps, "info": info,
            "success": bool(info.get("is_success", False))}


class BatchPolicy:
    """A policy that acts on many observations at once: ``fn`` maps a batch of
    observations (stacked along a new first axis) to a batch of actions, as SB3's
    ``model.predict`` does. :func:`play` runs a batch policy's episodes side by side,
    one call per step; a plain callable (one observation -> one action) plays them one
    after another."""

    def __init__(self, fn):
        self.fn = fn

    def __call__(self, obs):
        return self.fn(obs)


# constructor, its keyword arguments -> the evaluation envs built so far; an episode
# resets its env with its own seed after its task is set, so an env can serve again
_POOLS: dict = {}


def pool_key(*parts, **kwargs) -> tuple:
    """A :func:`play` key for the env that ``parts`` (a class, a name) build from ``kwargs``."""
    return (*map(str, parts), json.dumps(kwargs, sort_keys=True, default=str))


def eval_envs(make_env, key, n: int) -> list:
    """``n`` envs from ``make_env``: those kept under ``key`` (built when missing), or,
    for key None, new ones."""
    if key is None:
        return [make_env() for _ in range(n)]
    pool = _POOLS.setdefault(key, [])
    while len(pool) < n:
        pool.append(make_env())
    return pool[:n]


def play(make_env, policy, seeds, tasks=None, key=None, at_once: int | None = None) -> list:
    """One episode of ``policy`` per seed in ``seeds``, each on its task in ``tasks``
    (None: the env's own) after ``env.reset(seed=seed)``, as :func:`rollout` plays it.
    Returns :func:`rollout`'s dict for each, in order.

    A plain policy plays them one after another on one env. A :class:`BatchPolicy`
    plays them side by side, ``at_once`` at a time (None: all), one env each and one
    policy call per step for all the episodes still running. The envs come from
    :func:`eval_envs`: kept for the next call with the same ``key`` (hashable: what
    ``make_env`` builds, :func:`pool_key`), so repeated evaluations build them once.
    Each episode keeps its seed and task either way, so the two agree up to the
    policy's own random draws."""
    tasks = [None] * len(seeds) if tasks is None else list(tasks)
    if len(tasks) != len(seeds):
        raise ValueError(f"{len(seeds)} seeds but {len(tasks)} tasks")
    if not isinstance(policy, BatchPolicy):
        env = eval_envs(make_env, key, 1)[0]
        out = []
        for seed, task in zip(seeds, tasks):
            if task is not None:
                env.unwrapped.set_task(task)
            out.append(rollout(env, policy, seed))
        return out
    at_once = at_once or len(seeds) or 1
    out = []
    for lo in range(0, len(seeds), at_once):
        chunk = list(zip(seeds[lo:lo + at_once], tasks[lo:lo + at_once]))
        out += _side_by_side(eval_envs(make_env, key, len(chunk)), policy, chunk)
    return out


def _stack(obs: list):
    if isinstance(obs[0], dict):
        return {k: np.stack([o[k] for o in obs]) for k in obs[0]}
    return np.stack(obs)


def _side_by_side(pool: list, policy, chunk: list) -> list:
    obs = []
    for env, (seed, task) in zip(pool, chunk):
        if task is not None:
            env.unwrapped.set_task(task)
        obs.append(env.reset(seed=seed)[0])
    res = [{"return": 0.0, "length": 0, "info": {}} for _ in chunk]
    running = list(range(len(chunk)))
    while running:
        actions = policy(_stack([obs[i] for i in running]))
        still = []
        for i, action in zip(running, actions):
            obs[i], r, term, trunc, info = pool[i].step(action)
            res[i]["return"] += r
            res[i]["length"] += 1
            res[i]["info"] = info
            if not (term or trunc):
                still.append(i)
        running = still
    for r in res:
        r["success"] = bool(r["info"].get("is_success", False))
    return res
