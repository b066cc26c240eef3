"""The compiled search core against the plain definitions it replaced.

``grow.grow_level`` (a tree level in one kernel) against the numpy tree builder,
through whole plans of the exact and the bounded mode (same plans, same counters);
``los_kernel.segment_visible`` against ``Terrain.line_of_sight``; the (4) shortcut over
``Terrain.blocks`` against the sampled check.  The joint search itself
(``branch_and_bound.joint_search``) is held to the exhaustive search in ``test_mpc.py``.
"""

from __future__ import annotations

import dataclasses
import zlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.model.los_kernel import highest_under, segment_visible
from cosim.model.terrain import BLOCK, LOS_TOLERANCE
from cosim.model.uav import control_set
from cosim.planners.mpc import DEFAULT_TUNING, BoundedPlanner, MpcPlanner, MpcTuning
from cosim.planners.mpc.constraints import piece_clear_fast, pieces_clear_of_terrain

from .helpers import hilly, random_instance, scenario
from .references import numpy_tree_builder


def _plain_trees(monkeypatch):
    builder, _ = numpy_tree_builder()
    for module in ("cosim.planners.mpc.tree.builder", "cosim.planners.mpc.exact", "cosim.planners.mpc.best_response"):
        monkeypatch.setattr(f"{module}.TreeBuilder", builder)


def _assert_same_plans(a, b):
    """Two plans with the same sequences, values (to round-off) and work counters."""
    for f in ("v", "omega", "u"):
        assert np.array_equal(getattr(a.sequence, f), getattr(b.sequence, f))
    assert a.objective == pytest.approx(b.objective, rel=1e-12, abs=1e-12)
    for f in ("expanded", "pruned_altitude", "pruned_terrain", "pruned_bound", "pruned_separation"):
        assert getattr(a.counters, f) == getattr(b.counters, f), f


SHAPES = [(K, N, sps, terminal) for (K, N) in [(2, 3), (1, 3), (3, 2)] for sps in (1, 2) for terminal in (0.0, 1.0)]


@pytest.mark.parametrize("K,N,sps,terminal", SHAPES)
@pytest.mark.parametrize("kind", ["free", "ceiling", "close"])
def test_compiled_tree_levels_give_the_plain_plans_and_counters(K, N, sps, terminal, kind, monkeypatch):
    """The exact mode with the trees cut against the shorter horizon from N = 2 on (every
    level is grown with a node bound) and the bounded mode (levels filtered by a Python
    beam): the same sequences, values and counters as with the numpy tree levels."""
    rng = np.random.default_rng(zlib.crc32(repr((K, N, sps, terminal, kind)).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, sps=sps, aggregation=str(rng.choice(["worst", "mean"])), gamma=0.01, terminal=terminal)
    obs = random_instance(rng, sc, terrain, kind)
    bounded = dataclasses.replace(sc, planner=dataclasses.replace(sc.planner, mode="bounded"))
    fast = [MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2)).plan(obs),
            BoundedPlanner(bounded.problem, terrain, MpcTuning(exact_leaves=0)).plan(obs)]
    _plain_trees(monkeypatch)
    plain = [MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2)).plan(obs),
             BoundedPlanner(bounded.problem, terrain, MpcTuning(exact_leaves=0)).plan(obs)]
    for a, b in zip(fast, plain):
        _assert_same_plans(a, b)
    assert fast[0].counters.pruned_bound > 0  # the node bound cut something


@pytest.mark.parametrize("lv,lw,lu", [(2, 1, 2), (1, 2, 3), (3, 1, 1)])
def test_compiled_tree_levels_give_the_plain_plans_with_finer_inputs(lv, lw, lu, monkeypatch):
    """With several speeds, turn rates and climb rates (Table I's finer lines), the kernel
    shares a piece's horizontal path among the inputs that differ in u only
    (``grow._motions``): the same plans and counters as the numpy tree levels, which
    compute every input's piece on its own."""
    from cosim.model.uav import QuantisationLevels

    rng = np.random.default_rng(zlib.crc32(repr((lv, lw, lu)).encode()))
    terrain = hilly(rng)
    sc = scenario(N=2, K=2, sps=2)
    levels = QuantisationLevels(lv=lv, lw=lw, lu=lu)
    sc = dataclasses.replace(sc, planner=dataclasses.replace(sc.planner, levels=levels))
    obs = random_instance(rng, sc, terrain, "free")
    fast = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2)).plan(obs)
    _plain_trees(monkeypatch)
    plain = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2)).plan(obs)
    _assert_same_plans(fast, plain)
    assert fast.counters.pruned_bound > 0  # the node bound cut something


def _walled(size=120.0, cell=3.0, height=25.0):
    """Flat ground with a wall 25 m tall across x = 60 m: sight lines over it are blocked."""
    from cosim.model.terrain import Terrain

    xs = np.arange(0.0, size + cell / 2, cell)
    X, _ = np.meshgrid(xs, xs)
    return Terrain(np.where(np.abs(X - 60.0) <= cell, height, 0.0), 0.0, 0.0, cell, cell)


@pytest.mark.parametrize("seed", [0, 2])
def test_compiled_tree_levels_give_the_plain_plans_where_the_terrain_hides_vehicles(seed, monkeypatch):
    """Behind a wall the kernel's node bound, taken first with clear sight lines, is taken
    again where a sight line was blocked (and only there): the same plans and counters as
    the numpy tree levels, and the sight lines matter (the cone-only model plans otherwise)."""
    rng = np.random.default_rng(seed)
    terrain = _walled()
    sc = scenario(N=3, K=2)
    obs = random_instance(rng, sc, terrain, "free")
    fast = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2)).plan(obs)
    blind = MpcPlanner(dataclasses.replace(sc.problem, line_of_sight=False), terrain,
                       MpcTuning(deepen_from=2)).plan(obs)
    _plain_trees(monkeypatch)
    plain = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2)).plan(obs)
    _assert_same_plans(fast, plain)
    assert blind.objective > fast.objective + 1e-3  # the wall hides some views the cone alone would count


