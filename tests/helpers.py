"""What several test modules share: random MPC instances and their exhaustive search, scenario
variants, georeferenced networks and DEMs, small terrains (test modules import this, never
each other)."""

from __future__ import annotations

import dataclasses
import itertools
import re
import zlib

import numpy as np
import pytest
import rasterio.warp

from cosim.config.scenario import load_scenario
from cosim.model.dem import save_geotiff
from cosim.model.terrain import Terrain
from cosim.model.uav import (
    UavState,
    altitude_ok,
    control_set,
    pair_substeps,
    sample_piece,
    separation_ok,
    state_violations,
    step,
    substeps,
    terrain_ok,
)
from cosim.model.visibility import sight
from cosim.planners import Observation
from cosim.planners.mpc.bounds.terminal import reach_time
from cosim.traffic.predict import VehiclePrediction

from . import tiny_networks as nets
from .conftest import HILLS, NETWORKS, ROOT

BASE = load_scenario(HILLS)


def scenario(N=2, K=2, sps=1, aggregation="worst", gamma=0.01, beta=0.1, c=0.1, terminal=0.0):
    sc = dataclasses.replace(BASE, planner=dataclasses.replace(BASE.planner, N=N, samples_per_step=sps),
                             objective=dataclasses.replace(BASE.objective, aggregation=aggregation,
                                                           gamma=gamma, beta=beta, c=c, terminal=terminal))
    return dataclasses.replace(sc, initial=sc.initial[:1] * K)


def hilly(rng, size=120.0, cell=3.0):
    xs = np.arange(0.0, size + cell / 2, cell)
    X, Y = np.meshgrid(xs, xs)
    h = np.zeros_like(X)
    for _ in range(6):
        cx, cy = rng.uniform(0, size, 2)
        peak, spread = rng.uniform(10, 40), 2 * rng.uniform(6, 15) ** 2  # (drawn in this order)
        h = np.maximum(h, peak * np.exp(-((X - cx) ** 2 + (Y - cy) ** 2) / spread))
    return Terrain(h, 0.0, 0.0, cell, cell)


def random_instance(rng, sc, terrain, kind):
    """UAV states (feasible) and vehicle hypotheses near them."""
    K = sc.uav_count
    c = sc.constraints
    for _ in range(1000):
        x = rng.uniform(35, 85, K)
        y = rng.uniform(35, 85, K)
        z = rng.uniform(c.z_min, c.z_max, K)
        if kind == "ceiling":  # climbing breaks (2): a third of every tree is cut at once
            z = np.full(K, c.z_max - 0.2)
        if kind == "close" and K > 1:  # two UAVs just beyond delta_s, facing each other
            x[1], y[1], z[1] = x[0] + c.safe_distance + 1.5, y[0], z[0]
        heading = rng.uniform(-np.pi, np.pi, K)
        if kind == "close" and K > 1:
            heading[:2] = [0.0, np.pi]
        state = UavState.of(x, y, z, heading)
        if not state_violations(state, terrain, c):
            break
    else:
        raise RuntimeError("no feasible state found")
    S = sc.planner.N * sc.planner.samples_per_step
    preds = []
    for j in range(rng.integers(1, 4)):
        n = int(rng.integers(1, 4))
        # near a UAV, at the edge of what its cone can reach in the horizon: the optimum
        # depends on where every UAV flies, and hills occlude some of the sight lines
        owner = j % K
        angle, radius = rng.uniform(-np.pi, np.pi), rng.uniform(*((25, 60) if kind == "far" else (5, 25)))
        base = np.array([x[owner] + radius * np.cos(angle), y[owner] + radius * np.sin(angle)])
        pts = base + np.cumsum(rng.normal(0, 2.0, (n, S + 1, 2)), axis=1)
        pts = np.clip(pts, 1, 119)
        zs = terrain.height(pts[..., 0], pts[..., 1])
        w = rng.uniform(0.2, 1.0, n)
        preds.append(VehiclePrediction(f"v{j}", np.concatenate([pts, zs[..., None]], axis=-1), w / w.sum(),
                                       tuple(("l",) for _ in range(n)), 0.0))
    times, weights = sc.planner.sample_times()
    return Observation(0.0, state, tuple(preds), times, weights)


