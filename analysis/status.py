"""Where a sweep stands, from each run folder's ``meta.json`` under ``outputs/``, the
archive ``results/runs/`` and the runs kept in flight, ``results/inflight/outputs/`` (a run
in several counts once):

    python -m analysis.status [roots ...]                  # every run found
    python -m analysis.status --plan results/plans/*.txt   # what each plan has left
    make status                                                 # every plan, into results/sweep_status.md

Without a plan: per domain and method, the runs finished and not, their commits and wall
times. A plan is a text file of sweep commands, one a line, each the overrides of a
``python train.py -m ...`` (``#`` starts a comment); the runs it names are expanded as
Hydra's sweeper does (the experiment's ``hydra.sweeper.params``, the line's overrides
winning) and composed, so a method that does not apply to a domain (RCG on HFO) is left
out as the sweep skips it. Per domain and method it prints the runs done, started (a
folder that has not finished: its last checkpoint's step, or the scores an HTS-CR search
has finished) and to do, with the core-hours left at the mean wall time of the cell's
finished runs (or of the same cell's runs in the other plans), or (``~``) at its domain's
mean wall time per env step times its steps where none has finished (``?`` where the
domain has no finished run, or the budget gives the domain no steps yet). A seed marked
``*`` has a folder of a run that trained with other values (a budget changed since): it is to do again, with
``replace=true`` on the sweep's line to move the old run aside, costed (``≈``) at that
run's wall time scaled to today's env steps until one at today's values finishes. A
run's wall time is every attempt's up to its last checkpoint (``runner.folder.record_wall``); a run resumed under
earlier code, which timed its last attempt only, is shown apart and left out of the
estimates."""

from __future__ import annotations

import argparse
import itertools
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from omegaconf import OmegaConf

REPO = Path(__file__).resolve().parents[1]

from runner.folder import run_folders, wall_whole
from runner.io import now, read_meta

# the runs here, the archive's, and the unfinished runs kept in flight (``make inflight``)
ROOTS = (REPO / "outputs", REPO / "results" / "runs", REPO / "results" / "inflight" / "outputs")


@dataclass
class Cell:
    """One domain and method: its planned seeds and where each stands."""
    done: list[str] = field(default_factory=list)
    started: list[str] = field(default_factory=list)   # "seed (how far)"
    todo: list[str] = field(default_factory=list)
    wall: list[float] = field(default_factory=list)      # finished runs timed whole
    partial: list[float] = field(default_factory=list)   # resumed, only the last attempt timed
    scaled: list[float] = field(default_factory=list)    # a rerun's old run, to today's steps
    commits: set[str] = field(default_factory=set)
    left: float = 0.0          # the fraction of a run still to train, summed over seeds
    scale: float = 1.0         # a run's env steps in budgets T (HTS-CR: its search's, budgets_of)
    steps: float | None = None  # its budget T in env steps (None: the budget gives none)


def plan_lines(path: Path) -> list[list[str]]:
    """A plan file's sweep commands, each as its list of overrides."""
    lines = []
    for line in Path(path).read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            lines.append(line.split())
    return lines


def expand(overrides: list[str]) -> list[list[str]]:
    """The runs one ``train.py -m`` command makes: its experiment's sweep parameters with
    the command line's overrides winning, as the cartesian product of their values."""
    from hydra.core.override_parser.overrides_parser import OverridesParser
    parser = OverridesParser.create()
    parsed = parser.parse_overrides(overrides)
    params: dict[str, str] = {}
    for o in parsed:
        if o.key_or_group == "experiment":
            exp = OmegaConf.load(REPO / "conf" / "experiment" / f"{o.value()}.yaml")
            sweep = OmegaConf.select(exp, "hydra.sweeper.params") or {}
            params.update({k: f"{k}={v}" for k, v in   # an escaped $\{domain.workers\} kept as written
                           OmegaConf.to_container(sweep, resolve=False).items()})
    fixed = []
    for line, o in zip(overrides, parsed):  # the command line's win over the experiment's
        if o.key_or_group == "experiment" or not o.is_sweep_override():
            params.pop(o.key_or_group, None)
            fixed.append(line)
        else:
            params[o.key_or_group] = line
    axes = [[f"{o.key_or_group}={v}" for v in o.sweep_string_iterator()]
            for o in parser.parse_overrides(list(params.values()))]
    return [fixed + list(combo) for combo in itertools.product(*axes)]


def budgets_of(cfg) -> float:
    """A run's env steps in budgets T: 1, or HTS-CR's search and final run, its
    ``budget_multiplier`` with the search's share times ``score_scale`` (46 T at 10 and
    5), as ``runner.hts_cr`` spends them."""
    m = float(OmegaConf.select(cfg, "baseline.budget_multiplier") or 1)
    return 1 + float(OmegaConf.select(cfg, "baseline.score_scale") or 1) * (m - 1)


