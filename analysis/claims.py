"""The paper's claims about its ablations (friction's formulations, multiprocessing,
noise on the mapping), each decided from the tables' cells by one fixed rule, for this
reproduction and for the paper's own values; ``make tables`` writes
``results/tables/claims.md``.

Two cells compare by the 95% Welch interval of the difference of their means (each
cell's standard deviation read back from its half-width and seed count; the paper's
cells have 50 seeds, 20 on predator-prey). A claim that one cell beats another is
confirmed on a domain when that interval lies above 0, refuted when below, not separable
otherwise. A claim that a change does no harm is a non-inferiority test with a margin
(5 points of the metric; on predator-prey 5% of the reference cell's mean): confirmed
when the interval lies above minus the margin, refuted when it lies below it, not shown
otherwise. Two cells that both sit at one value with no spread (saturated) are
*saturated*, a verdict of its own. Every not separable or not shown verdict gives the
seeds per cell that would decide it at 80% power, at the observed difference and
spreads (``no n`` where the observed difference is inside the margin, or none). Across
domains, "every domain" takes the weakest domain's verdict (refuted, then not separable,
not shown and saturated, then confirmed), and "most domains" the verdict of more than
half of them (not separable where no verdict has a majority). A claim is *open* while a
cell it needs has no run. Claims about the largest effect compare the means only, and
say so.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field
from typing import Callable

from analysis.paper_values import DOMAINS
from analysis.stats import cell_sd, pm, seeds_needed, welch

CONFIRMED, REFUTED, NOT_SEPARABLE, OPEN = "confirmed", "refuted", "not separable", "open"
NOT_SHOWN, SATURATED = "not shown", "saturated"
# a non-inferiority claim's margin, in the table's units: 5 points of a rate; on
# predator-prey 5% of the reference cell's mean (steps)
MARGIN_POINTS, MARGIN_SHARE = 5.0, 0.05
# the paper's seeds per cell, for its cells' spreads
PAPER_SEEDS = {"predator_prey": 20}
PAPER_SEEDS_DEFAULT = 50

GW, PM, DPM, ANT, HFO, PP = ("gridworld", "point_maze", "directional_point_maze",
                             "ant_maze", "hfo", "predator_prey")
STANDARD, SPEED, MONOTONIC = "friction_sampling", "friction_speed", "friction_monotonic"
NOISES = {"local": "friction_sampling_noise-local", "global": "friction_sampling_noise-global",
          "random": "friction_sampling_noise-random"}


BEATS, NO_WORSE = "beats", "no worse"   # the two kinds of comparison a claim makes


def margin(domain: str, reference: float) -> float:
    """A non-inferiority margin on ``domain``, the reference cell's mean ``reference``."""
    return MARGIN_SHARE * abs(reference) if domain == PP else MARGIN_POINTS


def every(verdicts: list[str]) -> str:
    for v in (OPEN, REFUTED, NOT_SEPARABLE, NOT_SHOWN, SATURATED):
        if v in verdicts:
            return v
    return CONFIRMED


def most(verdicts: list[str], undecided: str = NOT_SEPARABLE) -> str:
    """The verdict of more than half the domains, else ``undecided``."""
    if OPEN in verdicts:
        return OPEN
    top, count = Counter(verdicts).most_common(1)[0]
    return top if count * 2 > len(verdicts) else undecided


def most_shown(verdicts: list[str]) -> str:
    """:func:`most` for a non-inferiority claim: undecided is not shown."""
    return most(verdicts, NOT_SHOWN)


@dataclass
class Finding:
    verdict: str
    lines: list[str] = field(default_factory=list)


class Cells:
    """One source's cells: ``{(table, method, domain): (mean, half-width, ...)}`` with
    the tables' labels, so a finding names what decided it."""

    domain_order = DOMAINS

    def __init__(self, values: dict, methods: dict, domains: dict, seeds=None):
        """``seeds``: domain -> the seed count of cells given as ``(mean, half-width)``
        alone (the paper's)."""
        self.values, self.methods, self.domains = values, methods, domains
        self.seeds = seeds or {}
        # every comparison the claims made, for the seed plan: (table, a, b, domain,
        # verdict, seeds a cell would need or None)
        self.compared: list[tuple] = []

    def get(self, table: str, method: str, domain: str):
        v = self.values.get((table, method, domain))
        if not isinstance(v, tuple) or math.isnan(v[0]):
            return None
        return v if len(v) > 2 else (*v, self.seeds.get(domain))

    def text(self, table: str, method: str, domain: str) -> str:
        v = self.get(table, method, domain)
        cell = "no run" if v is None else pm(v[0], v[1])
        return f"{self.methods.get((table, method), method)} {cell}"

    def compare(self, table, a, b, domain, kind) -> tuple[str, str]:
        """The verdict on ``a`` against ``b`` on one domain (``kind``: BEATS or
        NO_WORSE), and the line that says why."""
        va, vb = self.get(table, a, domain), self.get(table, b, domain)
        head = (f"{self.domains.get(domain, domain)}: {self.text(table, a, domain)} vs "
                f"{self.text(table, b, domain)}")
        if va is None or vb is None:
            self.compared.append((table, a, b, domain, OPEN, None))
            return OPEN, f"{head}: open"
        # the margin is a share of the standard's mean (friction, sampling, multi), or b's
        reference = (va if a == STANDARD else vb)[0]
        v, line = verdict(va, vb, domain, kind, head, reference)
        self.compared.append((table, a, b, domain, v, needed(va, vb, domain, kind, reference)))
        return v, line


