"""The paper's four tables from the run folders, with the published values beside them.

    python -m analysis.tables [--runs outputs] [--out results]

Writes ``results/runs.csv`` (every evaluation of every finished run, tidy) and, per
table, ``results/tables/<name>.md`` (ours, the paper's, the difference, the ordering of
the methods against the paper's, and the runs skipped) and ``<name>.tex``; beside them
``aggregate.md`` (across domains, ``analysis.aggregate``) and ``claims.md`` (the paper's
claims about its ablations, each decided by one rule, ``analysis.claims``). A cell is the
best performance (the highest point of the across-seed mean curve) as mean ± 95% CI
half-width over seeds, with the seed count;
HTS-CR has two rows: its search's best score, and its final run's last evaluation.
Bold marks every entry whose interval overlaps the best entry's (per column, or per
method pair in the multiprocessing table), the paper's rule. ``n/a``: the method does
not apply; ``—``: no run yet. The comparison adds each method's env steps per run over
the budget, and its sample efficiency: the area under the evaluation curve and the
steps to the domain's fixed threshold, with HTS-CR's search steps in their own column.
"""

from __future__ import annotations

import argparse
import math
import os
from pathlib import Path

import pandas as pd

from analysis.claims import PAPER_SEEDS, PAPER_SEEDS_DEFAULT, Cells
from analysis.claims import markdown as claims_markdown
from analysis.collect import (add_runs_argument, default_label, default_sources,
                              domain_display, load_for_cli)
from analysis.layout import BEST_SCORE, TABLES, table_runs, unlisted
from analysis.paper_values import paper_value
from analysis.stats import (area_under_curve, best_performance, bold, final_performance,
                            last_evaluations, order, pm, steps_to_threshold)

# how the comparison table's two HTS-CR rows are made
HTS_CR_ROWS = (
    "HTS-CR (best score): the score of the curriculum its search chose (the mean final "
    "target evaluation of its 5 runs), over seeds, the level HTS-CR reports of itself and "
    "the row the ordering against the paper and the aggregate use; the maximum of about 23 "
    "noisy 5-run means, so biased upward. HTS-CR (final run): that curriculum retrained "
    "over T, its phases in a score's proportions, each seed's last evaluation")


def domain_info(df: pd.DataFrame, domain: str) -> dict:
    """Label, unit, order and metric name of ``domain``: from its runs' config.yaml,
    or from the repository's config where there is no run of it yet."""
    sub = df[df.domain == domain]
    if sub.empty or "domain_label" not in sub:
        return domain_display(domain)
    row = sub.iloc[0]
    return {"domain_label": row.domain_label, "unit": row.unit, "order": int(row.order),
            "metric_name": row.metric_name}


def domain_label(df: pd.DataFrame, domain: str) -> str:
    return str(domain_info(df, domain)["domain_label"])


def scale_of(info: dict) -> float:
    """A rate (unit %) is tabled in percent."""
    return 100.0 if info["unit"] == "%" else 1.0


def scale(df: pd.DataFrame, domain: str) -> float:
    return scale_of(domain_info(df, domain))


def not_applicable(method: str, domain: str) -> bool:
    """A baseline's method folder on a domain it does not apply to (RCG where the env
    offers no start states), decided by the method's registration."""
    from runner.methods import METHODS
    m = METHODS.get(method)
    if m is None or method == "none":
        return False
    from envs import BUILT_IN, domain_config
    return domain in BUILT_IN and m.applies(domain_config(domain)) is not None


def resolve(df: pd.DataFrame, spec: dict) -> dict:
    """``spec`` with its labels filled from the runs and, for an open table, the runs'
    other methods and domains added (ordered by ``domain.table.order``)."""
    rows = list(spec["rows"])
    domains = list(spec["domains"])
    if spec.get("open"):
        rows += [(m, None) for m in unlisted(df.method)]
        extra = sorted(set(df.domain) - set(domains),
                       key=lambda d: (domain_info(df, d)["order"], d))
        domains += extra
    labels = df.drop_duplicates("method").set_index("method").label.to_dict() \
        if "label" in df else {}
    rows = [(m, label or labels.get(m) or default_label(m)) for m, label in rows]
    return {**spec, "rows": rows, "domains": domains,
            "labels": {d: domain_label(df, d) for d in domains}}


