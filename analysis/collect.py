"""Run folders -> one tidy frame (domain, method, formulation, workers, noise, seed,
step, metric). A folder with a missing or half-written file is reported by name and
skipped; it never silently drops out of a mean. Several roots combine (``outputs/`` and
the archive ``results/runs/``): a run found under two of them, at the same path below
each, is one run when its commit, config and ``eval.csv`` agree; otherwise the first
root's copy is tabled and the other is named among the skipped runs (the default puts
the archive first, so a local run of an archived cell never changes the tables). The
same frame, saved as ``results/runs.csv``, can be read back with :func:`load`, so the
committed aggregate rebuilds the tables and figures without the run folders."""

from __future__ import annotations

import copy
import functools
import json
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import yaml
from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException

import runner.methods  # noqa: F401 - each method declares the domain blocks it trains with
from analysis.layout import BEST_SCORE
from runner.folder import is_replaced
from runner.identity import differences
from runner.io import read_meta

COLUMNS = ["domain", "method", "baseline", "progression", "formulation", "workers", "noise",
           "seed", "step", "metric", "run"]
# an evaluation's mean return beside its metric (NaN where the run's eval.csv lacks it)
EVAL_COLUMNS = ["return"]
# per run, repeated on its rows: the budget T, every env step it spent (HTS-CR's search
# included) and the domain's fixed sample-efficiency threshold; NaN where a runs.csv
# written before them lacks them
RUN_COLUMNS = ["budget", "env_steps", "search_steps", "threshold"]
# how the tables and figures show a run: from the repository's current config files (the
# domain's ``table`` node, the progression's or baseline's ``title``), so a label changed
# after a run re-tabulates it; a domain or method the repository lacks takes the run's own
DISPLAY_COLUMNS = ["domain_label", "unit", "order", "metric_name", "label"]
ALL_COLUMNS = COLUMNS + EVAL_COLUMNS + RUN_COLUMNS + DISPLAY_COLUMNS
CONF = Path(__file__).resolve().parents[1] / "conf"
# the run folders an HTS-CR run holds: its scores' sub-runs, its final run and the final
# run an older layout kept in the run's own folder (runner.hts_cr)
HTS_CR_PARTS = ("search", "final", "final.fixed")


@dataclass
class Skipped:
    run: str
    reason: str
    # a local copy of an archived cell that is another run: said on the console, not in
    # the tables, so that a local run (make run) leaves the committed tables as they are
    local: bool = False


def find_runs(root: Path) -> list[Path]:
    """Folders holding a run: a ``meta.json`` or ``config.yaml`` or ``eval.csv``. HTS-CR's
    sub-runs (:data:`HTS_CR_PARTS` under an HTS-CR run) are its own and not listed, nor
    are folders that ``replace=true`` moved aside (``<name>.replaced-<time>``)."""
    found = []
    for dirpath, dirnames, filenames in os.walk(root):
        here = Path(dirpath)
        if "hts_cr_search.csv" in filenames:
            dirnames[:] = [d for d in dirnames if d not in HTS_CR_PARTS]
        dirnames[:] = [d for d in dirnames
                       if d not in ("ckpt", ".hydra", ".submitit") and not is_replaced(d)]
        if {"meta.json", "config.yaml", "eval.csv"} & set(filenames):
            found.append(here)
    return sorted(found)


def _read_complete_csv(path: Path) -> pd.DataFrame:
    text = path.read_text()
    if not text.endswith("\n"):
        raise ValueError(f"{path.name} is half-written (its last line is incomplete)")
    df = pd.read_csv(path)
    if not {"step", "metric"} <= set(df.columns):
        raise ValueError(f"{path.name} lacks the step and metric columns")
    if df[["step", "metric"]].isna().any().any():
        raise ValueError(f"{path.name} has empty step or metric values")
    return df


def eval_path(run: Path) -> Path:
    """A run's evaluation log: an HTS-CR run's is its final run's (``final/``, or its own
    folder in the older layout)."""
    final = Path(run) / "final" / "eval.csv"
    return final if final.exists() else Path(run) / "eval.csv"


def best_scored(log: pd.DataFrame) -> pd.Series:
    """An HTS-CR search log's (``hts_cr_search.csv``) row of the curriculum it chose: its
    score, and the env steps spent when it was scored."""
    if log.empty or not {"curriculum", "score", "best_curriculum"} <= set(log.columns):
        raise ValueError("hts_cr_search.csv holds no scored curriculum")
    return log[log.curriculum == log.best_curriculum.iloc[-1]].iloc[0]


