"""``cosim import``: a georeferenced network and a DEM into a scenario that runs; bad input
is one line, exit 2, nothing written."""

from __future__ import annotations

import csv
import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from cosim.app.run import execute, prepare
from cosim.config.scenario import load_scenario
from cosim.errors import InputError
from cosim.model.dem import save_geotiff
from cosim.model.terrain import Terrain
from cosim.traffic.targets import TargetRule

from .conftest import NETWORKS, ROOT, run_cli
from .helpers import LAT0, LON0, dems, utm_network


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


TINY_OSM = Path(__file__).parent / "data" / "tiny.osm"


def unknown_projection(tmp_path, net):
    """``net`` with its projParameter replaced by a projection PROJ does not know."""
    bogus = tmp_path / "bogus.net.xml"
    text = net.read_text()
    start = text.index('projParameter="') + len('projParameter="')
    bogus.write_text(text[:start] + "+proj=nonsense +zone=99" + text[text.index('"', start):])
    return bogus


def test_a_tiny_osm_extract_imports_and_runs_with_targets_among_background_traffic(tmp_path, capsys):
    """netconvert turns the hand-made extract into a UTM network of passenger roads (the
    footway is dropped); 3 targets among 50 vehicles: only they are predicted, seen and
    measured; the same seed draws the same targets, the background is recorded."""
    out = tmp_path / "tiny"
    assert run_cli("import", "--osm", str(TINY_OSM), "--flat", "--out", str(out), "--vehicles", "50",
                   "--period", "0.2", "--targets", "3", "--uavs", "2", "--seed", "3") == 0
    capsys.readouterr()
    net = (out / "tiny.net.xml").read_text()
    assert "+proj=utm +zone=32" in net and 'netOffset="' in net
    assert "footway" not in net and 'allow="pedestrian"' not in net
    assert (out / "tiny.rou.xml").read_text().count("<vehicle ") == 50
    scenario, terrain = prepare(out / "scenario.toml")
    assert scenario.targets.count == 3
    rule = TargetRule(scenario.targets, scenario.sumo.routes, scenario.seed)
    assert len(rule.drawn) == 3
    assert TargetRule(scenario.targets, scenario.sumo.routes, scenario.seed).drawn == rule.drawn
    scenario = dataclasses.replace(scenario, duration=20.0)
    seen_background = []

    class Background:
        def sample(self, r):
            seen_background.append(len(r.background))
            assert {v.id for v in r.vehicles} <= rule.drawn

        def finish(self, outcome):
            pass

    outcome, summary = execute(scenario, terrain, tmp_path / "run", observers=(Background(),))
    assert outcome.status == "finished" and max(seen_background) > 3
    for name, column in (("vehicles.csv", "vehicle"), ("visibility.csv", "vehicle"), ("predictions.csv", "vehicle")):
        with open(tmp_path / "run" / name) as f:
            ids = {row[column] for row in csv.DictReader(f)}
        assert ids and ids <= rule.drawn, name
    assert set(summary.seen_fraction) <= rule.drawn and summary.seen_fraction
    assert summary.min_separation >= scenario.constraints.safe_distance
    assert summary.min_clearance > scenario.constraints.terrain_margin
    run_json = json.loads((tmp_path / "run" / "run.json").read_text())
    assert run_json["georeference"]["network_projection"].startswith("+proj=utm +zone=32")
    other = TargetRule(dataclasses.replace(scenario.targets), scenario.sumo.routes, scenario.seed + 1)
    assert len(other.drawn) == 3


def test_bad_osm_and_target_input_is_one_line_exit_2_nothing_written(tmp_path, capsys):
    garbage = tmp_path / "garbage.osm"
    garbage.write_text("<osm><node id='1' lat='nope'/>not xml at all")
    net = utm_network(tmp_path)
    geo, _ = dems(tmp_path, net)
    bogus = unknown_projection(tmp_path, net)
    no_crs = tmp_path / "nocrs.tif"
    save_geotiff(Terrain(np.zeros((10, 10)), 0.0, 0.0, 10.0, 10.0), no_crs)
    cases = [
        (["--net", str(bogus), "--dem", str(geo)], "unknown projection '+proj=nonsense +zone=99'"),
        (["--net", str(net), "--dem", str(no_crs)], "the DEM has no CRS"),
        (["--osm", str(garbage), "--flat"], "--osm: netconvert failed on it: Error: Attribute 'lon' is missing"),
        (["--osm", str(tmp_path / "missing.osm"), "--flat"], "OSM file does not exist"),
        (["--osm", str(TINY_OSM), "--net", str(net), "--flat"], "give exactly one of --net"),
        (["--flat"], "give exactly one of --net"),
        (["--osm", str(TINY_OSM), "--flat", "--vehicles", "5", "--targets", "6"], "must be at most --vehicles"),
        (["--osm", str(TINY_OSM), "--flat", "--period", "0"], "--period: must be a finite number > 0"),
        (["--osm", str(TINY_OSM), "--flat", "--vehicles", "20", "--targets", "7"],
         "--targets: only 6 vehicles depart in the first 6 s"),
    ]
    for extra, message in cases:
        out = tmp_path / "out"
        assert run_cli("import", "--out", str(out), *extra) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and message in err, err
        assert not out.exists()
        assert not [p for p in tmp_path.iterdir() if p.name.startswith(".out.")]


