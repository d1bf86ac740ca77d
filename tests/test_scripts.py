import runpy
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import envs
from envs import BUILT_IN as DOMAINS


def test_plot_progressions_writes_figure(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "argv", ["plot_progressions.py", "--out", str(tmp_path)])
    runpy.run_path("scripts/plot_progressions.py", run_name="__main__")
    for ext in ("png", "pdf"):
        f = tmp_path / f"figure2_progressions.{ext}"
        assert f.exists() and f.stat().st_size > 5000


def test_bench_envs_prints_every_domain(capsys):
    from scripts import bench_envs as bench
    bench.main(["--repeats", "1", "--scale", "0.01", "--domains", "gridworld", "point_maze"])
    out = capsys.readouterr().out
    assert "gridworld" in out and "point_maze" in out and "steps/s" in out


def test_target_episodes_tells_never_reached_from_reached_and_failed(tmp_path, capsys):
    from analysis.target_episodes import main
    cols = "step,worker,complexity,performance\n"
    (tmp_path / "reached").mkdir()
    (tmp_path / "reached/curriculum.csv").write_text(
        cols + "10,0,0.5,1.0\n20,1,1.0,0.0\n30,0,1.0,1.0\n40,1,1.0,0.0\n")
    (tmp_path / "never").mkdir()
    (tmp_path / "never/curriculum.csv").write_text(cols + "10,0,0.2,1.0\n20,0,0.6,0.5\n")
    df = main([str(tmp_path / "reached"), str(tmp_path / "never")])
    reached, never = df.iloc[0], df.iloc[1]
    assert reached.target_episodes == 3 and reached.first_target_step == 20
    assert abs(reached.target_performance - 1 / 3) < 1e-12
    assert never.target_episodes == 0 and never.max_complexity == 0.6
    assert "never" in capsys.readouterr().out


def test_run_traces_splits_training_by_the_budget_and_finds_the_peak(tmp_path, capsys):
    from analysis.traces import main
    run = tmp_path / "friction/seed=0"
    run.mkdir(parents=True)
    (run / "meta.json").write_text('{"total_steps": 100}')
    (run / "eval.csv").write_text("step,metric\n0,0.1\n50,0.7\n100,0.4\n")
    (run / "curriculum.csv").write_text("step,worker,complexity,performance\n"
                                        "10,0,0.2,0.0\n40,1,0.4,1.0\n60,0,1.0,1.0\n100,1,1.0,0.0\n")
    row = main([str(run), "--parts", "2"]).iloc[0]
    assert (row.peak, row.peak_step, row.end) == (0.7, 50, 0.4)
    # the last episode ends at the budget itself and counts in the last half
    assert row.c_1 == pytest.approx(0.3) and row.c_2 == 1.0
    assert row.perf_1 == 0.5 and row.perf_2 == 0.5
    assert row.target_episodes == 2 and row.first_target_step == 60
    assert "friction/seed=0" in capsys.readouterr().out
    # --out: one CSV row per run, its domain, method and seed first
    (tmp_path / "gridworld" / "friction_sampling").mkdir(parents=True)
    run = run.rename(tmp_path / "gridworld" / "friction_sampling" / "seed=3")
    main([str(run), "--parts", "2", "--out", str(tmp_path / "traces.csv")])
    table = pd.read_csv(tmp_path / "traces.csv")
    assert list(table.columns[:4]) == ["domain", "method", "seed", "peak"]
    assert (table.domain[0], table.method[0], table.seed[0], table.c_2[0]) == (
        "gridworld", "friction_sampling", 3, 1.0)


@pytest.mark.parametrize("domain", DOMAINS)
def test_configured_initial_performance_matches_a_fresh_no_action_measurement(domain):
    """Within 10% of (target - initial); one episode where no-action episodes are exact,
    otherwise enough that the interval fits inside that tolerance too."""
    from scripts.initial_performance import EXACT, measure
    cfg = envs.domain_config(domain)
    tolerance = 0.1 * (cfg.target_performance - cfg.initial_performance)
    m, hw, _ = measure(domain, "still", 1 if domain in EXACT else 100, seed=11)
    assert abs(m - cfg.initial_performance) <= tolerance
    if domain not in EXACT:
        assert hw < tolerance


def test_bench_ppo_runs_the_runs_ppo(capsys):
    from scripts import bench_ppo
    bench_ppo.main(["--steps", "1024", "--repeats", "1", "--domains", "gridworld"])
    out = capsys.readouterr().out.splitlines()
    assert out[0].split() == ["domain", "bare", "steps/s", "wrapped", "steps/s", "ratio"]
    name, bare, wrapped, ratio = out[1].split()
    assert name == "gridworld" and float(ratio) > 0


