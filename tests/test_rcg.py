import json
import shutil
import re

import numpy as np
import pandas as pd
from omegaconf import OmegaConf
import pytest

from baselines.rcg import (PlainReplay, ProgressReplay, ReverseCurriculum, sample_nearby,
                           select_good, success_rates)
from runner import NotApplicable
from envs import BUILT_IN as DOMAINS
from runner.config import validate
from runner.hts_cr import Split, plan
from runner.rcg import Walker, iteration_plan
from runner.run import run
from tests.conftest import stop_after


def test_sample_nearby_on_gridworld_returns_reachable_non_terminal_states():
    walker = Walker("gridworld", {})
    env = walker.env
    rng = np.random.default_rng(0)
    states = sample_nearby([env.goal_state()], walker, n_states=2000, n_new=200,
                           walk_length=50, rng=rng)
    assert len(states) == 200
    reachable = env.distance >= 0
    for s in states:
        assert env.valid_start(s) and reachable[s]
        assert env.grid[s] not in "PT#"
    # walks spread out from the treasure: more than just its neighbours
    assert max(env.state_distance(s) for s in states) >= 3


def test_walk_stops_at_a_pit():
    walker = Walker("gridworld", {})
    # from (0,1) the pit (0,2) is one step right: walks that fall in end there
    rng = np.random.default_rng(1)
    for _ in range(50):
        path = walker((0, 1), 50, rng)
        assert all(walker.env.grid[s] != "P" for s in path)


def test_filter_keeps_exactly_the_intermediate_starts():
    results = {(0,): [1, 1, 1], (1,): [0, 0], (2,): [1, 0], (3,): [1, 0, 0, 0, 0, 0, 0, 0, 0, 0],
               (4,): [1], (5,): [1, 1, 1, 1, 1, 1, 1, 1, 1, 0]}
    rates = success_rates(results, min_rollouts=2)
    assert (4,) not in rates  # one episode is not enough
    good, easy, hard = select_good(rates, 0.1, 0.9)
    # R = 0.1 and R = 0.9 are the open interval's ends: not good
    assert sorted(good) == [(2,)]
    assert sorted(easy) == [(0,), (5,)] and sorted(hard) == [(1,), (3,)]


def test_progress_buffer_ranks_by_learning_progress():
    buf = ProgressReplay(tuple, keep_low=0.02, keep_high=0.98, alpha=0.3)
    buf.add([], {(0,): 0.2, (1,): 0.5, (2,): 0.99, (3,): 0.01})
    assert set(buf.items) == {(0,), (1,)}  # outside [0.02, 0.98] is not kept
    assert buf.score[(1,)] == pytest.approx([0.5, 0.3 * 0.5])
    assert buf.ranked() == [(1,), (0,)]
    # (0,) improves a lot, (1,) regresses: Q <- 0.3 (R_new - R_old) + 0.7 Q
    buf.add([], {(0,): 0.9, (1,): 0.3})
    assert buf.score[(0,)][1] == pytest.approx(0.3 * 0.7 + 0.7 * 0.06)
    assert buf.score[(1,)][1] == pytest.approx(0.3 * -0.2 + 0.7 * 0.15)
    assert buf.ranked() == [(0,), (1,)]
    draws = buf.sample(3000, np.random.default_rng(0))
    assert draws.count((0,)) == pytest.approx(2000, rel=0.1)  # p ∝ 1/rank: 2/3
    buf.add([], {(0,): 1.0})
    assert (0,) not in buf.items


def test_plain_buffer_skips_near_duplicates():
    buf = PlainReplay(key=lambda s: tuple(np.round(np.asarray(s) / 0.1).astype(int)))
    buf.add([(1.0, 1.0), (1.01, 1.0), (2.0, 2.0)])
    assert len(buf) == 2


