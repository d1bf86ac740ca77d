import csv
import json
import subprocess
import sys

import pandas as pd
import pytest

import envs
from analysis.collect import find_runs
from runner import ConfigError
from runner.config import validate, worker_progressions
from runner.folder import FolderBusy, held, run_folders
from runner.run import Run, run
from tests.conftest import REPO

DOMAINS = list(envs.BUILT_IN)  # gridworld first: the cheap one
PROGRESSIONS = ["none", "linear", "exponential", "friction", "uniform"]


@pytest.mark.parametrize("domain", DOMAINS)
@pytest.mark.parametrize("progression", PROGRESSIONS)
def test_every_domain_and_progression_composes(compose_cfg, domain, progression):
    cfg = compose_cfg(f"domain={domain}", f"progression={progression}", "budget=smoke")
    validate(cfg)
    progs = worker_progressions(cfg)
    assert len(progs) == cfg.workers
    if progression == "friction":
        assert len({p.interval for p in progs}) == cfg.workers
    assert cfg.out_dir.startswith(f"outputs/{domain}/")


def _train(compose_cfg, tmp_path, *overrides):
    cfg = compose_cfg("budget=smoke", *overrides)
    out = tmp_path / "run"
    final = run(cfg, out)
    return cfg, out, final


@pytest.mark.parametrize("domain,progression", [
    *[("gridworld", p) for p in PROGRESSIONS],
    *[(d, "friction") for d in DOMAINS[1:]],
    ("point_maze", "exponential"), ("predator_prey", "none"),
])
def test_smoke_training_writes_the_run_folder(compose_cfg, tmp_path, domain, progression):
    cfg, out, final = _train(compose_cfg, tmp_path, f"domain={domain}",
                             f"progression={progression}")
    for f in ("config.yaml", "meta.json", "curriculum.csv", "eval.csv", "progress.csv",
              "model.zip", "ckpt/latest"):
        assert (out / f).exists(), f
    assert list(out.glob("events.out.tfevents.*"))
    meta = json.loads((out / "meta.json").read_text())
    assert meta["status"] == "finished" and meta["final_metric"] == final
    assert {"git_commit", "git_dirty", "versions", "host", "start_time", "end_time"} <= set(meta)
    ev = pd.read_csv(out / "eval.csv")
    assert list(ev.columns[:3]) == ["step", "metric", "episodes"]
    assert ev.step.iloc[0] == 0 and ev.step.iloc[-1] == cfg.total_steps
    cur = pd.read_csv(out / "curriculum.csv")
    assert len(cur) > 0 and cur.complexity.between(0, 1).all()
    assert set(cur.worker) <= set(range(cfg.workers))
    for key in cfg.domain.mapping:
        assert f"task.{key}" in cur.columns
    if progression == "none":
        assert (cur.complexity == 1.0).all()


def test_friction_complexity_rises_when_the_task_is_easy(compose_cfg, tmp_path):
    """Grid world from one step away: the agent often succeeds, so the progression moves."""
    cfg, out, _ = _train(compose_cfg, tmp_path, "domain=gridworld", "progression=friction",
                         "progression.formulation=monotonic", "domain.friction.min_interval=2")
    cur = pd.read_csv(out / "curriculum.csv")
    assert cur.groupby("worker").complexity.max().min() > 0.0


def test_finished_run_is_skipped(compose_cfg, tmp_path, capsys):
    cfg, out, final = _train(compose_cfg, tmp_path, "domain=gridworld")
    mtime = (out / "curriculum.csv").stat().st_mtime_ns
    assert run(cfg, out) == final
    assert "skipped" in capsys.readouterr().out
    assert (out / "curriculum.csv").stat().st_mtime_ns == mtime