def brute_force(sc, terrain, obs, dense: int = 0, age_values=None, climb: float = 0.0, turning: bool = False,
                detours=None):
    """Every joint sequence of the quantised problem, evaluated plainly. Returns (values, sequences).
    ``dense`` > 0: (3) and (4) judged at that many points per piece with no margin at all
    (independent of ``model.exact_checks``; exact for pieces whose clearance and separation
    do not dip between the points, as the margin probes' constant ones).  ``age_values`` (L,):
    adds the age-of-information term, sum_j age_values[j] times the time vehicle j is seen by
    some UAV (per hypothesis, combined as V_j is); ``climb``: subtracts climb times each UAV's
    distance below Zmax at the end (the team planner's climb term); ``turning``: the terminal
    term also counts, per hypothesis beyond the footprint, the turn on the spot toward its end
    point (the team planner's pull); ``detours`` (K, H, 3): the points UAV i's terminal term
    measures hypothesis h to instead of its end point (the team planner's waypoints), NaN
    where the end point stands."""
    controls = control_set(sc.limits, sc.planner.levels)
    b, N, K = len(controls.v), sc.planner.N, sc.uav_count
    h, sps, c = sc.planner.h, sc.planner.samples_per_step, sc.constraints
    n_sub = substeps(h, sc.limits, c, terrain)
    n_pair = pair_substeps(h, sc.limits, c)  # (3) is sampled for the UAVs' relative speed only
    seqs = np.array(list(itertools.product(range(b), repeat=N)))  # (b^N, N), lexicographic
    per_uav = []
    for i in range(K):
        s0 = obs.uavs[i]
        state = UavState(*(np.full(len(seqs), float(getattr(s0, f))) for f in ("x", "y", "z", "heading")))
        feasible = np.ones(len(seqs), dtype=bool)
        samples, ctrls, lcs = [], [], []
        effort = np.zeros(len(seqs))
        for k in range(N):
            ctl = controls[seqs[:, k]]
            piece = sample_piece(state, ctl, h, dense or n_sub)
            end = step(state, ctl, h)
            if dense:
                clear = (piece.z - terrain.height(piece.x, piece.y) - c.terrain_margin > 0).all(axis=-1)
                feasible &= altitude_ok(end, c) & clear
            else:
                feasible &= altitude_ok(end, c) & terrain_ok(piece, ctl, h, terrain, c)
            for s in range(sps):
                pos = step(state, ctl, h * (s + 1) / sps).position()
                lc = []
                for p in obs.predictions:
                    tgt = p.positions[:, 1 + k * sps + s]
                    sg = sight(pos, tgt, terrain, sc.cone_angle)
                    lc.append(np.where(sg.seen, 1.0 / sg.distance, -sc.objective.c))  # (n_seq, n_j)
                lcs.append(lc)
            samples.append(sample_piece(state, ctl, h, dense or n_pair))
            ctrls.append(ctl)
            effort += h * (np.abs(ctl.v) + np.abs(ctl.omega) + np.abs(ctl.u))
            state = end
        per_uav.append((feasible, samples, ctrls, lcs, effort, state))
    grids = np.meshgrid(*[np.arange(len(seqs))] * K, indexing="ij")
    combos = np.stack([g.ravel() for g in grids], axis=1)  # lexicographic joint order
    ok = np.all([per_uav[i][0][combos[:, i]] for i in range(K)], axis=0)
    for a, bb in itertools.combinations(range(K), 2):
        for k in range(N):
            pa, ca = per_uav[a][1][k][combos[:, a]], per_uav[a][2][k][combos[:, a]]
            pb, cb = per_uav[bb][1][k][combos[:, bb]], per_uav[bb][2][k][combos[:, bb]]
            if dense:
                ok &= (np.sqrt((pa.x - pb.x) ** 2 + (pa.y - pb.y) ** 2 + (pa.z - pb.z) ** 2)
                       >= c.safe_distance).all(axis=-1)
            else:
                ok &= separation_ok(pa, ca, pb, cb, h, c)
    w = obs.sample_weights
    coverage = np.full(len(combos), np.inf)
    pairwise = np.zeros(len(combos))
    aged = np.zeros(len(combos))
    for j, p in enumerate(obs.predictions):
        V = np.zeros((len(combos), p.count))
        B = np.zeros((len(combos), p.count))
        A = np.zeros((len(combos), p.count))
        for s in range(N * sps):
            lc = np.stack([per_uav[i][3][s][j][combos[:, i]] for i in range(K)])  # (K, combos, n_j)
            V += w[s] * lc.max(axis=0)
            B += w[s] * lc.sum(axis=0)
            A += w[s] * (lc.max(axis=0) > 0)
        if sc.objective.aggregation == "worst":
            Vj, Bj, Aj = V.min(axis=1), B.min(axis=1), A.min(axis=1)
        else:
            Vj, Bj, Aj = V @ p.weights, B @ p.weights, A @ p.weights
        coverage = np.minimum(coverage, Vj)
        pairwise += Bj
        if age_values is not None:
            aged += age_values[j] * Aj
    if not obs.predictions:
        coverage = np.zeros(len(combos))
    effort = np.sum([per_uav[i][4][combos[:, i]] for i in range(K)], axis=0)
    value = coverage + sc.objective.beta * pairwise - sc.objective.gamma * effort + aged
    if climb:
        value = value - climb * sum(np.maximum(0.0, sc.constraints.z_max - per_uav[i][5].z[combos[:, i]])
                                    for i in range(K))
    if sc.objective.terminal > 0 and obs.predictions:
        ends = [per_uav[i][5] for i in range(K)]
        value = value - sum(terminal_reference(sc, obs, i, ends[i], turning, detours)[combos[:, i]]
                            for i in range(K))
    return np.where(ok, value, -np.inf), combos, seqs