def test_compare_groups_prints_each_groups_statistics(tmp_path, capsys):
    from scripts.compare_groups import main
    from tests.test_analysis import fake_run
    for seed, curve in [(100, [0.0, 0.5, 1.0]), (101, [0.0, 1.0, 0.5])]:
        fake_run(tmp_path, "point_maze", "shared", seed, curve)
    fake_run(tmp_path, "point_maze", "per_worker", 100, [0.0, 0.2, 0.4])
    fake_run(tmp_path, "point_maze", "per_worker", 101, [0.0], status="running")
    rows = main([str(tmp_path / "point_maze/shared"), str(tmp_path / "point_maze/per_worker")])
    shared, per_worker = rows
    # mean curve 0, 0.75, 0.75: peak 0.75; finals 1.0 and 0.5; areas 0.5 and 0.625
    assert shared["best"][0] == pytest.approx(0.75) and shared["final"][0] == pytest.approx(0.75)
    assert shared["area"][0] == pytest.approx(0.5625)
    assert per_worker["seeds"] == 1 and per_worker["best"][0] == pytest.approx(0.4)
    out = capsys.readouterr().out
    assert "per_worker/seed=101: not finished (status 'running')" in out


def test_compare_tables_names_each_changed_cell_with_old_and_new(tmp_path, capsys):
    from scripts.compare_tables import main
    old, new = tmp_path / "old", tmp_path / "new"
    old.mkdir(), new.mkdir()
    head = ("# T\n\nGenerated from 3 runs.\n\n## This reproduction\n\n"
            "| Method | A | B |\n|---|---|---|\n")
    (old / "t.md").write_text(head + "| x | 1.0 | 2.0 |\n| y | 3.0 | 4.0 |\n")
    (new / "t.md").write_text(head.replace("3 runs", "4 runs")
                              + "| x | 1.0 | 2.5 |\n| z | 5.0 | 6.0 |\n")
    changes = main([str(old), str(new)])
    assert changes == [("t.md", "This reproduction", "x", "B", "2.0", "2.5"),
                       ("t.md", "This reproduction", "y", "A", "3.0", None),
                       ("t.md", "This reproduction", "y", "B", "4.0", None),
                       ("t.md", "This reproduction", "z", "A", None, "5.0"),
                       ("t.md", "This reproduction", "z", "B", None, "6.0")]
    assert "  x | B: 2.0 -> 2.5" in capsys.readouterr().out
    assert main([str(old), str(new), "--column", "A"])[0][2:] == ("y", "A", "3.0", None)


def test_bench_eval_times_one_evaluation_and_a_whole_run_both_ways(capsys):
    from scripts.bench_eval import main
    main(["--domains", "gridworld", "--repeats", "1",
          "--run", "domain=gridworld method=target budget=smoke seed=0"])
    out = capsys.readouterr().out.splitlines()
    assert out[1].split()[:2] == ["gridworld", "50"] and out[1].endswith("x")
    assert out[2].startswith("whole run (domain=gridworld method=target budget=smoke "
                             "seed=0): sequential ") and "speed-up" in out[2]


