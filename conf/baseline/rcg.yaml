# Reverse Curriculum Generation (Florensa et al. 2017), docs/design.md: for domains whose
# start state can be set and reached by random actions (grid world, the three mazes).
name: rcg
title: Reverse curriculum    # display only: the row's name in tables and figures
# Iterations sized from the budget (runner.rcg.iteration_plan; python scripts/rcg_walks.py
# prints the arithmetic per maze): PPO rollouts per iteration so that `iterations` fit in
# total_steps, and N_new + N_old cut (2:1) where needed so that, with every episode at
# the domain's cap (domain.rcg.episode_length), a measured start expects min_rollouts
# episodes with probability >= min_share.
iterations: 20
min_share: 0.5
walk_length: 50             # T_B: random decisions per walk in SampleNearby
walk_action_repeat: ${oc.select:domain.rcg.walk_action_repeat,1}  # env steps per decision
max_walk_length: 800        # the "longer walk" fallback doubles T_B up to this
n_states: 10000             # M: states collected by SampleNearby
n_new: 200                  # N_new: new starts drawn from them (at most; see above)
n_old: 100                  # N_old: starts replayed from the buffer (at most)
n_replay_seeds: 300         # seeds taken from the buffer when most starts were too hard
replay: progress            # progress (learning-progress ranking, the ant's) | plain
replay_keep_low: 0.02       # the progress buffer keeps starts with keep_low <= R <= keep_high
replay_keep_high: 0.98
replay_alpha: 0.3           # its learning-progress score: Q <- alpha (R_new - R_old) + (1 - alpha) Q
low: 0.1                    # good starts: low < R < high
high: 0.9
min_rollouts: 2             # episodes from a start before its R counts
dedup_tol: 0.05             # starts closer than this (cells) are the same in the buffer
