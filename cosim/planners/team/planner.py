"""The team planner (``team``): the team layer decides which UAV watches which vehicle, the
MPC's bounded mode plans each period's trajectories toward it.

Beyond the paper.  With many vehicles the paper's objective (7) gives a short horizon no
reason to fly anywhere far: its worst-vehicle term is -c for every plan once some vehicle
is out of every reach, and the pairwise term rewards only vehicles within the horizon's
flight.  The team layer (``assignment``: an assignment on reach times and ages, scipy's
Hungarian method) gives every UAV a vehicle to watch, and the fast layer maximises

    (7) - pull * c / Delta1 * sum_i sum_r w_r e_ir

where e_ir is the horizontal distance from UAV i at the end of the horizon to the end
point of hypothesis r of its assigned vehicle, beyond the camera footprint there [m] (the
terminal term's e, ``model.objective``, with the owner given by the assignment instead of
the nearest UAV, and not averaged over the vehicles), w_r the hypothesis weights
normalised per vehicle.  e / Delta1 is the least time [s] before the vehicle can be seen
by its UAV; with pull = 1 each such second costs c, a second of the coverage term at -c.
A UAV over its vehicle pays nothing, and (7) alone decides how it watches it.  The term
replaces the terminal term (``objective.terminal`` is not read).  The exact stage of the
bounded mode is not run (its terminal owners would be the nearest UAVs); best response,
its bound and its gap are those of the extended objective.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ...model.terrain import Terrain
from ..base import Observation, PlanningProblem, PlanResult
from ..mpc.bounded import BoundedPlanner
from ..mpc.hypotheses import Targets
from ..mpc.tuning import DEFAULT_TUNING, MpcTuning
from .assignment import Assigner


def pull_weights(pairing: tuple, observation: Observation, targets: Targets, scale: float) -> np.ndarray:
    """(K, H): ``scale`` times each hypothesis' weight normalised over its vehicle, in the row
    of the UAV the vehicle is assigned to (``pairing``: a vehicle id per UAV), 0 elsewhere."""
    K = len(observation.uavs.x)
    out = np.zeros((K, targets.count))
    ids = {p.id: j for j, p in enumerate(observation.predictions)}
    bounds = np.append(targets.starts, targets.count)
    for i, vid in enumerate(pairing):
        if vid is None:
            continue
        j = ids[vid]
        block = slice(bounds[j], bounds[j + 1])
        total = targets.weights[block].sum()
        if total > 0:
            out[i, block] = scale * targets.weights[block] / total
    return out


class TeamPlanner(BoundedPlanner):
    """The team layer's assignment of vehicles to UAVs over the MPC's bounded mode, with a pull
    toward each UAV's vehicle; the module docstring has the objective."""

    name = "team"

    def __init__(self, problem: PlanningProblem, terrain: Terrain, tuning: MpcTuning = DEFAULT_TUNING) -> None:
        problem = dataclasses.replace(problem, objective=dataclasses.replace(problem.objective, terminal=0.0))
        super().__init__(problem, terrain, tuning)
        self.exact_possible = False
        self.assigner = Assigner(problem.team, problem.cone_angle, problem.limits.v_max, problem.constraints.z_max)
        self._pairing: tuple = ()

    def targets_of(self, observation: Observation) -> Targets:
        self._pairing = self.assigner.decide(observation)
        targets = Targets.from_observation(observation)
        scale = self.problem.team.pull * self.problem.objective.c / self.problem.limits.v_max
        owned = pull_weights(self._pairing, observation, targets, scale)
        return dataclasses.replace(targets, owned=owned).with_closest(self.terrain, self.problem.constraints)

    def plan(self, observation: Observation) -> PlanResult:
        return dataclasses.replace(super().plan(observation), assignment=self._pairing)
