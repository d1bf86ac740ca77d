# Reverse Curriculum Generation (Florensa et al. 2017), SPEC §3: for domains whose
# start state can be set and reached by random actions (grid world, the three mazes).
name: rcg
# PPO rollouts between two RCG iterations: enough episodes that most starts get the
# min_rollouts they need (a domain may set rcg.rollouts_per_iteration)
rollouts_per_iteration: ${oc.select:domain.rcg.rollouts_per_iteration,5}
walk_length: 50             # T_B: random actions per walk in SampleNearby
max_walk_length: 800        # the "longer walk" fallback doubles T_B up to this
n_states: 10000             # M: states collected by SampleNearby
n_new: 200                  # N_new: new starts drawn from them
n_old: 100                  # N_old: starts replayed from the buffer
n_replay_seeds: 300         # seeds taken from the buffer when most starts were too hard
replay: progress            # progress (learning-progress ranking, the ant's) | plain
low: 0.1                    # good starts: low < R < high
high: 0.9
min_rollouts: 2             # episodes from a start before its R counts
dedup_tol: 0.05             # starts closer than this (cells) are the same in the buffer
