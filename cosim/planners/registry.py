"""One registry of planner names: ``make_planner(problem, terrain)`` builds the one a problem names."""

from __future__ import annotations

from ..model.terrain import Terrain
from .base import Planner, PlanningProblem
from .mpc import MpcPlanner
from .tracking import NearestPlanner, StandoffPlanner, VoronoiPlanner

#: Planner classes by name, in the order the CLI and the docs list them.
REGISTRY = {p.name: p for p in (MpcPlanner, VoronoiPlanner, StandoffPlanner, NearestPlanner)}
PLANNERS = tuple(REGISTRY)


def make_planner(problem: PlanningProblem, terrain: Terrain) -> Planner:
    """The planner ``problem.planner.name`` names (ValueError listing the choices if none)."""
    name = problem.planner.name
    if name not in REGISTRY:
        raise ValueError(f"planner {name!r} is not available (choose from {', '.join(PLANNERS)})")
    return REGISTRY[name](problem, terrain)
