import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces

from curriculum.mapping import Interpolate, Mapping
from curriculum.progression import Friction, Linear
from curriculum.wrapper import CurriculumWrapper


class Corridor(gym.Env):
    """Walk right to the end of a corridor whose length is the task parameter."""

    observation_space = spaces.Box(0, 100, (1,), np.float32)
    action_space = spaces.Discrete(2)

    def __init__(self):
        self.length = 1
        self._next = 1

    def set_task(self, params):
        self._next = params["length"]

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.length, self.pos = self._next, 0
        return np.array([self.pos], np.float32), {"length": self.length}

    def step(self, action):
        self.pos += int(action)
        done = self.pos >= self.length
        return np.array([self.pos], np.float32), float(done), done, False, {"is_success": done}


def make(progression):
    return CurriculumWrapper(Corridor(), progression,
                             Mapping({"length": Interpolate(1, 5)}), "return")


def test_task_changes_under_dummy_vec_env_auto_reset():
    from stable_baselines3.common.vec_env import DummyVecEnv
    venv = DummyVecEnv([lambda: make(Linear(t_end=8))])
    venv.reset()
    lengths, records = [], []
    for _ in range(40):
        _, _, dones, infos = venv.step(np.array([1]))
        if dones[0]:
            records.append(infos[0]["curriculum"])
            lengths.append(venv.reset_infos[0]["length"])
    assert lengths == sorted(lengths) and lengths[-1] == 5 and lengths[0] < 5
    # what the wrapper says it applied is what the env ran
    for rec, prev_len in zip(records[1:], lengths[:-1]):
        assert rec["task"]["length"] == prev_len == rec["length"]
    assert all(r["performance"] == 1.0 for r in records)
    assert [r["episode"] for r in records] == list(range(1, len(records) + 1))


def test_friction_updated_each_episode_and_state_round_trip():
    w = make(Friction(interval=2, target_performance=1.0, formulation="speed"))
    _, info = w.reset(seed=0)
    assert info["curriculum"]["complexity"] == 0.0
    done = False
    while not done:
        _, _, done, _, info = w.step(1)
    assert w.progression.speed == pytest.approx(0.5)
    assert info["curriculum"]["performance"] == 1.0 and info["curriculum"]["step"] == 1
    state = w.state_dict()
    w2 = make(Friction(interval=2, target_performance=1.0, formulation="speed"))
    w2.reset(seed=123)  # a fresh worker, seeded differently
    w2.load_state_dict(state)
    assert w2.t == w.t and w2.progression.speed == w.progression.speed
    assert (w2.env.unwrapped.np_random.random() == w.env.unwrapped.np_random.random())
    _, info = w2.reset()
    assert info["curriculum"]["task"]["length"] == 3  # c = 0.5


def test_noise_applied_before_mapping():
    w = CurriculumWrapper(Corridor(), Linear(10), Mapping({"length": Interpolate(1, 5)}),
                          "return", noise=lambda c: 1.0)
    _, info = w.reset()
    assert info["curriculum"]["complexity"] == 0.0
    assert info["curriculum"]["mapped_complexity"] == 1.0 and info["length"] == 5


def test_env_without_set_task_rejected():
    with pytest.raises(ValueError, match=r"CartPoleEnv object at .* has no set_task\(params\); "
                       r"cannot hold a curriculum$"):
        CurriculumWrapper(gym.make("CartPole-v1"), Linear(10), lambda c: {}, "return")
