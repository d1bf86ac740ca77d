"""Where a sweep stands: per domain and method, runs finished / running / other, their
wall times and commits, from each run folder's ``meta.json``:

    python scripts/sweep_status.py [outputs]"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from runner.folder import run_folders  # noqa: E402


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("root", type=Path, nargs="?", default=Path("outputs"))
    args = ap.parse_args(argv)
    rows = defaultdict(lambda: {"finished": [], "other": [], "commits": set(), "wall": []})
    for run in run_folders(args.root):
        meta = json.loads((run / "meta.json").read_text())
        r = rows[run.parts[-3], run.parts[-2]]
        seed = run.name.split("=", 1)[1]
        if meta.get("status") == "finished":
            r["finished"].append(seed)
            r["wall"].append(float(meta.get("wall_seconds", "nan")))
        else:
            r["other"].append(f"{seed}:{meta.get('status')}")
        r["commits"].add(str(meta.get("git_commit"))[:7] + ("+dirty" if meta.get("git_dirty") else ""))
    print("| domain | method | finished (seeds) | not finished | commits | wall time per run |")
    print("|---|---|---|---|---|---|")
    for (domain, method), r in sorted(rows.items()):
        wall = (f"{min(r['wall']):.0f}-{max(r['wall']):.0f} s" if r["wall"] else "—")
        print(f"| {domain} | {method} | {len(r['finished'])} ({','.join(r['finished'])}) | "
              f"{' '.join(r['other']) or '—'} | {', '.join(sorted(r['commits']))} | {wall} |")
    return dict(rows)


if __name__ == "__main__":
    main()
