"""Rerun recordings, checked headless by reading the saved .rrd back."""

from __future__ import annotations

import dataclasses
from collections import defaultdict

import numpy as np
import pytest
import rerun as rr
from rerun.chunk import RrdReader

from cosim.app.run import execute, prepare

from .conftest import HILLS, NETWORKS, read_csv

GREEN, RED = [40, 200, 70], [230, 40, 40]


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    rr.set_strict_mode(True)  # a bad log call raises instead of warning
    scenario, terrain = prepare(HILLS)
    scenario = dataclasses.replace(scenario, duration=6.0)
    out = tmp_path_factory.mktemp("rec") / "run"
    outcome, summary = execute(scenario, terrain, out, record=True)
    assert outcome.status == "finished"
    return out, summary


def rows(path, entity, static=False):
    chunks = RrdReader(str(path)).stream().filter(content=entity, is_static=static).to_chunks()
    batches = [c.to_record_batch() for c in chunks]
    out = defaultdict(list)
    for b in batches:
        for name in b.schema.names:
            if name not in ("log_time", "sim_time"):  # timestamps: not needed here
                out[name] += b.column(name).to_pylist()
    return sum(c.num_rows for c in chunks), out


def test_static_terrain_roads_and_parameters(recorded):
    out, _ = recorded
    rrd = out / "recording.rrd"
    n, mesh = rows(rrd, "/world/terrain", static=True)
    assert n == 1 and len(mesh["Mesh3D:vertex_positions"][0]) > 10_000
    n, roads = rows(rrd, "/world/roads", static=True)
    assert n == 1 and len(roads["LineStrips3D:strips"][0]) == 100  # every lane of the hills network
    n, text = rows(rrd, "/scenario", static=True)
    assert n == 1 and "safe_distance" in text["TextDocument:text"][0][0]


def test_one_row_per_sample(recorded):
    out, _ = recorded
    samples = len({r["t"] for r in read_csv(out / "uavs.csv")})
    for entity in ("/world/vehicles", "/world/uavs", "/world/uavs/body", "/world/sight"):
        n, data = rows(out / "recording.rrd", entity)
        assert n == samples, entity
        assert sorted(data["step"]) == list(range(samples))


def test_sight_lines_match_the_trace(recorded):
    out, _ = recorded
    vis = read_csv(out / "visibility.csv")
    per_step = defaultdict(list)
    for r in vis:
        if r["in_cone"] == "1":
            per_step[round(float(r["t"]) * 10)].append(int(r["los_clear"]))
    _, data = rows(out / "recording.rrd", "/world/sight")
    assert sum(len(v) for v in per_step.values()) > 0
    for step, strips, colours in zip(data["step"], data["LineStrips3D:strips"], data["LineStrips3D:colors"]):
        flags = per_step.get(step, [])
        assert len(strips or []) == len(flags)
        rgb = [[(c >> 24) & 255, (c >> 16) & 255, (c >> 8) & 255] for c in (colours or [])]
        assert rgb == [GREEN if f else RED for f in flags]


def test_metrics_series_match_the_summary(recorded):
    out, summary = recorded
    rrd = out / "recording.rrd"
    _, sep = rows(rrd, "/metrics/separation")
    assert min(v[0] for v in sep["Scalars:scalars"]) == pytest.approx(summary.min_separation)
    _, clear = rows(rrd, "/metrics/clearance")
    assert min(v[0] for v in clear["Scalars:scalars"]) == pytest.approx(summary.min_clearance)
    _, planner = rows(rrd, "/metrics/planner_time")
    assert max(v[0] for v in planner["Scalars:scalars"]) == pytest.approx(summary.planner_time_max)
    assert len(planner["Scalars:scalars"]) == summary.periods - 1  # from the second period on
    n, total = rows(rrd, "/metrics/objective/total")
    assert n == summary.periods
    plans = {round(float(r["t"]), 3): float(r["objective"]) for r in read_csv(out / "plans.csv")}
    assert sorted(v[0] for v in total["Scalars:scalars"]) == pytest.approx(sorted(plans.values()))
    _, bound = rows(rrd, "/metrics/objective/bound")
    bounds = {round(float(r["t"]), 3): float(r["bound"]) for r in read_csv(out / "plans.csv")}
    assert sorted(v[0] for v in bound["Scalars:scalars"]) == pytest.approx(sorted(bounds.values()))
    n, log = rows(rrd, "/planner")
    assert n == summary.periods
    assert all(text[0].startswith("optimal: ") for text in log["TextLog:text"])


def test_observed_mode_shows_predicted_vehicles(tmp_path):
    scenario, terrain = prepare(NETWORKS / "hills" / "observed.toml", planner="nearest")
    scenario = dataclasses.replace(scenario, duration=4.0)
    outcome, _ = execute(scenario, terrain, tmp_path / "obs", record=True)
    n, data = rows(tmp_path / "obs" / "recording.rrd", "/world/vehicles/predicted")
    assert n == outcome.periods
    n, _ = rows(tmp_path / "obs" / "recording.rrd", "/world/predictions")
    assert n == outcome.periods


