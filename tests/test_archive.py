"""``make archive``: finished runs' small files and thinned logs, read back with the run
folders by the tables, figures and scripts; copies of a run combine, conflicts stop."""

import gzip
import json
import re
import shutil

import pandas as pd
from pathlib import Path
import pytest

from analysis import tables
from analysis.collect import collect, load, run_file
from analysis.archive import THIN, archive
from tests.conftest import REPO, stop_after
from tests.test_analysis import fake_run, synthetic


def with_curriculum(run, episodes: int = 40):
    """A run folder given a per-episode log with every column a run writes."""
    rows = [{"step": 25 * k, "worker": k % 4, "episode": k // 4 + 1, "worker_step": 5 * k,
             "complexity": min(1.0, k / 30 + 1e-7), "mapped_complexity": k / 40,
             "performance": 0.123456789 * k, "return": -k, "length": k % 7 + 1,
             "task.start_distance": 1 + k % 3} for k in range(episodes)]
    pd.DataFrame(rows).to_csv(run / "curriculum.csv", index=False)
    return run


def test_archive_keeps_small_files_and_a_thinned_gzipped_log(tmp_path):
    run = with_curriculum(fake_run(tmp_path / "outputs", "gridworld", "friction_sampling", 0,
                                   [0.0, 0.5, 1.0]))
    (run / "model.zip").write_bytes(b"x" * 1000)
    unfinished = fake_run(tmp_path / "outputs", "gridworld", "uniform", 0, [0.0],
                          status="running")
    with_curriculum(unfinished)
    counts = archive(tmp_path / "outputs", tmp_path / "runs")
    assert counts["finished"] == 1 and counts["searches"] == 0
    kept = tmp_path / "runs/gridworld/friction_sampling/seed=0"
    assert sorted(p.name for p in kept.iterdir()) == [
        "config.yaml", "curriculum.csv.gz", "eval.csv", "meta.json"]
    assert not (tmp_path / "runs/gridworld/uniform").exists()
    thin = pd.read_csv(kept / "curriculum.csv.gz")
    full = pd.read_csv(run / "curriculum.csv")
    assert list(thin.columns) == THIN["curriculum.csv"]
    assert (thin.step == full.step).all() and (thin.worker == full.worker).all()
    assert (thin.performance - full.performance).abs().max() <= 1e-3 * full.performance.abs().max()
    # made again: a run archived with the same meta is skipped
    before = (kept / "curriculum.csv.gz").read_bytes()
    again = archive(tmp_path / "outputs", tmp_path / "runs")
    assert again["finished"] == 0 and again["unchanged"] == 1
    # a rerun (its meta differs) is archived again, byte for byte the same file for the
    # same log: git sees no change
    meta = json.loads((run / "meta.json").read_text())
    (run / "meta.json").write_text(json.dumps({**meta, "end_time": "later"}))
    again = archive(tmp_path / "outputs", tmp_path / "runs")
    assert again["finished"] == 1 and again["unchanged"] == 0
    assert json.loads((kept / "meta.json").read_text())["end_time"] == "later"
    assert (kept / "curriculum.csv.gz").read_bytes() == before
    assert gzip.decompress(before).startswith(b"step,worker,complexity,performance\n")


def test_a_cells_sixth_seed_on_is_archived_without_its_per_episode_logs(tmp_path):
    """Seeds 0-4 keep their thinned logs; seed 5 on keeps the small files and its
    training figures only (the 50 grid-world seeds), which ``make traces`` reads as it
    would the log; archiving again finds it already there."""
    from analysis.traces import run_traces
    for seed in (4, 5, 12):
        run = with_curriculum(fake_run(tmp_path / "outputs", "gridworld", "uniform", seed,
                                       [0.0, 1.0]), episodes=40 + seed)
        meta = json.loads((run / "meta.json").read_text())
        (run / "meta.json").write_text(json.dumps({**meta, "total_steps": 4000}))
    counts = archive(tmp_path / "outputs", tmp_path / "runs")
    assert counts["finished"] == 3
    cell = tmp_path / "runs/gridworld/uniform"
    assert (cell / "seed=4/curriculum.csv.gz").is_file()
    for seed in (5, 12):
        kept = cell / f"seed={seed}"
        assert sorted(p.name for p in kept.iterdir()) == [
            "config.yaml", "curriculum_summary.json", "eval.csv", "meta.json"]
        run = tmp_path / f"outputs/gridworld/uniform/seed={seed}"
        whole, read = run_traces(run), run_traces(kept)
        # 40 + seed episodes 25 steps apart: none in the last two quarters of 4000 steps
        assert read["episodes"] == 40 + seed and read["c_2"] > read["c_1"]
        assert read["c_3"] is None and read["perf_4"] is None
        assert {k: v for k, v in read.items() if k != "run"} == \
            {k: v for k, v in whole.items() if k != "run"}
        assert "c_1" not in run_traces(kept, parts=5)   # kept by quarter only
    again = archive(tmp_path / "outputs", tmp_path / "runs")
    assert again["finished"] == 0 and again["unchanged"] == 3
    # a seed archived before its figures were kept gets them on the next pass
    (cell / "seed=12/curriculum_summary.json").unlink()
    again = archive(tmp_path / "outputs", tmp_path / "runs")
    assert again["finished"] == 1 and (cell / "seed=12/curriculum_summary.json").is_file()


