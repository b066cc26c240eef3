"""The team layer and the team planner (beyond the paper): the assignment against brute force,
reach times against a plain loop, the revisit metrics against a recount of the traces, the
planners' constraints and determinism, and the ``[team]`` keys."""

from __future__ import annotations

import dataclasses
import itertools
import math
import zlib
from collections import defaultdict

import numpy as np
import pytest

from cosim.app.run import execute, prepare
from cosim.errors import InputError
from cosim.planners.team.assignment import Assigner, assign, expected_reach_times, reach_times

from .conftest import NETWORKS, read_csv
from .helpers import variant


def brute_force(cost: np.ndarray) -> float:
    """The least summed cost over every map of the K UAVs to the L vehicles in which no vehicle
    has more than ceil(K / L) UAVs (each at most once when K <= L)."""
    K, L = cost.shape
    cap = max(1, math.ceil(K / L))
    best = math.inf
    for pick in itertools.product(range(L), repeat=K):
        if max(pick.count(j) for j in set(pick)) <= cap:
            best = min(best, sum(cost[i, j] for i, j in enumerate(pick)))
    return best


@pytest.mark.parametrize("K, L", [(1, 1), (2, 3), (3, 3), (4, 6), (4, 2), (3, 1), (4, 5)])
def test_the_assignment_is_the_least_cost_one_brute_force(K, L):
    rng = np.random.default_rng(zlib.crc32(f"assign {K} {L}".encode()))
    for _ in range(20):
        cost = rng.uniform(-10.0, 30.0, size=(K, L)).round(1)  # ties happen
        pick = assign(cost)
        assert pick.shape == (K,) and (pick >= 0).all()
        counts = np.bincount(pick, minlength=L)
        assert counts.max() <= max(1, math.ceil(K / L))
        assert cost[np.arange(K), pick].sum() == pytest.approx(brute_force(cost), abs=1e-9)


def test_no_vehicle_no_assignment():
    assert (assign(np.zeros((3, 0))) == -1).all()


def test_reach_times_against_a_plain_loop():
    rng = np.random.default_rng(zlib.crc32(b"reach"))
    x, y = rng.uniform(0, 200, 4), rng.uniform(0, 200, 4)
    paths = rng.uniform(0, 200, (5, 4, 3))
    times = np.array([0.0, 1.0, 2.0, 3.0])
    radius = rng.uniform(0, 20, 5)
    got = reach_times(x, y, paths, times, 5.0, radius)
    for i in range(4):
        for j in range(5):
            want = None
            for s, t in enumerate(times):
                if math.hypot(x[i] - paths[j, s, 0], y[i] - paths[j, s, 1]) - radius[j] <= 5.0 * t:
                    want = t
                    break
            if want is None:
                missing = math.hypot(x[i] - paths[j, -1, 0], y[i] - paths[j, -1, 1]) - radius[j] - 5.0 * times[-1]
                want = times[-1] + missing / 5.0
            assert got[i, j] == pytest.approx(want, abs=1e-12)


def test_reach_times_counting_the_turn_against_a_plain_loop():
    """``reach_model = "turn"``: the first sample time at which the pull's time to reach the
    path point (``reach_time``: turning on the spot or on the tightest circle, then straight;
    plus a detour's excess length) is within it, else the time to the last point; a vehicle
    straight behind costs the half turn, pi / omega_max, more than one ahead."""
    from cosim.planners.mpc.bounds.terminal import reach_time

    rng = np.random.default_rng(zlib.crc32(b"reach turn"))
    x, y, heading = rng.uniform(0, 200, 4), rng.uniform(0, 200, 4), rng.uniform(-math.pi, math.pi, 4)
    paths = rng.uniform(0, 200, (5, 4, 3))
    times = np.array([0.0, 1.0, 2.0, 3.0])
    radius = rng.uniform(0, 20, 5)
    extra = rng.uniform(0, 30, (4, 5, 4)) * (rng.random((4, 5, 4)) < 0.3)
    straight = np.hypot(x[:, None, None] - paths[None, :, :, 0], y[:, None, None] - paths[None, :, :, 1])
    for lengths in (None, straight + extra):
        got = reach_times(x, y, paths, times, 5.0, radius, lengths, heading, 0.5)
        for i in range(4):
            for j in range(5):
                def t_to(s):
                    t = float(reach_time(np.array(x[i]), np.array(y[i]), np.array(heading[i]), paths[j, s, 0],
                                         paths[j, s, 1], np.array(radius[j]), 5.0, 0.5))
                    return t if lengths is None else t + extra[i, j, s] / 5.0
                want = next((t for s, t in enumerate(times) if t_to(s) <= t), t_to(len(times) - 1))
                assert got[i, j] == pytest.approx(want, abs=1e-12)
    ahead = np.array([[[100.0, 0.0, 0.0]] * 4, [[-100.0, 0.0, 0.0]] * 4])
    both = reach_times(np.zeros(1), np.zeros(1), ahead, times, 5.0, np.full(2, 10.0), None, np.zeros(1), 0.5)
    assert both[0, 1] - both[0, 0] == pytest.approx(math.pi / 0.5)
    assert reach_times(np.zeros(1), np.zeros(1), ahead, times, 5.0, np.full(2, 10.0))[0, 1] == both[0, 0]


