import json
import math
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf
from scipy import stats

from analysis import figures, tables
from analysis.collect import collect
from analysis.paper_values import PAPER
from analysis.stats import (area_under_curve, best_performance, bold, curves, final_performance,
                            mean_ci, steps_to_threshold)

GOLDEN = Path(__file__).parent / "golden"


def fake_run(root: Path, domain, method, seed, curve, *, progression="friction",
             formulation="sampling", baseline="none", workers=8, noise="none", status="finished",
             returns=None):
    d = root / domain / method / f"seed={seed}"
    d.mkdir(parents=True)
    threshold = 175.0 if domain == "predator_prey" else 0.8
    cfg = {"domain": {"name": domain, "eval": {"threshold": threshold}}, "method": method,
           "baseline": {"name": baseline},
           "progression": {"name": progression, "formulation": formulation},
           "workers": workers, "noise": {"kind": noise}, "seed": seed,
           "total_steps": 1000 * (len(curve) - 1)}
    OmegaConf.save(OmegaConf.create(cfg), d / "config.yaml")
    if baseline == "hts_cr":  # its search spent 8 budgets before the final run
        (d / "hts_cr_search.csv").write_text(
            "evaluation,curriculum,score,tiebreak,env_steps,best_so_far,best_curriculum\n"
            f"0,0-0.5,{0.3 + 0.1 * seed},0,4000,{0.3 + 0.1 * seed},0-0.5\n"
            f"1,0.5-0,0.1,0,{8000 * (len(curve) - 1)},{0.3 + 0.1 * seed},0-0.5\n")
    (d / "meta.json").write_text(json.dumps({"status": status}))
    if returns is None:
        lines = ["step,metric,episodes"] + [f"{1000 * i},{v},10" for i, v in enumerate(curve)]
    else:
        lines = ["step,metric,episodes,return"] + [
            f"{1000 * i},{v},10,{r}" for i, (v, r) in enumerate(zip(curve, returns))]
    (d / "eval.csv").write_text("\n".join(lines) + "\n")
    return d


def synthetic(root: Path):
    rng = np.random.default_rng(0)
    for seed in range(4):
        base = np.linspace(0, 1, 6)
        fake_run(root, "point_maze", "friction_sampling", seed,
                 np.clip(base * 0.95 + rng.normal(0, 0.02, 6), 0, 1).round(3))
        fake_run(root, "point_maze", "exponential", seed,
                 np.clip(base * 0.8 + rng.normal(0, 0.05, 6), 0, 1).round(3), progression="exponential")
        fake_run(root, "point_maze", "target", seed, [0.0] * 6, progression="none")
        fake_run(root, "predator_prey", "friction_sampling", seed,
                 (100 + 30 * base + rng.normal(0, 5, 6)).round(1))
    for seed in range(2):
        fake_run(root, "point_maze", "hts_cr", seed, [0.5, 0.7, 0.6], progression="schedule",
                 baseline="hts_cr")
        # the grid world saturates: both reach 1.0, friction sooner (its area is larger)
        fake_run(root, "gridworld", "friction_sampling", seed, [0.0, 1.0, 1.0, 1.0], workers=4,
                 returns=[-50, 150 + seed, 160, 165])
        fake_run(root, "gridworld", "exponential", seed, [0.0, 0.2, 1.0, 1.0], workers=4,
                 progression="exponential", returns=[-50, 0, 150, 160 + seed])


def test_mean_ci_equals_scipy():
    x = np.array([0.91, 0.95, 0.88, 0.97, 0.93])
    m, hw, n = mean_ci(x)
    lo, hi = stats.t.interval(0.95, len(x) - 1, loc=x.mean(), scale=stats.sem(x))
    assert m == pytest.approx(x.mean()) and n == 5
    assert hw == pytest.approx((hi - lo) / 2)
    assert math.isnan(mean_ci([3.0])[1]) and mean_ci([2.0, 2.0])[1] == 0.0


