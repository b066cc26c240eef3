"""The MPC planner (OS) against a plain exhaustive search; feasibility; ties; loud failures."""

from __future__ import annotations

import dataclasses
import zlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.model.terrain import Terrain
from cosim.model.uav import (
    UavState,
    control_set,
    sample_piece,
    separation_ok,
    state_violations,
    step,
    substeps,
    terrain_ok,
)
from cosim.planners import Observation, PlannerError
from cosim.planners.mpc import DEFAULT_TUNING, MpcPlanner, MpcTuning
from cosim.traffic.predict import VehiclePrediction

from .helpers import (
    BASE,
    assert_exhaustive_optimum,
    brute_force,
    exhaustive_case,
    hilly,
    joint_row,
    random_instance,
    scenario,
)
from .references import search_values_reference

CASES = [(K, N, sps, agg, kind) for (K, N) in [(2, 2), (1, 3), (3, 1)] for sps in (1, 2)
         for agg in ("worst", "mean") for kind in ("free", "ceiling", "close")]
#: (deepen_from,): the default, then the trees cut against the shorter horizon on small cases
PATHS = ((DEFAULT_TUNING.deepen_from,), (2,))


#: the exhaustive cases as the planner runs them, and those of two UAVs again with every exact
#: joint search over pairs of nodes (``two_trees.pair_search``, ``two_trees`` True)
WALKS = [(*case, paths, pairs) for case in CASES for paths in PATHS
         for pairs in ((False, True) if case[0] == 2 else (False,))]


@pytest.mark.parametrize("K,N,sps,aggregation,kind,paths,pairs", WALKS)
def test_optimum_equals_exhaustive_search(K, N, sps, aggregation, kind, paths, pairs, monkeypatch):
    used = []
    tuning = MpcTuning(deepen_from=paths[0], pair_search_from=0.0 if pairs else DEFAULT_TUNING.pair_search_from)
    if pairs:
        from cosim.planners.mpc.search import joint as search_module
        real = search_module.pair_search
        monkeypatch.setattr(search_module, "pair_search", lambda *a: used.append(1) or real(*a))
    rng = np.random.default_rng(zlib.crc32(repr((K, N, sps, aggregation, kind)).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, sps=sps, aggregation=aggregation, gamma=float(rng.choice([0.0, 0.001, 0.05])))
    obs = random_instance(rng, sc, terrain, kind)
    values, combos, seqs = brute_force(sc, terrain, obs)
    result = MpcPlanner(sc.problem, terrain, tuning).plan(obs)
    best = values.max()
    assert np.isfinite(best)
    assert result.objective == pytest.approx(best, abs=1e-9)
    # the chosen sequence is feasible and attains that value in the exhaustive table
    controls = control_set(sc.limits, sc.planner.levels)
    chosen = []
    for i in range(K):
        seq = result.sequence
        idx = [int(np.flatnonzero((controls.v == seq.v[i, k]) & (controls.omega == seq.omega[i, k])
                                  & (controls.u == seq.u[i, k]))[0]) for k in range(N)]
        chosen.append(int(np.flatnonzero((seqs == idx).all(axis=1))[0]))
    row = int(np.flatnonzero((combos == chosen).all(axis=1))[0])
    assert values[row] == pytest.approx(best, abs=1e-9)
    assert sum(result.terms[:2]) - result.terms[2] == pytest.approx(result.objective, abs=1e-9)
    if kind == "ceiling":
        assert result.counters.pruned_altitude > 0
    if kind == "close" and K > 1:
        assert result.counters.pruned_separation + result.counters.pruned_bound > 0
    assert bool(used) == pairs


@pytest.mark.parametrize("paths", PATHS)
@pytest.mark.parametrize("K,N,kind", [(2, 2, "far"), (1, 3, "far"), (3, 1, "far"), (2, 1, "far"), (1, 2, "far")])
def test_with_the_terminal_term_the_optimum_equals_exhaustive_search(K, N, kind, paths):
    """The terminal term enters every bound, so the exact mode stays exact for the extended
    objective (the exhaustive search evaluates it from its definition)."""
    rng = np.random.default_rng(zlib.crc32(repr((K, N, kind, "terminal", paths)).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, gamma=0.001, terminal=float(rng.choice([1.0, 5.0])))
    obs = random_instance(rng, sc, terrain, kind)
    values, combos, seqs = brute_force(sc, terrain, obs)
    plain, _, _ = brute_force(dataclasses.replace(sc, objective=dataclasses.replace(sc.objective, terminal=0.0)),
                              terrain, obs)
    assert (values[np.isfinite(values)] < plain[np.isfinite(plain)]).any(), "the instance leaves the term at 0"
    result = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=paths[0])).plan(obs)
    assert result.objective == pytest.approx(values.max(), abs=1e-9)
    # the reported terminal cost is the exhaustive one of the chosen sequences
    row = joint_row(sc, result, combos, seqs)
    assert result.terminal == pytest.approx(plain[row] - values[row], abs=1e-9)
    assert sum(result.terms[:2]) - result.terms[2] - result.terminal == pytest.approx(result.objective, abs=1e-9)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10**6), paths=st.sampled_from(PATHS))
def test_optimum_equals_exhaustive_search_property(seed, paths):
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=2, K=2, aggregation=str(rng.choice(["worst", "mean"])), gamma=float(rng.uniform(0, 0.05)))
    obs = random_instance(rng, sc, terrain, str(rng.choice(["free", "ceiling", "close"])))
    values, _, _ = brute_force(sc, terrain, obs)
    result = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=paths[0])).plan(obs)
    assert result.objective == pytest.approx(values.max(), abs=1e-9)


