"""A cell's seeds in two groups side by side: are its first seeds typical of the next?

    python scripts/seed_groups.py results/runs/predator_prey/friction_sampling \\
        results/runs/predator_prey/exponential --split 5 --out results/figures/predator_prey_seeds.png

For each CELL (a folder of ``seed=<n>`` run folders): every seed's best evaluation, then
the cell's best performance (the tables' rule: the peak of the across-seed mean curve,
mean ± 95% CI) over the seeds below ``--split``, over the others, and over all, with the
Welch interval of the two groups' difference of per-seed bests. With ``--out``, a figure
of every seed's curve, the first group in one colour and the rest in another, a panel a
cell. Unfinished runs are skipped and named. Seeds are grouped by number, never by result.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from analysis.collect import collect
from analysis.stats import best_performance, mean_ci, pm, welch


def cell_groups(cell: Path, split: int) -> dict:
    """``cell``'s per-seed bests and its best performance per group (``first``: seeds
    below ``split``; ``rest``; ``all``), and the rest's per-seed bests less the first's."""
    df, skipped = collect(cell)
    if df.empty:
        return {"cell": str(cell), "bests": {}, "skipped": [str(s.run) for s in skipped]}
    bests = df.groupby("seed").metric.max().sort_index()
    groups = {"first": df[df.seed < split], "rest": df[df.seed >= split], "all": df}
    out = {"cell": str(cell), "frame": df, "bests": bests.to_dict(),
           "skipped": [f"{s.run}: {s.reason}" for s in skipped],
           **{k: best_performance(g)[:3] if not g.empty else None for k, g in groups.items()}}
    first, rest = bests[bests.index < split], bests[bests.index >= split]
    out["difference"] = welch(mean_ci(rest), mean_ci(first)) if len(first) and len(rest) else None
    return out


def plot(rows: list[dict], split: int, out: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = [r for r in rows if r["bests"]]
    fig, axes = plt.subplots(1, len(rows), figsize=(4.4 * len(rows), 3.4), squeeze=False,
                             constrained_layout=True)
    for ax, r in zip(axes.flat, rows):
        for seed, run in r["frame"].groupby("seed"):
            first = seed < split
            ax.plot(run.step, run.metric, color="C0" if first else "C3", lw=1,
                    alpha=0.8, label=f"seeds < {split}" if first else f"seeds >= {split}")
        handles, labels = ax.get_legend_handles_labels()
        keep = dict(zip(labels, handles))
        ax.legend(keep.values(), keep.keys(), fontsize=8, frameon=False)
        cell = Path(r["cell"])
        ax.set(title=f"{cell.parent.name}/{cell.name}", xlabel="env steps", ylabel="evaluation")
    fig.suptitle("Each seed's evaluation curve, by seed group (scripts/seed_groups.py)", fontsize=9)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cells", nargs="+", type=Path)
    ap.add_argument("--split", type=int, default=5, help="the first group: seeds below this")
    ap.add_argument("--out", type=Path, help="the figure of every seed's curve (png)")
    args = ap.parse_args(argv)
    rows = [cell_groups(c, args.split) for c in args.cells]
    for r in rows:
        print(r["cell"])
        print("  per-seed best: " + ", ".join(f"{s}: {v:.4g}" for s, v in r["bests"].items()))
        for k in ("first", "rest", "all"):
            if r.get(k):
                m, hw, n = r[k]
                print(f"  {k:>5} ({n} seeds): {pm(m, hw, '.4g')}")
        if r.get("difference"):
            d, lo, hi = r["difference"]
            ci = "no interval (a group of one seed)" if math.isnan(lo) else f"[{lo:+.4g}, {hi:+.4g}]"
            print(f"  rest - first, per-seed bests: {d:+.4g} {ci}")
        for s in r["skipped"]:
            print(f"  skipped {s}")
    if args.out:
        plot(rows, args.split, args.out)
        print(f"-> {args.out}")
    return rows


if __name__ == "__main__":
    main()
