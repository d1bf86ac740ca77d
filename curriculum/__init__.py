"""The paper's curriculum framework: progression functions, mapping functions, noise on
the mapping, per-worker parameters and the gymnasium wrapper that ties them to an env.

Only numpy and scipy are needed here (scikit-learn's GaussianMixture when ALP-GMM
fits); nothing in this package imports SB3 or torch.
"""

from curriculum.mapping import Interpolate, Mapping, Switch
from curriculum.noise import make_noise
from curriculum.progression import (Constant, Exponential, Friction, Linear, Progression,
                                   Uniform)
from curriculum.teachers import ALPGMM, SPDL  # registers alp_gmm and spdl

__all__ = [
    "ALPGMM",
    "SPDL",
    "Constant",
    "Exponential",
    "Friction",
    "Interpolate",
    "Linear",
    "Mapping",
    "Progression",
    "Switch",
    "Uniform",
    "make_noise",
]
