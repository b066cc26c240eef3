"""Planners: a ``PlanningProblem`` and a ``Terrain`` in, a ``PlanResult`` per period out.

``base`` (problem, observation, result, protocol), ``registry`` (planner names),
``mpc`` (the paper's OS planner: per-UAV trees, joint branch and bound, compiled
kernels), ``tracking`` (Voronoi, standoff and nearest tracking behind one safety
filter).  Never SUMO or Rerun.
"""

from .base import Observation, Planner, PlannerError, PlannerSettings, PlanningProblem, PlanResult, SearchCounters
from .registry import MPC_MODES, PLANNERS, REGISTRY, make_planner

__all__ = ["Observation", "Planner", "PlannerError", "PlannerSettings", "PlanningProblem", "PlanResult",
           "SearchCounters", "MPC_MODES", "PLANNERS", "REGISTRY", "make_planner"]