def test_best_performance_is_the_peak_of_the_mean_curve():
    import pandas as pd
    df = pd.DataFrame({"seed": [0, 0, 0, 1, 1, 1], "step": [0, 1, 2] * 2,
                       "metric": [0.0, 0.9, 0.5, 0.0, 0.5, 0.8]})
    m, hw, n, step = best_performance(df)  # means: 0, 0.7, 0.65
    assert step == 1 and m == pytest.approx(0.7) and n == 2
    m, _, n, step = final_performance(df)  # each seed's last value: 0.5, 0.8
    assert m == pytest.approx(0.65) and n == 2 and step == 2


def test_seeds_on_disjoint_step_grids_share_one_grid():
    import pandas as pd
    df = pd.DataFrame({"seed": [0, 0, 0, 1, 1], "step": [0, 10, 20, 5, 15],
                       "metric": [0.0, 1.0, 1.0, 0.5, 0.7]})
    table = curves(df)
    assert list(table.index) == [0, 5, 10, 15, 20]  # no step dropped
    # linear between a seed's own evaluations, held at its first and last values
    assert table[0].tolist() == pytest.approx([0.0, 0.5, 1.0, 1.0, 1.0])
    assert table[1].tolist() == pytest.approx([0.5, 0.5, 0.6, 0.7, 0.7])
    m, _, n, step = best_performance(df)
    assert n == 2 and step == 15 and m == pytest.approx(0.85)


def test_area_under_curve_and_steps_to_threshold():
    import pandas as pd
    df = pd.DataFrame({"seed": [0, 0, 0, 1, 1, 1], "step": [0, 10, 20] * 2,
                       "metric": [0.0, 1.0, 1.0, 0.0, 0.0, 0.6]})
    m, _, n = area_under_curve(df)  # seed 0: (5 + 10) / 20; seed 1: 3 / 20
    assert n == 2 and m == pytest.approx((0.75 + 0.15) / 2)
    sm, _, reached, total = steps_to_threshold(df, 0.8)
    assert sm == 10 and reached == 1 and total == 2  # seed 1 never reaches 0.8
    sm, _, reached, total = steps_to_threshold(df.assign(metric=0.0), 0.8)
    assert math.isnan(sm) and reached == 0 and total == 2


def test_bolding_rule_is_interval_overlap():
    # a's interval [85, 95]: b [85, 87] and c [74.9, 94.9] overlap it, d [76, 84] does not
    assert bold({"a": (90, 5), "b": (86, 1), "c": (84.9, 10), "d": (80, 4)}) == {"a", "b", "c"}
    assert bold({"a": (90, float("nan")), "b": (89.9, 0.1)}) == {"a", "b"}  # touching
    assert bold({"a": (90, float("nan")), "b": (89.8, 0.1)}) == {"a"}
    assert bold({"a": (100.0, 0.0), "b": (99.8, 0.2)}) == {"a", "b"}
    assert bold({}) == set()


# The bold cells of the paper's Tables 2-5, read off its LaTeX source by hand: one string
# per row, one character per column (B bold, . not, - n/a), the columns as in its tables.
PAPER_BOLD = {
    "sota": {"friction_sampling": "BBBBBB", "exponential": "...B.B", "hts_cr_best_score": "B.....",
             "rcg": "....--"},
    "formulations": {"friction_speed": "BBBB..", "friction_sampling": "BBBBBB",
                     "friction_monotonic": "B.BB.B"},
    "multiprocessing": {"friction_sampling": "BBBBB", "friction_sampling_w1": ".BBBB",
                        "exponential": "BBBBB", "exponential_w1": "B..BB"},
    "noise": {"friction_sampling": "BBBBBB", "friction_sampling_noise-local": "BBBBB.",
              "friction_sampling_noise-global": "BBBB..",
              "friction_sampling_noise-random": "..BB.."},
}


@pytest.mark.parametrize("name", list(PAPER_BOLD))
def test_rebolding_the_papers_values_gives_the_papers_bold_cells(name):
    spec = tables.TABLES[name]
    values = tables.paper_cells(name, spec)
    got = tables.bold_keys(values, spec)
    want = {(m, d) for m, row in PAPER_BOLD[name].items()
            for d, ch in zip(spec["domains"], row) if ch == "B"}
    assert got == want
    assert set(PAPER_BOLD[name]) == set(PAPER[name])


