"""Batched and sequential evaluation measure the same thing: a trained run's policy
evaluated with its own protocol (stochastic actions, the run's episodes) over
``--repeats`` evaluation seeds both ways; prints each way's mean, their difference
with its 95% confidence interval (Welch), and whether the interval holds 0.

    python scripts/eval_agreement.py outputs/point_maze/exponential/seed=0 [...] [--repeats 10]

Each episode keeps its seed and start; only the order in which the policy's random
actions are drawn differs, so the two agree within sampling error or evaluation
changed (runs made with the sequential one could not then be reused)."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from scipy import stats

from analysis.policy import evaluations, load_policy


def agreement(run: Path, repeats: int) -> dict:
    import envs
    cfg, model = load_policy(run)
    det = bool(cfg.domain.eval.deterministic)

    def predict(obs):
        return model.predict(obs, deterministic=det)[0]
    seq, bat = (evaluations(cfg, policy, int(cfg.eval_episodes), repeats)
                for policy in (predict, envs.BatchPolicy(predict)))
    if np.ptp(np.r_[seq, bat]) == 0:
        low = high = 0.0
    else:
        low, high = stats.ttest_ind(bat, seq, equal_var=False).confidence_interval(0.95)
    return {"run": str(run), "episodes": int(cfg.eval_episodes), "sequential": seq.mean(),
            "batched": bat.mean(), "low": float(low), "high": float(high)}


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--repeats", type=int, default=10)
    args = ap.parse_args(argv)
    print(f"{'run':<44}{'episodes':>9}{'sequential':>11}{'batched':>9}"
          f"{'difference [95% CI]':>26}  agree")
    out = []
    for run in args.runs:
        r = agreement(run, args.repeats)
        ok = r["low"] <= 0 <= r["high"]
        print(f"{r['run']:<44}{r['episodes']:>9}{r['sequential']:>11.3f}{r['batched']:>9.3f}"
              f"{r['batched'] - r['sequential']:>+10.3f} [{r['low']:+.3f}, {r['high']:+.3f}]"
              f"  {'yes' if ok else 'NO'}", flush=True)
        out.append({**r, "agree": ok})
    return out


if __name__ == "__main__":
    main()