@pytest.mark.parametrize("tiered", [False, True])
@pytest.mark.parametrize("paths", PATHS)
def test_ties_go_to_the_lexicographically_first_sequence(paths, tiered):
    """No vehicles and gamma = 0: every feasible sequence is worth 0; the first one wins
    (also with the last levels held by reference, ``MpcTuning.tiered_from``)."""
    tiered_from = 0 if tiered else DEFAULT_TUNING.tiered_from
    rng = np.random.default_rng(3)
    terrain = hilly(rng)
    sc = scenario(N=2, K=2, gamma=0.0)
    obs = random_instance(rng, sc, terrain, "free")
    obs = dataclasses.replace(obs, predictions=())
    values, combos, seqs = brute_force(sc, terrain, obs)
    first = combos[int(np.flatnonzero(np.isfinite(values))[0])]
    result = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=paths[0], tiered_from=tiered_from)).plan(obs)
    controls = control_set(sc.limits, sc.planner.levels)
    for i in range(2):
        expect = controls[seqs[first[i]]]
        assert np.array_equal(result.sequence.v[i], expect.v) and np.array_equal(result.sequence.u[i], expect.u)
        assert np.array_equal(result.sequence.omega[i], expect.omega)
    again = MpcPlanner(sc.problem, terrain, MpcTuning(tiered_from=tiered_from)).plan(obs)
    assert np.array_equal(again.sequence.v, result.sequence.v)


#: the exhaustive cases of two levels or more (one level has no earlier samples to refer to)
#: with every last level held by reference (``MpcTuning.tiered_from`` = 0), half of them again
#: with that level searched in parts
TIERED_CASES = [(c, parts) for parts in (False, True) for c in [c for c in CASES if c[1] >= 2][::1 + parts]]


@pytest.mark.parametrize("case,parts", TIERED_CASES)
def test_with_the_last_levels_held_by_reference_the_optimum_is_the_exhaustive_one(case, parts, monkeypatch):
    """Leaves holding their last piece's QoS only, the rest through their parents, and
    frontiers their optimistic QoS at the later samples through their own table
    (``qos_table.QosTable``; lowered from 500 k children to every tree here): the plan is the
    exhaustive optimum, also with the last level in parts, and such tables were searched."""
    from cosim.planners.mpc.qos_table import QosTable

    K, N, sps, aggregation, kind = case
    tuning = MpcTuning(tiered_from=0)
    if parts:
        tuning = MpcTuning(tiered_from=0, chunked_from=1, children_per_chunk=2 * 18, deepen_from=2)
    made = []
    real = QosTable.below.__func__

    def spy(cls, prefix, parent, own):
        table = real(cls, prefix, parent, own)
        made.append(table.tiered)
        return table

    monkeypatch.setattr(QosTable, "below", classmethod(spy))
    followed = []
    real_followed = QosTable.followed_by
    monkeypatch.setattr(QosTable, "followed_by", lambda self, later: followed.append(1) or real_followed(self, later))
    rng = np.random.default_rng(zlib.crc32(repr((case, parts, "tiered")).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, sps=sps, aggregation=aggregation, gamma=float(rng.choice([0.0, 0.001, 0.05])))
    obs = random_instance(rng, sc, terrain, kind)
    values, combos, seqs = brute_force(sc, terrain, obs)
    # the parts need a known solution (the cuts against the shorter horizon); without them
    # the whole trees (N = 2) keep every frontier node, so the leaves' parents differ
    result = MpcPlanner(sc.problem, terrain, tuning).plan(obs)
    assert any(made)
    # growing against a known solution, the frontiers' optimistic QoS is held by reference too
    assert bool(followed) == (parts or N >= DEFAULT_TUNING.deepen_from)
    assert result.objective == pytest.approx(values.max(), abs=1e-9)
    assert values[joint_row(sc, result, combos, seqs)] == pytest.approx(values.max(), abs=1e-9)
    assert sum(result.terms[:2]) - result.terms[2] == pytest.approx(result.objective, abs=1e-9)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_hover_keeps_the_tree_non_empty(seed):
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=3, K=1)
    obs = random_instance(rng, sc, terrain, str(rng.choice(["free", "ceiling"])))
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.tree.builder import build_tree

    controls = control_set(sc.limits, sc.planner.levels)
    tree = build_tree(obs.uavs[0], controls, sc.problem, terrain, Targets.from_observation(obs),
                      substeps(sc.planner.h, sc.limits, sc.constraints, terrain))
    hover = int(np.flatnonzero((controls.v == 0) & (controls.omega == 0) & (controls.u == 0))[0])
    assert any((row == hover).all() for row in tree.leaf_controls)


def test_infeasible_current_state_fails_loudly():
    rng = np.random.default_rng(5)
    terrain = hilly(rng)
    sc = scenario(N=1, K=2)
    obs = random_instance(rng, sc, terrain, "free")
    bad = UavState.of(obs.uavs.x, obs.uavs.y, [sc.constraints.z_max + 1.0, obs.uavs.z[1]], obs.uavs.heading)
    with pytest.raises(PlannerError, match=r"UAV 0 breaks \(2\) altitude band \(margin -1.000 m\)"):
        MpcPlanner(sc.problem, terrain).plan(dataclasses.replace(obs, uavs=bad))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_compiled_separation_check_decides_like_the_plain_one(seed):
    from cosim.planners.mpc.constraints import pieces_separated

    rng = np.random.default_rng(seed)
    sc = scenario()
    cs = control_set(sc.limits, sc.planner.levels)
    m = 300
    ka = rng.integers(len(cs.v), size=m)
    kb = int(rng.integers(len(cs.v)))
    a = UavState.of(rng.uniform(-12, 12, m), rng.uniform(-12, 12, m), rng.uniform(14, 22, m), rng.uniform(-3, 3, m))
    b = UavState.of(0.0, 0.0, 18.0, float(rng.uniform(-3, 3)))
    n = int(rng.integers(5, 120))
    plain = separation_ok(sample_piece(a, cs[ka], 1.0, n), cs[ka], sample_piece(b, cs[kb], 1.0, n), cs[kb], 1.0,
                          sc.constraints)
    fast = pieces_separated(np.column_stack([a.x, a.y, a.z, a.heading]), np.column_stack([cs.v, cs.omega, cs.u])[ka],
                            np.array([0.0, 0.0, 18.0, float(b.heading)]),
                            np.array([cs.v[kb], cs.omega[kb], cs.u[kb]]), 1.0, n, sc.constraints.safe_distance)
    assert np.array_equal(plain, fast)
    assert 0 < plain.sum() < m


