"""Task-parameter checks and the episode loop shared by the environments."""

from __future__ import annotations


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
