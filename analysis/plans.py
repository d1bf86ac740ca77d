"""Each table's sweeps, generated from its one spec (``analysis.layout.TABLES``):

    python -m analysis.plans          # writes results/plans/<table>.txt and
                                      # conf/experiment/table_<table>.yaml
    python -m analysis.plans --check  # exits 1 naming a file that is not what the spec gives

``results/plans/<table>.txt`` holds the sweeps of the runs the table adds (its rows that
no earlier table lists), one ``python train.py -m`` line each, with the seeds the spec
gives each domain; ``make status`` reports on them. ``+experiment=table_<table>`` sweeps
every row of the table on every domain with the default seeds (the reused runs are
skipped as finished). A test keeps both in step with the spec."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from analysis.layout import SEEDS, TABLE_BUDGET, TABLES, budget, runs_of, seeds, swept

REPO = Path(__file__).resolve().parents[1]
RUN = "progress_bar=false hydra/launcher=joblib hydra.launcher.n_jobs=2"


def sweep_lines(table: str) -> list[str]:
    """The table's own sweeps: its swept methods with the same seeds on every domain share
    a line, one line per seed count."""
    spec = TABLES[table]
    groups: dict[tuple, list[str]] = {}  # (domain, seeds) pairs -> methods, first seen first
    for m in swept(table):
        key = tuple((d, seeds(table, m, d)) for d in spec["domains"])
        groups.setdefault(key, []).append(m)
    lines = []
    for key, methods in groups.items():
        for n in sorted({n for _, n in key if n}, reverse=True):
            domains = [d for d, k in key if k == n]
            lines.append(f"method={','.join(methods)} domain={','.join(domains)} "
                         f"seed=range(0,{n}) budget={budget(table)}")
    return lines


def plan_text(table: str) -> str:
    spec = TABLES[table]
    reused = [m for m in dict.fromkeys(runs_of(m) for m, _ in spec["rows"])
              if m not in swept(table)]
    head = [f"# {spec['title']}",
            "# Written by `python -m analysis.plans` from analysis/layout.py (edit that).",
            f"# Each line is one sweep: python train.py -m <line> {RUN}"]
    if reused:
        head.append(f"# Reused from an earlier table: {', '.join(reused)}.")
    return "\n".join(head + sweep_lines(table)) + "\n"


def experiment_text(table: str) -> str:
    spec = TABLES[table]
    # a row run on some domains only is in the table's plan, not in "every domain"
    methods = [m for m in dict.fromkeys(runs_of(m) for m, _ in spec["rows"])
               if m not in spec.get("only", {})]
    return "\n".join([
        "# @package _global_",
        f"# {spec['title']}",
        f"# Every row on every domain, seeds 0-{SEEDS - 1} (a reused row's runs are skipped as",
        "# finished; results/plans/ has the seeds each cell runs, and the rows run on some",
        "# domains only). Written by",
        "# `python -m analysis.plans` from analysis/layout.py (edit that):",
        f"#   python train.py -m +experiment=table_{table} budget={budget(table)} {RUN}",
        "hydra:",
        "  sweeper:",
        "    params:",
        f"      domain: {','.join(spec['domains'])}",
        f"      method: {','.join(methods)}",
        f"      seed: range(0,{SEEDS})", ""])


# The grid world at the paper's scale (50 seeds a cell; HTS-CR 50 / 5 = 10 searches, as
# each of its evaluations averaged 5 runs): the one domain cheap enough here
PAPER_SCALE = {"domain": "gridworld", "seeds": 50, "hts_cr_seeds": 10}


def paper_scale_text() -> str:
    """Every grid-world cell of the four tables from the tables' seeds to the paper's:
    one line per seed count, seeds outermost, so that a sweep cut short leaves its cells
    evenly filled; rows run on some domains ``only`` are left out."""
    domain = PAPER_SCALE["domain"]
    groups: dict[tuple, list[str]] = {}   # (the table's seeds, the paper's) -> methods
    for t in (t for t in TABLES if budget(t) == TABLE_BUDGET and domain in TABLES[t]["domains"]):
        for m in swept(t):
            if seeds(t, m, domain) and m not in TABLES[t].get("only", {}):
                top = PAPER_SCALE["hts_cr_seeds" if m.startswith("hts_cr") else "seeds"]
                groups.setdefault((seeds(t, m, domain), top), []).append(m)
    return "\n".join([
        f"# The paper's scale on {domain}: every cell of the four tables at "
        f"{PAPER_SCALE['seeds']} seeds (HTS-CR {PAPER_SCALE['hts_cr_seeds']} searches, the "
        "paper's 50 / 5)",
        "# Written by `python -m analysis.plans` from analysis/plans.py and analysis/layout.py.",
        f"# Each line is one sweep: python train.py -m <line> {RUN}",
        *(f"seed=range({a},{b}) method={','.join(ms)} domain={domain} budget={TABLE_BUDGET}"
          for (a, b), ms in groups.items())]) + "\n"


def files() -> dict[Path, str]:
    out = {REPO / "results" / "plans" / f"{PAPER_SCALE['domain']}_50.txt": paper_scale_text()}
    for table in TABLES:
        out[REPO / "results" / "plans" / f"table_{table}.txt"] = plan_text(table)
        out[REPO / "conf" / "experiment" / f"table_{table}.yaml"] = experiment_text(table)
    return out


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true",
                    help="write nothing; exit 1 if a file differs from what the spec gives")
    args = ap.parse_args(argv)
    wanted = files()
    stale = [p for p, text in wanted.items() if not p.exists() or p.read_text() != text]
    if args.check:
        for p in stale:
            print(f"{p.relative_to(REPO)} is not what analysis/layout.py gives: run "
                  "python -m analysis.plans", file=sys.stderr)
        sys.exit(1 if stale else 0)
    for p in stale:
        p.write_text(wanted[p])
        print(f"wrote {p.relative_to(REPO)}")


if __name__ == "__main__":
    main()
