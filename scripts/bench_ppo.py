"""PPO training throughput with and without the curriculum wrapper, in one process,
alternating the two so machine noise hits both alike; prints the median steps/s of each
and their ratio (target: the wrapper costs at most 3%). Both run the PPO the runs use
(``runner.ppo.ppo_kwargs``, the domain's workers and reward normalisation, built by
``runner.ppo.build_venv``) on the target task (the wrapper holds the target-only
progression), so the episodes are the same and only the wrapper's own work differs.

    python scripts/bench_ppo.py [--steps 20480] [--repeats 3]

Then each teacher's overhead per step: whole runs (``runner.run.run``, the runner's own
training with its logs and, for PLR, its episode scoring) of Uniform, friction, ALP-GMM,
SPDL and PLR (per worker and shared) on the grid world, alternated, each evaluated once at
its end; their median steps/s and the ratio to Uniform's (the same draws' cost without a
teacher).
"""

from __future__ import annotations

import argparse
import functools
import statistics
import tempfile
import time
from pathlib import Path

import torch
from stable_baselines3 import PPO
from stable_baselines3.common.monitor import Monitor

import envs
from runner.compose import compose
from runner.config import ppo_settings
from runner.ppo import build_venv, ppo_kwargs, worker_factories

torch.set_num_threads(1)


def bare(domain: str, seed: int):
    env = Monitor(envs.make(domain))
    env.unwrapped.set_task(envs.domain_mapping(domain)(1.0))
    env.reset(seed=seed)
    return env


def rate(cfg, fns, steps: int) -> float:
    venv = build_venv(cfg, fns)
    model = PPO("MlpPolicy", venv, device="cpu", seed=0, verbose=0, **ppo_kwargs(ppo_settings(cfg)))
    t0 = time.perf_counter()
    model.learn(steps)
    out = model.num_timesteps / (time.perf_counter() - t0)
    venv.close()
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20480)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--domains", nargs="*", default=["gridworld", "point_maze"])
    args = ap.parse_args(argv)
    print(f"{'domain':<14}{'bare steps/s':>14}{'wrapped steps/s':>17}{'ratio':>8}")
    for domain in args.domains:
        cfg = compose(f"domain={domain}", "method=target")
        bare_fns = [functools.partial(bare, domain, i) for i in range(cfg.workers)]
        runs = {"bare": [], "wrapped": []}
        for _ in range(args.repeats):
            runs["bare"].append(rate(cfg, bare_fns, args.steps))
            runs["wrapped"].append(rate(cfg, worker_factories(cfg), args.steps))
        b, w = (statistics.median(runs[k]) for k in ("bare", "wrapped"))
        print(f"{domain:<14}{b:>14,.0f}{w:>17,.0f}{w / b:>8.3f}")
    teachers(args.steps, args.repeats)


TEACHERS = ("uniform", "friction_sampling", "alp_gmm", "spdl", "plr", "plr_shared")


def teachers(steps: int, repeats: int, domain: str = "gridworld") -> dict:
    """Median steps/s of whole runs per teacher, and the ratio to Uniform's."""
    from runner.run import run
    runs = {m: [] for m in TEACHERS}
    with tempfile.TemporaryDirectory() as tmp:
        run(compose(f"domain={domain}", "method=uniform", "budget=smoke", "progress_bar=false"),
            Path(tmp) / "warm-up", quiet=True)   # imports and first-call costs, untimed
        for k in range(repeats):
            for m in TEACHERS:
                cfg = compose(f"domain={domain}", f"method={m}", "budget=smoke",
                              f"total_steps={steps}", f"eval_from={steps}",
                              f"eval_every={steps}", "progress_bar=false")
                t0 = time.perf_counter()
                run(cfg, Path(tmp) / f"{m}_{k}", quiet=True)
                runs[m].append(steps / (time.perf_counter() - t0))
    rates = {m: statistics.median(v) for m, v in runs.items()}
    print(f"{'teacher':<18}{'steps/s':>10}{'vs uniform':>17}   ({domain}, whole runs)")
    for m, r in rates.items():
        print(f"{m:<18}{r:>10,.0f}{r / rates['uniform']:>17.3f}")
    return rates


if __name__ == "__main__":
    main()
