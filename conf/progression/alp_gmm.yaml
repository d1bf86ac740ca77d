# ALP-GMM (Portelas, Colas, Hofmann, Oudeyer 2019, "Teacher algorithms for curriculum
# learning of Deep RL in continuously parameterized environments"), one teacher per
# worker with its own seed (curriculum.teachers.ALPGMM; docs/design.md, "Teachers").
# Each value is the library's default (a test keeps them equal) and the original's:
name: alp_gmm
label: alp_gmm
title: ALP-GMM
shared: true          # one teacher fed by every worker's episodes (vec_env: dummy); false:
                      # one per worker. The choice: docs/design.md, "Teachers"
fit_every: 250        # episodes between two GMM fits, on the last fit_every (c, ALP) pairs
bootstrap: 250        # uniform episodes before the first fit (the original: fit_every)
k_max: 10             # components tried: 2 .. k_max, the lowest AIC kept (the original's 2-10)
random_share: 0.2     # share of uniform draws (the original's 20%)
min_history: 5        # ALP is 0 until this many earlier episodes exist (the original's 5)
