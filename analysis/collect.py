"""Run folders -> one tidy frame (domain, method, formulation, workers, noise, seed,
step, metric). A folder with a missing or half-written file is reported by name and
skipped; it never silently drops out of a mean."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
from omegaconf import OmegaConf

COLUMNS = ["domain", "method", "baseline", "progression", "formulation", "workers", "noise",
           "seed", "step", "metric", "run"]


@dataclass
class Skipped:
    run: str
    reason: str


def find_runs(root: Path) -> list[Path]:
    """Folders holding a run: a ``meta.json`` or ``config.yaml`` or ``eval.csv``. HTS-CR's
    scoring sub-runs (``search/`` under an HTS-CR run) are internal and not listed."""
    found = []
    for dirpath, dirnames, filenames in os.walk(root):
        here = Path(dirpath)
        if "hts_cr_search.csv" in filenames and "search" in dirnames:
            dirnames.remove("search")
        for skip in ("ckpt", ".hydra", ".submitit"):
            if skip in dirnames:
                dirnames.remove(skip)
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


def load_run(path: Path) -> pd.DataFrame:
    """The run's evaluations as tidy rows; raises ValueError saying what is wrong."""
    for name in ("meta.json", "config.yaml", "eval.csv"):
        if not (path / name).exists():
            raise ValueError(f"{name} is missing")
    try:
        meta = json.loads((path / "meta.json").read_text())
    except json.JSONDecodeError:
        raise ValueError("meta.json is half-written (not valid JSON)") from None
    if meta.get("status") != "finished":
        raise ValueError(f"not finished (status {meta.get('status')!r})")
    cfg = OmegaConf.load(path / "config.yaml")
    ev = _read_complete_csv(path / "eval.csv")
    return pd.DataFrame({
        "domain": cfg.domain.name, "method": cfg.method, "baseline": cfg.baseline.name,
        "progression": cfg.progression.name,
        "formulation": cfg.progression.get("formulation"), "workers": int(cfg.workers),
        "noise": cfg.noise.kind, "seed": int(cfg.seed), "step": ev.step.astype(int),
        "metric": ev.metric.astype(float), "run": str(path)})[COLUMNS]


def collect(root: Path) -> tuple[pd.DataFrame, list[Skipped]]:
    frames, skipped = [], []
    for path in find_runs(Path(root)):
        try:
            frames.append(load_run(path))
        except (ValueError, OSError, pd.errors.ParserError) as e:
            skipped.append(Skipped(str(path), str(e)))
    df = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=COLUMNS)
    return df, skipped