def test_fallbacks_when_no_start_is_good():
    walker = Walker("gridworld", {})
    rcg = ReverseCurriculum(walker.env.goal_state(), walker, n_states=500, n_new=50,
                            n_old=10, walk_length=50, max_walk_length=800, replay="plain",
                            low=0.1, high=0.9, min_rollouts=2, n_replay_seeds=300,
                            replay_keep=(0.02, 0.98), replay_alpha=0.3, seed=0)
    assert len(sample_nearby([(0, 1)], walker, 30, 5, 10**6, np.random.default_rng(0))) == 5
    starts = rcg.starts
    stats = rcg.iterate({s: [1, 1] for s in starts})  # all too easy: walk on from them
    assert stats["fallback"] == "longer_walk" and rcg.walk_length == 100
    assert set(rcg.seeds) == set(starts)
    rcg.replay.add([(0, 1)])
    stats = rcg.iterate({s: [0, 0] for s in rcg.starts})  # all too hard, replay has some
    assert stats["fallback"] == "replay" and set(rcg.seeds) == {(0, 1)}
    for _ in range(10):  # the longer walk is capped
        rcg.iterate({s: [1, 1] for s in rcg.starts})
    assert rcg.walk_length == rcg.max_walk_length == 800
    rcg.replay.items.clear()
    stats = rcg.iterate({s: [0, 0] for s in rcg.starts})  # too hard, nothing to replay
    assert stats["fallback"] == "goal" and rcg.seeds == [walker.env.goal_state()]
    stats = rcg.iterate({(0, 1): [1, 0], (1, 0): [1, 1]})
    assert stats["fallback"] == "good" and rcg.seeds == [(0, 1)] and rcg.walk_length == 50
    # its state is explicit and versioned, and continues it exactly
    state = rcg.state_dict()
    assert set(state) == {"version", "iteration", "seeds", "starts", "walk_length", "replay",
                          "rng"}
    twin = ReverseCurriculum(walker.env.goal_state(), walker, n_states=500, n_new=50,
                             n_old=10, walk_length=50, max_walk_length=800, replay="plain",
                             low=0.1, high=0.9, min_rollouts=2, n_replay_seeds=300,
                             replay_keep=(0.02, 0.98), replay_alpha=0.3, seed=1)
    twin.load_state_dict(state)
    results = {s: [1, 0] for s in rcg.starts[:5]}
    assert twin.iterate(results) == rcg.iterate(results) and twin.starts == rcg.starts


@pytest.mark.parametrize("domain", ["predator_prey", "hfo"])
def test_rcg_refuses_domains_with_an_opponent(compose_cfg, tmp_path, domain):
    cfg = compose_cfg(f"domain={domain}", "baseline=rcg", "budget=smoke")
    validate(cfg)  # the config itself is fine: the method does not apply
    with pytest.raises(NotApplicable) as e:
        run(cfg, tmp_path / "r")
    assert str(e.value) == (
        f"config error: baseline=rcg does not apply to domain={domain}: it needs start "
        "states that random actions can reach (envs.protocols.StartStateEnv), which this "
        "env does not offer")
    assert not (tmp_path / "r").exists()


@pytest.mark.parametrize("domain", ["gridworld", "point_maze", "directional_point_maze",
                                    "ant_maze"])
def test_rcg_applies_where_the_env_offers_start_states(compose_cfg, domain):
    from runner.methods import METHODS
    from runner.run import method_for
    cfg = compose_cfg(f"domain={domain}", "baseline=rcg")
    assert method_for(cfg) is METHODS["rcg"] and METHODS["rcg"].applies(cfg.domain) is None


@pytest.mark.parametrize("domain", ["gridworld", "point_maze"])
def test_rcg_smoke_run(compose_cfg, tmp_path, domain):
    cfg = compose_cfg(f"domain={domain}", "baseline=rcg", "budget=smoke",
                      "baseline.n_states=500")
    run(cfg, tmp_path / "r")
    it = pd.read_csv(tmp_path / "r/rcg.csv")
    assert len(it) >= 1 and {"good", "too_easy", "too_hard", "replay"} <= set(it.columns)
    cur = pd.read_csv(tmp_path / "r/curriculum.csv")
    assert "task.start" in cur.columns and cur.complexity.between(0, 1).all()
    assert cfg.out_dir.endswith("/rcg/seed=0")


