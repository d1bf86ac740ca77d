"""Keep finished runs when ``outputs/`` does not survive a machine, and bring them back.

    python -m analysis.archive                 # outputs/ -> results/runs/ (commit it)
    python -m analysis.archive --restore       # results/runs/ -> outputs/ (a fresh machine)
    python -m analysis.archive --calibration   # calibration/ -> results/calibration/
    python -m analysis.archive --inflight      # unfinished runs' checkpoints -> results/inflight/

The archive holds each run's small files: ``config.yaml``, ``meta.json``, ``eval.csv``
and RCG's ``rcg.csv`` / HTS-CR's ``hts_cr_search.csv``, and, thinned and gzipped, its
per-episode ``curriculum.csv`` and a teacher's ``teacher.csv`` (no checkpoints or
models): ``curriculum.csv.gz`` keeps the columns the scripts read (``THIN``) at 4
significant digits, about 300 kB for a 1M-step grid-world run of 74k episodes, 70 kB
for a point-maze run. Only seeds 0-4 of a cell (``layout.SEEDS``, the seeds every cell
is run on) keep these logs: from a cell's sixth seed on (the seed plan's, the grid
world's 50) the small files suffice and the logs stay in ``outputs/`` (runs archived
before this rule keep theirs), so 50 grid-world seeds add about 3 kB a run, not 160 kB.
Such a seed keeps instead, in ``curriculum_summary.json`` (under 1 kB), the training
figures ``make traces`` computes from a log (``analysis/traces.py``: the mean complexity
and performance by quarter of the budget, the target's episodes), computed from its whole
log, so a failed seed's curriculum can still be read from the archive.
Finished runs are archived once (a run whose archived
``meta.json`` is the same is skipped); so is an unfinished HTS-CR search, with the
scores it has finished (each scoring run's config, meta and evaluation, and its
tie-break, the mean training performance on the target, written into its meta), so a
relaunch elsewhere continues the search instead of starting it again. Restoring copies
what ``outputs/`` lacks: a relaunched sweep then skips the finished runs and continues
the searches (their final runs start afresh), and ``make tables`` reads them.

An HTS-CR run's final run (``final/``) is archived with it, like a run of its own. Where
it replaces a final run of the older layout (in the run's own folder, moved by the runner
to ``final.fixed/``), the archive's old copy of that final run goes to
``results/archive/hts_cr_final_fixed/`` (kept, no longer read by the tables).

A run that trains otherwise than its archived copy (``replace=true`` moved the older one
aside in ``outputs/``, e.g. after a domain's budget changed) replaces that copy whole: the
copy's files are removed first, so no scoring run or final run of the older one stays
beside the new run's. Keep an older archived copy elsewhere first where it is still read
(as ``results/archive/gridworld_1M/`` keeps the grid world's runs at 1M). A run that
started before the copy's (an ``outputs/`` of a stale checkout) never replaces it: it is
left out and counted as older.

A run longer than a machine lasts (the ant at its plateau budget, a calibration) is kept
in flight with ``--inflight``: each unfinished run's latest checkpoint, with its config,
meta and whole logs (gzipped), goes to ``results/inflight/outputs/`` (from ``outputs/``)
or ``results/inflight/calibration/`` (from ``calibration/``), 0.4 MB for the ant, and
``--restore`` brings it back where the machine has none as far, so the relaunched sweep
resumes it exactly (``tests/test_archive.py``). The tables never read it; a copy goes
once its run has finished, in either tree or in the archive. HTS-CR searches keep their
finished scores instead (above).
"""

from __future__ import annotations

import argparse
import gzip
import json
import shutil
from pathlib import Path


from analysis.collect import ARCHIVE_DIGITS as DIGITS
from analysis.layout import SEEDS as LOGGED_SEEDS
from analysis.traces import QUARTERS, SUMMARY, curriculum_figures
from runner.folder import run_folders, trained_otherwise
from runner.io import read_meta, write_atomic, write_json

