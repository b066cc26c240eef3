"""The team layer's routes (``planners.team.routes``, OR-Tools): the solver's objective is the
plain cost of the routes it returns, they are a local optimum of it, and the layer serves a
vehicle about to break its deadline while a UAV with nothing late stays with its vehicle."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.app.run import execute, prepare
from cosim.errors import InputError
from cosim.planners.team.routes import plan_routes, route_cost

from .conftest import NETWORKS
from .helpers import variant


def instance(seed: int, K: int, L: int):
    rng = np.random.default_rng(seed)
    reach = rng.uniform(0.0, 30.0, (K, L))
    between = rng.uniform(0.0, 20.0, (L, L))
    np.fill_diagonal(between, 0.0)
    return reach, between, rng.uniform(0.0, 60.0, L)


def neighbours(visits):
    """Every routes one relocation away: one vehicle taken out and put back anywhere."""
    for i, route in enumerate(visits):
        for a, j in enumerate(route):
            rest = [list(r) for r in visits]
            del rest[i][a]
            for k, other in enumerate(rest):
                for b in range(len(other) + 1):
                    if (k, b) != (i, a):
                        moved = [list(r) for r in rest]
                        moved[k].insert(b, j)
                        yield moved


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10**6), K=st.integers(1, 3), L=st.integers(0, 6),
       dwell=st.sampled_from([0.0, 5.0]), late=st.sampled_from([1.0, 10.0]))
def test_the_routes_cost_what_the_plain_sum_says_and_no_relocation_improves_them(seed, K, L, dwell, late):
    reach, between, deadlines = instance(seed, K, L)
    routes = plan_routes(reach, between, deadlines, dwell, late)
    assert sorted(itertools.chain(*routes.visits)) == list(range(L)) and len(routes.visits) == K
    tolerance = 0.006 * (L + 1) * (1.0 + late)  # the solver's centisecond rounding
    mine = route_cost(routes.visits, reach, between, deadlines, dwell, late)
    assert routes.cost == pytest.approx(mine, abs=tolerance)
    assert all(route_cost(n, reach, between, deadlines, dwell, late) >= mine - tolerance
               for n in neighbours(routes.visits))


def test_one_uav_two_vehicles_brute_force():
    for seed in range(20):
        reach, between, deadlines = instance(seed, 1, 2)
        best = min(route_cost([list(p)], reach, between, deadlines, 5.0, 10.0)
                   for p in itertools.permutations(range(2)))
        got = plan_routes(reach, between, deadlines, 5.0, 10.0)
        assert route_cost(got.visits, reach, between, deadlines, 5.0, 10.0) == pytest.approx(best, abs=0.2)


def test_a_uav_stays_with_its_vehicle_until_another_would_be_late():
    """One UAV over vehicle 0 (0 s away), vehicle 1 20 s off: with vehicle 1's deadline far
    the UAV's route starts with vehicle 0 (it stays); with the deadline now, with vehicle 1."""
    reach = np.array([[0.0, 20.0]])
    between = np.array([[0.0, 20.0], [20.0, 0.0]])
    assert plan_routes(reach, between, np.array([60.0, 100.0]), 5.0, 10.0).heads() == [0]
    assert plan_routes(reach, between, np.array([60.0, 0.0]), 5.0, 10.0).heads() == [1]


def test_the_routes_layer_keeps_the_constraints_and_repeats(tmp_path):
    scenario, terrain = prepare(NETWORKS / "hills40" / "scenario.toml", planner="team")
    scenario = dataclasses.replace(scenario, duration=12.0, seed=2,
                                   team=dataclasses.replace(scenario.team, layer="routes", deadline=30.0))
    traces = []
    for k in range(2):
        outcome, summary = execute(scenario, terrain, tmp_path / f"run{k}")  # raises on a violation of (2)-(4)
        assert outcome.status == "finished" and summary.min_separation >= scenario.constraints.safe_distance
        traces.append([(tmp_path / f"run{k}" / n).read_bytes() for n in ("uavs.csv", "visibility.csv")])
    assert traces[0] == traces[1]


def test_the_routes_keys_are_checked(tmp_path):
    path = variant(tmp_path, (r"^\[planner\]", "[team]\nlayer = \"routes\"\n\n[planner]"))
    with pytest.raises(InputError, match=r"team\.deadline: must be > 0 with team\.layer = \"routes\""):
        prepare(path)
    path = variant(tmp_path, (r"^\[planner\]", "[team]\nlayer = \"tours\"\n\n[planner]"))
    with pytest.raises(InputError, match=r"team\.layer: must be one of assignment, routes"):
        prepare(path)
    path = variant(tmp_path, (r"^\[planner\]", "[team]\nlayer = \"routes\"\ndeadline = 45.0\ndwell = 3.0\n\n[planner]"))
    scenario, _ = prepare(path)
    assert (scenario.team.layer, scenario.team.deadline, scenario.team.dwell) == ("routes", 45.0, 3.0)
    assert math.isfinite(scenario.team.overdue_weight)
