"""A run folder's lifecycle: the folder describes itself with ``config.yaml`` (the
resolved config) and ``meta.json`` (commit, versions, host, times, attempts, status).
Running the same config on the same folder again resumes (the method's own
checkpoints) or skips a finished run; a folder holding another config stops, or with
``replace=true`` is moved aside. One process at a time trains a folder: a second one
launched on it while the first trains stops (:class:`FolderBusy`; a sweep skips the
job), so two sweeps may share the seeds they cover. What trains inside the folder is
the caller's ``train(cfg, out) -> final metric``: this module knows no method."""

from __future__ import annotations

import shutil
import sys
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Callable

from omegaconf import DictConfig, OmegaConf

from runner.config import ConfigError
from runner.identity import differences, identity
from runner.io import now, read_json, run_meta, write_json

REPO = Path(__file__).resolve().parents[1]
REPLACED = ".replaced-"   # the suffix of a folder that replace=true moved aside


def is_replaced(name: str) -> bool:
    """Whether a folder name is one that ``replace=true`` moved aside (never a run)."""
    return REPLACED in name


def run_folders(root: Path, pattern: str = "*/*/seed=*") -> list[Path]:
    """The run folders under ``root`` matching ``pattern`` (by default
    ``<domain>/<method>/seed=<n>``) that hold a ``meta.json``, not those that
    ``replace=true`` moved aside."""
    return sorted(p.parent for p in Path(root).glob(f"{pattern}/meta.json")
                  if not is_replaced(p.parent.name))


Train = Callable[[DictConfig, Path], float]

# what Hydra writes into a job's folder before the job runs
HYDRA_ONLY = {".hydra", "train.log"}


def drop_unstarted(out: Path) -> bool:
    """Remove ``out`` where it holds only what Hydra wrote before the job ran (its
    ``.hydra/`` and ``train.log``): a job stopped by its config never leaves an empty
    run folder behind. A folder holding anything else (a run) is left as it is."""
    out = Path(out)
    if not out.is_dir() or not {p.name for p in out.iterdir()} <= HYDRA_ONLY:
        return False
    shutil.rmtree(out)
    return True


class FolderBusy(ConfigError):
    """Another process is training the run folder: a sweep skips the job, a single run
    stops."""


