"""What predator-prey's rules let a policy survive on the target task: scripted policies
under today's rules and under the variants the env offers (a health cap, food that does
not come back, a faster predator), so that what the paper's numbers imply (all its methods
between 216 and 250 steps, tight intervals) can be read from the rules alone:

    python scripts/predator_prey_rules.py [--episodes 100]

Policies: held still (the agent that does nothing), uniformly random moves, flee only
(keep away from the predator) and flee-and-forage (``envs.scripted.FleeAndForage``).
Prints one line per rule set and policy: mean ± sd survival, min and max, the share of
episodes to the 1,000-step cap, and catches per episode."""

from __future__ import annotations

import argparse

import numpy as np

from envs.predator_prey import PredatorPrey
from envs.scripted import FleeAndForage

# the rule sets measured: name -> (env keyword arguments, target-task overrides); today's
# rules first
RULES = {
    "today (no cap)": ({}, {}),
    "max_health 100": ({"max_health": 100}, {}),
    "food not respawned": ({"food_respawn": False}, {}),
    "max_health 100, food not respawned": ({"max_health": 100, "food_respawn": False}, {}),
    "food not respawned, 12% food": ({"food_respawn": False}, {"food_share": 0.12}),
    "max_health 100, food not respawned, 12% food": (
        {"max_health": 100, "food_respawn": False}, {"food_share": 0.12}),
    "predator 2 cells a step": ({"predator_moves": 2}, {}),
    "predator 1.1 cells a step": ({"predator_moves": 1.1}, {}),
    "max_health 100, predator 1.1 cells a step": ({"max_health": 100, "predator_moves": 1.1}, {}),
    "max_health 100, predator 1.02 cells a step": ({"max_health": 100, "predator_moves": 1.02}, {}),
    "catches when adjacent": ({"catch_distance": 1}, {}),
    "max_health 100, catches when adjacent": ({"max_health": 100, "catch_distance": 1}, {}),
}


def policies(seed: int) -> dict:
    rng = np.random.default_rng(seed)
    return {"held still": (lambda obs: 0, {"hold_agent": True}),
            "random": (lambda obs: int(rng.integers(4)), {}),
            "flee only": (FleeAndForage(forage=False), {}),
            "flee and forage": (FleeAndForage(), {})}


def episode(env, policy, seed: int) -> tuple[int, int]:
    """(steps survived, catches)."""
    obs, _ = env.reset(seed=seed)
    catches, done = 0, False
    while not done:
        obs, _, terminated, truncated, info = env.step(policy(obs))
        catches += bool(info["caught"])
        done = terminated or truncated
    return env.steps, catches


def measure(rules: dict, task: dict, episodes: int, seed: int = 0) -> list[dict]:
    rows = []
    for name, (policy, extra) in policies(seed).items():
        env = PredatorPrey(**rules, **extra)   # its own task, the target, unless overridden
        env.set_task(task)
        got = np.array([episode(env, policy, seed + k) for k in range(episodes)])
        steps, catches = got[:, 0], got[:, 1]
        rows.append({"policy": name, "mean": steps.mean(), "sd": steps.std(ddof=1),
                     "min": int(steps.min()), "max": int(steps.max()),
                     "at_cap": float((steps >= env.max_steps).mean()),
                     "catches": catches.mean()})
    return rows


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--episodes", type=int, default=100)
    args = ap.parse_args(argv)
    out = {}
    for name, (rules, task) in RULES.items():
        out[name] = measure(rules, task, args.episodes)
        print(f"{name}:")
        for r in out[name]:
            print(f"  {r['policy']:<16} {r['mean']:7.1f} ± {r['sd']:6.1f} steps "
                  f"(min {r['min']}, max {r['max']}; {r['at_cap']:.0%} to the cap; "
                  f"{r['catches']:.2f} catches)")
    return out


if __name__ == "__main__":
    main()