def _prediction(vid, positions, weights):
    from cosim.traffic.predict import VehiclePrediction
    return VehiclePrediction(vid, positions, np.asarray(weights, dtype=float),
                             tuple(("l",) for _ in weights), 0.0)


def test_expected_reach_times_against_a_plain_loop():
    """Each vehicle's reach time is the weighted mean of ``reach_times`` to its hypotheses, one
    by one, with the footprint's radius at the cruise altitude above each hypothesis' start."""
    rng = np.random.default_rng(zlib.crc32(b"expected reach"))
    x, y = rng.uniform(0, 300, 3), rng.uniform(0, 300, 3)
    times = np.arange(0.0, 11.0)
    counts = [1, 3, 2]
    preds = [_prediction(str(j), np.concatenate([rng.uniform(0, 300, (n, len(times), 2)),
                                                  rng.uniform(0, 5, (n, len(times), 1))], axis=2),
                         rng.uniform(0.1, 1.0, n)) for j, n in enumerate(counts)]
    cruise, tan_half = 25.0, math.tan(math.pi / 4)
    got = expected_reach_times(x, y, preds, times, 7.0, cruise, tan_half)
    for j, p in enumerate(preds):
        want = 0.0
        for n in range(p.count):
            r = (cruise - p.positions[n, 0, 2]) * tan_half
            want += p.weights[n] / p.weights.sum() * reach_times(x, y, p.positions[n:n + 1], times, 7.0,
                                                                   np.array([r]))[:, 0]
        assert got[:, j] == pytest.approx(want, abs=1e-12)
    assert expected_reach_times(x, y, [], times, 7.0, cruise, tan_half).shape == (3, 0)


def test_with_a_lookahead_the_layer_takes_the_vehicle_driving_toward_the_uav():
    """Two vehicles 300 m from one UAV (Delta1 = 20 m/s), one driving toward it at 14 m/s, one
    away: over the horizon's 3 s their mean paths are as far, so without the lookahead the
    vehicle driving away is as cheap as the other (its reach time is judged where it is after
    3 s), with a 30 s lookahead the one driving toward the UAV is reached sooner, is assigned,
    and the other's reach time grows by the chase (300 m at 6 m/s closing speed)."""
    from cosim.model.uav import UavState
    from cosim.planners import Observation
    from cosim.planners.base import TeamSettings

    def drive(sign, times):  # starts 300 m east of the UAV, at x = 300 - sign 14 t
        return np.stack([300.0 - sign * 14.0 * times, np.zeros_like(times), np.zeros_like(times)], axis=1)[None]

    short, long = np.arange(0.0, 4.0), np.arange(0.0, 31.0)
    uavs = UavState.of([0.0], [0.0], [20.0], [0.0])
    preds = tuple(_prediction(v, drive(s, short), [1.0]) for v, s in (("away", -1), ("toward", 1)))
    ahead = tuple(_prediction(v, drive(s, long), [1.0]) for v, s in (("away", -1), ("toward", 1)))
    settings = TeamSettings(age_weight=0.0, keep_bonus=0.0, lookahead=30.0)
    layer = Assigner(settings, math.pi / 2, 20.0, 20.0)
    none = layer.cost(Observation(0.0, uavs, preds, short[1:], np.ones(3)))
    cost = layer.cost(Observation(0.0, uavs, preds, short[1:], np.ones(3), ahead, long[1:]))
    assert none[0, 1] < none[0, 0]          # 3 s of approach already count without the lookahead
    assert cost[0, 1] < none[0, 1] and cost[0, 0] > none[0, 0] + 10.0
    assert cost[0, 1] == pytest.approx(math.ceil((300 - 20) / 34.0), abs=1e-9)   # met at the first sample
    assert layer.decide(Observation(0.0, uavs, preds, short[1:], np.ones(3), ahead, long[1:])) == ("toward",)
    np.testing.assert_array_equal(settings.lookahead_times(1.0), long[1:])
    np.testing.assert_array_equal(TeamSettings(lookahead=2.5).lookahead_times(1.0), [1.0, 2.0, 3.0])
    assert len(TeamSettings().lookahead_times(1.0)) == 0


