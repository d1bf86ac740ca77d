import numpy as np
import pytest

import envs
from envs.maze import G_MAZE, Layout, MujocoMaze
from envs.scripted import CorridorFollower, run_episode

MAZES = ["point_maze", "directional_point_maze"]


def test_g_maze_corridor_is_16_cells_and_u_maze_6():
    assert Layout(G_MAZE, 1.0).d_max == 16
    assert envs.make("ant_maze").layout.d_max == 6


@pytest.mark.parametrize("name", MAZES)
def test_scripted_controller_reaches_goal_from_target_start_in_half_the_cap(name):
    env = envs.make(name)
    env.set_task(envs.domain_mapping(name)(1.0))
    for seed in range(3):
        success, steps = run_episode(env, CorridorFollower(env), seed)
        assert success and steps <= env.max_steps // 2, (success, steps)


@pytest.mark.parametrize("name", MAZES)
def test_random_actions_do_not_solve_the_target(name):
    """The difficulty half of the physics choice (docs/design.md, "Domains"): random pushes diffuse, they do not travel."""
    env = envs.make(name)
    env.set_task({"start_distance": env.layout.d_max})
    rng = np.random.default_rng(0)
    wins = [run_episode(env, lambda o: rng.uniform(-1, 1, 2), s)[0] for s in range(20)]
    assert sum(wins) == 0


@pytest.mark.parametrize("name", MAZES)
@pytest.mark.parametrize("c", [0.0, 0.5, 1.0])
def test_start_placed_on_corridor_at_mapped_distance(name, c):
    env = envs.make(name)
    task = envs.domain_mapping(name)(c)
    env.set_task(task)
    lay = env.layout
    for seed in range(10):
        _, info = env.reset(seed=seed)
        start = info["start"]
        cell = lay.xy_cell(start)
        assert lay.free[cell]
        assert abs(lay.distance[cell] - task["start_distance"]) <= 1.0
        assert np.linalg.norm(start - env.goal) > env.success_radius  # never in the goal


@pytest.mark.parametrize("name", MAZES)
def test_start_pos_and_reward_one_at_goal(name):
    env = envs.make(name)
    goal = env.goal
    env.set_task({"start_pos": (goal[0] - 1.0, goal[1])})  # one cell left of the goal
    obs, info = env.reset(seed=0)
    assert np.allclose(info["start"], (goal[0] - 1.0, goal[1]))
    assert np.allclose(obs[:2], info["start"], atol=1e-6)
    success, steps = run_episode(env, CorridorFollower(env), seed=0)
    assert success and steps < 30
    # the last transition carries reward 1 and ends the episode
    env.reset(seed=0)
    total, done = 0.0, False
    while not done:
        _, r, term, trunc, _ = env.step(CorridorFollower(env)())
        total, done = total + r, term or trunc
    assert term and total == 1.0


def test_directional_point_moves_along_its_heading():
    env = MujocoMaze(agent="directional")
    env.set_task({"start_pos": tuple(env.layout.cell_xy((5, 3)))})  # the long bottom corridor
    for heading in (0.0, np.pi):
        env.reset(seed=0)
        env.data.qpos[2] = heading
        p0 = env.position
        for _ in range(5):
            env.step([1.0, 0.0])
        d = env.position - p0
        assert np.linalg.norm(d) > 0.3
        assert np.dot(d / np.linalg.norm(d), [np.cos(heading), np.sin(heading)]) > 0.99
    env.reset(seed=0)
    h0 = env.heading
    env.step([0.0, 1.0])
    assert env.heading > h0  # the turn actuator turns it


@pytest.mark.parametrize("agent", ["point", "directional"])
def test_full_push_does_not_pass_through_walls(agent):
    env = MujocoMaze(agent=agent)
    lay = env.layout
    centre = lay.cell_xy((5, 3))  # walls above (row 4) and below (row 6)
    env.set_task({"start_pos": tuple(centre)})
    env.reset(seed=0)
    if agent == "directional":
        env.data.qpos[2] = -np.pi / 2  # face the wall below
    for _ in range(300):
        env.step([0.0, -1.0] if agent == "point" else [1.0, 0.0])
        assert lay.free[lay.xy_cell(env.position)]
    wall_face = centre[1] - lay.cell_size / 2
    assert env.position[1] >= wall_face + 0.1 - 0.02  # ball radius, small penetration


@pytest.mark.parametrize("name", MAZES)
def test_evaluation_is_deterministic_and_uses_uniform_starts(name):
    follower = {}

    def policy(obs):
        return CorridorFollower(follower["env"])()

    env = envs.make(name)
    follower["env"] = env
    from envs.maze import evaluate_maze
    a = evaluate_maze(lambda: env, policy, episodes=6, seed=1)
    b = evaluate_maze(lambda: env, policy, episodes=6, seed=1)
    assert a == b and a["metric"] == 1.0
    starts = [env.sample_uniform_start(np.random.default_rng(s)) for s in range(200)]
    cells = {env.layout.xy_cell(x) for x in starts}
    assert cells == set(env.layout.free_cells) - {env.layout.goal_cell}


def test_ant_starts_upright_at_mapped_distance_and_ends_at_goal():
    env = envs.make("ant_maze")
    env.set_task({"start_distance": 1.0})
    obs, info = env.reset(seed=0)
    assert obs.shape == (31,) and np.allclose(obs[2:4], env.goal)
    assert env.layout.distance[env.layout.xy_cell(info["start"])] == 1
    assert env.core.ant_env.data.qpos[2] > 0.5  # upright torso height
    env.set_task({"start_pos": tuple(env.goal + np.array([1.5, 0.0]))})
    env.reset(seed=0)
    env.core.ant_env.data.qpos[0] = env.goal[0] + 0.5  # nudge it into the goal area
    _, r, term, _, info = env.step(np.zeros(8))
    assert term and r == 1.0 and info["is_success"]


def test_ant_gait_reaches_goal_from_target_start_in_half_the_cap():
    from envs.scripted import AntGait
    env = envs.make("ant_maze")
    env.set_task(envs.domain_mapping("ant_maze")(1.0))
    success, steps = run_episode(env, AntGait(env), seed=0)
    assert success and steps <= env.max_steps // 2, (success, steps)


def test_ant_random_actions_do_not_solve_the_target():
    env = envs.make("ant_maze")
    env.set_task({"start_distance": 6.0})
    rng = np.random.default_rng(0)
    assert not any(run_episode(env, lambda o: rng.uniform(-1, 1, 8), s)[0] for s in range(2))
