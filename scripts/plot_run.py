"""One run's curriculum: each worker's complexity over env steps, the performance it
fed the progression, and the evaluation on the target task beneath.

    python scripts/plot_run.py RUN_DIR [--out FILE.png] [--window 50]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402


def plot_run(run: Path, out: Path | None = None, window: int = 50) -> Path:
    run = Path(run)
    cur = pd.read_csv(run / "curriculum.csv")
    ev = pd.read_csv(run / "eval.csv") if (run / "eval.csv").exists() else None
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True, constrained_layout=True)
    for w, g in cur.groupby("worker"):
        color = f"C{int(w) % 10}"
        axes[0].scatter(g.step, g.complexity, s=2, alpha=0.15, color=color)
        axes[0].plot(g.step, g.complexity.rolling(window, min_periods=1).mean(), color=color,
                     lw=1.2, label=f"worker {w}")
        axes[1].plot(g.step, g.performance.rolling(window, min_periods=1).mean(), color=color,
                     lw=1)
    axes[0].set(ylabel="complexity", ylim=(-0.02, 1.02),
                title=f"{run}  (lines: rolling mean of {window} episodes)")
    axes[0].legend(fontsize=7, ncol=4, loc="lower right")
    axes[1].set(ylabel="performance")
    if ev is not None and len(ev):
        axes[2].plot(ev.step, ev.metric, "k.-")
    axes[2].set(ylabel="evaluation on target", xlabel="env steps")
    out = Path(out) if out else run / "curriculum.png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--out", type=Path)
    ap.add_argument("--window", type=int, default=50)
    args = ap.parse_args(argv)
    print(f"wrote {plot_run(args.run, args.out, args.window)}")


if __name__ == "__main__":
    main()
