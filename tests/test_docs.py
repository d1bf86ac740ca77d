"""The two READMEs keep the shape a reader finishes quickly: the README opens with what
this is, the headline table, the set-up and the library; ``results/README.md`` is a
report under 200 lines, no line a wall of hand-typed figures."""

import re

from tests.conftest import REPO


def test_the_readme_opens_with_results_then_set_up_then_the_library():
    titles = re.findall(r"^## (.+)$", (REPO / "README.md").read_text(), re.M)
    assert titles[:3] == ["Results", "Set-up", "Use it in your own project"]
    assert len((REPO / "README.md").read_text().splitlines()) < 160


def test_results_readme_is_a_short_report():
    lines = (REPO / "results" / "README.md").read_text().splitlines()
    assert len(lines) < 200
    assert max(map(len, lines)) <= 600


def test_the_results_tools_are_one_python_m_style_without_path_edits():
    """User-facing commands are ``python -m analysis.<name>``; no module or script edits
    ``sys.path``, and no script imports another."""
    for path in [*(REPO / "analysis").glob("*.py"), *(REPO / "scripts").glob("*.py")]:
        text = path.read_text()
        assert "sys.path" not in text, path
        assert not re.search(r"^from scripts[. ]|^import scripts", text, re.M), path
    makefile = (REPO / "Makefile").read_text()   # scripts/: the measurements make bench prints
    assert set(re.findall(r"scripts/(\w+)\.(?:py|sh)", makefile)) <= {
        "bench_envs", "bench_ppo", "bench_eval", "slurm_check"}