def test_node_budget_reports_a_true_optimality_gap():
    """With a budget the search may stop early; the reported gap covers the true shortfall,
    the bound is above the optimum, and the stop reason says whether the budget bound."""
    stops = set()
    for seed in (11, 1, 3):
        rng = np.random.default_rng(seed)
        terrain = hilly(rng)
        sc = scenario(N=2, K=3 if seed != 11 else 2, aggregation="worst", gamma=0.001)
        obs = random_instance(rng, sc, terrain, "free")
        exact = MpcPlanner(sc.problem, terrain).plan(obs)
        assert exact.gap == 0.0 and exact.stop == "optimal" and exact.bound == exact.objective
        limited = dataclasses.replace(sc, planner=dataclasses.replace(sc.planner, max_expanded=1))
        result = MpcPlanner(limited.problem, terrain).plan(obs)
        assert result.objective <= exact.objective + 1e-12
        assert exact.objective - result.objective <= result.gap + 1e-12
        assert result.bound >= exact.objective - 1e-12
        if result.stop == "optimal":
            assert result.gap == 0.0 and result.objective == pytest.approx(exact.objective, abs=1e-12)
        stops.add(result.stop)
    assert "budget" in stops  # instances 1 and 3 need more than one joint node


@settings(max_examples=4, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_full_mpc_runs_never_break_the_constraints(seed, tmp_path_factory):
    """Property: over random terrains and initial states, whole closed-loop MPC runs keep (2)-(4)."""
    from cosim.model.dem import generate_hills, save_geotiff
    from cosim.observers.metrics import MetricsObserver
    from cosim.sim.loop import run

    from .helpers import straight_scenario

    tmp = tmp_path_factory.mktemp("prop")
    rng = np.random.default_rng(seed)
    base = straight_scenario(tmp)
    terrain = generate_hills(seed=seed, bounds=(-50.0, -100.0, 650.0, 100.0), cell=5.0, n_hills=25,
                             valleys=[[(0.0, 0.0), (600.0, 0.0)]], valley_floor=6.0, valley_slope=1.0)
    save_geotiff(terrain, tmp / "flat.tif")
    K = 2
    for _ in range(200):
        x, y = rng.uniform(30, 90, K), rng.uniform(-20, 20, K)
        z = rng.uniform(base.constraints.z_min, base.constraints.z_max, K)
        state = UavState.of(x, y, z, rng.uniform(-np.pi, np.pi, K))
        if not state_violations(state, terrain, base.constraints):
            break
    from cosim.config.scenario import InitialUav

    initial = tuple(InitialUav(*map(float, (x[i], y[i], z[i], state.heading[i]))) for i in range(K))
    sc = dataclasses.replace(base, duration=8.0, initial=initial,
                             planner=dataclasses.replace(base.planner, N=2))
    metrics = MetricsObserver(sc, "mpc")
    outcome = run(sc, terrain, MpcPlanner(sc.problem, terrain), [metrics])  # raises on any violation
    assert outcome.status == "finished" and outcome.samples == 81
    assert metrics.summary.min_separation >= sc.constraints.safe_distance
    assert metrics.summary.min_clearance > sc.constraints.terrain_margin


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_compiled_terrain_check_decides_like_the_plain_one(seed):
    from cosim.planners.mpc.constraints import pieces_clear_of_terrain

    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario()
    cs = control_set(sc.limits, sc.planner.levels)
    m = 300
    k = rng.integers(len(cs.v), size=m)
    x, y = rng.uniform(5, 115, m), rng.uniform(5, 115, m)
    z = terrain.height(x, y) + sc.constraints.terrain_margin + rng.uniform(0.01, 6.0, m)  # many near misses
    a = UavState.of(x, y, z, rng.uniform(-3, 3, m))
    n = substeps(1.0, sc.limits, sc.constraints, terrain)
    plain = terrain_ok(sample_piece(a, cs[k], 1.0, n), cs[k], 1.0, terrain, sc.constraints)
    fast = pieces_clear_of_terrain(np.column_stack([a.x, a.y, a.z, a.heading]),
                                   np.column_stack([cs.v, cs.omega, cs.u])[k], 1.0, n, terrain.heights,
                                   terrain.x0, terrain.y0, terrain.dx, terrain.dy, terrain.max_slope,
                                   sc.constraints.terrain_margin)
    assert np.array_equal(plain, fast)
    assert 0 < plain.sum() < m


def test_unique_rows_matches_numpy_unique():
    from cosim.planners.mpc.hypotheses import unique_rows

    rng = np.random.default_rng(0)
    a = rng.integers(0, 4, (500, 3)).astype(float) * 0.5
    rows_, inverse = unique_rows(a)
    ref, ref_inverse = np.unique(a, axis=0, return_inverse=True)
    assert np.array_equal(rows_, ref) and np.array_equal(inverse, ref_inverse.ravel())
    assert np.array_equal(rows_[inverse], a)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6), K=st.integers(2, 4), aggregation=st.sampled_from(["worst", "mean"]))