def test_sweep_status_expands_a_plan_and_costs_what_is_left(tmp_path):
    import json
    from analysis.status import _hours_left, _per_step, report, status

    def meta(root, rel, **kw):
        (root / rel).mkdir(parents=True)
        (root / rel / "meta.json").write_text(json.dumps(kw))
        return root / rel

    outputs, archive = tmp_path / "outputs", tmp_path / "runs"
    meta(outputs, "gridworld/friction_sampling/seed=0", status="finished", wall_seconds=100,
         git_commit="abcdef0123")
    started = meta(outputs, "gridworld/friction_sampling/seed=1", status="running",
                   total_steps=1_000_000)
    (started / "ckpt").mkdir()
    (started / "ckpt/latest").write_text("step_000000250000\n")
    meta(archive, "gridworld/rcg/seed=1", status="finished", wall_seconds=200, git_commit="1234567")
    # resumed before attempts were timed: its 20 s are its last attempt's, shown, not costed
    meta(archive, "gridworld/rcg/seed=2", status="finished", wall_seconds=20, attempts=2,
         git_commit="1234567")
    search = meta(archive, "gridworld/hts_cr/seed=1", status="running", total_steps=1_000_000)
    (search / "hts_cr_search.csv").write_text("evaluation,env_steps\n0,1000000\n1,2500000\n")
    # a finished run of another budget is not the plan's: to do again (marked *); one of
    # the plan's own values stays done
    from omegaconf import OmegaConf
    from runner.compose import compose_all
    same, other, hfo = compose_all(["+experiment=table_sota", "method=friction_sampling", *extra]
                                   for extra in (["domain=gridworld", "seed=0"],
                                                 ["domain=gridworld", "seed=2", "total_steps=300000"],
                                                 ["domain=hfo", "seed=0", "total_steps=2000000"]))
    OmegaConf.save(same, outputs / "gridworld/friction_sampling/seed=0/config.yaml")
    stale = meta(outputs, "gridworld/friction_sampling/seed=2", status="finished",
                 wall_seconds=50, git_commit="0000000")
    OmegaConf.save(other, stale / "config.yaml")
    # a cell with only a run of twice today's steps: costed at half its wall time
    stale = meta(archive, "hfo/friction_sampling/seed=0", status="finished", wall_seconds=400,
                 total_steps=2_000_000, git_commit="0000000")
    OmegaConf.save(hfo, stale / "config.yaml")
    # the command line's seeds win over the experiment's range(0,5); RCG is n/a on HFO
    plan = tmp_path / "plan.txt"
    plan.write_text("# a comment\n+experiment=table_sota domain=gridworld,hfo "
                    "method=friction_sampling,rcg,hts_cr seed=0,1,2  # three seeds\n")
    cells = status([plan], (outputs, archive))
    assert sorted(cells) == [("gridworld", "friction_sampling"), ("gridworld", "hts_cr"),
                             ("gridworld", "rcg"), ("hfo", "friction_sampling"),
                             ("hfo", "hts_cr")]
    fs, rcg, hts = (cells["gridworld", m] for m in ("friction_sampling", "rcg", "hts_cr"))
    assert (fs.done, fs.started, fs.todo) == (["0"], ["1 (0.25M of 1.00M)"], ["2*"])
    assert (rcg.done, rcg.todo, hts.todo, hts.scale) == (["1", "2"], ["0"], ["0", "2"], 10.0)
    assert (rcg.wall, rcg.partial) == ([200.0], [20.0])
    assert hts.started == ["1 (2 scores, 2.5M steps)"]  # a quarter of its 10 T
    per_budget = _per_step(cells)   # the grid world's quick budget: 500k steps
    assert per_budget == {"gridworld": pytest.approx(150.0 / 500_000)}
    assert _hours_left(fs, "gridworld", per_budget) == (1.75 * 100 / 3600, "")
    assert _hours_left(rcg, "gridworld", per_budget) == (200 / 3600, "")
    assert _hours_left(hts, "gridworld", per_budget) == (pytest.approx(2.75 * 10 * 150 / 3600), "~")
    assert _hours_left(cells["hfo", "hts_cr"], "hfo", per_budget) == (None, "")
    assert cells["hfo", "friction_sampling"].todo == ["0*", "1", "2"]
    assert _hours_left(cells["hfo", "friction_sampling"], "hfo", per_budget) == (3 * 200 / 3600, "≈")
    text = report([plan], (outputs, archive))
    assert "| gridworld | hts_cr | 0 (—) | 1 (2 scores, 2.5M steps) | 0,2 | — | — | ~1.1 |" in text
    assert ("| gridworld | rcg | 2 (1-2) | — | 0 | 200-200 s; resumed, last attempt 20-20 s "
            "| 1234567 | 0.1 |") in text
    assert "3 of 15 runs done" in text and "1 cells with no estimate" in text
    assert "rerun it with replace=true" in text
    # a plan of more seeds of a cell another plan has run: costed from that plan's runs,
    # its seeds read as ranges
    more = tmp_path / "more.txt"
    more.write_text("seed=range(3,7) method=rcg domain=gridworld budget=quick\n")
    text = report([plan, more], (outputs, archive))
    assert "| gridworld | rcg | 0 (—) | — | 3-6 | — | — | 0.2 |" in text   # 4 x 200 s
    # a budget no run has finished yet: costed at the domain's throughput per env step;
    # one that gives the domain no steps yet (the ant's plateau before its calibration): ?
    more.write_text("method=uniform domain=gridworld seed=0 budget=long\n"
                    "method=uniform domain=ant_maze seed=0 budget=plateau\n")
    text = report([plan, more], (outputs, archive))
    long_steps = compose_all([["domain=gridworld", "budget=long"]])[0].total_steps
    hours = 150 * long_steps / 500_000 / 3600
    assert f"| gridworld | uniform_long | 0 (—) | — | 0 | — | — | ~{hours:.1f} |" in text
    assert "| ant_maze | uniform_plateau | 0 (—) | — | 0 | — | — | ? |" in text
    from analysis.status import _seeds, budgets_of
    assert [budgets_of(c) for c in compose_all([["domain=gridworld", f"method={m}"] for m in
            ("uniform", "hts_cr", "hts_cr_scores_x5")])] == [1.0, 10.0, 46.0]
    assert _seeds(["0", "1", "2", "3", "7*", "8*", "9", "11"]) == "0-3,7-8*,9,11"