def best_score_rows(run: Path, frame: pd.DataFrame) -> pd.DataFrame:
    """An HTS-CR run's search as one row: the best curriculum's score (the mean final
    target evaluation of its runs), at the search's env steps when it was scored."""
    best = best_scored(pd.read_csv(Path(run) / "hts_cr_search.csv"))
    row = frame.iloc[:1].copy()
    row["method"] = row.method + BEST_SCORE
    row["label"] = row.label + " (best score)"
    row["step"], row["metric"], row["return"] = int(best.env_steps), float(best.score), math.nan
    return row


def load_run(path: Path) -> pd.DataFrame:
    """The run's evaluations as tidy rows (an HTS-CR run's final run, and its best score,
    :func:`best_score_rows`); raises ValueError saying what is wrong."""
    for name in ("meta.json", "config.yaml"):
        if not (path / name).exists():
            raise ValueError(f"{name} is missing")
    try:
        meta = json.loads((path / "meta.json").read_text())
    except json.JSONDecodeError:
        raise ValueError("meta.json is half-written (not valid JSON)") from None
    if meta.get("status") != "finished":   # before eval.csv: an archived search lacks it
        raise ValueError(f"not finished (status {meta.get('status')!r})")
    if not eval_path(path).exists():
        raise ValueError("eval.csv is missing")
    try:
        cfg = OmegaConf.load(path / "config.yaml")
        for key in ("domain.name", "method", "baseline.name", "progression.name", "seed",
                    "workers", "noise.kind"):
            if OmegaConf.select(cfg, key) is None:
                raise ValueError(f"config.yaml lacks {key}")
    except (yaml.YAMLError, OmegaConfBaseException, AttributeError, TypeError) as e:
        raise ValueError(f"config.yaml is not a run's config ({type(e).__name__}: "
                         f"{str(e).splitlines()[0] if str(e) else ''})") from None
    earlier = earlier_budget(cfg)
    if earlier:
        raise ValueError(earlier)
    ev = _read_complete_csv(eval_path(path))
    search = 0
    hts_cr = (path / "hts_cr_search.csv").exists()
    if hts_cr:
        log = pd.read_csv(path / "hts_cr_search.csv")
        search = int(log.env_steps.max()) if len(log) else 0
    display = run_display(cfg)
    frame = pd.DataFrame({
        **display,
        "domain": cfg.domain.name, "method": cfg.method, "baseline": cfg.baseline.name,
        "progression": cfg.progression.name,
        "formulation": cfg.progression.get("formulation"), "workers": int(cfg.workers),
        "noise": cfg.noise.kind, "seed": int(cfg.seed), "step": ev.step.astype(int),
        "metric": ev.metric.astype(float), "run": str(path),
        "return": ev["return"].astype(float) if "return" in ev else math.nan,
        "budget": OmegaConf.select(cfg, "total_steps", default=math.nan),
        "env_steps": search + int(ev.step.max()), "search_steps": search,
        # the current threshold, like the labels (reporting, not what the run trained with)
        "threshold": repo_config("domain", str(cfg.domain.name)).get("eval", {}).get(
            "threshold", OmegaConf.select(cfg, "domain.eval.threshold", default=math.nan)),
    })[ALL_COLUMNS]
    return pd.concat([frame, best_score_rows(path, frame)], ignore_index=True) if hts_cr \
        else frame


def earlier_budget(cfg) -> str | None:
    """Why a run is not of today's budget, or ``None``: it trained the steps its budget
    had then (no ``total_steps`` of its own) and the repository's domain config gives that
    budget other steps now (a recalibration), so it would mix two budgets in one cell."""
    name = OmegaConf.select(cfg, "budget.name")
    steps = OmegaConf.select(cfg, "total_steps")
    then = OmegaConf.select(cfg, f"domain.budgets.{name}") if name else None
    today = (repo_config("domain", str(cfg.domain.name)).get("budgets") or {}).get(name)
    if steps is None or then != steps or today is None or today == then:
        return None
    return (f"trained at the {name} budget's earlier {int(then):,} steps (today "
            f"{int(today):,}): to rerun with replace=true")


def repo_config(group: str, name: str) -> dict:
    """``conf/<group>/<name>.yaml`` as a plain dict, interpolations unresolved (a copy:
    each file is read once per process, though every run of a table asks for it)."""
    return copy.deepcopy(_read_repo_config(group, name))


@functools.lru_cache(maxsize=None)
def _read_repo_config(group: str, name: str) -> dict:
    path = CONF / group / f"{name}.yaml"
    return OmegaConf.to_container(OmegaConf.load(path), resolve=False) if path.exists() else {}