KEEP = ("config.yaml", "meta.json", "eval.csv", "rcg.csv", "hts_cr_search.csv")
SUB_KEEP = ("config.yaml", "meta.json", "eval.csv")
# per-episode logs of a finished run -> the columns kept (None: all), gzipped
THIN = {"curriculum.csv": ["step", "worker", "complexity", "performance"],
        "teacher.csv": None}


def _status(run: Path) -> str | None:
    return (read_meta(run) or {}).get("status")


def _copy(src: Path, dst: Path, names) -> int:
    dst.mkdir(parents=True, exist_ok=True)
    size = 0
    for name in names:
        if (src / name).exists():
            shutil.copy2(src / name, dst / name)
            size += (dst / name).stat().st_size
    return size


def _keeps_logs(path: Path) -> bool:
    """Whether the archive keeps the per-episode logs of the run at ``path`` (or of its
    final run, under it): seeds 0 to ``LOGGED_SEEDS - 1`` (the module's docstring)."""
    seed = next((p for p in reversed(path.parts) if p.startswith("seed=")), None)
    return seed is None or int(seed.split("=")[1]) < LOGGED_SEEDS


def _thin(src: Path, dst: Path) -> int:
    """Each per-episode log of ``THIN`` in ``src``, its columns kept, to ``<name>.gz``;
    where ``dst`` is a seed past ``LOGGED_SEEDS``, the training figures of ``make traces``
    computed from the log instead (``SUMMARY``)."""
    import pandas as pd
    size = 0
    if not _keeps_logs(dst):
        if (src / "curriculum.csv").exists():
            figures = curriculum_figures(pd.read_csv(src / "curriculum.csv"),
                                         read_meta(src)["total_steps"], QUARTERS)
            write_json(dst / SUMMARY, {"parts": QUARTERS, **figures})
            size += (dst / SUMMARY).stat().st_size
        return size
    for name, columns in THIN.items():
        if not (src / name).exists():
            continue
        df = pd.read_csv(src / name)
        out = dst / f"{name}.gz"
        (df[columns] if columns else df).to_csv(out, index=False, float_format=DIGITS,
                                                compression={"method": "gzip", "mtime": 0})
        size += out.stat().st_size
    return size


def _archive_search(run: Path, dst: Path) -> int:
    """An HTS-CR run's finished scoring runs, each with its tie-break in its meta."""
    from runner.hts_cr import target_training_performance
    size = 0
    for sub in sorted(run.glob("search/*/run_*")):
        if _status(sub) != "finished":
            continue
        out = dst / sub.relative_to(run)
        size += _copy(sub, out, SUB_KEEP)
        meta = json.loads((out / "meta.json").read_text())
        meta.setdefault("target_training_performance", target_training_performance(sub))
        (out / "meta.json").write_text(json.dumps(meta, indent=1))
    return size


def _archived(run: Path, copy: Path) -> bool:
    """``copy`` holds finished ``run`` already: the same ``meta.json``, its logs thinned
    where the archive keeps them (an HTS-CR run's final run too)."""
    meta = copy / "meta.json"
    final = run / "final"
    kept = ([f"{name}.gz" for name in THIN if (run / name).exists()] if _keeps_logs(copy)
            else [SUMMARY] if (run / "curriculum.csv").exists() else [])
    return (meta.exists() and meta.read_bytes() == (run / "meta.json").read_bytes()
            and all((copy / name).exists() for name in kept)
            and (not final.exists() or _archived(final, copy / "final")))


# where an HTS-CR run's older final run goes once a new one replaces it in the archive
FIXED_FINALS = Path("results/archive/hts_cr_final_fixed")
LEGACY_FINAL = ("eval.csv", "curriculum.csv.gz")


