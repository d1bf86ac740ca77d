"""Predator-prey on an 11x11 grid; docs/design.md, "Domains".

Observation: 3 x 11 x 11 (agent, predator, food). Four moves; a move off the grid leaves
the agent in place. Health starts at 100, -1 per step, +10 per food eaten (a new food
appears at a random free cell), -100 when the predator catches the agent; the reward is
the change in health. The episode ends at health <= 0, or after 1000 steps.

Variants of these rules, for measuring what the paper's numbers imply (docs/design.md,
"Predator-prey's ceiling"; the defaults are the rules above): ``max_health`` caps health
(food restores it up to full; None: no cap), ``food_respawn=False`` eats food for good
(the episode's food is all there is), ``predator_moves`` is the predator's cells per
step (a fraction: one more cell with that probability), and ``catch_distance`` the
Manhattan distance at which it catches (0: on the agent's cell).

Each step: the agent moves and eats; then the predator, unless frozen, steps one cell
toward the agent (along a random one of the axes that shorten the distance); if it then
shares the agent's cell it attacks and stays still for ``freeze`` steps.

Task parameters: ``food_share`` in (0, 1), the share of cells holding food (at least one
food), and ``freeze`` >= 0 steps. ``hold_agent=True`` keeps the agent where it is (the
agent that does nothing, whose performance starts friction's window).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from envs._task import check_task, play, pool_key

MOVES = np.array([(-1, 0), (1, 0), (0, -1), (0, 1)])


class PredatorPrey(gym.Env):
    def __init__(self, size: int = 11, max_steps: int = 1000, initial_health: float = 100.0,
                 food_reward: float = 10.0, catch_penalty: float = 100.0,
                 hold_agent: bool = False, max_health: float | None = None,
                 food_respawn: bool = True, predator_moves: float = 1,
                 catch_distance: int = 0):
        self.size = int(size)
        self.hold_agent = bool(hold_agent)  # the agent stays where it is whatever it is told
        self.max_steps = int(max_steps)
        self.initial_health = float(initial_health)
        self.food_reward = float(food_reward)
        self.catch_penalty = float(catch_penalty)
        self.max_health = None if max_health is None else float(max_health)
        self.food_respawn = bool(food_respawn)
        self.predator_moves = float(predator_moves)
        self.catch_distance = int(catch_distance)
        n = self.size
        self.observation_space = spaces.Box(0.0, 1.0, (3, n, n), np.float32)
        self.action_space = spaces.Discrete(4)
        self._task = {"food_share": 0.02, "freeze": 3}
        self.food = np.zeros((n, n), bool)

    def set_task(self, params: dict) -> None:
        self._task = {**self._task, **check_task(params, {
            "food_share": (lambda f: 0 < float(f) < 1, "a share in (0, 1)"),
            "freeze": (lambda k: int(k) == k and k >= 0, "an integer >= 0"),
        })}

    def _free_cell(self, occupied: np.ndarray):
        return divmod(int(self.np_random.choice(np.flatnonzero(~occupied.ravel()))), self.size)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        n = self.size
        self.freeze = int(self._task["freeze"])
        cells = self.np_random.permutation(n * n)
        n_food = max(1, int(np.floor(float(self._task["food_share"]) * n * n + 0.5)))
        n_food = min(n_food, n * n - 2)
        self.agent = np.array(divmod(int(cells[0]), n))
        self.predator = np.array(divmod(int(cells[1]), n))
        self.food = np.zeros((n, n), bool)
        self.food.ravel()[cells[2:2 + n_food]] = True
        self.health = self.initial_health
        self.frozen = 0
        self.steps = 0
        return self._obs(), {"n_food": n_food, "freeze": self.freeze}

    def _obs(self):
        obs = np.zeros(self.observation_space.shape, np.float32)
        obs[0][tuple(self.agent)] = 1.0
        obs[1][tuple(self.predator)] = 1.0
        obs[2] = self.food
        return obs

    def _predator_step(self):
        delta = self.agent - self.predator
        axes = np.flatnonzero(delta)
        if axes.size:
            axis = axes[int(self.np_random.integers(axes.size))] if axes.size > 1 else axes[0]
            self.predator[axis] += np.sign(delta[axis])

    def step(self, action):
        if not self.action_space.contains(action):
            raise ValueError(f"action must be in 0..3, got {action!r}")
        before = self.health
        if not self.hold_agent:
            self.agent = np.clip(self.agent + MOVES[int(action)], 0, self.size - 1)
        self.health -= 1.0
        a = tuple(self.agent)
        if self.food[a]:
            self.health += self.food_reward
            if self.max_health is not None:
                self.health = min(self.health, self.max_health)
            self.food[a] = False
            occupied = self.food.copy()
            occupied[a] = True
            occupied[tuple(self.predator)] = True
            if self.food_respawn and not occupied.all():
                self.food[self._free_cell(occupied)] = True
        caught = False
        if self.frozen > 0:
            self.frozen -= 1
        else:
            moves = int(self.predator_moves)
            extra = self.predator_moves - moves
            if extra > 0:  # no draw at a whole number of moves (today's rules)
                moves += int(self.np_random.random() < extra)
            for _ in range(moves):
                if np.array_equal(self.predator, self.agent):
                    break
                self._predator_step()
            if np.abs(self.predator - self.agent).sum() <= self.catch_distance:
                self.health -= self.catch_penalty
                self.frozen = self.freeze
                caught = True
        self.steps += 1
        terminated = self.health <= 0
        truncated = not terminated and self.steps >= self.max_steps
        return self._obs(), self.health - before, terminated, truncated, {
            "caught": caught, "health": self.health}


def evaluate(policy, episodes: int = 10, seed: int = 0, **env_kwargs) -> dict:
    """Survival time (episode length) on the target task."""
    runs = play(lambda: PredatorPrey(**env_kwargs),  # on its own task, the target
                policy, range(seed, seed + episodes),
                key=pool_key("predator_prey", **env_kwargs))
    lengths = [r["length"] for r in runs]
    return {"metric": float(np.mean(lengths)), "survival": float(np.mean(lengths)),
            "episodes": episodes}
