"""PLR's buffer per domain, by one rule on Uniform's archived quick-budget runs (Uniform: a
reference no compared curriculum shapes): a teacher's buffer holds a tenth of the fewest
episodes that teacher would have seen in any of them (one worker's for a teacher per
worker, all the run's workers' for a shared one), at most the authors' 1,000 levels and at
least 10, and replays once half of it is scored (within the first 5% of those episodes):

    python scripts/plr_buffer.py            # per domain: episodes per teacher, buffer, min_fill

The values go into each domain's ``plr`` block (``conf/domain/*.yaml``: ``worker`` read by
``conf/method/plr.yaml``, ``shared`` by ``conf/method/plr_shared.yaml``); a test keeps them
equal to what this prints."""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from envs import BUILT_IN

REPO = Path(__file__).resolve().parents[1]
CAP, FLOOR, SHARE = 1000, 10, 10


def fewest_episodes(domain: str, runs: Path = REPO / "results" / "runs") -> dict[str, int]:
    """The fewest episodes one worker (``worker``) and one run (``shared``) played in any of
    Uniform's archived runs of ``domain``."""
    per_worker = [pd.read_csv(f).groupby("worker").size()
                  for f in sorted((runs / domain / "uniform").glob("seed=*/curriculum.csv.gz"))]
    if not per_worker:
        raise SystemExit(f"no archived Uniform run of {domain}")
    return {"worker": int(min(n.min() for n in per_worker)),
            "shared": int(min(n.sum() for n in per_worker))}


def buffer(episodes: int) -> dict:
    size = max(FLOOR, min(CAP, episodes // SHARE))
    return {"buffer_size": size, "min_fill": size // 2}


def blocks(domain: str, episodes: dict[str, int] | None = None) -> dict[str, dict]:
    """The domain's ``plr`` block: a buffer for each kind of teacher (from ``episodes``,
    :func:`fewest_episodes`, where given)."""
    return {kind: buffer(n) for kind, n in (episodes or fewest_episodes(domain)).items()}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domains", nargs="+", default=list(BUILT_IN))
    args = ap.parse_args(argv)
    out = {}
    for d in args.domains:
        episodes = fewest_episodes(d)
        out[d] = blocks(d, episodes)
        for kind, b in out[d].items():
            print(f"{d:<24} {kind:<7} fewest episodes {episodes[kind]:>7}  buffer_size "
                  f"{b['buffer_size']:>5}  min_fill {b['min_fill']:>4}")
    return out


if __name__ == "__main__":
    main()
