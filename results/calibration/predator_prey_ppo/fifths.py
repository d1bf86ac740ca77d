"""Predator-prey's PPO choice (docs/design.md, "PPO"): each run's mean training episode
length over the five fifths of its steps, and its evaluations on the target.

    python results/calibration/predator_prey_ppo/fifths.py

The runs (seed 1234; ``easiest_*``: the easiest task fixed, 200k steps):
    python train.py domain=predator_prey algorithm=target +progression.value=0.0 total_steps=200000 eval_every=50000 seed=1234 algo.gamma=<g> [algo.features_extractor={name:small_cnn,features_dim:128}]
``target_500k`` / ``friction_500k``: ``python train.py domain=predator_prey algorithm=<target|friction> seed=1234 budget=quick`` at the quick budget of then (500k), with γ 0.95 and the CNN; ``*_g0.9``: the same with ``total_steps=500000 domain.ppo.gamma=0.9``.
"""
from pathlib import Path

import numpy as np
import pandas as pd

for run in sorted(p for p in Path(__file__).parent.iterdir() if p.is_dir()):
    cur = pd.read_csv(run / "episodes.csv.gz")
    ev = pd.read_csv(run / "eval.csv")
    fifths = pd.cut(cur.step, np.linspace(0, cur.step.max(), 6), include_lowest=True)
    g = cur.groupby(fifths, observed=True)
    print(f"{run.name:16s} length {g.length.mean().round(1).tolist()}  complexity "
          f"{g.complexity.mean().round(2).tolist()}  eval {ev.metric.round(1).tolist()}")
