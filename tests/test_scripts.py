import runpy
import sys


def test_plot_progressions_writes_figure(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "argv", ["plot_progressions.py", "--out", str(tmp_path)])
    runpy.run_path("scripts/plot_progressions.py", run_name="__main__")
    for ext in ("png", "pdf"):
        f = tmp_path / f"figure2_progressions.{ext}"
        assert f.exists() and f.stat().st_size > 5000


def test_bench_envs_prints_every_domain(capsys):
    from importlib import import_module
    sys.path.insert(0, "scripts")
    try:
        bench = import_module("bench_envs")
    finally:
        sys.path.pop(0)
    bench.main(["--repeats", "1", "--scale", "0.01", "--domains", "gridworld", "point_maze"])
    out = capsys.readouterr().out
    assert "gridworld" in out and "point_maze" in out and "steps/s" in out
