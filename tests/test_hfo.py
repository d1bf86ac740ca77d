import math

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import envs
from envs._task import rollout
from envs import hfo
from envs.hfo import (BALL, GO_TO_BALL, HFO, MOVE, PLAYER, SHOOT, Body)
from envs.hfo_real import server_args


def scene(ball=(30.0, 0.0), vel=(0.0, 0.0), attackers=((10.0, 10.0), (10.0, -10.0)),
          goalie=(52.5, 0.0), defender=(45.0, 25.0)):
    env = HFO(noise=False)
    env.reset(seed=0)
    env.ball.x, env.ball.y = ball
    env.ball.vx, env.ball.vy = vel
    for a, (x, y) in zip(env.attackers, attackers):
        a.x, a.y, a.vx, a.vy = x, y, 0.0, 0.0
    env.goalie.x, env.goalie.y = goalie
    env.defender.x, env.defender.y = defender
    env.controlled = env._closest_attacker()
    return env


def test_goal():
    env = scene(ball=(52.0, 0.0), vel=(1.5, 0.0), goalie=(52.5, 20.0))
    env.goalie.x, env.goalie.y = 52.0, 20.0
    _, r, done, _, info = env.step(MOVE)
    assert done and info["status"] == "GOAL" and r == 1.0 and info["is_success"]


def test_ball_over_the_halfway_line_is_out_of_bounds():
    env = scene(ball=(0.5, 0.0), vel=(-1.0, 0.0), attackers=((20, 10), (20, -10)))
    _, r, done, _, info = env.step(MOVE)
    assert done and info["status"] == "OUT_OF_BOUNDS" and r == -1.0


def test_wide_of_the_post_is_out_of_bounds_not_goal():
    env = scene(ball=(52.0, 10.0), vel=(1.5, 0.0))
    _, _, done, _, info = env.step(MOVE)
    assert done and info["status"] == "OUT_OF_BOUNDS"


def test_goalie_captures_at_once():
    env = scene(ball=(50.0, 0.0), goalie=(50.5, 0.0))
    _, r, done, _, info = env.step(MOVE)
    assert done and info["status"] == "CAPTURED_BY_DEFENSE" and r == -1.0


def test_defender_captures_after_two_cycles():
    env = scene(ball=(30.0, 0.0), defender=(30.5, 0.0), attackers=((10, 10), (10, -10)))
    env._defend = lambda: None  # hold the defender still beside the ball
    _, _, done, _, info = env.step(MOVE)
    assert not done and env.defender_close == 1
    _, _, done, _, info = env.step(MOVE)
    assert done and info["status"] == "CAPTURED_BY_DEFENSE"


def test_untouched_ball_and_cycle_cap():
    env = scene(ball=(30.0, 0.0), attackers=((5, 30), (5, -30)), defender=(45, 30))
    env._move = lambda i: None
    env._defend = lambda: None
    steps, done = 0, False
    while not done:
        _, _, done, _, info = env.step(MOVE)
        steps += 1
    assert info["status"] == "OUT_OF_TIME" and steps == 100
    env = HFO(noise=False, max_cycles=500)
    env.reset(seed=0)
    env.last_touch, env.cycle = 10**6, 499  # touched "recently": only the cap can end it
    env.ball.x, env.ball.y = 30.0, 0.0
    env.goalie.x, env.defender.x, env.defender.y = 52.5, 45.0, 30.0
    env._move = lambda i: None
    env._defend = lambda: None
    _, _, done, _, info = env.step(MOVE)
    assert done and info["status"] == "OUT_OF_TIME" and env.cycle == 500


def test_reset_placement_follows_the_task():
    env = HFO()
    env.set_task({"ball_x": (0.6, 0.8), "ball_y": (-0.2, 0.2), "offense_on_ball": 1})
    xs, ys = [], []
    for k in range(300):
        env.reset(seed=k)
        xs.append(env.ball.x)
        ys.append(env.ball.y)
        a = env.attackers[0]
        assert (a.x, a.y) == pytest.approx((env.ball.x - 0.1, env.ball.y))
        assert 42.0 <= env.defender.x <= 52.5 and abs(env.defender.y) <= 27.2
        assert (env.goalie.x, env.goalie.y) == (52.5, 0.0)
        for p in env.attackers:
            assert 0 < p.x < 52.5 and abs(p.y) < 34
    assert 0.6 * 52.5 <= min(xs) and max(xs) <= 0.8 * 52.5
    assert -0.2 * 34 <= min(ys) and max(ys) <= 0.2 * 34
    assert np.std(xs) > 2.0  # uniform over the range, not a point
    env.set_task({"ball_x": (0.0, 0.2), "ball_y": (-0.8, 0.8), "offense_on_ball": 0})
    far = []
    for k in range(100):
        env.reset(seed=k)
        far.append(min(p.dist(env.ball) for p in env.attackers))
    assert np.mean(far) > 3.0  # nobody starts on the ball


