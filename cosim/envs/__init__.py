"""Learning environments over the co-simulation (Gymnasium, PettingZoo; the ``[rl]`` extra):
``SurveillanceEnv`` (one agent, the team's joint action) and ``SurveillanceParallelEnv`` (one
agent per UAV), both on ``core.SurveillanceCore``: the loop ``cosim run`` uses, stepped one
planner period at a time."""

from .core import EnvSettings, SurveillanceCore
from .gymnasium_env import SurveillanceEnv
from .pettingzoo_env import SurveillanceParallelEnv

__all__ = ["EnvSettings", "SurveillanceCore", "SurveillanceEnv", "SurveillanceParallelEnv"]