def test_the_ordering_against_the_paper_counts_pairs_by_their_intervals():
    spec = {"rows": [("a", "A"), ("b", "B"), ("c", "C"), ("d", "D")], "domains": ["x", "y"],
            "groups": None, "labels": {"x": "X", "y": "Y"}}
    paper = {("a", "x"): (90, 1), ("b", "x"): (80, 1), ("c", "x"): (70, 1),
             ("d", "x"): (60, 1), ("a", "y"): (50, 1), ("b", "y"): (40, 1)}
    # x: a-b reversed, a-c overlapping here, b-c as in the paper; d has no value of ours
    # and is left out; y: every mean tied here
    ours = {("a", "x"): (70, 1), ("b", "x"): (85, 1), ("c", "x"): (69, 2), ("d", "x"): None,
            ("a", "y"): (100, 0), ("b", "y"): (100, 0)}
    rows = tables.ordering_table(ours, paper, spec).splitlines()[2:]
    assert rows[0] == "| X | A > B > C | B > A > C | +0.33 | 1 / 1 / 1 |"
    assert rows[1] == "| Y | A > B | A = B | — | 0 / 0 / 1 |"
    # in a table of method pairs, each pair is ordered on its own
    pairs = {**spec, "groups": [("a", "b"), ("c", "d")]}
    paper[("d", "x")], ours[("d", "x")] = (60, 1), (90, 1)
    rows = tables.ordering_table(ours, paper, pairs).splitlines()[2:]
    assert rows[:2] == ["| X | A > B | B > A | -1.00 | 0 / 1 / 0 |",
                        "| X | C > D | D > C | -1.00 | 0 / 1 / 0 |"]


def test_golden_sota_table(tmp_path):
    synthetic(tmp_path)
    df, skipped = collect(tmp_path)
    assert skipped == [] and df.run.nunique() == 22
    tables.write_tables(df, skipped, tmp_path / "out", "make tables")
    got = (tmp_path / "out/tables/sota.md").read_text()
    # tests/golden/sota.md was written by this code once and checked by hand
    assert got == (GOLDEN / "sota.md").read_text()
    tex = (tmp_path / "out/tables/sota.tex").read_text()
    assert r"\textbf{" in tex and r"$\pm$" in tex and "n/a" in tex


def test_a_table_at_another_budget_reads_its_own_runs_and_only_it(tmp_path):
    """The ant at its plateau budget: runs in <method>_plateau fill that table under the
    rows' names, beside the paper's Table 5 values; Table 5 and the aggregate keep the
    quick budget's runs."""
    from analysis.layout import comparison_runs, table_runs, unlisted
    for seed in range(2):
        fake_run(tmp_path, "ant_maze", "friction_sampling", seed, [0.0, 0.2, 0.3])
        fake_run(tmp_path, "ant_maze", "friction_sampling_plateau", seed,
                 [0.0, 0.5, 0.7 + 0.1 * seed])
    df, skipped = collect(tmp_path)
    assert skipped == [] and unlisted(df.method) == []
    assert set(table_runs(df, "ant_plateau").method) == {"friction_sampling"}
    assert set(comparison_runs(df).method) == {"friction_sampling"}
    assert comparison_runs(df).run.str.contains("_plateau").sum() == 0
    tables.write_tables(df, skipped, tmp_path / "out", "make tables")
    plateau = (tmp_path / "out/tables/ant_plateau.md").read_text()
    assert "| Friction-based (sampling) | **75.0 ± 63.5** (2) |" in plateau
    assert "| Friction-based (sampling) | **95.1 ± 1.4** |" in plateau   # the paper's Table 5 ant
    sota = (tmp_path / "out/tables/sota.md").read_text()
    assert "| Friction-based (sampling) | — | — | — | **30.0 ± 0.0** (2) |" in sota
    assert "plateau" not in sota.split("## The paper")[0].split("## This reproduction")[1]


