"""MuJoCo mazes (after Florensa et al. 2017; docs/design.md, "Domains"): a point mass and a directional
point in the G maze, built on gymnasium-robotics' maze builder (``Maze.make_maze``)
with agents of our own made with ``dm_control.mjcf``.

Layouts: ``1`` wall, ``0`` free, ``r`` the target start, ``g`` the goal; row 0 is drawn
at the top (largest y), so the goal sits top right in the G maze and top left in the U
maze, as the paper's figure has them (rllab's drawings, y up, flipped).

Physics (chosen from a scripted controller and random pushes only; docs/design.md): gymnasium-robotics' point
(1 m cells, 0.01 s per step, speed clipped at 5 m/s) cannot reach the goal from ``r``
in 300 steps, and at frame skip 2-3 its momentum-driven random motion solves the target
alone. Here the ball is 1 kg on slide joints with damping 5 N s/m and a push gear of 15 N,
so full push gives a terminal speed of 3 m/s per axis reached in about 0.2 s, and one
step is 5 x 0.01 s. Directed motion covers the 16-cell corridor in about 120 of the 300
steps (``tests/test_mazes.py`` checks a scripted controller), while random pushes
decorrelate within a few steps and diffuse only a few metres in an episode. The
directional point has the same ball and damping; its push (gear 15 along the heading,
through a motor on a site) gives the same 3 m/s, and its turn (gear 2 on a hinge with
damping 0.25) about 8 rad/s; the scripted controller needs about 130 of 300 steps, and a
full push into a wall for 300 steps does not pass it (tested).

Task parameters: ``start_distance`` in [1, d_max], the start's path distance to the goal
in cells, measured along the corridor through cell centres (d_max is the distance of
``r``, 16 in the G maze); the start is placed on that path plus uniform noise of
``start_noise`` cells per axis. ``start_pos`` = (x, y) places it exactly (RCG,
evaluation). Success: the ball within ``success_radius`` (0.45 cells) of the goal centre;
reward 1 and the episode ends there.
"""

from __future__ import annotations

import os
import tempfile
from collections import deque

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from envs._task import check_task, eval_envs, play, pool_key

# Row 0 at the top (see the module docstring).
G_MAZE = (
    "1111111",
    "10000g1",
    "1011111",
    "101r001",
    "1011101",
    "1000001",
    "1111111",
)
U_MAZE = (
    "11111",
    "1g001",
    "11101",
    "1r001",
    "11111",
)