def compose_seeds(override_lists) -> list:
    """``runner.compose.compose_all``'s configs, Hydra composing once per list of
    overrides but its ``seed=``: a run's seed picks no config group (only ``seed`` and
    what interpolates it, the run's folder), so the others are that config with their
    seed set. A plan of 50 seeds a cell composes a fiftieth as often (a compose takes a
    second or more here)."""
    import copy
    from runner.compose import compose_all
    runs = []   # (the overrides but seed=, its seed or None: the config's own, composed apart)
    for o in override_lists:
        seeds = [int(x.split("=", 1)[1]) for x in o if x.startswith("seed=")]
        runs.append(((tuple(x for x in o if not x.startswith("seed=")), bool(seeds)),
                     seeds[-1] if seeds else None, list(o)))
    firsts = {}
    for key, _, o in runs:
        firsts.setdefault(key, o)
    composed = dict(zip(firsts, compose_all(firsts.values())))
    out = []
    for key, seed, _ in runs:
        cfg = copy.deepcopy(composed[key])
        if seed is not None:
            cfg.seed = seed
        out.append(cfg)
    return out


def planned(plans: list[Path]) -> list[tuple[Path, str | None, float, object]]:
    """Every run the plans name, once: its folder below ``outputs/``, why its method
    does not apply to its domain (``None`` where it does; the sweep skips it otherwise),
    its env steps in budgets T (HTS-CR's ``budget_multiplier``, else 1) and its config."""
    from runner.methods import METHODS
    runs = [run for p in plans for line in plan_lines(p) for run in expand(line)]
    seen, out = set(), []
    for cfg in compose_seeds(["progress_bar=false", *run] for run in runs):
        rel = Path(cfg.out_dir).relative_to("outputs")
        if rel not in seen:
            seen.add(rel)
            out.append((rel, METHODS[cfg.baseline.name].applies(cfg.domain), budgets_of(cfg), cfg))
    return out


def progress(folder: Path, meta: dict, scale: float = 1.0) -> tuple[str, float]:
    """How far an unfinished run got, in words, and the fraction of it still to train
    (an HTS-CR search: of its ``scale`` budgets, from the env steps its finished scores
    spent)."""
    total = float(meta.get("total_steps") or 0)
    search = folder / "hts_cr_search.csv"
    if meta.get("status") == "pending":  # its search done, its final run (1 T) to train
        return "final run to train", 1.0 / scale
    if search.exists():
        import pandas as pd
        scores = pd.read_csv(search)
        spent = float(scores.env_steps.iloc[-1]) if len(scores) else 0.0
        left = max(0.0, 1.0 - spent / (scale * total)) if total > 0 else 1.0
        return f"{len(scores)} score{'' if len(scores) == 1 else 's'}, {spent / 1e6:.1f}M steps", left
    latest = folder / "ckpt" / "latest"
    if latest.exists() and total > 0:
        step = int(latest.read_text().strip().split("_")[-1])
        return f"{step / 1e6:.2f}M of {total / 1e6:.2f}M", 1.0 - step / total
    return str(meta.get("status")), 1.0


def state(rel: Path, roots, cfg=None) -> tuple[str, dict | None, Path | None]:
    """``done`` where any root holds the run finished (and, given its ``cfg``, its method
    has nothing pending there: an HTS-CR run's final run of today's phases), else
    ``started`` where one holds its folder, else ``todo``; with that copy's meta and
    folder. Given ``cfg``, a copy that trained with other values (a budget changed since)
    is not this run: ``rerun`` where that is all the roots hold."""
    from runner.folder import trained_otherwise
    from runner.methods import METHODS
    found, other = [], None
    for root in roots:
        meta = read_meta(Path(root) / rel)
        if meta is not None and cfg is not None and trained_otherwise(cfg, Path(root) / rel):
            if meta.get("status") == "finished" or other is None:
                other = meta
            meta = None
        if meta is not None:
            pending = cfg is not None and METHODS[cfg.baseline.name].pending
            if meta.get("status") == "finished" and pending and pending(cfg, Path(root) / rel):
                meta = {**meta, "status": "pending"}
            if meta.get("status") == "finished":
                return "done", meta, Path(root) / rel
            found.append((meta, Path(root) / rel))
    if found:
        return "started", *found[0]
    if other is not None:   # the old run's meta: its wall time, scaled, costs the rerun
        return "rerun", _scaled(other, cfg), None
    return "todo", None, None