@pytest.mark.parametrize("domain", ["gridworld", "point_maze"])
def test_hts_cr_smoke_run(compose_cfg, tmp_path, domain):
    cfg = compose_cfg(f"domain={domain}", "baseline=hts_cr", "budget=smoke",
                      "baseline.runs_per_evaluation=1", "baseline.budget_multiplier=3")
    final = run(cfg, tmp_path / "h")
    log = pd.read_csv(tmp_path / "h/hts_cr_search.csv")
    split = Split.from_config(cfg)
    assert len(log) >= 1 and log.env_steps.is_monotonic_increasing
    # the search and the final run together stay within the budget, as planned
    assert log.env_steps.iloc[-1] + split.final_cost <= 3 * cfg.total_steps
    assert plan(cfg)["spent"] == log.env_steps.iloc[-1] + split.final_cost
    assert (log.best_so_far == log.score.cummax()).all()
    ev = pd.read_csv(tmp_path / "h/final/eval.csv")
    # the final run: T steps in all, sources included, evaluated from step 0
    assert ev.step.iloc[0] == 0 and cfg.total_steps <= ev.step.iloc[-1] < cfg.total_steps + split.rollout
    assert ev.metric.iloc[-1] == final
    cur = pd.read_csv(tmp_path / "h/final/curriculum.csv")
    best = [float(c) for c in log.best_curriculum.iloc[-1].split("-")]
    assert set(cur.complexity) <= set(best) | {1.0}
    # its phases: each source s / (L s + g) of T, as a score gave them
    starts = OmegaConf.load(tmp_path / "h/final/config.yaml").progression.starts
    source = int(cfg.total_steps * split.source_steps
                 / (len(best) * split.source_steps + split.target_steps))
    assert list(starts) == [k * source for k in range(len(best) + 1)]
    # resume: a relaunch of the finished search is skipped
    assert run(cfg, tmp_path / "h") == final


@pytest.mark.parametrize("domain", ["point_maze", "directional_point_maze"])
def test_rcg_walks_cover_about_a_cell_of_path_distance(domain):
    from scripts.rcg_walks import compose, farthest
    b = compose(domain).baseline
    far = farthest(domain, int(b.walk_action_repeat), 60, int(b.walk_length), seed=3)
    assert 0.7 <= far.mean() <= 1.5
    assert farthest(domain, 1, 60, int(b.walk_length), seed=3).mean() < 0.7  # without repeat


@pytest.mark.parametrize("domain", ["gridworld", "point_maze", "directional_point_maze",
                                    "ant_maze"])
def test_rcg_iterations_fit_the_quick_budget(compose_cfg, domain):
    cfg = compose_cfg(f"domain={domain}", "baseline=rcg", "budget=quick")
    p = iteration_plan(cfg)
    assert p["iterations"] >= 20 == cfg.baseline.iterations
    assert p["rollouts_per_iteration"] * p["rollout"] * p["iterations"] <= cfg.total_steps
    # most measured starts get min_rollouts episodes even if every episode hits the cap
    assert p["share"] >= 0.5 and p["n_new"] <= 200 and p["n_old"] <= 100
    lam = p["episodes"] / (p["n_new"] + p["n_old"])
    assert p["share"] == pytest.approx(1 - np.exp(-lam) * (1 + lam))


QUICK_PLAN = re.compile(r"^hts_cr plan: pairs=(\d+)/12 len3=(\d+)/24 len4=(\d+)/24 steps=(\d+)/(\d+)$")


