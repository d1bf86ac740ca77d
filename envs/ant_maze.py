"""Ant maze: gymnasium-robotics AntMaze (v5) on the U layout; docs/design.md, "Domains".

The ant (8 actuated joints) starts upright in its default pose at a point on the corridor
at path distance ``start_distance`` (cells, 1 .. 6) from the goal, with no position noise;
``start_pos`` = (x, y) places it exactly. Cells are gymnasium-robotics' 4 m. Success
radius chosen: 1.0 m (gymnasium-robotics' 0.45 m is an eighth of a 4 m cell; rllab's ant
maze counted the goal reached within about 1 m of its centre): reward 1 and the episode
ends. Episode cap 2000 steps. The observation is flattened: ant xy, goal xy, then the
rest of the ant's state (contact forces excluded), 31 numbers.
"""

from __future__ import annotations

import os

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium_robotics.envs.maze.ant_maze_v5 import AntMazeEnv

from envs.maze import U_MAZE, Layout, StartStates


class _Core(AntMazeEnv):
    """gymnasium-robotics' AntMaze with our start, success radius and no noise."""

    def __init__(self, task_owner, maze_map, success_radius, render_mode=None, **kwargs):
        self._owner = task_owner
        self.success_radius = float(success_radius)
        super().__init__(render_mode=render_mode, maze_map=maze_map, reward_type="sparse",
                         continuing_task=False, reset_target=False,
                         include_cfrc_ext_in_observation=False, **kwargs)
        if os.path.exists(self.tmp_xml_file_path):  # the model is loaded; drop the file
            os.remove(self.tmp_xml_file_path)
        self.position_noise_range = 0.0  # an attribute, not a constructor argument

    # MazeEnv.reset / step call these.
    def generate_reset_pos(self) -> np.ndarray:
        return self._owner.start_xy()

    def compute_reward(self, achieved_goal, desired_goal, info):
        return (np.linalg.norm(achieved_goal - desired_goal, axis=-1)
                <= self.success_radius).astype(np.float64)

    def compute_terminated(self, achieved_goal, desired_goal, info) -> bool:
        return bool(np.linalg.norm(achieved_goal - desired_goal) <= self.success_radius)


class AntMaze(StartStates, gym.Env):
    metadata = {"render_modes": ["rgb_array"]}
    start_margin = 0.8

    def __init__(self, layout=U_MAZE, max_steps: int = 2000, success_radius: float = 1.0,
                 render_mode=None, **kwargs):
        self._init = {"layout": layout, "max_steps": max_steps,
                      "success_radius": success_radius, "render_mode": render_mode, **kwargs}
        self.layout = Layout(layout, cell_size=4.0)
        maze_map = [[1 if ch == "1" else ("g" if ch == "g" else 0) for ch in row]
                    for row in self.layout.rows]
        self.core = _Core(self, maze_map, success_radius, render_mode=render_mode, **kwargs)
        self.max_steps = int(max_steps)
        self.success_radius = float(success_radius)
        self.goal = self.layout.goal_xy
        n = self.core.observation_space["observation"].shape[0] + 4
        self.observation_space = spaces.Box(-np.inf, np.inf, (n,), np.float64)
        self.action_space = self.core.action_space
        self.render_mode = render_mode
        self._task: dict = {"start_distance": float(self.layout.d_max)}
        self.steps = 0

    def start_xy(self) -> np.ndarray:
        if "start_pos" in self._task:
            return np.asarray(self._task["start_pos"], float)
        return self.layout.point_at_distance(float(self._task["start_distance"]))

    @staticmethod
    def _flat(d):
        return np.concatenate([d["achieved_goal"], d["desired_goal"], d["observation"]])

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        obs, _ = self.core.reset(seed=seed, options=options)
        self.steps = 0
        return self._flat(obs), {"start": obs["achieved_goal"].copy()}

    def step(self, action):
        a = np.asarray(action, dtype=float)
        if a.shape != self.action_space.shape or not np.isfinite(a).all():
            raise ValueError(f"action must be {self.action_space.shape[0]} finite numbers")
        obs, reward, terminated, _, _ = self.core.step(a)
        self.steps += 1
        truncated = not terminated and self.steps >= self.max_steps
        return self._flat(obs), float(reward), terminated, truncated, {
            "is_success": bool(terminated)}

    @property
    def position(self) -> np.ndarray:
        return self.core.ant_env.data.qpos[:2].copy()

    def _set_xy(self, xy) -> None:
        import mujoco
        ant = self.core.ant_env
        ant.data.qpos[:2] = xy
        ant.data.qvel[:] = 0.0
        mujoco.mj_forward(ant.model, ant.data)

    # -- pickling mid-episode (an exact resume) -------------------------------------
    # gymnasium-robotics' envs pickle through EzPickle, which rebuilds a fresh env from
    # the constructor's arguments and loses the episode: rebuild it the same way, then
    # copy the physics (MjData, warm start included), the goal and the generators back.
    def __getstate__(self) -> dict:
        core, ant = self.core, self.core.ant_env
        return {"init": self._init,
                "own": {k: v for k, v in self.__dict__.items() if k != "core"},
                "data": ant.data, "goal": core.goal, "reset_pos": core.reset_pos,
                "rngs": (core._np_random, ant._np_random)}

    def __setstate__(self, state: dict) -> None:
        import mujoco
        self.__init__(**state["init"])
        self.__dict__.update(state["own"])
        core, ant = self.core, self.core.ant_env
        mujoco.mj_copyData(ant.data, ant.model, state["data"])
        core.goal, core.reset_pos = state["goal"], state["reset_pos"]
        core._np_random, ant._np_random = state["rngs"]

    def render(self):
        return self.core.render()

    def close(self):
        self.core.close()


def evaluate(policy, episodes: int = 10, seed: int = 0, **env_kwargs) -> dict:
    from envs._task import pool_key
    from envs.maze import evaluate_maze
    return evaluate_maze(lambda: AntMaze(**env_kwargs), policy, episodes, seed,
                         pool_key("ant_maze", **env_kwargs))
