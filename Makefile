# progression-curriculum: every target installs what it needs first.
PY      := .venv/bin/python
STAMP   := .venv/.installed
export MUJOCO_GL ?= disable

.PHONY: help install run test test-full bench tables figures archive inflight restore plans traces budgets seed-plan status slurm-check clean
# unset: outputs/ and its archive results/runs/ (a run in both counts once), or the
# committed aggregate results/runs.csv where neither is there; or folders / a runs.csv
RUNS    ?=
# every archived run's traces (the shell's glob: after `make archive` has copied the new runs)
TRACES   = $(PY) -m analysis.traces results/runs/*/*/seed=* --out results/traces.csv \
           && $(PY) -m analysis.hts_cr_report results/runs/*/hts_cr*/seed=* --out results/hts_cr \
           && $(PY) -m analysis.teacher_report $(addprefix results/runs/*/,$(addsuffix /seed=*,$(QUARTERED))) \
              --out results/teachers.csv
# the methods whose training episodes analysis.teacher_report follows quarter by quarter (friction beside the teachers)
QUARTERED := friction_sampling uniform alp_gmm spdl plr plr_shared
# the domains whose budget calibrations results/calibration/ holds (make budgets)
CALIBRATED := gridworld point_maze directional_point_maze ant_maze hfo predator_prey
# the sweep plans `make status` reports on, the comparison first
PLANS   := results/plans/table_sota.txt $(filter-out results/plans/table_sota.txt,$(sort $(wildcard results/plans/*.txt)))

help:  ## list the targets
	@grep -E '^[a-z-]+:.*##' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "  make %-10s %s\n", $$1, $$2}'

install: $(STAMP)  ## create .venv and install the project (editable) with its test extras

$(STAMP): pyproject.toml constraints.txt
	@echo "installing the project and its test extras into .venv (torch, MuJoCo, SB3: a few minutes)"
	test -x $(PY) || python3.11 -m venv .venv || python3 -m venv .venv
	$(PY) -m pip install -qq --upgrade pip
	$(PY) -m pip install -qq -c constraints.txt -e '.[test]'
	touch $(STAMP)

run: $(STAMP)  ## install if needed, then run the default experiment
	$(PY) train.py
	@echo "the run: outputs/gridworld/friction_sampling/seed=0 (eval.csv, curriculum.csv, meta.json);"
	@echo "  its curves: .venv/bin/python -m analysis.plot_run outputs/gridworld/friction_sampling/seed=0"

test: $(STAMP)  ## the fast test suite
	$(PY) -m pytest -q

test-full: $(STAMP)  ## every test, the slow ones included
	$(PY) -m pytest -q -m "slow or not slow"

bench: $(STAMP)  ## benchmarks that print figures (env throughput; PPO with vs without the wrapper; evaluation batched vs not, ~25 min)
	$(PY) scripts/bench_envs.py
	$(PY) scripts/bench_ppo.py
	$(PY) scripts/bench_eval.py

tables: $(STAMP)  ## the paper's tables, the aggregate and the ablation claims (and results/runs.csv) from outputs/ and results/runs/ (or RUNS=...)
	$(PY) -m analysis.tables $(if $(RUNS),--runs $(RUNS)) --out results

figures: $(STAMP)  ## learning curves from the same runs as tables, Figures 2 and 5, and predator-prey's seeds by group (from the archive)
	$(PY) -m analysis.figures $(if $(RUNS),--runs $(RUNS)) --out results/figures
	$(PY) -m analysis.seed_groups results/runs/predator_prey/friction_sampling results/runs/predator_prey/exponential \
	  --split 5 --out results/figures/predator_prey_seeds.png > /dev/null

archive: $(STAMP)  ## copy finished runs' small files (and unfinished HTS-CR searches) to results/runs/, then make traces
	$(PY) -m analysis.archive
	$(TRACES)

inflight: $(STAMP)  ## before a machine goes: unfinished runs' latest checkpoints (outputs/, calibration/) into results/inflight/ (commit it)
	$(PY) -m analysis.archive --inflight

restore: $(STAMP)  ## on a fresh machine: bring results/runs/ back into outputs/ and results/inflight/ to its trees, so sweeps skip, continue and resume
	$(PY) -m analysis.archive --restore

traces: $(STAMP)  ## every archived run's peak, end, c and performance by quarter, target episodes and wall time (results/traces.csv); HTS-CR's scores, final runs and phases (results/hts_cr_*.csv); the teachers' quarters (results/teachers.csv)
	$(TRACES)

plans: $(STAMP)  ## each table's sweeps (results/plans/, conf/experiment/table_*.yaml) from its spec in analysis/layout.py
	$(PY) -m analysis.plans

seed-plan: $(STAMP)  ## the seeds to add where a claim's verdict can still change, within a cap (results/plans/seeds.txt)
	$(PY) -m analysis.seed_plan $(if $(RUNS),--runs $(RUNS))

budgets: $(STAMP)  ## each domain's archived budget calibration, reported by the rule, into results/calibration/budgets.txt
	for d in $(CALIBRATED); do $(PY) -m analysis.calibrate_budget results/calibration/$$d --any-code || exit 1; done > results/calibration/budgets.txt

status: $(STAMP)  ## where each sweep of results/plans/ stands (done, started, to do, core-hours left), into results/sweep_status.md
	$(PY) -m analysis.status --plan $(PLANS) --out results/sweep_status.md

slurm-check: $(STAMP)  ## a one-node Slurm here (root; apt), a 4-run sweep through it, checked (not in make test)
	PY=$(PY) scripts/slurm_check.sh

clean:  ## remove the virtual environment and caches
	rm -rf .venv .pytest_cache .hypothesis
