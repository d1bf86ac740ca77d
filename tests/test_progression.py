import math
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from curriculum.progression import (PROGRESSIONS, Constant, Exponential, Friction, Linear,
                                    Schedule, Uniform, make_progression, register)

perf_seq = st.lists(st.floats(-10, 10, allow_nan=False), min_size=1, max_size=200)


def test_linear_values():
    p = Linear(t_end=200)
    assert [p.complexity(t) for t in (0, 50, 100, 200, 1000)] == [0.0, 0.25, 0.5, 1.0, 1.0]


@pytest.mark.parametrize("s", [1.0, 0.5, -1.0, -0.25])
def test_exponential_hand_computed(s):
    p = Exponential(t_end=100, s=s)
    for t in (0, 25, 50, 75, 100, 150):
        x = min(t / 100, 1.0)
        expected = (1 - math.exp(-x / s)) / (1 - math.exp(-1 / s))
        assert p.complexity(t) == pytest.approx(expected, abs=1e-12)


def test_exponential_known_points():
    # s = 1 at x = 0.5: (1 - e^-0.5) / (1 - e^-1) = 0.622459...
    assert Exponential(10, 1.0).complexity(5) == pytest.approx(0.6224593312, abs=1e-9)
    # negative s starts slowly: s = -1 at x = 0.5: (1 - e^0.5) / (1 - e) = 0.377540...
    assert Exponential(10, -1.0).complexity(5) == pytest.approx(0.3775406688, abs=1e-9)
    assert Exponential(10, 0.3).complexity(5) > 0.5 > Exponential(10, -0.3).complexity(5)


@pytest.mark.parametrize("s", [1e6, -1e6])
def test_exponential_tends_to_linear(s):
    e, lin = Exponential(1000, s), Linear(1000)
    for t in range(0, 1001, 37):
        assert abs(e.complexity(t) - lin.complexity(t)) < 1e-6


def test_friction_hand_worked_sequence():
    # interval 2, initial 0, target 1 -> m g = 1. Window starts [0, 0].
    f = Friction(interval=2, target_performance=1.0, formulation="speed")
    m = Friction(interval=2, target_performance=1.0, formulation="monotonic")
    expected_speed = []
    # p=0.4: mu=(0.4-0)/2=0.2 -> s=0.8 ; window [0, .4]
    # p=1.0: mu=(1.0-0)/2=0.5 -> s=0.3 ; window [.4, 1]
    # p=0.0: mu=(0-0.4)/2=-0.2 -> s=0.5 ; window [1, 0]
    # p=2.0: mu=(2-1)/2=0.5 -> s=0.0 ; window [0, 2]
    # p=0.0: mu=(0-0)/2=0 -> s=0.0
    # p=-4.0: mu=(-4-2)/2=-3 -> s=clip(3)=1.0
    for p, s in [(0.4, 0.8), (1.0, 0.3), (0.0, 0.5), (2.0, 0.0), (0.0, 0.0), (-4.0, 1.0)]:
        f.update(p)
        m.update(p)
        expected_speed.append(s)
        assert f.speed == pytest.approx(s)
        assert f.complexity(0) == pytest.approx(1 - s)
    assert m.min_speed == 0.0 and m.complexity(0) == 1.0
    assert [round(x, 12) for x in f.window] == [0.0, -4.0]


def test_friction_moves_from_first_episode():
    f = Friction(interval=50, target_performance=1.0, initial_performance=0.0)
    f.update(1.0)
    assert f.speed < 1.0


@settings(max_examples=200, deadline=None)
@given(perf_seq, st.integers(1, 20), st.sampled_from(["sampling", "monotonic", "speed"]))
def test_progressions_stay_in_unit_interval(perfs, interval, formulation):
    f = Friction(interval, target_performance=3.0, initial_performance=-1.0,
                 formulation=formulation, seed=0)
    for p in perfs:
        f.update(p)
        assert 0.0 <= f.complexity(0) <= 1.0
        assert 0.0 <= f.min_speed <= f.speed <= 1.0