def test_compiled_bounds_equal_the_plain_ones(seed, K, aggregation):
    """The bound kernel computes the numpy definition for every fixed/free pattern."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.search.joint import JointSearch
    from cosim.planners.mpc.tree.builder import build_tree

    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=2, K=K, aggregation=aggregation)
    obs = random_instance(rng, sc, terrain, "open")
    planner = MpcPlanner(sc.problem, terrain)
    targets = Targets.from_observation(obs)
    trees = [build_tree(obs.uavs[i], planner.controls, sc.problem, terrain, targets, planner.n_sub) for i in range(K)]
    search = JointSearch(trees, targets, obs.sample_weights, sc.problem, [planner._hover_leaf(t) for t in trees])
    for _ in range(6):
        m = int(rng.integers(K))
        assignment = [None if rng.uniform() < 0.5 else int(rng.integers(len(t.leaf_effort))) for t in trees]
        if all(a is not None for i, a in enumerate(assignment) if i != m):
            assignment[(m + 1) % K] = None  # at least one free UAV: the kernel's case
        cands = rng.choice(len(trees[m].leaf_effort), size=min(50, len(trees[m].leaf_effort)), replace=False)
        fast = search.values(assignment, m, cands)
        plain = search_values_reference(search, assignment, m, cands)
        np.testing.assert_allclose(fast, plain, rtol=1e-12, atol=1e-12)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_reachable_qos_bound_dominates_every_reachable_view(seed):
    """Dense sampling: UAVs flying admissible inputs (constant extreme turns and climbs, and
    random inputs changing every 0.1 s) never get a better Lc (1/d in the cone, line of sight
    ignored; -c outside) than the bound, towards random targets and targets just below
    points the UAVs reach (where the bound is tight)."""
    from cosim.model.uav import Control
    from cosim.planners.mpc.bounds.reachable import reachable_qos_bound

    rng = np.random.default_rng(seed)
    lim, con = BASE.limits, BASE.constraints
    M = 96
    z0, heading = rng.uniform(con.z_min, con.z_max), rng.uniform(-np.pi, np.pi)
    start = UavState.of(np.zeros(M), np.zeros(M), np.full(M, z0), np.full(M, heading))
    delays = np.array([0.5, 1.0, 2.0, 3.5])
    fixed = M // 2  # constant inputs: full speed, turn rates across the range, extreme climbs
    constant = Control(np.full(fixed, lim.v_max), np.linspace(-lim.omega_max, lim.omega_max, fixed),
                       np.where(np.arange(fixed) % 2, lim.u_max, -lim.u_max))
    # and turning hard first, then straight: displacements at the widest angle from the heading
    turn_for = np.linspace(0.0, delays[-1], fixed)
    side = np.where(np.arange(fixed) % 2, 1.0, -1.0)

    def constant_at(t):  # half of them turn on the spot (v = 0 is admissible), then fly straight
        turning = t < turn_for
        v = np.where(turning & (np.arange(fixed) % 4 < 2), 0.0, constant.v)
        return Control(v, np.where(turning, side * lim.omega_max, 0.0), constant.u)

    def admissible(s):  # a climb stops at the altitude limits (2)
        return UavState(s.x, s.y, np.clip(s.z, con.z_min, con.z_max), s.heading)

    def hard_turn(t_end):
        s, t = start[:fixed], 0.0
        while t < t_end - 1e-9:
            dt = min(0.05, t_end - t)
            s, t = admissible(step(s, constant_at(t), dt)), t + dt
        return s

    def steady(t_end):
        return admissible(step(start[:fixed], Control(constant.v, constant.omega, np.zeros(fixed)), t_end))

    probe = [steady(d).position() for d in delays] + [hard_turn(d).position() for d in delays]
    targets = np.stack([np.concatenate([rng.uniform(-25, 25, (12, 2)), rng.uniform(-5, 12, (12, 1))], axis=1)
                        for _ in delays])
    below = np.stack([np.concatenate([probe[f][rng.choice(fixed, 6)], probe[f + len(delays)][rng.choice(fixed, 6)]])
                      - [0.0, 0.0, 6.0] for f in range(len(delays))])
    targets = np.concatenate([targets, below], axis=1)
    bound = reachable_qos_bound(start[:1], delays, targets, lim.v_max, lim.omega_max, lim.u_max, con.z_min,
                                con.z_max, BASE.cone_angle, BASE.objective.c)[0]
    state, t = start, 0.0
    for f, d in enumerate(delays):
        for flown in (hard_turn(d).position(), steady(d).position()):
            cone = in_cone_of(flown, targets[f], BASE.cone_angle)
            dist = np.linalg.norm(flown[:, None] - targets[f][None], axis=-1)
            assert np.all(np.where(cone, 1.0 / dist, -BASE.objective.c) <= bound[f][None] + 1e-9)
        while t < d - 1e-9:
            dt = min(0.1, d - t)
            ctl = Control(np.concatenate([constant.v, rng.uniform(0, lim.v_max, M - fixed)]),
                          np.concatenate([constant.omega, rng.uniform(-lim.omega_max, lim.omega_max, M - fixed)]),
                          np.concatenate([constant.u, rng.uniform(-lim.u_max, lim.u_max, M - fixed)]))
            state = admissible(step(state, ctl, dt))
            t += dt
        pos = state.position()
        cone = in_cone_of(pos, targets[f], BASE.cone_angle)
        dist = np.linalg.norm(pos[:, None] - targets[f][None], axis=-1)
        actual = np.where(cone, 1.0 / dist, -BASE.objective.c)
        assert np.all(actual <= bound[f][None] + 1e-9)


def in_cone_of(observers, targets, cone_angle):
    from cosim.model.visibility import in_cone

    return in_cone(observers, targets, cone_angle)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_compiled_reachable_bound_equals_the_plain_one(seed):
    from cosim.planners.mpc.bounds.reachable import reachable_qos, reachable_qos_bound

    rng = np.random.default_rng(seed)
    lim, con = BASE.limits, BASE.constraints
    M = 20
    # runs of states that differ in z only (climbs from one parent: their horizontal part is shared)
    xy = rng.uniform(-20, 20, (M, 2))
    heading = rng.uniform(-4, 4, M)
    climb = rng.random(M) < 0.5
    climb[0] = False
    for m in np.flatnonzero(climb):
        xy[m], heading[m] = xy[m - 1], heading[m - 1]
    states = UavState.of(xy[:, 0], xy[:, 1], rng.uniform(con.z_min, con.z_max, M), heading)
    delays = np.sort(rng.uniform(0.1, 5.0, 4))
    targets = np.concatenate([rng.uniform(-40, 40, (4, 9, 2)), rng.uniform(-5, 25, (4, 9, 1))], axis=-1)
    plain = reachable_qos_bound(states, delays, targets, lim.v_max, lim.omega_max, lim.u_max, con.z_min, con.z_max,
                                BASE.cone_angle, BASE.objective.c)
    fast = reachable_qos(states.x, states.y, states.z, states.heading, delays, targets, lim.v_max, lim.omega_max,
                         lim.u_max, con.z_min, con.z_max, np.tan(BASE.cone_angle / 2), BASE.objective.c)
    np.testing.assert_allclose(fast, plain, rtol=1e-9, atol=1e-12)
    # all targets of a state and delay at once (the turn's edges shared): the bits of one target at a time
    from cosim.planners.mpc.bounds.reachable import reachable_row
    one = np.empty_like(fast)
    for m in range(M):
        for f in range(len(delays)):
            for h in range(targets.shape[1]):
                reachable_row(states.x[m], states.y[m], states.z[m], states.heading[m], delays[f],
                              np.ascontiguousarray(targets[f, h:h + 1]), lim.v_max, lim.omega_max, lim.u_max,
                              con.z_min, con.z_max, np.tan(BASE.cone_angle / 2), BASE.objective.c, 1e-9,
                              one[m, f, h:h + 1])
    assert np.array_equal(fast, one)
    assert (fast > 0).any() and (fast < 0).any()


@pytest.mark.parametrize("K,N,sps,aggregation,kind", [c for c in CASES if c[0] > 1])
def test_branch_and_bound_alone_finds_the_optimum(K, N, sps, aggregation, kind):
    """The joint search from no incumbent at all (so every bound and cut of the search,
    not a good start, decides the answer) against the exhaustive search."""
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.search.joint import JointSearch
    from cosim.planners.mpc.tree.builder import build_tree

    rng = np.random.default_rng(zlib.crc32(repr((K, N, sps, aggregation, kind, "bnb")).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, sps=sps, aggregation=aggregation, gamma=float(rng.choice([0.0, 0.001, 0.05])))
    obs = random_instance(rng, sc, terrain, kind)
    values, _, _ = brute_force(sc, terrain, obs)
    planner = MpcPlanner(sc.problem, terrain)
    targets = Targets.from_observation(obs)
    trees = [build_tree(obs.uavs[i], planner.controls, sc.problem, terrain, targets, planner.n_sub) for i in range(K)]
    search = JointSearch(trees, targets, obs.sample_weights, sc.problem, [planner._hover_leaf(t) for t in trees])
    search.run()
    assert search.best_value == pytest.approx(values.max(), abs=1e-9)


@pytest.mark.parametrize("seed", range(3))
def test_the_closest_approach_floor_holds_for_every_point_above_the_margin(seed):
    """``Targets.with_closest``: no point keeping (4) is closer to a target than the floor the
    reachable-set bound uses (dense points around the targets, at s_m above the DEM and
    higher; targets on the DEM and up to 0.5 m above it)."""
    from cosim.planners.mpc.hypotheses import Targets

    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=1, K=1)
    c = sc.constraints
    xy = rng.uniform(20, 100, (40, 2))
    lift = rng.uniform(0.0, 0.5, 40)
    pts = np.column_stack([xy, terrain.height(xy[:, 0], xy[:, 1]) + lift])
    targets = Targets(pts[None], np.ones(40), np.arange(40)).with_closest(terrain, c)
    assert targets.closest > 1e-3  # the floor binds: (2 m - 0.5 m) / sqrt(1 + L^2)
    for p in pts:
        offs = rng.uniform(-4, 4, (20000, 2))
        qx, qy = p[0] + offs[:, 0], p[1] + offs[:, 1]
        qz = terrain.height(qx, qy) + c.terrain_margin + rng.uniform(0, 0.2, len(qx)) ** 2
        d = np.sqrt((qx - p[0]) ** 2 + (qy - p[1]) ** 2 + (qz - p[2]) ** 2)
        assert np.nanmin(d) >= targets.closest - 1e-12


@pytest.mark.parametrize("K,N,sps,aggregation,kind", [c for c in CASES if c[1] >= 2])
def test_the_beam_seeded_cuts_keep_the_optimum(K, N, sps, aggregation, kind):
    """From ``MpcTuning.beam_from`` on the trees are cut against the better of the shorter horizon's
    solution and the best response over beams: lowered to N = 2 here, the plan is still
    the exhaustive optimum."""
    rng = np.random.default_rng(zlib.crc32(repr((K, N, sps, aggregation, kind, "beam")).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, sps=sps, aggregation=aggregation, gamma=float(rng.choice([0.0, 0.001, 0.05])))
    obs = random_instance(rng, sc, terrain, kind)
    values, _, _ = brute_force(sc, terrain, obs)
    planner = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2, beam_from=2))
    result = planner.plan(obs)
    assert planner._beam is not None  # the beam seeded the cuts, with the seed's own automatic beam
    assert planner._beam.pairs == DEFAULT_TUNING.seed_beam_pairs
    assert result.objective == pytest.approx(values.max(), abs=1e-9)


@pytest.mark.parametrize("K,N,sps,aggregation,kind", [c for c in CASES if c[0] >= 2 and c[1] >= 2])
def test_the_floor_raised_between_the_last_levels_keeps_the_optimum(K, N, sps, aggregation, kind, monkeypatch):
    """Before a UAV grows its last level, the known solution is raised by best responses over
    the last levels already grown and the others' frontiers hovering last
    (``MpcTuning.raise_between_from``, lowered to every instance here): the plan is still the
    exhaustive optimum, the raise ran, and ties still go to the first sequence (gamma = 0, no
    vehicles)."""
    tuning = MpcTuning(deepen_from=2, raise_between_from=0)
    raised = []
    real = MpcPlanner._raised
    monkeypatch.setattr(MpcPlanner, "_raised", lambda self, trees, starts, rounds, prove, *a: raised.append(prove)
                        or real(self, trees, starts, rounds, prove, *a))
    sc, terrain, obs, values, combos, seqs = exhaustive_case(K, N, sps, aggregation, kind, "between")
    result = MpcPlanner(sc.problem, terrain, tuning).plan(obs)
    assert raised.count(False) >= K - 1  # once per UAV after the first, on each horizon's last level
    assert_exhaustive_optimum(sc, result, values, combos, seqs)
    sc0 = dataclasses.replace(sc, objective=dataclasses.replace(sc.objective, gamma=0.0))
    quiet = dataclasses.replace(obs, predictions=())
    values, combos, _ = brute_force(sc0, terrain, quiet)
    tie = MpcPlanner(sc0.problem, terrain, tuning).plan(quiet)
    assert joint_row(sc0, tie, combos, seqs) == int(np.flatnonzero(np.isfinite(values))[0])


def test_a_raise_stopped_by_its_budget_keeps_the_optimum(monkeypatch):
    """The search that raises the known solution before the last level stops after
    ``MpcTuning.raise_budget`` nodes with the best solution it found (lowered to one node here): any
    feasible value is a valid floor, so every plan is still the exhaustive optimum, on the
    exhaustive cases of two UAVs or more and two levels or more, some of whose raises stop."""
    from cosim.planners.mpc.search.joint import JointSearch

    stopped = []
    real_run = JointSearch.run
    monkeypatch.setattr(JointSearch, "run", lambda self: real_run(self) or stopped.append(np.isfinite(self.open_bound)))
    for K, N, sps, aggregation, kind in [c for c in CASES if c[0] >= 2 and c[1] >= 2]:
        sc, terrain, obs, values, combos, seqs = exhaustive_case(K, N, sps, aggregation, kind, "raise budget")
        result = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2, raise_budget=1)).plan(obs)
        assert result.gap == 0.0 and result.stop == "optimal"
        assert_exhaustive_optimum(sc, result, values, combos, seqs)
    assert sum(stopped) >= 2  # raises ran out of their budget


def test_the_raise_stays_within_the_exact_searchs_node_cap(monkeypatch):
    """With ``planner.max_expanded`` set, the raise's joint search is capped by it too (its own
    ``MpcTuning.raise_budget`` is the larger here), as every joint search of the plan is."""
    from cosim.planners.mpc.search.joint import JointSearch

    budgets = []
    real_run = JointSearch.run
    monkeypatch.setattr(JointSearch, "run", lambda self: budgets.append(self.budget) or real_run(self))
    sc, terrain, obs, *_ = exhaustive_case(2, 2, 1, "worst", "close", "raise cap")
    sc = dataclasses.replace(sc, planner=dataclasses.replace(sc.planner, max_expanded=40))
    MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2)).plan(obs)
    assert len(budgets) >= 2 and all(0 < b <= 40 for b in budgets)


PART_CASES = [c for c in CASES if c[1] >= 2]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_growing_a_level_in_chunks_of_parents_gives_the_same_trees_and_plan(seed, monkeypatch):
    """``TreeBuilder.expand`` grows a level in chunks of parents (``MpcTuning.children_per_chunk``),
    gathering their children into buffers cut to size at the end: with chunks of one or
    four parents (so that some chunks keep no child) the plan, its value and its counters
    are those of growing each level at once, and so are the trees."""
    import cosim.planners.mpc.tree.builder as tree_module
    from cosim.planners.mpc.hypotheses import Targets
    from cosim.planners.mpc.tree.builder import build_tree

    rng = np.random.default_rng(100 + seed)
    terrain = hilly(rng)
    sc = scenario(N=3, K=2, aggregation=str(rng.choice(["worst", "mean"])), gamma=0.01)
    obs = random_instance(rng, sc, terrain, ("free", "ceiling", "close")[seed])
    whole = MpcPlanner(sc.problem, terrain).plan(obs)
    targets = Targets.from_observation(obs)
    planner = MpcPlanner(sc.problem, terrain)
    tree = build_tree(obs.uavs[0], planner.controls, sc.problem, terrain, targets, planner.n_sub)
    seen = {"empty": 0, "cut": 0}
    add, arrays = tree_module._Level.add, tree_module._Level.arrays

    def spy_add(level, part, capacity):
        seen["empty"] += len(part[3]) == 0
        add(level, part, capacity)

    def spy_arrays(level):
        seen["cut"] += level.buffers is not None and len(level.buffers[3]) > level.used
        return arrays(level)

    monkeypatch.setattr(tree_module._Level, "add", spy_add)
    monkeypatch.setattr(tree_module._Level, "arrays", spy_arrays)
    for parents in (1, 4):
        tuning = MpcTuning(children_per_chunk=parents * 18)
        chunked = MpcPlanner(sc.problem, terrain, tuning).plan(obs)
        assert chunked.objective == whole.objective
        for f in ("v", "omega", "u"):
            assert np.array_equal(getattr(chunked.sequence, f), getattr(whole.sequence, f))
        assert chunked.counters.expanded == whole.counters.expanded
        assert chunked.counters.pruned_bound == whole.counters.pruned_bound
        again = build_tree(obs.uavs[0], planner.controls, sc.problem, terrain, targets, planner.n_sub, tuning=tuning)
        for name in ("leaf_controls", "leaf_effort", "leaf_nodes", "pieces", "piece_offset"):
            assert np.array_equal(getattr(again, name), getattr(tree, name))
        assert np.array_equal(again.leaf_qos.full(), tree.leaf_qos.full())
    assert seen["empty"] > 0 or seed != 2  # UAVs close together: the bound cuts whole chunks
    assert seen["cut"] > 0  # levels whose buffers were cut to the children kept


@pytest.mark.parametrize("parents", [1, 3])
@pytest.mark.parametrize("K,N,sps,aggregation,kind", PART_CASES)
def test_the_last_level_searched_in_parts_keeps_the_optimum(K, N, sps, aggregation, kind, parents, monkeypatch):
    """With the largest tree's last level searched in parts of ``parents`` frontier nodes
    (``in_parts``; lowered from millions of children to every instance here), the plan is
    still the exhaustive optimum, and the parts were searched."""
    import cosim.planners.mpc.search.in_parts as chunks

    calls = []
    real = chunks.search_in_parts

    def spy(*args, **kwargs):
        calls.append(args[2])
        return real(*args, **kwargs)

    monkeypatch.setattr("cosim.planners.mpc.exact.search_in_parts", spy)
    rng = np.random.default_rng(zlib.crc32(repr((K, N, sps, aggregation, kind, "parts")).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, sps=sps, aggregation=aggregation, gamma=float(rng.choice([0.0, 0.001, 0.05])))
    obs = random_instance(rng, sc, terrain, kind)
    values, combos, seqs = brute_force(sc, terrain, obs)
    tuning = MpcTuning(deepen_from=2, chunked_from=1, children_per_chunk=parents * 18)
    result = MpcPlanner(sc.problem, terrain, tuning).plan(obs)
    assert calls, "the last level was not searched in parts"
    assert result.objective == pytest.approx(values.max(), abs=1e-9)
    assert values[joint_row(sc, result, combos, seqs)] == pytest.approx(values.max(), abs=1e-9)
    assert sum(result.terms[:2]) - result.terms[2] == pytest.approx(result.objective, abs=1e-9)


@pytest.mark.parametrize("order", [(0, 1), (1, 0)])
def test_in_parts_ties_go_to_the_lexicographically_first_sequence(monkeypatch, order):
    """No vehicles and gamma = 0, the last level in parts of one frontier node: every
    feasible sequence is worth 0, and the first one in the search's order wins across
    the parts.  The trees are alike, so UAV 0's is the one in parts; the search order
    (``in_parts.parts_order``, one for all parts) is forced to each of the two, the parts'
    UAV first or last."""
    import cosim.planners.mpc.search.in_parts as chunks

    used = []
    monkeypatch.setattr(chunks, "parts_order", lambda frontiers, c, *a: used.append(c) or list(order))
    rng = np.random.default_rng(3)
    terrain = hilly(rng)
    sc = scenario(N=2, K=2, gamma=0.0)
    obs = dataclasses.replace(random_instance(rng, sc, terrain, "free"), predictions=())
    values, combos, seqs = brute_force(sc, terrain, obs)
    feasible = combos[np.isfinite(values)]
    first = feasible[np.lexsort((feasible[:, order[1]], feasible[:, order[0]]))[0]]
    result = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2, chunked_from=1, children_per_chunk=1)).plan(obs)
    assert used == [0]
    controls = control_set(sc.limits, sc.planner.levels)
    for i in range(2):
        expect = controls[seqs[first[i]]]
        assert np.array_equal(result.sequence.v[i], expect.v) and np.array_equal(result.sequence.u[i], expect.u)
        assert np.array_equal(result.sequence.omega[i], expect.omega)


@pytest.mark.parametrize("seed", range(4))
def test_three_uavs_with_the_last_level_in_parts_reach_the_whole_search_optimum(seed, monkeypatch):
    """K = 3 (two finished trees beside the one in parts; too large for the exhaustive
    table): the value with the last level in parts of 2 frontier nodes equals the exact
    planner's without parts (itself checked against the exhaustive search above)."""
    import cosim.planners.mpc.search.in_parts as chunks

    rng = np.random.default_rng(zlib.crc32(repr(("parts K=3", seed)).encode()))
    terrain = hilly(rng)
    sc = scenario(N=2, K=3, gamma=float(rng.choice([0.0, 0.001, 0.05])))
    obs = random_instance(rng, sc, terrain, str(rng.choice(["free", "ceiling", "close"])))
    whole = MpcPlanner(sc.problem, terrain, MpcTuning(deepen_from=2)).plan(obs)
    calls = []
    real = chunks.search_in_parts
    monkeypatch.setattr("cosim.planners.mpc.exact.search_in_parts",
                        lambda *a, **k: calls.append(a[2]) or real(*a, **k))
    tuning = MpcTuning(deepen_from=2, chunked_from=1, children_per_chunk=2 * 18)
    parts = MpcPlanner(sc.problem, terrain, tuning).plan(obs)
    assert calls, "the last level was not searched in parts"
    assert parts.objective == pytest.approx(whole.objective, abs=1e-9)
    assert sum(parts.terms[:2]) - parts.terms[2] == pytest.approx(parts.objective, abs=1e-9)



