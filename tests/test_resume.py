"""A run killed with SIGKILL after a checkpoint and launched again writes the same
``curriculum.csv`` and ``eval.csv``, byte for byte, as a run never interrupted: every
worker is checkpointed mid-episode (env, physics, episode accumulators) with what PPO
holds of it, after PPO's update. A real process is killed, not a patched method."""

import json
import signal
import subprocess
import sys
import time

import pytest

from tests.conftest import REPO

CASES = {  # small budgets: a few rollouts on either side of the first checkpoint
    "gridworld": ["total_steps=20480", "checkpoint_every=4096", "eval_every=4096"],
    "point_maze": ["total_steps=24576", "checkpoint_every=6144", "eval_every=6144"],
}


def _cmd(out, domain):
    return [sys.executable, "train.py", f"domain={domain}", "method=friction_sampling",
            "budget=smoke", "seed=5", "progress_bar=false", f"out_dir={out}", *CASES[domain]]


@pytest.mark.parametrize("domain", sorted(CASES))
def test_a_killed_run_continues_exactly(tmp_path, domain):
    full, killed = tmp_path / "full", tmp_path / "killed"
    r = subprocess.run(_cmd(full, domain), cwd=REPO, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    proc = subprocess.Popen(_cmd(killed, domain), cwd=REPO, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    while not (killed / "ckpt" / "latest").exists() and proc.poll() is None:
        assert time.time() < deadline
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=60)
    meta = json.loads((killed / "meta.json").read_text())
    assert meta["status"] == "running"  # killed mid-run: nothing wrote its end
    # ... but the checkpoint timed the attempt up to it, and the resumed run adds its own
    assert meta["wall_seconds"] > 0 and meta["wall_whole"]
    r = subprocess.run(_cmd(killed, domain), cwd=REPO, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    resumed = json.loads((killed / "meta.json").read_text())
    assert resumed["attempts"] == 2 and resumed["wall_whole"]
    assert resumed["wall_seconds"] > meta["wall_seconds"]
    for name in ("curriculum.csv", "eval.csv"):
        assert (killed / name).read_bytes() == (full / name).read_bytes(), name
