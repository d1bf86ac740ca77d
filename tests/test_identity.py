"""A run is identified by what it trains with (runner.identity): every archived run, at
whatever schema it was written, migrates and compares as the run its method names today;
a changed training key stops naming the key; reporting keys and the folder's place do
not count; each named method and each table is written once."""

import json
import shutil
from pathlib import Path

import pytest
import yaml
from omegaconf import OmegaConf

from analysis.collect import earlier_budget
from analysis.layout import TABLES
from runner import ConfigError
from runner.folder import run_folders
from runner.identity import SCHEMA, differences, identity, migrate
from runner.run import run
from tests.conftest import REPO

ARCHIVE = REPO / "results" / "runs"
METHODS = sorted(p.stem for p in (REPO / "conf" / "method").glob("*.yaml") if p.stem != "custom")


def plain(cfg) -> dict:
    return OmegaConf.to_container(cfg, resolve=True)


def saved(folder: Path) -> dict:
    # archived configs are resolved already: the C loader reads them far faster
    return yaml.load((folder / "config.yaml").read_text(), Loader=yaml.CSafeLoader)


def test_every_archived_run_is_the_run_its_method_names_today():
    """``make restore`` then relaunching any plan skips every archived run: each one's
    config.yaml (schema 0, before identities) migrates to the identity of the config its
    folder's method, domain and seed compose to now."""
    from runner.compose import compose_all
    runs = run_folders(ARCHIVE)
    assert len(runs) >= 412
    cells = sorted({(r.parent.parent.name, r.parent.name) for r in runs})
    composed = dict(zip(cells, compose_all(
        ["progress_bar=false", f"domain={d}", f"method={m}", "budget=quick"] for d, m in cells)))
    budget_keys = {"total_steps", "eval_interval"}
    for r in runs:
        want = plain(composed[(r.parent.parent.name, r.parent.name)])
        want["seed"] = int(r.name.split("=")[1])
        changed = differences(saved(r), want)
        if earlier_budget(OmegaConf.create(saved(r))):
            # trained at its budget's earlier steps (a recalibrated domain): its budget alone
            # differs, so a plan reruns it (make status marks it) and the tables skip it
            assert changed and {c.split(":")[0] for c in changed} <= budget_keys, (r, changed)
        else:
            assert changed == [], r


def test_hts_cr_scoring_runs_migrate_as_the_same_runs():
    """Each archived HTS-CR search's scoring runs (written with their parent's out_dir,
    method and budget inside) are the sub-runs its search asks for today, so a relaunched
    search replays them as finished."""
    from runner.compose import compose_all
    from runner.hts_cr import Split, run_seed, schedule_cfg
    # a search of a recalibrated budget (the tables skip it) is rerun whole, not replayed
    parents = [p for p in sorted(ARCHIVE.glob("*/hts_cr/seed=*"))
               if not earlier_budget(OmegaConf.create(saved(p)))]
    checked = 0
    for p, cfg in zip(parents, compose_all(["progress_bar=false", "method=hts_cr",
                                            f"domain={p.parent.parent.name}", p.name]
                                           for p in parents)):
        split = Split.from_config(cfg)
        for score in sorted(p.glob("search/*_*")):
            curriculum = [float(c) for c in score.name.split("_", 1)[1].split("-")]
            want = plain(schedule_cfg(cfg, curriculum, split.source_steps,
                                      split.target_steps, run_seed(cfg.seed, 0), None))
            for sub in sorted(score.glob("run_*")):
                want["seed"] = run_seed(cfg.seed, int(sub.name.split("_")[1]))
                assert differences(saved(sub), want) == [], sub
                checked += 1
    assert checked >= 2410   # the grid world's searches, trained at its 1M budget, aside


def test_migrations_bring_a_first_schema_config_to_the_current_one(compose_cfg):
    """A config written before eval_from, the CNN option and the renames (``algo``,
    budget ``paper``) is the run the current config describes."""
    now = plain(compose_cfg("budget=long", "method=rcg"))
    old = json.loads(json.dumps(now))
    del old["schema"], old["eval_from"], old["ppo"]["features_extractor"]
    old["algo"] = old.pop("ppo")
    old["budget"]["name"] = "paper"
    old["domain"]["budgets"]["paper"] = old["domain"]["budgets"].pop("long")
    for key in ("replay_keep_low", "replay_keep_high", "replay_alpha"):
        del old["baseline"][key]
    assert migrate(old)["schema"] == SCHEMA and "algo" not in migrate(old)
    assert differences(old, now) == []
    assert identity(old) == identity(now)
    with pytest.raises(ValueError, match="newer than this code"):
        migrate({**now, "schema": SCHEMA + 1})