def tree_sight_lines(sc, terrain, obs):
    """Every leaf's QoS at every sample of UAV 0's tree against the plain model
    (``hypotheses.node_qos``, each sight line traced).  Returns how many (parent, horizontal
    path, sample, target) see the target from some of the path's heights and not others,
    and how many leaf values in the cone were compared: seen, and hidden by the terrain."""
    from cosim.planners.mpc.hypotheses import Targets, node_qos
    from cosim.planners.mpc.tree.builder import build_tree

    targets = Targets.from_observation(obs)
    planner = MpcPlanner(sc.problem, terrain)
    tree = build_tree(obs.uavs[0], planner.controls, sc.problem, terrain, targets, planner.n_sub)
    qos, c = tree.leaf_qos.full(), sc.objective.c  # (n, S, H)
    N, sps, h = sc.planner.N, sc.planner.samples_per_step, sc.planner.h
    seen_by_path, counts = {}, {"seen": 0, "hidden": 0}
    for k in range(N):
        start = UavState(*tree.pieces[tree.piece_offset[k] + tree.leaf_nodes[k]].T)
        inputs = tree.inputs[tree.leaf_controls[:, k]]  # (n, 3) v, omega, u
        for s in range(sps):
            at = step(start, planner.controls[tree.leaf_controls[:, k]], h * (s + 1) / sps).position()
            sample = targets.sample(k * sps + s, terrain)
            plain = node_qos(at, sample, terrain, sc.cone_angle, c)
            assert np.array_equal(qos[:, k * sps + s] == -c, plain == -c)
            assert np.allclose(qos[:, k * sps + s], plain, rtol=1e-12, atol=0)
            in_cone = node_qos(at, sample, terrain, sc.cone_angle, c, line_of_sight=False) != -c
            counts["seen"] += int((in_cone & (plain != -c)).sum())
            counts["hidden"] += int((in_cone & (plain == -c)).sum())
            for row, (v, omega, _) in enumerate(inputs):  # one parent, one horizontal path: its heights
                key = (k, s, tree.leaf_nodes[k - 1, row] if k else 0, (v, omega) if v else "still")
                for j in np.flatnonzero(in_cone[row]):
                    seen_by_path.setdefault(key + (j,), set()).add(bool(plain[row, j] != -c))
    return sum(len(v) == 2 for v in seen_by_path.values()), counts


