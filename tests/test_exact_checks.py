"""(3) and (4) decided to 1e-6 m (``model.exact_checks``): against dense sampling, and the
planner's optimum on instances that graze the margins."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from cosim.model.exact_checks import EXACT_TOL, KEPT, UNDECIDED, VIOLATED, certify_clearance, certify_separation
from cosim.model.terrain import Terrain
from cosim.model.uav import UavState, control_set, pair_substeps, sample_piece, step, substeps
from cosim.planners import Observation
from cosim.planners.mpc import MpcPlanner
from cosim.traffic.predict import VehiclePrediction

from .helpers import brute_force, hilly, scenario

DENSE = 20_000


def dense_clearance(terrain, start, control, dt, margin):
    s = UavState.of(*start)
    ts = np.linspace(0.0, dt, DENSE + 1)
    p = step(UavState(*(np.full(len(ts), float(np.ravel(getattr(s, f))[0])) for f in ("x", "y", "z", "heading"))),
             control_set_one(control), ts)
    return p.z - terrain.height(p.x, p.y) - margin


def control_set_one(c):
    from cosim.model.uav import Control

    return Control(np.array(c[0]), np.array(c[1]), np.array(c[2]))


@pytest.mark.parametrize("coarse", [True, False])
@pytest.mark.parametrize("seed", range(3))
def test_clearance_is_decided_like_dense_sampling_to_1e6(seed, coarse):
    """Pieces placed so that their lowest clearance is within 5 cm of s_m: a kept piece has
    no dense sample more than 1e-6 m below s_m; a rejected one has a dense sample at most
    the dense grid's own Lipschitz margin above it."""
    rng = np.random.default_rng(seed)
    terrain = hilly(rng)
    sc = scenario(N=1, K=1)
    lim, c = sc.limits, sc.constraints
    n = 4 if coarse else substeps(1.0, lim, c, terrain)  # coarse: the refinement decides nearly everything
    decided = {KEPT: 0, VIOLATED: 0, UNDECIDED: 0}
    j, i = np.unravel_index(np.argmax(terrain.heights), terrain.shape)
    peak = np.array([terrain.x0 + i * terrain.dx, terrain.y0 + j * terrain.dy])
    for k in range(25):
        heading = rng.uniform(-np.pi, np.pi)
        if k % 2:  # over the highest hill's crest: the lowest clearance is inside the piece
            x, y = peak - 2.5 * np.array([np.cos(heading), np.sin(heading)])
            ctl = (lim.v_max, 0.0, 0.0)
        else:
            x, y = rng.uniform(40, 80, 2)
            ctl = (rng.choice([0.0, lim.v_max]), rng.choice([-lim.omega_max, 0.0, lim.omega_max]),
                   rng.choice([-lim.u_max, 0.0, lim.u_max]))
        low = dense_clearance(terrain, (x, y, 0.0, heading), ctl, 1.0, c.terrain_margin).min()
        # lowest clearance within 5 cm of s_m, or (half the pieces) within the sampled check's margin
        z = -low + (rng.uniform(-0.05, 0.05) if rng.random() < 0.5 else rng.uniform(-0.002, 0.002))
        verdict = certify_clearance(np.array([x, y, z, heading]), np.array(ctl), 1.0, n,
                                    np.ascontiguousarray(terrain.heights), terrain.x0, terrain.y0, terrain.dx,
                                    terrain.dy, terrain.max_slope, c.terrain_margin)
        decided[verdict] += 1
        f = dense_clearance(terrain, (x, y, z, heading), ctl, 1.0, c.terrain_margin)
        rate = abs(ctl[2]) + terrain.max_slope * abs(ctl[0])
        if verdict == KEPT:
            assert f.min() > -EXACT_TOL - 1e-9
        elif verdict == VIOLATED:
            assert f.min() <= rate * (1.0 / DENSE) / 2 + 1e-9
    assert decided[KEPT] > 4 and decided[VIOLATED] > 4, decided


