"""The team planner's way around what the UAVs cannot overfly (``planners.team.detours``): the
free nodes and the waypoint against the geometry of a wall, and a UAV behind a wall that
hovers with the straight pull and reaches its vehicle with the pull around."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest

from cosim.app.run import prepare
from cosim.model.terrain import Terrain
from cosim.planners.team.detours import FreeSpace

from .conftest import NETWORKS

#: a 120 m square at 2 m, flat, with a wall 40 m high at x = 50..54 m from y = 0 to 80 m
WALL_END = 80.0


def walled(height: float = 40.0) -> Terrain:
    h = np.zeros((61, 61))
    xs = np.arange(61) * 2.0
    h[np.ix_(xs <= WALL_END, (xs >= 50.0) & (xs <= 54.0))] = height
    return Terrain(h, 0.0, 0.0, 2.0, 2.0, source="a wall (test)")


def test_flat_ground_has_no_graph_and_blocks_nothing():
    space = FreeSpace(Terrain(np.zeros((11, 11)), 0.0, 0.0, 10.0, 10.0), 30.0, 2.0, 0.0)
    assert space.graph is None
    assert not space.blocked(0.0, 0.0, 100.0, 100.0)
    assert space.waypoint(0.0, 0.0, 100.0, 100.0) is None


def test_a_wall_lower_than_zmax_blocks_nothing():
    space = FreeSpace(walled(height=27.0), 30.0, 2.0, 0.0)  # 27 + s_m < 30: overflown
    assert space.graph is None and space.waypoint(30.0, 40.0, 80.0, 40.0) is None


@pytest.mark.parametrize("y", [10.0, 40.0, 70.0])
def test_the_waypoint_is_the_wall_end_reached_in_a_straight_free_line(y):
    """From one side of the wall to the other: the straight segment is blocked, a segment
    that passes the wall's end is not; the waypoint is reached straight and is the corner
    of the shortest way (a node beside the wall's end)."""
    space = FreeSpace(walled(), 30.0, 2.0, 0.0)
    assert space.blocked(30.0, y, 80.0, y)
    assert not space.blocked(30.0, y, 30.0, 100.0) and not space.blocked(30.0, 100.0, 80.0, 100.0)
    wx, wy = space.waypoint(30.0, y, 80.0, y)
    assert not space.blocked(30.0, y, wx, wy)
    assert WALL_END < wy <= WALL_END + 4.0 and 48.0 <= wx <= 56.0
    # the shortest way: 8-neighbour steps over-estimate a straight length by at most 8.3 %
    corner = np.array([52.0, WALL_END + 2.0])
    plain = math.dist((30.0, y), corner) + math.dist(corner, (80.0, y))
    assert math.dist((30.0, y), (wx, wy)) + math.dist((wx, wy), (80.0, y)) == pytest.approx(plain, rel=0.09)


def test_a_waypoint_nearer_than_ahead_moves_on_along_the_way():
    """Beside the wall's end the farthest node reached straight is a few metres off; with
    ``ahead`` the waypoint is the first node at least that far along the way instead, round
    the corner (a waypoint within the horizon's flight made plans that end beside it facing
    past it look like a turn back, and the UAV hovered)."""
    space = FreeSpace(walled(), 30.0, 2.0, 0.0)
    near = space.waypoint(48.0, 76.0, 80.0, 40.0)
    assert math.dist((48.0, 76.0), near) < 10.0
    far = space.waypoint(48.0, 76.0, 80.0, 40.0, ahead=15.0)
    assert far[0] > 54.0  # past the wall: up to its end and down again is at least 15 m
    assert math.dist((48.0, 76.0), near) + math.dist(near, far) >= 15.0 - math.hypot(2.0, 2.0)


def plain_way(free: np.ndarray, a: tuple[int, int], b: tuple[int, int], step: float) -> float:
    """The shortest way [m] between grid nodes a and b (row, col) over the free nodes, 8
    neighbours, a diagonal step only past two free nodes: heapq Dijkstra, node by node."""
    import heapq

    best, todo = {a: 0.0}, [(0.0, a)]
    while todo:
        d, (r, c) = heapq.heappop(todo)
        if (r, c) == b:
            return d
        if d > best[(r, c)]:
            continue
        for dr, dc in itertools.product((-1, 0, 1), repeat=2):
            n = (r + dr, c + dc)
            if (dr, dc) == (0, 0) or not (0 <= n[0] < free.shape[0] and 0 <= n[1] < free.shape[1]) or not free[n]:
                continue
            if dr and dc and not (free[r + dr, c] and free[r, c + dc]):
                continue
            nd = d + step * math.hypot(dr, dc)
            if nd < best.get(n, math.inf):
                best[n] = nd
                heapq.heappush(todo, (nd, n))
    return math.inf


def test_way_lengths_go_round_the_wall_and_are_straight_elsewhere():
    """``way_lengths``: to a point beyond the wall the shortest way round its end, as a plain
    node-by-node Dijkstra finds it (plus the steps from the points to their nodes), and not
    shorter than the plain geometry via the corner; to points in view the straight distance,
    exactly."""
    space = FreeSpace(walled(), 30.0, 2.0, 0.0)
    got = space.way_lengths(np.array([31.0, 30.0]), np.array([40.0, 11.0]), np.array([80.0, 30.0, 40.0]),
                            np.array([41.0, 100.0, 60.0]))
    for i, start in enumerate([(31.0, 40.0), (30.0, 11.0)]):
        node = (round(start[1] / 2.0), round(start[0] / 2.0))
        way = plain_way(space.free, node, (round(41.0 / 2.0), 40), 2.0)
        ends = math.dist(start, (node[1] * 2.0, node[0] * 2.0)) + math.dist((80.0, 41.0), (80.0, 2.0 * round(20.5)))
        assert got[i, 0] == pytest.approx(way + ends)
        corner = (52.0, WALL_END)
        assert got[i, 0] >= math.dist(start, corner) + math.dist(corner, (80.0, 41.0)) - 2.0
        assert got[i, 1] == math.dist(start, (30.0, 100.0)) and got[i, 2] == math.dist(start, (40.0, 60.0))


def test_a_large_dem_is_searched_on_blocks_free_where_all_their_nodes_are():
    """Above ``MAX_NODES`` nodes the search runs on k x k blocks: a block is free only where
    every node in it is (tested against the fine mask), its node at the block's centre; the way
    round a wall is found on the blocks as on the fine grid."""
    from cosim.planners.team.detours import MAX_NODES

    h = np.zeros((401, 401))
    xs = np.arange(401) * 0.5
    h[np.ix_(xs <= WALL_END, (xs >= 50.0) & (xs <= 54.0))] = 40.0  # the wall of ``walled`` at 0.5 m
    terrain = Terrain(h, 0.0, 0.0, 0.5, 0.5)
    space = FreeSpace(terrain, 30.0, 2.0, 0.0)
    k = math.ceil(math.sqrt(h.size / MAX_NODES))
    assert k > 1 and space.free.shape == (401 // k, 401 // k) and space.dx == 0.5 * k
    fine = h + 2.0 < 30.0
    for J, I in zip(*np.nonzero(space.free)):
        assert fine[J * k:(J + 1) * k, I * k:(I + 1) * k].all()
    assert space.x0 == 0.25 * (k - 1) and space.blocked(30.0, 40.0, 80.0, 40.0)
    wx, wy = space.waypoint(30.0, 40.0, 80.0, 40.0)
    assert WALL_END < wy <= WALL_END + 2.0 * k and not space.blocked(30.0, 40.0, wx, wy)


def test_no_free_way_gives_no_waypoint():
    h = np.zeros((61, 61))
    h[:, 25:28] = 40.0  # a wall across the whole map
    space = FreeSpace(Terrain(h, 0.0, 0.0, 2.0, 2.0), 30.0, 2.0, 0.0)
    assert space.blocked(30.0, 40.0, 80.0, 40.0) and space.waypoint(30.0, 40.0, 80.0, 40.0) is None


def fly_behind_the_wall(pull_path: str, periods: int) -> tuple[float, float]:
    """One UAV at (30, 40) m at Zmax heading east, behind the wall, its vehicle standing at
    (95, 40) m beyond it; the team planner run closed loop (first input applied, h each):
    the least horizontal distance to the vehicle [m] beyond the footprint, and how far the
    UAV got from its start [m]."""
    from cosim.model.uav import UavState, step
    from cosim.planners import Observation
    from cosim.planners.team import TeamPlanner
    from cosim.traffic.predict import VehiclePrediction

    scenario, _ = prepare(NETWORKS / "hills" / "scenario.toml", planner="team")
    scenario = scenario.with_uav_count(1)
    terrain, c = walled(), scenario.constraints
    problem = dataclasses.replace(scenario.problem, team=dataclasses.replace(scenario.problem.team,
                                                                             pull_path=pull_path))
    planner = TeamPlanner(problem, terrain)
    times, weights = scenario.planner.sample_times()
    car = np.tile([95.0, 40.0, 0.0], (1, len(times) + 1, 1))
    state = UavState.of([30.0], [40.0], [c.z_max], [0.0])
    least, moved = math.inf, 0.0
    for k in range(periods):
        obs = Observation(k * scenario.planner.h, state,
                          (VehiclePrediction("v", car, np.ones(1), (("l",),), 0.0),), times, weights)
        plan = planner.plan(obs)
        if k == 0:  # the way is blocked from the start: a waypoint with the pull around, none straight
            assert (plan.waypoints[0] is not None) == (pull_path == "around")
        state = step(state, plan.sequence[:, 0], scenario.planner.h)
        d = math.hypot(state.x[0] - 95.0, state.y[0] - 40.0) - state.z[0] * math.tan(scenario.cone_angle / 2)
        least, moved = min(least, d), max(moved, math.hypot(state.x[0] - 30.0, state.y[0] - 40.0))
        assert terrain.height(state.x, state.y)[0] + c.terrain_margin < state.z[0]  # (4), as the MPC keeps it
    return least, moved


def test_a_uav_behind_a_wall_goes_around_it():
    """With the pull around (``team.pull_path = "around"``, the default) the UAV flies round
    the wall's end and brings its vehicle into its footprint; with the straight pull it
    hovers behind the wall (the defect found on ``urban``): every move around the wall first
    lengthens the straight distance."""
    least, _ = fly_behind_the_wall("around", 40)
    assert least <= 0.0
    least, moved = fly_behind_the_wall("straight", 40)
    assert least > 10.0 and moved < 25.0  # it stops at the wall's foot