def sight_line_scenario():
    """One UAV, N = 2, two samples per step, five climb rates (lu = 2)."""
    from cosim.model.uav import QuantisationLevels

    sc = scenario(N=2, K=1, sps=2)
    return dataclasses.replace(sc, planner=dataclasses.replace(sc.planner, levels=QuantisationLevels(1, 1, 2)))


def ridged(rng, size=120.0, cell=1.0):
    """Flat ground with five straight ridges 8-20 m tall at random places and angles: sight
    lines from the cone's heights cross them, some clear, some blocked."""
    xs = np.arange(0.0, size + cell / 2, cell)
    X, Y = np.meshgrid(xs, xs)
    h = np.zeros_like(X)
    for _ in range(5):
        px, py = rng.uniform(30, 90, 2)
        a = rng.uniform(0, np.pi)
        dist = np.abs((X - px) * np.sin(a) - (Y - py) * np.cos(a))
        h = np.maximum(h, rng.uniform(8, 20) * np.exp(-dist ** 2 / (2 * rng.uniform(1.5, 3.0) ** 2)))
    return Terrain(h, 0.0, 0.0, cell, cell)


def test_the_trees_sight_lines_are_the_traced_ones_among_ridges():
    """``grow._traced_from_clear`` decides a sight line from a lower clear one or a higher
    blocked one of the same parent, horizontal path and target (climbs that differ in u
    only, and turns on the spot): on six random ridged terrains every leaf's QoS is the
    plain model's, over sight lines seen and hidden, and paths whose heights differ."""
    total = {"mixed": 0, "seen": 0, "hidden": 0}
    for seed in range(6):
        rng = np.random.default_rng(300 + seed)
        terrain = ridged(rng)
        sc = sight_line_scenario()
        mixed, counts = tree_sight_lines(sc, terrain, random_instance(rng, sc, terrain, "free"))
        total["mixed"] += mixed
        total["seen"] += counts["seen"]
        total["hidden"] += counts["hidden"]
    assert total["seen"] > 0 and total["hidden"] > 0 and total["mixed"] > 0


