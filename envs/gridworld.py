"""Grid-world maze (after Foglino et al. 2019); docs/design.md, "Domains".

Four deterministic moves; the border and ``#`` cells block. Reward by the cell the agent
is in after its move (a blocked move "enters" the cell it stays in): +200 treasure (ends),
-2500 pit (ends), -500 fire, -250 a cell next to a fire or any move out of a fire, -1
otherwise. Episodes are capped at 50 actions.

The layout is data: rows top to bottom (the paper's y = 8 first), ``S`` the designated
start, ``T`` treasure, ``F`` fire, ``P`` pit, ``.`` free, ``#`` wall. The default is the
most likely reading of the paper's missing figure (Foglino's 8x8 target map).

Task parameters (``set_task``): ``start_distance`` in [1, d_max], the shortest-path
distance from the treasure (pits avoided) at which the start is drawn, uniformly among
safe cells (not pit, fire, next to a fire, treasure) at the distance nearest to it;
d_max is the designated start's distance, so c = 1 is the target task and c = 0 starts
one step from the treasure. ``start_cell`` = (row, col) sets the start exactly (RCG).
``hold_agent=True`` keeps the agent in its cell, as a blocked move does (the agent that
does nothing, whose performance starts friction's window).
"""

from __future__ import annotations

from collections import deque

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from envs._task import check_task, play, pool_key

DEFAULT_LAYOUT = (
    "T.P.....",
    "......F.",
    "P..P.P..",
    "F.F.....",
    ".....P..",
    "...P...F",
    "...P....",
    ".P.....S",
)
MOVES = np.array([(-1, 0), (1, 0), (0, -1), (0, 1)])  # up, down, left, right
REWARD = {"treasure": 200.0, "pit": -2500.0, "fire": -500.0, "near_fire": -250.0, "step": -1.0}


