"""Planners behind one protocol: ``result = planner.plan(observation)``.

A planner sees an ``Observation`` (time, UAV team state, what is known of the
vehicles) and returns a ``PlanResult`` whose ``first`` input the loop applies for
one period h (MPC2).  Planners never import SUMO or Rerun.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from ..predict import VehiclePrediction
from ..scenario import Scenario
from ..terrain import Terrain
from ..uav import Control, UavState


@dataclass(frozen=True, eq=False)
class Observation:
    """Input of a planner at ``time`` [s]: the UAV team state and the known vehicles' predictions.

    ``sample_times`` (S,) [s after ``time``] and ``sample_weights`` (S,) [s] are the
    objective's samples; each prediction's ``positions`` has S + 1 samples, index 0
    being the estimated position now.
    """

    time: float
    uavs: UavState
    predictions: tuple[VehiclePrediction, ...]
    sample_times: np.ndarray
    sample_weights: np.ndarray

    def vehicle_positions(self) -> np.ndarray:
        """(L, 3) estimated current positions [m] (weighted mean over hypotheses)."""
        if not self.predictions:
            return np.zeros((0, 3))
        return np.array([(p.weights[:, None] * p.positions[:, 0]).sum(axis=0) for p in self.predictions])


@dataclass(frozen=True)
class SearchCounters:
    """Work done by one plan: nodes expanded, branches pruned per constraint (2), (3), (4)
    and by the objective bound, wall time [s]."""

    expanded: int = 0
    pruned_altitude: int = 0
    pruned_separation: int = 0
    pruned_terrain: int = 0
    pruned_bound: int = 0
    wall_time: float = 0.0


@dataclass(frozen=True, eq=False)
class PlanResult:
    """A plan: the input sequence per UAV (K, N), the predicted states (K, N+1), value.

    ``objective`` and ``terms`` (min-coverage term, beta-weighted sum term, gamma-weighted
    energy) are NaN for planners that do not evaluate objective (7).  ``gap`` bounds how
    far ``objective`` may be below the optimum (0: exact).
    """

    sequence: Control
    predicted: UavState
    objective: float = float("nan")
    terms: tuple[float, float, float] = (float("nan"), float("nan"), float("nan"))
    counters: SearchCounters = field(default_factory=SearchCounters)
    gap: float = 0.0

    @property
    def first(self) -> Control:
        """The input applied now (MPC2), one per UAV."""
        return self.sequence[:, 0]


class Planner(Protocol):
    name: str

    def plan(self, observation: Observation) -> PlanResult: ...


class PlannerError(RuntimeError):
    """A planner was handed a state that breaks a constraint (a bug upstream)."""


def make_planner(scenario: Scenario, terrain: Terrain) -> Planner:
    """The planner a scenario names."""
    from .mpc import MpcPlanner
    from .nearest import NearestPlanner
    from .standoff import StandoffPlanner
    from .voronoi import VoronoiPlanner

    planners = {p.name: p for p in (MpcPlanner, VoronoiPlanner, StandoffPlanner, NearestPlanner)}
    name = scenario.planner.name
    if name not in planners:
        raise ValueError(f"planner {name!r} is not available (choose from {', '.join(planners)})")
    return planners[name](scenario, terrain)
