"""PPO training throughput with and without the curriculum wrapper, in one process,
alternating the two so machine noise hits both alike; prints the median steps/s of each
and their ratio (target: the wrapper costs at most 3%). Both train on the target task
(the wrapper holds the constant progression), so the episodes are the same and only the
wrapper's own work differs.

    python scripts/bench_ppo.py [--steps 20480] [--repeats 3]
"""

from __future__ import annotations

import argparse
import functools
import statistics
import time

import torch
from stable_baselines3 import PPO
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

import envs
from omegaconf import OmegaConf
from runner.ppo import make_worker

torch.set_num_threads(1)


def bare(domain: str, seed: int):
    env = Monitor(envs.make(domain))
    env.unwrapped.set_task(envs.domain_mapping(domain)(1.0))
    env.reset(seed=seed)
    return env


def wrapped(domain: str, seed: int):
    d = envs.domain_config(domain)
    return make_worker(domain, {}, {"kind": "none"}, OmegaConf.to_container(d.mapping),
                       d.performance, None, seed)


def rate(factory, domain: str, workers: int, steps: int) -> float:
    venv = DummyVecEnv([functools.partial(factory, domain, i) for i in range(workers)])
    model = PPO("MlpPolicy", venv, n_steps=256, batch_size=256, n_epochs=4, device="cpu",
                seed=0, verbose=0)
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
        workers = int(envs.domain_config(domain).workers)
        runs = {"bare": [], "wrapped": []}
        for _ in range(args.repeats):
            runs["bare"].append(rate(bare, domain, workers, args.steps))
            runs["wrapped"].append(rate(wrapped, domain, workers, args.steps))
        b, w = (statistics.median(runs[k]) for k in ("bare", "wrapped"))
        print(f"{domain:<14}{b:>14,.0f}{w:>17,.0f}{w / b:>8.3f}")


if __name__ == "__main__":
    main()