@pytest.mark.parametrize("coarse", [True, False])
@pytest.mark.parametrize("seed", range(2))
def test_separation_is_decided_like_dense_sampling_to_1e6(seed, coarse):
    rng = np.random.default_rng(seed)
    sc = scenario(N=1, K=2)
    lim, c = sc.limits, sc.constraints
    n = 4 if coarse else pair_substeps(1.0, lim, c)
    decided = {KEPT: 0, VIOLATED: 0, UNDECIDED: 0}
    ts = np.linspace(0.0, 1.0, DENSE + 1)
    for k in range(25):
        ha, hb = rng.uniform(-np.pi, np.pi, 2)
        ca = np.array([rng.choice([0.0, lim.v_max]), rng.choice([-lim.omega_max, 0.0, lim.omega_max]),
                       rng.choice([-lim.u_max, 0.0, lim.u_max])])
        cb = np.array([rng.choice([0.0, lim.v_max]), rng.choice([-lim.omega_max, 0.0, lim.omega_max]),
                       rng.choice([-lim.u_max, 0.0, lim.u_max])])
        b_dir = rng.uniform(-np.pi, np.pi)
        if k % 2:  # head-on, offset sideways: the closest approach is inside the piece
            ha, hb, b_dir = 0.0, np.pi, rng.uniform(0.8, 1.0)
            ca = np.array([lim.v_max, 0.0, 0.0])
            cb = np.array([lim.v_max, 0.0, 0.0])
        bx, by, bz = 12.0 * np.cos(b_dir), 12.0 * np.sin(b_dir), 20.0 + rng.uniform(-1, 1)
        full = np.ones(len(ts))

        def dense(b_shift):
            pa = step(UavState(0.0 * full, 0.0 * full, 20.0 * full, ha * full), control_set_one(ca), ts)
            pb = step(UavState(bx * b_shift * full, by * b_shift * full, bz * full, hb * full), control_set_one(cb), ts)
            return np.sqrt((pa.x - pb.x) ** 2 + (pa.y - pb.y) ** 2 + (pa.z - pb.z) ** 2) - c.safe_distance

        # scale b's start so that the closest approach is within 5 cm of delta_s
        lo, hi = 0.1, 10.0
        for _ in range(30):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if dense(mid).min() < 0 else (lo, mid)
        shift = hi + (rng.uniform(-0.05, 0.05) if rng.random() < 0.5 else rng.uniform(-0.002, 0.002)) / 12.0
        f = dense(shift)
        verdict = certify_separation(np.array([0.0, 0.0, 20.0, ha]), ca,
                                     np.array([bx * shift, by * shift, bz, hb]),
                                     cb, 1.0, n, c.safe_distance)
        decided[verdict] += 1
        rate = np.hypot(abs(ca[0]) + abs(cb[0]), abs(ca[2]) + abs(cb[2]))
        if verdict == KEPT:
            assert f.min() > -EXACT_TOL - 1e-9
        elif verdict == VIOLATED:
            assert f.min() <= rate * (1.0 / DENSE) / 2 + 1e-9
    assert decided[KEPT] > 5 and decided[VIOLATED] > 5, decided


