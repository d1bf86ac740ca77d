"""Teachers: progressions that sample ``c`` from a distribution they adapt to the agent.

Beyond the paper, the automatic-curriculum methods compared against today, on the same
mapping functions as every progression and, like them, one per worker:

- :class:`ALPGMM` (Portelas, Colas, Hofmann, Oudeyer 2019): absolute learning progress
  over a Gaussian mixture of (c, ALP), refitted every ``fit_every`` episodes.
- :class:`SPDL` (Klink, Abdulsamad, Belousov, D'Eramo, Peters, Pajarinen 2020/2021):
  self-paced learning of a Beta distribution over c, moved toward a target distribution
  near c = 1 under a KL trust region.

Both keep the progression interface: ``complexity(t)`` draws the next episode's c (and
remembers it), ``update(performance)`` tells the teacher how that episode went.
Performances arrive in the domain's units and are normalised to
``(p - initial) / (target - initial)``, clipped to [0, 1], so one default fits every
domain. The defaults are the original papers' (``conf/progression/alp_gmm.yaml`` and
``spdl.yaml`` cite them). ALP-GMM fits with scikit-learn's ``GaussianMixture``,
imported only when a fit happens; SPDL needs scipy only.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import optimize, special, stats

from curriculum._check import finite, positive
from curriculum.progression import Progression, register


class _HandsOut(Progression):
    """The progression interface over a teacher (:meth:`_teacher`): ``complexity``
    draws a c and remembers it for the running episode, ``update`` feeds that episode's
    performance back at that c."""

    _pending: float | None = None  # the c handed out for the running episode

    def _teacher(self) -> "Teacher":
        raise NotImplementedError

    def complexity(self, t: int = 0) -> float:
        self._check_t(t)
        self._pending = self._teacher().draw()
        if getattr(self._teacher(), "robust", False):   # robust PLR: was it a replay?
            self.__dict__.setdefault("_draws", []).append(bool(self._teacher().last_replayed))
        return self._pending

    def take_draws(self) -> list[bool]:
        """Whether each level handed out since the last call was a replay (PLR), in
        order; the list is emptied."""
        draws, self._draws = self.__dict__.get("_draws", []), []
        return draws

    def update(self, performance: float) -> None:
        if self._pending is None:
            raise ValueError("update() before complexity(): no c was handed out")
        c, self._pending = self._pending, None
        self._teacher().observe(c, performance)


class Teacher(_HandsOut):
    """What both teachers share: the normalisation, the pending c, the seed, and a
    ``summary()`` of their state, which a run logs beside ``curriculum.csv``."""

    SUMMARY_FIELDS: tuple = ()

    def __init__(self, initial_performance: float, target_performance: float, seed):
        self.initial_performance = finite("initial_performance", initial_performance)
        self.target_performance = finite("target_performance", target_performance)
        if self.target_performance <= self.initial_performance:
            raise ValueError(
                f"target_performance must be > initial_performance, got "
                f"{self.target_performance!r} <= {self.initial_performance!r}")
        self._rng = np.random.default_rng(seed)

    @classmethod
    def from_config(cls, cfg, n_workers, seeds, *, initial_performance, target_performance,
                    **run):
        """One teacher per worker, each with its own seed; with ``shared: true`` one
        teacher (the first worker's seed) that every worker draws from and feeds."""
        kwargs = {k: v for k, v in cfg.items() if k not in (*cls.META_KEYS, "shared")}
        build = lambda s: cls(initial_performance=initial_performance,  # noqa: E731
                              target_performance=target_performance, seed=s, **kwargs)
        if cfg.get("shared"):
            teacher = build(seeds[0])
            return [SharedTeacher(teacher) for _ in range(n_workers)]
        return [build(s) for s in seeds]

    def normalise(self, performance: float) -> float:
        p = finite("performance", performance)
        span = self.target_performance - self.initial_performance
        return min(max((p - self.initial_performance) / span, 0.0), 1.0)

    def draw(self) -> float:
        """The next c, in [0, 1]."""
        return float(min(max(self._sample(), 0.0), 1.0))

    def observe(self, c: float, performance: float) -> None:
        """An episode at ``c`` ended with ``performance`` (the domain's units)."""
        self._observe(float(c), self.normalise(performance))

    def _teacher(self) -> "Teacher":
        return self

    def _sample(self) -> float:
        raise NotImplementedError

    def _observe(self, c: float, p: float) -> None:
        raise NotImplementedError

    def summary(self) -> dict:
        """The teacher's state in a few numbers (``SUMMARY_FIELDS``)."""
        raise NotImplementedError

    def _base_state(self) -> dict:
        return {"rng": self._rng.bit_generator.state, "pending": self._pending}

    def _load_base(self, state: dict) -> None:
        self._rng.bit_generator.state = state["rng"]
        self._pending = state["pending"]


@register("alp_gmm")
class ALPGMM(Teacher):
    """ALP-GMM over c in [0, 1].

    Each finished episode's absolute learning progress is ``|p - p_near|``, ``p_near``
    the performance of the nearest c handed out before (0 until ``min_history`` episodes
    exist). After ``bootstrap`` uniform episodes, every ``fit_every`` episodes a GMM is
    fitted to the last ``fit_every`` (c, ALP) pairs for 2 .. ``k_max`` components, the
    lowest AIC kept. A draw is uniform with probability ``random_share``; otherwise a
    component is chosen in proportion to its mean ALP and c drawn from its marginal in c,
    clipped to [0, 1]."""

    def __init__(self, fit_every: int = 250, bootstrap: int = 250, k_max: int = 10,
                 random_share: float = 0.2, min_history: int = 5,
                 initial_performance: float = 0.0, target_performance: float = 1.0,
                 seed=None):
        super().__init__(initial_performance, target_performance, seed)
        for name, v, lo in (("fit_every", fit_every, 2), ("bootstrap", bootstrap, 0),
                            ("k_max", k_max, 2), ("min_history", min_history, 0)):
            if int(v) != v or v < lo:
                raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
        if not 0.0 <= random_share <= 1.0:
            raise ValueError(f"random_share must lie in [0, 1], got {random_share!r}")
        self.fit_every, self.bootstrap = int(fit_every), int(bootstrap)
        self.k_max, self.min_history = int(k_max), int(min_history)
        self.random_share = float(random_share)
        self.cs: list[float] = []
        self.perfs: list[float] = []
        self.alps: list[float] = []
        self.gmm: dict | None = None  # weights, means (k x 2), covariances (k x 2 x 2)
        self.fits = 0
        self._cbuf, self._cbuf_n = None, 0  # self.cs as an array (see _history)

    SUMMARY_FIELDS = ("episodes", "fits", "components", "weights", "mean_c", "sd_c", "mean_alp")

    def summary(self) -> dict:
        g = self.gmm or {}
        r = lambda xs: " ".join(f"{x:.3g}" for x in xs)  # noqa: E731
        return {"episodes": len(self.cs), "fits": self.fits,
                "components": len(g.get("weights", [])),
                "weights": r(g.get("weights", [])),
                "mean_c": r(m[0] for m in g.get("means", [])),
                "sd_c": r(math.sqrt(max(c[0][0], 0.0)) for c in g.get("covariances", [])),
                "mean_alp": r(m[1] for m in g.get("means", []))}

    def _sample(self) -> float:
        if self.gmm is None or self._rng.random() < self.random_share:
            return float(self._rng.uniform(0.0, 1.0))
        alp = np.maximum(np.asarray(self.gmm["means"])[:, 1], 0.0)
        k = (int(self._rng.integers(len(alp))) if alp.sum() <= 0
             else int(self._rng.choice(len(alp), p=alp / alp.sum())))
        mean = self.gmm["means"][k][0]
        sd = math.sqrt(max(self.gmm["covariances"][k][0][0], 0.0))
        return float(self._rng.normal(mean, sd))

    def _history(self) -> np.ndarray:
        """The c handed out so far as an array, kept and grown by doubling rather than
        rebuilt every episode (a grid-world worker sees some 18,000 episodes)."""
        n, buf, have = len(self.cs), self._cbuf, self._cbuf_n
        if buf is None or len(buf) < n:
            buf = np.empty(max(1024, 2 * n))
            have = 0
        buf[have:n] = self.cs[have:n]
        self._cbuf, self._cbuf_n = buf, n
        return buf[:n]

    def _observe(self, c: float, p: float) -> None:
        alp = 0.0
        if len(self.cs) > self.min_history:
            near = int(np.argmin(np.abs(self._history() - c)))
            alp = abs(p - self.perfs[near])
        self.cs.append(c)
        self.perfs.append(p)
        self.alps.append(alp)
        n = len(self.cs)
        if n >= self.bootstrap and n % self.fit_every == 0:
            self._fit()

    def _fit(self) -> None:
        # only when ALP-GMM fits; one BLAS thread: on small data the thread pool's
        # overhead dominates (measured: 5,000 episodes 100 s with it, 9 s without)
        from sklearn.mixture import GaussianMixture
        from threadpoolctl import threadpool_limits
        data = np.column_stack([self.cs[-self.fit_every:], self.alps[-self.fit_every:]])
        best, best_aic = None, math.inf
        with threadpool_limits(1):
            for k in range(2, self.k_max + 1):
                if k > len(data):
                    break
                seed = int(self._rng.integers(2**31 - 1))
                g = GaussianMixture(n_components=k, covariance_type="full",
                                    random_state=seed, reg_covar=1e-6).fit(data)
                aic = g.aic(data)
                if aic < best_aic:
                    best, best_aic = g, aic
        self.gmm = {"weights": best.weights_.tolist(), "means": best.means_.tolist(),
                    "covariances": best.covariances_.tolist()}
        self.fits += 1

    def state_dict(self) -> dict:
        return {**self._base_state(), "cs": list(self.cs), "perfs": list(self.perfs),
                "alps": list(self.alps), "gmm": self.gmm, "fits": self.fits}

    def load_state_dict(self, state: dict) -> None:
        self._load_base(state)
        self.cs, self.perfs = list(state["cs"]), list(state["perfs"])
        self.alps, self.gmm = list(state["alps"]), state["gmm"]
        self.fits = int(state["fits"])
        self._cbuf, self._cbuf_n = None, 0


class SharedTeacher(_HandsOut):
    """A worker's handle on a teacher shared by every worker of a run: it draws from the
    shared teacher and feeds it its own episodes, so the teacher learns from all of them.
    The workers must live in one process (``vec_env: dummy``), where they hold the same
    object; a checkpoint pickles them together, which keeps it one."""

    def __init__(self, teacher: Teacher):
        self.teacher = teacher
        self.SUMMARY_FIELDS = teacher.SUMMARY_FIELDS

    def _teacher(self) -> Teacher:
        return self.teacher

    def summary(self) -> dict:
        return self.teacher.summary()

    def record(self, level: float, score: float) -> None:
        """A score for the shared teacher (PLR's, ``curriculum.plr``)."""
        self.teacher.record(level, score)

    def state_dict(self) -> dict:
        return {"teacher": self.teacher.state_dict(), "pending": self._pending}

    def load_state_dict(self, state: dict) -> None:
        self.teacher.load_state_dict(state["teacher"])
        self._pending = state["pending"]


def beta_kl(a1: float, b1: float, a2: float, b2: float) -> float:
    """KL(Beta(a1, b1) || Beta(a2, b2)), in closed form."""
    return float(special.betaln(a2, b2) - special.betaln(a1, b1)
                 + (a1 - a2) * special.digamma(a1) + (b1 - b2) * special.digamma(b1)
                 + (a2 - a1 + b2 - b1) * special.digamma(a1 + b1))


def beta_std(a: float, b: float) -> float:
    """The standard deviation of Beta(a, b)."""
    return float(math.sqrt(a * b / ((a + b) ** 2 * (a + b + 1))))


@register("spdl")
class SPDL(Teacher):
    """Self-paced deep RL over c in [0, 1] with a Beta(a, b) context distribution.

    Starts at Beta(``init_a``, ``init_b``) (near c = 0) and every ``update_every``
    episodes solves, from the (c, p) pairs since the last update (importance-weighted
    against the distribution that drew them),

        max  mean_i [p_new(c_i) / p_old(c_i) * perf_i]  -  alpha * KL(p_new || target)
        s.t. KL(p_new || p_old) <= kl_bound,   a, b >= 1,   std(p_new) >= min_std,

    with SLSQP (``scipy.optimize``); the target is Beta(``target_a``, ``target_b``),
    narrow near c = 1. ``alpha`` is 0 while the mean performance of the last batch is
    below ``perf_threshold`` (normalised units), then ``zeta * mean perf / KL(p_old ||
    target)``: the KL term weighs ``zeta`` times the performance term. ``min_std`` (by
    default the target's own standard deviation) keeps the distribution from becoming
    narrower than the target, as the authors' point-mass settings bound each context
    dimension's deviation below by the target's: the importance-weighted mean of a
    small batch otherwise rewards shrinking onto the batch's own draws."""

    def __init__(self, update_every: int = 40, kl_bound: float = 0.05, zeta: float = 1.45,
                 perf_threshold: float = 0.5, init_a: float = 1.0, init_b: float = 10.0,
                 target_a: float = 50.0, target_b: float = 1.0, min_std=None,
                 initial_performance: float = 0.0, target_performance: float = 1.0,
                 seed=None):
        super().__init__(initial_performance, target_performance, seed)
        if int(update_every) != update_every or update_every < 2:
            raise ValueError(f"update_every must be an integer >= 2, got {update_every!r}")
        self.update_every = int(update_every)
        self.kl_bound = positive("kl_bound", kl_bound)
        self.zeta = finite("zeta", zeta)
        if self.zeta < 0:
            raise ValueError(f"zeta must be >= 0, got {zeta!r}")
        self.perf_threshold = finite("perf_threshold", perf_threshold)
        for name, v in (("init_a", init_a), ("init_b", init_b), ("target_a", target_a),
                        ("target_b", target_b)):
            if finite(name, v) < 1:
                raise ValueError(f"{name} must be >= 1, got {v!r}")
        self.a, self.b = float(init_a), float(init_b)
        self.target = (float(target_a), float(target_b))
        self.min_std = (beta_std(*self.target) if min_std is None
                        else positive("min_std", min_std))
        if self.min_std > beta_std(self.a, self.b):
            raise ValueError(f"min_std={min_std!r} is wider than the start "
                             f"Beta({init_a}, {init_b}) (std {beta_std(self.a, self.b):.4f})")
        self.batch: list[tuple[float, float]] = []
        self.updates = 0
        self.alpha = 0.0

    def _sample(self) -> float:
        return float(self._rng.beta(self.a, self.b))

    def _observe(self, c: float, p: float) -> None:
        self.batch.append((c, p))
        if len(self.batch) >= self.update_every:
            self._step()
            self.batch = []

    def _step(self) -> None:
        c = np.clip(np.array([x for x, _ in self.batch]), 1e-9, 1 - 1e-9)
        perf = np.array([y for _, y in self.batch])
        old = (self.a, self.b)
        log_old = stats.beta.logpdf(c, *old)
        ta, tb = self.target
        mean_perf = float(perf.mean())
        self.alpha = (0.0 if mean_perf < self.perf_threshold
                      else self.zeta * mean_perf / max(beta_kl(*old, ta, tb), 1e-12))

        def objective(x):
            a, b = np.exp(x)
            w = np.exp(stats.beta.logpdf(c, a, b) - log_old)
            return -(float(np.mean(w * perf)) - self.alpha * beta_kl(a, b, ta, tb))

        def trust(x):
            return self.kl_bound - beta_kl(*np.exp(x), *old)

        def wide(x):
            return beta_std(*np.exp(x)) - self.min_std

        x0 = np.log(old)
        res = optimize.minimize(objective, x0, method="SLSQP",
                                bounds=[(0.0, math.log(1e4))] * 2,
                                constraints=[{"type": "ineq", "fun": trust},
                                             {"type": "ineq", "fun": wide}],
                                options={"maxiter": 100, "ftol": 1e-9})
        if res.success and trust(res.x) >= -1e-6 and wide(res.x) >= -1e-9:
            self.a, self.b = (float(v) for v in np.exp(res.x))
        self.updates += 1

    @property
    def mean(self) -> float:
        return self.a / (self.a + self.b)

    SUMMARY_FIELDS = ("episodes", "updates", "a", "b", "mean", "alpha")

    def summary(self) -> dict:
        return {"episodes": self.updates * self.update_every + len(self.batch),
                "updates": self.updates, "a": round(self.a, 6), "b": round(self.b, 6),
                "mean": round(self.mean, 6), "alpha": round(self.alpha, 6)}

    def state_dict(self) -> dict:
        return {**self._base_state(), "a": self.a, "b": self.b, "batch": list(self.batch),
                "updates": self.updates, "alpha": self.alpha}

    def load_state_dict(self, state: dict) -> None:
        self._load_base(state)
        self.a, self.b = float(state["a"]), float(state["b"])
        self.batch = [tuple(x) for x in state["batch"]]
        self.updates, self.alpha = int(state["updates"]), float(state["alpha"])