def verdict(va, vb, domain: str, kind: str, head: str = "",
            reference: float | None = None) -> tuple[str, str]:
    """The rule on two cells ``(mean, half-width, n)``: the verdict and its line;
    ``reference``, the mean a margin is a share of (default: ``vb``'s)."""
    d, lo, hi = welch(va, vb)
    sa, sb = cell_sd(va), cell_sd(vb)
    m = margin(domain, vb[0] if reference is None else reference) if kind == NO_WORSE else 0.0
    if sa == 0 and sb == 0 and va[0] == vb[0]:
        return SATURATED, f"{head}: both at {pm(va[0], math.nan)} with no spread, {SATURATED}"
    interval = ("no interval (a cell of one seed)" if math.isnan(lo) else
                f"difference {d:+.1f} [{lo:+.1f}, {hi:+.1f}]")
    if kind == BEATS:
        v = (NOT_SEPARABLE if math.isnan(lo) else CONFIRMED if lo > 0 else
             REFUTED if hi < 0 else NOT_SEPARABLE)
    else:
        interval += f", margin {m:.3g}"
        v = (NOT_SHOWN if math.isnan(lo) else CONFIRMED if lo > -m else
             REFUTED if hi < -m else NOT_SHOWN)
    line = f"{head}: {interval}, {v}"
    if v in (NOT_SEPARABLE, NOT_SHOWN):
        n = needed(va, vb, domain, kind, reference)
        line += f" ({'no n' if n is None else f'{n} seeds a cell would decide it'} at 80% power)"
    return v, line


def needed(va, vb, domain: str, kind: str, reference: float | None = None) -> int | None:
    """The seeds a cell would need to decide the comparison at 80% power (None where
    nothing would: the observed difference inside the margin, or none at all)."""
    d = va[0] - vb[0]
    m = margin(domain, vb[0] if reference is None else reference) if kind == NO_WORSE else 0.0
    return seeds_needed(abs(d) if kind == BEATS else d + m, cell_sd(va), cell_sd(vb))


def _pairwise(cells: Cells, table, pairs, combine, meaning) -> Finding:
    verdicts, lines = [], []
    for a, b, domain in pairs:
        v, line = cells.compare(table, a, b, domain, meaning)
        verdicts.append(v)
        lines.append(line)
    return Finding(combine(verdicts), lines)


def sampling_best_everywhere(cells: Cells) -> Finding:
    """Sampling's interval overlaps the best formulation's on every domain."""
    verdicts, lines = [], []
    for d in cells.domain_order:
        row = {m: cells.get("formulations", m, d) for m in (SPEED, STANDARD, MONOTONIC)}
        if any(v is None for v in row.values()):
            verdicts.append(OPEN)
            lines.append(f"{cells.domains.get(d, d)}: open ("
                         + ", ".join(cells.text("formulations", m, d) for m in row) + ")")
            continue
        best = max(row, key=lambda m: row[m][0])
        if best == STANDARD:
            verdicts.append(CONFIRMED)
            lines.append(f"{cells.domains.get(d, d)}: {cells.text('formulations', STANDARD, d)} "
                         f"is the best, {CONFIRMED}")
            continue
        v, line = cells.compare("formulations", STANDARD, best, d, NO_WORSE)
        verdicts.append(v)
        lines.append(line)
    return Finding(every(verdicts), lines)


def speed_weakest(cells: Cells) -> Finding:
    """Speed below both other formulations on HFO and predator-prey."""
    return _pairwise(cells, "formulations", [(m, SPEED, d) for d in (HFO, PP)
                                             for m in (STANDARD, MONOTONIC)], every, BEATS)


def noise_within(kind: str) -> Callable[[Cells], Finding]:
    def check(cells: Cells) -> Finding:
        return _pairwise(cells, "noise", [(NOISES[kind], STANDARD, d) for d in cells.domain_order],
                         most_shown, NO_WORSE)
    return check


