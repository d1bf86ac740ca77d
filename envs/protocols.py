"""What an environment offers, as ``typing.Protocol``\\ s: the runner and the baselines
ask for a capability, never for a domain by name.

- :class:`TaskEnv`: every domain. ``set_task(params)`` sets the task of the next
  episodes (the keys a mapping produces; unknown keys or values out of range raise
  ValueError naming them). This is all the curriculum wrapper needs.
- :class:`StartStateEnv`: a task env whose start state can be set and reached by random
  actions, what Reverse Curriculum Generation needs (the grid world and the mazes; not
  predator-prey or HFO, whose opponents move).

Both are ``runtime_checkable``: ``isinstance(env.unwrapped, StartStateEnv)``.
"""

from __future__ import annotations

from typing import Hashable, Protocol, runtime_checkable


@runtime_checkable
class TaskEnv(Protocol):
    def set_task(self, params: dict) -> None:
        """The task of the episodes from the next reset on."""


@runtime_checkable
class StartStateEnv(TaskEnv, Protocol):
    start_key: str          # the task parameter that sets the start state itself
    d_max: float            # the target start's distance to the goal, in state_distance's units
    state_scale: float      # the states' length unit (a maze cell's size; 1 on a grid)

    def agent_state(self) -> Hashable:
        """The agent's state now (a tuple)."""

    def goal_state(self) -> Hashable:
        """The state an episode succeeds in."""

    def place(self, state) -> None:
        """Put the agent in ``state``, mid-episode, at rest."""

    def valid_start(self, state) -> bool:
        """Whether an episode may start in ``state``."""

    def state_distance(self, state) -> float:
        """``state``'s distance to the goal along the maze."""
