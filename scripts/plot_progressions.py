"""The paper's Figure 2 from synthetic inputs: exponential progressions for several
slopes (left), friction-based progressions for several intervals (centre) driven by the
performance on the right (a linear rise under a periodic wave).

    python scripts/plot_progressions.py --out results/figures
"""

from __future__ import annotations

import argparse
from pathlib import Path

from analysis.figures import figure2_progressions


def main(argv=None) -> list[Path]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("results/figures"))
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    written = figure2_progressions(args.out)
    for p in written:
        print(f"wrote {p}")
    return written


if __name__ == "__main__":
    main()
