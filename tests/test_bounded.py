"""The bounded MPC against the exhaustive search: feasible plans, values below the optimum,
certified bounds above it, the exact optimum when the budget allows, determinism."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from cosim.model.uav import control_set
from cosim.planners.mpc import BoundedPlanner, MpcPlanner, MpcTuning
from cosim.planners.mpc.bounds.terminal import climb_cost, reach_time
from cosim.planners.mpc.hypotheses import Targets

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


class _Aged(BoundedPlanner):
    """The bounded mode with given vehicle ages (the test's, not the tracker's) and, for the
    team planner's climb term, a climb weight."""

    def __init__(self, problem, terrain, ages, climb, turning, tuning, detours=None):
        super().__init__(problem, terrain, tuning)
        self.given, self.climb, self.turning, self.detours = ages, climb, turning, detours

    def targets_of(self, observation):
        targets = self.with_ages(Targets.from_observation(observation, self.problem), self.given)
        targets = dataclasses.replace(targets, climb=self.climb, turning=self.turning, detours=self.detours)
        return targets.with_closest(self.terrain, self.problem.constraints)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6), shape=st.sampled_from(SHAPES),
       kind=st.sampled_from(["free", "ceiling", "close", "far"]), agg=st.sampled_from(["worst", "mean"]),
       eta=st.sampled_from([0.0, 0.05, 1.0]), climb=st.sampled_from([0.0, 0.01]),
       turning=st.sampled_from([False, True]), budget=st.sampled_from([50, 10**7]),
       detour=st.sampled_from([False, True]))
def test_the_team_terms_are_the_plain_ones_and_the_bound_stays_above_the_optimum(seed, shape, kind, agg, eta, climb,
                                                                                 turning, budget, detour):
    """With the age-of-information term (model.objective), the climb term, the pull's
    turn and its waypoints (the team planner's; here on the terminal term's owners, a
    waypoint at Zmax for some UAVs' hypotheses): the plan's value is the plain value of its
    sequences with these terms (brute force), at most the optimum, and the bound at least
    the optimum; with eta = 0 the plan and its value are those of (7) alone, exactly."""
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    K, N = shape
    sc = bounded(scenario(N=N, K=K, aggregation=agg, gamma=0.001, terminal=2.0 if turning else 0.0), budget=budget)
    sc = dataclasses.replace(sc, objective=dataclasses.replace(sc.objective, age=eta))
    obs = random_instance(rng, sc, terrain, kind)
    ages = rng.uniform(0.0, 60.0, len(obs.predictions))
    detours = None
    if detour and turning:  # waypoints within reach and beyond it, for about half the hypotheses of each UAV
        H = sum(p.count for p in obs.predictions)
        detours = np.full((K, H, 3), np.nan)
        pick = rng.random((K, H)) < 0.5
        detours[pick] = np.column_stack([rng.uniform(0.0, 100.0, (pick.sum(), 2)),
                                         np.full(pick.sum(), sc.constraints.z_max)])
    values, _, _ = brute_force(sc, terrain, obs, age_values=eta * sc.objective.c * ages, climb=climb, turning=turning,
                               detours=detours)
    planner = _Aged(sc.problem, terrain, ages, climb, turning, MpcTuning(exact_leaves=0), detours)
    plan = planner.plan(obs)
    assert planner.root_bound(obs, planner.targets_of(obs)) >= values.max() - 1e-9
    mine = values[joint_index(sc, plan)]
    assert np.isfinite(mine), "the plan breaks (2), (3) or (4)"
    assert plan.objective == pytest.approx(mine, abs=1e-9)
    assert plan.objective <= values.max() + 1e-9
    assert plan.bound >= values.max() - 1e-9
    if eta == 0.0 and climb == 0.0 and not turning:
        plain = BoundedPlanner(sc.problem, terrain, MpcTuning(exact_leaves=0)).plan(obs)
        assert plain.objective == plan.objective and plain.bound == plan.bound
        for f in ("v", "omega", "u"):
            assert np.array_equal(getattr(plain.sequence, f), getattr(plan.sequence, f))


def test_the_age_term_needs_the_bounded_mode():
    """The exact mode's bounds do not have the age-of-information term: building it so is refused."""
    sc = scenario(N=2, K=2)
    sc = dataclasses.replace(sc, objective=dataclasses.replace(sc.objective, age=0.1),
                             planner=dataclasses.replace(sc.planner, mode="exact"))
    with pytest.raises(ValueError, match="objective.age"):
        MpcPlanner(sc.problem, hilly(np.random.default_rng(0)))
    assert not BoundedPlanner(bounded(sc).problem, hilly(np.random.default_rng(0))).exact_possible


