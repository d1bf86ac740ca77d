# Slurm through submitit: python train.py -m hydra/launcher=slurm hydra.launcher.partition=<p> ...
# Each job is one run; runs resume from their checkpoints, so a timed-out job can be
# relaunched with the same command.
defaults:
  - submitit_slurm

partition: null          # your cluster's partition
timeout_min: 720
cpus_per_task: 2
mem_gb: 8
tasks_per_node: 1
nodes: 1
array_parallelism: 64