def units_text(df: pd.DataFrame, domains) -> str:
    """``GW Maze, Point Maze in percent; Pred. Prey in steps``: each unit's domains."""
    by_unit: dict = {}
    for d in domains:
        info = domain_info(df, d)
        unit = "percent" if info["unit"] == "%" else str(info["unit"] or "its own units")
        by_unit.setdefault(unit, []).append(str(info["domain_label"]))
    return "; ".join(f"{', '.join(labels)} in {unit}" for unit, labels in by_unit.items())


def is_hts_cr(sub: pd.DataFrame) -> bool:
    return bool((sub.baseline == "hts_cr").all())


def table_value(sub: pd.DataFrame) -> tuple:
    """The paper's rule: the best performance (HTS-CR's rows: each seed's last value)."""
    return (final_performance if is_hts_cr(sub) else best_performance)(sub)[:3]


def curve_value(stat):
    """A statistic of a run's curve (``last_evaluations``, ``area_under_curve``), which
    a best-score row (one value, not a curve) does not have."""
    def value(sub: pd.DataFrame):
        return None if sub.method.iloc[0].endswith(BEST_SCORE) else stat(sub)
    return value


def cells(df: pd.DataFrame, spec: dict, value=table_value, k: float | None = None) -> dict:
    """``{(method, domain): (mean, half-width, n) | "n/a" | None}`` in display units
    (``k`` times the metric, or the domain's scale): ``value`` of each cell's rows, by
    default the paper's rule (:func:`table_value`)."""
    out = {}
    for method, _ in spec["rows"]:
        for domain in spec["domains"]:
            sub = df[(df.method == method) & (df.domain == domain)]
            if sub.empty:
                out[method, domain] = "n/a" if not_applicable(method, domain) else None
                continue
            got = value(sub)
            if got is None:
                out[method, domain] = None
                continue
            m, hw, n = got
            f = scale(df, domain) if k is None else k
            out[method, domain] = (m * f, hw * f, n)
    return out


LAST = curve_value(last_evaluations)
AREA = curve_value(area_under_curve)
# the domains whose tables also give the return from the start (beside the success rate)
RETURN_DOMAINS = ("gridworld",)
# the domains whose cells saturate at the paper's rule: their orderings and claims are
# also decided by the area under the evaluation curve
AREA_DOMAINS = ("gridworld",)


def method_groups(spec: dict) -> list[tuple]:
    """The sets of methods a table compares among themselves: its method pairs, or all
    its rows."""
    return spec["groups"] or [tuple(m for m, _ in spec["rows"])]


def bold_keys(values: dict, spec: dict) -> set:
    chosen = set()
    for domain in spec["domains"]:
        for group in method_groups(spec):
            col = {m: values[m, domain][:2] for m in group
                   if isinstance(values.get((m, domain)), tuple)}
            chosen |= {(m, domain) for m in bold(col)}
    return chosen


def _fmt(v) -> str:
    if isinstance(v, tuple):
        return pm(v[0], v[1])
    return "n/a" if v == "n/a" else "—"