@contextmanager
def held(out: Path):
    """Hold ``out`` for this process: an exclusive ``flock`` on ``.<name>.lock`` beside
    the folder (beside it, so that ``replace=true`` can move the folder aside while held),
    or :class:`FolderBusy` when another process holds it. The operating system lets go
    when the process ends, however it ends, so a killed run never leaves it held; on a
    system without ``fcntl`` (Windows) nothing is locked."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not on Linux or macOS
        yield
        return
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out.parent / f".{out.name}.lock", "a") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise FolderBusy(f"{out}: another process is training this run folder "
                             f"(it holds {lock.name}); wait for it, or choose another "
                             f"out_dir") from None
        yield


def run_in_folder(cfg: DictConfig, out: Path, train: Train, quiet: bool = False,
                  pending: Callable[[DictConfig, Path], str | None] | None = None) -> float:
    """``train`` in ``out`` with the folder's lifecycle, holding the folder (:func:`held`)
    throughout; the final metric. A finished run is not trained again: its recorded
    metric is returned, unless ``pending(cfg, out)`` says why it must be entered again
    (a method made of run folders of its own, each of which skips or resumes itself)."""
    out = Path(out)
    with held(out):
        return _run_held(cfg, out, train, quiet, pending)


def _run_held(cfg: DictConfig, out: Path, train: Train, quiet: bool, pending=None) -> float:
    check_same_run(cfg, out)
    out.mkdir(parents=True, exist_ok=True)
    meta_path = out / "meta.json"
    meta = read_json(meta_path) if meta_path.exists() else {}
    why = pending(cfg, out) if pending and meta.get("status") == "finished" else None
    if why:
        print(f"{out}: finished, but {why}: entering it again", file=sys.stderr)
    elif meta.get("status") == "finished":
        if not quiet:
            print(f"{out}: finished already (final {cfg.domain.eval.metric} "
                  f"{meta.get('final_metric')}); skipped")
        return float(meta["final_metric"])
    OmegaConf.save(cfg, out / "config.yaml", resolve=True)
    meta.update(run_meta(REPO))
    meta.update(identity(OmegaConf.to_container(cfg, resolve=True)))
    meta.update({"domain": cfg.domain.name, "method": cfg.method, "seed": cfg.seed,
                 "status": "running", "total_steps": int(cfg.total_steps)})
    meta.setdefault("start_time", now())
    if meta.get("attempts"):
        meta["resumed_at"] = [*meta.get("resumed_at", []), now()]
    # A folder first run here times every attempt (record_wall); one that an earlier
    # version of this module ran, and which was interrupted, timed only its last.
    meta["wall_whole"] = meta.get("wall_whole", not meta.get("attempts"))
    meta["attempts"] = meta.get("attempts", 0) + 1
    meta["wall_before_attempt"] = meta.get("wall_seconds", 0.0)
    meta["attempt_started_unix"] = time.time()
    write_json(meta_path, meta)
    try:
        final = train(cfg, out)
    except KeyboardInterrupt:
        _end_attempt(meta_path, status="interrupted")
        raise
    except BaseException as e:
        _end_attempt(meta_path, status="failed", error=f"{type(e).__name__}: {e}")
        raise
    _end_attempt(meta_path, status="finished", final_metric=final, timed=True)
    if not quiet:
        print(f"{out}: final {cfg.domain.eval.metric} on the target task = {final:.4g}")
    return final


def wall_whole(meta: dict) -> bool:
    """Whether a finished run's ``wall_seconds`` covers all of its attempts: always since
    attempts are timed (``wall_whole``); before, only for a run finished in one."""
    return meta.get("wall_whole", meta.get("attempts", 1) == 1)


def _wall(meta: dict) -> float:
    return round(meta["wall_before_attempt"] + time.time() - meta["attempt_started_unix"], 1)


def _end_attempt(meta_path: Path, timed: bool = False, **fields) -> None:
    """The attempt's end in ``meta.json``, over what :func:`record_wall` wrote during it;
    ``timed``: the attempt ran to the end, so all of its time counts."""
    meta = read_json(meta_path)
    meta.update(fields, end_time=now())
    if timed:
        meta["wall_seconds"] = _wall(meta)
    write_json(meta_path, meta)


def record_wall(out: Path) -> None:
    """Bring the run's ``wall_seconds`` up to now: its earlier attempts, each up to the
    last point it made durable, and this one so far. Called where progress becomes
    durable (a checkpoint, a scored HTS-CR curriculum), so a resumed run's wall time is
    what training it once through cost, not its last attempt's. A folder that
    :func:`run_in_folder` is not timing is left alone."""
    meta_path = Path(out) / "meta.json"
    meta = read_json(meta_path) if meta_path.exists() else {}
    if meta.get("status") == "running" and "attempt_started_unix" in meta:
        meta["wall_seconds"] = _wall(meta)
        write_json(meta_path, meta)


def trained_otherwise(cfg: DictConfig, out: Path) -> list[str]:
    """The values (``key: old -> new``) that the run in ``out`` trained with and ``cfg``
    would change; none where the folder holds no run."""
    saved = out / "config.yaml"
    if not saved.exists():
        return []
    return differences(OmegaConf.to_container(OmegaConf.load(saved), resolve=True),
                       OmegaConf.to_container(cfg, resolve=True))


def check_same_run(cfg: DictConfig, out: Path) -> None:
    """A folder that holds a run (finished or not) that trains with other values
    (``runner.identity``: an older schema migrated first; reporting keys and the
    folder's place do not count) is never resumed or skipped as if it were this one:
    stop naming the differing keys, or with ``replace=true`` move it aside and train
    afresh."""
    changes = trained_otherwise(cfg, out)
    if not changes:
        return
    if cfg.get("replace"):
        aside = out.with_name(f"{out.name}{REPLACED}{now().replace(':', '')}")
        out.rename(aside)
        print(f"{out}: held another config; moved to {aside}", file=sys.stderr)
        return
    shown = "; ".join(changes[:8]) + (f"; and {len(changes) - 8} more" if len(changes) > 8 else "")
    raise ConfigError(
        f"config error: {out} holds a run that trains with other values ({shown}); rerun with "
        f"replace=true to move it aside and train afresh, or choose another out_dir")