def _search(run, curriculum: str, total_steps: int):
    """``run`` given one finished scoring run of ``curriculum``."""
    sub = run / "search" / f"000_{curriculum}" / "run_0"
    sub.mkdir(parents=True)
    (sub / "config.yaml").write_text(f"total_steps: {total_steps}\n")
    (sub / "meta.json").write_text(json.dumps({"status": "finished",
                                               "target_training_performance": 0.5}))
    (sub / "eval.csv").write_text("step,metric,episodes\n0,0.5,10\n")


def test_a_run_that_trains_otherwise_replaces_its_archived_copy_whole(tmp_path):
    """A search rerun at another budget (``replace=true`` in outputs/) leaves none of the
    older search's scoring runs in the archive beside its own."""
    old = fake_run(tmp_path / "outputs", "gridworld", "hts_cr", 0, [0.0, 1.0, 1.0],
                   baseline="hts_cr")
    _search(old, "0-0.5", 2000)
    assert archive(tmp_path / "outputs", tmp_path / "runs")["finished"] == 1
    shutil.move(old, tmp_path / "stale")   # a stale checkout's outputs/ keeps the old run
    new = fake_run(tmp_path / "outputs", "gridworld", "hts_cr", 0, [0.0, 1.0],
                   baseline="hts_cr")
    _search(new, "0.25-0", 1000)
    for run, start in ((tmp_path / "stale", "2026-12-01"), (new, "2026-12-02")):
        (run / "meta.json").write_text(json.dumps({"status": "finished",
                                                   "start_time": f"{start}T00:00:00+00:00"}))
    counts = archive(tmp_path / "outputs", tmp_path / "runs")
    assert counts["finished"] == 1 and counts["replaced"] == 1
    kept = tmp_path / "runs/gridworld/hts_cr/seed=0"
    assert [p.name for p in (kept / "search").iterdir()] == ["000_0.25-0"]
    assert (kept / "eval.csv").read_text() == (new / "eval.csv").read_text()
    # the older run, archived from the stale outputs/, replaces nothing
    (tmp_path / "stale_outputs/gridworld/hts_cr").mkdir(parents=True)
    shutil.move(tmp_path / "stale", tmp_path / "stale_outputs/gridworld/hts_cr/seed=0")
    counts = archive(tmp_path / "stale_outputs", tmp_path / "runs")
    assert counts["older"] == 1 and counts["finished"] == counts["replaced"] == 0
    assert [p.name for p in (kept / "search").iterdir()] == ["000_0.25-0"]


def test_scripts_read_an_archived_run_when_outputs_lacks_it(tmp_path, monkeypatch):
    from analysis.plot_run import plot_run
    from analysis.target_episodes import target_episodes
    monkeypatch.chdir(tmp_path)
    run = with_curriculum(fake_run(tmp_path / "outputs", "gridworld", "friction_sampling", 0,
                                   [0.0, 0.5, 1.0]))
    expected = target_episodes(run)
    archive(tmp_path / "outputs", tmp_path / "results/runs")
    shutil.rmtree(tmp_path / "outputs")
    rel = "gridworld/friction_sampling/seed=0"
    assert run_file(f"outputs/{rel}", "curriculum.csv") == \
        tmp_path.joinpath("results/runs", rel, "curriculum.csv.gz").relative_to(tmp_path)
    got = target_episodes(f"outputs/{rel}")  # the same, up to the 4 digits kept
    assert {k: v for k, v in got.items() if k != "run"} == pytest.approx(
        {k: v for k, v in expected.items() if k != "run"}, rel=1e-3)
    png = plot_run(f"results/runs/{rel}")
    assert png == tmp_path.joinpath("outputs", rel, "curriculum.png").relative_to(tmp_path)
    assert png.exists() and not list((tmp_path / "results/runs").rglob("*.png"))


