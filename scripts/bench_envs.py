"""Raw environment throughput: steps/s per domain with random actions (pre-drawn, so
the sampling is not timed), resets included, median of several runs.

    python scripts/bench_envs.py [--repeats 5] [--steps N]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import envs


def plan(name: str) -> tuple[int, int]:
    """Steps per run and the target steps/s, from the domain's ``bench`` entry."""
    b = envs.domain_config(name).bench
    return int(b.steps), int(b.target)


def random_actions(space, n, rng):
    if hasattr(space, "n"):
        return rng.integers(space.n, size=n)
    return rng.uniform(space.low, space.high, size=(n, *space.shape)).astype(space.dtype)


def bench(name: str, steps: int, repeats: int) -> float:
    env = envs.make(name)
    env.set_task(envs.domain_mapping(name)(0.5))
    acts = random_actions(env.action_space, steps, np.random.default_rng(0))
    rates = []
    for k in range(repeats):
        env.reset(seed=k)
        t0 = time.perf_counter()
        for a in acts:
            _, _, term, trunc, _ = env.step(a)
            if term or trunc:
                env.reset()
        rates.append(steps / (time.perf_counter() - t0))
    env.close()
    return statistics.median(rates)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--scale", type=float, default=1.0, help="multiply the steps per run")
    ap.add_argument("--domains", nargs="*", default=list(envs.BUILT_IN))
    args = ap.parse_args(argv)
    print(f"{'domain':<24}{'steps/s (median)':>18}{'target':>10}  ok")
    for name in args.domains:
        steps, target = plan(name)
        rate = bench(name, max(100, int(steps * args.scale)), args.repeats)
        print(f"{name:<24}{rate:>18,.0f}{target:>10,}  {'yes' if rate >= target else 'NO'}")


if __name__ == "__main__":
    main()