def _final(run: Path, dst: Path, rel: Path, legacy_to: Path | None) -> int:
    """An HTS-CR run's finished final run into ``dst/final``; the archive's copy of an
    older-layout final run (in ``dst`` itself) moved to ``legacy_to/rel``."""
    if _status(run / "final") != "finished":
        return 0
    if legacy_to is not None:
        old = [dst / name for name in LEGACY_FINAL if (dst / name).exists()]
        if old:
            (legacy_to / rel).mkdir(parents=True, exist_ok=True)
            for path in old:
                shutil.move(path, legacy_to / rel / path.name)
    return _copy(run / "final", dst / "final", KEEP) + _thin(run / "final", dst / "final")


def _trains_otherwise(run: Path, copy: Path) -> bool:
    """Whether the archived ``copy`` holds another run than ``run`` (``runner.identity``)."""
    from omegaconf import OmegaConf
    return bool(trained_otherwise(OmegaConf.load(run / "config.yaml"), copy))


def archive(src: Path, dst: Path, legacy_to: Path | None = None) -> dict:
    counts = {"finished": 0, "searches": 0, "unchanged": 0, "replaced": 0, "older": 0,
              "bytes": 0}
    for run in run_folders(src):
        status, rel = _status(run), run.relative_to(src)
        hts_cr = (run / "hts_cr_search.csv").exists()
        if status != "finished" and not hts_cr:
            continue
        if status == "finished" and _archived(run, dst / rel):
            counts["unchanged"] += 1
            continue
        if _trains_otherwise(run, dst / rel):
            started, copy_started = ((read_meta(r) or {}).get("start_time") for r in (run, dst / rel))
            if started and copy_started and started < copy_started:   # ISO times, UTC
                counts["older"] += 1
                continue
            shutil.rmtree(dst / rel)   # another run's copy: none of its files stay
            counts["replaced"] += 1
        if status != "finished" and _status(dst / rel) == "finished":
            continue   # a finished archived run entered again (a new final run): kept till done
        counts["bytes"] += _copy(run, dst / rel, KEEP)
        if status == "finished":
            counts["bytes"] += _thin(run, dst / rel)
        if hts_cr:
            counts["bytes"] += _archive_search(run, dst / rel)
            counts["bytes"] += _final(run, dst / rel, rel, legacy_to)
        counts["finished" if status == "finished" else "searches"] += 1
    return counts


def restore(src: Path, dst: Path) -> dict:
    counts = {"restored": 0, "present": 0}
    for run in run_folders(src):
        target = dst / run.relative_to(src)
        if (target / "meta.json").exists():
            counts["present"] += 1
            continue
        shutil.copytree(run, target, dirs_exist_ok=True)
        counts["restored"] += 1
    return counts


def archive_calibration(src: Path, dst: Path, old_to: Path, unfinished: bool = False) -> int:
    """Each domain's finished calibration runs (``calibration/<d>/uniform/seed=*``) to
    ``dst/<d>/seed=*`` with their config, meta and evaluations; a domain's earlier
    calibration there, of other runs, moves to ``old_to/<d>`` first. ``unfinished``: the
    runs still training or stopped too (a calibration stopped once its plateau test has
    passed; ``analysis.calibrate_budget`` decides it on the lengths it has reached)."""
    done = 0
    for run in run_folders(src, "*/uniform/seed=*"):
        if _status(run) != "finished" and not unfinished:
            continue
        domain = run.parent.parent.name
        copy = dst / domain / run.name
        if (copy / "meta.json").exists() and (copy / "meta.json").read_bytes() == \
                (run / "meta.json").read_bytes():
            continue
        if (dst / domain).exists() and not (copy / "config.yaml").exists() \
                and not (old_to / domain).exists():
            old_to.mkdir(parents=True, exist_ok=True)
            shutil.move(dst / domain, old_to / domain)
        _copy(run, copy, ("config.yaml", "meta.json", "eval.csv"))
        done += 1
    return done


# unfinished runs' latest checkpoints, by the tree they came from (never read by the tables)
INFLIGHT = Path("results/inflight")
TREES = {"outputs": "*/*/seed=*", "calibration": "*/uniform/seed=*"}
# what a resume reads beside its checkpoint: kept as they are, or whole and gzipped
INFLIGHT_KEEP = ("config.yaml", "meta.json", "eval.csv", "rcg.csv")
INFLIGHT_GZIP = ("curriculum.csv", "teacher.csv")