def terminal_reference(sc, obs, i, end, turning=False, detours=None):
    """The terminal term's cost of UAV i ending at ``end`` (one state per sequence), from its
    definition (``cosim.model.objective``): kappa c / (Delta1 L) times, over the vehicles whose
    estimated position now is horizontally nearest to UAV i, the weight-normalised sum over
    hypotheses of the horizontal distance beyond the camera footprint at the end (to the
    point ``detours[i, h]`` instead of hypothesis h's end point where it is given)."""
    cars = np.array([(p.weights[:, None] * p.positions[:, 0]).sum(axis=0) / p.weights.sum() for p in obs.predictions])
    d = np.hypot(obs.uavs.x[:, None] - cars[None, :, 0], obs.uavs.y[:, None] - cars[None, :, 1])
    owner = np.argmin(d, axis=0)
    scale = sc.objective.terminal * sc.objective.c / (sc.limits.v_max * len(obs.predictions))
    total = np.zeros(len(end.x))
    flat = np.cumsum([0] + [p.count for p in obs.predictions])
    for j, p in enumerate(obs.predictions):
        if owner[j] != i:
            continue
        for r in range(p.count):
            P = p.positions[r, -1]
            if detours is not None and not np.isnan(detours[i, flat[j] + r]).any():
                P = detours[i, flat[j] + r]
            radius = np.maximum(end.z - P[2], 0.0) * np.tan(sc.cone_angle / 2)
            beyond = np.maximum(np.hypot(end.x - P[0], end.y - P[1]) - radius, 0.0)
            if turning:  # the time to bring it into view, turning first (tested against a simulation)
                t = reach_time(end.x, end.y, end.heading, P[0], P[1], radius, sc.limits.v_max, sc.limits.omega_max)
                beyond = np.where(beyond > 0, sc.limits.v_max * t, 0.0)
            total += scale * p.weights[r] / p.weights.sum() * beyond
    return total


