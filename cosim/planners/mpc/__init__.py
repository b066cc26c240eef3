"""The paper's OS planner as MPC: per-UAV trees (``tree``), the joint branch and bound
(``search``), compiled kernels (``kernels``) and the planner itself (``planner``)."""

from .bounded import BoundedPlanner
from .planner import MpcPlanner
from .tuning import DEFAULT_TUNING, MpcTuning

__all__ = ["BoundedPlanner", "DEFAULT_TUNING", "MpcPlanner", "MpcTuning"]