class Layout:
    """A maze map as data: free cells, goal, target start, path distances, geometry."""

    def __init__(self, rows, cell_size: float):
        self.rows = tuple(str(r).replace(" ", "") for r in rows)
        self.grid = np.array([list(r) for r in self.rows])
        if len({len(r) for r in self.rows}) != 1:
            raise ValueError("maze rows must all have the same length")
        if set(np.unique(self.grid)) - set("01rg"):
            raise ValueError("maze cells must be 1, 0, r or g")
        for ch in "rg":
            if (self.grid == ch).sum() != 1:
                raise ValueError(f"maze must hold exactly one {ch!r}")
        self.cell_size = float(cell_size)
        self.h, self.w = self.grid.shape
        self.goal_cell = tuple(int(v) for v in np.argwhere(self.grid == "g")[0])
        self.start_cell = tuple(int(v) for v in np.argwhere(self.grid == "r")[0])
        self.free = self.grid != "1"
        self.free_cells = [tuple(map(int, rc)) for rc in np.argwhere(self.free)]
        # evaluation starts: every free cell but the goal's (its whole area is within
        # a few cm of the success radius)
        self.start_cells = [rc for rc in self.free_cells if rc != self.goal_cell]
        self.distance = self._bfs()
        self.path = self.path_from(self.start_cell)
        self.d_max = len(self.path) - 1

    def _bfs(self):
        dist = np.full(self.grid.shape, -1)
        dist[self.goal_cell] = 0
        q = deque([self.goal_cell])
        while q:
            r, c = q.popleft()
            for nr, nc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
                if self.free[nr, nc] and dist[nr, nc] < 0:
                    dist[nr, nc] = dist[r, c] + 1
                    q.append((nr, nc))
        return dist

    def path_from(self, cell):
        """Cells from ``cell`` to the goal, each one step closer."""
        path = [tuple(cell)]
        while self.distance[path[-1]] > 0:
            r, c = path[-1]
            path.append(min(((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)),
                            key=lambda rc: self.distance[rc] if self.free[rc] else 1e9))
        return path

    def cell_xy(self, rc) -> np.ndarray:
        """Centre of cell (row, col), as gymnasium-robotics' Maze places it."""
        s = self.cell_size
        return np.array([(rc[1] + 0.5) * s - self.w * s / 2, self.h * s / 2 - (rc[0] + 0.5) * s])

    def is_free(self, xy) -> bool:
        """Whether (x, y) lies inside a free cell of the maze."""
        r, c = self.xy_cell(xy)
        return 0 <= r < self.h and 0 <= c < self.w and bool(self.free[r, c])

    def xy_cell(self, xy):
        s = self.cell_size
        return (int(np.floor((self.h * s / 2 - xy[1]) / s)), int(np.floor((xy[0] + self.w * s / 2) / s)))

    @property
    def goal_xy(self):
        return self.cell_xy(self.goal_cell)

    def path_distance(self, xy) -> float:
        """Continuous path distance (cells) from (x, y) to the goal: its cell's distance,
        plus its offset from the cell centre away from the next cell of its path (in the
        goal cell, its straight distance to the goal)."""
        xy = np.asarray(xy, float)
        cell = self.xy_cell(xy)
        k = int(self.distance[cell])
        centre = self.cell_xy(cell)
        if k == 0:
            return float(np.linalg.norm(xy - centre) / self.cell_size)
        away = centre - self.cell_xy(self.path_from(cell)[1])
        return float(k + (xy - centre) @ away / self.cell_size**2)

    def point_at_distance(self, d: float) -> np.ndarray:
        """The point at path distance ``d`` (cells) from the goal, along ``r``'s path."""
        centres = np.array([self.cell_xy(rc) for rc in reversed(self.path)])  # goal first
        k = np.arange(len(centres))
        return np.array([np.interp(d, k, centres[:, 0]), np.interp(d, k, centres[:, 1])])

    def builder_map(self):
        """The map in gymnasium-robotics' form (r and g handled by us, so passed as 0)."""
        return [[1 if ch == "1" else 0 for ch in row] for row in self.rows]


def build_model(agent_xml: str, layout: Layout, height: float = 0.4) -> mujoco.MjModel:
    """Walls from gymnasium-robotics' maze builder around ``agent_xml``; both temporary
    XML files are removed before returning."""
    from gymnasium_robotics.envs.maze.maze_v4 import Maze

    fd, agent_path = tempfile.mkstemp(suffix=".xml", prefix="agent_")
    maze_path = None
    try:
        with os.fdopen(fd, "w") as f:
            f.write(agent_xml)
        _, maze_path = Maze.make_maze(agent_path, layout.builder_map(), layout.cell_size, height)
        return mujoco.MjModel.from_xml_path(maze_path)
    finally:
        for p in (agent_path, maze_path):
            if p and os.path.exists(p):
                os.remove(p)


