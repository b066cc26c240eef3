"""One registry of planner names: ``make_planner(problem, terrain)`` builds the one a problem names."""

from __future__ import annotations

import dataclasses

from ..model.terrain import Terrain
from .base import Planner, PlanningProblem
from .mpc import BoundedPlanner, MpcPlanner
from .team import AssignPlanner, TeamPlanner
from .tracking import NearestPlanner, StandoffPlanner, VoronoiPlanner

#: The MPC's modes (``planner.mode``).
MPC_MODES = {"bounded": BoundedPlanner, "exact": MpcPlanner}


def _mpc(problem: PlanningProblem, terrain: Terrain) -> Planner:
    return MPC_MODES[problem.planner.mode](problem, terrain)


def _mpc_nolos(problem: PlanningProblem, terrain: Terrain) -> Planner:
    """The ablation: the same MPC planning with the camera cone only (its model assumes every
    line of sight clear), to isolate what the terrain's line of sight is worth."""
    planner = MPC_MODES[problem.planner.mode](dataclasses.replace(problem, line_of_sight=False), terrain)
    planner.name = "mpc-nolos"
    return planner


#: Planner factories by name, in the order the CLI and the docs list them.
REGISTRY = {"mpc": _mpc, "mpc-nolos": _mpc_nolos,
            **{p.name: p for p in (VoronoiPlanner, StandoffPlanner, NearestPlanner, AssignPlanner, TeamPlanner)}}
PLANNERS = tuple(REGISTRY)


def make_planner(problem: PlanningProblem, terrain: Terrain) -> Planner:
    """The planner ``problem.planner.name`` names (ValueError listing the choices if none)."""
    name = problem.planner.name
    if name not in REGISTRY:
        raise ValueError(f"planner {name!r} is not available (choose from {', '.join(PLANNERS)})")
    return REGISTRY[name](problem, terrain)