def test_a_run_and_its_archived_copy_count_the_same_target_episodes(tmp_path):
    from analysis.target_episodes import target_episodes
    run = fake_run(tmp_path / "outputs", "ant_maze", "alp_gmm", 0, [0.0, 0.5])
    # draws just under the cut-off: 0.99895 is 0.999 at the archive's 4 digits, 0.99894 not
    pd.DataFrame({"step": [10, 20, 30, 40], "worker": 0, "performance": [1.0, 0.0, 1.0, 0.0],
                  "complexity": [0.99895, 0.99894, 1.0, 0.5]}).to_csv(
        run / "curriculum.csv", index=False)
    archive(tmp_path / "outputs", tmp_path / "runs")
    kept = tmp_path / "runs/ant_maze/alp_gmm/seed=0"
    here, there = target_episodes(run), target_episodes(kept)
    assert here["target_episodes"] == there["target_episodes"] == 2
    assert here["first_target_step"] == there["first_target_step"] == 10


def test_two_archives_from_different_machines_make_one_table(tmp_path):
    synthetic(tmp_path / "all")
    machines = {"m1": ("point_maze", "gridworld"), "m2": ("predator_prey",)}
    for name, domains in machines.items():
        for d in domains:
            shutil.copytree(tmp_path / "all" / d, tmp_path / name / d)
        archive(tmp_path / name, tmp_path / f"archive_{name}")
    # and a run of m1 finished again on m2, the same run: it counts once
    shutil.copytree(tmp_path / "m1/point_maze/target", tmp_path / "m2/point_maze/target")
    archive(tmp_path / "m2", tmp_path / "archive_m2")
    whole, _ = collect(tmp_path / "all")
    both, skipped = load([tmp_path / "archive_m1", tmp_path / "archive_m2"])
    assert skipped == [] and both.run.nunique() == whole.run.nunique() == 22
    tables.main(["--runs", str(tmp_path / "all"), "--out", str(tmp_path / "one")])
    tables.main(["--runs", str(tmp_path / "archive_m1"), str(tmp_path / "archive_m2"),
                 "--out", str(tmp_path / "two")])
    one = (tmp_path / "one/tables/sota.md").read_text()
    two = (tmp_path / "two/tables/sota.md").read_text()
    assert f'RUNS="{tmp_path / "archive_m1"} {tmp_path / "archive_m2"}"' in two
    strip = lambda text: [ln for ln in text.splitlines() if "RUNS=" not in ln]  # noqa: E731
    assert strip(one) == strip(two)


@pytest.mark.parametrize("change", ["eval", "commit", "config"])
def test_another_run_of_an_archived_cell_is_named_and_not_tabled(tmp_path, change, capsys):
    """A local run of a cell the archive holds from another commit (``make run`` then
    ``make tables`` on a fresh clone): the first source's copy is tabled, the other named."""
    run = fake_run(tmp_path / "outputs", "point_maze", "friction_sampling", 0, [0.0, 0.5])
    archive(tmp_path / "outputs", tmp_path / "runs")
    if change == "eval":
        (run / "eval.csv").write_text("step,metric,episodes\n0,0.0,10\n1000,0.6,10\n")
    elif change == "commit":
        (run / "meta.json").write_text(json.dumps({"status": "finished", "git_commit": "abc"}))
    else:  # a key it trains with; a reporting key (its label) alone is the same run
        text = (run / "config.yaml").read_text()
        (run / "config.yaml").write_text(text.replace("threshold: 0.8", "threshold: 0.5"))
        assert len(collect([tmp_path / "outputs", tmp_path / "runs"])[0]) == 2
        (run / "config.yaml").write_text(text.replace("workers: 8", "workers: 4"))
    df, skipped = collect([tmp_path / "runs", tmp_path / "outputs"])
    assert set(df.run) == {str(tmp_path / "runs/point_maze/friction_sampling/seed=0")}
    assert len(df) == 2 and df.metric.max() == 0.5                # the archived copy
    assert [s.run for s in skipped] == [str(run)] and "not tabled" in skipped[0].reason
    tables.main(["--runs", str(tmp_path / "runs"), str(tmp_path / "outputs"),
                 "--out", str(tmp_path / "res")])
    assert f"skipped {run}: not tabled" in capsys.readouterr().err   # said, not tabled
    assert str(run) not in (tmp_path / "res/tables/sota.md").read_text()


