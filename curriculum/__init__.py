"""The paper's curriculum framework: progression functions, mapping functions, noise on
the mapping, per-worker parameters, the teachers, and the gymnasium wrapper that ties
them to an env; every public name is here at the root.

Only numpy and scipy are needed (scikit-learn's GaussianMixture when ALP-GMM fits);
nothing in this package imports SB3 or torch. The wrapper (``CurriculumWrapper``,
``TaskSource``) needs gymnasium, and is loaded when first asked for.
"""

from curriculum.mapping import Interpolate, Mapping, Switch
from curriculum.noise import NOISE_KINDS, Noise, make_noise
from curriculum.parallel import (area_above_diagonal, default_ratio, exponential_slopes,
                                 friction_intervals)
from curriculum.performance import PERFORMANCE, Episode, get_performance
from curriculum.progression import (FORMULATIONS, Constant, Exponential, Friction, Linear,
                                    Progression, Schedule, Uniform, make_progression,
                                    register)
from curriculum.teachers import ALPGMM, SPDL, SharedTeacher, Teacher  # registers alp_gmm, spdl
from curriculum.plr import PLR  # registers plr (after the teachers it builds on)

from curriculum.vector import env_fns, worker_progressions, worker_seeds

_LAZY = {"CurriculumWrapper": "curriculum.wrapper", "TaskSource": "curriculum.wrapper"}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'curriculum' has no attribute {name!r}")


__all__ = [
    "ALPGMM", "PLR", "SPDL", "Constant", "CurriculumWrapper", "Episode", "Exponential",
    "FORMULATIONS", "Friction", "Interpolate", "Linear", "Mapping", "NOISE_KINDS", "Noise",
    "PERFORMANCE", "Progression", "Schedule", "SharedTeacher", "Switch", "TaskSource",
    "Teacher", "Uniform", "area_above_diagonal", "default_ratio", "env_fns",
    "exponential_slopes", "friction_intervals", "get_performance", "make_noise",
    "make_progression", "register", "worker_progressions", "worker_seeds",
]