@pytest.mark.parametrize("domain", DOMAINS)
def test_hts_cr_plan_finishes_the_pairs_and_tries_longer_curricula(domain, capsys):
    from runner.hts_cr_plan import main
    line = main([f"domain={domain}", "budget=quick"])
    assert capsys.readouterr().out.rstrip().splitlines()[-1] == line
    pairs, len3, len4, spent, budget = map(int, QUICK_PLAN.match(line).groups())
    assert pairs == 12 and len3 + len4 >= 4 and spent <= budget
    # an override reaches the baseline: a larger share per source buys fewer scores
    fewer = QUICK_PLAN.match(main([f"domain={domain}", "baseline.source_fraction=0.05"]))
    assert int(fewer.group(1)) + int(fewer.group(2)) + int(fewer.group(3)) < pairs + len3 + len4


SMALL_HTS_CR = ("domain=gridworld", "baseline=hts_cr", "budget=smoke",
                "baseline.runs_per_evaluation=1", "baseline.budget_multiplier=4")


def interrupt_third_score(cfg, out, monkeypatch):
    """Run HTS-CR into ``out`` with its third training interrupted (a kill); returns
    the unpatched ``Run.train``."""
    import runner.run as rr
    original, calls = rr.Run.train, {"n": 0}

    def crash_on_third_score(self):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return original(self)

    monkeypatch.setattr(rr.Run, "train", crash_on_third_score)
    with pytest.raises(KeyboardInterrupt):
        run(cfg, out)
    monkeypatch.setattr(rr.Run, "train", original)
    return original


def test_killed_hts_cr_search_continues_from_the_last_scored_curriculum(compose_cfg, tmp_path,
                                                                        monkeypatch):
    cfg = compose_cfg(*SMALL_HTS_CR)
    full = run(cfg, tmp_path / "full")
    interrupt_third_score(cfg, tmp_path / "killed", monkeypatch)
    killed = json.loads((tmp_path / "killed/meta.json").read_text())
    assert killed["status"] == "interrupted" and killed["wall_seconds"] > 0  # two scores' time
    assert run(cfg, tmp_path / "killed") == full
    resumed = json.loads((tmp_path / "killed/meta.json").read_text())
    assert resumed["wall_whole"] and resumed["wall_seconds"] > killed["wall_seconds"]
    a = pd.read_csv(tmp_path / "full/hts_cr_search.csv")
    b = pd.read_csv(tmp_path / "killed/hts_cr_search.csv")
    pd.testing.assert_frame_equal(a, b)  # same curricula, scores and steps, no duplicates


def test_interrupted_rcg_run_resumes(compose_cfg, tmp_path, monkeypatch):
    import runner.run as rr
    cfg = compose_cfg("domain=gridworld", "baseline=rcg", "budget=smoke", "total_steps=6144",
                      "checkpoint_every=1024", "baseline.iterations=3",
                      "baseline.n_states=300")
    with monkeypatch.context() as m:
        stop_after(m, rr.Run, "after_rollout", 4)
        with pytest.raises(KeyboardInterrupt):
            run(cfg, tmp_path / "r")
    run(cfg, tmp_path / "r")
    it = pd.read_csv(tmp_path / "r/rcg.csv")
    assert list(it.iteration) == list(range(1, len(it) + 1)) and len(it) == 3
    cur = pd.read_csv(tmp_path / "r/curriculum.csv")
    for _, g in cur.groupby("worker"):
        assert list(g.episode) == list(range(1, len(g) + 1))


def test_an_archived_hts_cr_search_continues_on_a_fresh_machine(compose_cfg, tmp_path,
                                                                   monkeypatch):
    """Interrupted, archived (small files only), restored into an empty outputs/, and
    relaunched: the search goes on from its finished scores to the same result."""
    import runner.run as rr
    from analysis.archive import archive, restore
    cfg = compose_cfg(*SMALL_HTS_CR)
    full = run(cfg, tmp_path / "full/gridworld/hts_cr/seed=0")
    first = tmp_path / "machine1"
    original = interrupt_third_score(cfg, first / "gridworld/hts_cr/seed=0", monkeypatch)
    counts = archive(first, tmp_path / "archive")
    assert counts["searches"] == 1 and counts["finished"] == 0
    assert not list((tmp_path / "archive").rglob("curriculum.csv"))  # small files only
    second = tmp_path / "machine2"
    assert restore(tmp_path / "archive", second)["restored"] == 1
    calls = {"n": 0}
    monkeypatch.setattr(rr.Run, "train", lambda self: (calls.__setitem__("n", calls["n"] + 1),
                                                      original(self))[1])
    assert run(cfg, second / "gridworld/hts_cr/seed=0") == full
    a = pd.read_csv(tmp_path / "full/gridworld/hts_cr/seed=0/hts_cr_search.csv")
    b = pd.read_csv(second / "gridworld/hts_cr/seed=0/hts_cr_search.csv")
    pd.testing.assert_frame_equal(a, b)
    assert calls["n"] == (len(a) - 2) + 1  # the 2 scores made before are not made again


