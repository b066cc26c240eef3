"""``cosim import``: a georeferenced network and a DEM into a scenario that runs; bad input
is one line, exit 2, nothing written."""

from __future__ import annotations

import dataclasses
import json

import numpy as np

from cosim.app.run import execute, prepare
from cosim.model.dem import save_geotiff
from cosim.model.terrain import Terrain

from .conftest import run_cli
from .test_georef import LAT0, LON0, dems, utm_network


def test_import_writes_a_scenario_that_runs_and_keeps_the_constraints(tmp_path, capsys):
    net = utm_network(tmp_path)
    geo, _ = dems(tmp_path, net)
    out = tmp_path / "scenarios" / "town"
    assert run_cli("import", "--net", str(net), "--dem", str(geo), "--out", str(out), "--vehicles", "8",
                   "--uavs", "2", "--seed", "4") == 0
    assert "cosim run" in capsys.readouterr().out
    assert sorted(p.name for p in out.iterdir()) == ["scenario.toml", "town.dem.tif", "town.net.xml", "town.rou.xml",
                                                     "town.sumocfg"]
    assert sorted(p.name for p in out.parent.iterdir()) == ["town"]  # no temporary directory left
    scenario, terrain = prepare(out / "scenario.toml")  # the initial states keep (2)-(4)
    assert scenario.uav_count == 2 and scenario.seed == 4
    scenario = dataclasses.replace(scenario, duration=10.0)
    outcome, summary = execute(scenario, terrain, tmp_path / "run")  # raises on any violation
    assert outcome.status == "finished"
    assert summary.min_separation >= scenario.constraints.safe_distance
    assert summary.min_clearance > scenario.constraints.terrain_margin
    routes = (out / "town.rou.xml").read_text()
    assert routes.count("<vehicle ") == 8
    again = tmp_path / "again"
    assert run_cli("import", "--net", str(net), "--dem", str(geo), "--out", str(again), "--vehicles", "8",
                   "--uavs", "2", "--seed", "4") == 0
    assert (again / "again.rou.xml").read_text() == (out / "town.rou.xml").read_text()  # same seed, same demand
    assert (again / "scenario.toml").read_text().replace("again", "town") == (out / "scenario.toml").read_text()


def test_bad_input_is_one_line_exit_2_nothing_written(tmp_path, capsys):
    net = utm_network(tmp_path)
    small = tmp_path / "small.tif"
    save_geotiff(Terrain(np.zeros((10, 10)), LON0 + 0.5, LAT0, 0.0001, 0.0001), small, crs="EPSG:4326")
    cases = [
        (["--dem", str(small)], "does not cover the network"),
        ([], "give exactly one of --dem DEM and --flat"),
        (["--flat", "--dem", str(small)], "give exactly one of --dem DEM and --flat"),
        (["--flat", "--routes", str(tmp_path / "none.rou.xml")], "route file does not exist"),
    ]
    for extra, message in cases:
        out = tmp_path / "out"
        assert run_cli("import", "--net", str(net), "--out", str(out), *extra) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and message in err, err
        assert not out.exists()
        assert not [p for p in tmp_path.iterdir() if p.name.startswith(".out.")]
    existing = tmp_path / "taken"
    existing.mkdir()
    assert run_cli("import", "--net", str(net), "--flat", "--out", str(existing)) == 2
    assert "exists (use --overwrite" in capsys.readouterr().err
    assert run_cli("import", "--net", str(net), "--flat", "--out", str(existing), "--overwrite", "--vehicles",
                   "3") == 0
    assert json.dumps(sorted(p.name for p in existing.iterdir())).count("taken") == 4