def test_descending_to_just_above_the_margin_is_the_optimum():
    """One UAV, one step, flat ground: descending ends 1 mm above s_m (inside the sampled
    check's Lipschitz margin of 2.5 mm, which rejected it). The exact planner now takes it, as
    the exhaustive search does."""
    sc = scenario(N=1, K=1, gamma=0.001)
    c = sc.constraints
    ground = 20.0
    terrain = Terrain(np.full((41, 41), ground), 0.0, 0.0, 5.0, 5.0)
    z0 = ground + c.terrain_margin + 0.001 + sc.limits.u_max * sc.planner.h
    state = UavState(np.array([100.0]), np.array([100.0]), np.array([z0]), np.array([0.0]))
    pos = np.array([[[100.0, 100.0, ground], [100.0, 100.0, ground]]])
    pred = VehiclePrediction("v", pos, np.array([1.0]), (("l",),), 0.0)
    times, weights = sc.planner.sample_times()
    obs = Observation(0.0, state, (pred,), times, weights)
    n = substeps(sc.planner.h, sc.limits, c, terrain)
    controls = control_set(sc.limits, sc.planner.levels)
    down = int(np.flatnonzero((controls.v == 0) & (controls.omega == 0) & (controls.u == -sc.limits.u_max))[0])
    piece = sample_piece(state, controls[np.array([down])], sc.planner.h, n)
    rate = sc.limits.u_max
    assert (piece.z - ground - c.terrain_margin).min() < rate * (sc.planner.h / n) / 2  # inside the old margin
    values, combos, seqs = brute_force(sc, terrain, obs)
    plan = MpcPlanner(sc.problem, terrain).plan(obs)
    assert plan.objective == pytest.approx(values.max(), abs=1e-12)
    assert plan.first.u[0] == -sc.limits.u_max
    assert values[down] == values.max()
    hover = int(np.flatnonzero((controls.v == 0) & (controls.omega == 0) & (controls.u == 0))[0])
    assert values[down] > values[hover]
    # and 1 mm lower it breaks (4): rejected
    low = dataclasses.replace(obs, uavs=UavState(np.array([100.0]), np.array([100.0]), np.array([z0 - 0.002]),
                                                 np.array([0.0])))
    values, _, _ = brute_force(sc, terrain, low)
    assert not np.isfinite(values[down])
    assert MpcPlanner(sc.problem, terrain).plan(low).first.u[0] != -sc.limits.u_max


# ------------------------------------------------------------------ the margin probes (issue 45, item 9)
def slope_terrain(gradient=0.0, level=0.0, wall=True):
    """A plane p = level + gradient x on 1 m cells (gradient 0: flat ground), with (``wall``) a
    steep step far from where the probes fly (x >= 190 m: 1 m up per metre), so the DEM's
    global largest slope is 1 whatever the ground under the probe."""
    xs = np.arange(0.0, 201.0)
    row = level + gradient * xs + (np.maximum(xs - 190.0, 0.0) if wall else 0.0)
    return Terrain(np.tile(row, (201, 1)), 0.0, 0.0, 1.0, 1.0)


@pytest.mark.parametrize("gradient, heading, omega", [(0.0, 0.3, 0.0), (0.0, 0.3, 0.5), (0.0, 2.0, -0.5),
                                                      (0.8, np.pi / 2, 0.0), (0.8, -np.pi / 2, 0.0)])
def test_a_piece_at_a_constant_clearance_of_1e4_above_s_m_is_kept_and_1e4_below_rejected(gradient, heading, omega):
    """Level flight 1e-4 m above s_m over flat ground (straight and turning), and along the
    contour of a 0.8 slope (straight): kept (the global-slope bisection ran out of evaluations
    and rejected them); 1e-4 m below s_m: rejected. Dense sampling agrees."""
    terrain = slope_terrain(gradient, level=5.0)
    sc = scenario(N=1, K=1)
    lim, c = sc.limits, sc.constraints
    n = substeps(1.0, lim, c, terrain)
    x, y = 100.0, 100.0
    ground = float(terrain.height(np.array([x]), np.array([y]))[0])
    ctl = (lim.v_max, omega, 0.0)
    for above, want in ((1e-4, KEPT), (-1e-4, VIOLATED)):
        z = ground + c.terrain_margin + above
        verdict = certify_clearance(np.array([x, y, z, heading]), np.array(ctl), 1.0, n,
                                    np.ascontiguousarray(terrain.heights), terrain.x0, terrain.y0, terrain.dx,
                                    terrain.dy, max(terrain.max_slope, 1.0), c.terrain_margin)
        f = dense_clearance(terrain, (x, y, z, heading), ctl, 1.0, c.terrain_margin)
        assert verdict == want and (f.min() > 0) == (want == KEPT), (above, verdict, f.min())