def test_targets_table_is_validated_against_the_route_files(tmp_path):
    out = tmp_path / "town"
    net = utm_network(tmp_path)
    assert run_cli("import", "--net", str(net), "--flat", "--out", str(out), "--vehicles", "6") == 0
    text = (out / "scenario.toml").read_text()
    for table, message in (("count = 7", "targets.count: must be at most the 6 vehicles"),
                           ('ids = ["nobody"]', "targets.ids: vehicle 'nobody' is not defined"),
                           ("count = -1", "targets.count: must be >= 0"),
                           ("ids = [3]", "targets.ids: must be a list of non-empty strings"),
                           ("count = 3\ndepart_before = 1.5", "must be at most the 2 vehicles the route files "
                                                              "define departing before 1.5 s")):
        (out / "scenario.toml").write_text(text + f"\n[targets]\n{table}\n")
        with pytest.raises(InputError, match=message.replace("[", r"\[")):
            load_scenario(out / "scenario.toml")


def test_the_committed_braunschweig_example_is_what_the_import_writes_and_it_runs(tmp_path):
    """networks/braunschweig is `cosim import` of SUMO's shipped Braunschweig network (UTM with a
    net offset) over terrain/braunschweig.tif (EPSG:4326), byte for byte; 10 s of it keep
    (2)-(4), with the 8 targets among background traffic."""
    import importlib.util

    from cosim.app.importer import run_import
    from cosim.traffic.roads import sumo_home

    spec = importlib.util.spec_from_file_location("build", ROOT / "networks" / "build.py")
    build = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build)
    out = tmp_path / "braunschweig"
    run_import(sumo_home() / "tools" / "game" / "bs3d" / "bs.net.xml", out, dem=ROOT / "terrain" / "braunschweig.tif",
               **build.BRAUNSCHWEIG_IMPORT)
    committed = ROOT / "networks" / "braunschweig"
    assert sorted(p.name for p in out.iterdir()) == sorted(p.name for p in committed.iterdir())
    for name in ("braunschweig.net.xml", "braunschweig.rou.xml", "braunschweig.sumocfg", "scenario.toml"):
        assert (out / name).read_bytes() == (committed / name).read_bytes(), name
    scenario, terrain = prepare(committed / "scenario.toml")
    assert scenario.targets.count == 8 and scenario.uav_count == 4
    scenario = dataclasses.replace(scenario, duration=10.0)
    background = []

    class Count:
        def sample(self, r):
            background.append(len(r.background))
            assert len(r.vehicles) <= 8

        def finish(self, outcome):
            pass

    outcome, summary = execute(scenario, terrain, tmp_path / "run", observers=(Count(),))
    assert outcome.status == "finished" and max(background) > 50
    assert summary.min_separation >= scenario.constraints.safe_distance
    assert summary.min_clearance > scenario.constraints.terrain_margin


