"""Groups of runs side by side, with the tables' statistics: each GROUP is a folder of
``seed=<n>`` run folders, a calibration's or a variant's, printed with its best
performance (the peak of the across-seed mean curve), its final performance (each
seed's last evaluation) and the area under its curve, mean ± 95% CI over seeds.

    python scripts/compare_groups.py calibration/point_maze/*          # e.g. the teacher variants

Unfinished runs are skipped and named. This is how the teachers' per-worker and shared
variants were compared (on calibration seeds, never the evaluation seeds).
"""

from __future__ import annotations

import argparse
from pathlib import Path


from analysis.collect import collect
from analysis.stats import area_under_curve, best_performance, final_performance


def group_stats(group: Path) -> dict:
    """``group``'s statistics; ``skipped`` lists its unfinished runs with the reason."""
    df, skipped = collect(group)
    skipped = [f"{s.run}: {s.reason}" for s in skipped]
    if df.empty:
        return {"group": str(group), "seeds": 0, "skipped": skipped}
    return {"group": str(group), "seeds": df.seed.nunique(), "skipped": skipped,
            "best": best_performance(df)[:2], "final": final_performance(df)[:2],
            "area": area_under_curve(df)[:2]}


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("groups", nargs="+", type=Path)
    args = ap.parse_args(argv)
    rows = [group_stats(g) for g in args.groups]
    width = max(len(r["group"]) for r in rows)
    print(f"{'group':<{width}} seeds {'best':>15} {'final':>15} {'area':>15}")
    for r in rows:
        cells = "".join(f" {m:>7.3f} ± {hw:<5.3f}" for m, hw in
                        (r[k] for k in ("best", "final", "area"))) if r["seeds"] else "  (none)"
        print(f"{r['group']:<{width}} {r['seeds']:>5}{cells}")
    for r in rows:
        for s in r["skipped"]:
            print(f"skipped {s}")
    return rows


if __name__ == "__main__":
    main()
