import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analysis.collect import repo_config
from curriculum.mapping import Interpolate, Mapping, Switch
from curriculum.noise import make_noise
from curriculum.parallel import (area_above_diagonal, exponential_slopes,
                                 friction_intervals)
from curriculum.performance import Episode, get_performance


def test_interpolate_floats_and_ints():
    f = Interpolate(2.0, 10.0)
    assert [f(c) for c in (0, 0.25, 1)] == [2.0, 4.0, 10.0]
    i = Interpolate(1, 5)
    assert [i(c) for c in (0, 0.1, 0.125, 0.5, 1)] == [1, 1, 2, 3, 5]
    assert all(isinstance(i(c), int) for c in np.linspace(0, 1, 11))
    seq = Interpolate([0.0, 0.2], [0.0, 1.0])
    assert seq(0.5) == (0.0, 0.6)


def test_switch_and_mapping():
    m = Mapping({"offense_on_ball": Switch(True, False, at=0.2), "x": Interpolate(0.0, 1.0)})
    assert m(0.2) == {"offense_on_ball": True, "x": 0.2}
    assert m(0.21)["offense_on_ball"] is False
    with pytest.raises(ValueError, match=r"^c must lie in \[0, 1\], got 1.5$"):
        m(1.5)


def test_mapping_from_config():
    m = Mapping.from_config({"freeze": {"easy": 20, "hard": 2},
                             "food": {"easy": 0.3, "hard": 0.05},
                             "possession": {"easy": 1, "hard": 0, "at": 0.2}})
    assert m(0.0) == {"freeze": 20, "food": 0.3, "possession": 1}
    assert m(1.0) == {"freeze": 2, "food": 0.05, "possession": 0}
    with pytest.raises(ValueError) as e:
        Mapping.from_config({"freeze": {"easy": 20}})
    assert str(e.value) == ("mapping parameter 'freeze' needs keys easy, hard (and "
                            "optionally at); got ['easy']")


def run_noise(kind, seed):
    """The noise a run builds: its kind's parameters from conf/noise/<kind>.yaml."""
    params = {k: v for k, v in repo_config("noise", kind).items() if k != "kind"}
    return make_noise(kind, seed, **params)


@pytest.mark.parametrize("kind", ["none", "local", "global", "random"])
@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_noise_constraints(kind, seed):
    n = run_noise(kind, seed)
    assert n(0.0) == 0.0 and n(1.0) == 1.0
    x = np.linspace(0, 1, 501)
    y = n(x)
    assert np.all((y >= 0) & (y <= 1))
    if kind in ("none", "local", "global"):
        assert np.all(np.diff(y) >= -1e-12)


def test_noise_is_seeded_and_kinds_differ():
    x = np.linspace(0, 1, 101)
    assert np.array_equal(run_noise("local", 3)(x), run_noise("local", 3)(x))
    assert not np.array_equal(run_noise("local", 3)(x), run_noise("local", 4)(x))
    # global departs further from the diagonal than local, on average over seeds
    dev = {k: np.mean([np.abs(run_noise(k, s)(x) - x).max() for s in range(30)])
           for k in ("local", "global")}
    assert dev["global"] > dev["local"]


def test_noise_bad_kind_and_parameters():
    with pytest.raises(ValueError) as e:
        make_noise("pink")
    assert str(e.value) == ("noise kind must be one of ['global', 'local', 'none', "
                            "'random'], got 'pink'")
    with pytest.raises(ValueError) as e:
        make_noise("local", 0, n=40, width=2)
    assert str(e.value) == "noise 'local' takes ['n', 'sigma'], got ['n', 'width']"
    # a value left out takes the runs' own
    assert make_noise("local", 0, n=40)(0.3) == make_noise("local", 0)(0.3)


def test_exponential_slopes_match_spec():
    assert exponential_slopes(1, 0.2, 2.0) == [1.0]
    s = exponential_slopes(4, 0.2, 2.0)
    assert s == pytest.approx([0.200, 0.335, 0.615, 2.000], abs=1e-3)
    areas = [area_above_diagonal(v) for v in s]
    assert np.allclose(np.diff(areas), np.diff(areas)[0])


def test_area_matches_numeric_integral():
    from scipy.integrate import quad

    from curriculum.progression import Exponential
    for s in (0.2, 0.7, 2.0):
        e = Exponential(1.0, s)
        num, _ = quad(lambda x: e.complexity(x) - x, 0, 1)
        assert area_above_diagonal(s) == pytest.approx(num, abs=1e-8)


def test_friction_intervals():
    assert friction_intervals(1, 20) == [20]
    assert friction_intervals(4, 20) == [20, 29, 42, 60]  # ratio 3 with 4 workers
    iv = friction_intervals(8, 10)
    assert iv[0] == 10 and iv[-1] == 100 and iv == sorted(iv)
    assert friction_intervals(3, 10, ratio=1) == [10, 10, 10]


@pytest.mark.parametrize("call, word", [
    (lambda: exponential_slopes(0, 0.2, 2.0), "n_workers"),
    (lambda: friction_intervals(0, 10), "n_workers"),
    (lambda: friction_intervals(4, 10, ratio=0.5), "ratio"),
    (lambda: friction_intervals(4, 0), "min_interval"),
])
def test_parallel_bad_arguments(call, word):
    with pytest.raises(ValueError, match=word):
        call()


def test_performance_functions():
    ep = Episode(ret=-30.0, length=12, success=False)
    assert get_performance("return")(ep) == -30.0
    assert get_performance("clipped_return")(ep) == 0.0
    assert get_performance("length")(ep) == 12.0
    assert get_performance("success")(Episode(1.0, 3, True)) == 1.0
    with pytest.raises(ValueError) as e:
        get_performance("reward")
    assert str(e.value) == ("performance must be one of ['clipped_return', 'length', "
                            "'return', 'success'], got 'reward'")


def test_the_librarys_defaults_are_the_runs_values():
    """make_noise and exponential_slopes default to what the config files give the runs."""
    from omegaconf import OmegaConf
    from curriculum.noise import DEFAULTS
    from curriculum.parallel import S_MAX, S_MIN
    from tests.conftest import REPO
    for kind in ("local", "global", "random"):
        conf = OmegaConf.to_container(OmegaConf.load(REPO / f"conf/noise/{kind}.yaml"))
        assert {k: v for k, v in conf.items() if k != "kind"} == DEFAULTS[kind]
    exp = OmegaConf.load(REPO / "conf/progression/exponential.yaml")
    assert (exp.s_min, exp.s_max) == (S_MIN, S_MAX)


def test_every_public_name_is_at_the_root_and_the_wrapper_loads_lazily():
    import subprocess
    import sys
    code = ("import sys, curriculum; assert 'gymnasium' not in sys.modules; "
            "assert all(hasattr(curriculum, n) for n in curriculum.__all__); "
            "assert 'gymnasium' in sys.modules; print(len(curriculum.__all__))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
