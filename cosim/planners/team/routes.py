"""The team layer's routes: in what order each UAV visits the vehicles, so that each is
revisited within a deadline, at the least flight.

Beyond the paper, an alternative to the one-step assignment (``assignment``; chosen by
``TeamSettings.layer = "routes"``).  Each period the layer solves a vehicle routing problem
with soft time windows (OR-Tools' routing solver, an optional dependency: ``pip install
cosim[routing]``): the K UAVs start where they are; every known vehicle is a visit; a UAV
flies from its start to vehicle j in reach_ij [s] (``assignment.reach_times``), from vehicle j
to vehicle k in the time to bring k's position at the end of the horizon under the footprint
from j's, and stays ``dwell`` [s] with each vehicle it visits; routes end anywhere.  Vehicle
j should be reached before its age passes the deadline D, that is by D - age_j [s] from now;
each second later costs ``late_weight`` seconds of flight.  The routes minimise the flight
plus those costs.  Each UAV then watches the first vehicle of its route: the vehicle it
watches now costs nothing to reach, so it stays first (the UAV stays with it) until some
other vehicle would be late; then that vehicle heads a route and a UAV leaves for it.

Deterministic: the first solution by cheapest insertion, then local search to a local optimum
(greedy descent), no time limit.  Times are rounded to centiseconds for the solver.
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass

import numpy as np

#: the solver's time unit [s]
TICK = 0.01


def routing_available() -> bool:
    """Whether OR-Tools (the optional dependency ``cosim[routing]``) can be imported."""
    return importlib.util.find_spec("ortools") is not None


@dataclass(frozen=True)
class Routes:
    """Each UAV's visits in order (``visits``: K lists of vehicle indices, every vehicle in
    exactly one) and what they cost [s] (``cost``: the solver's objective, flight plus
    weighted lateness against deadlines clipped at 0, on centisecond times)."""

    visits: list
    cost: float

    def heads(self) -> list[int | None]:
        """The first vehicle of each UAV's route (None: an empty route)."""
        return [v[0] if v else None for v in self.visits]


def plan_routes(reach: np.ndarray, between: np.ndarray, deadlines: np.ndarray, dwell: float,
                late_weight: float) -> Routes:
    """The routes of least cost the solver finds (``Routes``; a local optimum).  ``reach``
    (K, L) [s]: from each UAV to each vehicle; ``between`` (L, L) [s]: from vehicle j to
    vehicle k (after the dwell); ``deadlines`` (L,) [s from now]: when each vehicle should be
    reached (soft; clipped at 0 for the solver); ``dwell`` [s] spent with each vehicle
    visited; ``late_weight`` [s of flight per s late]."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    K, L = reach.shape
    if L == 0:
        return Routes([[] for _ in range(K)], 0.0)
    starts, end = [L + i for i in range(K)], L + K
    manager = pywrapcp.RoutingIndexManager(L + K + 1, K, starts, [end] * K)
    routing = pywrapcp.RoutingModel(manager)
    ticks = np.zeros((L + K + 1, L + K + 1), dtype=np.int64)   # node to node [TICK]; to the end: 0
    ticks[:L, :L] = np.rint((between + dwell) / TICK)
    np.fill_diagonal(ticks[:L, :L], 0)
    ticks[L:L + K, :L] = np.rint(reach / TICK)
    table = ticks.tolist()

    def transit(i: int, j: int) -> int:
        return table[manager.IndexToNode(i)][manager.IndexToNode(j)]

    callback = routing.RegisterTransitCallback(transit)
    routing.SetArcCostEvaluatorOfAllVehicles(callback)
    horizon = int(ticks.sum()) + 1
    routing.AddDimension(callback, 0, horizon, True, "time")
    time = routing.GetDimensionOrDie("time")
    weight = max(1, int(round(late_weight)))
    for j in range(L):
        time.SetCumulVarSoftUpperBound(manager.NodeToIndex(j), max(0, int(round(deadlines[j] / TICK))), weight)
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.LOCAL_CHEAPEST_INSERTION
    params.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GREEDY_DESCENT
    solution = routing.SolveWithParameters(params)
    if solution is None:  # cannot happen: every visit is feasible without windows
        raise RuntimeError("the routing solver found no routes")
    out = []
    for i in range(K):
        index, route = solution.Value(routing.NextVar(routing.Start(i))), []
        while not routing.IsEnd(index):
            route.append(manager.IndexToNode(index))
            index = solution.Value(routing.NextVar(index))
        out.append(route)
    return Routes(out, solution.ObjectiveValue() * TICK)


def route_cost(routes: list, reach: np.ndarray, between: np.ndarray, deadlines: np.ndarray,
               dwell: float, late_weight: float) -> float:
    """What ``plan_routes`` minimises, for given routes [s]: the flight plus ``late_weight``
    times each vehicle's lateness (the plain definition, for tests; unrounded, deadlines as
    given)."""
    total = 0.0
    for i, route in enumerate(routes):
        t, prev = 0.0, None
        for j in route:
            leg = reach[i, j] if prev is None else dwell + between[prev, j]
            t += leg
            total += leg + late_weight * max(0.0, t - deadlines[j])
            prev = j
    return total