@pytest.mark.parametrize("name", ["berlin", "wusterhausen"])
def test_the_committed_city_scenarios_are_what_their_build_writes(tmp_path, name):
    """networks/berlin and networks/wusterhausen: netconvert's cut of SUMO's Berlin-area OSM
    networks, then `cosim import` with BERLIN_IMPORT (team planner: 24 targets, 8 UAVs), then
    (berlin) the [expect] rows, byte for byte."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("build", ROOT / "networks" / "build.py")
    build = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build)
    out = tmp_path / name
    getattr(build, f"build_{name}")(out)
    committed = ROOT / "networks" / name
    assert sorted(p.name for p in out.iterdir()) == sorted(p.name for p in committed.iterdir())
    for file in (f"{name}.net.xml", f"{name}.rou.xml", f"{name}.sumocfg", "scenario.toml"):
        assert (out / file).read_bytes() == (committed / file).read_bytes(), file
    scenario, _ = prepare(committed / "scenario.toml")
    assert scenario.planner.name == "team" and scenario.uav_count == 8 and scenario.targets.count == 24
    assert scenario.duration == 120.0


def test_import_refuses_bad_options_in_the_user_s_terms_before_writing(tmp_path, capfd):
    """Issue 45, items 1-6: one line naming what the user typed, exit 2, nothing written
    (no folder either); GDAL's and PROJ's own lines do not reach stderr."""
    local = NETWORKS / "hills" / "hills.net.xml"  # no projection: local coordinates
    small = tmp_path / "small.tif"
    save_geotiff(Terrain(np.zeros((10, 10)), 0.0, 0.0, 5.0, 5.0), small)  # 45 x 45 m, no CRS
    net = utm_network(tmp_path)
    geo, _ = dems(tmp_path, net)
    bogus = unknown_projection(tmp_path, net)
    afile = tmp_path / "afile"
    afile.write_text("not a folder")
    cases = [
        (["--net", str(local), "--dem", str(small)], "small.tif: does not cover the network hills.net.xml: the DEM "
         "spans x 0.0..45.0, y 0.0..45.0 and the network x "),
        (["--net", str(bogus), "--dem", str(geo)], "unknown projection '+proj=nonsense +zone=99'"),
        (["--net", str(local), "--flat", "--period", "inf"], "--period: must be a finite number > 0, got inf"),
        (["--net", str(local), "--flat", "--uavs", "0"], "--uavs: must be >= 1, got 0"),
        (["--net", str(local), "--flat", "--uavs", "-2"], "--uavs: must be >= 1, got -2"),
        (["--net", str(local), "--flat", "--vehicles", "0"], "--vehicles: must be >= 1, got 0"),
    ]
    for extra, message in cases:
        out = tmp_path / "new" / "deeper" / "city"
        assert run_cli("import", "--out", str(out), *extra) == 2, extra
        err = capfd.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and message in err, err
        assert "cosim-drape" not in err and ".city." not in err and "ERROR 1" not in err
        assert not (tmp_path / "new").exists()  # no parent folder made for a failed import
    assert run_cli("import", "--net", str(local), "--flat", "--out", str(afile), "--overwrite") == 2
    err = capfd.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "afile: --out: exists and is not a directory" in err
    assert afile.read_text() == "not a folder"


def test_a_sumo_tool_failure_is_one_line_naming_the_tool(tmp_path, capfd):
    """randomTrips on a network whose only road is a footway has no edge to start a trip from:
    one line naming the network, the tool and its first error line, exit 2, nothing written."""
    from cosim.traffic.roads import run_sumo

    (tmp_path / "lone.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="50" y="0"/></nodes>')
    (tmp_path / "lone.edg.xml").write_text('<edges><edge id="e" from="a" to="b" numLanes="1" speed="10" '
                                           'allow="pedestrian"/></edges>')
    net = tmp_path / "lone.net.xml"
    run_sumo("netconvert", ["--node-files", tmp_path / "lone.nod.xml", "--edge-files", tmp_path / "lone.edg.xml",
                            "-o", net])
    capfd.readouterr()
    out = tmp_path / "lonely"
    assert run_cli("import", "--net", str(net), "--flat", "--out", str(out), "--vehicles", "3", "--uavs", "1") == 2
    err = capfd.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    assert "lone.net.xml: --net: randomTrips.py failed on it: Error: no valid edges" in err
    assert not out.exists() and not [p for p in tmp_path.iterdir() if p.name.startswith(".lonely.")]


@pytest.mark.parametrize("suffix", [".osm.pbf", ".osm.bz2"])
def test_pbf_and_bz2_extracts_import_through_pyosmium_and_run(tmp_path, capsys, suffix):
    import osmium

    extract = tmp_path / f"tiny{suffix}"
    with osmium.SimpleWriter(str(extract)) as writer:
        for obj in osmium.FileProcessor(str(TINY_OSM)):
            writer.add(obj)
    out = tmp_path / "tiny"
    assert run_cli("import", "--osm", str(extract), "--flat", "--out", str(out), "--vehicles", "10",
                   "--uavs", "2", "--seed", "3") == 0
    capsys.readouterr()
    assert sorted(p.name for p in out.iterdir()) == ["scenario.toml", "tiny.dem.tif", "tiny.net.xml", "tiny.rou.xml",
                                                     "tiny.sumocfg"]
    scenario, terrain = prepare(out / "scenario.toml")
    outcome, summary = execute(dataclasses.replace(scenario, duration=10.0), terrain, tmp_path / "run")
    assert outcome.status == "finished"  # (2)-(4) are checked at every sample: a violation raises
    assert summary.min_separation >= scenario.constraints.safe_distance
    assert summary.min_clearance > scenario.constraints.terrain_margin
    garbage = tmp_path / f"garbage{suffix}"
    garbage.write_bytes(b"\x00\x01 not osm at all")
    assert run_cli("import", "--osm", str(garbage), "--flat", "--out", str(tmp_path / "g")) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--osm: pyosmium could not read it" in err
    assert not (tmp_path / "g").exists()
