"""PLR's buffer per domain, by one rule on Uniform's archived quick-budget runs (Uniform: a
reference no compared curriculum shapes): a worker's buffer holds a tenth of the fewest
episodes a worker played in any of them, at most the authors' 1,000 levels and at least
10, and replays once half of it is scored (within the first 5% of those episodes):

    python scripts/plr_buffer.py            # per domain: episodes per worker, buffer, min_fill

The values go into each domain's ``plr`` block (``conf/domain/*.yaml``, read by
``conf/method/plr.yaml``); a test keeps them equal to what this prints."""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from envs import BUILT_IN

REPO = Path(__file__).resolve().parents[1]
CAP, FLOOR, SHARE = 1000, 10, 10


def fewest_episodes(domain: str, runs: Path = REPO / "results" / "runs") -> int:
    """The fewest episodes a worker played in any of Uniform's archived runs."""
    counts = [int(pd.read_csv(f).groupby("worker").size().min())
              for f in sorted((runs / domain / "uniform").glob("seed=*/curriculum.csv.gz"))]
    if not counts:
        raise SystemExit(f"no archived Uniform run of {domain}")
    return min(counts)


def buffer(episodes: int) -> dict:
    size = max(FLOOR, min(CAP, episodes // SHARE))
    return {"buffer_size": size, "min_fill": size // 2}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--domains", nargs="+", default=list(BUILT_IN))
    args = ap.parse_args(argv)
    out = {}
    for d in args.domains:
        n = fewest_episodes(d)
        out[d] = buffer(n)
        print(f"{d:<24} fewest episodes per worker {n:>6}  buffer_size {out[d]['buffer_size']:>5}"
              f"  min_fill {out[d]['min_fill']:>4}")
    return out


if __name__ == "__main__":
    main()
