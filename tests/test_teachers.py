"""ALP-GMM and SPDL on synthetic performance functions (no training), their interface,
their defaults' one home, and a smoke run of each on every domain."""

import inspect

import numpy as np
import pytest
from omegaconf import OmegaConf

from curriculum.progression import PROGRESSIONS, make_progression
from curriculum.teachers import ALPGMM, SPDL, beta_kl, beta_std
from runner.run import run
from tests.conftest import REPO

DOMAINS = ["gridworld", "predator_prey", "point_maze", "directional_point_maze",
           "ant_maze", "hfo"]


def drive(teacher, perf, n):
    """``n`` episodes: the teacher's c, then ``perf(c, episode)``; the draws."""
    draws = []
    for k in range(n):
        c = teacher.complexity(0)
        draws.append(c)
        teacher.update(perf(c, k))
    return np.array(draws)


def test_alp_gmm_concentrates_where_performance_changes():
    rising = lambda c, k: min(k / 2000, 1.0) if 0.4 <= c <= 0.6 else 0.0  # noqa: E731
    last = drive(make_progression("alp_gmm", seed=0), rising, 2000)[-500:]
    assert np.mean((last >= 0.4) & (last <= 0.6)) > 0.4


def test_spdl_moves_to_the_target_when_everything_succeeds_and_stays_when_nothing_does():
    high = drive(make_progression("spdl", seed=0), lambda c, k: 1.0, 5000)
    assert high[-200:].mean() > 0.8
    low = drive(make_progression("spdl", seed=0), lambda c, k: 0.0, 5000)
    assert low[-200:].mean() < 0.3


def test_spdl_stays_at_least_as_wide_as_its_target():
    """Success only at c < 0.3 (the grid world's early stage): a batch's importance-
    weighted mean rewards shrinking onto its own draws; the bound stops it at the
    target's deviation, and without it (a negligible min_std) it shrinks past."""
    easy = lambda c, k: float(c < 0.3)  # noqa: E731
    bounded = make_progression("spdl", seed=1)
    drive(bounded, easy, 4000)
    target_std = beta_std(50.0, 1.0)
    assert bounded.min_std == pytest.approx(target_std)
    assert beta_std(bounded.a, bounded.b) >= target_std - 1e-9
    loose = SPDL(min_std=1e-4, seed=1)
    drive(loose, easy, 4000)
    assert beta_std(loose.a, loose.b) < target_std
    with pytest.raises(ValueError, match="min_std"):
        SPDL(min_std=0.5)


@pytest.mark.parametrize("name", ["alp_gmm", "spdl", "plr"])
def test_draws_stay_in_the_unit_interval_and_state_round_trips(name):
    perf = lambda c, k: float(np.sin(7 * c + k / 300) > 0)  # noqa: E731
    a = make_progression(name, seed=4)
    assert np.all((drive(a, perf, 600) >= 0) & (drive(a, perf, 1) <= 1))
    twin = make_progression(name, seed=99)
    twin.load_state_dict(a.state_dict())
    assert np.array_equal(drive(a, perf, 400), drive(twin, perf, 400))


def test_performance_is_normalised_in_the_domains_units():
    t = SPDL(initial_performance=7.8, target_performance=175.0, seed=0)
    assert t.normalise(7.8) == 0.0 and t.normalise(175.0) == 1.0
    assert t.normalise(91.4) == pytest.approx(0.5) and t.normalise(1000.0) == 1.0


@pytest.mark.parametrize("build, message", [
    (lambda: ALPGMM(fit_every=1), "fit_every must be an integer >= 2, got 1"),
    (lambda: ALPGMM(k_max=1), "k_max must be an integer >= 2, got 1"),
    (lambda: ALPGMM(random_share=1.5), "random_share must lie in [0, 1], got 1.5"),
    (lambda: SPDL(kl_bound=0), "kl_bound must be > 0, got 0.0"),
    (lambda: SPDL(init_a=0.5), "init_a must be >= 1, got 0.5"),
    (lambda: SPDL(update_every=1), "update_every must be an integer >= 2, got 1"),
    (lambda: SPDL(target_performance=0.0),
     "target_performance must be > initial_performance, got 0.0 <= 0.0"),
    (lambda: ALPGMM().update(1.0), "update() before complexity(): no c was handed out"),
])
def test_bad_arguments_raise(build, message):
    with pytest.raises(ValueError) as e:
        build()
    assert str(e.value) == message


