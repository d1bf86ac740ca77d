"""Task-parameter checks shared by the environments."""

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
