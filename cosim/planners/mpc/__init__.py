"""The paper's OS planner as MPC: per-UAV trees (``tree``), the joint branch and bound
(``search``), compiled kernels (``kernels``) and the planner itself (``planner``)."""

from .bounded import BoundedPlanner
from .planner import DEEPEN_FROM, MpcPlanner

__all__ = ["BoundedPlanner", "DEEPEN_FROM", "MpcPlanner"]