@pytest.mark.parametrize("below", [0.05, 0.3, 0.9])
def test_the_trees_sight_lines_are_the_traced_ones_at_a_ridges_edge(below):
    """A UAV hovering ``below`` [m] under the height from which a target behind a ridge comes
    into sight: of one path's climbs some see it and some do not, and each is decided as
    its own traced sight line is."""
    from cosim.planners.mpc.hypotheses import Targets, node_qos

    from .helpers import wall_terrain

    terrain = wall_terrain(8.0)
    sc = sight_line_scenario()
    S = sc.planner.N * sc.planner.samples_per_step
    car = VehiclePrediction("v0", np.tile([5.0, 20.0, 0.0], (1, S + 1, 1)), np.ones(1), (("l",),), 0.0)
    times, weights = sc.planner.sample_times()
    sample = Targets(car.positions[:, 1:].swapaxes(0, 1), np.ones(1), np.zeros(1, dtype=np.intp)).sample(0, terrain)

    def seen(z):
        return node_qos(np.array([[15.0, 20.0, z]]), sample, terrain, sc.cone_angle, 0.1)[0, 0] > 0

    lo, hi = 10.0, 30.0  # hidden from lo, seen from hi: the edge by bisection
    assert not seen(lo) and seen(hi)
    for _ in range(60):
        lo, hi = (lo, (lo + hi) / 2) if seen((lo + hi) / 2) else ((lo + hi) / 2, hi)
    state = UavState.of([15.0], [20.0], [hi - below], [np.pi])
    obs = Observation(0.0, state, (car,), times, weights)
    mixed, _ = tree_sight_lines(sc, terrain, obs)
    assert mixed > 0