def test_a_folder_of_another_config_stops_naming_the_keys_or_is_replaced(compose_cfg,
                                                                         tmp_path, capsys):
    cfg, out, final = _train(compose_cfg, tmp_path, "domain=gridworld")
    changed = compose_cfg("budget=smoke", "domain=gridworld", "total_steps=3072",
                          "eval_episodes=3")
    with pytest.raises(ConfigError, match=r"eval_episodes: 2 -> 3; eval_interval: 1024 -> "
                                          r"1536; total_steps: 2048 -> 3072\).*replace=true"):
        run(changed, out)
    # keys that change nothing it trains with resume as the same run
    assert run(compose_cfg("budget=smoke", "domain=gridworld", "progress_bar=true"), out) == final
    run(compose_cfg("budget=smoke", "domain=gridworld", "total_steps=3072", "replace=true"), out)
    aside = list(tmp_path.glob("run.replaced-*"))
    assert len(aside) == 1 and (aside[0] / "model.zip").exists()
    assert pd.read_csv(out / "eval.csv").step.iloc[-1] == 3072
    # what was moved aside is never read as a run: not by the tables, nor by the archive,
    # the sweep status or the calibration (runner.folder.run_folders)
    assert find_runs(tmp_path) == [out]
    seeds = tmp_path / "gridworld" / "friction_sampling"
    seeds.mkdir(parents=True)
    out.rename(seeds / "seed=0")
    aside[0].rename(seeds / f"seed=0{aside[0].name[len('run'):]}")
    assert run_folders(tmp_path) == [seeds / "seed=0"]


def test_evaluation_leaves_trainings_random_streams_alone(compose_cfg, tmp_path):
    """Stochastic evaluations draw from a generator of their own: training is the same
    whether it is evaluated twice or at every rollout."""
    logs = []
    for every in (1024, 2048):
        cfg = compose_cfg("budget=smoke", "domain=gridworld", "progression=uniform",
                          f"eval_every={every}")
        run(cfg, tmp_path / f"e{every}")
        logs.append(pd.read_csv(tmp_path / f"e{every}/curriculum.csv"))
    assert len(pd.read_csv(tmp_path / "e1024/eval.csv")) > len(pd.read_csv(tmp_path / "e2048/eval.csv"))
    pd.testing.assert_frame_equal(*logs)


def test_same_seed_reproduces_logs(compose_cfg, tmp_path):
    cfg = compose_cfg("budget=smoke", "domain=point_maze", "vec_env=dummy")
    run(cfg, tmp_path / "a")
    run(cfg, tmp_path / "b")
    for f in ("curriculum.csv", "eval.csv"):
        assert (tmp_path / "a" / f).read_text() == (tmp_path / "b" / f).read_text()
    other = compose_cfg("budget=smoke", "domain=point_maze", "seed=1")
    run(other, tmp_path / "c")
    assert (tmp_path / "a/curriculum.csv").read_text() != (tmp_path / "c/curriculum.csv").read_text()


def test_interrupted_run_resumes_without_gaps_or_duplicates(compose_cfg, tmp_path, monkeypatch):
    cfg = compose_cfg("domain=gridworld", "total_steps=8192", "checkpoint_every=1024",
                      "eval_every=2048", "budget=smoke")
    out = tmp_path / "run"
    calls = {"n": 0}
    original = Run.after_rollout

    def crash_after_three(self, model):
        original(self, model)
        calls["n"] += 1
        if calls["n"] == 3:
            # rows logged after the last checkpoint must be rolled back on resume
            self.curriculum_log.append([{"step": -1, "worker": 0, "episode": 999}])
            with open(self.curriculum_log.path, "a") as f:
                f.write("5000,1,77,12")  # a half-written row
            raise KeyboardInterrupt

    monkeypatch.setattr(Run, "after_rollout", crash_after_three)
    with pytest.raises(KeyboardInterrupt):
        run(cfg, out)
    assert json.loads((out / "meta.json").read_text())["status"] == "interrupted"
    monkeypatch.setattr(Run, "after_rollout", original)
    run(cfg, out)
    meta = json.loads((out / "meta.json").read_text())
    assert meta["status"] == "finished" and meta["attempts"] == 2
    with open(out / "curriculum.csv") as f:
        rows = list(csv.DictReader(f))
    cur = pd.DataFrame(rows).astype({"step": int, "worker": int, "episode": int})
    assert (cur.step > 0).all()
    for _, g in cur.groupby("worker"):
        assert list(g.episode) == list(range(1, len(g) + 1))  # no gap, no duplicate
        assert g.step.is_monotonic_increasing
    assert cur.step.max() > 3 * 1024  # it did continue past the crash
    ev = pd.read_csv(out / "eval.csv")
    assert ev.step.is_unique and ev.step.is_monotonic_increasing and ev.step.iloc[-1] == 8192