def test_the_lookahead_reaches_the_team_planner_only(tmp_path):
    """The loop predicts the known vehicles at ``TeamSettings.lookahead_times`` for the team planner
    (the same vehicles, in the same order, as the horizon's predictions) and for no other."""
    from cosim.planners import make_planner

    path = variant(tmp_path, (r"^\[planner\]", "[team]\nlookahead = 10.0\n\n[planner]"))
    for name in ("team", "assign"):
        scenario, terrain = prepare(path, planner=name)
        scenario = dataclasses.replace(scenario, duration=4.0)
        planner = make_planner(scenario.problem, terrain)
        got = []
        plan = planner.plan

        def spy(observation, plan=plan):
            got.append(observation)
            return plan(observation)

        planner.plan = spy
        execute(scenario, terrain, None, planner=planner)
        assert got and any(o.predictions for o in got)
        for o in got:
            if name == "team":
                np.testing.assert_array_equal(o.lookahead_times, np.arange(1.0, 11.0))
                assert [p.id for p in o.lookahead] == [p.id for p in o.predictions]
                assert all(p.positions.shape[1] == 11 for p in o.lookahead)
                for a, b in zip(o.lookahead, o.predictions):  # both start from the same estimate
                    np.testing.assert_allclose(a.weights @ a.positions[:, 0], b.weights @ b.positions[:, 0])
            else:
                assert o.lookahead == () and len(o.lookahead_times) == 0


def recount(run_dir, dt):
    """The revisit metrics from the trace files alone (the metrics module's definitions)."""
    vehicles = read_csv(run_dir / "vehicles.csv")
    uavs = read_csv(run_dir / "uavs.csv")
    sees = defaultdict(bool)
    for r in read_csv(run_dir / "visibility.csv"):
        if r["in_cone"] == "1" and r["los_clear"] == "1":
            sees[r["t"], r["uav"]] = True
    runs, longest, age, intervals, present = defaultdict(int), defaultdict(int), defaultdict(int), defaultdict(list), \
        defaultdict(int)
    unseen_at = set()
    for r in vehicles:
        vid = r["vehicle"]
        present[vid] += 1
        if r["observed"] == "1":
            if runs[vid]:
                intervals[vid].append(runs[vid])
            runs[vid] = 0
        else:
            runs[vid] += 1
            unseen_at.add(r["t"])
        longest[vid] = max(longest[vid], runs[vid])
        age[vid] += runs[vid]
    for vid, n in runs.items():
        if n:
            intervals[vid].append(n)
    idle = defaultdict(int)
    for r in uavs:
        if r["t"] in unseen_at and float(r["v"]) == 0.0 and float(r["u"]) == 0.0 and not sees[r["t"], r["uav"]]:
            idle[r["uav"]] += 1
    every = [n for v in intervals.values() for n in v]
    return dict(longest_unseen_mean=np.mean(list(longest.values())) * dt,
                unseen_interval_mean=np.mean(every) * dt,
                age_mean=sum(age.values()) * dt / sum(present.values()),
                idle_time_max=max([idle[str(i)] for i in range(len({r["uav"] for r in uavs}))]) * dt,
                longest=({v: round(n * dt, 9) for v, n in longest.items()}),
                age=({v: round(n * dt * dt, 9) for v, n in age.items()}))


@pytest.mark.parametrize("planner", ["team", "mpc"])
def test_revisit_metrics_agree_with_a_recount_of_the_traces(tmp_path, planner):
    """hills40 for 20 s: the team planner, and the paper's MPC (where a UAV idles)."""
    scenario, terrain = prepare(NETWORKS / "hills40" / "scenario.toml", planner=planner)
    scenario = dataclasses.replace(scenario, duration=20.0)
    _, summary = execute(scenario, terrain, tmp_path / "run")
    want = recount(tmp_path / "run", scenario.step_length)
    for key in ("longest_unseen_mean", "unseen_interval_mean", "age_mean", "idle_time_max"):
        assert getattr(summary, key) == pytest.approx(want[key], abs=1e-9), key
    assert summary.longest_unseen_by_vehicle == want["longest"]
    assert summary.age_integral_by_vehicle == pytest.approx(want["age"], abs=1e-9)
    assert summary.longest_unseen == max(want["longest"].values())
    if planner == "mpc":
        assert summary.idle_time_max > 0  # the MPC leaves a UAV with nothing near it hovering