@pytest.mark.parametrize("omega, climb", [(0.0, 0.0), (0.5, 0.0), (-0.5, 0.5), (0.0, -0.5)])
def test_two_uavs_side_by_side_at_delta_s_plus_3e4_are_kept(omega, climb):
    """The same inputs, side by side at delta_s + 3e-4 m (straight, turning, climbing): the
    distance never changes, kept; at delta_s - 3e-4 m: rejected. Dense sampling agrees."""
    sc = scenario(N=1, K=2)
    lim, c = sc.limits, sc.constraints
    n = pair_substeps(1.0, lim, c)
    ts = np.linspace(0.0, 1.0, DENSE + 1)
    ctl = np.array([lim.v_max, omega, climb])
    for gap, want in ((3e-4, KEPT), (-3e-4, VIOLATED)):
        a = np.array([0.0, 0.0, 20.0, 0.4])
        b = np.array([-np.sin(0.4) * (c.safe_distance + gap), np.cos(0.4) * (c.safe_distance + gap), 20.0, 0.4])
        verdict = certify_separation(a, ctl, b, ctl, 1.0, n, c.safe_distance)
        full = np.ones(len(ts))
        pa = step(UavState(*(a[k] * full for k in range(4))), control_set_one(ctl), ts)
        pb = step(UavState(*(b[k] * full for k in range(4))), control_set_one(ctl), ts)
        d = np.sqrt((pa.x - pb.x) ** 2 + (pa.y - pb.y) ** 2 + (pa.z - pb.z) ** 2) - c.safe_distance
        assert verdict == want and (d.min() >= 0) == (want == KEPT), (gap, verdict, d.min())


def probe(kind):
    """The planner-level probes: flat ground (a steep step far away) where Zmin leaves the
    clearance s_m + 1e-4 ("clearance": one UAV at Zmin, a vehicle 6 m ahead), or two UAVs side by side at
    delta_s + 3e-4 m at Zmin, heading to a vehicle 13 m ahead ("separation"); two steps for
    the one UAV, one for the pair (the dense brute force holds every joint sequence)."""
    K = 1 if kind == "clearance" else 2
    sc = scenario(N=2 if K == 1 else 1, K=K, gamma=0.001)
    c = sc.constraints
    if kind == "clearance":
        ground = c.z_min - c.terrain_margin - 1e-4
        terrain = slope_terrain(0.0, level=ground)
        state = UavState(np.array([100.0]), np.array([100.0]), np.array([c.z_min]), np.array([0.0]))
        target = np.array([106.0, 100.0, ground])
    else:
        ground = 0.0
        terrain = slope_terrain(0.0, level=ground)
        side = c.safe_distance + 3e-4
        state = UavState(np.array([100.0, 100.0]), np.array([100.0, 100.0 + side]), np.array([c.z_min, c.z_min]),
                         np.array([0.0, 0.0]))
        target = np.array([113.0, 100.0 + side / 2, ground])  # out of both cones until they fly toward it
    times, weights = sc.planner.sample_times()
    pos = np.tile(target, (1, len(times) + 1, 1))
    pred = VehiclePrediction("v", pos, np.array([1.0]), (("l",),), 0.0)
    return sc, terrain, Observation(0.0, state, (pred,), times, weights)


@pytest.mark.parametrize("mode", ["exact", "bounded"])
@pytest.mark.parametrize("kind", ["clearance", "separation"])
def test_the_margin_probes_return_the_optimum_of_a_dense_brute_force_with_gap_0(kind, mode):
    from cosim.planners.mpc import BoundedPlanner

    sc, terrain, obs = probe(kind)
    values, combos, seqs = brute_force(sc, terrain, obs, dense=4000)
    best = values.max()
    optimum = seqs[combos[int(np.argmax(values))]]
    controls = control_set(sc.limits, sc.planner.levels)
    first = optimum[:, 0]
    assert (controls.v[first] > 0).all() and (controls.u[first] == 0).all()  # level flight at the margin
    planner = (MpcPlanner if mode == "exact" else BoundedPlanner)(sc.problem, terrain)
    plan = planner.plan(obs)
    assert plan.objective == pytest.approx(best, abs=1e-9)
    assert plan.gap == 0.0 and plan.stop == "optimal"