def agent_xml(kind: str, mass: float, damping: float, push_gear: float,
              turn_gear: float, turn_damping: float, timestep: float) -> str:
    """The point (x/y forces) or the directional point (push along heading, turn)."""
    from dm_control import mjcf

    root = mjcf.RootElement(model=f"{kind}_agent")
    root.compiler.angle = "radian"
    root.option.timestep = timestep
    root.option.gravity = (0, 0, 0)
    root.option.integrator = "Euler"
    root.worldbody.add("geom", name="ground", type="plane", size=(40, 40, 0.25),
                       pos=(0, 0, -0.1), contype=0, conaffinity=0, rgba=(0.2, 0.3, 0.4, 1))
    body = root.worldbody.add("body", name="particle", pos=(0, 0, 0))
    body.add("geom", name="particle_geom", type="sphere", size=(0.1,), mass=mass,
             contype=1, conaffinity=0, condim=3, friction=(0.0, 0.0, 0.0),
             rgba=(0.1, 0.3, 0.9, 1))
    body.add("joint", name="ball_x", type="slide", axis=(1, 0, 0), damping=damping)
    body.add("joint", name="ball_y", type="slide", axis=(0, 1, 0), damping=damping)
    if kind == "point":
        root.actuator.add("motor", name="motor_x", joint="ball_x", gear=(push_gear,),
                          ctrlrange=(-1, 1), ctrllimited=True)
        root.actuator.add("motor", name="motor_y", joint="ball_y", gear=(push_gear,),
                          ctrlrange=(-1, 1), ctrllimited=True)
    elif kind == "directional":
        body.add("joint", name="heading", type="hinge", axis=(0, 0, 1), damping=turn_damping)
        body.add("geom", name="heading_marker", type="box", size=(0.08, 0.03, 0.03),
                 pos=(0.12, 0, 0), mass=1e-3, contype=0, conaffinity=0,
                 rgba=(0.9, 0.2, 0.2, 1))
        body.add("site", name="heading_site", pos=(0, 0, 0), size=(0.02,))
        # A motor on a site applies its gear as a force in the site's frame: along x,
        # the heading.
        root.actuator.add("motor", name="push", site="heading_site",
                          gear=(push_gear, 0, 0, 0, 0, 0), ctrlrange=(-1, 1), ctrllimited=True)
        root.actuator.add("motor", name="turn", joint="heading", gear=(turn_gear,),
                          ctrlrange=(-1, 1), ctrllimited=True)
    else:
        raise ValueError(f"agent must be 'point' or 'directional', got {kind!r}")
    return root.to_xml_string()


class StartStates:
    """Task parameters and start states of a maze agent (its x, y): ``set_task``, the
    uniform starts of the evaluation, and what Reverse Curriculum Generation's random
    walks need (``envs.protocols.StartStateEnv``). Needs ``layout``, ``goal``, ``success_radius``, ``position``, ``_set_xy``
    and ``start_margin`` (the clearance from the walls of an evaluation start, m)."""

    start_key = "start_pos"

    def set_task(self, params: dict) -> None:
        lay = self.layout
        self._task = check_task(params, {
            "start_distance": (lambda d: 1 <= float(d) <= lay.d_max, f"a number in [1, {lay.d_max}]"),
            "start_pos": (lambda p: len(p) == 2 and lay.is_free(np.asarray(p, float)),
                          "(x, y) inside a free cell"),
        })

    def sample_uniform_start(self, rng) -> np.ndarray:
        """A start drawn uniformly over the free space, for evaluation: a free cell other
        than the goal's at random, then a point in it clear of the walls."""
        half = self.layout.cell_size / 2 - self.start_margin
        cells = self.layout.start_cells
        while True:
            cell = cells[int(rng.integers(len(cells)))]
            xy = self.layout.cell_xy(cell) + rng.uniform(-1, 1, 2) * half
            if np.linalg.norm(xy - self.goal) > self.success_radius:
                return xy

    @property
    def d_max(self) -> int:
        return self.layout.d_max

    @property
    def state_scale(self) -> float:
        return self.layout.cell_size

    def agent_state(self) -> tuple:
        return tuple(float(v) for v in self.position)

    def goal_state(self) -> tuple:
        return tuple(float(v) for v in self.goal)

    def place(self, state) -> None:
        """Put the agent at ``state`` = (x, y), at rest, mid-episode."""
        self._set_xy(np.asarray(state, float))

    def valid_start(self, state) -> bool:
        xy = np.asarray(state, float)
        return self.layout.is_free(xy) and np.linalg.norm(xy - self.goal) > self.success_radius

    def state_distance(self, state) -> float:
        return float(self.layout.distance[self.layout.xy_cell(np.asarray(state, float))])