def markdown(values: dict, spec: dict, bolded: set, with_n: bool = True,
             extra: dict | None = None) -> str:
    """The table; ``extra`` = ``{"title": ..., method: text}`` adds a last column."""
    head = "| Method | " + " | ".join(spec["labels"][d] for d in spec["domains"]) + " |"
    if extra:
        head += f" {extra['title']} |"
    lines = [head, "|" + "---|" * (len(spec["domains"]) + 1 + bool(extra))]
    for method, label in spec["rows"]:
        row = []
        for d in spec["domains"]:
            v = values.get((method, d))
            s = _fmt(v)
            if (method, d) in bolded:
                s = f"**{s}**"
            if with_n and isinstance(v, tuple) and len(v) > 2:
                s += f" ({v[2]})"
            row.append(s)
        if extra:
            row.append(extra.get(method, "—"))
        lines.append(f"| {label} | " + " | ".join(row) + " |")
    return "\n".join(lines)


def latex(values: dict, spec: dict, bolded: set) -> str:
    cols = "c" * (len(spec["domains"]) + 1)
    out = [r"\begin{tabular}[t]{" + cols + "}", r"\hline",
           "Method & " + " & ".join(spec["labels"][d] for d in spec["domains"]) + r"\\",
           r"\hline"]
    for method, label in spec["rows"]:
        row = []
        for d in spec["domains"]:
            v = values.get((method, d))
            s = _fmt(v).replace("±", r"$\pm$").replace("—", "--")
            if (method, d) in bolded:
                s = r"\textbf{" + s + "}"
            row.append(s)
        out.append(f"{label} & " + " & ".join(row) + r"\\")
    out += [r"\hline", r"\end{tabular}"]
    return "\n".join(out) + "\n"


def paper_cells(name: str, spec: dict) -> dict:
    """The paper's values of table ``name``'s cells (or of the table its spec names as
    ``paper``: the plateau table's are Table 5's)."""
    vals = {}
    for method, _ in spec["rows"]:
        for d in spec["domains"]:
            p = paper_value(spec.get("paper", name), method, d)
            vals[method, d] = "n/a" if not_applicable(method, d) else (p if p else None)
    return vals


def difference(ours: dict, paper: dict) -> dict:
    out = {}
    for k, v in ours.items():
        p = paper.get(k)
        if isinstance(v, tuple) and isinstance(p, tuple):
            out[k] = (v[0] - p[0], math.nan)
        else:
            out[k] = "n/a" if v == "n/a" else None
    return out


def ranked(values: dict, labels: dict) -> str:
    """``A > B = C``: the methods by mean, highest first; ``=`` where two means print the
    same."""
    keys = sorted(values, key=lambda k: -values[k][0])
    out = labels[keys[0]]
    for a, b in zip(keys, keys[1:]):
        out += (" = " if pm(values[a][0], math.nan) == pm(values[b][0], math.nan)
                else " > ") + labels[b]
    return out


def ordering_table(ours: dict, paper: dict, spec: dict, by_area: dict | None = None) -> str:
    """Per domain (per method group where the table has groups), over the methods with a
    value both here and in the paper: each side's order by mean, Kendall's tau-b between
    the two sets of means, and the method pairs whose intervals the paper separates: how
    many this reproduction separates the same way, the other way, or not at all. On the
    domains of ``AREA_DOMAINS``, ``by_area`` (our cells by the area under the curve) gives
    a second line, against the paper's same values."""
    from scipy.stats import kendalltau
    labels = dict(spec["rows"])
    lines = ["| Domain | The paper, by mean | This reproduction, by mean | Kendall τ "
             "| Pairs the paper separates: same / reversed / overlapping here |",
             "|---|---|---|---|---|"]
    sides = [(d, ours, "") for d in spec["domains"]]
    if by_area:
        at = {d: i for i, (d, _, _) in enumerate(sides)}
        for d in reversed([d for d in spec["domains"] if d in AREA_DOMAINS]):
            sides.insert(at[d] + 1, (d, by_area, ", by area under the curve"))
    for d, ours, suffix in sides:
        for group in method_groups(spec):
            both = [m for m in group if isinstance(ours.get((m, d)), tuple)
                    and isinstance(paper.get((m, d)), tuple)]
            if len(both) < 2:
                continue
            mine = {m: ours[m, d] for m in both}
            theirs = {m: paper[m, d] for m in both}
            tau = kendalltau([theirs[m][0] for m in both], [mine[m][0] for m in both]).statistic
            counts = {"same": 0, "reversed": 0, "overlap": 0}
            for i, a in enumerate(both):
                for b in both[i + 1:]:
                    want = order(theirs[a], theirs[b])
                    if want != "overlap":
                        got = order(mine[a], mine[b])
                        counts["overlap" if got == "overlap" else
                               "same" if got == want else "reversed"] += 1
            lines.append(f"| {spec['labels'][d]}{suffix} | {ranked(theirs, labels)} "
                         f"| {ranked(mine, labels)} | {'—' if math.isnan(tau) else f'{tau:+.2f}'} "
                         f"| {counts['same']} / {counts['reversed']} / {counts['overlap']} |")
    return "\n".join(lines) if len(lines) > 2 else "no domain has two such methods yet"