def _one_uav_case(seed: int, N: int):
    """A random one-UAV instance on hilly ground (free or under a ceiling), with or without
    the sight line (else the ablation: cone only): rng, terrain, scenario, problem, observation,
    planner, targets."""
    from cosim.planners.mpc.hypotheses import Targets

    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=N, K=1, sps=int(rng.integers(1, 3)))
    problem = dataclasses.replace(sc.problem, line_of_sight=bool(rng.uniform() > 0.3))
    obs = random_instance(rng, sc, terrain, str(rng.choice(["free", "ceiling"])))
    planner = MpcPlanner(sc.problem, terrain)
    return rng, terrain, sc, problem, obs, planner, Targets.from_observation(obs)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_compiled_full_trees_equal_the_plain_ones(seed):
    """Unfiltered trees: the same leaves with the same QoS, effort and piece states."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.tree.builder import build_tree

    rng, terrain, sc, problem, obs, planner, targets = _one_uav_case(seed, N=2)
    fast = build_tree(obs.uavs[0], planner.controls, problem, terrain, targets, planner.n_sub)
    builder, _ = numpy_tree_builder()
    with pytest.MonkeyPatch.context() as m:
        m.setattr("cosim.planners.mpc.tree.builder.TreeBuilder", builder)
        plain = build_tree(obs.uavs[0], planner.controls, problem, terrain, Targets.from_observation(obs),
                           planner.n_sub)
    assert np.array_equal(fast.leaf_controls, plain.leaf_controls)
    np.testing.assert_allclose(fast.leaf_qos.full(), plain.leaf_qos.full(), rtol=1e-13, atol=0)
    assert np.array_equal(fast.leaf_qos.full() > -sc.objective.c, plain.leaf_qos.full() > -sc.objective.c)  # seen alike
    assert np.array_equal(fast.leaf_effort, plain.leaf_effort)
    assert np.array_equal(fast.leaf_starts, plain.leaf_starts) and np.array_equal(fast.leaf_nodes, plain.leaf_nodes)
    assert (fast.expanded, fast.pruned_altitude, fast.pruned_terrain) == \
        (plain.expanded, plain.pruned_altitude, plain.pruned_terrain)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6), lift=st.floats(0.0, 3.0), outside=st.booleans())
def test_a_shorter_horizons_targets_are_those_of_the_cut_observation(seed, lift, outside):
    """``Targets.prefix`` (the N - 1 solution's targets, from the N-step ones) equals
    ``from_observation`` of the observation cut to its samples with ``with_closest``: the
    same positions, owners' terminal weights, ``closest`` and sight-line end points, also
    where targets float above the DEM (``closest`` from the prefix's highest) or lie
    outside it (no ``closest``)."""
    from cosim.planners.mpc.hypotheses import Targets

    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=int(rng.integers(2, 5)), K=2, sps=int(rng.integers(1, 3)), terminal=float(rng.uniform(0, 1)))
    obs = random_instance(rng, sc, terrain, "free")
    preds = []
    for p in obs.predictions:  # some targets raised above the ground, one perhaps off the DEM
        pos = p.positions.copy()
        pos[..., 2] += lift * (rng.uniform(size=pos.shape[:2]) < 0.3)
        if outside and not preds:
            pos[0, -1, 0] = 500.0
        preds.append(dataclasses.replace(p, positions=pos))
    obs = dataclasses.replace(obs, predictions=tuple(preds))
    c = sc.constraints
    whole = Targets.from_observation(obs, sc.problem).with_closest(terrain, c)
    S = int(rng.integers(1, len(obs.sample_times)))
    cut = dataclasses.replace(obs, sample_times=obs.sample_times[:S], sample_weights=obs.sample_weights[:S],
                              predictions=tuple(dataclasses.replace(p, positions=p.positions[:, :S + 1])
                                                for p in obs.predictions))
    plain = Targets.from_observation(cut, sc.problem).with_closest(terrain, c)
    fast = whole.prefix(S, terrain, c)
    assert np.array_equal(fast.positions, plain.positions)
    assert np.array_equal(fast.weights, plain.weights) and np.array_equal(fast.starts, plain.starts)
    assert (fast.owned is None) == (plain.owned is None)
    assert fast.owned is None or np.array_equal(fast.owned, plain.owned)
    assert fast.closest == plain.closest
    assert np.array_equal(fast.lifted(terrain), plain.lifted(terrain))
    assert fast.lifted(terrain).flags.c_contiguous


def _whole_and_cut(seed: int):
    """``_one_uav_case`` at N = 3 with its whole tree, and the targets of its first two steps'
    samples (a shorter horizon's): rng, terrain, problem, observation, planner, targets, the
    whole tree, the shorter targets."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.tree.builder import build_tree

    rng, terrain, sc, problem, obs, planner, targets = _one_uav_case(seed, N=3)
    whole = build_tree(obs.uavs[0], planner.controls, problem, terrain, targets, planner.n_sub)
    S = 2 * sc.planner.samples_per_step
    cut = dataclasses.replace(obs, sample_times=obs.sample_times[:S], sample_weights=obs.sample_weights[:S],
                              predictions=tuple(dataclasses.replace(p, positions=p.positions[:, :S + 1])
                                                for p in obs.predictions))
    return rng, terrain, problem, obs, planner, targets, whole, Targets.from_observation(cut)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_following_a_shorter_horizons_leaf_grows_what_the_whole_tree_holds(seed):
    """The best extension of the N - 1 step optimum grows on from that leaf of the shorter
    tree (``TreeBuilder.following``, its end state by ``grow.piece_end``): its children are,
    bit for bit, the leaves of the whole N-level tree below that leaf."""
    from cosim.planners.mpc.tree.builder import TreeBuilder, build_tree

    rng, terrain, problem, obs, planner, targets, whole, cut = _whole_and_cut(seed)
    shorter = build_tree(obs.uavs[0], planner.controls, problem.with_horizon(2), terrain, cut, planner.n_sub)
    for leaf in rng.choice(len(shorter.leaf_effort), size=min(4, len(shorter.leaf_effort)), replace=False):
        builder = TreeBuilder.following(shorter, int(leaf), planner.controls, problem, terrain, targets,
                                        planner.n_sub)
        builder.expand()
        grown = builder.tree()
        below = np.flatnonzero((whole.leaf_controls[:, :2] == shorter.leaf_controls[leaf]).all(axis=1))
        assert len(below) > 0  # hovering last keeps (2)-(4)
        assert np.array_equal(grown.leaf_controls, whole.leaf_controls[below])
        assert np.array_equal(grown.leaf_qos.full(), whole.leaf_qos.full(below))
        assert np.array_equal(grown.leaf_effort, whole.leaf_effort[below])
        assert np.array_equal(grown.leaf_starts, whole.leaf_starts[below])  # piece_end: the same bits


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_a_shorter_horizons_whole_tree_continued_is_the_whole_tree(seed):
    """A shorter horizon's tree grown in full (over the first N - 1 steps' samples), continued
    for the N-step problem (``TreeBuilder.continuing``) and grown one more level, is, bit for
    bit, the whole N-level tree: its leaves' inputs, QoS, effort, nodes and pieces; the grown
    builder is left as it was, and the continued one starts its counters at 0."""
    from cosim.planners.mpc.tree.builder import TreeBuilder

    rng, terrain, problem, obs, planner, targets, whole, cut = _whole_and_cut(seed)
    grown = TreeBuilder(obs.uavs[0], planner.controls, problem.with_horizon(2), terrain, cut, planner.n_sub)
    while grown.level < 2:
        grown.expand()
    kept = [a.copy() for a in (grown.ends4, grown.qos.own, grown.effort, grown.path, grown.nodes)]
    builder = TreeBuilder.continuing(grown, problem, targets)
    assert (builder.level, builder.expanded, builder.pruned_bound) == (2, 0, 0)
    builder.expand()
    tree = builder.tree()
    for name in ("leaf_controls", "leaf_effort", "leaf_nodes", "pieces", "piece_offset"):
        assert np.array_equal(getattr(tree, name), getattr(whole, name)), name
    assert np.array_equal(tree.leaf_qos.full(), whole.leaf_qos.full())
    for before, now in zip(kept, (grown.ends4, grown.qos.own, grown.effort, grown.path, grown.nodes)):
        assert np.array_equal(before, now)


@pytest.mark.parametrize("extend", ["default", "never"])
@pytest.mark.parametrize("K,N,deepen,kind", [(2, 3, 3, "free"), (2, 3, 3, "close"), (3, 3, 3, "close"),
                                             (2, 2, 2, "close"), (2, 2, 2, "ceiling"), (1, 3, 3, "free"),
                                             (1, 3, 2, "ceiling")])
def test_continuing_the_shorter_horizons_trees_gives_the_plans_of_growing_them_again(K, N, deepen, kind, extend,
                                                                                    monkeypatch):
    """Where the N - 1 step trees were grown in full, the exact mode continues their frontiers
    (cut by the node bound) instead of growing the first N - 1 levels again
    (``MpcTuning.continue_full``): it did so, and the plans are those of growing them again
    (the same sequences and value); where the exhaustive search fits (K N <= 4), its optimum.
    Also with the N - 1 solution followed by hovering, of no known value, instead of its best
    extension (``MpcTuning.extend_up_to`` 0; by default above 3,000 last-input combinations, K = 3
    here): the frontiers are then cut after the raise, and no best extension was searched."""
    from cosim.planners.mpc.tree.builder import TreeBuilder

    extend_up_to = 0 if extend == "never" else DEFAULT_TUNING.extend_up_to
    extensions = []
    real_extension = MpcPlanner._best_extension
    monkeypatch.setattr(MpcPlanner, "_best_extension", lambda self, *a: extensions.append(1)
                        or real_extension(self, *a))

    from .helpers import assert_exhaustive_optimum, brute_force, hilly, random_instance, scenario

    rng = np.random.default_rng(zlib.crc32(repr((K, N, deepen, kind, "continued")).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, aggregation=str(rng.choice(["worst", "mean"])), gamma=float(rng.choice([0.001, 0.05])))
    obs = random_instance(rng, sc, terrain, kind)
    continued = []
    real = TreeBuilder.continuing.__func__
    monkeypatch.setattr(TreeBuilder, "continuing", classmethod(lambda cls, *a: continued.append(1) or real(cls, *a)))
    plans = []
    searched = []  # best extensions searched, continuing and not
    for flag in (True, False):
        tuning = MpcTuning(deepen_from=deepen, continue_full=flag, extend_up_to=extend_up_to)
        plans.append(MpcPlanner(sc.problem, terrain, tuning).plan(obs))
        assert bool(continued) == flag
        searched.append(len(extensions))
        continued.clear()
        extensions.clear()
    if extend == "never" or K == 3:  # the continued horizon's known solution hovers last instead
        assert searched[0] < searched[1]
    else:
        assert searched[0] == searched[1] > 0
    for f in ("v", "omega", "u"):
        assert np.array_equal(getattr(plans[0].sequence, f), getattr(plans[1].sequence, f))
    assert plans[0].objective == pytest.approx(plans[1].objective, rel=1e-12, abs=1e-12)
    if K * N <= 4:
        assert_exhaustive_optimum(sc, plans[0], *brute_force(sc, terrain, obs))


@settings(max_examples=50, deadline=None)
@given(bounds=st.lists(st.one_of(st.sampled_from([-np.inf, -1.0, -0.0, 0.0, 0.5, np.inf, np.nan]),
                                 st.floats(-2, 2)), max_size=90))
def test_a_frame_is_sorted_as_a_stable_argsort_would(bounds):
    """``branch_and_bound._sort_best_first`` (insertion sort in place up to 64 children) orders a frame's
    children as ``np.argsort(-bounds, kind="mergesort")``: best first, ties in index order."""
    from cosim.planners.mpc.search.branch_and_bound import _sort_best_first

    b = np.array(bounds, dtype=float)
    n = len(b)
    cand = np.arange(7, 7 + n + 3, dtype=np.intp)
    bnd = np.concatenate([b, np.zeros(3)])
    order = np.argsort(-b, kind="mergesort")
    _sort_best_first(cand, bnd, n)
    assert np.array_equal(cand[:n], (7 + np.arange(n))[order])
    assert np.array_equal(bnd[:n], b[order], equal_nan=True)
    assert np.array_equal(cand[n:], 7 + np.arange(n, n + 3))  # the rest of the frame untouched


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6), share=st.floats(0.0, 1.0))
def test_state_slots_number_states_as_unique_rows_groups_them(seed, share):
    """Parents in the same state share a slot, others do not (-0.0 is 0.0, as for
    ``hypotheses.unique_rows``)."""
    from cosim.planners.mpc.hypotheses import unique_rows
    from cosim.planners.mpc.tree.grow import state_slots

    rng = np.random.default_rng(seed)
    ends = rng.integers(0, 3, (60, 4)).astype(float)
    ends[rng.uniform(size=ends.shape) < share * 0.3] = -0.0
    parents = np.sort(rng.choice(60, size=30, replace=False)).astype(np.intp)
    slots = state_slots(ends, parents)
    groups = unique_rows(ends[parents])[1]
    assert np.array_equal(slots[:, None] == slots[None, :], groups[:, None] == groups[None, :])
    assert slots.max() + 1 == groups.max() + 1 and slots[0] == 0


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_compiled_standing_qos_equals_the_plain_one(seed):
    """The QoS of frontier nodes that hover from their end states (raising the floor) is
    ``hypotheses.node_qos`` of those positions at each later sample."""
    from cosim.planners.mpc.hypotheses import node_qos
    from cosim.planners.mpc.tree.builder import TreeBuilder

    rng, terrain, sc, problem, obs, planner, targets = _one_uav_case(seed, N=3)
    builder = TreeBuilder(obs.uavs[0], planner.controls, problem, terrain, targets, planner.n_sub)
    builder.expand()
    first = builder.level * sc.planner.samples_per_step
    fast = builder.standing_qos(first)
    S = len(targets.positions)
    plain = np.stack([node_qos(builder.ends.position(), targets.sample(s, terrain), terrain, problem.cone_angle,
                               sc.objective.c, problem.line_of_sight) for s in range(first, S)], axis=1)
    assert fast.shape == plain.shape == (len(builder.effort), S - first, targets.count)
    np.testing.assert_allclose(fast, plain, rtol=1e-13, atol=0)
    assert np.array_equal(fast > -sc.objective.c, plain > -sc.objective.c)  # seen alike


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 10**6), large=st.booleans(), rounds=st.integers(1, 3))
def test_a_frontiers_optimistic_qos_is_its_qos_then_the_reachable_bound_across_cuts(seed, large, rounds):
    """A frontier's optimistic QoS (``TreeBuilder.optimistic``), by reference through the
    frontier's own table when large (``MpcTuning.tiered_from`` lowered to every frontier) or whole:
    after each cut of the frontier (``prune``, in place) it is the frontier's QoS so far
    followed by the reachable-set bound from its end states, row for row, and a cut keeps
    the rows it had for the nodes kept."""
    import cosim.planners.mpc.tree.builder as tree
    from cosim.planners.mpc.bounds.reachable import optimistic_qos

    rng, terrain, sc, problem, obs, planner, targets = _one_uav_case(seed, N=3)
    times = obs.sample_times
    tuning = MpcTuning(tiered_from=0 if large else 10**12)  # (read as the builder grows and cuts)
    builder = tree.TreeBuilder(obs.uavs[0], planner.controls, problem, terrain, targets, planner.n_sub, tuning)
    builder.expand()
    builder.expand()
    for _ in range(rounds):
        opt = builder.optimistic(times)
        assert opt.tiered == large
        before = opt.full().copy()
        plain = optimistic_qos(builder.qos, builder.ends, times, targets, problem).full()
        assert np.array_equal(before, plain)
        keep = rng.uniform(size=len(builder.effort)) < 0.6
        builder.prune(lambda k, qos, cost, ends, path, keep=keep: keep)
        after = builder.optimistic(times)
        assert after.tiered == large and len(builder.effort) == int(keep.sum())
        assert np.array_equal(after.full(), before[keep])


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_early_exit_sight_lines_decide_like_the_exact_minimum(seed):
    """Random segments from the air to the ground, along grid lines, through grid nodes,
    vertical, and leaving the grid."""
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    n = 400
    a = np.column_stack([rng.uniform(-5, 125, n), rng.uniform(-5, 125, n), rng.uniform(0, 60, n)])
    b = np.column_stack([rng.uniform(0, 120, n), rng.uniform(0, 120, n), np.zeros(n)])
    b[:, 2] = terrain.height(b[:, 0], b[:, 1]) + rng.choice([0.0, 0.5, -0.5], n)
    special = rng.integers(0, 4, n)
    a[special == 1, 0] = b[special == 1, 0]  # along a grid column when b is on one
    b[special == 1, 0] = np.round(b[special == 1, 0] / terrain.dx) * terrain.dx
    a[special == 1, 0] = b[special == 1, 0]
    a[special == 2, :2] = np.round(a[special == 2, :2] / terrain.dx) * terrain.dx  # through nodes
    b[special == 2, :2] = np.round(b[special == 2, :2] / terrain.dx) * terrain.dx
    a[special == 3, :2] = b[special == 3, :2]  # vertical
    plain = terrain.line_of_sight(a, b)
    fast = np.array([segment_visible(terrain.heights, float(terrain.x0), float(terrain.y0), float(terrain.dx),
                                     float(terrain.dy), *a[i], *b[i], LOS_TOLERANCE) for i in range(n)])
    assert np.array_equal(plain, fast)
    assert 0 < plain.sum() < n


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_the_terrain_shortcut_decides_like_the_sampled_check(seed):
    """Pieces high above the hills, grazing them and below them; and the block maxima
    bound the surface at dense points."""
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario()
    cs = control_set(sc.limits, sc.planner.levels)
    m = 500
    k = rng.integers(len(cs.v), size=m)
    x, y = rng.uniform(-3, 123, m), rng.uniform(-3, 123, m)
    inside = (x >= 0) & (x <= 120) & (y >= 0) & (y <= 120)
    ground = np.where(inside, terrain.height(np.clip(x, 0, 120), np.clip(y, 0, 120)), 0.0)
    z = ground + sc.constraints.terrain_margin + rng.choice([0.01, 0.5, 3.0, 30.0], m)
    starts = np.column_stack([x, y, z, rng.uniform(-3, 3, m)])
    ctl = np.column_stack([cs.v, cs.omega, cs.u])[k]
    args = (terrain.heights, float(terrain.x0), float(terrain.y0), float(terrain.dx), float(terrain.dy))
    n = 60
    plain = pieces_clear_of_terrain(starts, ctl, 1.0, n, *args, terrain.max_slope, sc.constraints.terrain_margin)
    fast = np.array([piece_clear_fast(starts[i], ctl[i], 1.0, n, terrain.heights, terrain.blocks, BLOCK, *args[1:],
                                      terrain.max_slope, sc.constraints.terrain_margin) for i in range(m)])
    assert np.array_equal(plain, fast)
    assert 0 < plain.sum() < m
    px, py = rng.uniform(0, 120, 2000), rng.uniform(0, 120, 2000)
    r = rng.uniform(0, 8, 2000)
    ny, nx = terrain.heights.shape
    top = np.array([highest_under(terrain.blocks, BLOCK, 0.0, 0.0, terrain.dx, terrain.dy, nx, ny,
                                  max(px[i] - r[i], 0.0), max(py[i] - r[i], 0.0), min(px[i] + r[i], 120.0),
                                  min(py[i] + r[i], 120.0)) for i in range(2000)])
    assert (terrain.height(px, py) <= top).all()


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6), aggregation=st.sampled_from(["worst", "mean"]))
def test_compiled_tree_aggregates_equal_their_numpy_definition(seed, aggregation):
    """``groups.tree_aggregates`` (what the bounds need of a tree) against the numpy formulas,
    with hypotheses of weight 0 among them, on a table of one tier and on the same QoS held
    by reference to parents (``qos_table.QosTable``, a tree's last level)."""
    from cosim.model.objective import aggregate_flat
    from cosim.planners.mpc.bounds.objective import bound_values, exact_values
    from cosim.planners.mpc.bundles import Fixed, Free, Rows, Weights, plain
    from cosim.planners.mpc.qos_table import QosTable
    from cosim.planners.mpc.search.groups import aggregate_groups, tree_aggregates

    rng = np.random.default_rng(seed)
    n, S, L = int(rng.integers(1, 60)), int(rng.integers(1, 5)), int(rng.integers(0, 4))
    counts = rng.integers(1, 4, L)
    H = int(counts.sum())
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.intp) if L else np.zeros(0, np.intp)
    weights = rng.uniform(0.1, 1.0, H) * (rng.uniform(size=H) > 0.2)
    c, beta = 0.1, float(rng.uniform(0, 0.5))
    q = np.where(rng.uniform(size=(n, S, H)) < 0.6, -c, rng.uniform(0.01, 0.2, (n, S, H)))
    w = rng.uniform(0.5, 1.5, S)
    cost = rng.uniform(0, 0.1, n)
    P = int(rng.integers(0, S))  # the first P samples by reference to one of m parents
    m = int(rng.integers(1, 6))
    prefix = np.where(rng.uniform(size=(m, P, H)) < 0.6, -c, rng.uniform(0.01, 0.2, (m, P, H)))
    parent = rng.integers(0, m, n).astype(np.intp)
    table = QosTable.below(prefix, parent, q[:, P:])
    q[:, :P] = prefix[parent]
    np.testing.assert_array_equal(table.full(), q)
    p = np.einsum("nsh,s->nh", q, w)
    np.testing.assert_array_equal(table.weighted(w), p)  # the same sums, bit for bit
    # given the pairwise terms, or (H > 1) computing them in the same pass: einsum's bits
    given = [p] + ([np.zeros((0, H))] if H > 1 else [])
    out = [tree_aggregates(*t.kernel, pp, cost, w, starts, weights, aggregation == "worst", beta, c)
           for t in (QosTable.whole(q), table) for pp in given]
    for a in out[1:]:
        for x, y in zip(out[0], a):
            np.testing.assert_array_equal(x, y)
    # the kernels that read a table give the same bits for both forms
    cands = rng.permutation(n).astype(np.intp)
    q_fix = np.where(rng.uniform(size=(S, H)) < 0.5, -np.inf, rng.uniform(0.01, 0.2, (S, H)))
    b_fix, q_free = rng.uniform(0, 0.1, H), rng.uniform(0.01, 0.2, (S, H))
    free = Free(q_free, rng.uniform(0, 0.1, H), 0.01, rng.uniform(0, 1, L), 0.02)
    fixed = Fixed(q_fix, b_fix, 0.01)
    kw = Weights(w, starts, weights, aggregation == "worst", beta, 1.0, c)
    for t in (table, QosTable.whole(q)):
        qp, par, own = t.kernel
        np.testing.assert_array_equal(exact_values(*plain(fixed, qp, par, Rows(own, p, cost), cands, kw)),
                                      exact_values(*plain(fixed, None, None, Rows(q, p, cost), cands, kw)))
        np.testing.assert_array_equal(bound_values(*plain(fixed, free, qp, par, Rows(own, p, cost), cands, kw)),
                                      bound_values(*plain(fixed, free, None, None, Rows(q, p, cost), cands, kw)))
        bounds = np.unique(np.concatenate([[0, n], rng.integers(0, n, 3)])).astype(np.intp)
        for a, b in zip(aggregate_groups(*t.kernel, p, cost, bounds), aggregate_groups(None, None, q, p, cost, bounds)):
            np.testing.assert_array_equal(a, b)
    q_max, b_max, e_min, alone, gain, own, pairwise = out[-1]
    np.testing.assert_array_equal(pairwise, p)

    def best(b):
        return np.maximum.reduceat(b, starts, axis=-1) if L else np.zeros(b.shape[:-1] + (0,))

    np.testing.assert_array_equal(q_max, q.max(axis=0))
    np.testing.assert_array_equal(b_max, p.max(axis=0))
    assert e_min == cost.min()
    np.testing.assert_allclose(alone, aggregate_flat(p, p, starts, weights, aggregation)[0].max(axis=0), rtol=1e-12)
    np.testing.assert_allclose(gain, best(np.einsum("nsh,s->nh", np.maximum(q + c, 0.0), w)).max(axis=0), rtol=1e-12)
    assert own == pytest.approx(float((beta * best(p).sum(axis=-1) - cost).max()), rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("K,n_leaves,seed,walk", [
    (K, n, seed, walk) for (K, n, seed) in [(2, 300, 0), (2, 300, 1), (2, 300, 2), (3, 40, 3), (3, 40, 4)]
    for walk in ("siblings", "plain", "pairs") if walk != "pairs" or K == 2])
def test_the_compiled_joint_search_equals_a_plain_search_over_every_combination(K, n_leaves, seed, walk,
                                                                                 monkeypatch):
    """``branch_and_bound.joint_search`` through trees of three levels (two levels of groups), from no
    incumbent, with and without the sibling bounds (``MpcTuning.share_siblings``), and for two
    UAVs ``two_trees.pair_search``: the best value over every combination of leaves that keeps
    (3), and the lexicographically first such combination (every tie among them checked)."""
    import itertools

    from cosim.planners.mpc.search import joint as search_module
    from cosim.planners.mpc.search.joint import JointSearch

    tuning = MpcTuning(share_siblings=walk != "plain", pair_search_from=0.0 if walk == "pairs" else 2.0)
    used = []
    real_pairs = search_module.pair_search
    monkeypatch.setattr(search_module, "pair_search", lambda *a: used.append(1) or real_pairs(*a))
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.tree.builder import build_tree

    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=3, K=K, aggregation=str(rng.choice(["worst", "mean"])), gamma=float(rng.choice([0.0, 0.01])))
    obs = random_instance(rng, sc, terrain, "close" if seed % 2 else "free")
    planner = MpcPlanner(sc.problem, terrain)
    targets = Targets.from_observation(obs)
    trees = []
    for i in range(K):
        full = build_tree(obs.uavs[i], planner.controls, sc.problem, terrain, targets, planner.n_sub)
        rows = np.sort(rng.choice(len(full.leaf_effort), size=min(n_leaves, len(full.leaf_effort)), replace=False))
        trees.append(full.rows(rows))
    search = JointSearch(trees, targets, obs.sample_weights, sc.problem, [0] * K, tuning)
    search.static_bounds(0)  # (the pair search is chosen where these are known)
    search.run()
    assert bool(used) == (walk == "pairs")
    # plain: every combination, its exact value (7) and (3) pair by pair
    best, first = -np.inf, None
    for combo in itertools.product(*[range(len(t.leaf_effort)) for t in trees]):
        value = float(search.exact([(i, combo[i]) for i in range(K - 1)], K - 1, np.array([combo[-1]]))[0])
        if first is not None and value < best - 1e-12 * (1 + abs(best)):
            continue
        if not all(search.separated_from([j], [combo[j]], i, np.array([combo[i]]))[0]
                   for i in range(K) for j in range(i)):
            continue
        if first is None or value > best + 1e-12 * (1 + abs(best)):
            best, first = value, combo
    assert search.best_value == pytest.approx(best, abs=1e-12)
    assert search.best == first
    assert search.expanded < np.prod([len(t.leaf_effort) for t in trees])  # the groups cut something


