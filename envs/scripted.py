"""Scripted controllers that follow a maze's corridor at full speed: the reachability
check of SPEC §2 ("a scripted controller reaches the goal from r within the cap")."""

from __future__ import annotations

import numpy as np


class CorridorFollower:
    """Steers toward the next cell centre on the path from the current cell to the goal.

    Works for the point (x/y push) and the directional point (push, turn); for the ant
    it only gives the direction (``direction``)."""

    def __init__(self, env, lookahead: int = 1):
        self.env = env.unwrapped
        self.lookahead = lookahead

    def direction(self) -> np.ndarray:
        lay = self.env.layout
        xy = self.env.position
        path = lay.path_from(lay.xy_cell(xy))
        target = lay.cell_xy(path[min(self.lookahead, len(path) - 1)]) if len(path) > 1 else lay.goal_xy
        d = target - xy
        n = np.linalg.norm(d)
        return d / n if n > 1e-9 else d

    def __call__(self, obs=None) -> np.ndarray:
        d = self.direction()
        if not getattr(self.env, "directional", False):
            return d / max(np.abs(d).max(), 1e-9)
        err = np.arctan2(d[1], d[0]) - self.env.heading
        err = (err + np.pi) % (2 * np.pi) - np.pi
        turn = np.clip(4.0 * err, -1, 1)
        push = max(0.0, np.cos(err)) ** 4
        return np.array([push, turn])


def run_episode(env, policy, seed: int = 0) -> tuple[bool, int]:
    obs, _ = env.reset(seed=seed)
    done, info, steps = False, {}, 0
    while not done:
        obs, _, term, trunc, info = env.step(policy(obs))
        steps += 1
        done = term or trunc
    return bool(info.get("is_success")), steps