def env_steps_column(df: pd.DataFrame, spec: dict) -> dict:
    """Each method's env steps per run over the budget T, mean over its runs on every
    domain of the table (HTS-CR: its search and its final run together)."""
    col = {"title": "Env steps / T"}
    for method, _ in spec["rows"]:
        runs = df[(df.method == method) & df.domain.isin(spec["domains"])]
        runs = runs.drop_duplicates("run")
        ratio = (runs.env_steps / runs.budget).dropna()
        if not ratio.empty:
            col[method] = f"{ratio.mean():.2f}"
    return col


def efficiency_table(df: pd.DataFrame, spec: dict) -> str:
    """Beyond the paper, one row per domain and method: the area under the evaluation
    curve (its mean over the run), the env steps to the domain's fixed threshold, and
    the steps HTS-CR spent searching before its final run."""
    lines = ["| Domain | Method | Area under the curve | Steps to threshold (reached) "
             "| Search steps |", "|---|---|---|---|---|"]
    for d in spec["domains"]:
        k = scale(df, d)
        for method, label in spec["rows"]:
            sub = df[(df.method == method) & (df.domain == d)]
            if sub.empty or method.endswith(BEST_SCORE):  # a score, not a curve
                continue
            m, hw, _ = area_under_curve(sub)
            threshold = sub.threshold.dropna()
            if threshold.empty:
                reach = "—"
            else:
                th = float(threshold.iloc[0])
                sm, shw, n, total = steps_to_threshold(sub, th)
                level = f"{th * k:g}{'%' if k == 100 else ''}"
                reach = f"{'—' if n == 0 else pm(sm, shw, ',.0f')} ({n}/{total} reach {level})"
            search = sub.drop_duplicates("run").search_steps
            search = f"{search.mean():,.0f}" if is_hts_cr(sub) and search.notna().any() else "—"
            lines.append(f"| {spec['labels'][d]} | {label} | {pm(m * k, hw * k)} | {reach} "
                         f"| {search} |")
    return "\n".join(lines)


def fixed_phases(df: pd.DataFrame, spec: dict) -> str:
    """The domains whose HTS-CR final runs are still the first layout's (each source
    s T, the target the rest: no ``final/`` folder), said after the rows' description."""
    runs = df[(df.baseline == "hts_cr") & ~df.method.str.endswith(BEST_SCORE)].run.unique()
    old = sorted({str(r).split("/")[-3] for r in runs if not (Path(r) / "final").is_dir()
                  and Path(r).is_dir()}, key=lambda d: spec["domains"].index(d)
                 if d in spec["domains"] else 99)
    if not old:
        return ""
    names = ", ".join(spec["labels"].get(d, d) for d in old)
    return f" (on {names}, still the first layout's final runs: each source s T, the target the rest)"