def test_a_plans_runs_composed_once_per_cell_are_the_configs_hydra_composes():
    """``make status`` composes a cell once and sets each run's seed: every value, the
    run's folder included, is what Hydra composes for that seed (an experiment's seed
    and a list without seed= among them)."""
    from omegaconf import OmegaConf
    from analysis.status import compose_seeds
    from runner.compose import compose_all
    lists = [["+experiment=table_sota", "method=rcg", "domain=point_maze", f"seed={s}"]
             for s in (3, 0, 17)] + [
        ["domain=gridworld", "method=hts_cr", "seed=7", "budget=quick"],
        ["domain=gridworld", "method=hts_cr", "budget=quick"],
        ["domain=gridworld", "method=hts_cr", "seed=12", "budget=quick"]]
    fast, slow = compose_seeds(lists), compose_all(lists)
    for a, b in zip(fast, slow):
        assert OmegaConf.to_container(a, resolve=True) == OmegaConf.to_container(b, resolve=True)
    assert [c.out_dir for c in fast][-3:] == [f"outputs/gridworld/hts_cr/seed={s}" for s in (7, 0, 12)]


def test_policy_at_tells_a_policy_that_pushes_one_way_from_a_random_one(tmp_path):
    import torch
    from omegaconf import OmegaConf
    from stable_baselines3 import PPO

    from scripts.policy_at import main
    model = PPO("MlpPolicy", envs.make("point_maze"), device="cpu", seed=0)
    with torch.no_grad():  # the mean action is (-10, -10) whatever the observation
        model.policy.action_net.weight.zero_()
        model.policy.action_net.bias.fill_(-10.0)
    model.save(tmp_path / "model.zip")
    OmegaConf.save(OmegaConf.create({"domain": {"name": "point_maze"}}), tmp_path / "config.yaml")
    out = main([str(tmp_path), "--c", "0", "--episodes", "10"])[0.0]
    assert np.allclose(out["mean_action"], -10.0, atol=1e-5)
    assert out["mean_action"].shape == (10, 2)
    assert out["policy"][0] == 0.0 < out["random"][0]


def _calibration_curves(level, seeds=3, steps=4_000_000, every=50_000, noise=0.02, seed=0):
    """step x seed evaluations of ``level(step)`` plus noise."""
    rng = np.random.default_rng(seed)
    grid = np.arange(0, steps + 1, every)
    return pd.DataFrame({f"seed={100 + k}": np.clip(level(grid) + rng.normal(0, noise, grid.size),
                                                   0, 1) for k in range(seeds)}, index=grid)


def test_the_plateau_test_passes_a_level_and_fails_a_rise_or_a_noisy_window():
    from analysis.calibrate_budget import calibrate, plateau
    learned = _calibration_curves(lambda s: np.minimum(s / 1_000_000, 1.0) * 0.9)
    rising = _calibration_curves(lambda s: 0.2 * s / 4_000_000)
    assert plateau(learned)["passed"] and not plateau(rising)["passed"]
    # the same level with few noisy evaluations: the bound widens, the test does not pass
    few = _calibration_curves(lambda s: np.full(s.shape, 0.5), seeds=1, every=1_000_000,
                              noise=0.2)
    assert not plateau(few)["passed"]
    # the shortest length that has learned and plateaued: not the flat start, not the cap
    late = _calibration_curves(lambda s: np.where(s < 1_000_000, 0.0, 0.9))
    res = calibrate(late, first=500_000, cap=4_000_000)
    assert res["length"] == 2_000_000 and res["plateau"]["passed"]
    assert res["reached"] == 1_000_000 and res["quick"] == 2_000_000
    never = calibrate(rising, first=500_000, cap=4_000_000)
    assert never["length"] == 4_000_000 and "failed calibration" in never["why"]