@pytest.mark.parametrize("planner", ["team", "assign"])
def test_the_team_planners_keep_the_constraints_and_repeat_with_a_seed(tmp_path, planner):
    scenario, terrain = prepare(NETWORKS / "hills40" / "scenario.toml", planner=planner)
    scenario = dataclasses.replace(scenario, duration=15.0, seed=3, initial_jitter=5.0)
    traces = []
    for k in range(2):
        outcome, summary = execute(scenario, terrain, tmp_path / f"run{k}")  # raises on a violation of (2)-(4)
        assert outcome.status == "finished"
        assert summary.min_separation >= scenario.constraints.safe_distance
        traces.append([(tmp_path / f"run{k}" / n).read_bytes() for n in ("uavs.csv", "vehicles.csv", "visibility.csv")])
    assert traces[0] == traces[1]


def test_the_team_planner_gives_every_uav_a_vehicle_and_draws_it_there():
    """6 UAVs, 40 vehicles: each period every UAV is sent to a distinct known vehicle; the
    UAV farthest from any vehicle at the start still moves (the paper's MPC leaves it still)."""
    from cosim.planners import make_planner

    scenario, terrain = prepare(NETWORKS / "hills40" / "scenario.toml", planner="team")
    scenario = dataclasses.replace(scenario, duration=12.0)
    seen = []

    class Assignments:
        def sample(self, r):
            if r.plan is not None and r.predictions:
                seen.append((r.plan.assignment, {p.id for p in r.predictions}, r.controls))

        def finish(self, outcome):
            pass

    execute(scenario, terrain, None, observers=(Assignments(),))
    assert seen
    for pairing, known, _ in seen:
        assert len(pairing) == scenario.uav_count and set(pairing) <= known
        if len(known) >= scenario.uav_count:
            assert len(set(pairing)) == scenario.uav_count
    assert make_planner(scenario.problem, terrain).name == "team"


@pytest.mark.parametrize("line, message", [("age_weight = -1.0", r"team\.age_weight: must be >= 0"),
                                           ("every = 0", r"team\.every: must be >= 1"),
                                           ("speed = 1.0", r"team\.speed"),
                                           ("terminal = -0.5", r"team\.terminal: must be >= 0"),
                                           ("deadline = -60.0", r"team\.deadline: must be >= 0"),
                                           ("lookahead = -1.0", r"team\.lookahead: must be >= 0"),
                                           ('pull_path = "over"', r"team\.pull_path: must be one of around, straight"),
                                           ('reach_model = "time"', r"team\.reach_model: must be one of distance")])
def test_a_bad_team_key_is_one_clear_error(tmp_path, line, message):
    path = variant(tmp_path, (r"^\[planner\]", f"[team]\n{line}\n\n[planner]"))
    with pytest.raises(InputError, match=message):
        prepare(path)


def test_team_keys_are_read(tmp_path):
    path = variant(tmp_path, (r"^\[planner\]", "[team]\nage_weight = 0.5\nevery = 3\nterminal = 2.0\n"
                                                 "deadline = 45.0\noverdue_weight = 4.0\nlookahead = 12.0\n"
                                                 "pull_path = \"straight\"\n\n[planner]"))
    scenario, _ = prepare(path)
    assert scenario.problem.team.lookahead == 12.0
    assert scenario.problem.team.age_weight == 0.5 and scenario.problem.team.every == 3
    assert scenario.problem.team.terminal == 2.0
    assert scenario.problem.team.deadline == 45.0 and scenario.problem.team.overdue_weight == 4.0
    assert scenario.problem.team.pull_path == "straight"


