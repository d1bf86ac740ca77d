"""A progression and a domain defined here only, registered the documented way (a YAML
in a config folder of their own whose ``_target_`` / ``entry_point`` name this module),
train with ``budget=smoke`` and appear in the tables, labelled from their runs' config."""

import textwrap

import gymnasium as gym
import numpy as np
import pandas as pd
from gymnasium import spaces

from analysis import tables
from curriculum.progression import Progression
from runner.compose import compose
from runner.run import run


class Ramp(Progression):
    """c rises by ``step`` with every finished episode."""

    def __init__(self, step: float = 0.1):
        self.step, self.c = float(step), 0.0

    def complexity(self, t: int) -> float:
        return min(self.c, 1.0)

    def update(self, performance: float) -> None:
        super().update(performance)
        self.c += self.step


class Line(gym.Env):
    """Walk left to cell 0 from ``start_distance`` cells away; +1 on arrival."""

    def __init__(self, max_steps: int = 20):
        self.max_steps = max_steps
        self.observation_space = spaces.Box(0.0, 1.0, (1,), np.float32)
        self.action_space = spaces.Discrete(2)
        self.start = 10

    def set_task(self, params: dict) -> None:
        self.start = int(round(params["start_distance"]))

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.pos, self.steps = self.start, 0
        return np.array([self.pos / 10], np.float32), {}

    def step(self, action):
        self.pos = max(self.pos - 1 if action == 0 else min(self.pos + 1, 10), 0)
        self.steps += 1
        done = self.pos == 0
        return (np.array([self.pos / 10], np.float32), float(done), done,
                self.steps >= self.max_steps, {"is_success": done})


CONF = {
    "progression/ramp.yaml": """
        _target_: tests.test_extend.Ramp
        name: ramp
        label: ramp
        title: Ramp up
        step: 0.1
    """,
    "domain/line.yaml": """
        name: line
        entry_point: tests.test_extend:Line
        table: {label: Line walk, unit: "%", order: 7}
        env: {}
        mapping:
          start_distance: {easy: 1.0, hard: 10.0}
        performance: success
        initial_performance: 0.0
        target_performance: 1.0
        eval: {episodes: 4, metric: success, deterministic: false, threshold: 0.5}
        workers: 2
        friction: {min_interval: 5}
        budgets: {smoke: 512, quick: 512, paper: 512}
    """,
}


def test_a_progression_and_a_domain_defined_outside_train_and_are_tabled(tmp_path):
    conf = tmp_path / "conf"
    for name, text in CONF.items():
        (conf / name).parent.mkdir(parents=True, exist_ok=True)
        (conf / name).write_text(textwrap.dedent(text))
    runs = tmp_path / "outputs"
    for progression, domain in [("ramp", "line"), ("ramp", "gridworld"),
                                ("friction", "line")]:
        cfg = compose(f"hydra.searchpath=[file://{conf}]", f"domain={domain}",
                      f"progression={progression}", "budget=smoke", "progress_bar=false")
        run(cfg, runs / domain / cfg.method / "seed=0", quiet=True)
    log = pd.read_csv(runs / "line/ramp/seed=0/curriculum.csv")
    # the YAML's step reached the class: c = 0.1 per finished episode, capped at 1
    assert np.allclose(log.complexity, np.minimum(0.1 * (log.episode - 1), 1.0))
    tables.main(["--runs", str(runs), "--out", str(tmp_path / "results")])
    sota = (tmp_path / "results/tables/sota.md").read_text()
    ours = sota.split("## The paper")[0]
    head = next(line for line in ours.splitlines() if line.startswith("| Method |"))
    assert head.endswith("| Pred. Prey | Line walk | Env steps / T |")
    rows = {line.split(" | ")[0][2:]: line for line in ours.splitlines()
            if line.startswith("| ")}
    assert "Ramp up" in rows and "Friction-based (sampling)" in rows
    assert rows["Ramp up"].count("(1)") == 2  # its grid-world and line-walk cells
    assert "Line walk in percent" in sota
