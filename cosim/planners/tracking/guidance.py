"""Shared machinery of the tracking planners (nearest, Voronoi, standoff).

A tracking planner names a goal point per UAV (x, y [m]) and an altitude; a
proportional guidance law turns it into a continuous command:

    heading error e = wrap(atan2(goal - position) - heading)
    omega = clip(2 e, +-Delta2),   v = clip(0.5 distance, 0, Delta1) * max(cos e, 0),
    u = clip(z_goal - z, +-Delta3).

Like the MPC, the tracking planners fly inputs of the quantised set (8), so that
a comparison measures the decision logic, not actuator resolution: each UAV takes
the input of set (8) nearest to its command (inputs scaled by their limits) among
those that keep the constraints exactly as the MPC checks them.  UAVs decide in
index order; UAV i's input must keep (2) and (4) over the whole period and (3)
against the inputs already chosen by UAVs before it and against hovering for
those after it.  Hovering keeps a feasible team feasible, so a feasible input
always exists.  ``SafetyFilter(continuous=True)`` also admits the command itself.
"""

from __future__ import annotations

import math
import time

import numpy as np

from ...model.terrain import Terrain
from ...model.uav import (
    Control,
    UavState,
    altitude_ok,
    control_set,
    pair_substeps,
    separation_ok_along,
    state_violations,
    step,
    substeps,
    terrain_ok_along,
)
from ..base import Observation, PlannerError, PlanningProblem, PlanResult, SearchCounters


def guidance(state: UavState, goal_xy: np.ndarray, goal_z: np.ndarray, problem: PlanningProblem) -> Control:
    """Continuous command toward goals (K, 2) [m] at altitudes (K,) [m]."""
    lim = problem.limits
    dx, dy = goal_xy[:, 0] - state.x, goal_xy[:, 1] - state.y
    distance = np.hypot(dx, dy)
    error = np.remainder(np.arctan2(dy, dx) - state.heading + math.pi, 2 * math.pi) - math.pi
    error = np.where(distance < 1e-6, 0.0, error)
    omega = np.clip(2.0 * error, -lim.omega_max, lim.omega_max)
    v = np.clip(0.5 * distance, 0.0, lim.v_max) * np.maximum(np.cos(error), 0.0)
    u = np.clip(goal_z - state.z, -lim.u_max, lim.u_max)
    return Control(v, omega, u)


class SafetyFilter:
    """Turns commands into inputs that keep (2)-(4) over one period (see the module docstring)."""

    def __init__(self, problem: PlanningProblem, terrain: Terrain, continuous: bool = False) -> None:
        self.problem, self.terrain, self.continuous = problem, terrain, continuous
        self.candidates = control_set(problem.limits, problem.planner.levels)
        self.n_sub = substeps(problem.planner.h, problem.limits, problem.constraints, terrain)
        self.n_pair = pair_substeps(problem.planner.h, problem.limits, problem.constraints)

    def masks(self, index: int, state: UavState, inputs: Control, chosen: Control):
        """Masks of ``inputs`` of UAV ``index`` keeping (2), (3), (4) over one period."""
        h, c = self.problem.planner.h, self.problem.constraints
        own = state[index]
        alt = altitude_ok(step(own, inputs, h), c)
        ter = terrain_ok_along(own, inputs, h, self.n_sub, self.terrain, c)
        sep = np.ones_like(alt)
        for k in range(len(state.x)):
            if k != index:
                sep &= separation_ok_along(own, inputs, state[k], chosen[k], h, self.n_pair, c)
        return alt, sep, ter

    def apply(self, time_now: float, state: UavState, command: Control) -> tuple[Control, np.ndarray]:
        """Feasible inputs (K,) closest to ``command``, and constraint-cut counts (3,)."""
        broken = state_violations(state, self.terrain, self.problem.constraints)
        if broken:
            raise PlannerError(f"t={time_now:.2f} s: current state infeasible: {broken[0]}")
        K = len(state.x)
        chosen = Control(np.zeros(K), np.zeros(K), np.zeros(K))
        lim = self.problem.limits
        pruned = np.zeros(3, dtype=int)
        for i in range(K):
            cmd = command[i]
            inputs = self.candidates
            if self.continuous:
                inputs = Control(np.r_[cmd.v, inputs.v], np.r_[cmd.omega, inputs.omega], np.r_[cmd.u, inputs.u])
            masks = self.masks(i, state, inputs, chosen)
            pruned += [int((~m).sum()) for m in masks]
            ok = masks[0] & masks[1] & masks[2]
            if not ok.any():
                raise PlannerError(f"t={time_now:.2f} s: UAV {i} has no feasible input")
            gap = (((inputs.v - cmd.v) / lim.v_max) ** 2 + ((inputs.omega - cmd.omega) / lim.omega_max) ** 2
                   + ((inputs.u - cmd.u) / lim.u_max) ** 2)
            best = int(np.argmin(np.where(ok, gap, np.inf)))  # ties: the first in set (8)
            chosen.v[i], chosen.omega[i], chosen.u[i] = inputs.v[best], inputs.omega[best], inputs.u[best]
        return chosen, pruned


def tracking_result(state: UavState, inputs: Control, h: float, pruned: np.ndarray, evaluated: int,
                    started: float) -> PlanResult:
    """A one-step plan result for a tracking planner."""
    end = step(state, inputs, h)
    predicted = UavState(*(np.stack([getattr(state, f), getattr(end, f)], axis=1)
                           for f in ("x", "y", "z", "heading")))
    sequence = Control(inputs.v[:, None], inputs.omega[:, None], inputs.u[:, None])
    counters = SearchCounters(expanded=evaluated, pruned_altitude=int(pruned[0]), pruned_separation=int(pruned[1]),
                              pruned_terrain=int(pruned[2]), wall_time=time.perf_counter() - started)
    return PlanResult(sequence, predicted, counters=counters, stop="heuristic")


class TrackingPlanner:
    """Base: subclasses provide ``goals(observation) -> (goal_xy (K, 2), goal_z (K,))``."""

    name = "tracking"

    def __init__(self, problem: PlanningProblem, terrain: Terrain) -> None:
        self.problem, self.terrain = problem, terrain
        self.filter = SafetyFilter(problem, terrain)

    def goals(self, observation: Observation) -> tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError

    def plan(self, observation: Observation) -> PlanResult:
        started = time.perf_counter()
        state = observation.uavs
        goal_xy, goal_z = self.goals(observation)
        inputs, pruned = self.filter.apply(observation.time, state, guidance(state, goal_xy, goal_z, self.problem))
        evaluated = len(state.x) * (len(self.filter.candidates.v) + int(self.filter.continuous))
        return tracking_result(state, inputs, self.problem.planner.h, pruned, evaluated, started)

    def cruise_altitude(self, k: int) -> np.ndarray:
        """The tracking planners' altitude rule: 1 m below Zmax (the widest camera footprint)."""
        return np.full(k, self.problem.constraints.z_max - 1.0)