@given(st.integers(0, 10**7), st.floats(1, 1e6), st.floats(-50, 50).filter(lambda s: abs(s) > 1e-3))
def test_fixed_progressions_in_unit_interval(t, t_end, s):
    assert 0.0 <= Linear(t_end).complexity(t) <= 1.0
    assert 0.0 <= Exponential(t_end, s).complexity(t) <= 1.0


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(0, 1, allow_nan=False), min_size=1, max_size=100),
       st.integers(1, 10), st.floats(-1, 1), st.floats(0.5, 5))
def test_friction_theorem(perfs, interval, initial, gap):
    """With no clipping, 1 - speed = (window mean - initial) / (target - initial): speed
    reaches 0 exactly when the window mean exceeds initial by target - initial."""
    target = initial + gap
    f = Friction(interval, target, initial, formulation="speed")
    # Scale performances so the speed never clips: stay within (initial, target).
    for p in perfs:
        f.update(initial + 0.99 * gap * p)
        window_mean = float(np.mean(f.window))
        assert f.speed == pytest.approx(1 - (window_mean - initial) / gap, abs=1e-9)
    # Fill the window with exactly the target: the speed lands on 0.
    for _ in range(interval):
        f.update(target)
    assert f.speed == pytest.approx(0.0, abs=1e-9)


@settings(max_examples=100, deadline=None)
@given(perf_seq, st.integers(1, 10), st.integers(0, 2**31))
def test_sampling_lies_between_speed_bounds(perfs, interval, seed):
    f = Friction(interval, 5.0, 0.0, "sampling", seed=seed)
    for p in perfs:
        f.update(p)
        for _ in range(3):
            c = f.complexity(0)
            assert 1 - f.speed - 1e-12 <= c <= 1 - f.min_speed + 1e-12


@given(st.lists(st.floats(0, 1), min_size=5, max_size=50), st.floats(0.01, 1))
def test_performance_drop_raises_speed(perfs, drop):
    f = Friction(5, 2.0, 0.0, "speed")
    for p in perfs:
        f.update(p)
    # The next update compares against the oldest value in the window.
    oldest = f.window[0]
    before = f.speed
    f.update(oldest - drop)
    # the speed rises by m g x drop / interval (m g = 1 / (target - initial) = 0.5),
    # clipped at its start value 1
    assert f.speed == pytest.approx(min(1.0, before + 0.5 * drop / 5), abs=1e-12)
    if before < 1.0 - 0.5 * drop / 5:
        assert f.speed > before


@given(perf_seq)
def test_monotonic_never_decreases(perfs):
    f = Friction(3, 4.0, 0.0, "monotonic")
    last = f.complexity(0)
    for p in perfs:
        f.update(p)
        assert f.complexity(0) >= last
        last = f.complexity(0)


@settings(max_examples=50, deadline=None)
@given(perf_seq, perf_seq, st.integers(1, 8))
def test_state_dict_round_trip_continues_identically(first, second, interval):
    a = Friction(interval, 3.0, 0.0, "sampling", seed=7)
    for p in first:
        a.update(p)
        a.complexity(0)
    b = Friction(interval, 3.0, 0.0, "sampling", seed=99)
    b.load_state_dict(a.state_dict())
    c = pickle.loads(pickle.dumps(a))
    for p in second:
        for x in (a, b, c):
            x.update(p)
        ca, cb, cc = a.complexity(0), b.complexity(0), c.complexity(0)
        assert ca == cb == cc
        assert a.speed == b.speed == c.speed


def test_fixed_progressions_pickle():
    for p in (Linear(10), Exponential(10, 0.5), Constant()):
        q = pickle.loads(pickle.dumps(p))
        q.load_state_dict(p.state_dict())
        assert q.complexity(3) == p.complexity(3)


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: Linear(0), "t_end must be > 0, got 0.0"),
        (lambda: Exponential(-5, 1), "t_end must be > 0, got -5.0"),
        (lambda: Exponential(10, 0), "s must be non-zero, got 0"),
        (lambda: Friction(0, 1.0), "interval must be an integer >= 1, got 0"),
        (lambda: Friction(2.5, 1.0), "interval must be an integer >= 1, got 2.5"),
        (lambda: Friction(5, 0.0, 0.0),
         "target_performance must be > initial_performance, got 0.0 <= 0.0"),
        (lambda: Friction(5, -1.0, 0.0),
         "target_performance must be > initial_performance, got -1.0 <= 0.0"),
        (lambda: Friction(5, 1.0, formulation="bogus"),
         "formulation must be one of ['monotonic', 'sampling', 'speed'], got 'bogus'"),
        (lambda: Constant(1.5), "value must lie in [0, 1], got 1.5"),
        (lambda: Schedule([0.5], [3]), "starts must begin at 0 and increase, got [3.0]"),
        (lambda: Schedule([0.5, 1.0], [0, 0]),
         "starts must begin at 0 and increase, got [0.0, 0.0]"),
        (lambda: Schedule([0.5, 1.0], [0]),
         "complexities and starts must be non-empty and of equal length"),
        (lambda: Schedule([1.5], [0]), "complexities must lie in [0, 1], got [1.5]"),
    ],
)
def test_bad_arguments_raise_at_construction(build, message):
    with pytest.raises(ValueError) as e:
        build()
    assert str(e.value) == message


