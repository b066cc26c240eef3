"""Route enumeration on tiny networks against hand-derived routes; sampling; weights; cap."""

from __future__ import annotations

import numpy as np
import pytest

from cosim.traffic.predict import PredictionSettings, RoutePredictor

from . import tiny_networks as nets

TIMES = np.array([0.0, 1.0, 2.0, 3.0])


def edges(prediction):
    """Normal edges of each hypothesis, as a set of tuples."""
    return {tuple(lane.rsplit("_", 1)[0] for lane in lanes if not lane.startswith(":"))
            for lanes in prediction.lanes}


def predict(net, lane, pos, speed, times=TIMES, settings=PredictionSettings(), **kw):
    return RoutePredictor(net, settings).predict("v", lane, pos, speed, "passenger", times, 0.0, **kw)


def test_straight_road_and_dead_end(tmp_path):
    net = nets.straight(tmp_path)
    p = predict(net, "AB_0", 10.0, 10.0)
    assert edges(p) == {("AB",)}
    assert np.allclose(p.positions[0, :, 0] - p.positions[0, 0, 0], [0, 10, 20, 30], atol=1e-6)
    far = predict(net, "AB_0", 10.0, 10.0, times=np.array([0.0, 10.0, 30.0, 60.0]))
    assert edges(far) == {("AB", "BC")}
    end = far.positions[0, -1]
    assert end[0] == pytest.approx(200.0, abs=8.0) and np.allclose(far.positions[0, -1], far.positions[0, -2])


def test_t_junction_branches_in_two(tmp_path):
    p = predict(nets.t_junction(tmp_path), "WC_0", 80.0, 10.0)
    assert edges(p) == {("WC", "CE"), ("WC", "CS")}
    assert p.count == 2 and np.allclose(p.weights, 0.5)
    # the two hypotheses agree before the junction and differ after it
    assert np.allclose(p.positions[0, :2], p.positions[1, :2], atol=1e-9)
    assert np.linalg.norm(p.positions[0, -1] - p.positions[1, -1]) > 5.0


def test_diamond_has_both_sides(tmp_path):
    # 50 m + 2 x 128 m diagonals + junctions < 400 m = 20 m/s x 20 s
    p = predict(nets.diamond(tmp_path), "SA_0", 50.0, 20.0, times=np.array([0.0, 5.0, 10.0, 20.0]))
    assert edges(p) == {("SA", "AB", "BD", "DE"), ("SA", "AC", "CD", "DE")}


def test_loop_comes_back_and_terminates(tmp_path):
    p = predict(nets.loop(tmp_path), "e12_0", 0.0, 10.0, times=np.array([0.0, 10.0, 25.0]))
    (route,) = edges(p)
    assert route[:5] == ("e12", "e23", "e34", "e41", "e12")


def test_turnaround_only_where_the_network_has_one(tmp_path):
    """netconvert puts turnarounds at the dead ends A and C (not at the through node B)."""
    five = np.array([0.0, 5.0])  # 50 m: past the end of BC
    without = predict(nets.two_way(tmp_path, turnarounds=False), "BC_0", 70.0, 10.0, times=five)
    assert edges(without) == {("BC",)}  # dead end: held at C
    with_t = predict(nets.two_way(tmp_path, turnarounds=True), "BC_0", 70.0, 10.0, times=five)
    assert edges(with_t) == {("BC", "CB")}
    through = predict(nets.two_way(tmp_path, turnarounds=True), "AB_0", 70.0, 10.0, times=five)
    assert edges(through) == {("AB", "BC")}  # no U-turn at B: the network has none there


def test_vehicle_on_an_internal_junction_lane(tmp_path):
    net = nets.t_junction(tmp_path)
    predictor = RoutePredictor(net)
    internal = [lane for lane in predictor.successors("WC_0", "passenger")]
    assert all(lane.startswith(":") for lane in internal) and len(internal) == 2
    p = predictor.predict("v", internal[0], 1.0, 10.0, "passenger", TIMES, 0.0)
    assert p.count == 1 and p.lanes[0][0] == internal[0]
    assert len(edges(p)) == 1 and next(iter(edges(p)))[0] in ("CE", "CS")


