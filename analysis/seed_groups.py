"""A cell's seeds in two groups side by side: are its first seeds typical of the next?

    python -m analysis.seed_groups results/runs/predator_prey/friction_sampling \\
        results/runs/predator_prey/exponential --split 5 --out results/figures/predator_prey_seeds.png

For each CELL (a folder of ``seed=<n>`` run folders): every seed's best evaluation, then
the cell's best performance (the tables' rule: the peak of the across-seed mean curve,
mean ± 95% CI) over the seeds below ``--split``, over the others, and over all, with the
Welch interval of the two groups' difference of per-seed bests. With ``--out``, a figure
of every seed's curve, the first group in one colour and the rest in another, a panel a
cell. Unfinished runs are skipped and named. Seeds are grouped by number, never by result.

With ``--versus``, every CELL after the first is the same runs trained again elsewhere (on
another machine, say: ``scripts/rerun_check.py`` tells the machines apart), and each is set
against the first on the seeds both hold: the two bests seed by seed with the instruction
set torch dispatched on each run's machine (``meta.json``; ``?`` where a run predates that
record), and the Welch interval of the difference of their per-seed bests.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from analysis.collect import collect
from analysis.stats import best_performance, mean_ci, pm, welch
from runner.io import read_json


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


def dispatch(run: Path) -> str:
    """The instruction set torch dispatched on the machine that trained ``run`` (``?``
    where its ``meta.json`` predates the machine record)."""
    meta = read_json(run / "meta.json")
    return (meta.get("machine") or {}).get("torch", {}).get("cpu_capability", "?")


def versus(base: dict, other: dict) -> dict:
    """``other``'s per-seed bests against ``base``'s on the seeds both hold: the pairs by
    seed, each run's machine (``dispatch``) and the Welch difference (other less base) of
    the two sets of bests."""
    seeds = sorted(set(base["bests"]) & set(other["bests"]))
    a = [other["bests"][s] for s in seeds]
    b = [base["bests"][s] for s in seeds]
    return {"pairs": list(zip(seeds, b, a)),
            "machines": {s: tuple(dispatch(Path(r["cell"]) / f"seed={s}") for r in (base, other))
                         for s in seeds},
            "difference": welch(mean_ci(a), mean_ci(b)) if seeds else None}


def _interval(difference: tuple) -> str:
    d, lo, hi = difference
    ci = "no interval (one seed)" if math.isnan(lo) else f"[{lo:+.4g}, {hi:+.4g}]"
    return f"{d:+.4g} {ci}"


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
    fig.suptitle("Each seed's evaluation curve, by seed group (analysis/seed_groups.py)", fontsize=9)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cells", nargs="+", type=Path)
    ap.add_argument("--split", type=int, default=5, help="the first group: seeds below this")
    ap.add_argument("--out", type=Path, help="the figure of every seed's curve (png)")
    ap.add_argument("--versus", action="store_true",
                    help="set every later cell against the first on their common seeds")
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
            print(f"  rest - first, per-seed bests: {_interval(r['difference'])}")
        for s in r["skipped"]:
            print(f"  skipped {s}")
    for r in rows[1:] if args.versus else []:
        r["versus"] = v = versus(rows[0], r)
        print(f"{r['cell']} against {rows[0]['cell']}, seed by seed (first cell's best -> this cell's):")
        print("  " + (", ".join(f"{s}: {b:.4g} -> {a:.4g} ({' -> '.join(v['machines'][s])})"
                                for s, b, a in v["pairs"]) or "no seed in common"))
        if v["difference"]:
            print(f"  this - first, per-seed bests: {_interval(v['difference'])}")
    if args.out:
        plot(rows, args.split, args.out)
        print(f"-> {args.out}")
    return rows


if __name__ == "__main__":
    main()
