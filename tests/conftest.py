import os
from pathlib import Path

import pytest

os.environ.setdefault("MUJOCO_GL", "disable")
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def compose_cfg():
    """Compose the real Hydra config with overrides, as train.py would."""
    from hydra import compose, initialize_config_dir

    import runner  # noqa: F401  (registers the resolvers)

    def _compose(*overrides):
        with initialize_config_dir(config_dir=str(REPO / "conf"), version_base="1.3"):
            return compose("config", overrides=["progress_bar=false", *overrides])

    return _compose
