"""End to end: the default scenario for its full duration, checked from the written trace."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from collections import defaultdict

import numpy as np
import pytest

from cosim.config.scenario import load_scenario
from cosim.model.dem import load_dem
from cosim.observers.trace import TraceWriter, prepare_run_dir
from cosim.planners import make_planner
from cosim.sim.loop import run
from cosim.traffic import roads

from .conftest import HILLS, JACKSBORO, read_csv, run_cli
from .helpers import TOLERANCE


def uav_table(run_dir):
    rows = read_csv(run_dir / "uavs.csv")
    by_t = defaultdict(dict)
    for r in rows:
        by_t[float(r["t"])][int(r["uav"])] = np.array([float(r["x"]), float(r["y"]), float(r["z"])])
    return rows, by_t


def test_run_is_complete_and_self_describing(hills_run):
    info = json.loads((hills_run / "run.json").read_text())
    scenario = load_scenario(HILLS)
    assert info["status"] == "finished" and info["samples"] == 301
    assert info["scenario"]["planner"]["N"] == 3 and info["files"]["terrain"].endswith("hills.tif")
    rows, by_t = uav_table(hills_run)
    assert sorted(by_t) == pytest.approx([k * 0.1 for k in range(301)])
    assert all(len(v) == scenario.uav_count for v in by_t.values())
    vehicles = read_csv(hills_run / "vehicles.csv")
    vis = read_csv(hills_run / "visibility.csv")
    per_t = defaultdict(int)
    for r in vehicles:
        per_t[r["t"]] += 1
    assert len(vis) == sum(n * scenario.uav_count for n in per_t.values())
    plans = read_csv(hills_run / "plans.csv")
    assert len(plans) == 30 * scenario.uav_count


def test_exact_plans_are_reported_optimal_in_trace_and_summary(hills_run):
    plans = read_csv(hills_run / "plans.csv")
    assert plans and {p["stop"] for p in plans} == {"optimal"}
    assert all(float(p["gap"]) == 0.0 and float(p["bound"]) == float(p["objective"]) for p in plans)
    summary = json.loads((hills_run / "summary.json").read_text())
    assert summary["optimal_share"] == 1.0 and summary["gap_max"] == 0.0
    assert summary["periods"] == len(plans) // 2  # two UAVs


def test_constraints_never_break_along_the_trace(hills_run):
    scenario = load_scenario(HILLS)
    terrain = load_dem(scenario.terrain_path)
    c = scenario.constraints
    _, by_t = uav_table(hills_run)
    positions = np.array([[by_t[t][i] for i in sorted(by_t[t])] for t in sorted(by_t)])  # (T, K, 3)
    z = positions[..., 2]
    assert z.min() >= c.z_min - 1e-6 and z.max() <= c.z_max + 1e-6  # (2)
    d = np.linalg.norm(positions[:, 0] - positions[:, 1], axis=-1)
    assert d.min() >= c.safe_distance  # (3)
    clearance = z - terrain.height(positions[..., 0], positions[..., 1])
    assert clearance.min() > c.terrain_margin  # (4)
    moved = np.linalg.norm(positions[-1, :, :2] - positions[0, :, :2], axis=-1)
    assert moved.min() > 10.0  # the UAVs actually flew


def test_every_vehicle_sumo_reports_is_in_the_trace_on_the_terrain(hills_run, tmp_path):
    """Ground truth from SUMO's own FCD output of the same configuration and seed."""
    scenario = load_scenario(HILLS)
    fcd = tmp_path / "fcd.xml"
    end = scenario.duration + scenario.step_length
    roads.run_sumo("sumo", ["-c", scenario.sumo.config, "--seed", scenario.seed, "--step-length",
                            scenario.step_length, "--end", end, "--fcd-output", fcd, "--no-step-log", "true"])
    truth = {}
    for _, elem in ET.iterparse(fcd):
        if elem.tag == "timestep":
            t = round(float(elem.get("time")), 3)
            truth[t] = {v.get("id"): (float(v.get("x")), float(v.get("y")), float(v.get("z")))
                        for v in elem.iter("vehicle")}
    traced = defaultdict(dict)
    for r in read_csv(hills_run / "vehicles.csv"):
        traced[round(float(r["t"]), 3)][r["vehicle"]] = (float(r["x"]), float(r["y"]), float(r["z"]))
    assert sorted(traced) == sorted(t for t in truth if t <= scenario.duration)
    assert sum(len(v) for v in traced.values()) > 1000
    for t, vehicles in truth.items():
        assert set(traced[t]) == set(vehicles), t
        for vid, pos in vehicles.items():
            assert np.allclose(traced[t][vid], pos, atol=0.01)  # FCD rounds to 2 decimals
    terrain = load_dem(scenario.terrain_path)
    xyz = np.array([p for v in traced.values() for p in v.values()])
    assert np.abs(xyz[:, 2] - terrain.height(xyz[:, 0], xyz[:, 1])).max() <= TOLERANCE["hills"]


