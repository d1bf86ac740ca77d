"""The paper's Figure 2 from synthetic inputs: exponential progressions for several
slopes (left), friction-based progressions for several intervals (centre) driven by the
performance on the right (a linear rise under a periodic wave).

    python scripts/plot_progressions.py --out results/figures
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from curriculum.progression import Exponential, Friction, Linear  # noqa: E402


def synthetic_performance(n: int = 1000) -> np.ndarray:
    """A linearly rising trend from 0 to 1 masked by a periodic wave."""
    t = np.arange(n)
    return np.clip(t / n + 0.15 * np.sin(2 * np.pi * t / (n / 6)), 0.0, None)


def friction_curve(interval: int, perf: np.ndarray, seed: int = 0) -> np.ndarray:
    f = Friction(interval, target_performance=0.9, initial_performance=0.0, seed=seed)
    out = []
    for p in perf:
        f.update(float(p))
        out.append(f.complexity(0))
    return np.array(out)


def main(argv=None) -> list[Path]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("results/figures"))
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)

    steps = np.arange(0, 1001)
    perf = synthetic_performance()
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6), constrained_layout=True)
    ax = axes[0]
    for s in (0.2, 0.5, 1.0, 2.0, -0.5):
        e = Exponential(t_end=800, s=s)
        ax.plot(steps, [e.complexity(t) for t in steps], label=f"s = {s:g}")
    ax.plot(steps, [Linear(800).complexity(t) for t in steps], "k--", lw=1, label="linear")
    ax.set(title="Exponential progression", xlabel="time step", ylabel="complexity")
    ax.legend(fontsize=8)
    ax = axes[1]
    for interval in (20, 50, 100, 200):
        ax.plot(friction_curve(interval, perf), lw=1, label=f"i = {interval}")
    ax.set(title="Friction-based progression", xlabel="episode", ylabel="complexity")
    ax.legend(fontsize=8)
    ax = axes[2]
    ax.plot(perf, color="tab:gray")
    ax.set(title="Performance used", xlabel="episode", ylabel="performance")
    written = []
    for ext in ("png", "pdf"):
        path = args.out / f"figure2_progressions.{ext}"
        fig.savefig(path, dpi=130)
        written.append(path)
    plt.close(fig)
    for p in written:
        print(f"wrote {p}")
    return written


if __name__ == "__main__":
    main()
