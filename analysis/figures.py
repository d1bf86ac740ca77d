"""The paper's figures: learning curves per table (one panel per domain, mean and 95%
band per method over seeds, HTS-CR's final run dashed and its best score dotted;
Figure 4 and Appendix B), Figure 2 (progressions) and Figure 5 (the three noise kinds)
from synthetic inputs.

    python -m analysis.figures [--runs outputs] [--out results/figures]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from analysis.collect import (CONF, add_runs_argument, default_sources,  # noqa: E402
                              load_for_cli, repo_config)
from analysis.layout import BEST_SCORE, TABLES, runs_of, table_runs  # noqa: E402
from analysis.stats import curves, final_performance, mean_ci  # noqa: E402
from analysis.tables import domain_info, resolve, scale_of  # noqa: E402
from curriculum.noise import make_noise  # noqa: E402
from curriculum.progression import Exponential, Friction, Linear  # noqa: E402


def _save(fig, out: Path, stem: str, dpi: int = 120) -> list[Path]:
    paths = [out / f"{stem}.{ext}" for ext in ("png", "pdf")]
    for p in paths:  # no creation date in the PDF: the same runs give the same bytes
        fig.savefig(p, dpi=dpi, metadata={"CreationDate": None} if p.suffix == ".pdf" else None)
    plt.close(fig)
    return paths


CAPTION = ("Lines: the mean evaluation over seeds (seed count in the legend); bands: its 95% "
           "Student-t interval. HTS-CR: its final run dashed (a run of the chosen curriculum "
           "over T, its sources first, so its target phase starts late), its search's best "
           "score dotted across (the level HTS-CR reports of itself).")


def method_colors(rows: list[str]) -> dict:
    """One colour per table row, distinct across the methods whose runs the rows read: a
    search's best-score row (dotted) takes its final run's colour (dashed); past ten
    methods, tab20's twenty colours."""
    keys = list(dict.fromkeys(map(runs_of, rows)))
    palette = plt.get_cmap("tab10" if len(keys) <= 10 else "tab20").colors
    return {row: palette[keys.index(runs_of(row))] for row in rows}


def learning_curves(df, name: str, spec: dict, out: Path, columns: int = 3) -> list[Path]:
    """One panel per domain in a grid of ``columns``, one legend for all of them below
    the panels, and a caption saying what the lines, bands and dashes are."""
    spec = resolve(df, spec)
    methods = dict(spec["rows"])
    domains = [d for d in spec["domains"] if not df[(df.domain == d) & df.method.isin(methods)].empty]
    if not domains:
        domains = spec["domains"][:1]
    cols = min(columns, len(domains))
    rows = -(-len(domains) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.4 * cols, 3.3 * rows + 1.3),
                             squeeze=False, constrained_layout=True)
    handles = {}
    colors = method_colors([m for m, _ in spec["rows"]])
    for ax, domain in zip(axes.flat, domains):
        info = domain_info(df, domain)
        k = scale_of(info)
        for method, label in spec["rows"]:
            sub = df[(df.domain == domain) & (df.method == method)]
            if sub.empty:
                continue
            color = colors[method]
            if method.endswith(BEST_SCORE):
                # HTS-CR's best score, a level (the paper's dashed line), dotted across
                level, _, n, _ = final_performance(sub)
                handles[label] = ax.axhline(level * k, color=color, ls=":", lw=1.2)
                continue
            table = curves(sub) * k
            # HTS-CR's final run, dashed
            hts = bool((sub.baseline == "hts_cr").all())
            stats = np.array([mean_ci(row.to_numpy()) for _, row in table.iterrows()])
            mean, hw = stats[:, 0], np.nan_to_num(stats[:, 1])
            handles[label], = ax.plot(table.index, mean, color=color, ls="--" if hts else "-")
            lo, hi = mean - hw, mean + hw
            if k == 100:  # a rate: the band stays within 0-100%
                lo, hi = np.clip(lo, 0, 100), np.clip(hi, 0, 100)
            ax.fill_between(table.index, lo, hi, color=color, alpha=0.2, lw=0)
        seeds = {m: df[(df.domain == domain) & (df.method == m)].seed.nunique() for m in methods}
        shown = sorted({n for n in seeds.values() if n})
        ax.set(title=f"{info['domain_label']} ({'/'.join(map(str, shown)) or 0} seeds)",
               xlabel="env steps", ylabel=f"{info['metric_name']} ({info['unit']})")
        if not ax.has_data():
            ax.text(0.5, 0.5, "no runs yet", ha="center", va="center", transform=ax.transAxes)
    for ax in list(axes.flat)[len(domains):]:
        ax.set_visible(False)
    if handles:
        fig.legend(list(handles.values()), list(handles), loc="outside lower center",
                   ncol=min(len(handles), 5), fontsize=8, frameon=False)
    fig.suptitle(f"{spec['title']}\n{CAPTION}", fontsize=8, wrap=True)
    return _save(fig, out, f"curves_{name}")


