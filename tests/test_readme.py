"""The README's drop-in example runs as it is, in a fresh interpreter outside the
repository's folder (so it imports the installed package, as another project would)."""

import re
import subprocess
import sys

from tests.conftest import REPO


def readme_block(title: str) -> str:
    text = (REPO / "README.md").read_text()
    section = text.split(f"\n{title}\n", 1)[1].split("\n## ", 1)[0]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_use_it_in_your_own_project_runs_as_written(tmp_path):
    code = readme_block("## Use it in your own project")
    assert "FrozenLakeEnv" in code and "CurriculumWrapper" in code
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    m = re.search(r"complexity now ([0-9.]+) after (\d+) episodes", r.stdout)
    assert m and int(m.group(2)) > 0 and 0.0 <= float(m.group(1)) <= 1.0