def test_vehicle_about_to_leave_the_network(tmp_path):
    p = predict(nets.straight(tmp_path), "BC_0", 99.0, 10.0)
    assert edges(p) == {("BC",)} and p.count == 1
    assert np.allclose(p.positions[0, 1:], p.positions[0, -1])  # held at the end


def test_speed_zero_is_one_standing_hypothesis(tmp_path):
    p = predict(nets.t_junction(tmp_path), "WC_0", 99.0, 0.0)
    assert p.count == 1 and np.allclose(p.positions[0], p.positions[0, 0])


def test_age_fans_hypotheses_out(tmp_path):
    """A vehicle last seen 3 s ago is predicted from there: 30 m further, past the junction."""
    net = nets.t_junction(tmp_path)
    fresh = predict(net, "WC_0", 60.0, 10.0, times=np.array([0.0, 1.0]))
    old = predict(net, "WC_0", 60.0, 10.0, times=np.array([0.0, 1.0]), age=3.0)
    assert fresh.count == 1 and old.count == 2
    assert old.positions[0, 0, 0] == pytest.approx(fresh.positions[0, 0, 0] + 30.0, abs=1e-6)


def test_cap_keeps_most_likely_and_reports_the_cut(tmp_path):
    net = nets.diamond(tmp_path)
    settings = PredictionSettings(max_hypotheses=1, weights="turns")
    p = predict(net, "SA_0", 50.0, 20.0, times=np.array([0.0, 15.0]), settings=settings)
    assert p.count == 1 and p.cut == 1 and p.weights.sum() == pytest.approx(1.0)


def test_route_weights_are_an_oracle(tmp_path):
    net = nets.t_junction(tmp_path)
    settings = PredictionSettings(weights="route")
    p = predict(net, "WC_0", 80.0, 10.0, settings=settings, route=("WC", "CS"))
    by_route = dict(zip([tuple(e for e in lanes if not e.startswith(":")) for lanes in p.lanes], p.weights))
    assert by_route[("WC_0", "CS_0")] == 1.0 and by_route[("WC_0", "CE_0")] == 0.0


def test_turn_weights_split_at_each_junction(tmp_path):
    net = nets.t_junction(tmp_path)
    p = predict(net, "WC_0", 80.0, 10.0, settings=PredictionSettings(weights="turns"))
    assert np.allclose(p.weights, [0.5, 0.5])


def test_speed_limit_model_uses_lane_speeds(tmp_path):
    net = nets.straight(tmp_path)
    p = predict(net, "AB_0", 10.0, 2.0, settings=PredictionSettings(speed_model="limits"))
    step = np.diff(p.positions[0, :, 0])
    assert np.allclose(step, 10.0, atol=1e-6)  # lane speed 10 m/s, not the observed 2 m/s


def test_sampled_points_lie_on_the_lane_shapes(tmp_path):
    net = nets.t_junction(tmp_path)
    predictor = RoutePredictor(net)
    p = predictor.predict("v", "WC_0", 50.0, 7.0, "passenger", np.linspace(0, 12, 25), 0.0)
    for k, lanes in enumerate(p.lanes):
        pts = np.vstack([predictor.lanes[lane].shape for lane in lanes])
        for q in p.positions[k]:
            d = np.min([np.linalg.norm(np.cross(b - a, q - a)) / max(np.linalg.norm(b - a), 1e-9)
                        + max(0.0, np.dot(q - b, a - b) < 0) for a, b in zip(pts[:-1], pts[1:])])
            assert d < 1e-6


def test_hypotheses_cover_sumo_ground_truth_on_hills():
    """The benchmark's check, on the default scenario: every vehicle-period's real lanes
    lie on one hypothesis (the enumeration misses no route SUMO drives).  How close the
    constant-speed positions come is reported by the benchmark, not asserted: vehicles
    in groups brake for their leaders and yield at junctions (measured: 76 % of
    vehicle-periods within 0.5 m + 15 % of the distance driven)."""
    import importlib.util
    import sys

    from .conftest import HILLS, ROOT

    spec = importlib.util.spec_from_file_location("coverage", ROOT / "benchmarks" / "prediction_coverage.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    c = module.measure(HILLS, tolerance=0.5, relative=0.15)
    assert c.scored > 100
    assert c.on_route == c.scored
    assert c.median_miss < 0.5