def _scaled(meta: dict, cfg) -> dict:
    """``{"wall_seconds"}``: a finished run's wall time scaled to ``cfg``'s env steps (a
    run of a changed budget costs its rerun in proportion); empty where it was not timed
    whole."""
    steps = meta.get("total_steps")
    if meta.get("status") != "finished" or "wall_seconds" not in meta or not steps \
            or not wall_whole(meta):
        return {}
    return {"wall_seconds": float(meta["wall_seconds"]) * float(cfg.total_steps) / float(steps)}


def _add(cell: Cell, seed: str, kind: str, meta: dict | None, folder: Path | None) -> None:
    if kind == "done":
        cell.done.append(seed)
        if "wall_seconds" in meta:
            (cell.wall if wall_whole(meta) else cell.partial).append(float(meta["wall_seconds"]))
        cell.commits.add(str(meta.get("git_commit"))[:7] + ("+dirty" if meta.get("git_dirty") else ""))
    elif kind == "started":
        how, left = progress(folder, meta, cell.scale)
        cell.started.append(f"{seed} ({how})")
        cell.left += left
    else:   # todo, or rerun: only runs of other values are there
        cell.todo.append(seed + ("*" if kind == "rerun" else ""))
        cell.left += 1.0
        if meta and "wall_seconds" in meta:
            cell.scaled.append(meta["wall_seconds"])


def _steps(cfg) -> float | None:
    """A run's budget T in env steps; ``None`` where its budget gives the domain none."""
    from runner.config import budget_steps
    steps = budget_steps(cfg)
    return None if steps is None else float(steps)


def _cells(entries) -> dict[tuple[str, str], Cell]:
    """Per (domain, method), the runs of ``entries``: (folder below ``outputs/``, budgets
    T of a run, T in env steps, :func:`state`)."""
    cells: dict[tuple[str, str], Cell] = defaultdict(Cell)
    for rel, scale, steps, where in entries:
        cell = cells[rel.parts[0], rel.parts[1]]
        cell.scale, cell.steps = scale, steps
        _add(cell, rel.parts[2].split("=", 1)[1], *where)
    return dict(cells)


def status(plans: list[Path], roots=ROOTS) -> dict[tuple[str, str], Cell]:
    """Per (domain, method) of the plans, where its runs stand."""
    return _cells((rel, scale, _steps(cfg), state(rel, roots, cfg))
                  for rel, not_applicable, scale, cfg in planned(plans) if not_applicable is None)


def found(roots=ROOTS) -> dict[tuple[str, str], Cell]:
    """Per (domain, method), every run folder under the roots."""
    rels = sorted({f.relative_to(root) for root in roots for f in run_folders(root)})
    return _cells((rel, 1.0, None, state(rel, roots)) for rel in rels)


def _per_step(cells: dict[tuple[str, str], Cell]) -> dict[str, float]:
    """Per domain, the mean wall time of its finished runs per env step (an HTS-CR run
    counts its budgets T, :func:`budgets_of`), so that a budget no run has finished yet
    is costed from the others' throughput."""
    walls = defaultdict(list)
    for (domain, _), c in cells.items():
        if c.steps:
            walls[domain] += [w / (c.scale * c.steps) for w in c.wall]
    return {d: sum(w) / len(w) for d, w in walls.items() if w}


def _hours_left(cell: Cell, domain: str, per_step: dict[str, float],
                like: Cell | None = None) -> tuple[float | None, str]:
    """The core-hours a cell has left, at the mean wall time of its finished runs (or,
    where it has none, of ``like``'s: the same domain and method in every plan, its other
    seeds), or (marked ``≈``) of its runs of other values scaled to today's env steps, or
    (marked ``~``) at its domain's mean per env step times the cell's steps; ``None``
    where none is known (a budget the domain gives no steps)."""
    if cell.left == 0:
        return 0.0, ""
    for c in (cell, like):
        if c is not None and c.wall:
            return cell.left * sum(c.wall) / len(c.wall) / 3600, ""
    if cell.scaled:
        return cell.left * sum(cell.scaled) / len(cell.scaled) / 3600, "≈"
    if domain in per_step and cell.steps:
        return cell.left * per_step[domain] * cell.scale * cell.steps / 3600, "~"
    return None, ""


def summary(cells: dict[tuple[str, str], Cell], per_step: dict[str, float] | None,
            overall: dict[tuple[str, str], Cell] | None = None) -> str:
    """Runs done of those named and, with ``per_step``, the core-hours left (a cell
    with no finished run costed from ``overall``'s, every plan's runs of it)."""
    done = sum(len(c.done) for c in cells.values())
    total = done + sum(len(c.started) + len(c.todo) for c in cells.values())
    text = f"{done} of {total} runs done"
    if per_step is not None:
        left = {k: _hours_left(c, k[0], per_step, (overall or {}).get(k))[0]
                for k, c in cells.items()}
        unknown = [f"{d}/{m}" for (d, m), h in left.items() if h is None]
        text += (f"; about {sum(h for h in left.values() if h):.0f} core-hours left "
                 "(~: from the domain's finished runs, per env step; ≈: from the cell's runs "
                 "of other values, scaled to today's steps)")
        if unknown:
            text += f", and {len(unknown)} cells with no estimate ({', '.join(unknown)})"
    if any(s.endswith("*") for c in cells.values() for s in c.todo):
        text += (" *: its folder holds a run of other values (a changed budget or setting); "
                 "rerun it with replace=true")
    return text + "."