def _latest(run: Path) -> Path | None:
    """The checkpoint folder ``ckpt/latest`` names, where it is there."""
    pointer = run / "ckpt" / "latest"
    if not pointer.exists():
        return None
    folder = run / "ckpt" / pointer.read_text().strip()
    return folder if folder.is_dir() else None


def _step(run: Path) -> int:
    """The env step of a run's latest checkpoint (-1: none)."""
    latest = _latest(run)
    return int(latest.name.split("_")[-1]) if latest else -1


def _finished(*folders: Path) -> bool:
    return any(_status(f) == "finished" for f in folders)


def _gzip(src: Path, dst: Path, unzip: bool = False) -> None:
    """``src`` gzipped into ``dst`` (no time stamp: the same bytes give the same file), or
    with ``unzip`` the other way."""
    with (gzip.open(src, "rb") if unzip else open(src, "rb")) as f, \
            (open(dst, "wb") if unzip else gzip.GzipFile(dst, "wb", mtime=0)) as z:
        shutil.copyfileobj(f, z)


def _keep_inflight(run: Path, copy: Path) -> int:
    """``run``'s meta, its latest checkpoint and then its logs (so they hold every row the
    checkpoint counts) into ``copy``, gzipped (the workers' pickled physics shrink 20-fold),
    replacing it whole once the checkpoint loads."""
    from runner.checkpoint import _loadable
    tmp = copy.with_name(copy.name + ".tmp")
    for attempt in range(3):   # the run may rotate its checkpoints while they are copied
        shutil.rmtree(tmp, ignore_errors=True)
        _copy(run, tmp, INFLIGHT_KEEP)
        latest = _latest(run)
        try:
            shutil.copytree(latest, tmp / "raw")
            break
        except (OSError, TypeError):
            if attempt == 2:
                raise
    _loadable(tmp / "raw")   # a damaged checkpoint never replaces a copy
    (tmp / "ckpt" / latest.name).mkdir(parents=True)
    for f in (tmp / "raw").iterdir():
        _gzip(f, tmp / "ckpt" / latest.name / f"{f.name}.gz")
    shutil.rmtree(tmp / "raw")
    write_atomic(tmp / "ckpt" / "latest", latest.name + "\n")
    for name in INFLIGHT_GZIP:
        if (run / name).exists():
            _gzip(run / name, tmp / f"{name}.gz")
    shutil.rmtree(copy, ignore_errors=True)
    tmp.rename(copy)
    return sum(p.stat().st_size for p in copy.rglob("*") if p.is_file())


def archive_inflight(trees: dict[str, Path], dst: Path = INFLIGHT,
                     done: Path | None = None) -> dict:
    """Each unfinished run of ``trees`` (``TREES``' names -> folders) that has a checkpoint
    (not an HTS-CR search) into ``dst/<tree>/``, where its copy there is older; a copy
    whose run has finished (in its tree, or archived in ``done``) is removed."""
    counts = {"kept": 0, "unchanged": 0, "dropped": 0, "bytes": 0}
    for tree, src in trees.items():
        for run in run_folders(src, TREES[tree]):
            rel = run.relative_to(src)
            copy = dst / tree / rel
            if _finished(run) or (run / "hts_cr_search.csv").exists() or _latest(run) is None:
                continue
            if _step(copy) >= _step(run):
                counts["unchanged"] += 1
                continue
            counts["bytes"] += _keep_inflight(run, copy)
            counts["kept"] += 1
        for copy in run_folders(dst / tree, TREES[tree]):
            rel = copy.relative_to(dst / tree)
            if _finished(src / rel, *([done / rel] if done and tree == "outputs" else [])):
                shutil.rmtree(copy)
                counts["dropped"] += 1
    return counts


