"""The README's drop-in example runs as it is, in a fresh interpreter outside the
repository's folder (so it imports the installed package, as another project would)."""

import re
import subprocess
import sys

from tests.conftest import REPO


def readme_block(title: str, k: int = 0) -> str:
    """The ``k``-th python block of the README's section ``title``."""
    text = (REPO / "README.md").read_text()
    section = text.split(f"\n{title}\n", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", section, re.S)[k]


def _run_file(code: str, where) -> subprocess.CompletedProcess:
    script = where / "block.py"
    script.write_text(code)
    return subprocess.run([sys.executable, str(script)], cwd=where, capture_output=True,
                          text=True, timeout=600)


def test_use_it_in_your_own_project_runs_as_written_and_reproducibly(tmp_path):
    code = readme_block("## Use it in your own project")
    assert "FrozenLakeEnv" in code and "CurriculumWrapper" in code
    runs = [_run_file(code, tmp_path) for _ in range(2)]
    for r in runs:
        assert r.returncode == 0, r.stderr[-3000:]
    m = re.search(r"complexity now ([0-9.]+) after (\d+) episodes", runs[0].stdout)
    assert m and int(m.group(2)) > 0 and 0.0 <= float(m.group(1)) <= 1.0
    assert runs[0].stdout == runs[1].stdout          # seeded: the same run twice


def test_the_vectorised_block_gives_each_worker_its_own_progression(tmp_path):
    code = readme_block("## Use it in your own project", 1)
    assert "SubprocVecEnv" in code and "worker_progressions" in code
    r = _run_file(code, tmp_path)
    assert r.returncode == 0, r.stderr[-3000:]
    m = re.search(r"intervals \[(.*)\] complexities \[(.*)\]", r.stdout)
    intervals = [int(v) for v in m.group(1).split(",")]
    assert len(set(intervals)) == 4 and min(intervals) == 10   # spread over the workers
    assert len(m.group(2).split(",")) == 4
