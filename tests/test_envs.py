import os
import tempfile

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import envs
from envs.gridworld import REWARD, GridWorldMaze
from envs.predator_prey import PredatorPrey

UP, DOWN, LEFT, RIGHT = 0, 1, 2, 3
FAST = ["gridworld", "predator_prey", "point_maze", "directional_point_maze"]


def test_unknown_domain_lists_known():
    with pytest.raises(ValueError, match="gridworld.*point_maze"):
        envs.make("mountain_car")


@pytest.mark.parametrize("name", FAST + ["ant_maze"])
@pytest.mark.parametrize("c", [0.0, 0.5, 1.0])
def test_check_env_at_each_complexity(name, c):
    env = envs.make(name)
    env.set_task(envs.domain_mapping(name)(c))
    check_env(env, skip_render_check=True)


@pytest.mark.parametrize("name", FAST + ["ant_maze"])
def test_set_task_rejects_bad_params(name):
    env = envs.make(name)
    key = next(iter(envs.domain_mapping(name)(0.0)))
    with pytest.raises(ValueError, match="unknown task parameter"):
        env.set_task({"difficulty": 1})
    with pytest.raises(ValueError, match=key):
        env.set_task({key: 1e9})


@pytest.mark.parametrize("name", FAST)
def test_seeded_resets_reproduce(name):
    a, b = envs.make(name), envs.make(name)
    for env in (a, b):
        env.set_task(envs.domain_mapping(name)(0.5))
    oa, ob = a.reset(seed=3)[0], b.reset(seed=3)[0]
    assert np.array_equal(oa, ob)
    rng = np.random.default_rng(0)
    for _ in range(20):
        act = a.action_space.sample() if name in ("gridworld", "predator_prey") else rng.uniform(-1, 1, 2)
        assert np.array_equal(a.step(act)[0], b.step(act)[0])


def test_no_temporary_xml_left_behind():
    before = {f for f in os.listdir(tempfile.gettempdir()) if f.endswith(".xml")}
    for name in ("point_maze", "directional_point_maze", "ant_maze"):
        envs.make(name).close()
    after = {f for f in os.listdir(tempfile.gettempdir()) if f.endswith(".xml")}
    assert after <= before


# -- grid world ---------------------------------------------------------------------

def _walk(env, start, moves):
    env.set_task({"start_cell": start})
    env.reset(seed=0)
    out = []
    for m in moves:
        _, r, term, trunc, info = env.step(m)
        out.append((r, term, trunc, info["is_success"]))
    return out


def test_gridworld_treasure_pit_fire_and_adjacent():
    env = GridWorldMaze()
    # (row, col) 0-based, row 0 the paper's y = 8. Treasure (0,0); pit (0,2); fire (3,0).
    assert _walk(env, (0, 1), [LEFT]) == [(REWARD["treasure"], True, False, True)]
    assert _walk(env, (0, 1), [RIGHT]) == [(REWARD["pit"], True, False, False)]
    # (4,0) -> up into the fire at (3,0), then up out of it to (2,0)? (2,0) is a pit;
    # go (4,1) -> left (4,0) is next to the fire, -250.
    assert _walk(env, (4, 1), [LEFT])[0][0] == REWARD["near_fire"]
    walk = _walk(env, (4, 0), [UP, RIGHT])
    assert walk[0][0] == REWARD["fire"] and walk[1][0] == REWARD["near_fire"]  # leaving fire
    assert _walk(env, (7, 6), [LEFT])[0] == (REWARD["step"], False, False, False)
    # a blocked move leaves the agent in place and costs a step
    assert _walk(env, (7, 7), [DOWN])[0][0] == REWARD["step"] and env.pos == (7, 7)


def test_gridworld_safe_shortest_path_returns_187_and_cap_is_50():
    env = GridWorldMaze()
    assert env.d_max == 14
    # a 14-move path that avoids pits, fires and the cells next to fires
    path = [LEFT, UP, LEFT, UP, LEFT, UP, UP, UP, UP, LEFT, LEFT, LEFT, UP, LEFT]
    out = _walk(env, env.target_start, path)
    rewards = [r for r, *_ in out]
    assert rewards[:-1] == [REWARD["step"]] * 13 and out[-1] == (200.0, True, False, True)
    assert sum(rewards) == 187.0
    out = _walk(env, env.target_start, [DOWN] * 50)
    assert [t for *_, t, _ in out].index(True) == 49 and sum(r for r, *_ in out) == -50


@pytest.mark.parametrize("c", [0.0, 0.5, 1.0])
def test_gridworld_start_distance_follows_mapping(c):
    env = GridWorldMaze()
    env.set_task(envs.domain_mapping("gridworld")(c))
    want = 1 + c * (env.d_max - 1)
    for seed in range(30):
        _, info = env.reset(seed=seed)
        assert abs(info["start_distance"] - want) <= 1.0
        assert env.grid[env.pos] in ".S" and not env.near_fire[env.pos]
    if c == 1.0:
        assert env.pos == env.target_start


def test_gridworld_layout_is_data():
    env = GridWorldMaze(layout=("T..", "...", "..S"), max_steps=10)
    assert env.d_max == 4 and env.observation_space.shape == (9,)


def test_gridworld_evaluation_from_designated_start():
    res = envs.evaluate("gridworld", lambda obs: LEFT, episodes=1)
    # from (7,7) left 6 times to (7,1), which is a pit
    assert res["metric"] == res["success"] == 0.0 and res["return"] < -2000


# -- predator-prey ------------------------------------------------------------------

def _pp(food_share=0.02, freeze=3, **kw):
    env = PredatorPrey(**kw)
    env.set_task({"food_share": food_share, "freeze": freeze})
    env.reset(seed=0)
    return env