@pytest.mark.parametrize("override, message", [
    ("workers=0", "config error: workers=0 is invalid; allowed: an integer >= 1"),
    ("total_steps=-5", "config error: total_steps=-5 is invalid; allowed: an integer >= 1"),
    ("progression.formulation=bogus",
     "config error: progression=friction (Friction): formulation must be one of "
     "['monotonic', 'sampling', 'speed'], got 'bogus'"),
    ("progression.min_interval=0",
     "config error: progression=friction (Friction): min_interval must be an integer >= 1, "
     "got 0"),
    ("vec_env=threads", "config error: vec_env='threads' is invalid; allowed: ['dummy', 'subproc']"),
    ("seed=-1", "config error: seed=-1 is invalid; allowed: an integer >= 0"),
    ("domain.target_performance=-1",
     "config error: domain.target_performance=-1 is invalid; allowed: a number > "
     "domain.initial_performance (0.0)"),
    ("noise=local ~noise.sigma",
     "config error: noise=local: noise 'local' takes ['n', 'sigma'], got ['n']"),
    ("+progresion=friction",
     "config error: 'progresion' is not a key of the config; did you mean 'progression'? "
     "(a group is chosen without +: progression=friction)"),
    ("budget=plateau", "config error: budget=plateau: domain gridworld gives it no steps "
     "(domain.budgets.plateau; its budgets: smoke, quick, long); or give total_steps=<n>"),
    ("progression.name=cosine",
     "config error: progression.name='cosine' is invalid; allowed: ['alp_gmm', "
     "'exponential', 'friction', 'linear', 'none', 'plr', 'schedule', 'spdl', 'uniform']"),
])
def test_bad_config_fails_with_one_clear_line(compose_cfg, override, message):
    cfg = compose_cfg(*override.split())
    with pytest.raises(ConfigError) as e:
        validate(cfg)
    assert str(e.value) == message


def _cli(*args, cwd=REPO, timeout=300):
    flags = [a for a in args if a.startswith("-")]
    overrides = [a for a in args if not a.startswith("-")]
    return subprocess.run([sys.executable, "train.py", *flags, "progress_bar=false", *overrides],
                          cwd=cwd,
                          capture_output=True, text=True, timeout=timeout)


def test_cli_bad_value_exits_with_one_line(tmp_path):
    r = _cli("workers=0", f"out_dir={tmp_path}/x")
    assert r.returncode == 2
    assert r.stderr.strip().splitlines()[-1].startswith("config error: workers=0")
    assert not (tmp_path / "x").exists()   # Hydra's folder of a job that never ran: gone


def test_a_config_error_leaves_a_folder_that_holds_a_run_as_it_was(tmp_path):
    from runner.folder import drop_unstarted
    (tmp_path / "run/.hydra").mkdir(parents=True)
    (tmp_path / "run/train.log").write_text("")
    (tmp_path / "run/config.yaml").write_text("seed: 0\n")
    assert not drop_unstarted(tmp_path / "run") and (tmp_path / "run/config.yaml").exists()
    (tmp_path / "run/config.yaml").unlink()
    assert drop_unstarted(tmp_path / "run") and not (tmp_path / "run").exists()


def test_cli_run_writes_hydra_folder(tmp_path):
    r = _cli("budget=smoke", f"out_dir={tmp_path}/run")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "run/.hydra/config.yaml").exists()
    assert "final success on the target task" in r.stdout


