"""The team planner (``team``): the team layer decides which UAV watches which vehicle, the
MPC's bounded mode plans each period's trajectories toward it.

Beyond the paper.  With many vehicles the paper's objective (7) gives a short horizon no
reason to fly anywhere far: its worst-vehicle term is -c for every plan once some vehicle
is out of every reach, and the pairwise term rewards only vehicles within the horizon's
flight.  The team layer (``assignment``: an assignment on reach times and ages, scipy's
Hungarian method) gives every UAV a vehicle to watch, and the fast layer maximises

    (7) + eta c sum_j a_j A_j - pull (c + gamma Delta1) sum_i sum_r w_r t_ir
        - climb (c + gamma Delta3) / Delta3 sum_i (Zmax - z_i)

- the age-of-information term (``model.objective``; eta = the key team.age): a_j the vehicle's
  age (``planners.ages``), A_j the time over the horizon some UAV sees it.  Among the
  vehicles within reach it tells the plan which one has waited;
- the pull: t_ir [s] the time UAV i needs from its state at the end of the horizon to bring
  the end point of hypothesis r of its assigned vehicle into its camera footprint
  (``bounds.terminal.turn_cost``: e_ir / Delta1, e_ir the horizontal distance beyond the
  footprint, the terminal term's e with the owner given by the assignment and not averaged
  over the vehicles, plus the turn: the quicker of turning on the spot and on the tightest
  circle), w_r the hypothesis weights normalised per vehicle; with pull = 1 each such second
  costs c, a second of the coverage term at -c, plus gamma Delta1, the effort of the second
  of flight at Delta1 that saves it: with c alone, where gamma Delta1 > c (jacksboro: 0.025
  against 0.02), flying toward the vehicle cost more than it saved and the UAV hovered.
  Without the turn the term does not see a
  UAV facing away from its vehicle, and such a UAV hovers (every move within a few seconds
  takes it farther).  A UAV over its vehicle pays nothing, and the rest decides how it
  watches it.  Where the straight line to the vehicle crosses what no UAV can overfly
  (``team.pull_path = "around"``, the default), t_ir is measured to a waypoint on the way
  around it instead (``detours``, ``TeamPlanner.detours``): straight, a UAV behind a building
  taller than Zmax - s_m hovered, every move around it lengthening the straight distance;
- the climb: z_i UAV i's altitude at the end of the horizon [m]; (Zmax - z_i) / Delta3 is
  the least time [s] before it flies at Zmax, where its footprint (the team layer's reach
  times are judged with it) is widest.  A horizon of a few seconds climbs Delta3 h per
  step, too little for (7) to see what a wider footprint is worth over the next minute,
  while its 1/d rewards flying low: without this term the UAVs sink to Zmin.  Each such
  second costs c + gamma Delta3 with climb = 1, for the same reason as the pull's.

With the key team.terminal = kappa > 0 the pull's weights also hold the MPC terminal term's,
kappa c / (Delta1 L) per metre toward each vehicle from the UAV nearest to it
(``mpc.hypotheses.terminal_weights``), timed with the turn like the pull; off by default.

The search is the bounded mode's best response with ``MpcTuning.beam_separation`` on
(``TEAM_TUNING``): each level of a UAV's beam keeps only nodes that keep (3) against the
others.  Without it, a UAV beside another with its vehicle beyond lost every way around its
neighbour from the narrow beam (the best-ranked nodes all fly through it), hovering was its
only feasible plan, and it hovered as long as the neighbour did.

The pull replaces the terminal term (``objective.terminal`` is not read) and the key team.age
replaces ``objective.age``.  The exact stage of the bounded mode is not run (its terminal
owners would be the nearest UAVs, and its bounds have none of these terms); best response, its
bound and its gap are those of the extended objective.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ...model.terrain import Terrain
from ..base import Observation, PlanningProblem, PlanResult
from ..mpc.bounded import BoundedPlanner
from ..mpc.hypotheses import Targets, terminal_weights
from ..mpc.tuning import DEFAULT_TUNING, MpcTuning
from .assignment import Assigner
from .detours import FreeSpace

#: the team planner's search settings: the defaults with the beam kept apart from the other
#: UAVs (module docstring)
TEAM_TUNING = dataclasses.replace(DEFAULT_TUNING, beam_separation=True)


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

    def __init__(self, problem: PlanningProblem, terrain: Terrain, tuning: MpcTuning = TEAM_TUNING) -> None:
        problem = dataclasses.replace(problem, objective=dataclasses.replace(problem.objective, terminal=0.0,
                                                                             age=problem.team.age))
        super().__init__(problem, terrain, tuning)
        self.exact_possible = False
        self._voronoi = dataclasses.replace(problem, objective=dataclasses.replace(problem.objective,
                                                                                  terminal=problem.team.terminal))
        c = problem.constraints
        self.free_space = FreeSpace(terrain, c.z_max, c.terrain_margin, problem.limits.v_max * problem.planner.h) \
            if problem.team.pull_path == "around" else None
        self.assigner = Assigner(problem.team, problem.cone_angle, problem.limits.v_max, c.z_max,
                                 terrain=terrain if problem.line_of_sight else None, free_space=self.free_space,
                                 omega_max=problem.limits.omega_max)
        self._pairing: tuple = ()
        self._waypoints: tuple = ()

    def targets_of(self, observation: Observation) -> Targets:
        self._pairing = self.assigner.decide(observation)
        targets = Targets.from_observation(observation)
        obj, lim = self.problem.objective, self.problem.limits
        scale = self.problem.team.pull * (obj.c + obj.gamma * lim.v_max) / lim.v_max
        owned = pull_weights(self._pairing, observation, targets, scale)
        if self.problem.team.terminal > 0:  # and the terminal term toward every vehicle, by nearest owner
            owned = owned + terminal_weights(observation, targets.weights, targets.starts, self._voronoi)
        climb = self.problem.team.climb * (obj.c + obj.gamma * lim.u_max) / lim.u_max
        targets = dataclasses.replace(targets, owned=owned, climb=climb, turning=True,
                                      detours=self.detours(observation, targets))
        targets = self.with_ages(targets, self.assigner.last_ages)
        return targets.with_closest(self.terrain, self.problem.constraints)

    def detours(self, observation: Observation, targets: Targets) -> np.ndarray | None:
        """(K, H, 3) [m]: for each UAV whose straight way to its vehicle (the weighted mean of
        its hypotheses' end points) is blocked, the waypoint around (``detours.FreeSpace``) in
        that vehicle's hypotheses' rows, at Zmax, so that the pull measures the distance to the
        point itself; NaN elsewhere.  None when no UAV's way is blocked.  The waypoints are
        kept for the plan (``PlanResult.waypoints``)."""
        self._waypoints = (None,) * len(observation.uavs.x)
        if self.free_space is None or self.free_space.graph is None:
            return None
        out, waypoints = None, list(self._waypoints)
        ids = {p.id: j for j, p in enumerate(observation.predictions)}
        bounds = np.append(targets.starts, targets.count)
        s = observation.uavs
        for i, vid in enumerate(self._pairing):
            if vid is None:
                continue
            block = slice(bounds[ids[vid]], bounds[ids[vid] + 1])
            w = targets.weights[block]
            if w.sum() <= 0:
                continue
            end = (w[:, None] * targets.positions[-1, block]).sum(axis=0) / w.sum()
            point = self.free_space.waypoint(float(s.x[i]), float(s.y[i]), float(end[0]), float(end[1]),
                                             ahead=self.problem.limits.v_max * self.problem.planner.horizon)
            if point is None:
                continue
            if out is None:
                out = np.full((len(s.x), targets.count, 3), np.nan)
            out[i, block] = (point[0], point[1], self.problem.constraints.z_max)
            waypoints[i] = point
        self._waypoints = tuple(waypoints)
        return out

    def plan(self, observation: Observation) -> PlanResult:
        return dataclasses.replace(super().plan(observation), assignment=self._pairing, waypoints=self._waypoints)