class GridWorldMaze(gym.Env):
    metadata = {"render_modes": ["ansi"]}

    def __init__(self, layout=DEFAULT_LAYOUT, max_steps: int = 50, render_mode=None,
                 hold_agent: bool = False):
        self.hold_agent = bool(hold_agent)  # the agent stays where it is whatever it is told
        rows = [str(r).replace(" ", "") for r in layout]
        if len({len(r) for r in rows}) != 1:
            raise ValueError("layout rows must all have the same length")
        self.grid = np.array([list(r) for r in rows])
        bad = set(np.unique(self.grid)) - set("STFP.#")
        if bad:
            raise ValueError(f"layout has unknown cell characters {sorted(bad)}")
        for ch in "ST":
            if (self.grid == ch).sum() != 1:
                raise ValueError(f"layout must hold exactly one {ch!r}")
        self.h, self.w = self.grid.shape
        self.max_steps = int(max_steps)
        self.render_mode = render_mode
        self.target_start = tuple(int(v) for v in np.argwhere(self.grid == "S")[0])
        self.treasure = tuple(int(v) for v in np.argwhere(self.grid == "T")[0])
        fire = self.grid == "F"
        near = np.zeros_like(fire)
        for dr, dc in MOVES:
            near |= np.roll(np.pad(fire, 1), (dr, dc), axis=(0, 1))[1:-1, 1:-1]
        self.near_fire = near & ~fire
        self.distance = self._bfs(self.treasure)
        self.d_max = int(self.distance[self.target_start])
        safe = np.isin(self.grid, list(".S")) & ~self.near_fire & (self.distance >= 0)
        self.safe_cells = [tuple(map(int, rc)) for rc in np.argwhere(safe)]
        self._safe_dist = np.array([self.distance[rc] for rc in self.safe_cells])
        self.observation_space = spaces.Box(0.0, 1.0, (self.h * self.w,), np.float32)
        self.action_space = spaces.Discrete(4)
        self._task = {"start_distance": float(self.d_max)}
        self.pos = self.target_start
        self.steps = 0

    def _bfs(self, source):
        dist = np.full((self.h, self.w), -1, dtype=int)
        dist[source] = 0
        queue = deque([source])
        while queue:
            r, c = queue.popleft()
            for dr, dc in MOVES:
                nr, nc = r + dr, c + dc
                if (0 <= nr < self.h and 0 <= nc < self.w and dist[nr, nc] < 0
                        and self.grid[nr, nc] not in "#P"):
                    dist[nr, nc] = dist[r, c] + 1
                    queue.append((nr, nc))
        return dist

    def set_task(self, params: dict) -> None:
        def cell_ok(rc):
            rc = tuple(int(v) for v in rc)
            return 0 <= rc[0] < self.h and 0 <= rc[1] < self.w and self.grid[rc] not in "#PT"

        self._task = check_task(params, {
            "start_distance": (lambda d: 1 <= float(d) <= self.d_max, f"a number in [1, {self.d_max}]"),
            "start_cell": (cell_ok, "(row, col) of a free cell on the grid"),
        })

    def _draw_start(self):
        if "start_cell" in self._task:
            return tuple(int(v) for v in self._task["start_cell"])
        d = float(self._task.get("start_distance", self.d_max))
        gap = np.abs(self._safe_dist - np.floor(d + 0.5))
        choices = np.flatnonzero(gap == gap.min())
        return self.safe_cells[int(self.np_random.choice(choices))]

    def _obs(self):
        obs = np.zeros(self.h * self.w, np.float32)
        obs[self.pos[0] * self.w + self.pos[1]] = 1.0
        return obs

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.pos = self._draw_start()
        self.steps = 0
        return self._obs(), {"start": self.pos, "start_distance": int(self.distance[self.pos])}

    def step(self, action):
        if not self.action_space.contains(action):
            raise ValueError(f"action must be in 0..3, got {action!r}")
        left_fire = self.grid[self.pos] == "F"
        r, c = self.pos[0] + MOVES[int(action)][0], self.pos[1] + MOVES[int(action)][1]
        if 0 <= r < self.h and 0 <= c < self.w and self.grid[r, c] != "#" and not self.hold_agent:
            self.pos = (int(r), int(c))
        self.steps += 1
        cell = self.grid[self.pos]
        terminated = cell in "TP"
        if cell == "T":
            reward = REWARD["treasure"]
        elif cell == "P":
            reward = REWARD["pit"]
        elif cell == "F":
            reward = REWARD["fire"]
        elif self.near_fire[self.pos] or left_fire:
            reward = REWARD["near_fire"]
        else:
            reward = REWARD["step"]
        truncated = not terminated and self.steps >= self.max_steps
        info = {"is_success": cell == "T"}
        return self._obs(), reward, terminated, truncated, info

    # -- start states, for Reverse Curriculum Generation's random walks ---------------
    # (envs.protocols.StartStateEnv)
    start_key = "start_cell"
    state_scale = 1.0

    def agent_state(self) -> tuple:
        return self.pos

    def goal_state(self) -> tuple:
        return self.treasure

    def place(self, state) -> None:
        """Put the agent in ``state`` (a cell), mid-episode."""
        self.pos = tuple(int(v) for v in state)

    def valid_start(self, state) -> bool:
        return self.grid[tuple(state)] not in "#PT"

    def state_distance(self, state) -> float:
        return float(self.distance[tuple(state)])

    def render(self):
        g = self.grid.copy()
        g[self.pos] = "A"
        return "\n".join("".join(row) for row in g)


def evaluate(policy, episodes: int = 1, seed: int = 0, **env_kwargs) -> dict:
    """Success and return from the designated start; the paper's tables report the
    probability of solving the maze, so ``metric`` is the success rate."""
    def make():
        env = GridWorldMaze(**env_kwargs)
        env.set_task({"start_cell": env.target_start})
        return env
    runs = play(make, policy, range(seed, seed + episodes),
                key=pool_key("gridworld", **env_kwargs))
    returns = [r["return"] for r in runs]
    successes = [float(r["success"]) for r in runs]
    return {"metric": float(np.mean(successes)), "return": float(np.mean(returns)),
            "success": float(np.mean(successes)), "episodes": episodes}