def joint_row(sc, result, combos, seqs) -> int:
    """The row of ``brute_force``'s table that a plan's sequences are."""
    controls = control_set(sc.limits, sc.planner.levels)
    chosen = []
    for i in range(result.sequence.v.shape[0]):
        seq = result.sequence
        idx = [int(np.flatnonzero((controls.v == seq.v[i, k]) & (controls.omega == seq.omega[i, k])
                                  & (controls.u == seq.u[i, k]))[0]) for k in range(sc.planner.N)]
        chosen.append(int(np.flatnonzero((seqs == idx).all(axis=1))[0]))
    return int(np.flatnonzero((combos == chosen).all(axis=1))[0])


def exhaustive_case(K, N, sps, aggregation, kind, tag):
    """A random instance of an exhaustive case (seeded by the case and ``tag``): the scenario,
    terrain, observation and ``brute_force``'s table of it."""
    rng = np.random.default_rng(zlib.crc32(repr((K, N, sps, aggregation, kind, tag)).encode()))
    terrain = hilly(rng)
    sc = scenario(N=N, K=K, sps=sps, aggregation=aggregation, gamma=float(rng.choice([0.0, 0.001, 0.05])))
    obs = random_instance(rng, sc, terrain, kind)
    return (sc, terrain, obs) + brute_force(sc, terrain, obs)


def assert_exhaustive_optimum(sc, result, values, combos, seqs):
    """The plan's value is the exhaustive optimum, and so is its sequences' row of the table."""
    assert result.objective == pytest.approx(values.max(), abs=1e-9)
    assert values[joint_row(sc, result, combos, seqs)] == pytest.approx(values.max(), abs=1e-9)


HILLS_TEXT = HILLS.read_text()


def variant(tmp_path, *subs: tuple[str, str], name="scenario.toml"):
    """A copy of the hills scenario with absolute file paths and line substitutions."""
    text = HILLS_TEXT
    text = text.replace('sumocfg = "hills.sumocfg"', f'sumocfg = "{NETWORKS / "hills" / "hills.sumocfg"}"')
    text = text.replace('terrain = "../../terrain/hills.tif"', f'terrain = "{ROOT / "terrain" / "hills.tif"}"')
    for pattern, replacement in subs:
        text, n = re.subn(pattern, replacement, text, count=1, flags=re.M)
        assert n == 1, pattern
    path = tmp_path / name
    path.write_text(text)
    return path


UTM = "+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"


OFFSET = (-500000.0, -5800000.0)   # network (x, y) = UTM (E, N) + offset: E = x + 500 km, N = y + 5800 km


LON0, LAT0 = 15.0, 52.34


def height(lon, lat):
    """An analytic terrain [m] of lon/lat [deg]: a tilted plane with a smooth bump."""
    a, b = (np.asarray(lon) - LON0) * 1e3, (np.asarray(lat) - LAT0) * 1e3
    return 50.0 + 3.0 * a + 2.0 * b + 4.0 * np.sin(0.5 * a) * np.cos(0.4 * b)


def utm_network(tmp_path):
    """The hills network, declared to lie in UTM zone 33 with a net offset."""
    text = (NETWORKS / "hills" / "hills.net.xml").read_text()
    text, n = re.subn(r"<location [^>]*/>", f'<location netOffset="{OFFSET[0]:.2f},{OFFSET[1]:.2f}" '
                      'convBoundary="0.00,0.00,240.00,240.00" origBoundary="-10000,-10000,10000,10000" '
                      f'projParameter="{UTM}"/>', text, count=1)
    assert n == 1
    path = tmp_path / "utm.net.xml"
    path.write_text(text)
    return path


def lonlat(x, y):
    lon, lat = rasterio.warp.transform(UTM, "EPSG:4326", np.asarray(x) - OFFSET[0], np.asarray(y) - OFFSET[1])
    return np.asarray(lon), np.asarray(lat)