def test_the_sibling_bounds_keep_the_exact_search_and_save_work(monkeypatch):
    """From a best-response incumbent on whole trees (N = 3, 18 inputs), the exact search
    with the sibling bounds (a UAV's nodes bounded once for every leaf of the previous
    UAV's group) finds the same sequences and value as without them, with fewer
    evaluations in all (the sibling bounds counted among them)."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.search.joint import JointSearch
    from cosim.planners.mpc.tree.builder import build_tree

    work = {True: 0, False: 0}
    for seed, K in [(11, 2), (12, 2), (13, 2), (14, 3)]:
        rng = np.random.default_rng(seed)
        terrain = hilly(rng)
        sc = scenario(N=3, K=K, aggregation=str(rng.choice(["worst", "mean"])), gamma=0.01)
        obs = random_instance(rng, sc, terrain, "free")
        planner = MpcPlanner(sc.problem, terrain)
        targets = Targets.from_observation(obs)
        trees = [build_tree(obs.uavs[i], planner.controls, sc.problem, terrain, targets, planner.n_sub)
                 for i in range(K)]
        found = {}
        for share in (True, False):
            search = JointSearch(trees, targets, obs.sample_weights, sc.problem,
                                 [planner._hover_leaf(t) for t in trees], MpcTuning(share_siblings=share))
            search.incumbent(rounds=1)
            before = search.expanded
            search.run()
            found[share] = (search.best, search.best_value)
            work[share] += search.expanded - before
        assert found[True][0] == found[False][0]
        assert found[True][1] == pytest.approx(found[False][1], rel=1e-12)
    assert work[True] < work[False]


@pytest.mark.parametrize("tiered", [False, True])
@pytest.mark.parametrize("seed", [21, 22, 24])
def test_the_pair_search_finds_the_walks_solution_on_whole_trees(seed, tiered, monkeypatch):
    """Two whole trees (N = 3, 18 inputs, up to 5,832 leaves each), from a best-response
    incumbent or none, with every leaf's QoS held in full or through its parent
    (``MpcTuning.tiered_from``): ``two_trees.pair_search`` finds the sequences and value of the
    walk of ``branch_and_bound.joint_search`` (itself held to the exhaustive search above), and its
    sibling bounds cut nodes."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.search.joint import JointSearch
    from cosim.planners.mpc.tree.builder import build_tree

    tiered_from = 0 if tiered else DEFAULT_TUNING.tiered_from
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=3, K=2, sps=int(rng.choice([1, 2])), aggregation=str(rng.choice(["worst", "mean"])),
                  gamma=float(rng.choice([0.0, 0.001, 0.01])))
    obs = random_instance(rng, sc, terrain, "close" if seed % 2 else "free")
    planner = MpcPlanner(sc.problem, terrain)
    targets = Targets.from_observation(obs)
    trees = [build_tree(obs.uavs[i], planner.controls, sc.problem, terrain, targets, planner.n_sub,
                        tuning=MpcTuning(tiered_from=tiered_from)) for i in range(2)]
    assert all(t.leaf_qos.tiered == tiered for t in trees)
    for rounds in (0, 1):
        found = {}
        for walk in ("pairs", "walk"):
            hover = [planner._hover_leaf(t) for t in trees]
            search = JointSearch(trees, targets, obs.sample_weights, sc.problem, hover,
                                 MpcTuning(pair_search_from=0.0 if walk == "pairs" else 2.0))
            if rounds:
                search.incumbent(rounds=rounds)
            search.static_bounds(0)
            before = search.pruned_bound
            search.run()
            found[walk] = (search.best, search.best_value, search.pruned_bound - before)
        assert found["pairs"][0] == found["walk"][0]
        assert found["pairs"][1] == pytest.approx(found["walk"][1], rel=1e-12, abs=1e-15)
        assert found["pairs"][2] > 0
    # from an incumbent just below the optimum (or tied with it, on a later pair of
    # leaves): a bound too low anywhere on the way to the optimum would cut it
    optimum, value = found["walk"][0], found["walk"][1]
    hover = tuple(planner._hover_leaf(t) for t in trees)
    for below, start in [(1e-4, hover), (0.0, tuple(len(t.leaf_effort) - 1 for t in trees))]:
        if start == optimum:
            continue
        search = JointSearch(trees, targets, obs.sample_weights, sc.problem, list(start),
                             MpcTuning(pair_search_from=0.0))
        search.best, search.best_value = start, value - below
        search.static_bounds(0)
        search.run()
        assert search.best == optimum