def test_bad_run_folders_are_reported_by_name_and_skipped(tmp_path):
    synthetic(tmp_path)
    half = fake_run(tmp_path, "point_maze", "rcg", 0, [0.1, 0.2], baseline="rcg")
    with open(half / "eval.csv", "a") as f:
        f.write("2000,0.")  # a half-written row
    gone = fake_run(tmp_path, "point_maze", "rcg", 1, [0.1, 0.3], baseline="rcg")
    (gone / "eval.csv").unlink()
    broken = fake_run(tmp_path, "point_maze", "rcg", 2, [0.1], baseline="rcg")
    (broken / "meta.json").write_text('{"status": "fini')
    running = fake_run(tmp_path, "point_maze", "rcg", 3, [0.1], baseline="rcg", status="running")
    garbage = fake_run(tmp_path, "point_maze", "rcg", 4, [0.1], baseline="rcg")
    (garbage / "config.yaml").write_text("domain: [unclosed\n  x")
    other = fake_run(tmp_path, "point_maze", "rcg", 5, [0.1], baseline="rcg")
    (other / "config.yaml").write_text("lr: 0.1\n")
    # the quick budget's steps as they were before a recalibration: not mixed into a cell;
    # its own total_steps (a test's, a smoke run's) or today's steps are tabled as ever
    for seed, then, steps in ((6, 1000, 1000), (7, 2050000, 2050000), (8, 1000, 2000),
                              (9, 1000, 1000)):
        run = fake_run(tmp_path, "point_maze", "rcg", seed, [0.1, 0.2], baseline="rcg")
        cfg = OmegaConf.load(run / "config.yaml")
        cfg.budget, cfg.domain.budgets, cfg.total_steps = {"name": "quick"}, {"quick": then}, steps
        OmegaConf.save(cfg, run / "config.yaml")
    df, skipped = collect(tmp_path)
    reasons = {Path(s.run).name: s.reason for s in skipped}
    assert reasons["seed=6"] == ("trained at the quick budget's earlier 1,000 steps (today "
                                 "2,050,000): to rerun with replace=true")
    assert {"seed=7", "seed=8"}.isdisjoint(reasons) and reasons["seed=9"] == reasons["seed=6"]
    assert sorted(df[df.method == "rcg"].seed.unique()) == [7, 8]
    assert "half-written" in reasons["seed=0"] and "missing" in reasons["seed=1"]
    assert "not valid JSON" in reasons["seed=2"] and "not finished" in reasons["seed=3"]
    assert "not a run's config (ParserError" in reasons["seed=4"]
    assert "lacks domain.name" in reasons["seed=5"]
    tables.write_tables(df, skipped, tmp_path / "out", "make tables")
    md = (tmp_path / "out/tables/sota.md").read_text()
    assert str(half) in md and str(running) in md
    # runs skipped for one reason share a line
    assert (f"- 2 runs under `{tmp_path / 'point_maze' / 'rcg'}`: trained at the quick "
            "budget's earlier") in md


def test_tables_and_figures_cli_write_every_file(tmp_path):
    synthetic(tmp_path / "runs")
    written = tables.main(["--runs", str(tmp_path / "runs"), "--out", str(tmp_path / "res")])
    names = {p.name for p in written}
    for t in tables.TABLES:
        assert {f"{t}.md", f"{t}.tex"} <= names
    assert {"aggregate.md", "claims.md"} <= names
    assert (tmp_path / "res/runs.csv").exists()
    # the multiprocessing caption says how the single-worker runs are budgeted
    caption = (tmp_path / "res/tables/multiprocessing.md").read_text().splitlines()[2]
    assert "same total env steps T" in caption and "minimum interval" in caption
    figs = figures.main(["--runs", str(tmp_path / "runs"), "--out", str(tmp_path / "res/fig")])
    names = {p.name for p in figs}
    for t in tables.TABLES:
        assert f"curves_{t}.png" in names
    assert {"figure5_noise.png", "figure2_progressions.png"} <= names
    assert all(p.stat().st_size > 1000 for p in figs)


