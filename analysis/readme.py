"""The README's headline table: the comparison with the state of the art as
``results/tables/sota.md`` gives it (its "This reproduction" table), written between two
markers by ``make tables`` and checked against the committed table by a test."""

from __future__ import annotations

from pathlib import Path

BEGIN = "<!-- headline: written by make tables from results/tables/sota.md -->"
END = "<!-- /headline -->"


def headline(sota_md: str) -> str:
    """The table under ``## This reproduction`` of ``sota.md``'s text, and the runs it
    skipped, where there are any (a domain whose cells are being retrained)."""
    section = sota_md.split("\n## This reproduction\n", 1)[1]
    lines = [line for line in section.split("\n#", 1)[0].splitlines() if line.startswith("|")]
    if not lines:
        raise ValueError("sota.md: no table under '## This reproduction'")
    skipped = sota_md.split("\n## Runs skipped\n", 1)[1].split("\n#", 1)[0] \
        if "\n## Runs skipped\n" in sota_md else ""
    skipped = [line for line in skipped.splitlines() if line.startswith("- ")]
    if skipped:
        lines += ["", "Not in the table (`results/tables/sota.md`, \"Runs skipped\"):", *skipped]
    return "\n".join(lines)


def with_headline(readme: str, sota_md: str) -> str:
    """``readme`` with the text between its markers replaced by the headline table."""
    head, rest = readme.split(BEGIN + "\n", 1)
    _, tail = rest.split(END, 1)
    return f"{head}{BEGIN}\n{headline(sota_md)}\n{END}{tail}"


def update(readme: Path, sota: Path) -> bool:
    """Rewrite ``readme``'s headline from ``sota``; True when it changed."""
    old = readme.read_text()
    new = with_headline(old, sota.read_text())
    if new != old:
        readme.write_text(new)
    return new != old
