"""Prioritized Level Replay's teacher (``curriculum.plr``): conformance with the paper's
replay distribution, its buffer, its state, and its behaviour on a synthetic learner."""

import numpy as np
import pytest
from omegaconf import OmegaConf

from curriculum import PLR, make_progression


def filled(scores, **kw):
    """A teacher whose buffer holds levels 0.1, 0.2, ... with ``scores``."""
    t = PLR(buffer_size=len(scores), min_fill=1, seed=0, **kw)
    for i, s in enumerate(scores):
        t.record(round(0.1 * (i + 1), 1), s)
    return t


def test_rank_weights_are_one_over_rank_to_the_power_one_over_the_temperature():
    t = filled([3.0, 1.0, 2.0], temperature=0.5, staleness=0.0)
    h = np.array([1.0, 1 / 3, 1 / 2]) ** 2          # ranks 1, 3, 2 (starting at 1)
    assert np.allclose(t.replay_weights(), h / h.sum())
    divided = (1 / np.array([1, 3, 2])) / 0.5       # 1 / rank divided by the temperature
    assert not np.allclose(t.replay_weights(), divided / divided.sum())


def test_tied_scores_share_the_weight_in_expectation():
    t = filled([1.0, 1.0, 0.0], temperature=1.0, staleness=0.0)
    mean = np.mean([t.replay_weights() for _ in range(2000)], axis=0)
    assert abs(mean[0] - mean[1]) < 0.02 and mean[2] < mean[0]


def test_staleness_counts_episodes_since_sampled_and_resets_when_sampled():
    t = filled([1.0, 0.0], staleness=1.0, replay_prob=1.0)
    for _ in range(5):
        t.complexity(0)
        t.update(0.0)
    w = t.replay_weights()
    c = t.complexity(0)            # a replay: that level's staleness is 0 again
    i = int(np.flatnonzero(t.levels == c)[0])
    assert t.last_sampled[i] == t.draws
    assert t.replay_weights()[i] < w[i]


def test_unseen_levels_are_never_replayed_and_replays_come_from_the_buffer():
    t = PLR(buffer_size=10, min_fill=3, replay_prob=1.0, seed=1)
    first = [t.complexity(0) for _ in range(3)]      # below min_fill: new levels
    assert len(t.levels) == 0
    for c in first[:2]:
        t.record(c, 1.0)
    assert len(t.levels) == 2 and t.complexity(0) not in t.levels   # still below min_fill
    t.record(0.5, 0.1)
    assert all(t.complexity(0) in t.levels for _ in range(50))


def test_a_replayed_level_is_rescored_and_a_full_buffer_drops_its_lowest():
    t = filled([1.0, 2.0])
    t.record(0.1, 5.0)                 # replayed: its score replaced (alpha = 1)
    assert list(t.scores) == [5.0, 2.0]
    t.record(0.9, 3.0)                 # full: replaces the lowest (0.2's 2.0)
    assert sorted(t.levels) == [0.1, 0.9]
    t.record(0.7, 1.0)                 # below every score: dropped
    assert sorted(t.levels) == [0.1, 0.9]


@pytest.mark.parametrize("band", [(0.0, 0.2), (0.4, 0.6), (0.8, 1.0)])
def test_a_synthetic_learner_gets_its_high_advantage_band_replayed(band):
    t = PLR(buffer_size=200, min_fill=50, seed=3)
    lo, hi = band
    replayed = []
    for _ in range(2000):
        n = len(t.levels)
        c = t.complexity(0)
        t.update(0.0)
        if n >= t.min_fill and c in t.levels:
            replayed.append(c)
        t.record(c, 1.0 if lo <= c <= hi else 0.05)
    last = np.array(replayed[-500:])
    assert len(last) == 500 and np.mean((last >= lo) & (last <= hi)) > 0.4


def test_equal_scores_replay_levels_over_the_whole_range():
    t = PLR(buffer_size=200, min_fill=50, seed=4)
    replayed = []
    for _ in range(2000):
        c = t.complexity(0)
        t.update(0.0)
        if c in t.levels:
            replayed.append(c)
        t.record(c, 1.0)
    counts = np.histogram(replayed, bins=5, range=(0, 1))[0]
    assert counts.min() > 0.1 * len(replayed)


def test_its_state_continues_the_same_draws():
    t = filled([1.0, 2.0, 0.5], replay_prob=0.7)
    [t.complexity(0) for _ in range(7)]
    u = PLR(buffer_size=3, min_fill=1, replay_prob=0.7, seed=99)
    u.load_state_dict(t.state_dict())
    assert [t.complexity(0) for _ in range(20)] == [u.complexity(0) for _ in range(20)]


@pytest.mark.parametrize("kwargs, name", [
    ({"buffer_size": 0}, "buffer_size"), ({"min_fill": 0}, "min_fill"),
    ({"buffer_size": 10, "min_fill": 20}, "min_fill"), ({"replay_prob": 1.5}, "replay_prob"),
    ({"staleness": -0.1}, "staleness"), ({"temperature": 0}, "temperature"),
    ({"score": "value"}, "score"),
])
def test_bad_arguments_name_themselves(kwargs, name):
    with pytest.raises(ValueError, match=name):
        PLR(**kwargs)


def test_it_is_a_registered_progression():
    t = make_progression("plr", seed=0)
    assert isinstance(t, PLR) and 0.0 <= t.complexity(0) <= 1.0


