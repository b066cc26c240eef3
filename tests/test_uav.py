"""UAV kinematics, control set and continuous constraint checks."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.model.terrain import Terrain
from cosim.model.uav import (
    HOVER,
    Control,
    FlightConstraints,
    QuantisationLevels,
    UavLimits,
    UavState,
    altitude_ok,
    control_set,
    hover_index,
    sample_piece,
    separation_ok,
    state_violations,
    step,
    substeps,
    terrain_ok,
)

LIMITS = UavLimits(v_max=5.0, omega_max=0.5, u_max=0.5)
CONSTRAINTS = FlightConstraints(z_min=10.0, z_max=30.0, safe_distance=10.0, terrain_margin=2.0)


def euler(state, control, dt, n=200000):
    x, y, z, h = float(state.x), float(state.y), float(state.z), float(state.heading)
    tau = dt / n
    for _ in range(0, n, 1000):  # vectorised Euler in blocks
        k = np.arange(1000)
        hk = h + control.omega * tau * k
        x += float(np.sum(control.v * np.cos(hk + control.omega * tau / 2) * tau))
        y += float(np.sum(control.v * np.sin(hk + control.omega * tau / 2) * tau))
        h += float(control.omega * tau * 1000)
        z += float(control.u * tau * 1000)
    return x, y, z, h


@pytest.mark.parametrize("v,w,u", [(5.0, 0.5, 0.5), (3.0, -0.25, 0.0), (5.0, 0.0, -0.5), (0.0, 0.5, 0.0)])
def test_step_is_exact_solution(v, w, u):
    s0 = UavState.of(1.0, -2.0, 15.0, 0.3)
    c = Control.of(v, w, u)
    s1 = step(s0, c, 2.0)
    ref = euler(s0, c, 2.0)
    assert np.allclose([s1.x, s1.y, s1.z, s1.heading], ref, atol=1e-6)


def test_step_composes():
    s0 = UavState.of(0.0, 0.0, 20.0, 1.0)
    c = Control.of(4.0, 0.3, -0.2)
    a = step(step(s0, c, 0.4), c, 0.6)
    b = step(s0, c, 1.0)
    assert np.allclose([a.x, a.y, a.z, a.heading], [b.x, b.y, b.z, b.heading])


def test_control_set_size_and_order():
    for lv, lw, lu in [(1, 1, 1), (2, 1, 3), (3, 2, 1)]:
        cs = control_set(LIMITS, QuantisationLevels(lv, lw, lu))
        assert len(cs.v) == (2 * lw + 1) * (lv + 1) * (2 * lu + 1)
        assert cs.v.min() == 0 and cs.v.max() == LIMITS.v_max
        assert np.abs(cs.omega).max() == LIMITS.omega_max and np.abs(cs.u).max() == LIMITS.u_max
        h = hover_index(cs)
        assert cs.v[h] == cs.omega[h] == cs.u[h] == 0
        keys = list(zip(cs.v, cs.omega, cs.u))
        assert keys == sorted(keys)


def test_control_rows_are_the_inputs_as_the_kernels_take_them():
    for lv, lw, lu in [(1, 1, 1), (2, 3, 1), (1, 2, 3)]:
        cs = control_set(LIMITS, QuantisationLevels(lv, lw, lu))
        table, turns, turn_of, effort = cs.rows
        assert cs.rows[0] is table  # computed once
        assert np.array_equal(table, np.stack([cs.v, cs.omega, cs.u], axis=1))
        assert np.array_equal(turns, np.unique(cs.omega)) and len(turns) == 2 * lw + 1
        assert np.array_equal(turns[turn_of], cs.omega)
        assert np.array_equal(effort, np.abs(cs.v) + np.abs(cs.omega) + np.abs(cs.u))


def flat(height=0.0, size=200.0):
    xs = np.arange(0, size + 1, 2.0)
    return Terrain(np.full((len(xs), len(xs)), height), 0.0, 0.0, 2.0, 2.0)


def test_altitude_band_checked_at_piece_end():
    s0 = UavState.of(50.0, 50.0, 29.8, 0.0)
    up = step(s0, Control.of(0.0, 0.0, 0.5), 1.0)
    down = step(s0, Control.of(0.0, 0.0, -0.5), 1.0)
    assert not altitude_ok(up, CONSTRAINTS) and altitude_ok(down, CONSTRAINTS)


def test_terrain_violation_between_samples_is_caught():
    """A thin ridge crossed between two end samples must cut the branch."""
    xs = np.arange(0, 201, 1.0)
    X, _ = np.meshgrid(xs, xs)
    ridge = np.where(np.abs(X - 102.0) < 0.6, 25.0, 0.0)  # 1 m wide wall, 25 m tall
    terr = Terrain(ridge, 0.0, 0.0, 1.0, 1.0)
    s0 = UavState.of(100.0, 100.0, 20.0, 0.0)
    c = Control.of(5.0, 0.0, 0.0)
    end = step(s0, c, 1.0)
    assert float(terr.height(end.x, end.y)) + 2 < 20  # both ends clear
    n = substeps(1.0, LIMITS, CONSTRAINTS, terr)
    assert not terrain_ok(sample_piece(s0, c, 1.0, n), c, 1.0, terr, CONSTRAINTS)


def test_close_pass_between_samples_is_caught():
    """Two UAVs crossing: ends far apart, closest approach in the middle below delta_s."""
    a0 = UavState.of(-10.0, 0.0, 20.0, 0.0)
    b0 = UavState.of(10.0, 7.0, 20.0, np.pi)
    ca = Control.of(5.0, 0.0, 0.0)
    cb = Control.of(5.0, 0.0, 0.0)
    n = substeps(4.0, LIMITS, CONSTRAINTS, flat())
    ok = separation_ok(sample_piece(a0, ca, 4.0, n), ca, sample_piece(b0, cb, 4.0, n), cb, 4.0, CONSTRAINTS)
    assert not ok
    a4, b4 = step(a0, ca, 4.0), step(b0, cb, 4.0)
    assert np.hypot(a4.x - b4.x, a4.y - b4.y) >= 10 and np.hypot(a0.x - b0.x, a0.y - b0.y) >= 10


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 100_000))
def test_continuous_checks_never_pass_a_dense_violation(seed):
    """Property: whenever a piece passes, dense sampling finds no violation of (3) or (4)."""
    rng = np.random.default_rng(seed)
    xs = np.arange(0, 61, 3.0)
    terr = Terrain(rng.uniform(0, 14, (len(xs), len(xs))), 0.0, 0.0, 3.0, 3.0)
    cs = control_set(LIMITS, QuantisationLevels(2, 2, 2))
    k = rng.integers(len(cs.v), size=2)
    ca, cb = cs[k[0]], cs[k[1]]
    a0 = UavState.of(*rng.uniform(20, 40, 2), rng.uniform(17, 24), rng.uniform(-np.pi, np.pi))
    b0 = UavState.of(*rng.uniform(20, 40, 2), rng.uniform(17, 24), rng.uniform(-np.pi, np.pi))
    n = substeps(1.0, LIMITS, CONSTRAINTS, terr)
    sa, sb = sample_piece(a0, ca, 1.0, n), sample_piece(b0, cb, 1.0, n)
    dense_a, dense_b = sample_piece(a0, ca, 1.0, 20000), sample_piece(b0, cb, 1.0, 20000)
    if terrain_ok(sa, ca, 1.0, terr, CONSTRAINTS):
        assert np.all(dense_a.z - terr.height(dense_a.x, dense_a.y) > CONSTRAINTS.terrain_margin)
    if separation_ok(sa, ca, sb, cb, 1.0, CONSTRAINTS):
        d = np.linalg.norm(dense_a.position() - dense_b.position(), axis=-1)
        assert d.min() >= CONSTRAINTS.safe_distance


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 100_000))
def test_hover_keeps_a_feasible_state_feasible(seed):
    rng = np.random.default_rng(seed)
    xs = np.arange(0, 61, 3.0)
    terr = Terrain(rng.uniform(0, 20, (len(xs), len(xs))), 0.0, 0.0, 3.0, 3.0)
    s = UavState.of(rng.uniform(5, 55, 3), rng.uniform(5, 55, 3), rng.uniform(10, 30, 3), rng.uniform(-3, 3, 3))
    if state_violations(s, terr, CONSTRAINTS):
        return
    hover = Control.of(np.zeros(3), np.zeros(3), np.zeros(3))
    n = substeps(1.0, LIMITS, CONSTRAINTS, terr)
    samples = sample_piece(s, hover, 1.0, n)
    assert altitude_ok(step(s, hover, 1.0), CONSTRAINTS).all()
    assert terrain_ok(samples, hover, 1.0, terr, CONSTRAINTS).all()
    for i in range(3):
        for k in range(i + 1, 3):
            assert separation_ok(samples[i], hover[i], samples[k], hover[k], 1.0, CONSTRAINTS)


def test_state_violations_name_uav_constraint_and_margin():
    terr = flat(height=5.0)
    s = UavState.of([50.0, 55.0, 100.0], [50.0, 50.0, 100.0], [20.0, 20.0, 6.0], [0.0, 0.0, 0.0])
    names = {(v.uavs, v.constraint) for v in state_violations(s, terr, CONSTRAINTS)}
    assert ((0, 1), "(3) safe distance") in names
    assert ((2,), "(2) altitude band") in names
    assert ((2,), "(4) terrain clearance") in names
    assert HOVER.effort() == 0


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10**6), stride=st.sampled_from([2, 5, 8, 16]))
def test_coarse_then_fine_checks_decide_exactly_like_the_full_checks(seed, stride):
    """The fast checks are an optimisation: identical decisions on many branches, near-misses included."""
    from cosim.model.uav import separation_ok_along, terrain_ok_along

    rng = np.random.default_rng(seed)
    xs = np.arange(0, 61, 3.0)
    terr = Terrain(rng.uniform(0, 16, (len(xs), len(xs))), 0.0, 0.0, 3.0, 3.0)
    cs = control_set(LIMITS, QuantisationLevels(1, 1, 1))
    m = 200
    k = rng.integers(len(cs.v), size=(2, m))
    ca, cb = cs[k[0]], cs[k[1]]
    x, y = rng.uniform(15, 45, m), rng.uniform(15, 45, m)
    z = rng.uniform(14, 22, m)
    z[:40] = terr.height(x[:40], y[:40]) + CONSTRAINTS.terrain_margin + 0.05  # near misses of (4)
    a = UavState.of(x, y, z, rng.uniform(-3, 3, m))
    b = UavState.of(a.x + rng.uniform(-14, 14, m), a.y + rng.uniform(-14, 14, m), a.z + rng.uniform(-3, 3, m),
                    rng.uniform(-3, 3, m))
    n = substeps(1.0, LIMITS, CONSTRAINTS, terr)
    full_t = terrain_ok(sample_piece(a, ca, 1.0, n), ca, 1.0, terr, CONSTRAINTS)
    full_s = separation_ok(sample_piece(a, ca, 1.0, n), ca, sample_piece(b, cb, 1.0, n), cb, 1.0, CONSTRAINTS)
    assert np.array_equal(terrain_ok_along(a, ca, 1.0, n, terr, CONSTRAINTS, stride), full_t)
    assert np.array_equal(separation_ok_along(a, ca, b, cb, 1.0, n, CONSTRAINTS, stride), full_s)
    assert 0 < full_s.sum() < m and 0 < full_t.sum() < m  # both outcomes occur