def returns_section(df: pd.DataFrame, spec: dict) -> list[str]:
    """On the domains of ``RETURN_DOMAINS``: the return from the start (``eval.csv``'s
    ``return``), best performance and mean of the last three evaluations, in its units."""
    out = []
    for d in (d for d in spec["domains"] if d in RETURN_DOMAINS):
        sub = df[df.domain == d].assign(metric=df["return"]).dropna(subset=["metric"])
        if sub.empty:
            continue
        one = {**spec, "domains": [d], "labels": {d: "Best"}}
        best = cells(sub, one, k=1.0)
        last = {(m, "last"): v for (m, _), v in cells(sub, one, LAST, k=1.0).items()}
        both = {**one, "domains": [d, "last"], "labels": {d: "Best", "last": "Last three"}}
        out += ["", f"### {spec['labels'][d]}: the return from the start", "",
                "The evaluation episodes' mean return (the success rate's episodes), its best "
                "point and the mean of the last three evaluations, mean ± 95% CI over seeds.",
                "", markdown(values := {**best, **last}, both, bold_keys(values, both))]
    return out


def claim_cells(df: pd.DataFrame) -> tuple[Cells, Cells, Cells]:
    """This reproduction's cells and the paper's over the three ablation tables, for
    ``analysis.claims``; and ours again with the domains of ``AREA_DOMAINS`` by the area
    under the curve."""
    ours, paper, area, methods, domains = {}, {}, {}, {}, {}
    for name in ("formulations", "multiprocessing", "noise"):
        spec = resolve(df, TABLES[name])
        ours.update({(name, m, d): v for (m, d), v in cells(df, spec).items()})
        area.update({(name, m, d): v for (m, d), v in cells(df, spec, AREA).items()
                     if d in AREA_DOMAINS})
        paper.update({(name, m, d): v for (m, d), v in paper_cells(name, spec).items()})
        methods.update({(name, m): label for m, label in spec["rows"]})
        domains.update(spec["labels"])
    paper_seeds = {d: PAPER_SEEDS.get(d, PAPER_SEEDS_DEFAULT) for d in domains}
    return (Cells(ours, methods, domains), Cells(paper, methods, domains, paper_seeds),
            Cells({**ours, **area}, methods, domains))


def skipped_list(skipped) -> str:
    """The skipped runs as a markdown list: one line a run, or one line for the runs that
    share a reason (a recalibrated domain's runs), under their common folder."""
    by_reason: dict[str, list[str]] = {}
    for s in skipped:
        by_reason.setdefault(s.reason, []).append(s.run)
    lines = []
    for reason, runs in by_reason.items():
        if len(runs) == 1:
            lines.append(f"- `{runs[0]}`: {reason}")
        else:
            lines.append(f"- {len(runs)} runs under `{os.path.commonpath(runs)}`: {reason}")
    return "\n".join(lines) or "none"


