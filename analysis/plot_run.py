"""One run's curriculum: each worker's complexity over env steps, the performance it
fed the progression, and the evaluation on the target task beneath. A teacher's run
(ALP-GMM, SPDL, PLR: a ``teacher.csv`` beside ``curriculum.csv``) adds, per worker, a heat
map of the complexities it drew against env steps: its sampling distribution over time.

    python -m analysis.plot_run RUN_DIR [--out FILE.png] [--window 50]

RUN_DIR is a run folder under ``outputs/`` or its copy in the archive ``results/runs/``
(read from there when ``outputs/`` lacks it); the plot goes beside the run, under
``outputs/`` for an archived one, so the archive holds only what ``make archive`` puts
there.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402


def sampling_heatmap(cur: pd.DataFrame, worker: int, bins: int = 40, c_bins: int = 20):
    """``(density, step_edges, c_edges)``: the share of a worker's draws in each c bin,
    per step bin (each column sums to 1 where the worker drew at all)."""
    g = cur[cur.worker == worker]
    edges = np.linspace(0, max(int(cur.step.max()), 1), bins + 1)
    c_edges = np.linspace(0, 1, c_bins + 1)
    h, _, _ = np.histogram2d(g.step, g.complexity, bins=[edges, c_edges])
    totals = h.sum(axis=1, keepdims=True)
    return np.divide(h, totals, out=np.zeros_like(h), where=totals > 0).T, edges, c_edges


def plot_run(run: Path, out: Path | None = None, window: int = 50,
             until: int | None = None, log_x: bool = False) -> Path:
    """The run's figure; ``until`` (env steps) zooms on the start of training, ``log_x``
    spreads it on a log axis."""
    from analysis.collect import DEFAULT_SOURCES, run_file, twin
    run = Path(run)
    log = run_file(run, "curriculum.csv")
    if log is None:
        raise SystemExit(f"{run}: no curriculum.csv (or archived curriculum.csv.gz)")
    cur = pd.read_csv(log)
    ev = pd.read_csv(run_file(run, "eval.csv")) if run_file(run, "eval.csv") else None
    if until is not None:
        cur = cur[cur.step <= until]
        ev = ev[ev.step <= until] if ev is not None else None
    teacher = run_file(run, "teacher.csv") is not None
    workers = sorted(cur.worker.unique())
    rows = 3 + (len(workers) if teacher else 0)
    fig, axes = plt.subplots(rows, 1, figsize=(9, 8 + 1.6 * (rows - 3)), sharex=True,
                             constrained_layout=True)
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
    axes[2].set(ylabel="evaluation on target", xlabel="" if teacher else "env steps")
    if teacher:
        for ax, w in zip(axes[3:], workers):
            density, edges, c_edges = sampling_heatmap(cur, w)
            ax.pcolormesh(edges, c_edges, density, cmap="viridis", vmin=0, shading="flat")
            ax.set(ylabel=f"worker {w}: c drawn")
        axes[-1].set(xlabel="env steps")
    if log_x:
        axes[-1].set_xscale("symlog", linthresh=max(1000, int(cur.step.min() or 1)))
    if out is None:
        here = twin(log.parent, *reversed(DEFAULT_SOURCES)) or log.parent
        here.mkdir(parents=True, exist_ok=True)
        out = here / "curriculum.png"
    out = Path(out)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--out", type=Path)
    ap.add_argument("--window", type=int, default=50)
    ap.add_argument("--until", type=int, help="env steps: draw training up to here only")
    ap.add_argument("--log-x", action="store_true", help="a log step axis (the start spread out)")
    args = ap.parse_args(argv)
    print(f"wrote {plot_run(args.run, args.out, args.window, args.until, args.log_x)}")


if __name__ == "__main__":
    main()
