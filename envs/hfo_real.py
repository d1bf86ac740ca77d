"""Half Field Offense 2v2, ``backend=real``: an adapter to the real HFO (LARG/HFO, on
rcssserver) through its own Python client ``hfo_py``, for users who have HFO built.

The task parameters are server start-up flags (HFO's ``bin/HFO`` script), so a change of
task restarts the server at the next reset. One learning attacker (``--offense-agents
1``) plays beside one scripted attacker and against agent2d's goalie and centre back
(``--offense-npcs 1 --defense-npcs 2``), with full-state features. Nothing here is
exercised without HFO; the flag translation (``server_args``) is tested on its own.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from envs.hfo_task import (DEFAULT_TASK, MAX_CYCLES, N_ACTIONS, N_FEATURES,
                           UNTOUCHED_CYCLES, update_task)

INSTALL_HINT = ("build LARG/HFO (its README: cmake, make, make install; it builds "
                "rcssserver and librcsc) and `pip install .` in its folder for hfo_py, then "
                "pass hfo_binary=<HFO>/bin/HFO or put it on PATH")


def server_args(task: dict, port: int = 6000, seed: int = 0,
                frames_per_trial: int = MAX_CYCLES,
                untouched_time: int = UNTOUCHED_CYCLES) -> list[str]:
    """HFO's command-line flags for a task of the builtin backend's form."""
    (x_min, x_max), (y_min, y_max) = task["ball_x"], task["ball_y"]
    return ["--headless", "--fullstate", "--no-logging",
            "--offense-agents", "1", "--offense-npcs", "1", "--defense-npcs", "2",
            "--frames-per-trial", str(frames_per_trial), "--untouched-time", str(untouched_time),
            # HFO: 0 gives the ball to a random attacker, -1 to nobody
            "--offense-on-ball", "0" if int(task["offense_on_ball"]) else "-1",
            "--ball-x-min", f"{x_min:g}", "--ball-x-max", f"{x_max:g}",
            "--ball-y-min", f"{y_min:g}", "--ball-y-max", f"{y_max:g}",
            "--port", str(port), "--seed", str(seed)]


class RealHFO(gym.Env):
    def __init__(self, hfo_binary: str | None = None, port: int = 6000, seed: int = 0,
                 connect_wait: float = 5.0):
        try:
            import hfo_py
        except ImportError:
            raise RuntimeError(f"hfo.backend=real needs hfo_py, which is not installed: "
                               f"{INSTALL_HINT}") from None
        self.hfo_py = hfo_py
        self.binary = hfo_binary or shutil.which("HFO")
        if not self.binary or not os.path.exists(self.binary):
            raise RuntimeError(f"hfo.backend=real cannot find the HFO server script: {INSTALL_HINT}")
        self._task = dict(DEFAULT_TASK)  # the builtin backend's parameters and checks
        self.port, self.seed_, self.connect_wait = int(port), int(seed), float(connect_wait)
        self.observation_space = spaces.Box(-2.0, 1.0, (N_FEATURES,), np.float32)
        self.action_space = spaces.Discrete(N_ACTIONS)
        self._server = None
        self._client = None
        self._running_task = None
        self._actions = [hfo_py.SHOOT, hfo_py.PASS, hfo_py.DRIBBLE, hfo_py.MOVE, hfo_py.GO_TO_BALL]
        self._status = {hfo_py.GOAL: "GOAL", hfo_py.CAPTURED_BY_DEFENSE: "CAPTURED_BY_DEFENSE",
                        hfo_py.OUT_OF_BOUNDS: "OUT_OF_BOUNDS", hfo_py.OUT_OF_TIME: "OUT_OF_TIME",
                        hfo_py.SERVER_DOWN: "SERVER_DOWN"}

    def set_task(self, params: dict) -> None:
        self._task = update_task(self._task, params)

    def _start(self, task):
        self.close()
        args = [self.binary, *server_args(task, self.port, self.seed_)]
        self._server = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(self.connect_wait)
        self._client = self.hfo_py.HFOEnvironment()
        self._client.connectToServer(self.hfo_py.HIGH_LEVEL_FEATURE_SET, "", self.port,
                                     "localhost", "base_left", False)
        self._running_task = dict(task)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        task = self._task
        if self._client is None or task != self._running_task:
            self._start(task)
        return np.asarray(self._client.getState(), np.float32), {"status": "IN_GAME"}

    def step(self, action):
        a = int(action)
        if not 0 <= a < 5:
            raise ValueError(f"action must be one of 0..4, got {action!r}")
        if self._actions[a] == self.hfo_py.PASS:
            self._client.act(self._actions[a], self._client.getState()[15])  # teammate unum
        else:
            self._client.act(self._actions[a])
        status = self._client.step()
        done = status != self.hfo_py.IN_GAME
        name = self._status.get(status, "IN_GAME")
        if name == "SERVER_DOWN":
            raise RuntimeError("the HFO server went down")
        reward = (1.0 if name == "GOAL" else -1.0) if done else 0.0
        return (np.asarray(self._client.getState(), np.float32), reward, done, False,
                {"status": name, "is_success": name == "GOAL"})

    def close(self):
        if self._client is not None:
            try:
                self._client.act(self.hfo_py.QUIT)
                self._client.step()
            except Exception:  # the server may be gone already
                pass
            self._client = None
        if self._server is not None:
            self._server.terminate()
            try:
                self._server.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._server.kill()
            self._server = None