def test_unknown_progression_names_the_registered_ones():
    with pytest.raises(ValueError) as e:
        make_progression("cosine")
    assert str(e.value) == (f"progression must be one of {sorted(PROGRESSIONS)}, "
                            "got 'cosine'")


def test_schedule_steps_through_its_complexities():
    s = Schedule([0.0, 0.25, 1.0], [0, 100, 250])
    got = [s.complexity(t) for t in (0, 99, 100, 249, 250, 10_000)]
    assert got == [0.0, 0.0, 0.25, 0.25, 1.0, 1.0]
    s.update(3.0)  # performance is ignored
    assert s.complexity(150) == 0.25
    # from a config, starts count total env steps shared by the workers
    two = Schedule.from_config({"name": "schedule", "complexities": [0.5, 1.0],
                                "starts": [0, 400]}, 2, [None, None])
    assert len(two) == 2 and two[0] is not two[1]
    assert [two[0].complexity(t) for t in (199, 200)] == [0.5, 1.0]


def test_every_registered_progression_builds_per_worker_from_plain_dicts():
    run = {"worker_steps": 1000.0, "initial_performance": 0.0, "target_performance": 1.0}
    configs = {
        "none": {}, "uniform": {}, "linear": {"t_end_fraction": 0.8},
        "exponential": {"t_end_fraction": 0.8, "s_min": 0.2, "s_max": 2.0},
        "friction": {"formulation": "sampling", "min_interval": 10, "ratio": None},
        "schedule": {"complexities": [0.5], "starts": [0]},
        "alp_gmm": {"fit_every": 250}, "spdl": {"update_every": 40},
        "plr": {"buffer_size": 100, "min_fill": 10},
    }
    assert set(configs) == set(PROGRESSIONS)
    for name, cfg in configs.items():
        built = PROGRESSIONS[name].from_config({"name": name, "label": name, **cfg}, 4,
                                               [1, 2, 3, 4], **run)
        assert len(built) == 4 and len({id(p) for p in built}) == 4, name
        assert all(isinstance(p, PROGRESSIONS[name]) and p.name == name for p in built)
    assert [p.interval for p in Friction.from_config(configs["friction"], 4, [1, 2, 3, 4],
                                                     **run)] == [10, 14, 21, 30]
    with pytest.raises(ValueError, match="registered already"):
        register("friction")(Linear)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_update_rejects_non_finite(bad):
    for p in (Friction(3, 1.0), Linear(10), Constant()):
        with pytest.raises(ValueError) as e:
            p.update(bad)
        assert str(e.value) == f"performance must be finite, got {bad!r}"


def test_negative_t_raises():
    for p in (Friction(3, 1.0), Linear(10), Exponential(10, 1.0), Constant()):
        with pytest.raises(ValueError, match=r"^t must be >= 0, got -1$"):
            p.complexity(-1)


def test_uniform_draws_fresh_complexities_and_round_trips():
    u = Uniform(seed=3)
    first = [u.complexity(t) for t in range(200)]
    assert all(0.0 <= c <= 1.0 for c in first) and len(set(first)) == 200
    assert 0.4 < np.mean(first) < 0.6
    u.update(5.0)  # performance is ignored
    v = make_progression("uniform", seed=99)
    v.load_state_dict(pickle.loads(pickle.dumps(u)).state_dict())
    assert [u.complexity(0) for _ in range(5)] == [v.complexity(0) for _ in range(5)]