@pytest.mark.parametrize("launcher", ["joblib", "submitit_local"])
def test_two_job_sweep(tmp_path, launcher):
    extra = ["hydra.launcher.n_jobs=2"] if launcher == "joblib" else ["hydra.launcher.timeout_min=10"]
    r = _cli("-m", "budget=smoke", "seed=0,1", f"hydra/launcher={launcher}", *extra,
             f"hydra.sweep.dir={tmp_path}/sweep", "vec_env=subproc" if launcher == "joblib" else "vec_env=dummy")
    assert r.returncode == 0, r.stderr[-3000:]
    for seed in (0, 1):
        meta = tmp_path / f"sweep/gridworld/friction_sampling/seed={seed}/meta.json"
        assert json.loads(meta.read_text())["status"] == "finished"


def test_a_folder_another_process_trains_is_left_to_it(compose_cfg, tmp_path):
    """Two sweeps over overlapping seeds: the one that finds a run folder held skips it
    and trains the rest; a single run stops with one line."""
    out = tmp_path / "sweep/gridworld/friction_sampling/seed=0"
    with held(out):  # a lock of its own open file, as another process holds it
        with pytest.raises(FolderBusy, match=r"seed=0: another process is training"):
            run(compose_cfg("budget=smoke", "domain=gridworld"), out)
        r = _cli("-m", "budget=smoke", "seed=0,1", f"hydra.sweep.dir={tmp_path}/sweep")
        single = _cli("budget=smoke", f"out_dir='{out}'")
    assert r.returncode == 0, r.stderr[-3000:]
    assert "skipped: " in r.stderr and not (out / "meta.json").exists()
    assert json.loads((out.with_name("seed=1") / "meta.json").read_text())["status"] == "finished"
    assert single.returncode == 2 and "another process is training" in single.stderr
    # let go: the folder trains
    run(compose_cfg("budget=smoke", "domain=gridworld"), out)
    assert json.loads((out / "meta.json").read_text())["status"] == "finished"


def test_the_multiprocessing_sweep_trains_each_domain_with_its_own_workers():
    """The table's methods carry their worker counts: the one-worker methods set one, the
    others keep the domain's, resolved in each job (the point maze's multi-worker runs
    are Table 5's 8-worker runs, not new 4-worker ones)."""
    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    from runner.compose import CONF, compose_all
    exp = "+experiment=table_multiprocessing"
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        params = OmegaConf.to_container(
            compose("config", [exp], return_hydra_config=True).hydra.sweeper.params, resolve=True)
    counts = {}
    for domain in params["domain"].split(","):
        jobs = compose_all([exp, f"domain={domain}", f"method={m}"]
                           for m in params["method"].split(","))
        counts[domain] = jobs[0].domain.workers
        assert {j.method: j.workers for j in jobs} == {
            "friction_sampling": counts[domain], "friction_sampling_w1": 1,
            "exponential": counts[domain], "exponential_w1": 1}, domain
    assert counts["point_maze"] == 8 and counts["gridworld"] == 4


@pytest.mark.slow
def test_friction_learns_the_grid_world_where_the_target_alone_does_not(compose_cfg, tmp_path):
    """The curriculum beats the target task alone (about 2 minutes; `make test-full`)."""
    friction = run(compose_cfg("domain=gridworld", "progression=friction",
                               "total_steps=150000"), tmp_path / "f")
    target = run(compose_cfg("domain=gridworld", "progression=none", "total_steps=150000"),
                 tmp_path / "t")
    assert friction == 1.0 and target < friction