def test_hts_cr_final_run_of_other_phases_is_retrained_alone(compose_cfg, tmp_path, monkeypatch):
    """A finished HTS-CR run whose final run has other phases (or the older layout, the
    final run in the run's own folder) retrains its final run only: the search's log and
    scores untouched, one training, the old final run set aside."""
    import runner.run as rr
    out = tmp_path / "gridworld/hts_cr/seed=0"
    old = compose_cfg(*SMALL_HTS_CR, "baseline.final_phases=fixed")
    run(old, out)
    log = (out / "hts_cr_search.csv").read_bytes()
    scores = {p: p.read_bytes() for p in sorted(out.glob("search/*/run_*/eval.csv"))}
    original, calls = rr.Run.train, {"n": 0}
    monkeypatch.setattr(rr.Run, "train", lambda self: (calls.__setitem__("n", calls["n"] + 1),
                                                      original(self))[1])
    assert run(old, out) is not None and calls["n"] == 0      # the same phases: skipped
    new = compose_cfg(*SMALL_HTS_CR)
    fixed_starts = list(OmegaConf.load(out / "final/config.yaml").progression.starts)
    run(new, out)
    assert calls["n"] == 1
    assert (out / "hts_cr_search.csv").read_bytes() == log
    assert {p: p.read_bytes() for p in sorted(out.glob("search/*/run_*/eval.csv"))} == scores
    assert list(OmegaConf.load(out / "final/config.yaml").progression.starts) != fixed_starts
    run(new, out)
    assert calls["n"] == 1                                      # now up to date: skipped
    # the older layout: the final run's files in the run's folder, no final/
    for name in ("eval.csv", "curriculum.csv"):
        (out / "final" / name).rename(out / name)
    shutil.rmtree(out / "final")
    run(new, out)
    assert calls["n"] == 2 and (out / "final.fixed/eval.csv").exists()
    assert not (out / "eval.csv").exists() and (out / "final/eval.csv").exists()


def test_hts_cr_scores_scaled_five_times_score_the_same_curricula(compose_cfg, capsys):
    """The other reading of "10 times": every score's phases and the search's budget five
    times over, the final run's phases (a score's proportions) unchanged."""
    from runner.hts_cr_plan import main
    one = compose_cfg("domain=gridworld", "method=hts_cr", "budget=quick")
    five = compose_cfg("domain=gridworld", "method=hts_cr_scores_x5", "budget=quick")
    assert five.method == "hts_cr_scores_x5"
    a, b = Split.from_config(one), Split.from_config(five)
    assert b.source_steps == 5 * a.source_steps and b.target_steps == 5 * a.target_steps
    assert b.search_budget == 5 * a.search_budget and b.final_cost == a.final_cost
    assert all(abs(b.final_split(L)[0] - a.final_split(L)[0]) <= 1 for L in (2, 3, 4))
    pa, pb = plan(one), plan(five)
    assert pa["pairs"] == pb["pairs"] == 12 and abs(pa["scored"] - pb["scored"]) <= 1
    line = main(["domain=gridworld", "method=hts_cr_scores_x5"])
    final = capsys.readouterr().out.splitlines()[-2]
    assert final.startswith("hts_cr final: L=2 source=") and line.startswith("hts_cr plan:")
