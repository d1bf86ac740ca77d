"""Mapping functions ``Phi(c) -> task parameters``.

Each parameter moves linearly from its easiest value at ``c = 0`` to its hardest at
``c = 1`` (the paper's two mapping equations are this one line, docs/design.md); a two-valued
parameter switches at a threshold.
"""

from __future__ import annotations

import math
from collections.abc import Mapping as _AbcMapping

import numpy as np

from curriculum._check import finite


def _check_c(c) -> float:
    c = finite("c", c)
    if not 0.0 <= c <= 1.0:
        raise ValueError(f"c must lie in [0, 1], got {c!r}")
    return c


def _is_int(x) -> bool:
    return isinstance(x, (int, np.integer)) and not isinstance(x, bool)


class Interpolate:
    """``(1 - c) * easy + c * hard``.

    When both ends are integers the value is rounded half up (``floor(v + 0.5)``) and
    returned as ``int``, so each integer between the ends gets an equal share of ``c``
    except the two ends, which get half a share each. Ends may also be equal-length
    sequences, interpolated element by element (returned as a tuple).
    """

    def __init__(self, easy, hard):
        self._seq = isinstance(easy, (list, tuple)) or isinstance(hard, (list, tuple))
        e = np.atleast_1d(np.asarray(easy, dtype=float))
        h = np.atleast_1d(np.asarray(hard, dtype=float))
        if e.shape != h.shape or e.ndim != 1:
            raise ValueError(f"easy and hard must have the same length, got {easy!r}, {hard!r}")
        if not (np.isfinite(e).all() and np.isfinite(h).all()):
            raise ValueError(f"easy and hard must be finite, got {easy!r}, {hard!r}")
        flat = list(np.ravel(easy)) + list(np.ravel(hard))
        self.integer = all(_is_int(x) for x in flat)
        self.easy, self.hard = easy, hard
        self._pairs = list(zip(e.tolist(), h.tolist()))  # plain floats: fast per reset

    def __call__(self, c: float):
        c = _check_c(c)
        out = [(1.0 - c) * e + c * h for e, h in self._pairs]  # exact at both ends
        if self.integer:
            out = [int(math.floor(v + 0.5)) for v in out]
        return tuple(out) if self._seq else out[0]

    def __repr__(self):
        return f"Interpolate(easy={self.easy!r}, hard={self.hard!r})"


class Switch:
    """A two-valued parameter: ``easy`` while ``c <= at``, ``hard`` above."""

    def __init__(self, easy, hard, at: float):
        self.easy, self.hard = easy, hard
        self.at = _check_c(at)

    def __call__(self, c: float):
        return self.easy if _check_c(c) <= self.at else self.hard

    def __repr__(self):
        return f"Switch(easy={self.easy!r}, hard={self.hard!r}, at={self.at!r})"


class Mapping:
    """``Mapping({name: parameter})(c) -> {name: value}``."""

    def __init__(self, parameters: dict):
        if not parameters:
            raise ValueError("parameters must name at least one task parameter")
        for name, p in parameters.items():
            if not callable(p):
                raise ValueError(f"parameter {name!r} must be callable, got {p!r}")
        self.parameters = dict(parameters)

    def __call__(self, c: float) -> dict:
        c = _check_c(c)
        return {name: p(c) for name, p in self.parameters.items()}

    @classmethod
    def from_config(cls, spec: _AbcMapping) -> "Mapping":
        """Build from ``{name: {easy: .., hard: .., at: ..?}}`` (``at`` makes a Switch),
        the form the domain configs use (``conf/domain/*.yaml``)."""
        params = {}
        for name, p in spec.items():
            p = dict(p)
            unknown = set(p) - {"easy", "hard", "at"}
            if unknown or not {"easy", "hard"} <= set(p):
                raise ValueError(
                    f"mapping parameter {name!r} needs keys easy, hard (and optionally at); "
                    f"got {sorted(p)}"
                )
            easy, hard = _plain(p["easy"]), _plain(p["hard"])
            params[name] = Switch(easy, hard, p["at"]) if "at" in p else Interpolate(easy, hard)
        return cls(params)

    def __repr__(self):
        return f"Mapping({self.parameters!r})"


def _plain(x):
    """OmegaConf ListConfig -> list, leaving scalars alone."""
    if isinstance(x, (str, bytes)) or not hasattr(x, "__iter__"):
        return x
    return [_plain(v) for v in x]