def test_features_length_range_and_meaning():
    env = scene(ball=(40.0, 5.0), attackers=((39.5, 5.0), (30.0, -10.0)),
                goalie=(52.5, 0.0), defender=(45.0, 20.0))
    f = env._features()
    assert f.shape == (24,) and np.all((f >= -1) & (f <= 1)) and not np.isnan(f).any()
    assert f[0] == pytest.approx(2 * 39.5 / 52.5 - 1) and f[1] == pytest.approx(5.0 / 34)
    assert f[3] == pytest.approx(2 * 40 / 52.5 - 1) and f[4] == pytest.approx(5.0 / 34)
    assert f[5] == 1.0  # can kick: 0.5 m from the ball
    gd = math.hypot(52.5 - 39.5, -5.0)
    assert f[6] == pytest.approx(2 * gd / hfo.MAX_DIST - 1)
    assert f[7] == pytest.approx(math.atan2(-5.0, 13.0) / math.pi)
    assert f[13] == pytest.approx(2 * 30 / 52.5 - 1) and f[14] == pytest.approx(-10 / 34)
    assert f[16] == pytest.approx(1.0) and f[17] == pytest.approx(0.0)  # goalie at (52.5, 0)
    nearest = min(math.hypot(13.0, 5.0), math.hypot(5.5, 15.0))
    assert f[9] == pytest.approx(2 * nearest / hfo.MAX_DIST - 1)
    # an opponent in front of the goal narrows the open angle
    open_clear = env._open_angle(env.attackers[0], [])
    open_blocked = env._open_angle(env.attackers[0], [Body(46.0, 2.5, PLAYER)])
    assert open_blocked < open_clear
    env.attackers[0].x = 30.0  # far from the ball: cannot kick
    assert env._features()[5] == -1.0


def test_motion_follows_the_update_equations():
    b = Body(10.0, 0.0, BALL)
    b.push(5.0, 0.0)  # accel clipped to 2.7, speed clipped to 3.0
    assert (b.vx, b.vy) == pytest.approx((2.7, 0.0))
    b.push(2.7, 0.0)
    assert b.vx == pytest.approx(3.0)
    b.move()
    assert b.x == pytest.approx(13.0) and b.vx == pytest.approx(3.0 * 0.94)
    p = Body(0.0, 0.0, PLAYER)
    p.push(100 * 0.006, 0.0)  # a full dash
    p.move()
    assert p.x == pytest.approx(0.6) and p.vx == pytest.approx(0.6 * 0.4)
    for _ in range(20):
        p.push(1.0, 0.0)
        assert math.hypot(p.vx, p.vy) <= 1.05 + 1e-12
        p.move()


def test_shoot_when_kickable_sends_the_ball_goalward():
    env = scene(ball=(40.0, 0.0), attackers=((39.6, 0.0), (20.0, 10.0)), defender=(45, 25))
    env.attackers[0].angle = 0.0
    env.step(SHOOT)
    assert env.ball.vx > 1.0 and env.last_action_ok
    env = scene(ball=(40.0, 0.0), attackers=((30.0, 0.0), (20.0, 10.0)))
    env.step(SHOOT)
    assert not env.last_action_ok  # not kickable: the shot fails


@pytest.mark.parametrize("bad", [5, -1, 2.5, "x"])
def test_bad_actions_raise(bad):
    env = HFO()
    env.reset(seed=0)
    with pytest.raises(ValueError) as e:
        env.step(bad)
    assert str(e.value) == ("action must be one of 0..4 (SHOOT, PASS, DRIBBLE, MOVE, "
                            f"GO_TO_BALL), got {bad!r}")


@pytest.mark.parametrize("c", [0.0, 0.5, 1.0])
def test_check_env_and_no_nan_under_random_play(c):
    env = envs.make("hfo")
    env.set_task(envs.domain_mapping("hfo")(c))
    check_env(env, skip_render_check=True)
    rng = np.random.default_rng(0)
    for k in range(20):
        obs, _ = env.reset(seed=k)
        done = False
        while not done:
            obs, _, done, _, info = env.step(int(rng.integers(5)))
            assert np.isfinite(obs).all() and obs.min() >= -1 and obs.max() <= 1
        assert info["status"] != "IN_GAME"


def test_easy_end_is_easier_than_hard_end():
    def scripted(e):
        return SHOOT if e._kickable(e.attackers[e.controlled]) else GO_TO_BALL
    rates = {}
    for c in (0.0, 1.0):
        env = HFO()
        env.set_task(envs.domain_mapping("hfo")(c))
        rates[c] = sum(rollout(env, lambda obs: scripted(env), k)["success"]
                       for k in range(100)) / 100
    assert rates[0.0] > rates[1.0] + 0.3


def test_real_backend_flags_and_missing_install():
    args = server_args({"ball_x": (0.0, 0.2), "ball_y": (-0.8, 0.8), "offense_on_ball": 1},
                       port=6100, seed=3)
    flags = dict(zip(args[3::2], args[4::2]))
    assert args[:3] == ["--headless", "--fullstate", "--no-logging"]
    assert flags["--ball-x-max"] == "0.2" and flags["--ball-y-min"] == "-0.8"
    assert flags["--offense-on-ball"] == "0" and flags["--port"] == "6100"
    assert flags["--defense-npcs"] == "2" and flags["--frames-per-trial"] == "500"
    off = server_args({"ball_x": (0.6, 0.8), "ball_y": (-0.2, 0.2), "offense_on_ball": 0})
    assert off[off.index("--offense-on-ball") + 1] == "-1"
    try:
        import hfo_py  # noqa: F401
    except ImportError:
        with pytest.raises(RuntimeError, match="hfo_py"):
            envs.make("hfo", backend="real")
