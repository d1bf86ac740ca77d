import runpy
import sys


def test_plot_progressions_writes_figure(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "argv", ["plot_progressions.py", "--out", str(tmp_path)])
    runpy.run_path("scripts/plot_progressions.py", run_name="__main__")
    for ext in ("png", "pdf"):
        f = tmp_path / f"figure2_progressions.{ext}"
        assert f.exists() and f.stat().st_size > 5000
