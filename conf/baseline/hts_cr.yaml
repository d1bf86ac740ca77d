# HTS-CR (Foglino et al. 2019); docs/design.md, "HTS-CR". A curriculum is a sequence of
# source tasks Phi(c) followed by the target Phi(1). Each score trains a fresh PPO
# through the curriculum, source_fraction * T env steps per source task and then
# target_fraction * T on the target (T = total_steps, one run of the other methods),
# and takes the final target evaluation, the mean over runs_per_evaluation runs (seeds
# shared across curricula). Ties (short scores tie often) are broken by the mean
# performance of the scores' training episodes on the target, then by the order of
# scoring (pairs in enumeration order, shorter curricula first).
#
# Everything HTS-CR spends stays within budget_multiplier * T = 10 T (the paper: "trained
# 10 times the amount compared to the other algorithms"): the search, and the final run
# of the best curriculum (final/ in the run's folder), which spends T in all, its sources
# included, evaluated from step 0 like every other method. The tables give two rows: the
# best score (what HTS-CR reports of itself) and the final run's performance.
#
# The split: a score of a length-L curriculum costs 5 (L s + g) T with s = 1.25%,
# g = 4.5%: 0.35 T for a pair, 0.4125 T for length 3, 0.475 T for length 4. The final
# run takes 1 T, the 12 pairs 4.2 T (the head/tail selection then runs), and the 4.8 T
# left pay for the 8 first curricula of length 3 (3.3 T) and 2-3 of length 4, once PPO's
# whole rollouts are counted, on every domain's default config:
#   python -m runner.hts_cr_plan domain=<domain> [budget=<budget>]
# prints "hts_cr plan: pairs=12/12 len3=8/24 len4=3/24 ..." on every domain but the
# point maze, where rounding each phase up to whole rollouts costs more of T: 2 of
# length 4 (len4=2/24).
name: hts_cr
title: HTS-CR                # display only: the row's name in tables and figures
sources: [0.0, 0.25, 0.5, 0.75]
max_length: 4
runs_per_evaluation: 5
budget_multiplier: 10
source_fraction: 0.0125
target_fraction: 0.045
final_phases: scored         # the final run's phases, as a score's, scaled to T: each of L
                             # sources s / (L s + g) of T, the target g / (L s + g) (a pair:
                             # 17.9% a source, 64.3% the target); fixed: each source s T,
                             # the target the rest (the runs before it)
score_scale: 1               # every score's phases (and the search's budget) times this:
                             # 5 reads the paper's "10 times" as per run of a score
                             # (s = 6.25%, g = 22.5%: conf/method/hts_cr_scores_x5.yaml)