def test_predator_prey_food_eaten_and_respawned():
    env = _pp()
    env.agent[:] = (5, 5)
    env.predator[:] = (0, 0)
    env.food[:] = False
    env.food[5, 6] = True
    _, r, *_ = env.step(RIGHT)
    assert r == 9.0 and env.health == 109.0
    assert env.food.sum() == 1 and not env.food[5, 6]


def test_predator_prey_catch_freeze_and_death():
    env = _pp(freeze=3)
    env.food[:] = False
    env.food[10, 10] = True
    env.agent[:] = (0, 0)
    env.predator[:] = (0, 2)
    _, r, term, _, info = env.step(LEFT)  # agent stays at (0,0), predator to (0,1)
    assert not info["caught"] and r == -1
    env.health = 150.0
    _, r, term, _, info = env.step(LEFT)  # predator steps onto the agent: attack
    assert info["caught"] and r == -101 and env.frozen == 3 and not term
    for _ in range(3):  # frozen: it does not move nor attack
        pos = env.predator.copy()
        _, r, *_ = env.step(LEFT)
        assert np.array_equal(env.predator, pos) and r == -1
    _, r, term, _, info = env.step(LEFT)  # unfrozen, on the agent: attacks again
    assert info["caught"] and term and env.health <= 0


def test_predator_prey_health_end_and_step_cap():
    env = _pp(food_share=0.02)
    env.predator[:] = env.agent  # sit the predator on the agent, freeze it forever
    env.frozen = 10**6
    env.food[:] = False
    steps, done = 0, False
    while not done:
        _, _, term, trunc, _ = env.step(UP)
        steps, done = steps + 1, term or trunc
    assert term and steps == 100
    env = _pp(max_steps=1000)
    env.health, env.frozen = 1e9, 10**6
    n, done = 0, False
    while not done:
        _, _, term, trunc, _ = env.step(UP)
        n, done = n + 1, term or trunc
    assert trunc and not term and n == 1000


def test_predator_prey_task_sets_food_and_freeze():
    env = PredatorPrey()
    env.set_task({"food_share": 0.3, "freeze": 20})
    _, info = env.reset(seed=1)
    assert info["n_food"] == 36 and env.food.sum() == 36 and env.freeze == 20
    obs = env._obs()
    assert obs.shape == (3, 11, 11) and obs[0].sum() == 1 and obs[1].sum() == 1


@pytest.mark.parametrize("domain", ["predator_prey", "hfo"])
def test_an_envs_own_task_is_its_mappings_target(domain):
    """The env starts on its target task, the one its config maps c = 1 to: the two
    stay one task (the env's default is the domain's fact, the YAML its mapping)."""
    env = envs.make(domain).unwrapped
    target = {k: list(v) if isinstance(v, (tuple, list)) else v
              for k, v in envs.domain_mapping(domain)(1.0).items()}
    own = {k: list(v) if isinstance(v, (tuple, list)) else v for k, v in env._task.items()}
    assert own == target


def test_predator_prey_is_solvable_and_a_random_policy_dies_fast():
    from envs._task import rollout
    from envs.scripted import FleeAndForage
    env = PredatorPrey()  # its own task: the target
    scripted = [rollout(env, FleeAndForage(), seed=k)["length"] for k in range(10)]
    assert np.mean(scripted) >= 500
    rng = np.random.default_rng(0)
    random = [rollout(env, lambda obs: int(rng.integers(4)), seed=k)["length"]
              for k in range(50)]
    assert np.mean(random) < 50


def _batched(policy, calls: list):
    """``policy`` (one observation -> one action) as a batch policy that records the
    size of each batch it gets."""
    def act(batch):
        calls.append(len(batch))
        return [policy(obs) for obs in batch]
    return envs.BatchPolicy(act)


@pytest.mark.parametrize("domain, policy", [
    ("gridworld", lambda obs: int(np.argmax(obs[:4]))),
    ("predator_prey", None),  # the scripted policy
    ("point_maze", lambda obs: np.tanh(-obs[:2] + obs[2:4])),
    ("hfo", lambda obs: int(np.argmax(obs[:5]))),
])
def test_batched_evaluation_plays_the_same_episodes(domain, policy):
    """Side by side, one call per step, every episode keeps its seed and start: a policy
    that depends on the observation alone plays exactly the episodes it plays one after
    another; the batch shrinks as episodes end."""
    from envs.scripted import FleeAndForage
    policy = policy or FleeAndForage()
    episodes = 4 if domain == "predator_prey" else 6
    sequential = envs.evaluate(domain, policy, episodes, seed=3)
    calls: list = []
    batched = envs.evaluate(domain, _batched(policy, calls), episodes, seed=3)
    assert batched == sequential
    assert calls[0] == episodes and calls == sorted(calls, reverse=True)
    again = envs.evaluate(domain, _batched(policy, []), episodes, seed=3)  # kept envs
    assert again == sequential


def test_play_keeps_its_envs_per_key_and_checks_its_tasks():
    from envs._task import play
    built = []

    def make():
        built.append(GridWorldMaze())
        return built[-1]
    policy = envs.BatchPolicy(lambda batch: [LEFT] * len(batch))
    play(make, policy, [0, 1, 2], key=("test", "pool"))
    play(make, policy, [5, 6], key=("test", "pool"))
    assert len(built) == 3
    play(make, policy, [0, 1], at_once=1)  # no key: a new env for each, one at a time
    assert len(built) == 5
    with pytest.raises(ValueError, match="3 seeds but 2 tasks"):
        play(make, policy, [0, 1, 2], [None, None])
