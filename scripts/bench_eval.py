"""Batched against sequential evaluation, in one process: the wall time of one
evaluation of an untrained PPO policy (the episodes run to the cap, the slow case) on
each domain, one episode after another vs all side by side (one ``predict`` per step),
alternated so machine noise hits both alike, and the wall time of a whole training run
with each (default: a quick point-maze target-only run; the ratio of one run, the two
runs side by side in two processes).

    python scripts/bench_eval.py [--repeats 3] [--domains point_maze ant_maze]
                                 [--run "domain=point_maze method=target budget=quick"]
                                 [--no-run]
"""

from __future__ import annotations

import argparse
import shlex
import statistics
import tempfile
import time
from pathlib import Path

import torch
from stable_baselines3 import PPO

from runner.compose import compose
from runner.config import validate
from runner.evaluation import Evaluator
from runner.ppo import build_venv, ppo_kwargs, worker_factories

torch.set_num_threads(1)


def timed(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def one_evaluation(domain: str, repeats: int) -> dict:
    cfg = compose(f"domain={domain}", "method=target", "workers=1")
    setup = validate(cfg)
    venv = build_venv(cfg, worker_factories(cfg, setup))
    model = PPO("MlpPolicy", venv, device="cpu", seed=0, verbose=0, **ppo_kwargs(setup.ppo))
    evaluate = Evaluator(cfg, setup.seeds["eval"])
    times = {False: [], True: []}
    metric = {}
    for _ in range(repeats + 1):  # the first round builds the kept envs: not timed
        for batched in (False, True):
            evaluate.batched = batched
            t = timed(lambda: metric.__setitem__(batched, evaluate(model)["metric"]))
            times[batched].append(t)
    venv.close()
    seq, bat = (statistics.median(times[b][1:]) for b in (False, True))
    return {"domain": domain, "episodes": evaluate.episodes, "sequential": seq,
            "batched": bat, "metric": metric}


def _timed_run(overrides: list[str], batched: bool, out: str) -> float:
    from runner.run import run
    Evaluator.batched = batched
    cfg = compose(*overrides, "progress_bar=false")
    return timed(lambda: run(cfg, Path(out), quiet=True))


def whole_run(overrides: list[str]) -> dict:
    """The same run evaluated one episode after another and side by side, in two
    processes at once, so that whatever else loads the machine slows both alike."""
    from concurrent.futures import ProcessPoolExecutor
    with tempfile.TemporaryDirectory() as tmp, ProcessPoolExecutor(2) as pool:
        jobs = {b: pool.submit(_timed_run, overrides, b, f"{tmp}/{b}") for b in (False, True)}
        return {b: job.result() for b, job in jobs.items()}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--domains", nargs="*", default=["gridworld", "point_maze", "ant_maze",
                                                       "predator_prey", "hfo"])
    ap.add_argument("--run", default="domain=point_maze method=target budget=quick seed=0")
    ap.add_argument("--no-run", action="store_true", help="skip the whole-run timing")
    args = ap.parse_args(argv)
    print(f"{'domain':<16}{'episodes':>9}{'sequential s':>14}{'batched s':>11}{'speed-up':>10}")
    for domain in args.domains:
        r = one_evaluation(domain, args.repeats)
        print(f"{domain:<16}{r['episodes']:>9}{r['sequential']:>14.3f}{r['batched']:>11.3f}"
              f"{r['sequential'] / r['batched']:>9.1f}x", flush=True)
    if not args.no_run:
        t = whole_run(shlex.split(args.run))
        print(f"whole run ({args.run}): sequential {t[False]:.0f} s, batched {t[True]:.0f} s,"
              f" speed-up {t[False] / t[True]:.2f}x")


if __name__ == "__main__":
    main()
