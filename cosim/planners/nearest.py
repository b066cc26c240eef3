"""A simple safe planner: each UAV flies toward its nearest vehicle.

Each period every UAV picks, from the quantised control set (8), the input that
brings it horizontally closest to its nearest known vehicle, ties broken toward
``z_max`` (a wider camera footprint).  Inputs are only chosen among those that keep
(2)-(4) along the whole period: UAVs decide in index order, UAV i checked against
the inputs already chosen by UAVs before it and against hovering for those after
it; hovering keeps a feasible team feasible, so every UAV always has a choice.
"""

from __future__ import annotations

import time

import numpy as np

from ..scenario import Scenario
from ..terrain import Terrain
from ..uav import (Control, UavState, altitude_ok, control_set, separation_ok_along, state_violations, step,
                   substeps, terrain_ok_along)
from . import Observation, PlannerError, PlanResult, SearchCounters


def feasible_inputs(index: int, state: UavState, candidates: Control, chosen: Control, h: float,
                    n_sub: int, terrain: Terrain, scenario: Scenario):
    """Masks (altitude (2), separation (3), terrain (4)) of the candidate inputs of UAV
    ``index`` that keep each constraint over one period, given the others' inputs."""
    c = scenario.constraints
    own = state[index]
    alt = altitude_ok(step(own, candidates, h), c)
    ter = terrain_ok_along(own, candidates, h, n_sub, terrain, c)
    sep = np.ones_like(alt)
    for k in range(len(state.x)):
        if k != index:
            sep &= separation_ok_along(own, candidates, state[k], chosen[k], h, n_sub, c)
    return alt, sep, ter


class NearestPlanner:
    name = "nearest"

    def __init__(self, scenario: Scenario, terrain: Terrain) -> None:
        self.scenario = scenario
        self.terrain = terrain
        self.controls = control_set(scenario.limits, scenario.planner.levels)
        self.n_sub = substeps(scenario.planner.h, scenario.limits, scenario.constraints, terrain)

    def plan(self, observation: Observation) -> PlanResult:
        started = time.perf_counter()
        sc, h = self.scenario, self.scenario.planner.h
        state = observation.uavs
        broken = state_violations(state, self.terrain, sc.constraints)
        if broken:
            raise PlannerError(f"t={observation.time:.2f} s: {broken[0]}")
        k_count = len(state.x)
        chosen = Control.of(np.zeros(k_count), np.zeros(k_count), np.zeros(k_count))
        targets = observation.vehicle_positions()
        pruned = np.zeros(3, dtype=int)
        for i in range(k_count):
            masks = feasible_inputs(i, state, self.controls, chosen, h, self.n_sub, self.terrain, sc)
            pruned += [int((~m).sum()) for m in masks]
            ok = masks[0] & masks[1] & masks[2]
            if not ok.any():
                raise PlannerError(f"t={observation.time:.2f} s: UAV {i} has no feasible input")
            end = step(state[i], self.controls, h)
            if len(targets):
                d0 = np.hypot(targets[:, 0] - state.x[i], targets[:, 1] - state.y[i])
                goal = targets[int(np.argmin(d0))]
                score = np.hypot(end.x - goal[0], end.y - goal[1])
            else:
                score = np.zeros_like(end.x)
            score = score + 1e-3 * np.abs(sc.constraints.z_max - end.z)
            best = int(np.argmin(np.where(ok, score, np.inf)))
            chosen = Control(chosen.v.copy(), chosen.omega.copy(), chosen.u.copy())
            chosen.v[i], chosen.omega[i], chosen.u[i] = self.controls.v[best], self.controls.omega[best], \
                self.controls.u[best]
        sequence = Control(chosen.v[:, None], chosen.omega[:, None], chosen.u[:, None])
        ends = step(state, chosen, h)
        predicted = UavState(*(np.stack([a, b], axis=1) for a, b in
                               ((state.x, ends.x), (state.y, ends.y), (state.z, ends.z),
                                (state.heading, ends.heading))))
        counters = SearchCounters(expanded=k_count * len(self.controls.v), pruned_altitude=int(pruned[0]),
                                  pruned_separation=int(pruned[1]), pruned_terrain=int(pruned[2]),
                                  wall_time=time.perf_counter() - started)
        return PlanResult(sequence, predicted, counters=counters)