def test_beta_kl_is_zero_on_itself_and_positive_elsewhere():
    assert beta_kl(2.0, 3.0, 2.0, 3.0) == pytest.approx(0.0, abs=1e-12)
    assert beta_kl(1.0, 10.0, 50.0, 1.0) > beta_kl(1.0, 10.0, 2.0, 2.0) > 0


@pytest.mark.parametrize("name", ["alp_gmm", "spdl", "plr"])
def test_the_yaml_holds_the_librarys_defaults(name):
    cfg = OmegaConf.to_container(OmegaConf.load(REPO / f"conf/progression/{name}.yaml"))
    params = {k: p.default for k, p in inspect.signature(PROGRESSIONS[name]).parameters.items()
              if k not in ("initial_performance", "target_performance", "seed")}
    assert {k: v for k, v in cfg.items()
            if k not in ("name", "label", "title", "shared")} == params


@pytest.mark.parametrize("domain", DOMAINS)
@pytest.mark.parametrize("name", ["alp_gmm", "spdl", "plr"])
def test_each_teacher_trains_a_smoke_run_on_every_domain(compose_cfg, tmp_path, name, domain):
    cfg = compose_cfg(f"domain={domain}", f"method={name}", "budget=smoke")
    assert run(cfg, tmp_path / "r", quiet=True) >= 0
    assert cfg.method == name and (tmp_path / "r/curriculum.csv").exists()


def test_a_teachers_run_logs_its_state_and_plots_its_sampling(compose_cfg, tmp_path):
    import pandas as pd

    from analysis.plot_run import plot_run, sampling_heatmap
    cfg = compose_cfg("domain=gridworld", "method=spdl", "budget=smoke",
                      "total_steps=8192", "progression.update_every=10")
    run(cfg, tmp_path / "r", quiet=True)
    log = pd.read_csv(tmp_path / "r/teacher.csv")
    assert list(log.columns) == ["step", "worker", "episodes", "updates", "a", "b", "mean",
                                 "alpha"]
    assert set(log.worker) == set(range(cfg.workers)) and log.updates.max() >= 1
    cur = pd.read_csv(tmp_path / "r/curriculum.csv")
    density, edges, _ = sampling_heatmap(cur, 0)
    drew = density.sum(axis=0) > 0
    assert np.allclose(density.sum(axis=0)[drew], 1.0) and drew.any()
    assert plot_run(tmp_path / "r").exists()


def test_a_shared_teacher_learns_from_every_worker(compose_cfg, tmp_path):
    import pandas as pd

    from runner import ConfigError
    from runner.config import validate, worker_progressions
    cfg = compose_cfg("domain=gridworld", "method=alp_gmm", "progression.shared=true",
                      "progression.fit_every=20", "progression.bootstrap=20",
                      "budget=smoke", "total_steps=4096")
    handles = worker_progressions(cfg)
    assert len({id(h.teacher) for h in handles}) == 1
    run(cfg, tmp_path / "r", quiet=True)
    log = pd.read_csv(tmp_path / "r/teacher.csv")
    # one teacher, logged once a rollout: its state counts every worker's episodes
    assert set(log.worker) == {"shared"} and log.step.is_unique
    episodes = len(pd.read_csv(tmp_path / "r/curriculum.csv"))
    assert log.episodes.iloc[-1] == episodes
    with pytest.raises(ConfigError) as e:
        validate(compose_cfg("method=alp_gmm", "progression.shared=true", "vec_env=subproc"))
    assert str(e.value).startswith("config error: progression.shared=True is invalid")
