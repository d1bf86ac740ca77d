"""Scripted controllers: in the mazes, following the corridor at full speed (the
reachability check of docs/design.md, "Domains": a scripted controller reaches the goal
from the target start well within the cap); in predator-prey, fleeing and foraging
(the domain is solvable, whatever PPO makes of it)."""

from __future__ import annotations

import numpy as np

from envs._task import rollout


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
    """``(success, steps)`` of one episode."""
    r = rollout(env, policy, seed)
    return r["success"], r["length"]


class AntGait:
    """A hand-made trot for the ant: diagonal leg pairs alternate; each hip swings with an
    amplitude blended from two body-frame gaits (along x, along y) toward the next cell
    on the corridor, the ankle lifts during the swing half, and a PD loop turns the wanted
    joint angles into torques. It walks at about 0.5 m/s; it is a reachability check,
    not a good controller."""

    ACT = {"hip1": 2, "ank1": 3, "hip2": 4, "ank2": 5, "hip3": 6, "ank3": 7, "hip4": 0, "ank4": 1}
    QPOS = {"hip1": 7, "ank1": 8, "hip2": 9, "ank2": 10, "hip3": 11, "ank3": 12, "hip4": 13,
            "ank4": 14}
    PUSH_X = {1: 1, 2: 1, 3: -1, 4: -1}
    PUSH_Y = {1: -1, 2: 1, 3: 1, 4: -1}
    PHASE = {1: 0.0, 3: 0.0, 2: np.pi, 4: np.pi}
    ANKLE = {1: 0.87, 2: -0.87, 3: -0.87, 4: 0.87}

    def __init__(self, env, omega: float = 0.35, amplitude: float = 0.5, lift: float = 0.3,
                 kp: float = 4.0, kd: float = 0.2):
        self.env = env.unwrapped
        self.follow = CorridorFollower(env)
        self.omega, self.amplitude, self.lift, self.kp, self.kd = omega, amplitude, lift, kp, kd
        self.t = 0

    def __call__(self, obs=None) -> np.ndarray:
        data = self.env.core.ant_env.data
        w, x, y, z = data.qpos[3:7]
        yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        d = self.follow.direction()
        c, s = np.cos(-yaw), np.sin(-yaw)
        ux, uy = c * d[0] - s * d[1], s * d[0] + c * d[1]  # the wanted direction, body frame
        scale = max(abs(ux) + abs(uy), 1e-9)
        ux, uy = ux / scale, uy / scale
        a = np.zeros(8)
        for i in (1, 2, 3, 4):
            ph = self.omega * self.t + self.PHASE[i]
            hip = self.amplitude * (self.PUSH_X[i] * ux + self.PUSH_Y[i] * uy) * np.sin(ph)
            ank = self.ANKLE[i] - np.sign(self.ANKLE[i]) * self.lift * max(0.0, -np.cos(ph))
            for name, want in ((f"hip{i}", hip), (f"ank{i}", ank)):
                q, qd = data.qpos[self.QPOS[name]], data.qvel[self.QPOS[name] - 1]
                a[self.ACT[name]] = np.clip(self.kp * (want - q) - self.kd * qd, -1, 1)
        self.t += 1
        return a


class FleeAndForage:
    """Predator-prey from its observation alone: of the four moves, keep those that end
    at least ``safe`` steps (Manhattan) from the predator, or the farthest if none does;
    among them go toward the nearest food. On the target task it survives the full 1,000
    steps (``tests/test_envs.py``), where a random policy lasts about 10."""

    def __init__(self, safe: int = 3, forage: bool = True):
        self.safe = int(safe)
        self.forage = bool(forage)   # False: flee only (food ignored)

    def __call__(self, obs) -> int:
        from envs.predator_prey import MOVES
        size = obs.shape[-1]
        agent, predator = np.argwhere(obs[0] > 0)[0], np.argwhere(obs[1] > 0)[0]
        food = np.argwhere(obs[2] > 0)
        best, best_key = 0, None
        for action, move in enumerate(MOVES):
            p = np.clip(agent + move, 0, size - 1)
            threat = int(np.abs(p - predator).sum())
            near = int(np.abs(food - p).sum(axis=1).min()) if len(food) and self.forage else 0
            key = (min(threat, self.safe), -near, threat)
            if best_key is None or key > best_key:
                best, best_key = action, key
        return best

