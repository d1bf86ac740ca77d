#!/bin/bash
# HTS-CR's final runs at the new phases, cheapest first (issue 59, item 1)
cd /work/main
L="hydra/launcher=joblib hydra.launcher.n_jobs=2 progress_bar=false budget=quick"
.venv/bin/python train.py -m method=hts_cr domain=point_maze,directional_point_maze seed='range(0,5)' $L
.venv/bin/python train.py -m method=hts_cr domain=hfo seed='range(0,5)' $L
.venv/bin/python train.py -m method=hts_cr domain=predator_prey seed='range(0,3)' $L
.venv/bin/python train.py -m method=hts_cr domain=ant_maze seed='range(0,3)' $L