def domain_display(name: str, node=None) -> dict:
    """A domain's label, unit, table order and metric name: from
    ``conf/domain/<name>.yaml``, else from ``node`` (a run's ``domain`` config, for a
    domain from outside the repository), else the name itself (unit "", last)."""
    repo = repo_config("domain", name)
    table = repo.get("table") or (OmegaConf.select(node, "table") if node is not None
                                  else None) or {}
    metric = repo.get("eval", {}).get("metric") \
        or (OmegaConf.select(node, "eval.metric") if node is not None else None) or "metric"
    return {"domain_label": table.get("label", name), "unit": table.get("unit", ""),
            "order": int(table.get("order", 99)), "metric_name": metric}


def method_label(cfg) -> str:
    """The row name: the baseline's title, or the progression's, with its noise and
    worker count where not the defaults (the titles of the repository's current config
    files first, then the run's own); the method's folder name where neither has one."""
    b, p = cfg.baseline, cfg.progression
    if b.name != "none":
        return str(repo_config("baseline", b.name).get("title") or b.get("title") or b.name)
    title = repo_config("progression", p.name).get("title") or p.get("title")
    if not title:
        return str(cfg.method)
    title = str(title).replace("${progression.formulation}", str(p.get("formulation")))
    if cfg.noise.kind != "none":
        title += f", {cfg.noise.kind} noise"
    if int(cfg.workers) != int(OmegaConf.select(cfg, "domain.workers", default=cfg.workers)):
        title += f", {int(cfg.workers)} worker{'s' if int(cfg.workers) > 1 else ''}"
    return title


def default_label(method: str) -> str:
    """A named method's title (``conf/method/<method>.yaml``, composed), for a table row
    with no run yet; the name itself for a method that is not named there."""
    if not (CONF / "method" / f"{method}.yaml").exists():
        return method
    from runner.compose import compose
    return method_label(compose(f"method={method}"))


def run_display(cfg) -> dict:
    return {**domain_display(str(cfg.domain.name), cfg.domain), "label": method_label(cfg)}


def _fill_display(df: pd.DataFrame) -> pd.DataFrame:
    """A runs.csv written before the display columns: fill them from the config files."""
    df = df.reindex(columns=ALL_COLUMNS)
    df[DISPLAY_COLUMNS] = df[DISPLAY_COLUMNS].astype(object)
    for name in df.domain.unique():
        rows = df.domain == name
        for k, v in domain_display(name).items():
            df.loc[rows & df[k].isna(), k] = v
    missing = df.label.isna()
    if missing.any():
        keys = ["method", "baseline", "progression", "formulation", "noise", "workers", "domain"]
        runs = df.loc[missing, keys].drop_duplicates()
        labels = {tuple(r): method_label(OmegaConf.create({
            "method": r.method, "baseline": {"name": r.baseline}, "noise": {"kind": r.noise},
            "progression": {"name": r.progression,
                            "formulation": None if pd.isna(r.formulation) else r.formulation},
            "workers": int(r.workers),
            "domain": {"workers": repo_config("domain", r.domain).get("workers", r.workers)}}))
            for r in runs.itertuples(index=False)}
        df.loc[missing, "label"] = [labels[tuple(r)] for r in
                                    df.loc[missing, keys].itertuples(index=False)]
    return df


def difference(a: Path, b: Path) -> str | None:
    """How two copies of a run differ (their commit, what they train with, or their
    ``eval.csv``), or None when they are the same run; the thinned logs of an archive
    and the reporting keys of their configs are not compared."""
    def commit(p):
        return (read_meta(p) or {}).get("git_commit")
    if commit(a) != commit(b):
        return f"commit {commit(a)} vs {commit(b)}"
    changed = differences(*(OmegaConf.to_container(OmegaConf.load(p / "config.yaml"),
                                                   resolve=True) for p in (a, b)))
    if changed:
        return "config.yaml (" + "; ".join(changed[:3]) + ")"
    if eval_path(a).read_bytes() != eval_path(b).read_bytes():
        return "eval.csv"
    return None


def collect(roots) -> tuple[pd.DataFrame, list[Skipped]]:
    """The finished runs under ``roots`` (one folder or several); a run under several
    roots counts once, and where the copies are not the same run (a local run of a cell
    the archive holds from another commit), the first root's is tabled and the other
    named among the skipped runs."""
    roots = [Path(roots)] if isinstance(roots, (str, Path)) else [Path(r) for r in roots]
    copies: dict[Path, list] = {}  # path below its root -> [(folder, frame or error)]
    for root in roots:
        for path in find_runs(root):
            try:
                got = load_run(path)
            except (ValueError, OSError, pd.errors.ParserError) as e:
                got = e
            copies.setdefault(path.relative_to(root), []).append((path, got))
    frames, skipped = [], []
    for rel, found in sorted(copies.items()):
        good = [(p, f) for p, f in found if isinstance(f, pd.DataFrame)]
        if not good:
            skipped.append(Skipped(str(found[0][0]), str(found[0][1])))
            continue
        for other, _ in good[1:]:
            why = difference(good[0][0], other)
            if why:
                skipped.append(Skipped(str(other), f"not tabled: {good[0][0]} holds another "
                                       f"run of {rel} ({why} differ), and its source comes "
                                       "first", local=True))
        frames.append(good[0][1])
    df = (pd.concat(frames, ignore_index=True) if frames
          else pd.DataFrame(columns=ALL_COLUMNS))
    return df, skipped