def test_a_cut_episode_is_scored_once_with_its_parts_merged_by_steps():
    from runner.scoring import EpisodeScorer
    s = EpisodeScorer(1, "positive_value_loss")
    starts = np.array([[1], [0], [0], [1]])           # an episode of 3 steps, then one begins
    s.finished(0, 0.3)
    assert s.rollout(np.array([[1.0], [-1.0], [2.0], [4.0]]), starts)[0] == [(0, 0.3, 1.0)]
    s.finished(0, 0.7)                                 # the second ends in the next rollout
    out, _ = s.rollout(np.array([[2.0], [-3.0]]), np.array([[0], [1]]))
    assert out == [(0, 0.7, 3.0)]                      # (4 + 2) / 2 steps: merged, once
    l1 = EpisodeScorer(1, "l1_value_loss")
    l1.finished(0, 0.5)
    assert l1.rollout(np.array([[1.0], [-3.0], [0.0]]), np.array([[1], [0], [1]]))[0] == [
        (0, 0.5, 2.0)]


def test_a_plr_run_scores_its_episodes_and_logs_its_buffer(compose_cfg, tmp_path):
    import pandas as pd

    from runner.run import run
    cfg = compose_cfg("domain=gridworld", "method=plr", "budget=smoke", "total_steps=8192",
                      "progression.min_fill=5", "progression.buffer_size=20")
    run(cfg, tmp_path / "r", quiet=True)
    log = pd.read_csv(tmp_path / "r" / "teacher.csv")
    assert log.levels.iloc[-1] > 5 and log.replayed_share.iloc[-1] > 0
    cur = pd.read_csv(tmp_path / "r" / "curriculum.csv")
    assert cur.complexity.duplicated().any()            # replayed levels recur


def test_robust_keeps_the_steps_of_replayed_episodes_across_rollouts():
    from runner.scoring import EpisodeScorer
    s = EpisodeScorer(2, "positive_value_loss")
    s.drawn(0, [False, True])            # worker 0: a new level, then a replay
    s.drawn(1, [True])
    s.finished(0, 0.1)                   # worker 0's first episode ends at step 1
    zeros = np.zeros((3, 2))
    _, keep = s.rollout(zeros, np.array([[1, 1], [0, 0], [1, 0]]))
    assert keep.tolist() == [[False, True], [False, True], [True, True]]
    s.drawn(0, [False])                  # the next episode, begun in the next rollout
    s.finished(0, 0.2)
    _, keep = s.rollout(np.zeros((2, 2)), np.array([[0, 0], [1, 0]]))
    assert keep.tolist() == [[True, True], [False, True]]


def test_left_out_samples_change_no_gradient():
    """Two buffers alike on the kept samples and different elsewhere train a PPO to the
    same weights: the left-out samples reach no loss."""
    import gymnasium as gym
    import torch
    from stable_baselines3 import PPO

    from runner.robust import MaskedRolloutBuffer

    def trained(garbage: float):
        torch.manual_seed(0)
        np.random.seed(0)
        model = PPO("MlpPolicy", gym.make("CartPole-v1"), n_steps=32, batch_size=8,
                    n_epochs=2, device="cpu", rollout_buffer_class=MaskedRolloutBuffer, seed=0)
        model.learn(32)                   # fills the buffer (and updates once)
        buf = model.rollout_buffer
        rng = np.random.default_rng(1)
        buf.generator_ready = False
        buf.observations = rng.normal(size=(32, 1, 4)).astype(np.float32)
        buf.actions = rng.integers(0, 2, (32, 1, 1)).astype(np.float32)
        for name in ("values", "log_probs", "advantages", "returns"):
            setattr(buf, name, rng.normal(size=(32, 1)).astype(np.float32))
        keep = np.arange(32)[:, None] % 3 == 0
        buf.observations[~keep[:, 0]] = garbage   # what the mask leaves out
        buf.advantages[~keep] = garbage
        buf.keep = keep
        model.train()
        return torch.cat([p.detach().flatten() for p in model.policy.parameters()])

    assert torch.equal(trained(0.0), trained(50.0))


def test_a_robust_plr_run_trains(compose_cfg, tmp_path):
    from runner.run import run
    cfg = compose_cfg("domain=gridworld", "method=plr", "budget=smoke", "total_steps=8192",
                      "progression.min_fill=5", "progression.buffer_size=20",
                      "progression.robust=true")
    assert run(cfg, tmp_path / "r", quiet=True) >= 0


def test_each_domains_buffer_is_the_rule_on_uniforms_archived_runs(compose_cfg):
    """``conf/domain/*.yaml``'s ``plr`` blocks are what ``scripts/plr_buffer.py`` prints, and
    each method reads its own: ``plr`` a worker's buffer, ``plr_shared`` the run's."""
    import envs
    from scripts.plr_buffer import blocks
    for d in envs.BUILT_IN:
        block = OmegaConf.to_container(envs.domain_config(d).plr)
        assert block == blocks(d), d
    for method, kind in (("plr", "worker"), ("plr_shared", "shared")):
        cfg = compose_cfg("domain=point_maze", f"method={method}")
        want = envs.domain_config("point_maze").plr[kind]
        assert (cfg.progression.buffer_size, cfg.progression.min_fill) == (
            want.buffer_size, want.min_fill), method
        assert cfg.progression.shared == (kind == "shared")


def test_the_runners_scores_are_the_teachers():
    """The score names PLR accepts (``curriculum.plr.SCORES``) are those the runner
    computes (``runner.scoring.TERMS``): the two lists are kept alike."""
    from curriculum.plr import SCORES
    from runner.scoring import TERMS
    assert set(SCORES) == set(TERMS)