def write_tables(df: pd.DataFrame, skipped, out: Path, command: str) -> list[Path]:
    tables = out / "tables"
    tables.mkdir(parents=True, exist_ok=True)
    written = []
    skipped_md = skipped_list([s for s in skipped if not s.local])
    for name, spec in TABLES.items():
        runs = table_runs(df, name)   # a table at another budget: its own runs
        spec = resolve(runs, spec)
        ours = cells(runs, spec)
        b = bold_keys(ours, spec)
        paper = paper_cells(name, spec)
        text = [f"# {spec['title']}", "",
                f"Generated by `{command}` from {runs.run.nunique()} finished runs. "
                "Best performance (the highest point of the across-seed mean curve) as "
                "mean ± 95% CI half-width (Student t), seeds in brackets"
                + (f"; {HTS_CR_ROWS}{fixed_phases(runs, spec)}" if name == "sota" else "")
                + f"; {units_text(runs, spec['domains'])}. "
                "Bold: every entry whose interval overlaps the best entry's"
                + (" (per method pair)" if spec["groups"] else "") + "."
                + (f" {spec['caption']}" if spec.get("caption") else ""), "",
                "## This reproduction", "",
                markdown(ours, spec, b, extra=env_steps_column(runs, spec) if name == "sota"
                         else None), "",
                "### The mean of the last three evaluations", "",
                "Each seed's mean over its last three evaluations, mean ± 95% CI over seeds "
                "(bold by the same rule), beside the best performance above: a cell whose "
                "best is one evaluation's spike stands lower here. A best-score row has no "
                "curve (—).", "",
                markdown(last := cells(runs, spec, LAST), spec, bold_keys(last, spec)),
                *returns_section(runs, spec),
                "", "## The paper", "", markdown(paper, spec, bold_keys(paper, spec), False),
                "", "## Difference (ours − paper, means)", "",
                markdown(difference(ours, paper), spec, set(), False), "",
                "## Ordering against the paper", "",
                "Over the methods with a value here and in the paper: each side's order by "
                "mean (`=`: the same printed mean), Kendall's tau-b between the two "
                "(— where one side ties throughout), and the pairs of methods whose "
                "intervals the paper separates, by how this reproduction orders them. "
                "The grid world, whose cells saturate at the best performance, is also "
                "ordered by the area under the evaluation curve (the curve's mean over the "
                "run), against the paper's same values.", "",
                ordering_table(ours, paper, spec, cells(runs, spec, AREA)), ""]
        if name == "sota":
            text += ["## Sample efficiency (beyond the paper)", "",
                     "Area under the curve: the evaluation curve's mean over the run, in the "
                     "table's units. Steps to threshold: env steps for each seed to first "
                     "reach the domain's fixed level (`domain.eval.threshold`); the mean ± 95% "
                     "CI is over the seeds that reach it, (reached / seeds). Both count "
                     "HTS-CR's final run only (its sources included); its search, before "
                     "that run, is the last column. Env steps / T in the table above is "
                     "everything a method spent per run over the budget T.", "",
                     efficiency_table(runs, spec), ""]
        text += ["## Runs skipped", "", skipped_md, ""]
        md, tex = tables / f"{name}.md", tables / f"{name}.tex"
        md.write_text("\n".join(text))
        tex.write_text(latex(ours, spec, b))
        written += [md, tex]
    return written


def main(argv=None) -> list[Path]:
    ap = argparse.ArgumentParser(description="Rebuild the paper's tables from run folders.")
    add_runs_argument(ap)
    ap.add_argument("--out", type=Path, default=Path("results"))
    args = ap.parse_args(argv)
    named = args.runs is not None
    args.runs = args.runs or default_sources()
    df, skipped = load_for_cli(args.runs, "make tables")
    args.out.mkdir(parents=True, exist_ok=True)
    if args.runs[0].is_dir():  # a runs.csv given as the source is left as it is
        df.to_csv(args.out / "runs.csv", index=False)
    shown = " ".join(map(str, args.runs))
    command = "make tables" + ((f" RUNS={shown}" if len(args.runs) == 1 else f' RUNS="{shown}"')
                               if named else "")
    written = write_tables(df, skipped, args.out, command)
    from analysis.aggregate import aggregate_table
    agg = args.out / "tables" / "aggregate.md"
    agg.write_text(aggregate_table(df, command, lambda m, d: not not_applicable(m, d)))
    claims = args.out / "tables" / "claims.md"
    ours, paper, by_area = claim_cells(df)
    claims.write_text(claims_markdown(ours, paper, command, by_area))
    written += [agg, claims]
    if args.out.resolve() == (Path(__file__).resolve().parents[1] / "results"):
        from analysis.readme import update
        readme = args.out.resolve().parent / "README.md"
        if update(readme, args.out / "tables" / "sota.md"):
            print(f"{readme}: its headline table rewritten")
    print(f"{df.run.nunique()} runs from {' and '.join(map(str, args.runs))}, "
          f"{len(skipped)} skipped -> "
          f"{len(written)} table files in {args.out / 'tables'}")
    return written


if __name__ == "__main__":
    main()