class NoRuns(Exception):
    """Nothing to build tables or figures from."""


def load(source) -> tuple[pd.DataFrame, list[Skipped]]:
    """The tidy frame from folders of runs (one or several, see :func:`collect`) or from
    a ``runs.csv`` written earlier. Raises :class:`NoRuns` when there is not a single
    finished run, so a typo in the path never overwrites the committed results with
    empty tables."""
    sources = [Path(source)] if isinstance(source, (str, Path)) else [Path(s) for s in source]
    if len(sources) > 1 or (sources and sources[0].is_dir()):
        missing = [s for s in sources if not s.is_dir()]
        if missing:
            raise NoRuns(f"{missing[0]} is not a folder of runs (several sources must all "
                         "be folders)")
        df, skipped = collect(sources)
    elif sources[0].is_file():
        df = pd.read_csv(sources[0])
        missing = set(COLUMNS) - set(df.columns)
        if missing:
            raise NoRuns(f"{sources[0]} is not a runs.csv: it lacks {sorted(missing)}")
        df, skipped = _fill_display(df), []
    else:
        raise NoRuns(f"{sources[0]} does not exist: train first (python train.py ...) or "
                     "read the committed aggregate with RUNS=results/runs.csv")
    if df.empty:
        raise NoRuns(f"no finished run under {', '.join(map(str, sources))}"
                     + (f" ({len(skipped)} skipped: {skipped[0].run}: {skipped[0].reason} ...)"
                        if skipped else ""))
    return df, skipped


# the significant digits the archive keeps of a per-episode log (``make archive``)
ARCHIVE_DIGITS = "%.4g"


def at_archive_precision(values: pd.Series) -> pd.Series:
    """``values`` as the archive stores them, so that a threshold on a logged value
    (the target's complexity) counts the same in ``outputs/`` and in its archived copy."""
    return pd.to_numeric(values.map(ARCHIVE_DIGITS.__mod__))


# where the runs are when no source is named: the run folders and the archive
DEFAULT_SOURCES = (Path("outputs"), Path("results/runs"))


def twin(path: Path, under: Path, to: Path) -> Path | None:
    """``path`` with the folder ``under`` in it replaced by ``to`` (a run folder's copy
    in the archive, or an archived run's place under ``outputs/``), or None where
    ``path`` does not lie under such a folder."""
    parts, sub = Path(path).parts, Path(under).parts
    for i in range(len(parts) - len(sub) + 1):
        if parts[i:i + len(sub)] == sub:
            return Path(*parts[:i], *Path(to).parts, *parts[i + len(sub):])
    return None


def run_file(run: Path, name: str) -> Path | None:
    """A run's file ``name``, or its archived ``name.gz`` (thinned, ``make archive``):
    in the folder ``run`` (an HTS-CR run: its final run's folder first), else, for a
    folder under ``outputs/``, in its archive copy under ``results/runs/``; None when
    neither has it."""
    run = Path(run)
    places = [run, twin(run, *DEFAULT_SOURCES)]
    # an HTS-CR run's logs are its final run's
    places = [q for place in filter(None, places) for q in (place / "final", place)]
    for place in places:
        for found in (place / name, place / f"{name}.gz"):
            if found.exists():
                return found
    return None


def default_sources() -> list[Path]:
    """The default sources that exist, the archive first (a run in both is named by its
    archived copy, so the aggregate written is the same with or without ``outputs/``), or
    the committed aggregate when none does."""
    return [p for p in reversed(DEFAULT_SOURCES) if p.is_dir()] or [Path("results/runs.csv")]


def add_runs_argument(ap) -> None:
    """The ``--runs`` option that ``make tables`` and ``make figures`` share."""
    ap.add_argument("--runs", type=Path, nargs="+", default=None,
                    help="folders of run folders (a run in two of them counts once), or a "
                         "runs.csv written earlier; default: outputs and results/runs")


def load_for_cli(source, command: str) -> tuple[pd.DataFrame, list[Skipped]]:
    """:func:`load` for the ``make tables`` / ``make figures`` CLIs: each skipped run on
    stderr, and no finished run stops the command before it writes anything."""
    try:
        df, skipped = load(source)
    except NoRuns as e:
        sys.exit(f"{command}: {e}; nothing written")
    for s in skipped:
        print(f"skipped {s.run}: {s.reason}", file=sys.stderr)
    return df, skipped
