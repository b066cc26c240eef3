"""The bounded MPC against the exhaustive search: feasible plans, values below the optimum,
certified bounds above it, the exact optimum when the budget allows, determinism."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.model.uav import control_set
from cosim.planners.mpc import BoundedPlanner, MpcTuning

from .helpers import brute_force, hilly, random_instance, scenario


def bounded(sc, **planner):
    return dataclasses.replace(sc, planner=dataclasses.replace(sc.planner, mode="bounded", **planner))


def joint_index(sc, plan) -> int:
    """The plan's row in ``brute_force``'s lexicographic joint order."""
    controls = control_set(sc.limits, sc.planner.levels)
    b, N = len(controls.v), sc.planner.N
    index = 0
    for i in range(plan.sequence.v.shape[0]):
        row = 0
        for k in range(N):
            hit = np.flatnonzero((controls.v == plan.sequence.v[i, k]) & (controls.omega == plan.sequence.omega[i, k])
                                 & (controls.u == plan.sequence.u[i, k]))
            assert len(hit) == 1
            row = row * b + int(hit[0])
        index = index * b ** N + row
    return index


SHAPES = [(2, 2), (1, 3), (3, 1), (2, 1)]


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6), shape=st.sampled_from(SHAPES),
       kind=st.sampled_from(["free", "ceiling", "close", "far"]), agg=st.sampled_from(["worst", "mean"]),
       beam=st.sampled_from([1, 3, 50]), budget=st.sampled_from([1, 50, 10**7]), terminal=st.sampled_from([0.0, 2.0]))
def test_best_response_plans_are_feasible_below_the_optimum_with_a_bound_above_it(seed, shape, kind, agg, beam,
                                                                                   budget, terminal):
    """The best-response path alone (the exact search disabled): every plan keeps (2)-(4)
    as the exhaustive search judges them, its value is the plain value of (7) of its
    sequences, at most the optimum, and the reported bound is at least the optimum."""
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    K, N = shape
    sc = bounded(scenario(N=N, K=K, aggregation=agg, gamma=0.001, terminal=terminal), beam=beam, budget=budget)
    obs = random_instance(rng, sc, terrain, kind)
    values, _, _ = brute_force(sc, terrain, obs)
    planner = BoundedPlanner(sc.problem, terrain, MpcTuning(exact_leaves=0))
    plan = planner.plan(obs)
    mine = values[joint_index(sc, plan)]
    assert np.isfinite(mine), "the plan breaks (2), (3) or (4)"
    assert plan.objective == pytest.approx(mine, abs=1e-9)
    assert plan.objective <= values.max() + 1e-9
    assert plan.bound >= values.max() - 1e-9
    assert plan.gap >= 0 and plan.stop in ("optimal", "budget")
    if budget == 1:  # spent by the first UAV's beam: the others never get their turn
        assert plan.fallback == (K > 1)
    elif budget == 10**7:
        assert not plan.fallback
    if plan.stop == "optimal":
        assert plan.objective == pytest.approx(values.max(), abs=1e-9)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10**6), shape=st.sampled_from(SHAPES),
       kind=st.sampled_from(["free", "ceiling", "close", "far"]), terminal=st.sampled_from([0.0, 2.0]))
def test_with_budget_to_spare_the_bounded_mode_is_the_exhaustive_optimum(seed, shape, kind, terminal):
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    K, N = shape
    sc = bounded(scenario(N=N, K=K, gamma=0.001, terminal=terminal), budget=10**9)
    obs = random_instance(rng, sc, terrain, kind)
    values, _, _ = brute_force(sc, terrain, obs)
    plan = BoundedPlanner(sc.problem, terrain).plan(obs)
    assert plan.stop == "optimal" and plan.gap == 0.0
    assert plan.objective == pytest.approx(values.max(), abs=1e-9)
    assert values[joint_index(sc, plan)] == pytest.approx(values.max(), abs=1e-9)


@pytest.mark.parametrize("budget,deadline", [(1, 0.0), (10**9, 1e-9)])
def test_tiny_budgets_and_deadlines_still_give_feasible_plans(budget, deadline):
    rng = np.random.default_rng(5)
    terrain = hilly(rng)
    sc = bounded(scenario(N=1, K=3, gamma=0.001), budget=budget, deadline=deadline)
    obs = random_instance(rng, sc, terrain, "close")
    values, _, _ = brute_force(sc, terrain, obs)
    for exact_leaves in (0, 10**6):
        plan = BoundedPlanner(sc.problem, terrain, MpcTuning(exact_leaves=exact_leaves)).plan(obs)
        assert np.isfinite(values[joint_index(sc, plan)])
        assert plan.bound >= values.max() - 1e-9
        assert plan.stop in ("budget", "deadline", "optimal")
        if exact_leaves == 0:  # best response alone, cut before every UAV had its turn
            assert plan.fallback
    assert plan.stop == ("budget" if deadline == 0 else "deadline") or plan.gap == 0.0


def test_same_instance_same_plan_and_warm_start_never_worse():
    """Deterministic with a work budget; planning again one period later from the predicted
    state starts from the shifted previous plan, so its value is at least that plan's."""
    rng = np.random.default_rng(3)
    terrain = hilly(rng)
    sc = bounded(scenario(N=2, K=2, gamma=0.001), beam=4)
    obs = random_instance(rng, sc, terrain, "free")
    one, two = (BoundedPlanner(sc.problem, terrain, MpcTuning(exact_leaves=0)) for _ in range(2))
    first, again = one.plan(obs), two.plan(obs)
    for f in ("v", "omega", "u"):
        assert np.array_equal(getattr(first.sequence, f), getattr(again.sequence, f))
    assert first.objective == again.objective and first.bound == again.bound
    later = dataclasses.replace(obs, time=1.0, uavs=first.predicted[:, 1], predictions=tuple(
        dataclasses.replace(p, positions=np.concatenate([p.positions[:, 1:], p.positions[:, -1:]], axis=1))
        for p in obs.predictions))
    shifted = dataclasses.replace(first, sequence=type(first.sequence)(
        *(np.concatenate([getattr(first.sequence, f)[:, 1:], np.zeros((2, 1))], axis=1) for f in ("v", "omega", "u"))))
    values, _, _ = brute_force(sc, terrain, later)
    assert np.isfinite(values[joint_index(sc, shifted)])
    assert one.plan(later).objective >= values[joint_index(sc, shifted)] - 1e-9
