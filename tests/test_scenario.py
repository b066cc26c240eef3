"""Scenario files: every bad-input case is one line naming file, key and rule; exit 2; nothing written."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from cosim.config.scenario import load_scenario
from cosim.model.dem import load_dem, save_geotiff
from cosim.model.terrain import Terrain

from .conftest import HILLS, NETWORKS, ROOT, run_cli
from .helpers import variant


def hill_top(margin=2.0):
    """A point of the hills DEM higher than Zmax - s_m, with its height."""
    terrain = load_dem(ROOT / "terrain" / "hills.tif")
    j, i = np.unravel_index(np.argmax(terrain.heights), terrain.shape)
    xs, ys = terrain.grid_xy()
    return xs[i], ys[j], terrain.heights[j, i]


CASES = {
    "unknown top-level key": ([(r"^name = \"hills\"", 'name = "hills"\ncolour = "red"')], "colour: unknown key"),
    "unknown nested key": ([(r"^v_max = 5.0", "v_max = 5.0\nvmax = 4.0")], "uav.vmax: unknown key"),
    "wrong type": ([(r"^v_max = 5.0", 'v_max = "fast"')], "uav.v_max: must be a number, got str"),
    "alpha above pi": ([(r"^cone_angle = .*$", "cone_angle = 3.5")], "uav.cone_angle: must be in (0, pi)"),
    "alpha zero": ([(r"^cone_angle = .*$", "cone_angle = 0.0")], "uav.cone_angle: must be in (0, pi)"),
    "zmin >= zmax": ([(r"^z_min = 10.0", "z_min = 30.0")], "uav.z_min: must be < uav.z_max"),
    "negative speed limit": ([(r"^v_max = 5.0", "v_max = -1.0")], "uav.v_max: must be > 0"),
    "negative climb limit": ([(r"^u_max = 0.5", "u_max = -0.5")], "uav.u_max: must be > 0"),
    "negative gamma": ([(r"^gamma = 0.001", "gamma = -0.1")], "objective.gamma: must be >= 0"),
    "negative terminal weight": ([(r"^gamma = 0.001", "gamma = 0.001\nterminal = -1.0")],
                                 "objective.terminal: must be >= 0"),
    "terminal weight not a number": ([(r"^gamma = 0.001", "gamma = 0.001\nterminal = \"on\"")],
                                     "objective.terminal: must be a number"),
    "targets count not an integer": ([(r"^\[objective\]", "[targets]\ncount = 1.5\n\n[objective]")],
                                     "targets.count: must be an integer"),
    "zero max_memory": ([(r"^\[planner\]", "[planner]\nmax_memory = 0.0")], "planner.max_memory: must be > 0"),
    "N below 1": ([(r"^N = 3", "N = 0")], "planner.N: must be >= 1"),
    "N not an integer": ([(r"^N = 3", "N = 2.5")], "planner.N: must be an integer"),
    "unknown planner": ([(r'^name = "mpc"', 'name = "magic"')], "planner.name: planner 'magic': not a built-in name"),
    "missing terrain": ([(r"^terrain = .*$", 'terrain = "/nonexistent/dem.tif"')], "files.terrain: file"),
    "missing sumocfg": ([(r"^sumocfg = .*$", 'sumocfg = "/nonexistent/x.sumocfg"')], "files.sumocfg: file"),
    "missing required key": ([(r"^duration = 30.0.*$", "")], "run.duration: is required"),
    "count mismatch": ([(r"^count = 2", "count = 3")], "uav.initial: must list uav.count = 3 states"),
    "initial state breaks (2)": ([(r"^z = 20.0", "z = 5.0")], "uav.initial[0]: initial state breaks constraints: "
                                                             "UAV 0 breaks (2) altitude band"),
    "initial state breaks (3)": ([(r"^x = 121.6\ny = 63.0", "x = 74.0\ny = 118.0")],
                                 "initial state breaks constraints: UAV 0 and 1 breaks (3) safe distance"),
    "not TOML": ([(r"^\[run\]", "[run")], "not valid TOML"),
    "h not a multiple of the SUMO step": ([(r"^h = 1.0", "h = 0.25")], "planner.h: must be a whole multiple"),
    "unknown MPC mode": ([(r"^N = 3", 'N = 3\nmode = "fast"')], "planner.mode: must be one of bounded, exact"),
    "non-positive budget": ([(r"^N = 3", "N = 3\nbudget = 0")], "planner.budget: must be > 0, got 0"),
    "negative beam": ([(r"^N = 3", "N = 3\nbeam = -4")], "planner.beam: must be >= 0, got -4"),
    "negative deadline": ([(r"^N = 3", "N = 3\ndeadline = -1.0")], "planner.deadline: must be > 0, got -1.0"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_is_one_line_exit_2_nothing_written(case, tmp_path, capsys):
    subs, expected = CASES[case]
    path = variant(tmp_path, *subs)
    out = tmp_path / "run"
    assert run_cli("run", str(path), "--out", str(out), "--quiet") == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert err.startswith(f"cosim: error: {path}") and expected in err, err
    assert "Traceback" not in err
    assert not out.exists()


def test_initial_state_below_terrain_margin_is_refused(tmp_path, capsys):
    x, y, top = hill_top()
    assert top > 30.0
    path = variant(tmp_path, (r"^x = 71.0\ny = 118.0\nz = 20.0", f"x = {x}\ny = {y}\nz = 29.0"))
    assert run_cli("run", str(path), "--out", str(tmp_path / "run")) == 2
    err = capsys.readouterr().err
    assert "uav.initial[0]" in err and "(4) terrain clearance" in err


def test_dem_that_does_not_cover_the_network(tmp_path, capsys):
    small = Terrain(np.zeros((11, 11)), 0.0, 0.0, 5.0, 5.0)
    dem = tmp_path / "small.tif"
    save_geotiff(small, dem)
    path = variant(tmp_path, (r"^terrain = .*$", f'terrain = "{dem}"'))
    assert run_cli("run", str(path), "--out", str(tmp_path / "run")) == 2
    err = capsys.readouterr().err
    assert "files.terrain: DEM small.tif covers x 0.0..50.0" in err and "network spans" in err


def test_existing_run_directory_is_not_overwritten_silently(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    (out / "keep.txt").write_text("precious")
    assert run_cli("run", str(HILLS), "--out", str(out)) == 2
    assert "run directory exists and is not empty (use --overwrite)" in capsys.readouterr().err
    assert (out / "keep.txt").read_text() == "precious"


def test_committed_scenarios_load():
    for path in sorted(NETWORKS.glob("*/scenario.toml")):
        s = load_scenario(path)
        assert s.uav_count == len(s.initial) >= 1 and s.planner.N >= 1


def test_exit_code_2_from_the_console_script(tmp_path):
    """The real process: exit status 2, one line on stderr, no traceback."""
    path = variant(tmp_path, (r"^z_min = 10.0", "z_min = 40.0"))
    proc = subprocess.run([sys.executable, "-m", "cosim.cli", "run", str(path), "--out", str(tmp_path / "r")],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0 and "uav.z_min: must be < uav.z_max" in proc.stderr
    assert proc.stdout == ""
