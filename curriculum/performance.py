"""Performance functions of one finished episode (paper §5.2)."""

from __future__ import annotations

from dataclasses import dataclass

from curriculum._check import one_of


@dataclass(frozen=True)
class Episode:
    """What a worker saw of one finished episode."""

    ret: float
    length: int
    success: bool = False


def episode_return(ep: Episode) -> float:
    """The cumulative return (the MuJoCo mazes)."""
    return float(ep.ret)


def clipped_return(ep: Episode) -> float:
    """The return clipped below at 0 (the grid world)."""
    return max(0.0, float(ep.ret))


def episode_length(ep: Episode) -> float:
    """The episode's duration (predator-prey: survival time)."""
    return float(ep.length)


def success(ep: Episode) -> float:
    """1 for a success, else 0 (HFO: a goal)."""
    return 1.0 if ep.success else 0.0


PERFORMANCE = {
    "return": episode_return,
    "clipped_return": clipped_return,
    "length": episode_length,
    "success": success,
}


def get_performance(name: str):
    return PERFORMANCE[one_of("performance", name, PERFORMANCE)]
