"""The information model: observed mode predicts unseen vehicles from their last observation."""

from __future__ import annotations

import json
from collections import defaultdict

import numpy as np
import pytest

from cosim.model.dem import load_dem
from cosim.model.uav import Control, UavState, step
from cosim.observers.trace import TraceWriter, prepare_run_dir
from cosim.planners import PlanResult
from cosim.sim.loop import run
from cosim.traffic.information import InformationModel
from cosim.traffic.sumo_files import VehicleState

from .conftest import NETWORKS, read_csv, run_cli
from .helpers import straight_scenario


def vehicle(vid, x):
    return VehicleState(vid, x, 0.0, 0.0, 3.0, 0.0, "AB", "AB_0", x, ("AB",), 0, "passenger")


def test_full_mode_knows_everything_observed_mode_only_what_was_seen():
    full, observed = InformationModel("full"), InformationModel("observed")
    cars = [vehicle("a", 10.0), vehicle("b", 20.0)]
    for model in (full, observed):
        model.update(0.0, cars, np.array([True, False]))
    assert [o.state.id for o in full.known()] == ["a", "b"]
    assert [o.state.id for o in observed.known()] == ["a"]  # b never seen: unknown
    later = [vehicle("a", 13.0), vehicle("b", 23.0)]
    observed.update(1.0, later, np.array([False, False]))
    (a,) = observed.known()
    assert a.time == 0.0 and a.state.x == 10.0  # the last observation is kept
    observed.update(2.0, [vehicle("b", 26.0)], np.array([True]))  # a left the network
    assert [(o.state.id, o.time) for o in observed.known()] == [("b", 2.0)]
    with pytest.raises(ValueError):
        InformationModel("psychic")


def test_hills_observed_runs_end_to_end(tmp_path):
    out = tmp_path / "obs"
    assert run_cli("run", str(NETWORKS / "hills" / "observed.toml"), "--out", str(out), "--quiet") == 0
    assert json.loads((out / "run.json").read_text())["status"] == "finished"
    rows = read_csv(out / "vehicles.csv")
    assert any(r["observed"] == "1" for r in rows)
    for r in rows:
        assert not (r["observed"] == "1" and r["known"] == "0")
    ever_seen = defaultdict(bool)
    for r in rows:  # a vehicle is known exactly from its first observation on
        ever_seen[r["vehicle"]] |= r["observed"] == "1"
        assert (r["known"] == "1") == ever_seen[r["vehicle"]]
    for p in read_csv(out / "predictions.csv"):
        assert float(p["age"]) == pytest.approx(float(p["t"]) - float(p["observed_at"]), abs=1e-6)


class LoseAndChase:
    """Scripted planner: hover until ``chase_at`` [s] (the car drives out of the cone),
    then fly along the road toward the car's *predicted* position."""

    name = "scripted"

    def __init__(self, chase_at):
        self.chase_at = chase_at
        self.estimates = {}

    def plan(self, obs):
        chase = obs.time >= self.chase_at and obs.predictions
        if obs.predictions:
            self.estimates[round(obs.time, 3)] = obs.vehicle_positions()[0].copy()
        if chase:
            target = obs.vehicle_positions()[0]
            v = 5.0 if target[0] - obs.uavs.x[0] > 2.0 else 3.0
        else:
            v = 0.0
        c = Control.of([v], [0.0], [0.0])
        seq = Control(c.v[:, None], c.omega[:, None], c.u[:, None])
        end = step(obs.uavs, c, 1.0)
        pred = UavState(*(np.stack([a, b], axis=1) for a, b in
                          ((obs.uavs.x, end.x), (obs.uavs.y, end.y), (obs.uavs.z, end.z),
                           (obs.uavs.heading, end.heading))))
        return PlanResult(seq, pred)




def test_lost_vehicle_is_predicted_from_its_last_observation_and_reacquired(tmp_path):
    scenario = straight_scenario(tmp_path)
    terrain = load_dem(scenario.terrain_path)
    out = prepare_run_dir(tmp_path / "run", overwrite=False)
    planner = LoseAndChase(chase_at=12.0)
    run(scenario, terrain, planner, [TraceWriter(out, scenario)])
    rows = read_csv(out / "vehicles.csv")
    seen = "".join("S" if r["observed"] == "1" else "-" for r in rows)
    first_lost = seen.index("-")
    regained = seen.index("S", first_lost)
    assert seen[:first_lost] == "S" * first_lost and regained > first_lost  # seen, lost, seen again
    t_lost, t_back = float(rows[first_lost]["t"]), float(rows[regained]["t"])
    assert t_lost < 12.0 < t_back
    last_seen = float(rows[first_lost - 1]["t"])
    gap = [p for p in read_csv(out / "predictions.csv") if t_lost <= float(p["t"]) < t_back]
    assert gap and all(float(p["observed_at"]) == pytest.approx(last_seen) for p in gap)
    assert [float(p["age"]) for p in gap] == sorted(float(p["age"]) for p in gap) and float(gap[-1]["age"]) > 3
    # the planner flew toward the predictions, and they were right: constant speed on the one road
    truth = {round(float(r["t"]), 3): float(r["x"]) for r in rows}
    for t, estimate in planner.estimates.items():
        assert estimate[0] == pytest.approx(truth[t], abs=0.5)
