"""The paper's planner OS inside the MPC loop, in two modes.

Layers, each importing only the ones before it: ``tuning`` (the search's settings), the
vehicles' hypotheses (``hypotheses``) and the per-node QoS tables (``qos_table``), the
compiled checks of (3) and (4) (``constraints``), the upper bounds of (7) (``bounds``),
one UAV's tree (``tree``), the joint branch and bound (``search``), and the modes on top:
best response over beams (``best_response``), the exact mode (``exact``) and the bounded
mode (``bounded``).
"""

from .bounded import BoundedPlanner
from .exact import MpcPlanner
from .tuning import DEFAULT_TUNING, MpcTuning

__all__ = ["BoundedPlanner", "DEFAULT_TUNING", "MpcPlanner", "MpcTuning"]