@pytest.mark.parametrize("override,key", [
    ("ppo.gamma=0.9", "ppo.gamma: 0.99 -> 0.9"),
    ("+domain.ppo.gamma=0.9", "ppo.gamma: 0.99 -> 0.9"),  # set in the domain or not: the same
    ("domain.mapping.start_distance.hard=10", "domain.mapping.start_distance.hard: 14.0 -> 10"),
    ("progression.formulation=speed", "progression.formulation: 'sampling' -> 'speed'"),
    ("noise=local", "noise.kind: 'none' -> 'local'"),
    ("budget.evals=10", "eval_interval: 25000 -> 50000"),
])
def test_a_training_key_is_identity(compose_cfg, override, key):
    base = plain(compose_cfg())
    assert key in differences(base, plain(compose_cfg(override)))


@pytest.mark.parametrize("overrides", [
    ["domain.eval.threshold=0.5"], ["domain.table.label=Maze"], ["progression.title=F"],
    ["domain.calibration.steps=5"], ["domain.bench.target=1"], ["out_dir=elsewhere/run"],
    ["progress_bar=true", "torch_threads=2", "torch_mkldnn=false", "checkpoint_every=4096",
     "replace=true"],
    ["method=target", "domain.friction.min_interval=3"],  # friction's key: not target's
    ["method=target", "domain.rcg.episode_length=3"],     # RCG's key: not target's
])
def test_reporting_keys_and_the_folder_are_not_identity(compose_cfg, overrides):
    base = [o for o in overrides if o.startswith("method=")]
    assert differences(plain(compose_cfg(*base)), plain(compose_cfg(*overrides))) == []


def test_a_method_reads_its_own_domain_block(compose_cfg):
    assert differences(plain(compose_cfg("method=rcg")),
                       plain(compose_cfg("method=rcg", "domain.rcg.episode_length=3"))) == [
        "domain.rcg.episode_length: 50 -> 3"]


def test_a_finished_run_skips_despite_reporting_keys_and_moves_with_its_folder(
        compose_cfg, tmp_path, capsys):
    cfg = compose_cfg("budget=smoke")
    out = tmp_path / "a" / "run"
    final = run(cfg, out)
    meta = json.loads((out / "meta.json").read_text())
    assert (meta["schema"], meta["identity"]) == (SCHEMA, identity(plain(cfg))["identity"])
    # a threshold or a label changed after the run: skipped as the same run
    assert run(compose_cfg("budget=smoke", "domain.eval.threshold=0.5",
                           "domain.table.label=X"), out) == final
    assert "skipped" in capsys.readouterr().out
    # a copied folder is the same run where it lies now
    moved = tmp_path / "b" / "copy"
    shutil.copytree(out, moved)
    assert run(compose_cfg("budget=smoke", f"out_dir={moved}"), moved) == final
    assert "skipped" in capsys.readouterr().out
    with pytest.raises(ConfigError, match=r"trains with other values \(ppo.ent_coef: "
                                          r"0.01 -> 0.02\)"):
        run(compose_cfg("budget=smoke", "ppo.ent_coef=0.02"), moved)


@pytest.mark.parametrize("domain", ["gridworld", "predator_prey"])
def test_each_named_method_is_the_folder_its_runs_get(compose_cfg, domain):
    from runner.compose import compose_all
    cfgs = compose_all([f"domain={domain}", f"method={m}"] for m in METHODS)
    assert [c.method for c in cfgs] == METHODS
    # another budget than the tables' gets a folder of its own
    assert compose_cfg(f"domain={domain}", "method=exponential_w1",
                       "budget=long").method == "exponential_w1_long"


def test_every_table_row_is_a_named_method_and_the_plans_follow_the_spec():
    from analysis.layout import runs_of
    from analysis.plans import files
    assert {runs_of(m) for t in TABLES.values() for m, _ in t["rows"]} <= set(METHODS)
    for path, text in files().items():
        assert path.read_text() == text, f"{path}: run python -m analysis.plans"
    # a row run on some domains only: its seeds there, none elsewhere, and not swept by
    # the every-domain experiment
    from analysis.layout import seeds
    from analysis.plans import experiment_text, sweep_lines
    assert [seeds("sota", "hts_cr_scores_x5_best_score", d)
            for d in ("gridworld", "ant_maze")] == [3, 0]
    assert "method=hts_cr_scores_x5 domain=gridworld,point_maze seed=range(0,3) budget=quick" \
        in sweep_lines("sota")
    assert "hts_cr_scores_x5" not in experiment_text("sota")
    # the grid world at the paper's scale: every cell from its fifth seed to the 50th, HTS-CR
    # to its 10th search, seeds outermost; the sensitivity row left out
    from analysis.plans import paper_scale_text
    lines = paper_scale_text().splitlines()[3:]
    assert lines[0].startswith("seed=range(5,50) method=friction_sampling,exponential,")
    assert "friction_sampling_noise-random domain=gridworld budget=quick" in lines[0]
    assert lines[1:] == ["seed=range(5,10) method=hts_cr domain=gridworld budget=quick"]