def random_noise_weaker(cells: Cells) -> Finding:
    return _pairwise(cells, "noise", [(STANDARD, NOISES["random"], d) for d in cells.domain_order],
                     most, BEATS)


def random_noise_worst_on_hfo(cells: Cells) -> Finding:
    """The relative drop of the means, (standard - random) / standard, is largest on HFO."""
    drops, lines = {}, []
    for d in cells.domain_order:
        s, r = cells.get("noise", STANDARD, d), cells.get("noise", NOISES["random"], d)
        name = cells.domains.get(d, d)
        if s is None or r is None or s[0] == 0:
            lines.append(f"{name}: open")
            continue
        drops[d] = (s[0] - r[0]) / s[0]
        lines.append(f"{name}: {cells.text('noise', STANDARD, d)}, "
                     f"{cells.text('noise', NOISES['random'], d)}: drop {drops[d]:.1%}")
    if HFO not in drops or len(drops) < len(cells.domain_order):
        return Finding(OPEN, lines)
    worst = max(drops, key=drops.get)
    return Finding(CONFIRMED if worst == HFO else REFUTED,
                   lines + [f"largest drop: {cells.domains.get(worst, worst)} (means only)"])


def _mp(method: str, domains) -> list:
    return [(method, f"{method}_w1", d) for d in domains]


CLAIMS = [
    ("1a", "Sampling is the best formulation, or no worse than the best (non-inferior), on "
           "every domain", sampling_best_everywhere),
    ("1b", "Speed is the weakest formulation on HFO and predator-prey (below sampling and "
           "monotonic on both)", speed_weakest),
    ("2a", "Multiprocessing with spread parameters helps friction in the grid world",
     lambda c: _pairwise(c, "multiprocessing", _mp(STANDARD, [GW]), every, BEATS)),
    ("2b", "It does not hurt friction elsewhere (multi no worse than single: non-inferior)",
     lambda c: _pairwise(c, "multiprocessing", _mp(STANDARD, [PM, DPM, ANT, PP]), every,
                         NO_WORSE)),
    ("2c", "It helps exponential on the point and directional mazes",
     lambda c: _pairwise(c, "multiprocessing", _mp("exponential", [PM, DPM]), every, BEATS)),
    ("3a", "Friction is robust to local noise: no worse than the standard (non-inferior) "
           "on most domains", noise_within("local")),
    ("3b", "Friction is robust to global noise: no worse than the standard (non-inferior) "
           "on most domains", noise_within("global")),
    ("3c", "Friction is weaker under random noise (the standard above it) on most domains",
     random_noise_weaker),
    ("3d", "Random noise hurts most on HFO (largest relative drop of the means)",
     random_noise_worst_on_hfo),
]


def decide(cells: Cells) -> dict[str, Finding]:
    return {key: check(cells) for key, _, check in CLAIMS}


def markdown(ours: Cells, paper: Cells, command: str, by_area: Cells | None = None) -> str:
    """``claims.md``: each claim's verdict on this reproduction's cells and on the
    paper's (``analysis.tables.claim_cells``), with the comparisons that decide it; with
    ``by_area``, also on our cells with the grid world's by the area under the curve."""
    mine, theirs = decide(ours), decide(paper)
    area = decide(by_area) if by_area is not None else {}
    lines = ["# The paper's claims about its ablations", "",
             f"Generated by `{command}` from the cells of `formulations.md`, "
             "`multiprocessing.md` and `noise.md`, and the same rules applied to the paper's "
             "own values. " + " ".join(__doc__.split("\n\n")[1].split())
             + (" The grid world's cells saturate at the best performance: the third column "
                "decides each claim again with the grid world's cells by the area under "
                "the evaluation curve (the other domains as they are)." if area else ""), "",
             "| Claim | This reproduction | " + ("Grid world by area | " if area else "")
             + "The paper's values |", "|---|---|---|" + ("---|" if area else "")]
    lines += [f"| {key}. {text} | {mine[key].verdict} | "
              + (f"{area[key].verdict} | " if area else "") + f"{theirs[key].verdict} |"
              for key, text, _ in CLAIMS]
    for key, text, _ in CLAIMS:
        lines += ["", f"## {key}. {text}", "", f"This reproduction: **{mine[key].verdict}**", ""]
        lines += [f"- {line}" for line in mine[key].lines]
        if area and area[key].lines != mine[key].lines:
            lines += ["", f"The grid world by area under the curve: **{area[key].verdict}**", ""]
            lines += [f"- {line}" for line in area[key].lines]
        lines += ["", f"The paper's values: {theirs[key].verdict}", ""]
        lines += [f"- {line}" for line in theirs[key].lines]
    return "\n".join(lines) + "\n"