def test_make_run_then_make_tables_on_a_fresh_clone(tmp_path, monkeypatch, capsys):
    """The README's first two commands compose: a local run of a cell the archive holds
    (here a smoke-sized one) leaves the tables as the archive gives them, and is named
    on the console."""
    from analysis.collect import default_sources
    from runner.compose import compose
    from runner.run import run
    cell = "point_maze/friction_sampling/seed=0"
    shutil.copytree(REPO / "results/runs" / cell, tmp_path / "results/runs" / cell)
    monkeypatch.chdir(tmp_path)
    run(compose("domain=point_maze", "budget=smoke", "progress_bar=false"),
        Path("outputs") / cell, quiet=True)
    assert default_sources() == [Path("results/runs"), Path("outputs")]
    tables.main(["--out", "results"])
    sota = Path("results/tables/sota.md").read_text()
    assert f"skipped outputs/{cell}: not tabled" in capsys.readouterr().err
    assert "| Friction-based (sampling) | — | **100.0** (1) |" in sota.split("## The paper")[0]
    assert "## Runs skipped\n\nnone" in sota
    from analysis import figures
    assert Path("results/figures/curves_sota.png") in figures.main(["--out", "results/figures"])


def test_the_committed_traces_are_what_the_archive_gives(tmp_path):
    """``results/traces.csv`` is generated (``make traces``), never typed: rebuilt from the
    archive it is the same file."""
    from analysis.traces import main
    runs = sorted(str(p) for p in (REPO / "results" / "runs").glob("*/*/seed=*"))
    main([*runs, "--out", str(tmp_path / "traces.csv")])
    assert (tmp_path / "traces.csv").read_text() == (REPO / "results" / "traces.csv").read_text()


def test_the_committed_hts_cr_report_is_what_the_archive_gives(tmp_path, monkeypatch):
    """``results/hts_cr_finals.csv`` and ``_phases.csv`` are generated (``make traces``)."""
    from analysis.hts_cr_report import main
    monkeypatch.chdir(REPO)
    main([*sorted(str(p) for p in Path("results/runs").glob("*/hts_cr*/seed=*")),
          "--out", str(tmp_path / "hts_cr")])
    for name in ("finals", "phases"):
        got = (tmp_path / f"hts_cr_{name}.csv").read_text()
        assert got == (REPO / f"results/hts_cr_{name}.csv").read_text(), f"{name}: make traces"


def test_the_committed_teacher_quarters_are_what_the_archive_gives(tmp_path, monkeypatch):
    """``results/teachers.csv`` is generated (``make traces``, the methods of its QUARTERED)."""
    from analysis.teacher_report import main
    monkeypatch.chdir(REPO)
    quartered = re.search(r"^QUARTERED := (.+)$", Path("Makefile").read_text(), re.M).group(1)
    runs = [p for m in quartered.split() for p in Path("results/runs").glob(f"*/{m}/seed=*")]
    main([*map(str, runs), "--out", str(tmp_path / "teachers.csv")])
    assert (tmp_path / "teachers.csv").read_text() == Path("results/teachers.csv").read_text()


def test_the_committed_tables_are_regenerated_from_the_committed_archive(tmp_path, monkeypatch):
    """``make tables`` from results/runs/ alone (a fresh clone) gives the committed
    results/runs.csv, byte for byte, so it leaves the tree clean, and the committed
    tables, every line but each file's "Generated by" header (which names the source)."""
    monkeypatch.chdir(REPO)
    tables.main(["--runs", "results/runs", "--out", str(tmp_path)])
    assert (tmp_path / "runs.csv").read_bytes() == (REPO / "results/runs.csv").read_bytes()
    committed = sorted((REPO / "results/tables").glob("*"))
    assert committed
    for path in committed:
        got = (tmp_path / "tables" / path.name).read_text().splitlines()
        want = path.read_text().splitlines()
        strip = lambda lines: [re.sub(r"^Generated by `[^`]*`", "Generated by", line)  # noqa: E731
                               for line in lines]
        assert strip(got) == strip(want), f"{path.name}: run make tables"


def test_the_readme_headline_is_the_committed_comparison_table():
    """The README's results table is ``results/tables/sota.md``'s, as ``make tables``
    writes it between the README's markers."""
    from analysis.readme import BEGIN, END, headline, with_headline
    readme = (REPO / "README.md").read_text()
    sota = (REPO / "results/tables/sota.md").read_text()
    assert readme.count(BEGIN) == readme.count(END) == 1
    assert with_headline(readme, sota) == readme, "run make tables"
    assert headline(sota).splitlines()[0].startswith("| Method |")
    assert with_headline(readme, sota.replace("100.0 ± 0.0", "99.0 ± 1.0")) != readme