def test_the_committed_runs_csv_rebuilds_the_same_tables(tmp_path):
    synthetic(tmp_path / "runs")
    tables.main(["--runs", str(tmp_path / "runs"), "--out", str(tmp_path / "a")])
    csv = tmp_path / "a/runs.csv"
    before = csv.read_text()
    tables.main(["--runs", str(csv), "--out", str(tmp_path / "b")])
    assert csv.read_text() == before  # the source is not rewritten
    for t in [*tables.TABLES, "aggregate"]:
        a = (tmp_path / f"a/tables/{t}.md").read_text()
        b = (tmp_path / f"b/tables/{t}.md").read_text()
        # identical but for the command line the caption quotes
        assert a.replace(f"RUNS={tmp_path / 'runs'}`", f"RUNS={csv}`") == b
        if t != "aggregate":
            assert (tmp_path / f"a/tables/{t}.tex").read_text() == \
                (tmp_path / f"b/tables/{t}.tex").read_text()
    # five tables' curves (the four and the ant at its plateau budget), the performance
    # profiles, Figures 2 and 5; png and pdf each
    assert len(figures.main(["--runs", str(csv), "--out", str(tmp_path / "fig")])) == 16


@pytest.mark.parametrize("source", ["missing", "empty", "not_runs.csv"])
def test_no_runs_stops_without_overwriting_results(tmp_path, source):
    (tmp_path / "empty").mkdir()
    (tmp_path / "not_runs.csv").write_text("a,b\n1,2\n")
    out = tmp_path / "res"
    out.mkdir()
    (out / "runs.csv").write_text("kept\n")
    for cli in (tables.main, figures.main):
        with pytest.raises(SystemExit, match="nothing written"):
            cli(["--runs", str(tmp_path / source), "--out", str(out)])
    assert (out / "runs.csv").read_text() == "kept\n" and sorted(out.iterdir()) == [out / "runs.csv"]


def test_seed_groups_sets_a_cells_later_seeds_beside_its_first(tmp_path, capsys):
    from analysis.seed_groups import main
    for seed, peak in [(0, 0.6), (1, 0.8), (2, 0.3), (3, 0.1)]:
        fake_run(tmp_path, "point_maze", "friction_sampling", seed, [0.0, peak, peak / 2])
    (r,) = main([str(tmp_path / "point_maze/friction_sampling"), "--split", "2",
                 "--out", str(tmp_path / "seeds.png")])
    assert r["bests"] == {0: 0.6, 1: 0.8, 2: 0.3, 3: 0.1}
    assert r["first"][0] == pytest.approx(0.7) and r["rest"][0] == pytest.approx(0.2)
    assert r["all"][2] == 4 and r["difference"][0] == pytest.approx(-0.5)
    out = capsys.readouterr().out
    assert "first (2 seeds): 0.7 ± " in out and "rest - first, per-seed bests: -0.5 [" in out
    assert (tmp_path / "seeds.png").stat().st_size > 0


def test_seed_groups_versus_sets_a_rerun_cell_against_the_first_on_common_seeds(tmp_path,
                                                                                capsys):
    from analysis.seed_groups import main
    there, here = tmp_path / "there", tmp_path / "here"
    for seed, peak in [(0, 0.6), (1, 0.8), (2, 0.3)]:
        fake_run(there, "point_maze", "friction_sampling", seed, [0.0, peak])
    for seed, peak in [(0, 0.2), (1, 0.4), (5, 0.9)]:     # seed 5: not in the first cell
        fake_run(here, "point_maze", "friction_sampling", seed, [0.0, peak])
    cells = [str(d / "point_maze/friction_sampling") for d in (there, here)]
    meta = Path(cells[1]) / "seed=1/meta.json"     # a run that recorded its machine
    meta.write_text(json.dumps({**json.loads(meta.read_text()),
                                "machine": {"torch": {"cpu_capability": "AVX512"}}}))
    first, rerun = main(cells + ["--versus"])
    assert "versus" not in first and rerun["versus"]["pairs"] == [(0, 0.6, 0.2), (1, 0.8, 0.4)]
    assert rerun["versus"]["machines"] == {0: ("?", "?"), 1: ("?", "AVX512")}
    assert rerun["versus"]["difference"][0] == pytest.approx(-0.4)
    out = capsys.readouterr().out
    assert ("seed by seed (first cell's best -> this cell's):\n"
            "  0: 0.6 -> 0.2 (? -> ?), 1: 0.8 -> 0.4 (? -> AVX512)") in out
    assert "this - first, per-seed bests: -0.4 " in out
    assert "versus" not in main(cells)[1]


