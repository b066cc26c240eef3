"""Planners: a ``PlanningProblem`` and a ``Terrain`` in, a ``PlanResult`` per period out.

``base`` (problem, observation, result, protocol), ``registry`` (planner names: built-in,
plugins by entry point or ``module:Class``),
``mpc`` (the paper's OS planner: per-UAV trees, joint branch and bound, compiled
kernels), ``tracking`` (Voronoi, standoff and nearest tracking behind one safety
filter), ``team`` (the team layer's assignment, the ``assign`` rule and the ``team`` planner).  Never SUMO or Rerun.
"""

from .base import Observation, Planner, PlannerError, PlannerSettings, PlanningProblem, PlanResult, SearchCounters
from .registry import MPC_MODES, PLANNERS, REGISTRY, PlannerNotFound, PluginFailure, make_planner, resolve

__all__ = ["Observation", "Planner", "PlannerError", "PlannerSettings", "PlanningProblem", "PlanResult",
           "SearchCounters", "MPC_MODES", "PLANNERS", "REGISTRY", "PlannerNotFound", "PluginFailure", "make_planner",
           "resolve"]