def dems(tmp_path, net):
    """The same terrain written in EPSG:4326 (0.00004 deg cells) and in UTM 33N (3 m cells)."""
    lon, lat = lonlat([-80.0, 320.0], [-80.0, 320.0])
    lons = np.arange(lon[0] - 0.001, lon[1] + 0.001, 0.00004)
    lats = np.arange(lat[0] - 0.001, lat[1] + 0.001, 0.00004)
    L, B = np.meshgrid(lons, lats)
    geo = tmp_path / "geo.tif"
    save_geotiff(Terrain(height(L, B), lons[0], lats[0], 0.00004, 0.00004), geo, crs="EPSG:4326")
    es = np.arange(-100.0, 340.0, 3.0) - OFFSET[0]
    ns = np.arange(-100.0, 340.0, 3.0) - OFFSET[1]
    E, N = np.meshgrid(es, ns)
    lo, la = rasterio.warp.transform(UTM, "EPSG:4326", E.ravel(), N.ravel())
    utm = tmp_path / "utm.tif"
    save_geotiff(Terrain(height(lo, la).reshape(E.shape), es[0], ns[0], 3.0, 3.0), utm, crs="EPSG:32633")
    return geo, utm


# Lane shape z against the bilinear DEM [m].  SUMO junctions are flat at their node's
# height and lanes are offset 1.6 m sideways from the edge line that carries the DEM
# heights, so a lane point can be off the DEM by (local slope) x (distance to the
# nearest point where the road meets the DEM): <= 0.15 m on the gentle valley floors
# of hills; on Jacksboro's real slopes (up to 0.6 within the 7 m junction radii) up to
# 4.3 m was measured, hence 5 m.
TOLERANCE = {"hills": 0.15, "jacksboro": 5.0}


def straight_scenario(tmp_path):
    """One car on a 600 m straight road over flat ground; one UAV above it at the start."""
    net = nets.build(tmp_path, "road", [("A", 0, 0), ("B", 600, 0)], [("AB", "A", "B")])
    (tmp_path / "road.rou.xml").write_text(
        '<routes><vType id="car" maxSpeed="3" accel="1" decel="3" sigma="0"/>'
        '<vehicle id="car" type="car" depart="0" departPos="50" departSpeed="max"><route edges="AB"/></vehicle>'
        "</routes>")
    (tmp_path / "road.sumocfg").write_text(
        f'<configuration><input><net-file value="{net.name}"/><route-files value="road.rou.xml"/>'
        "</input></configuration>")
    save_geotiff(Terrain(np.zeros((41, 141)), -50.0, -100.0, 5.0, 5.0), tmp_path / "flat.tif")
    text = (NETWORKS / "hills" / "observed.toml").read_text()
    text = text.replace('sumocfg = "hills.sumocfg"', 'sumocfg = "road.sumocfg"')
    text = text.replace('terrain = "../../terrain/hills.tif"', 'terrain = "flat.tif"')
    text = text.replace("count = 2 ", "count = 1 ")
    first, second = text.split("[[uav.initial]]")[1:3]
    text = text.split("[[uav.initial]]")[0] + "[[uav.initial]]\nx = 52.0\ny = 0.0\nz = 20.0\nheading = 0.0\n\n" + \
        second[second.index("[objective]"):]
    (tmp_path / "scenario.toml").write_text(text)
    return load_scenario(tmp_path / "scenario.toml")


def wall_terrain(height: float = 30.0) -> Terrain:
    """Flat ground (41 m x 41 m, 1 m cells) with a wall ``height`` [m] tall along x = 10 m."""
    xs = np.arange(0.0, 41.0, 1.0)
    X, Y = np.meshgrid(xs, xs)
    return Terrain(np.where(np.abs(X - 10.0) <= 1.0, height, 0.0), 0.0, 0.0, 1.0, 1.0)