def test_no_record_writes_no_recording(tmp_path):
    from cosim.cli import main

    assert main(["run", str(HILLS), "--out", str(tmp_path / "r"), "--no-record", "--quiet", "--planner",
                 "voronoi"]) == 0
    assert not (tmp_path / "r" / "recording.rrd").exists() and (tmp_path / "r" / "uavs.csv").exists()


def test_vehicles_hidden_by_terrain_are_marked(tmp_path):
    """In the city with a wide camera (Voronoi tracking: many blocked sight lines), a vehicle is
    drawn red exactly at the samples where it is in some cone and every such sight line is
    blocked, green where some UAV sees it, grey otherwise."""
    rr.set_strict_mode(True)
    scenario, terrain = prepare(NETWORKS / "urban" / "wide.toml", planner="voronoi")
    scenario = dataclasses.replace(scenario, duration=16.0)  # the first hidden vehicle: t = 11.9 s
    out = tmp_path / "run"
    execute(scenario, terrain, out, record=True)
    cone, seen = defaultdict(bool), defaultdict(bool)
    for r in read_csv(out / "visibility.csv"):
        key = (round(float(r["t"]) * 10), r["vehicle"])
        cone[key] |= r["in_cone"] == "1"
        seen[key] |= r["in_cone"] == "1" and r["los_clear"] == "1"
    _, data = rows(out / "recording.rrd", "/world/vehicles")
    hidden = 0
    for step, labels, colours in zip(data["step"], data["Points3D:labels"], data["Points3D:colors"]):
        for label, c in zip(labels, colours):
            vid = label.removesuffix(" (hidden by terrain)")
            key = (step, vid)
            want = GREEN if seen[key] else RED if cone[key] else [150, 150, 150]
            assert [(c >> 24) & 255, (c >> 16) & 255, (c >> 8) & 255] == want
            assert label.endswith("(hidden by terrain)") == (cone[key] and not seen[key])
            hidden += cone[key] and not seen[key]
    assert hidden > 0


def test_the_assignment_line_bends_at_the_waypoint_round_a_building(tmp_path):
    """The city (urban) with the team planner: where a UAV's way to its vehicle goes round a
    building (``PlanResult.waypoints``), its assignment line has three points, the middle one
    a free node of the way (``detours.FreeSpace``) at the UAV's altitude; elsewhere two."""
    from cosim.planners.team.detours import FreeSpace

    rr.set_strict_mode(True)
    scenario, terrain = prepare(NETWORKS / "urban" / "scenario.toml", planner="team")
    scenario = dataclasses.replace(scenario, duration=25.0)
    out = tmp_path / "team"
    execute(scenario, terrain, out, record=True)
    n, data = rows(out / "recording.rrd", "/world/assignment")
    strips = [np.asarray(s) for sample in data["LineStrips3D:strips"] for s in sample]
    bent = [s for s in strips if len(s) == 3]
    assert bent and all(len(s) in (2, 3) for s in strips)
    c = scenario.constraints
    space = FreeSpace(terrain, c.z_max, c.terrain_margin, scenario.limits.v_max * scenario.planner.h)
    for s in bent:
        i, j = round((s[1, 1] - space.y0) / space.dy), round((s[1, 0] - space.x0) / space.dx)
        assert space.free[i, j] and s[1, 2] == pytest.approx(s[0, 2])


def test_team_runs_draw_the_assignment_and_every_target_s_age(tmp_path):
    """hills40 with the team planner, 5 s: one assignment line per UAV at every sample after the
    first plan knew vehicles, from the UAV to its vehicle; an age series per target, 0 when seen."""
    rr.set_strict_mode(True)
    scenario, terrain = prepare(NETWORKS / "hills40" / "scenario.toml", planner="team")
    scenario = dataclasses.replace(scenario, duration=5.0)
    out = tmp_path / "team"
    execute(scenario, terrain, out, record=True)
    rrd = out / "recording.rrd"
    n, data = rows(rrd, "/world/assignment")
    assert n > 0 and all(len(strips) == scenario.uav_count for strips in data["LineStrips3D:strips"])
    uavs = {(r["t"], r["uav"]): (float(r["x"]), float(r["y"])) for r in read_csv(out / "uavs.csv")}
    step = data["step"][-1]
    first = data["LineStrips3D:strips"][-1][0][0]
    t = f"{step * scenario.step_length:.3f}"
    assert first[:2] == pytest.approx(uavs[t, "0"], abs=1e-5)
    vehicles = read_csv(out / "vehicles.csv")
    for vid in {r["vehicle"] for r in vehicles}:
        n, ages = rows(rrd, f"/metrics/age/{vid}")
        mine = [r for r in vehicles if r["vehicle"] == vid]
        assert n == len(mine)
        values = [a[0] for a in ages["Scalars:scalars"]]
        assert all((v == 0.0) == (r["observed"] == "1") or (v == 0.0 and i == 0)
                   for i, (v, r) in enumerate(zip(values, mine)))
