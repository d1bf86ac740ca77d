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


MAPPING = Mapping({"length": Interpolate(1.0, 20.0)})


def test_a_progression_driving_another_wrapper_is_refused_naming_the_helpers():
    """SB3's make_vec_env with one progression in wrapper_kwargs hands every worker the
    same object: refused, so the per-worker progressions never collapse silently."""
    from stable_baselines3.common.env_util import make_vec_env
    shared = Friction(5, 10.0, 0.0)
    with pytest.raises(ValueError, match="already drives another CurriculumWrapper.*"
                                         "worker_progressions"):
        make_vec_env(Corridor, n_envs=2, wrapper_class=CurriculumWrapper,
                     wrapper_kwargs={"progression": shared, "mapping": MAPPING,
                                     "performance": "return"})
    CurriculumWrapper(Corridor(), Friction(5, 10.0, 0.0), MAPPING, "return")  # its own: fine


@pytest.mark.parametrize("vec", ["dummy", "subproc"])
def test_env_fns_give_each_worker_its_own_spread_and_seeded_progression(vec):
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv
    from curriculum import env_fns, worker_progressions
    progs = worker_progressions("friction", 4, seed=3, min_interval=5, target_performance=10.0)
    assert [p.interval for p in progs] == sorted({p.interval for p in progs}) and progs[0].interval == 5
    venv = (DummyVecEnv if vec == "dummy" else SubprocVecEnv)(env_fns(Corridor, progs, MAPPING, "return"))
    try:
        venv.reset()
        held = venv.get_attr("progression")
        assert [p.interval for p in held] == [p.interval for p in progs]
        # seeded apart: each worker's own random stream
        assert len({str(p._rng.bit_generator.state["state"]) for p in held}) == 4
        assert venv.get_attr("complexity") == [0.0] * 4   # friction's start
    finally:
        venv.close()
    with pytest.raises(ValueError, match="its own"):
        env_fns(Corridor, [progs[0], progs[0]], MAPPING, "return")
    again = worker_progressions("friction", 4, seed=3, min_interval=5, target_performance=10.0)
    assert [p.complexity(0) for p in again] == [p.complexity(0) for p in
                                               worker_progressions("friction", 4, seed=3,
                                                                   min_interval=5,
                                                                   target_performance=10.0)]
    with pytest.raises(ValueError, match="needs the setting 'min_interval'"):
        worker_progressions("friction", 4, target_performance=10.0)


def test_reading_the_complexity_draws_nothing():
    env = CurriculumWrapper(Corridor(), Friction(5, 10.0, 0.0, seed=0), MAPPING, "return")
    assert env.complexity is None
    env.reset(seed=0)
    state = env.progression.state_dict()
    assert env.complexity == env.complexity and env.progression.state_dict() == state


def test_a_curriculum_saved_beside_the_model_resumes_as_it_was(tmp_path):
    """The library's recipe (docs/usage.md): pickle the wrapper's state_dict next to the
    SB3 model; a wrapper built the same way and given it draws what the first would have
    drawn."""
    import pickle
    first = CurriculumWrapper(Corridor(), Friction(5, 10.0, 0.0, seed=1), MAPPING, "return")
    first.reset(seed=0)
    for _ in range(40):
        if first.step(1)[2]:
            first.reset()
    with open(tmp_path / "curriculum.pkl", "wb") as f:
        pickle.dump(first.state_dict(), f)
    second = CurriculumWrapper(Corridor(), Friction(5, 10.0, 0.0, seed=1), MAPPING, "return")
    with open(tmp_path / "curriculum.pkl", "rb") as f:
        second.load_state_dict(pickle.load(f))
    assert (second.t, second.episodes) == (first.t, first.episodes)
    assert [second.progression.complexity(0) for _ in range(5)] == \
        [first.progression.complexity(0) for _ in range(5)]


def test_the_vector_defaults_are_the_runs_values():
    from omegaconf import OmegaConf
    from curriculum.vector import DEFAULTS
    from tests.conftest import REPO
    for kind, values in DEFAULTS.items():
        conf = OmegaConf.to_container(OmegaConf.load(REPO / f"conf/progression/{kind}.yaml"))
        assert {k: conf[k] for k in values} == values
