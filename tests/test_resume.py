"""A run killed with SIGKILL after a checkpoint and launched again writes the same
``curriculum.csv`` and ``eval.csv``, byte for byte, as a run never interrupted: every
worker is checkpointed mid-episode (env, physics, episode accumulators) with what PPO
holds of it, after PPO's update. A real process is killed, not a patched method."""

import json
import pickle
import signal
import subprocess
import sys
import time

import pytest

from tests.conftest import REPO, stop_after

CASES = {  # small budgets: a few rollouts on either side of the first checkpoint
    "gridworld": ["total_steps=20480", "checkpoint_every=4096", "eval_every=4096"],
    "point_maze": ["total_steps=24576", "checkpoint_every=6144", "eval_every=6144"],
}
# PLR's buffer, scores, in-flight episode scores and (robust) replay marks are checkpointed
# too: a small buffer that replays before the first checkpoint
PLR = ["method=plr", "progression.buffer_size=30", "progression.min_fill=5",
       "progression.robust=true"]


def _cmd(out, domain, method=("method=friction_sampling",)):
    return [sys.executable, "train.py", f"domain={domain}", *method,
            "budget=smoke", "seed=5", "progress_bar=false", f"out_dir={out}", *CASES[domain]]


@pytest.mark.parametrize("domain, method", [
    *[(d, ("method=friction_sampling",)) for d in sorted(CASES)], ("gridworld", tuple(PLR))],
    ids=[*sorted(CASES), "gridworld-plr"])
def test_a_killed_run_continues_exactly(tmp_path, domain, method):
    full, killed = tmp_path / "full", tmp_path / "killed"
    r = subprocess.run(_cmd(full, domain, method), cwd=REPO, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    proc = subprocess.Popen(_cmd(killed, domain, method), cwd=REPO, stdout=subprocess.DEVNULL,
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
    r = subprocess.run(_cmd(killed, domain, method), cwd=REPO, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    resumed = json.loads((killed / "meta.json").read_text())
    assert resumed["attempts"] == 2 and resumed["wall_whole"]
    assert resumed["wall_seconds"] > meta["wall_seconds"]
    for name in ("curriculum.csv", "eval.csv", "teacher.csv"):
        if (full / name).exists() or name != "teacher.csv":
            assert (killed / name).read_bytes() == (full / name).read_bytes(), name


def _damage_truncate(name):
    def damage(latest_dir, ckpt):
        f = latest_dir / name
        f.write_bytes(f.read_bytes()[: f.stat().st_size // 2])
    return damage


def _damage_pointer(latest_dir, ckpt):
    (ckpt / "latest").write_text("step_999999999999\n")


@pytest.mark.parametrize("damage", [_damage_truncate("state.pkl"), _damage_truncate("model.zip"),
                                    _damage_pointer], ids=["state.pkl", "model.zip", "latest"])
def test_a_damaged_checkpoint_falls_back_to_the_one_before(tmp_path, damage):
    """A run stopped after its third checkpoint, the latest damaged (truncated state or
    model, or ``latest`` naming a missing step), resumes from the one before it with one
    line, and finishes as a run never interrupted; with every checkpoint damaged, one line
    says so and what to run."""
    from omegaconf import OmegaConf
    import runner.ppo as rp
    from runner.compose import compose
    from runner.run import run
    args = ["domain=gridworld", "method=friction_sampling", "budget=smoke", "seed=5",
            "progress_bar=false", *CASES["gridworld"]]
    full = tmp_path / "full"
    run(compose(*args), full, quiet=True)
    out = tmp_path / "moved" / "stopped"  # in a folder other than the one it began in
    with pytest.MonkeyPatch.context() as m:
        stop_after(m, rp.Run, "save_checkpoint", 3)
        with pytest.raises(KeyboardInterrupt):
            run(compose(*args), tmp_path / "first", quiet=True)
    out.parent.mkdir()
    (tmp_path / "first").rename(out)
    ckpt = out / "ckpt"
    steps = sorted(ckpt.glob("step_*"))
    assert len(steps) == 2  # the latest and the one before it
    damage(steps[-1], ckpt)
    run(compose(*args), out, quiet=True)
    for name in ("curriculum.csv", "eval.csv"):
        assert (out / name).read_bytes() == (full / name).read_bytes(), name
    # every checkpoint damaged: one line, naming replace=true
    for step in sorted(ckpt.glob("step_*")):
        (step / "state.pkl").write_bytes(b"")
    meta = json.loads((out / "meta.json").read_text())
    meta["status"] = "interrupted"
    (out / "meta.json").write_text(json.dumps(meta))
    with pytest.raises(rp.CheckpointError, match="no checkpoint loads.*replace=true"):
        run(compose(*args), out, quiet=True)
    assert OmegaConf.load(out / "config.yaml").seed == 5


def test_a_counted_row_damaged_on_disk_is_said_in_one_line(tmp_path, capsys):
    from runner.io import CsvLog
    log = CsvLog(tmp_path / "eval.csv", ["step", "metric"]).open()
    log.append([{"step": k, "metric": 0.5} for k in range(3)])
    text = (tmp_path / "eval.csv").read_text()
    (tmp_path / "eval.csv").write_text(text[:-4])          # the third row cut mid-line
    again = CsvLog(tmp_path / "eval.csv", None).open(keep_rows=3)
    assert again.rows == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "1 of the 3 rows its checkpoint counted are missing" in err[0]
    again.append([{"step": 2, "metric": 0.5}])
    assert (tmp_path / "eval.csv").read_text() == text


def test_a_checkpoint_of_an_older_version_is_refused_in_one_line(tmp_path):
    from runner import checkpoint
    step = tmp_path / "ckpt" / "step_000000004096"
    step.mkdir(parents=True)
    (step / "state.pkl").write_bytes(pickle.dumps({"version": 1, "workers": []}))
    (tmp_path / "ckpt" / "latest").write_text(step.name + "\n")
    with pytest.raises(checkpoint.CheckpointError, match="version 1 .*replace=true"):
        checkpoint.load(tmp_path)


def test_ppo_keeps_its_rollout_state_where_a_checkpoint_reads_it():
    """SB3 keeps the rollout state between two ``learn`` calls in private attributes,
    which checkpoints save: an SB3 that renames one fails here, not in a resume."""
    import gymnasium as gym
    from stable_baselines3 import PPO

    from runner import checkpoint
    model = PPO("MlpPolicy", gym.make("CartPole-v1"), n_steps=64, batch_size=64,
                n_epochs=1, device="cpu")
    model.learn(64)
    assert [a for a in checkpoint.PPO_IN_FLIGHT.values() if not hasattr(model, a)] == []
