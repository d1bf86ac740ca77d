# python train.py domain=<name> progression=<name> [baseline=...] [noise=...] [budget=...]
defaults:
  - domain: gridworld
  - progression: friction
  - baseline: none
  - noise: none
  - budget: quick
  - ppo: ppo
  - _self_
  - method: custom              # or a named method of the tables (conf/method/): after
                                # _self_, so that one may set workers

schema: 2                       # the config's schema (runner.identity: older runs migrate)
seed: 0
workers: ${domain.workers}      # parallel workers, each with its own progression
vec_env: dummy                  # dummy | subproc (subproc is the design; dummy is faster on 2 cores)
total_steps: ${domain.budgets[${budget.name}]}   # env steps over all workers
eval_every: ${budget.eval_every}                 # env steps between evaluations (null: total/evals)
eval_episodes: ${oc.select:budget.eval_episodes,${domain.eval.episodes}}
checkpoint_every: null          # env steps between checkpoints (null: at every evaluation)
eval_from: null                 # the first evaluation's step (null: step 0); HTS-CR's scores
                                # evaluate once, at their end
progress_bar: true
torch_threads: 1                # small MLPs: one thread per run is faster, and runs side by side scale
torch_mkldnn: true              # oneDNN's CPU kernels (false: ATen's own, which predator-prey's CNN
                                # then computes alike wherever the MLPs do; docs/design.md, "Platform")
replace: false                  # a run folder holding another config: stop (false), or move it
                                # aside to <folder>.replaced-<time> and train afresh (true)
# the run's folder name, derived from what it trains (a named method's is its name; a
# budget's folder_suffix joins it): reporting, not identity
method: ${method:${progression.label},${oc.select:baseline.label,${baseline.name}},${noise.kind},${workers},${domain.workers},${budget.folder_suffix}}
out_dir: outputs/${domain.name}/${method}/seed=${seed}   # on the command line, a folder name
                                # with "=" in it needs quoting: 'out_dir="outputs/x/seed=7"'

hydra:
  run:
    dir: ${out_dir}
  sweep:
    dir: outputs
    subdir: ${domain.name}/${method}/seed=${seed}
  job:
    chdir: false
