"""Crash-safe run files: whole-line CSV appends that roll back to a checkpoint, and
JSON written by rename."""

from __future__ import annotations

import csv
import functools
import hashlib
import io
import json
import os
import platform
import socket
import subprocess
import sys
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path

# the code that computes what a run logs: what `code_hash` digests (configuration is the
# identity's); not the lifecycle around training (folders, identity, this metadata, the
# dispatch to a method, HTS-CR's planner), which computes none of it
TRAINING_CODE = ("curriculum", "envs", "runner", "baselines", "train.py")
LIFECYCLE = ("runner/__init__.py", "runner/folder.py", "runner/identity.py", "runner/io.py",
             "runner/methods.py", "runner/run.py", "runner/hts_cr_plan.py")
# the instruction sets whose kernels torch and numpy pick between (reproducibility across machines)
CPU_FLAGS = ("sse4_2", "avx", "avx2", "fma", "f16c", "avx512f", "avx512bw", "avx512vl",
             "avx512_vnni", "avx512_bf16", "amx_tile", "amx_bf16", "amx_int8")
KERNEL_ENV = ("ATEN_CPU_CAPABILITY", "ONEDNN_MAX_CPU_ISA", "DNNL_MAX_CPU_ISA", "MKL_CBWR",
              "OMP_NUM_THREADS", "MKL_NUM_THREADS")
PACKAGES = ("numpy", "scipy", "torch", "stable-baselines3", "gymnasium", "gymnasium-robotics",
            "mujoco", "dm-control", "hydra-core", "omegaconf", "pandas")


def write_atomic(path: Path, text: str) -> None:
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write_json(path: Path, obj) -> None:
    write_atomic(path, json.dumps(obj, indent=2, default=str) + "\n")


def read_json(path: Path):
    return json.loads(Path(path).read_text())


def read_meta(folder: Path) -> dict | None:
    """A run folder's ``meta.json``, or None where the folder has none or it is not valid
    JSON (a folder that is not a run yet): the tolerant reader the archive and the status
    share; :func:`read_json` raises instead."""
    try:
        return read_json(Path(folder) / "meta.json")
    except (OSError, ValueError):
        return None


class CsvLog:
    """A CSV whose every append is whole lines in one write, flushed and fsynced.

    ``open(keep_rows)`` reopens an existing file: a trailing partial line (a crash in the
    middle of a write) is dropped, and with ``keep_rows`` only the header and the first
    ``keep_rows`` rows are kept (the rows a checkpoint knows about), so a resumed run
    continues with neither gaps nor duplicates."""

    def __init__(self, path: Path, fields: list[str] | None):
        self.path = Path(path)
        self.fields = list(fields) if fields is not None else None  # None: set later
        self.rows = 0

    def open(self, keep_rows: int | None = None) -> "CsvLog":
        if self.path.exists() and keep_rows is not None:
            lines = self.path.read_text().splitlines(keepends=True)
            if lines and not lines[-1].endswith("\n"):
                lines.pop()
            if lines:
                self.fields = next(csv.reader(lines[:1]))
            body = lines[1:1 + keep_rows]
            self.rows = len(body)
            if self.rows < keep_rows:
                print(f"{self.path}: {keep_rows - self.rows} of the {keep_rows} rows its "
                      f"checkpoint counted are missing or damaged; the run goes on without "
                      f"them", file=sys.stderr)
            write_atomic(self.path, "".join(lines[:1] + body) if lines else self._header())
        else:
            write_atomic(self.path, self._header())
            self.rows = 0
        return self

    def _header(self) -> str:
        buf = io.StringIO()
        csv.writer(buf, lineterminator="\n").writerow(self.fields)
        return buf.getvalue()

    def append(self, rows: list[dict]) -> None:
        if not rows:
            return
        buf = io.StringIO()
        w = csv.DictWriter(buf, self.fields, lineterminator="\n", extrasaction="ignore")
        w.writerows(rows)
        with open(self.path, "a") as f:
            f.write(buf.getvalue())
            f.flush()
            os.fsync(f.fileno())
        self.rows += len(rows)


def _git(*args, cwd) -> str | None:
    try:
        out = subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, timeout=10)
        return out.stdout.strip() if out.returncode == 0 else None
    except (OSError, subprocess.SubprocessError):
        return None


def now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


@functools.lru_cache(maxsize=None)
def code_hash(repo: Path) -> str:
    """sha256 (16 hex) of the training code's Python files, by path and content: two runs
    with the same hash and identity ran the same program on the same values. Read once a
    process (the code it runs is what it imported; HTS-CR's sub-runs are thousands)."""
    h = hashlib.sha256()
    for top in TRAINING_CODE:
        root = repo / top
        for f in sorted(root.rglob("*.py")) if root.is_dir() else [root]:
            if f.relative_to(repo).as_posix() in LIFECYCLE:
                continue
            h.update(f.relative_to(repo).as_posix().encode() + b"\0")
            h.update(f.read_bytes() + b"\0")
    return h.hexdigest()[:16]


@functools.lru_cache(maxsize=1)
def machine() -> dict:
    """What picks a machine's numerical kernels, read once a process: the CPU, its
    instruction sets, torch's dispatch level and its deterministic-algorithms switch (its
    threads: the config's torch_threads)."""
    info = {"cpu": platform.processor() or None, "cpu_flags": None}
    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
    except OSError:
        lines = []
    fields = dict(line.split(":", 1) for line in lines if ":" in line)
    fields = {k.strip(): v.strip() for k, v in fields.items()}
    if fields:
        info["cpu"] = fields.get("model name", info["cpu"])
        have = set(fields.get("flags", "").split())
        info["cpu_flags"] = [f for f in CPU_FLAGS if f in have]
    import torch
    info["torch"] = {"cpu_capability": torch.backends.cpu.get_cpu_capability(),
                     "mkldnn": torch.backends.mkldnn.is_available(),
                     "deterministic": torch.are_deterministic_algorithms_enabled()}
    # the variables that cap the instruction sets torch's and oneDNN's kernels use
    info["env"] = {k: os.environ[k] for k in KERNEL_ENV if k in os.environ}
    return info


def run_meta(repo: Path) -> dict:
    versions = {}
    for p in PACKAGES:
        try:
            versions[p] = metadata.version(p)
        except metadata.PackageNotFoundError:
            versions[p] = None
    status = _git("status", "--porcelain", "--untracked-files=no", cwd=repo)
    return {
        "git_commit": _git("rev-parse", "HEAD", cwd=repo),
        "git_dirty": bool(status) if status is not None else None,
        "code_hash": code_hash(repo),
        "machine": machine(),
        "versions": versions,
        "python": platform.python_version(),
        "host": socket.gethostname(),
    }
