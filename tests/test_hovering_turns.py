"""The last level grown against a known solution without its hovering turns.

A leaf whose last inputs hover (v = 0) moves the UAV exactly as the same leaf with
their turns set to 0 does (the heading they leave is never used), at gamma h |omega|
more cost per turn, so the exact planner leaves out the leaves whose last hovering
inputs turn (``TreeBuilder.drop_hovering_turns``, ``MpcTuning.turn_margin``).  Held here:
the level is the whole one minus exactly those leaves, a known solution that turns
while hovering last is straightened rather than lost, and a value too large for the
margin is searched again with them; every plan is the exhaustive search's.
"""

from __future__ import annotations

import numpy as np
import pytest

from cosim.model.uav import control_set
from cosim.planners.mpc import MpcPlanner, MpcTuning
from cosim.planners.mpc import exact as planner_module

from .helpers import brute_force, hilly, joint_row, random_instance, scenario


def _instance(seed, K=2, N=2, gamma=0.01):
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, sps=int(rng.integers(1, 3)), gamma=gamma)
    return sc, terrain, random_instance(rng, sc, terrain, "free")


def _assert_exhaustive(sc, terrain, obs, result):
    values, combos, seqs = brute_force(sc, terrain, obs)
    best = values.max()
    assert result.objective == pytest.approx(best, abs=1e-9)
    # the tie rule's choice: the first sequence of the optimal value in the exhaustive order
    assert joint_row(sc, result, combos, seqs) == int(np.flatnonzero(values >= best - 1e-12 * (1 + abs(best)))[0])


@pytest.mark.parametrize("seed", [3, 4, 5])
def test_the_last_level_against_a_floor_is_the_whole_one_without_its_hovering_turns(seed):
    """One UAV's last level grown with a node bound twice, keeping and leaving out the
    hovering turns: the same frontier below; on the last level the same leaves (paths,
    QoS, effort) but those whose last inputs with v = 0 turn somewhere, of which there
    were some that turn last and some that hover straight last after a hovering turn."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.search.joint import JointSearch, NodeBound, optimistic_frontier
    from cosim.planners.mpc.tree.builder import TreeBuilder

    sc, terrain, obs = _instance(seed, K=1, N=2)
    planner = MpcPlanner(sc.problem, terrain)
    targets = Targets.from_observation(obs)
    times = obs.sample_times
    grown = []
    for drop in (False, True):
        builder = TreeBuilder(obs.uavs[0], planner.controls, sc.problem, terrain, targets, planner.n_sub)
        builder.drop_hovering_turns = drop
        builder.expand()
        frontier = JointSearch([optimistic_frontier(builder, times)], targets, obs.sample_weights, sc.problem, [0])
        builder.expand(NodeBound(frontier, 0, -np.inf, times))
        grown.append(builder)
    whole, dropped = grown
    c = planner.controls

    def turns_hovering_last(path):
        for k in reversed(path):
            if c.v[k] != 0:
                return False
            if c.omega[k] != 0:
                return True
        return False

    turning = np.array([turns_hovering_last(p) for p in whole.path])
    assert turning.any() and not turning.all()
    last = whole.path[:, -1]
    assert (turning & (c.omega[last] == 0)).any() and (turning & (c.omega[last] != 0)).any()
    assert np.array_equal(dropped.path, whole.path[~turning])
    assert np.array_equal(dropped.effort, whole.effort[~turning])
    np.testing.assert_array_equal(dropped.qos.full(), whole.qos.full()[~turning])
    assert dropped.expanded == whole.expanded
    assert dropped.pruned_bound > whole.pruned_bound


@pytest.mark.parametrize("seed", [6, 7])
def test_a_known_solution_that_turns_last_is_straightened(seed, monkeypatch):
    """A known solution whose UAVs hover, one turning last and one first (feasible from a
    feasible state, of no known value), not raised before the last level: neither is on
    the trees, so the search starts from them straightened instead, and the plan is the
    exhaustive optimum."""
    sc, terrain, obs = _instance(seed)
    c = control_set(sc.limits, sc.planner.levels)
    hover = int(np.flatnonzero((c.v == 0) & (c.omega == 0) & (c.u == 0))[0])
    turn = int(np.flatnonzero((c.v == 0) & (c.omega > 0) & (c.u == 0))[0])
    paths = [np.array([hover, turn], dtype=np.intp), np.array([turn, hover], dtype=np.intp)]
    seen = []

    def known(self, observation, targets):
        seen.append(self.drop_turns)
        return (paths, -np.inf), planner_module.SearchCounters(), None  # (no N - 1 trees to continue)

    monkeypatch.setattr(planner_module.MpcPlanner, "_known_solution", known)
    # (no raise before the last level: it would replace the known solution)
    planner = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2, raise_one_up_to=0, raise_levels=0))
    result = planner.plan(obs)
    assert seen == [True]
    assert result.counters.pruned_bound > 0  # (the floor cuts nothing: the turns left out)
    _assert_exhaustive(sc, terrain, obs, result)


@pytest.mark.parametrize("seed", [8, 9])
def test_a_value_too_large_for_the_margin_is_searched_again_with_the_turns(seed, monkeypatch):
    """With the margin raised after the planner is made, so that no value passes, every
    plan is searched a second time keeping the hovering turns (the same optimum, the
    exhaustive one), and the planner leaves them out again afterwards.  A planner made
    with that margin, or with gamma = 0 (no margin), leaves out nothing."""
    sc, terrain, obs = _instance(seed)
    planner = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2))
    planner.tuning = MpcTuning(deepen_from=2, turn_margin=1e300)  # (after drop_turns was decided)
    flags = []
    real = planner_module.MpcPlanner._grow_against

    def spy(self, *a):
        flags.append(self.drop_turns)
        return real(self, *a)

    monkeypatch.setattr(planner_module.MpcPlanner, "_grow_against", spy)
    result = planner.plan(obs)
    assert flags == [True, False] and planner.drop_turns
    _assert_exhaustive(sc, terrain, obs, result)
    assert not MpcPlanner(sc.problem, terrain, MpcTuning(turn_margin=1e300)).drop_turns
    assert MpcPlanner(sc.problem, terrain).drop_turns
    assert not MpcPlanner(scenario(N=2, K=2, gamma=0.0).problem, terrain).drop_turns
