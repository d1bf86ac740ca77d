"""Two sets of generated tables side by side: every cell whose text differs, old beside new.

    python scripts/compare_tables.py results/archive/gridworld_1M/tables results/tables
    python scripts/compare_tables.py OLD NEW --column "GW Maze"      # one column only

Each markdown table of ``OLD/*.md`` is matched with the one of the same file and section
heading in ``NEW``; a cell is named by file, section, row (its first column) and column
header. Rows or columns present on one side only are listed as added or removed. This is
how a rerun's closing note gives every changed cell, old and new, without copying by hand.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def read_tables(path: Path) -> dict[tuple[str, str, str], str]:
    """``{(section, row, column): cell}`` for every markdown table in ``path``."""
    cells: dict[tuple[str, str, str], str] = {}
    section, header = "", None
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            section, header = line.lstrip("#").strip(), None
            continue
        if not line.startswith("|"):
            header = None
            continue
        parts = [p.strip() for p in line.strip().strip("|").split("|")]
        if header is None:
            header = parts
        elif set("".join(parts)) <= set("-: "):
            continue                                     # the separator row
        else:
            for column, cell in zip(header[1:], parts[1:]):
                cells[(section, parts[0], column)] = cell
    return cells


def compare(old: Path, new: Path, column: str | None = None) -> list[tuple]:
    """``(file, section, row, column, old cell, new cell)`` for every differing cell; a cell
    missing on one side reads ``None`` there."""
    changes = []
    for name in sorted({p.name for p in old.glob("*.md")} | {p.name for p in new.glob("*.md")}):
        a = read_tables(old / name) if (old / name).exists() else {}
        b = read_tables(new / name) if (new / name).exists() else {}
        for key in sorted(set(a) | set(b)):
            if column is not None and key[2] != column:
                continue
            if a.get(key) != b.get(key):
                changes.append((name, *key, a.get(key), b.get(key)))
    return changes


def main(argv=None) -> list[tuple]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("--column", help="compare only the cells under this column header")
    args = ap.parse_args(argv)
    changes = compare(args.old, args.new, args.column)
    last = None
    for name, section, row, column, a, b in changes:
        if (name, section) != last:
            print(f"\n{name} / {section}")
            last = (name, section)
        print(f"  {row} | {column}: {a if a is not None else '(absent)'} -> "
              f"{b if b is not None else '(absent)'}")
    print(f"\n{len(changes)} cells differ")
    return changes


if __name__ == "__main__":
    main()