def performance_profiles(df, out: Path) -> list[Path]:
    """Share of runs whose normalised score exceeds tau, per method of the comparison
    table (analysis.aggregate)."""
    from analysis.aggregate import profiles
    taus = np.linspace(0, 1, 101)
    fig, ax = plt.subplots(figsize=(5, 3.6), constrained_layout=True)
    for label, share in profiles(df, taus).items():
        ax.plot(taus, share, label=label)
    ax.set(xlabel="normalised score tau", ylabel="share of runs with score > tau",
           title="Performance profiles", xlim=(0, 1), ylim=(0, 1.02))
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    return _save(fig, out, "performance_profiles")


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


def figure2_progressions(out: Path) -> list[Path]:
    """The paper's Figure 2 from synthetic inputs: exponential progressions for several
    slopes, friction-based progressions for several intervals, and the performance that
    drives them (a linear rise under a periodic wave)."""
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
    return _save(fig, out, "figure2_progressions", dpi=130)


def figure5_noise(out: Path, seed: int = 0) -> list[Path]:
    """The three noise kinds as the runs use them: each run draws one noise function
    from its seed and worker count (``runner.config.seeds``), with its kind's parameters
    (``conf/noise/``). Drawn: seed ``seed``'s function for each worker count among the
    domains (and the domains that use it)."""
    from runner.config import seeds as run_seeds
    by_workers: dict = {}
    for path in sorted((CONF / "domain").glob("*.yaml")):
        d = repo_config("domain", path.stem)
        by_workers.setdefault(int(d["workers"]), []).append(
            (d.get("table") or {}).get("label", path.stem))
    x = np.linspace(0, 1, 501)
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6), constrained_layout=True)
    for ax, (kind, title) in zip(axes, [("local", "Short (local) noise"),
                                        ("global", "Long (global) noise"),
                                        ("random", "Random noise")]):
        params = {k: v for k, v in repo_config("noise", kind).items() if k != "kind"}
        ax.plot(x, x, "k--", lw=1, label="no noise")
        for workers, labels in sorted(by_workers.items()):
            noise = make_noise(kind, run_seeds(seed, workers)["noise"], **params)
            ax.plot(x, noise(x), lw=1.2, label=f"{workers} worker{'s' * (workers > 1)}: "
                                                f"{', '.join(labels)}")
        ax.set(title=f"{title}, seed {seed}", xlabel="complexity c", ylabel="N(c)",
               xlim=(0, 1), ylim=(0, 1))
        ax.legend(fontsize=6)
    return _save(fig, out, "figure5_noise")


def main(argv=None) -> list[Path]:
    ap = argparse.ArgumentParser(description="Draw the paper's figures.")
    add_runs_argument(ap)
    ap.add_argument("--out", type=Path, default=Path("results/figures"))
    args = ap.parse_args(argv)
    df, _ = load_for_cli(args.runs or default_sources(), "make figures")
    args.out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, spec in TABLES.items():
        written += learning_curves(table_runs(df, name), name, spec, args.out)
    written += performance_profiles(df, args.out)
    written += figure5_noise(args.out)
    written += figure2_progressions(args.out)
    print(f"{len(written)} figure files in {args.out}")
    return written


if __name__ == "__main__":
    main()