@pytest.mark.parametrize("seed,shape", [(seed, shape) for shape in ("two steps", "uneven", "ties")
                                        for seed in range(31, 35)])
def test_the_pair_search_equals_every_combination_of_two_whole_trees(seed, shape, monkeypatch):
    """Two whole trees, from no incumbent and from one just below the optimum or tied with
    it on the last pair of leaves: ``two_trees.pair_search`` finds the best value over every
    pair of leaves that keeps (3) and the lexicographically first such pair.  Shapes: N = 2
    (up to 18 leaves per group, so the sibling bounds are taken); N = 3 with UAV 0's tree
    cut to one first input (its first level does not split, so UAV 0 reaches its leaves
    a level before UAV 1 and UAV 1's groups get sibling bounds too); N = 2 without
    vehicles and gamma = 0 (every feasible pair is worth 0: the first one wins)."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.search.joint import JointSearch
    from cosim.planners.mpc.tree.builder import build_tree

    pairs = MpcTuning(pair_search_from=0.0)
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=3 if shape == "uneven" else 2, K=2, sps=int(rng.choice([1, 2])),
                  aggregation=str(rng.choice(["worst", "mean"])),
                  gamma=0.0 if shape == "ties" else float(rng.choice([0.0, 0.001, 0.01])))
    obs = random_instance(rng, sc, terrain, "close" if seed % 2 else "free")
    if shape == "ties":
        obs = dataclasses.replace(obs, predictions=())
    planner = MpcPlanner(sc.problem, terrain)
    targets = Targets.from_observation(obs)
    trees = [build_tree(obs.uavs[i], planner.controls, sc.problem, terrain, targets, planner.n_sub) for i in range(2)]
    if shape == "uneven":
        first_inputs = trees[0].leaf_controls[:, 0]
        trees[0] = trees[0].rows(np.flatnonzero(first_inputs == first_inputs[0]))
    n0, n1 = (len(t.leaf_effort) for t in trees)
    plain = JointSearch(trees, targets, obs.sample_weights, sc.problem, [0, 0])
    if shape == "uneven":
        assert len(plain._groups(0)[0]) < len(plain._groups(1)[0])
    # plain: every pair, leaf 0 by leaf 0, in lexicographic order
    best, first = -np.inf, None
    for a in range(n0):
        values = plain.exact([(0, a)], 1, np.arange(n1))
        ok = plain.separated_from([0], [a], 1, np.arange(n1))
        b = -1
        while True:  # the next pair of this row that beats the best so far, if any
            later = np.flatnonzero(ok[b + 1:] & ((values[b + 1:] > best + 1e-12 * (1 + abs(best)))
                                                 if first is not None else True))
            if len(later) == 0:
                break
            b += 1 + int(later[0])
            best, first = float(values[b]), (a, b)
    if shape == "ties":
        assert best == 0.0
    for start in [None, (best - 1e-4, (0, 0)), (best, (n0 - 1, n1 - 1))]:
        search = JointSearch(trees, targets, obs.sample_weights, sc.problem, [0, 0], pairs)
        if start is not None:
            search.best_value, search.best = start
        search.static_bounds(0)
        search.run()
        assert search.best == first
        assert search.best_value == pytest.approx(best, abs=1e-12)


@pytest.mark.parametrize("K,seed,tables", [(2, 0, "whole"), (2, 5, "tiered"), (3, 0, "mixed"), (3, 7, "whole"),
                                           (4, 0, "tiered"), (4, 8, "mixed")])
def test_the_compiled_incumbent_is_the_plain_loop_one_candidate_at_a_time(K, seed, tables, monkeypatch):
    """``JointSearch.incumbent`` (``branch_and_bound.best_responses``, compiled) gives the solution, value,
    and ``expanded`` and ``checked`` counters of the plain loop of best responses, one
    candidate at a time, each checked against the other UAVs until one fails, on UAVs that
    start close together (so that (3) rejects candidates), for 0, 1 and 4 rounds, with the
    leaves' QoS held whole, through their parents (``MpcTuning.tiered_from``), or one tree each
    way, under both aggregations over a vehicle's hypotheses."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.search.joint import JointSearch
    from cosim.planners.mpc.tree.builder import build_tree

    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=2, K=K, gamma=0.0, aggregation="mean" if seed in (0, 5) else "worst")
    obs = random_instance(rng, sc, terrain, "close")
    planner = MpcPlanner(sc.problem, terrain)
    targets = Targets.from_observation(obs)
    trees = []
    for i in range(K):
        tiered = tables == "tiered" or (tables == "mixed" and i % 2 == 1)
        tuning = MpcTuning(tiered_from=0 if tiered else 10 ** 9)
        trees.append(build_tree(obs.uavs[i], planner.controls, sc.problem, terrain, targets, planner.n_sub,
                                tuning=tuning))
        assert trees[-1].leaf_qos.tiered == tiered
    start = [planner._hover_leaf(t) for t in trees]
    rejected = 0
    for rounds in (0, 1, 4):
        search = JointSearch(trees, targets, obs.sample_weights, sc.problem, start)
        search.incumbent(rounds=rounds)
        # plain: the loop one candidate at a time, with its own counters
        plain = JointSearch(trees, targets, obs.sample_weights, sc.problem, start)
        current = list(start)
        value = float(plain.values(current, 0, np.array([current[0]]))[0])
        for _ in range(rounds):
            changed = False
            for m in range(K):
                cands = np.arange(len(trees[m].leaf_effort))
                vals = plain.values(current, m, cands)
                plain.expanded += len(cands)
                for idx in np.lexsort((cands, -vals)):
                    if vals[idx] <= value + plain.eps(value):
                        break
                    order = [i for i in range(K) if i != m]
                    if plain.separated_from(order, [current[i] for i in order], m, np.array([idx]))[0]:
                        current[m], value, changed = int(idx), float(vals[idx]), True
                        break
                    rejected += 1
            if not changed:
                break
        assert search.best == tuple(current)
        assert search.best_value == value
        assert (search.expanded, search.checked) == (plain.expanded, plain.checked)
    assert rejected > 0  # (3) rejected candidates