def test_every_parameter_a_run_builds_with_is_in_its_config(compose_cfg, tmp_path):
    """Nothing a run builds takes a default from code: its config.yaml records it."""
    from baselines.rcg import ProgressReplay
    from curriculum.noise import PARAMS
    from curriculum.parallel import exponential_slopes
    from runner.config import noise_for, seeds
    from runner.rcg import RCGPlugin, iteration_plan
    for kind, params in PARAMS.items():
        cfg = compose_cfg(f"noise={kind}")
        assert set(cfg.noise) - {"kind"} == set(params), kind
        if kind != "none":
            noise_for(cfg)  # builds from the config's values alone
    cfg = compose_cfg("domain=point_maze", "method=exponential")
    assert [p.s for p in worker_progressions(cfg)] == exponential_slopes(
        cfg.workers, cfg.progression.s_min, cfg.progression.s_max)
    cfg = compose_cfg("domain=gridworld", "baseline=rcg", "baseline.n_states=300")
    s = seeds(cfg.seed, cfg.workers)
    algo = RCGPlugin(cfg, tmp_path, s["env"], s["progression"][0]).algo
    b = cfg.baseline
    # the starts per iteration: the configured ones, or fewer where the budget's iterations
    # would measure too few of them (runner.rcg.iteration_plan, from the config alone)
    plan = iteration_plan(cfg)
    assert (algo.n_new, algo.n_old) == (plan["n_new"], plan["n_old"])
    assert plan["n_new"] <= b.n_new and plan["n_old"] <= b.n_old
    assert (algo.n_states, algo.base_walk_length, algo.max_walk_length,
            algo.low, algo.high, algo.min_rollouts, algo.n_replay_seeds) == (
        b.n_states, b.walk_length, b.max_walk_length, b.low, b.high,
        b.min_rollouts, b.n_replay_seeds)
    assert isinstance(algo.replay, ProgressReplay)
    assert (algo.replay.keep_low, algo.replay.keep_high, algo.replay.alpha) == (
        b.replay_keep_low, b.replay_keep_high, b.replay_alpha)


def test_a_domain_can_train_with_a_small_cnn(compose_cfg, tmp_path):
    """Predator-prey's own PPO (docs/design.md, "PPO"): the CNN, and γ 0.95 for PPO and
    for the reward normaliser alike."""
    cfg = compose_cfg("domain=predator_prey", "method=target", "budget=smoke",
                      "domain.ppo.features_extractor={name: small_cnn, features_dim: 32}")
    run(cfg, tmp_path / "r", quiet=True)
    from stable_baselines3 import PPO

    from runner.ppo import build_venv, worker_factories
    model = PPO.load(tmp_path / "r/model.zip", device="cpu")
    assert type(model.policy.features_extractor).__name__ == "SmallCNN"
    assert model.gamma == 0.95 and cfg.ppo.gamma == 0.99
    venv = build_venv(cfg, worker_factories(cfg))
    assert venv.gamma == 0.95
    venv.close()
    with pytest.raises(ConfigError) as e:
        validate(compose_cfg("ppo.features_extractor={name: big_cnn}"))
    assert str(e.value) == ("config error: ppo.features_extractor={'name': 'big_cnn'} is "
                            "invalid; allowed: null or {name: one of ['small_cnn'], ...}")


def test_cli_out_dir_naming_a_file_is_one_line(compose_cfg, tmp_path):
    (tmp_path / "afile").write_text("")
    r = _cli("budget=smoke", f"out_dir={tmp_path}/afile")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "is a file, not a folder" in r.stderr
    with pytest.raises(ConfigError, match="is a file, not a folder"):
        run(compose_cfg("budget=smoke"), tmp_path / "afile/x")


def test_a_maze_run_starts_without_the_mujoco_stacks_notices(tmp_path):
    r = _cli("domain=point_maze", "budget=smoke", f"out_dir={tmp_path}/run")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "Adroit" not in r.stderr and "[absl]" not in r.stderr + r.stdout


def test_torch_mkldnn_false_trains_without_onednn(compose_cfg, tmp_path):
    """``torch_mkldnn=false`` turns oneDNN off for the run (predator-prey's CNN then
    computes with ATen's kernels, docs/design.md, "Platform")."""
    import torch

    from runner.run import run
    before = torch.backends.mkldnn.enabled
    try:
        run(compose_cfg("budget=smoke", "torch_mkldnn=false"), tmp_path / "r", quiet=True)
        assert torch.backends.mkldnn.enabled is False
        assert "torch_mkldnn: false" in (tmp_path / "r" / "config.yaml").read_text()
    finally:
        torch.backends.mkldnn.enabled = before