def test_teacher_report_counts_each_quarters_episodes_near_the_target_and_plrs_buffer(tmp_path,
                                                                                      capsys):
    from analysis.teacher_report import main
    run = fake_run(tmp_path, "point_maze", "plr_shared", 0, [0.0, 0.5])      # T = 1000 steps
    (run / "meta.json").write_text(json.dumps({"status": "finished", "total_steps": 1000}))
    (run / "curriculum.csv").write_text(                  # two halves, two episodes each
        "step,worker,complexity,performance\n"
        "100,0,0.2,0\n400,1,0.95,1\n600,0,0.9,0\n999,1,0.95,1\n")
    (run / "teacher.csv").write_text(
        "step,worker,episodes,levels,replayed_share,score_q10,score_q50,score_q90,mean_c,sd_c\n"
        "250,shared,1,1,0,0.1,0.2,0.3,0.2,0\n400,shared,4,2,1,0.1,0.4,0.5,0.5,0.3\n"
        "700,shared,4,2,,0.1,0.4,0.5,0.5,0.3\n1000,shared,6,3,0.5,0.1,0.6,0.9,0.6,0.2\n")
    df = main([str(run), "--parts", "2", "--out", str(tmp_path / "t.csv")])
    first, second = df.to_dict("records")
    assert (first["episodes"], first["mean_c"]) == (2, pytest.approx(0.575))
    assert (first["near_share"], first["near_performance"]) == (0.5, 1.0)
    assert (second["near_share"], second["near_performance"]) == (1.0, 0.5)
    # replays weighted by the levels each rollout drew (0 of 1, 3 of 3; none at 700: its
    # share is empty); the buffer at the quarter's end
    assert first["replayed"] == pytest.approx(0.75) and first["buffer_c"] == 0.5
    assert second["replayed"] == 0.5 and second["score_median"] == 0.6
    with pytest.raises(SystemExit):
        main([str(run), "--high", "0"])
    assert "--high must be in (0, 1]" in capsys.readouterr().err


def test_every_method_of_a_figure_has_its_own_colour_and_a_search_one_for_both_rows():
    from analysis.figures import method_colors
    from analysis.layout import TABLES
    rows = [m for m, _ in TABLES["sota"]["rows"]]
    colors = method_colors(rows)
    assert colors["hts_cr_best_score"] == colors["hts_cr"]
    assert len(set(colors.values())) == len({m.removesuffix("_best_score") for m in rows})
    many = method_colors([f"m{i}" for i in range(12)])     # past tab10's ten
    assert len(set(many.values())) == 12


def test_the_hts_cr_report_names_and_leaves_out_a_search_that_has_scored_nothing(tmp_path, capsys):
    """An unfinished search archived with its first scoring runs, before its first score,
    has no row in the report (``make traces`` goes on), and the report says so."""
    from analysis.hts_cr_report import main
    done = fake_run(tmp_path, "point_maze", "hts_cr", 0, [0.5, 0.7], progression="schedule",
                    baseline="hts_cr")
    fresh = fake_run(tmp_path, "point_maze", "hts_cr", 1, [0.0], progression="schedule",
                     baseline="hts_cr", status="running")
    (fresh / "hts_cr_search.csv").write_text(
        "evaluation,curriculum,score,tiebreak,env_steps,best_so_far,best_curriculum\n")
    table, _ = main([str(done), str(fresh), "--out", str(tmp_path / "hts_cr")])
    assert table.seed.tolist() == [0] and table.best_curriculum.tolist() == ["0-0.5"]
    assert "left out 1 searches that have scored no curriculum yet: point_maze/hts_cr/seed=1" \
        in capsys.readouterr().out
    with pytest.raises(SystemExit, match="scored a curriculum"):
        main([str(fresh)])