def test_ages_against_a_plain_recount():
    """``AgeTracker``: each vehicle's age at each plan time is the time since the last plan
    time at which it was within some UAV's footprint radius (z_i - z_j) tan(alpha / 2), or
    since it was first known, recounted by a plain loop over random UAV and vehicle paths
    (vehicles appearing and leaving)."""
    from cosim.model.uav import UavState
    from cosim.planners import Observation
    from cosim.planners.ages import AgeTracker
    from cosim.traffic.predict import VehiclePrediction

    rng = np.random.default_rng(zlib.crc32(b"ages"))
    alpha, K, T = math.pi / 2, 3, 40
    tracker = AgeTracker(alpha)
    uav = rng.uniform(0, 200, (T, K, 2)).cumsum(axis=0) * 0.05
    alt = rng.uniform(10, 30, (T, K))
    cars = {f"v{j}": (int(rng.integers(0, T // 2)), int(rng.integers(T // 2, T)),
                      rng.uniform(0, 100, (T, 3)) * [1, 1, 0.1]) for j in range(6)}
    first, last, ages = {}, {}, []
    for t in range(T):
        present = [vid for vid, (a, b, _) in cars.items() if a <= t <= b]
        preds = tuple(VehiclePrediction(vid, cars[vid][2][t][None, None, :].repeat(2, axis=1), np.ones(1),
                                        (("l",),), float(t)) for vid in present)
        obs = Observation(float(t), UavState.of(uav[t, :, 0], uav[t, :, 1], alt[t], np.zeros(K)), preds,
                          np.array([1.0]), np.array([1.0]))
        got = tracker.update(obs, obs.vehicle_positions())
        for j, vid in enumerate(present):
            p = cars[vid][2][t]
            first.setdefault(vid, t)
            if any(math.hypot(uav[t, i, 0] - p[0], uav[t, i, 1] - p[1]) <= (alt[t, i] - p[2]) * math.tan(alpha / 2)
                   for i in range(K)):
                last[vid] = t
            assert got[j] == pytest.approx(t - last.get(vid, first[vid]))
            ages.append((got[j], t > first[vid]))
    # both cases occurred: vehicles seen again after they were first known, and vehicles waiting
    assert any(a == 0 and later for a, later in ages) and max(a for a, _ in ages) > 5


def test_a_vehicle_in_the_cone_but_hidden_by_the_terrain_ages():
    """``AgeTracker`` with the terrain: a vehicle inside a UAV's cone behind a building (the
    sight line blocked) is not seen, and ages; with the cone only (no terrain: the reference
    rule, the planners without a line of sight) it counts as seen at every plan time."""
    from cosim.model.terrain import Terrain
    from cosim.model.uav import UavState
    from cosim.model.visibility import sight
    from cosim.planners import Observation
    from cosim.planners.ages import AgeTracker
    from cosim.traffic.predict import VehiclePrediction

    h = np.zeros((41, 41))
    h[:, 20:23] = 25.0  # x = 40..44 m
    terrain = Terrain(h, 0.0, 0.0, 2.0, 2.0)
    uav, car = np.array([30.0, 40.0, 30.0]), np.array([50.0, 40.0, 0.0])
    seen = sight(uav[None], car[None], terrain, math.pi / 2)
    assert seen.in_cone[0, 0] and not seen.clear[0, 0]
    ages = {}
    for name, t in (("sight", terrain), ("cone", None)):
        tracker = AgeTracker(math.pi / 2, t)
        for k in range(4):
            obs = Observation(float(k), UavState.of([uav[0]], [uav[1]], [uav[2]], [0.0]),
                              (VehiclePrediction("v", car[None, None, :].repeat(2, axis=1), np.ones(1), (("l",),),
                                                 float(k)),), np.array([1.0]), np.array([1.0]))
            ages[name] = tracker.update(obs, obs.vehicle_positions())[0]
    assert ages == {"sight": 3.0, "cone": 0.0}


def test_the_age_term_keys_are_validated(tmp_path):
    """objective.age and team.climb, team.age: >= 0; objective.age > 0 with the exact mode is
    refused in one line (its bounds do not have the term)."""
    for table, key in (("objective", "age"), ("team", "climb"), ("team", "age")):
        if table == "objective":
            path = variant(tmp_path, (r"^\[objective\]", f"[objective]\n{key} = -0.1"))
        else:
            path = variant(tmp_path, (r"^\[planner\]", f"[team]\n{key} = -0.1\n\n[planner]"))
        with pytest.raises(InputError, match=rf"{table}\.{key}: must be >= 0"):
            prepare(path)
    path = variant(tmp_path, (r"^\[objective\]", "[objective]\nage = 0.05"),
                   (r"^\[planner\]", "[planner]\nmode = \"exact\""))
    with pytest.raises(InputError, match=r"objective\.age: the age-of-information term needs planner\.mode"):
        prepare(path)
    path = variant(tmp_path, (r"^\[objective\]", "[objective]\nage = 0.05"),
                   (r"^\[planner\]", "[team]\nclimb = 1.0\nage = 0.02\n\n[planner]"))
    scenario, _ = prepare(path)
    assert scenario.objective.age == 0.05 and scenario.problem.team.climb == 1.0 and scenario.problem.team.age == 0.02


def lone_uav_and_car(altitude, xs, offset):
    """The hills scenario with one UAV at altitude ``altitude(constraints)`` [m], placed at the first (x, y) with x
    in ``xs`` and y in 30..85 m that keeps (2)-(4), heading east, and one vehicle standing at
    (x, y) + ``offset`` [m] (kept on the map): the scenario, its terrain, the observation, the
    UAV's position and the vehicle's."""
    from cosim.model.uav import UavState, state_violations
    from cosim.planners import Observation
    from cosim.traffic.predict import VehiclePrediction

    scenario, terrain = prepare(NETWORKS / "hills" / "scenario.toml", planner="team")
    scenario = scenario.with_uav_count(1)
    c = scenario.constraints
    z0 = altitude(c)
    x0, y0 = next((x, y) for x in xs for y in np.arange(30.0, 90.0, 5.0)
                  if not state_violations(UavState.of([x], [y], [z0], [0.0]), terrain, c))
    car = np.clip(np.array([x0, y0]) + offset, 1.0, 119.0)
    times, weights = scenario.planner.sample_times()
    pos = np.tile(np.append(car, terrain.height(car[:1], car[1:])[0]), (1, len(times) + 1, 1))
    obs = Observation(0.0, UavState.of([x0], [y0], [z0], [0.0]),
                      (VehiclePrediction("v", pos, np.ones(1), (("l",),), 0.0),), times, weights)
    return scenario, terrain, obs, (x0, y0), car


@pytest.mark.parametrize("behind", [math.pi, 2.0])
def test_a_uav_facing_away_from_its_vehicle_turns_toward_it(behind):
    """The pull counts the turn (``bounds.terminal.turn_cost``): a UAV whose assigned vehicle
    stands far behind it (out of reach within the horizon) does not hover, it turns toward it
    (without the turn every move took it farther first, and hovering was cheapest); and with
    the turn left out (``turning`` off) and the vehicle straight behind it does hover, so the
    test sees the difference."""
    from cosim.planners.team import TeamPlanner

    scenario, terrain, obs, (x0, y0), car = lone_uav_and_car(
        lambda c: 0.5 * (c.z_min + c.z_max), np.arange(30.0, 90.0, 5.0),
        120.0 * np.array([math.cos(behind), math.sin(behind)]))
    start = abs(math.atan2(car[1] - y0, car[0] - x0))

    def first_turn(turning):
        planner = TeamPlanner(scenario.problem, terrain)
        if not turning:
            planner.targets_of = (lambda f: lambda o: dataclasses.replace(f(o), turning=False))(planner.targets_of)
        plan = planner.plan(obs)
        heading = float(plan.predicted.heading[0, -1])
        return plan, abs((math.atan2(car[1] - plan.predicted.y[0, -1], car[0] - plan.predicted.x[0, -1]) - heading
                          + math.pi) % (2 * math.pi) - math.pi)

    plan, end = first_turn(True)
    assert plan.sequence.omega[0, 0] != 0.0 and end < start - 0.5
    if behind == math.pi:  # straight behind: by distance alone every plan is worse than hovering
        plan, end = first_turn(False)
        assert plan.sequence.v[0, 0] == 0.0 and plan.sequence.omega[0, 0] == 0.0


def test_the_team_terminal_term_adds_the_nearest_owners_pull():
    """``team.terminal`` = kappa > 0: each UAV's pull weights are those toward its assigned
    vehicle plus the MPC terminal term's toward the vehicles it is the nearest UAV to (kappa c /
    (Delta1 L) each); 0 leaves the assigned vehicle's alone."""
    from cosim.model.uav import UavState
    from cosim.planners import Observation
    from cosim.planners.mpc.hypotheses import terminal_weights
    from cosim.planners.team import TeamPlanner
    from cosim.planners.team.planner import pull_weights

    scenario, terrain = prepare(NETWORKS / "hills" / "scenario.toml", planner="team")
    scenario = scenario.with_uav_count(2)
    times, weights = scenario.planner.sample_times()
    cars = [(20.0, 20.0), (30.0, 25.0), (100.0, 100.0)]
    preds = tuple(_prediction(str(j), np.tile([x, y, float(terrain.height(np.array([x]), np.array([y]))[0])],
                                              (2, len(times) + 1, 1)), [0.3, 0.7]) for j, (x, y) in enumerate(cars))
    obs = Observation(0.0, UavState.of([25.0, 90.0], [25.0, 95.0], [20.0, 20.0], [0.0, 0.0]), preds, times, weights)
    got = {}
    for kappa in (0.0, 1.0):
        problem = dataclasses.replace(scenario.problem, team=dataclasses.replace(scenario.problem.team, terminal=kappa))
        planner = TeamPlanner(problem, terrain)
        targets = planner.targets_of(obs)
        scale = problem.team.pull * (problem.objective.c + problem.objective.gamma * problem.limits.v_max) \
            / problem.limits.v_max
        want = pull_weights(planner.assigner.pairing, obs, targets, scale)
        if kappa:
            voronoi = dataclasses.replace(problem, objective=dataclasses.replace(problem.objective, terminal=kappa))
            near = terminal_weights(obs, targets.weights, targets.starts, voronoi)
            assert (near[0, :4] > 0).all() and (near[1, 4:] > 0).all() and near[0, 4:].sum() == near[1, :4].sum() == 0
            want = want + near
        np.testing.assert_allclose(targets.owned, want, rtol=0, atol=1e-15)
        got[kappa] = targets.owned
    assert (got[1.0] > got[0.0]).sum() == 6   # every hypothesis gained its owner's pull


def test_a_revisit_deadline_serves_the_vehicle_about_to_break_it():
    """``team.deadline`` D: a vehicle whose age will be past D when the quickest UAV can reach
    it is served before a nearer one (age weight 0, so only the deadline can do it); the term
    (``overdue``: age + least reach over the UAVs - D, at least 0) is one number per vehicle,
    the same in every UAV's row, so it never changes which UAV is quicker to a vehicle."""
    from cosim.model.uav import UavState
    from cosim.planners import Observation
    from cosim.planners.base import TeamSettings
    from cosim.planners.team.assignment import overdue

    reach = np.array([[3.0, 10.0, 1.0], [5.0, 2.0, 7.0]])
    np.testing.assert_array_equal(overdue(np.array([58.0, 10.0, 59.5]), reach, 60.0), [1.0, 0.0, 0.5])

    times = np.arange(1.0, 4.0)
    still = lambda x: np.tile([x, 0.0, 0.0], (1, 4, 1))  # noqa: E731
    preds = (_prediction("near", still(50.0), [1.0]), _prediction("far", still(400.0), [1.0]))
    uavs = UavState.of([0.0], [0.0], [20.0], [0.0])  # one UAV, two vehicles: it serves one
    picks, costs = {}, {}
    for D in (0.0, 30.0):
        layer = Assigner(TeamSettings(age_weight=0.0, keep_bonus=0.0, deadline=D), math.pi / 2, 20.0, 20.0)
        layer.tracker.update(Observation(0.0, uavs, preds, times, np.ones(3)), np.array([[50.0, 0, 0], [400.0, 0, 0]]))
        later = Observation(28.0, uavs, preds, times, np.ones(3))  # both unseen for 28 s
        costs[D] = layer.cost(later)
        picks[D] = layer.decide(later)
    assert picks[0.0] == ("near",) and picks[30.0] == ("far",)
    gap = costs[0.0] - costs[30.0]                       # what the deadline took off
    assert gap[0, 0] == 0.0 and gap[0, 1] > 0.0
    assert gap[0, 1] == pytest.approx(10.0 * (layer.last_ages[1] + costs[0.0][0, 1] - 30.0))


def test_the_pull_outweighs_the_flight_it_asks_for():
    """Where a second of flight at Delta1 costs more effort than c (gamma Delta1 > c, as on
    jacksboro), a UAV whose vehicle is ahead out of the horizon's reach still flies toward it:
    each second of the pull costs c + gamma Delta1.  At the scale c alone (pull = c / (c +
    gamma Delta1) gives it) it hovers, the defect this scale mends."""
    from cosim.planners.team import TeamPlanner

    scenario, terrain, obs, (x0, y0), _ = lone_uav_and_car(lambda c: c.z_max, np.arange(10.0, 40.0, 5.0),
                                                           np.array([75.0, 0.0]))
    problem = scenario.problem
    gamma = 1.25 * problem.objective.c / problem.limits.v_max
    problem = dataclasses.replace(problem, objective=dataclasses.replace(problem.objective, gamma=gamma))
    scale = problem.objective.c / (problem.objective.c + gamma * problem.limits.v_max)
    moved = {}
    for pull in (1.0, scale):
        p = dataclasses.replace(problem, team=dataclasses.replace(problem.team, pull=pull, age=0.0))
        plan = TeamPlanner(p, terrain).plan(obs)
        moved[pull] = float(np.hypot(plan.predicted.x[0, -1] - x0, plan.predicted.y[0, -1] - y0))
    assert moved[1.0] > 0.0 and moved[scale] == 0.0


@pytest.mark.parametrize("every", [1, 3])
def test_the_layer_decides_every_so_many_periods_and_at_once_when_a_vehicle_goes(every):
    """With team.every = k the pairing is decided at periods 0, k, 2k, ... and held between,
    even where the cost has come to prefer another vehicle; a vehicle that is no longer
    known is replaced at once."""
    from cosim.model.uav import UavState
    from cosim.planners import Observation
    from cosim.planners.base import TeamSettings

    times = np.arange(1.0, 4.0)
    still = lambda x: np.tile([x, 0.0, 0.0], (1, 4, 1))  # noqa: E731
    uavs = UavState.of([0.0], [0.0], [20.0], [0.0])
    layer = Assigner(TeamSettings(age_weight=0.0, keep_bonus=0.0, every=every), math.pi / 2, 20.0, 20.0)
    first = (_prediction("a", still(50.0), [1.0]), _prediction("b", still(400.0), [1.0]))
    assert layer.decide(Observation(0.0, uavs, first, times, np.ones(3))) == ("a",)
    moved = (_prediction("a", still(900.0), [1.0]), _prediction("b", still(400.0), [1.0]))  # now b is nearer
    picks = [layer.decide(Observation(float(t), uavs, moved, times, np.ones(3)))[0] for t in range(1, 5)]
    assert picks == (["b"] * 4 if every == 1 else ["a", "a", "b", "b"])
    gone = (_prediction("b", still(400.0), [1.0]), _prediction("c", still(30.0), [1.0]))
    held = Assigner(TeamSettings(age_weight=0.0, keep_bonus=0.0, every=every), math.pi / 2, 20.0, 20.0)
    held.decide(Observation(0.0, uavs, first, times, np.ones(3)))
    assert held.decide(Observation(1.0, uavs, gone, times, np.ones(3))) == ("c",)


def test_a_uav_beside_another_goes_round_it_to_its_vehicle():
    """Two UAVs 10.8 m apart (delta_s = 10 m), the second left ahead of the first, watching
    its vehicle below it; the first's vehicle stands 155 m off to its right.  Every forward
    move of the first passes within 10 m of the second, so the best-ranked nodes of a narrow
    beam (16, berlin's automatic width) all break (3): with the check at the leaves only
    (``MpcTuning.beam_separation`` off) hovering is the only feasible plan and the UAV hovers
    (as two UAVs did for 45 s on berlin); with the team planner's setting it turns away from
    its neighbour and flies toward its vehicle."""
    from cosim.model.uav import UavState, state_violations
    from cosim.planners import Observation
    from cosim.planners.mpc.tuning import DEFAULT_TUNING
    from cosim.planners.team.planner import TEAM_TUNING, TeamPlanner
    from cosim.traffic.predict import VehiclePrediction

    scenario, terrain = prepare(NETWORKS / "berlin" / "scenario.toml", planner="team")
    scenario = scenario.with_uav_count(2)
    problem = dataclasses.replace(scenario.problem, planner=dataclasses.replace(scenario.problem.planner, beam=16))
    x0, y0 = 1000.0, 1000.0
    xb, yb = x0 + 10.8 * math.cos(math.radians(43.4)), y0 + 10.8 * math.sin(math.radians(43.4))
    car = (x0 + 155.0 * math.cos(math.radians(-42.0)), y0 + 155.0 * math.sin(math.radians(-42.0)))
    times, weights = scenario.planner.sample_times()

    def still(vid, x, y):
        z = float(terrain.height(np.array([x]), np.array([y]))[0])
        return VehiclePrediction(vid, np.tile([x, y, z], (1, len(times) + 1, 1)), np.ones(1), (("l",),), 0.0)

    uavs = UavState.of([x0, xb], [y0, yb], [40.0, 38.5], [0.0, 1.0])
    assert not state_violations(uavs, terrain, scenario.constraints)
    obs = Observation(0.0, uavs, (still("a", *car), still("b", xb, yb)), times, weights)
    left = {}
    for name, tuning in (("leaves", DEFAULT_TUNING), ("beam", TEAM_TUNING)):
        planner = TeamPlanner(problem, terrain, tuning)
        planner.assigner.pairing = ("a", "b")  # as it was: the keep bonus holds it
        plan = planner.plan(obs)
        assert plan.assignment == ("a", "b")
        left[name] = math.hypot(plan.predicted.x[0, -1] - car[0], plan.predicted.y[0, -1] - car[1])
        p = plan.predicted
        sep = np.sqrt((p.x[0] - p.x[1]) ** 2 + (p.y[0] - p.y[1]) ** 2 + (p.z[0] - p.z[1]) ** 2)
        assert sep.min() >= scenario.constraints.safe_distance
    assert left["leaves"] == pytest.approx(155.0)  # hovered
    assert left["beam"] < 155.0 - 2 * scenario.limits.v_max  # flew toward it