def test_the_headline_names_the_runs_the_table_skipped():
    from analysis.readme import headline
    table = "# T\n\n## This reproduction\n\n| Method | A |\n|---|---|\n| X | 1 |\n\n## Other\n"
    assert headline(table + "\n## Runs skipped\n\nnone\n") == "| Method | A |\n|---|---|\n| X | 1 |"
    got = headline(table + "\n## Runs skipped\n\n- 2 runs under `r/a`: old budget\n").splitlines()
    assert got[3:] == ["", 'Not in the table (`results/tables/sota.md`, "Runs skipped"):',
                       "- 2 runs under `r/a`: old budget"]


def test_an_unfinished_run_kept_in_flight_resumes_exactly_on_another_machine(tmp_path):
    """``--inflight`` keeps a stopped run's latest checkpoint and whole logs; restored into
    a fresh ``outputs/`` the relaunch finishes as a run never stopped, byte for byte, and
    the copy goes once the run has finished."""
    import runner.ppo as rp
    from analysis.archive import archive_inflight, restore_inflight
    from runner.compose import compose
    from runner.run import run
    from tests.test_resume import CASES
    args = ["domain=gridworld", "method=friction_sampling", "budget=smoke", "seed=5",
            "progress_bar=false", *CASES["gridworld"]]
    rel = Path("gridworld/friction_sampling/seed=5")
    run(compose(*args), tmp_path / "full", quiet=True)
    with pytest.MonkeyPatch.context() as m:
        stop_after(m, rp.Run, "save_checkpoint", 2)
        with pytest.raises(KeyboardInterrupt):
            run(compose(*args), tmp_path / "here" / rel, quiet=True)
    kept = tmp_path / "inflight"
    c = archive_inflight({"outputs": tmp_path / "here"}, kept)
    assert c["kept"] == 1
    copy = kept / "outputs" / rel
    assert sorted(p.name for p in copy.iterdir()) == [
        "ckpt", "config.yaml", "curriculum.csv.gz", "eval.csv", "meta.json"]
    assert len(list((copy / "ckpt").glob("step_*"))) == 1   # the latest only
    assert archive_inflight({"outputs": tmp_path / "here"}, kept)["unchanged"] == 1
    # the first machine is gone: a fresh one restores the copy and resumes it
    shutil.rmtree(tmp_path / "here")
    assert restore_inflight({"outputs": tmp_path / "there"}, kept)["restored"] == 1
    assert restore_inflight({"outputs": tmp_path / "there"}, kept)["present"] == 1
    run(compose(*args), tmp_path / "there" / rel, quiet=True)
    for name in ("curriculum.csv", "eval.csv"):
        assert (tmp_path / "there" / rel / name).read_bytes() == \
            (tmp_path / "full" / name).read_bytes(), name
    assert json.loads((tmp_path / "there" / rel / "meta.json").read_text())["attempts"] == 2
    # finished: its copy in flight is removed, and a restore no longer touches the run
    assert archive_inflight({"outputs": tmp_path / "there"}, kept)["dropped"] == 1
    assert not copy.exists()


def test_a_stopped_calibration_is_archived_only_when_asked(tmp_path):
    """``--calibration`` takes the finished calibration runs; ``--unfinished`` a stopped one
    too (decided on the lengths it reached), and an older calibration without config.yaml
    moves aside."""
    from analysis.archive import archive_calibration
    src, dst, old = tmp_path / "calibration", tmp_path / "results", tmp_path / "old"
    for seed, status in ((100, "finished"), (101, "interrupted")):
        run = src / f"ant_maze/uniform/seed={seed}"
        run.mkdir(parents=True)
        (run / "meta.json").write_text(json.dumps({"status": status}))
        (run / "config.yaml").write_text("seed: %d\n" % seed)
        (run / "eval.csv").write_text("step,metric\n0,0.0\n")
    (dst / "ant_maze/seed=100").mkdir(parents=True)
    (dst / "ant_maze/seed=100/eval.csv").write_text("step,metric\n")   # the earlier one
    assert archive_calibration(src, dst, old) == 1
    assert (old / "ant_maze/seed=100/eval.csv").exists()
    assert sorted(p.name for p in (dst / "ant_maze").iterdir()) == ["seed=100"]
    assert archive_calibration(src, dst, old, unfinished=True) == 1
    assert sorted(p.name for p in (dst / "ant_maze").iterdir()) == ["seed=100", "seed=101"]