def _range(walls: list[float]) -> str:
    return f"{min(walls):.0f}-{max(walls):.0f} s" if walls else "—"


def _seeds(seeds: list[str]) -> str:
    """``0,1,2,3,7*,8*,9`` as ``0-3,7-8*,9``: runs of consecutive seeds (of one mark)
    joined, so that a 45-seed plan reads in a line."""
    parts: list[list] = []
    for s in seeds:
        n, mark = (int(s.rstrip("*")), "*" if s.endswith("*") else "") \
            if s.rstrip("*").isdigit() else (None, s)
        if parts and n is not None and parts[-1][2] == mark and parts[-1][1] == n - 1:
            parts[-1][1] = n
        else:
            parts.append([n, n, mark])
    return ",".join(m if a is None else f"{a}{m}" if a == b else f"{a}-{b}{m}"
                    for a, b, m in parts) or "—"


def table(cells: dict[tuple[str, str], Cell], per_step: dict[str, float] | None = None,
          overall: dict[tuple[str, str], Cell] | None = None) -> str:
    """The cells as a markdown table; with ``per_step`` (a plan's), the core-hours
    each has left (from ``overall``'s runs where the plan has none of a cell)."""
    head = ("| domain | method | done | started | to do | wall time per run | commits |"
            + (" core-hours left |" if per_step is not None else ""))
    lines = [head, "|" + "---|" * head.count(" |")]
    for (domain, method), c in sorted(cells.items()):
        walls = [_range(c.wall)] if c.wall or not c.partial else []
        if c.partial:
            walls.append(f"resumed, last attempt {_range(c.partial)}")
        row = (f"| {domain} | {method} | {len(c.done)} ({_seeds(c.done)}) | "
               f"{', '.join(c.started) or '—'} | {_seeds(c.todo)} | {'; '.join(walls)} | "
               f"{', '.join(sorted(c.commits)) or '—'} |")
        if per_step is not None:
            hours, mark = _hours_left(c, domain, per_step, (overall or {}).get((domain, method)))
            row += " ? |" if hours is None else f" {mark}{hours:.1f} |"
        lines.append(row)
    return "\n".join(lines + ["", summary(cells, per_step, overall)])


def report(plans: list[Path], roots=ROOTS) -> str:
    """Every plan's table, then all of them together (a run two plans name counts
    once). A domain's cost per env step comes from every plan's finished runs, so an
    ablation's new cells, or a cell at a new budget, are costed from the comparison's."""
    runs = {p: [(rel, scale, _steps(cfg), cfg) for rel, not_applicable, scale, cfg in planned([p])
                if not_applicable is None] for p in plans}
    unique = {rel: (scale, steps, cfg) for r in runs.values() for rel, scale, steps, cfg in r}
    states = {rel: state(rel, roots, cfg) for rel, (_, _, cfg) in unique.items()}  # read once
    overall = _cells((rel, scale, steps, states[rel]) for rel, (scale, steps, _) in unique.items())
    per_step = _per_step(overall)
    parts = ["# Where the sweeps stand\n",
             f"Written by `make status` (`analysis/status.py`) at {now()} from the run "
             "folders under `outputs/`, `results/runs/` and `results/inflight/outputs/`; "
             "each plan file holds its sweep commands. Core-hours at a core per run.\n"]
    for p in plans:
        name = p.resolve().relative_to(REPO) if p.resolve().is_relative_to(REPO) else p
        parts += [f"## {p.stem} (`{name}`)\n",
                  table(_cells((rel, scale, steps, states[rel])
                               for rel, scale, steps, _ in runs[p]),
                        per_step, overall) + "\n"]
    parts += ["## All plans\n", summary(overall, per_step)]
    return "\n".join(parts)


def main(argv=None) -> str:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("roots", type=Path, nargs="*", default=list(ROOTS))
    ap.add_argument("--plan", type=Path, nargs="+", default=[],
                    help="plan files (one table each)")
    ap.add_argument("--out", type=Path, help="also write the report here (markdown)")
    args = ap.parse_args(argv)
    text = report(args.plan, args.roots) if args.plan else table(found(args.roots))
    print(text)
    if args.out:
        args.out.write_text(text + "\n")
    return text


if __name__ == "__main__":
    main()