def test_visibility_flags_agree_with_geometry(hills_run):
    scenario = load_scenario(HILLS)
    terrain = load_dem(scenario.terrain_path)
    _, by_t = uav_table(hills_run)
    vehicles = {(r["t"], r["vehicle"]): np.array([float(r["x"]), float(r["y"]), float(r["z"])])
                for r in read_csv(hills_run / "vehicles.csv")}
    vis = read_csv(hills_run / "visibility.csv")
    seen = 0
    for r in vis:
        uav = by_t[float(r["t"])][int(r["uav"])]
        car = vehicles[(r["t"], r["vehicle"])]
        horizontal = np.hypot(*(uav[:2] - car[:2]))
        assert int(r["in_cone"]) == int(horizontal <= (uav[2] - car[2]) * np.tan(scenario.cone_angle / 2))
        assert float(r["distance"]) == pytest.approx(np.linalg.norm(uav - car), abs=1e-5)
        if int(r["in_cone"]):
            lifted = car.copy()
            lifted[2] = max(car[2], float(terrain.height(car[0], car[1])))
            assert int(r["los_clear"]) == int(terrain.line_of_sight([uav], [lifted])[0])
            seen += int(r["los_clear"])
    assert seen > 0


def test_same_scenario_and_seed_give_the_same_trace(hills_run, tmp_path):
    again = tmp_path / "again"
    assert run_cli("run", str(HILLS), "--out", str(again), "--quiet") == 0
    for name in ("uavs.csv", "vehicles.csv", "visibility.csv"):
        assert (again / name).read_bytes() == (hills_run / name).read_bytes(), name


class Crash:
    def __init__(self, at):
        self.at = at

    def sample(self, record):
        if record.index == self.at:
            raise RuntimeError("observer crashed")

    def finish(self, outcome):
        pass


def test_a_crash_keeps_everything_simulated_so_far(tmp_path):
    scenario = load_scenario(HILLS)
    terrain = load_dem(scenario.terrain_path)
    out = prepare_run_dir(tmp_path / "crashed", overwrite=False)
    trace = TraceWriter(out, scenario)
    with pytest.raises(RuntimeError, match="observer crashed"):
        run(scenario, terrain, make_planner(scenario.problem, terrain), [trace, Crash(at=57)])
    info = json.loads((out / "run.json").read_text())
    assert info["status"] == "failed" and "observer crashed" in info["error"]
    times = {r["t"] for r in read_csv(out / "uavs.csv")}
    assert len(times) == 58  # samples 0..57 were written before the crash


def test_jacksboro_runs(tmp_path):
    out = tmp_path / "jb"
    assert run_cli("run", str(JACKSBORO), "--out", str(out), "--quiet") == 0
    info = json.loads((out / "run.json").read_text())
    assert info["status"] == "finished" and info["samples"] == 601
    scenario = load_scenario(JACKSBORO)
    terrain = load_dem(scenario.terrain_path)
    rows = read_csv(out / "uavs.csv")
    xyz = np.array([[float(r["x"]), float(r["y"]), float(r["z"])] for r in rows])
    assert (xyz[:, 2] - terrain.height(xyz[:, 0], xyz[:, 1])).min() > scenario.constraints.terrain_margin


def test_overwrite_leaves_no_file_of_the_old_run(tmp_path):
    """A recorded run, then ``--overwrite --no-record`` into the same directory with another
    planner: every file there is the new run's, and no ``recording.rrd`` is left."""
    from cosim.observers.trace import MANIFEST

    from .helpers import variant

    path = variant(tmp_path, (r"^duration = 30.0", "duration = 2.0"))
    out = tmp_path / "run"
    assert run_cli("run", str(path), "--out", str(out), "--quiet") == 0
    assert (out / "recording.rrd").is_file() and (out / "objective.csv").is_file()
    old = {p.name for p in out.iterdir()}
    assert old <= set(MANIFEST), old - set(MANIFEST)  # every file a run writes is in the manifest
    stale = {name: (out / name).stat().st_mtime_ns for name in old}
    assert run_cli("run", str(path), "--out", str(out), "--quiet", "--overwrite", "--no-record",
                   "--planner", "voronoi") == 0
    now = {p.name for p in out.iterdir()}
    assert "recording.rrd" not in now
    assert now == old - {"recording.rrd"}
    assert json.loads((out / "summary.json").read_text())["planner"] == "voronoi"
    assert json.loads((out / "run.json").read_text())["scenario"]["planner"]["name"] == "voronoi"
    assert all((out / name).stat().st_mtime_ns >= stale[name] for name in now)


def test_sweep_workers_is_a_deprecated_spelling_of_jobs(capsys):
    from cosim.cli import _parser

    args = _parser().parse_args(["sweep", "s.toml", "--out", "o", "--workers", "3"])
    assert args.jobs == 3
    assert "--workers is deprecated, use --jobs" in capsys.readouterr().err