def test_an_unfinished_calibration_is_decided_on_the_lengths_it_has_reached(tmp_path):
    """A prefix of the finished calibration gives the finished one's budget once it has
    reached a length that plateaus, and no budget before it."""
    import json

    from analysis.calibrate_budget import calibrate, load
    late = _calibration_curves(lambda s: np.where(s < 1_000_000, 0.0, 0.9))
    done = calibrate(late, first=500_000, cap=4_000_000)
    for reach, decided in ((1_500_000, False), (2_500_000, True)):
        for k, col in enumerate(late.columns):   # one seed finished, the others stopped
            run = tmp_path / f"r{reach}/uniform/{col}"
            run.mkdir(parents=True)
            curve = late[col] if k == 0 else late[col][late.index <= reach + 100_000 * k]
            pd.DataFrame({"step": curve.index, "metric": curve.to_numpy()}).to_csv(
                run / "eval.csv", index=False)
            (run / "meta.json").write_text(json.dumps(
                {"status": "finished" if k == 0 else "interrupted", "code_hash": "0" * 16}))
        table, _, reached = load(tmp_path / f"r{reach}/uniform", any_code=True)
        assert reached == reach + 100_000 and table.index[-1] == reached
        res = calibrate(table, first=500_000, cap=4_000_000, reach=reached)
        if decided:
            assert {k: res[k] for k in ("length", "quick", "reached")} == \
                {k: done[k] for k in ("length", "quick", "reached")}
        else:
            assert res["quick"] is None and res["next"] == 2_000_000


def test_a_calibration_of_other_training_code_is_refused(tmp_path):
    import json
    from analysis.calibrate_budget import load
    run = tmp_path / "uniform/seed=100"
    run.mkdir(parents=True)
    (run / "meta.json").write_text(json.dumps({"status": "finished", "code_hash": "0" * 16}))
    (run / "eval.csv").write_text("step,metric\n0,0.0\n1000,0.5\n")
    with pytest.raises(SystemExit, match="trained with other code"):
        load(tmp_path / "uniform", any_code=False)
    table, _, reach = load(tmp_path / "uniform", any_code=True)
    assert list(table.index) == [0, 1000] and reach is None


def test_the_committed_budget_report_is_what_the_calibrations_give(capsys):
    """``results/calibration/budgets.txt`` (``make budgets``) is generated: the rule on
    every archived calibration gives it again, line for line."""
    import re

    from analysis.calibrate_budget import main
    from tests.conftest import REPO
    domains = re.search(r"^CALIBRATED := (.+)$", (REPO / "Makefile").read_text(), re.M)
    capsys.readouterr()
    for d in domains.group(1).split():
        main([str(Path("results/calibration") / d), "--any-code"])
    assert capsys.readouterr().out == (REPO / "results/calibration/budgets.txt").read_text()


def test_rerun_check_sets_a_rerun_beside_the_archived_run(compose_cfg, tmp_path, capsys):
    """A run rerun on the machine that ran it: every evaluation the same; an archived
    evaluation that differs is named as the first that parts; a run of values today's
    config does not give is refused."""
    from runner.run import run
    from scripts.rerun_check import main
    out = tmp_path / "run"
    run(compose_cfg("budget=smoke", f"out_dir={out}"), out_dir=out, quiet=True)
    evals = pd.read_csv(out / "eval.csv")
    last = int(evals.step.iloc[-1])
    table = main([str(out), "--until", str(last)])
    assert list(table.step) == list(evals.step) and len(evals) == 3 and table.same.all()
    out_text = capsys.readouterr().out
    assert "3 of 3 evaluations the same" in out_text
    episodes = len(pd.read_csv(out / "curriculum.csv"))
    assert f"training episodes: {episodes} of {episodes} the same" in out_text
    evals.loc[evals.step == last, "metric"] += 0.5
    evals.to_csv(out / "eval.csv", index=False)
    log = pd.read_csv(out / "curriculum.csv")
    log.loc[3, "performance"] += 0.5   # an episode trained otherwise
    log.to_csv(out / "curriculum.csv", index=False)
    main([str(out), "--until", str(last)])
    out_text = capsys.readouterr().out
    assert f"2 of 3 evaluations the same; first differs at step {last}" in out_text
    assert (f"training episodes: {episodes - 1} of {episodes} the same (step, worker, "
            f"complexity, performance); first differs at step {log.step[3]}") in out_text
    other = tmp_path / "other"
    run(compose_cfg("budget=smoke", "eval_every=512", f"out_dir={other}"), out_dir=other,
        quiet=True)
    with pytest.raises(SystemExit, match="eval_interval: 512 -> "):
        main([str(other)])