def restore_inflight(trees: dict[str, Path], src: Path = INFLIGHT) -> dict:
    """Each copy of ``src/<tree>/`` into its tree's folder where that holds the run neither
    finished nor checkpointed as far, unzipped, so a relaunch resumes it."""
    counts = {"restored": 0, "present": 0}
    for tree, dst in trees.items():
        for copy in run_folders(src / tree, TREES[tree]):
            target = dst / copy.relative_to(src / tree)
            if _finished(target) or _step(target) >= _step(copy):
                counts["present"] += 1
                continue
            latest = _latest(copy)
            (target / "ckpt" / latest.name).mkdir(parents=True, exist_ok=True)
            for f in latest.iterdir():
                _gzip(f, target / "ckpt" / latest.name / f.name.removesuffix(".gz"), unzip=True)
            _copy(copy, target, INFLIGHT_KEEP)
            for name in INFLIGHT_GZIP:
                if (copy / f"{name}.gz").exists():
                    _gzip(copy / f"{name}.gz", target / name, unzip=True)
            write_atomic(target / "ckpt" / "latest", latest.name + "\n")
            counts["restored"] += 1
    return counts


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--restore", action="store_true", help="archive -> outputs")
    ap.add_argument("--calibration", action="store_true",
                    help="calibration/ -> results/calibration/ (an earlier calibration of a "
                         "domain, without config.yaml, to results/archive/calibration_v1/)")
    ap.add_argument("--unfinished", action="store_true",
                    help="with --calibration: the unfinished calibration runs too")
    ap.add_argument("--inflight", action="store_true",
                    help="unfinished runs' latest checkpoints (outputs/, calibration/) -> "
                         "results/inflight/ (--restore brings them back)")
    ap.add_argument("--outputs", type=Path, default=Path("outputs"))
    ap.add_argument("--calibrations", type=Path, default=Path("calibration"),
                    help="the calibration runs' folder (calibration/)")
    ap.add_argument("--archive", type=Path, default=Path("results/runs"))
    ap.add_argument("--fixed-finals", type=Path, default=FIXED_FINALS,
                    help="where older-layout HTS-CR final runs go once replaced")
    args = ap.parse_args(argv)
    trees = {"outputs": args.outputs, "calibration": args.calibrations}
    if args.inflight and not args.restore:
        c = archive_inflight(trees, done=args.archive)
        print(f"kept {c['kept']} unfinished runs' latest checkpoints in {INFLIGHT} "
              f"({c['unchanged']} there as far already; {c['dropped']} copies of runs "
              f"since finished removed; {c['bytes'] / 1e6:.1f} MB written)")
        return c
    if args.calibration:
        n = archive_calibration(args.calibrations, Path("results/calibration"),
                                Path("results/archive/calibration_v1"), args.unfinished)
        print(f"archived {n} {'' if args.unfinished else 'finished '}calibration runs into "
              "results/calibration")
        return {"calibration": n}
    if args.restore:
        c = restore(args.archive, args.outputs)
        print(f"restored {c['restored']} runs into {args.outputs} "
              f"({c['present']} there already)")
        c["inflight"] = restore_inflight(trees)["restored"]
        print(f"restored {c['inflight']} unfinished runs from {INFLIGHT} to their latest "
              f"checkpoint: a relaunch resumes them")
    else:
        c = archive(args.outputs, args.archive, legacy_to=args.fixed_finals)
        total = sum(p.stat().st_size for p in args.archive.rglob("*") if p.is_file())
        print(f"archived {c['finished']} finished runs and {c['searches']} unfinished "
              f"HTS-CR searches into {args.archive} ({c['replaced']} replacing a copy of "
              f"another run; {c['older']} older than the other run archived there, left "
              f"out), {c['unchanged']} finished runs there already "
              f"({c['bytes'] / 1e6:.1f} MB written; "
              f"the archive holds {total / 1e6:.1f} MB)")
    return c


if __name__ == "__main__":
    main()