@settings(max_examples=50, deadline=None)
@given(z=st.floats(10.0, 30.0), steps=st.integers(0, 4), climb=st.floats(0.0, 2.0))
def test_the_climb_term_is_a_lower_bound_over_the_completions_and_exact_at_the_end(z, steps, climb):
    """``climb_cost`` with tau = steps h left is at most the climb term of every sequence of
    climb inputs the UAV can still fly within (2), the least of them when climbing all the
    way stays below Zmax, and the term itself when nothing is left."""
    sc = scenario()
    c, u, h = sc.constraints, sc.limits.u_max, sc.planner.h
    ends = [z]
    for _ in range(steps):
        ends = [e + d * h for e in ends for d in (-u, 0.0, u) if c.z_min <= e + d * h <= c.z_max]
    least = min(climb * max(0.0, c.z_max - e) for e in ends)
    bound = float(climb_cost(np.array([z]), steps * h, climb, u, c.z_max)[0])
    assert bound <= least + 1e-12
    if z + steps * h * u <= c.z_max:
        assert bound == pytest.approx(least, abs=1e-12)
    assert float(climb_cost(np.array([z]), 0.0, climb, u, c.z_max)[0]) == pytest.approx(climb * (c.z_max - z))


def simulated_reach(x, y, heading, px, py, radius, v, omega, dt=2e-4):
    """``reach_time``'s two ways flown step by step: on the spot (turn toward the point, then
    straight) and on the tightest circle toward its side until it is straight ahead, then
    straight (a point on the circle itself: until the flight passes it); the quicker, until
    the point is within ``radius``."""
    def straight(x, y, t):
        return t + max(0.0, math.hypot(px - x, py - y) - radius) / v

    if math.hypot(px - x, py - y) <= radius:
        return 0.0
    phi = abs((math.atan2(py - y, px - x) - heading + math.pi) % (2 * math.pi) - math.pi)
    best = straight(x, y, phi / omega)
    side = 1.0 if math.cos(heading) * (py - y) - math.sin(heading) * (px - x) >= 0 else -1.0
    R = v / omega
    on_circle = abs(math.hypot(px - (x - side * R * math.sin(heading)), py - (y + side * R * math.cos(heading))) - R) \
        <= 1e-9 * R  # then it is never straight ahead before it is reached: along the circle itself
    t, last = 0.0, None
    while t < 2 * math.pi / omega + dt:
        if on_circle and math.hypot(px - x, py - y) <= v * dt:
            return min(best, t)
        off = (math.atan2(py - y, px - x) - heading + math.pi) % (2 * math.pi) - math.pi
        if last is not None and side * off <= 0 < side * last:  # straight ahead now
            return min(best, straight(x, y, t))
        last = off
        x, y = x + v * dt * math.cos(heading), y + v * dt * math.sin(heading)
        heading += side * omega * dt
        t += dt
    return best  # never straight ahead on the circle: the point is inside it


@settings(max_examples=40, deadline=None)
@example(px=0.0, py=80.0, heading=0.0, radius=0.0)
@example(px=40.0, py=40.0, heading=0.0, radius=0.0)
@given(px=st.floats(-150, 150), py=st.floats(-150, 150), heading=st.floats(-math.pi, math.pi),
       radius=st.floats(0.0, 30.0))
def test_reach_time_is_the_quicker_way_flown_step_by_step(px, py, heading, radius):
    """A point on the tightest circle itself (found: (0, 80) m and (40, 40) m, heading 0) is
    reached along it (the flight step by step passes through it).
    A point closer than a micrometre to the UAV is left out: on its own circle at psi = 0,
    ``reach_time`` says 0 s, while a flight step by step cannot hit a point exactly."""
    assume(math.hypot(px, py) > radius + 1e-6)
    v, omega = 20.0, 0.5  # the tightest circle's radius: 40 m
    got = float(reach_time(np.array([0.0]), np.array([0.0]), np.array([heading]), px, py, np.array([radius]), v,
                           omega)[0])
    want = simulated_reach(0.0, 0.0, heading, px, py, radius, v, omega)
    assert got == pytest.approx(want, abs=0.02)
    assert v * got >= math.hypot(px, py) - radius - 1e-9  # never less than flying straight there


