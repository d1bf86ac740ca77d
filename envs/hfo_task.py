"""What both HFO backends share: the task parameters (their defaults, the target task,
and their checks) and the high-level interface (24 features, 5 actions). The builtin
backend (``envs.hfo``) and the real one (``envs.hfo_real``) import this module and not
each other."""

from __future__ import annotations

from envs._task import check_task

N_FEATURES, N_ACTIONS = 24, 5
# a trial ends after this many cycles, or when the ball is untouched this long
MAX_CYCLES, UNTOUCHED_CYCLES = 500, 100
SHOOT, PASS, DRIBBLE, MOVE, GO_TO_BALL = range(N_ACTIONS)
ACTIONS = ("SHOOT", "PASS", "DRIBBLE", "MOVE", "GO_TO_BALL")
# HFO's own defaults: the ball anywhere in the first fifth of the half, across 80% of
# its width, no attacker on it (the target task, c = 1 in conf/domain/hfo.yaml)
DEFAULT_TASK = {"ball_x": (0.0, 0.2), "ball_y": (-0.8, 0.8), "offense_on_ball": 0}


def _range_ok(lo: float, hi: float):
    return lambda r: len(r) == 2 and lo <= float(r[0]) <= float(r[1]) <= hi


def update_task(task: dict, params: dict) -> dict:
    """``task`` with ``params`` checked and applied: ``ball_x`` = (min, max) and
    ``ball_y`` = (min, max) as fractions of the half's length and half-width,
    ``offense_on_ball`` 0 or 1. Raises ValueError naming a bad key or value."""
    return {**task, **check_task(params, {
        "ball_x": (_range_ok(0.0, 1.0), "(min, max) with 0 <= min <= max <= 1"),
        "ball_y": (_range_ok(-1.0, 1.0), "(min, max) with -1 <= min <= max <= 1"),
        "offense_on_ball": (lambda v: int(v) in (0, 1) and int(v) == v, "0 or 1"),
    })}