class MujocoMaze(StartStates, gym.Env):
    """Point or directional point in a maze; flat observation, sparse reward."""

    metadata = {"render_modes": ["rgb_array"]}
    start_margin = 0.15

    def __init__(self, agent: str = "point", layout=G_MAZE, cell_size: float = 1.0,
                 frame_skip: int = 5, max_steps: int = 300, mass: float = 1.0,
                 damping: float = 5.0, push_gear: float = 15.0, turn_gear: float = 2.0,
                 turn_damping: float = 0.25, success_radius: float = 0.45,
                 start_noise: float = 0.1, timestep: float = 0.01, render_mode=None):
        self.agent = agent
        self.layout = Layout(layout, cell_size)
        self.frame_skip = int(frame_skip)
        self.max_steps = int(max_steps)
        self.success_radius = float(success_radius) * self.layout.cell_size
        self.start_noise = float(start_noise)
        self.render_mode = render_mode
        self.model = build_model(
            agent_xml(agent, mass, damping, push_gear, turn_gear, turn_damping, timestep),
            self.layout)
        self.data = mujoco.MjData(self.model)
        self.goal = self.layout.goal_xy
        self.directional = agent == "directional"
        n_obs = 9 if self.directional else 6
        self.observation_space = spaces.Box(-np.inf, np.inf, (n_obs,), np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)
        self._task: dict = {"start_distance": float(self.layout.d_max)}
        self.steps = 0

    # -- task: set_task and the uniform starts come from StartStates -----------------
    def _draw_start(self) -> np.ndarray:
        if "start_pos" in self._task:
            return np.asarray(self._task["start_pos"], float)
        d = float(self._task.get("start_distance", self.layout.d_max))
        xy = self.layout.point_at_distance(d)
        noise = self.np_random.uniform(-1, 1, 2) * self.start_noise * self.layout.cell_size
        return xy + noise

    # -- dynamics ---------------------------------------------------------------------
    def _obs(self) -> np.ndarray:
        q, v = self.data.qpos, self.data.qvel
        xy = q[:2]
        rel = (self.goal - xy) / self.layout.cell_size
        if self.directional:
            h = q[2]
            return np.array([xy[0], xy[1], v[0], v[1], np.sin(h), np.cos(h), v[2],
                             rel[0], rel[1]], np.float32)
        return np.array([xy[0], xy[1], v[0], v[1], rel[0], rel[1]], np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        xy = self._draw_start()
        self.data.qpos[:2] = xy
        if self.directional:
            self.data.qpos[2] = self.np_random.uniform(-np.pi, np.pi)
        mujoco.mj_forward(self.model, self.data)
        self.steps = 0
        return self._obs(), {"start": xy.copy()}

    def step(self, action):
        a = np.asarray(action, dtype=float)
        if a.shape != (2,) or not np.isfinite(a).all():
            raise ValueError(f"action must be 2 finite numbers, got {action!r}")
        self.data.ctrl[:] = np.clip(a, -1.0, 1.0)
        mujoco.mj_step(self.model, self.data, nstep=self.frame_skip)
        self.steps += 1
        dist = float(np.hypot(*(self.data.qpos[:2] - self.goal)))
        success = dist <= self.success_radius
        truncated = not success and self.steps >= self.max_steps
        return self._obs(), float(success), success, truncated, {"is_success": success,
                                                                  "distance": dist}

    @property
    def position(self) -> np.ndarray:
        return self.data.qpos[:2].copy()

    def _set_xy(self, xy) -> None:
        self.data.qpos[:2] = xy
        self.data.qvel[:] = 0.0
        mujoco.mj_forward(self.model, self.data)

    @property
    def heading(self) -> float:
        return float(self.data.qpos[2]) if self.directional else 0.0

    def render(self):
        if not hasattr(self, "_renderer"):
            self._renderer = mujoco.Renderer(self.model, 240, 240)
        self._renderer.update_scene(self.data)
        return self._renderer.render()


def evaluate_maze(make_env, policy, episodes: int = 30, seed: int = 0, key=None) -> dict:
    """Success rate from starts drawn uniformly over the free space (as in RCG), of the
    maze env ``make_env()`` builds (``key``: :func:`envs._task.play`'s)."""
    rng = np.random.default_rng(seed)
    maze = eval_envs(make_env, key, 1)[0].unwrapped
    starts = [{"start_pos": tuple(maze.sample_uniform_start(rng))} for _ in range(episodes)]
    runs = play(make_env, policy, range(seed, seed + episodes), starts, key=key)
    successes = [float(r["success"]) for r in runs]
    return {"metric": float(np.mean(successes)), "success": float(np.mean(successes)),
            "episodes": episodes}


def evaluate(policy, episodes: int = 30, seed: int = 0, **env_kwargs) -> dict:
    return evaluate_maze(lambda: MujocoMaze(**env_kwargs), policy, episodes, seed,
                         pool_key("maze", **env_kwargs))