def plain_pieces(planner, start, path):
    """One UAV's pieces along input indices ``path`` from ``start``, flown with ``uav.step``:
    start states (N, 4) and inputs (N, 3), what its one-leaf tree holds."""
    from cosim.model.uav import step

    c = planner.controls[np.asarray(path, dtype=np.intp)]
    s, starts = start, []
    for k in range(len(path)):
        starts.append([float(s.x), float(s.y), float(s.z), float(s.heading)])
        s = step(s, c[k], planner.problem.planner.h)
    return np.array(starts).reshape(-1, 4), np.column_stack([c.v, c.omega, c.u]).reshape(-1, 3)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), level=st.integers(0, 2))
def test_the_beams_separation_filter_is_the_plain_check_of_each_newest_piece(seed, level):
    """``BestResponse._apart`` (``MpcTuning.beam_separation``): a node is kept iff its piece
    at ``level``, flown from the UAV's start along its inputs, keeps (3) against the other
    UAV's piece at that step, as ``uav.separation_ok`` decides it on the sampled pieces; so
    the filter drops only nodes that the leaves' check would reject."""
    from cosim.model.uav import UavState, sample_piece, separation_ok, step

    sc = bounded(scenario(N=3, K=2))
    rng = np.random.default_rng(seed)
    planner = BoundedPlanner(sc.problem, hilly(np.random.default_rng(1)), MpcTuning(beam_separation=True))
    c, h, b = sc.constraints, sc.planner.h, planner.b
    start = UavState.of([60.0], [60.0], [20.0], [rng.uniform(-np.pi, np.pi)])[0]
    other = UavState.of([60.0 + rng.uniform(-15, 15)], [60.0 + rng.uniform(-15, 15)], [20.0 + rng.uniform(-3, 3)],
                        [rng.uniform(-np.pi, np.pi)])[0]
    other_path = rng.integers(0, b, sc.planner.N)
    paths = rng.integers(0, b, (40, level + 1))
    got = planner._apart(start, paths, level, [plain_pieces(planner, other, other_path)])
    o = other
    for k in range(level):
        o = step(o, planner.controls[other_path[k]], h)
    oc = planner.controls[other_path[level]]
    for node, path in enumerate(paths):
        s = start
        for k in range(level):
            s = step(s, planner.controls[path[k]], h)
        sc_ = planner.controls[path[level]]
        want = bool(separation_ok(sample_piece(s, sc_, h, planner.n_pair), sc_, sample_piece(o, oc, h, planner.n_pair),
                                  oc, h, c))
        assert bool(got[node]) == want


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), spread=st.sampled_from([15.0, 60.0, 200.0]))
def test_the_beams_separation_filter_skips_only_uavs_that_cannot_come_near(seed, spread):
    """``BestResponse._near`` leaves out of the beam's (3) filter only the UAVs that are too far
    to come within delta_s over the horizon: against each one it leaves out, ``_apart`` keeps
    every node at every level."""
    from cosim.model.uav import UavState

    sc = bounded(scenario(N=3, K=3))
    rng = np.random.default_rng(seed)
    planner = BoundedPlanner(sc.problem, hilly(np.random.default_rng(1)), MpcTuning(beam_separation=True))
    N, b = sc.planner.N, planner.b
    state = UavState.of(60.0 + rng.uniform(-spread, spread, 3), 60.0 + rng.uniform(-spread, spread, 3),
                        rng.uniform(12.0, 28.0, 3), rng.uniform(-np.pi, np.pi, 3))
    paths = [rng.integers(0, b, N) for _ in range(3)]

    class Leaf:  # what _near reads of a UAV's current one-leaf tree
        def __init__(self, i):
            starts, inputs = plain_pieces(planner, state[i], paths[i])
            self.leaf_starts, self.leaf_inputs = starts[None], inputs[None]

    near = {p[0][0].tobytes() for p in planner._near(state, 0, [Leaf(i) for i in range(3)]) or []}
    for i in (1, 2):
        pieces = plain_pieces(planner, state[i], paths[i])
        if pieces[0][0].tobytes() in near:  # checked by the filter: nothing to show here
            continue
        for level in range(N):
            nodes = rng.integers(0, b, (60, level + 1))
            assert planner._apart(state[0], nodes, level, [pieces]).all()
