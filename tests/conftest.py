import os
from pathlib import Path

import pytest

os.environ.setdefault("MUJOCO_GL", "disable")
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def compose_cfg():
    """Compose the real Hydra config with overrides, as train.py would."""
    from runner.compose import compose

    def _compose(*overrides):
        return compose("progress_bar=false", *overrides)

    return _compose


def stop_after(monkeypatch, cls, name: str, calls: int) -> None:
    """``cls.<name>`` raising KeyboardInterrupt once it has run ``calls`` times: a run
    stopped there, as a killed process leaves it (restored when the test ends)."""
    original, seen = getattr(cls, name), {"n": 0}

    def stopping(self, *args, **kwargs):
        result = original(self, *args, **kwargs)
        seen["n"] += 1
        if seen["n"] == calls:
            raise KeyboardInterrupt
        return result
    monkeypatch.setattr(cls, name, stopping)
