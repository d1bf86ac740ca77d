# Slurm through submitit: python train.py -m hydra/launcher=slurm hydra.launcher.partition=<p> ...
# Each job is one run; runs resume from their checkpoints, so a timed-out job can be
# relaunched with the same command. A run uses one core (torch_threads: 1) plus its
# workers; on a small node, hydra.launcher.cpus_per_task=1 hydra.launcher.mem_gb=1 packs
# more runs side by side (make slurm-check does so on 2 cores).
defaults:
  - submitit_slurm

partition: null          # your cluster's partition
timeout_min: 720
cpus_per_task: 2
mem_gb: 8
tasks_per_node: 1
nodes: 1
array_parallelism: 64
