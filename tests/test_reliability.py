"""Reliability: nothing written on a bad start, interrupted runs keep their metrics, oversized
searches refused or bounded, one-line errors, no hang without a viewer."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from cosim.config.scenario import check_roads_on_surface, load_scenario
from cosim.errors import InputError
from cosim.model.dem import load_dem
from cosim.model.terrain import Terrain
from cosim.traffic.scene import Scene

from .conftest import HILLS, NETWORKS, ROOT, read_csv, run_cli
from .helpers import variant


def one_line_error(capsys, message: str) -> str:
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err, err
    return err


def bad_routes_scenario(tmp_path: Path) -> Path:
    """The hills scenario with a vehicle on an edge the network does not have, departing
    late (SUMO would read it only after 200 s without ``--route-steps 0``)."""
    routes = (NETWORKS / "hills" / "hills.rou.xml").read_text()
    routes = routes.replace("</routes>", '    <vehicle id="ghost" depart="250"><route edges="NOWHERE"/></vehicle>\n'
                                         "</routes>")
    (tmp_path / "bad.rou.xml").write_text(routes)
    (tmp_path / "bad.sumocfg").write_text(
        f'<configuration><input><net-file value="{NETWORKS / "hills" / "hills.net.xml"}"/>'
        '<route-files value="bad.rou.xml"/></input></configuration>')
    return variant(tmp_path, (r'^sumocfg = .*$', f'sumocfg = "{tmp_path / "bad.sumocfg"}"'))


def test_a_bad_route_file_leaves_no_run_directory(tmp_path, capsys, monkeypatch):
    path = bad_routes_scenario(tmp_path)
    out = tmp_path / "run"
    assert run_cli("run", str(path), "--out", str(out), "--quiet") == 2
    err = one_line_error(capsys, "SUMO refused it")
    assert "NOWHERE" in err and "bad.sumocfg" in err
    assert not out.exists()
    monkeypatch.chdir(tmp_path)  # without --out: nothing under runs/ either
    assert run_cli("run", str(path), "--quiet") == 2
    capsys.readouterr()
    assert not (tmp_path / "runs").exists()
    # an existing run survives a bad rerun with --overwrite
    good = variant(tmp_path, (r"^duration = 30.0", "duration = 1.0"), name="good.toml")
    assert run_cli("run", str(good), "--out", str(out), "--quiet", "--no-record") == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    assert run_cli("run", str(path), "--out", str(out), "--quiet", "--overwrite") == 2
    capsys.readouterr()
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before


def _start_run(tmp_path: Path, duration: float = 60.0):
    path = variant(tmp_path, (r"^duration = 30.0", f"duration = {duration}"))
    out = tmp_path / "run"
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([sys.executable, "-m", "cosim.cli", "run", str(path), "--out", str(out)],
                            cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return proc, out


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_an_interrupted_run_keeps_its_metrics_and_a_valid_recording(tmp_path, sig):
    proc, out = _start_run(tmp_path)
    objective = out / "objective.csv"
    while proc.poll() is None:  # wait for a few whole planner periods (a finished run fails below)
        if objective.is_file() and len(objective.read_text().splitlines()) > 4:
            break
        time.sleep(0.1)
    proc.send_signal(sig)
    _, err = proc.communicate()
    assert proc.returncode == 130, err
    assert "interrupted" in err.strip().splitlines()[-1]
    summary = json.loads((out / "summary.json").read_text())
    info = json.loads((out / "run.json").read_text())
    assert summary["status"] == info["status"] == "interrupted"
    assert 0 < summary["time_reached"] < 60.0
    uav_rows = read_csv(out / "uavs.csv")
    assert info["samples"] * 2 == len(uav_rows)  # 2 UAVs: whole samples only
    assert float(uav_rows[-1]["t"]) == pytest.approx(summary["time_reached"])
    plans = {r["t"] for r in read_csv(out / "plans.csv")}
    rows = read_csv(out / "objective.csv")
    # every period whose end was simulated, and no other
    completed = [t for t in sorted(plans, key=float) if float(t) + 1.0 <= summary["time_reached"] + 1e-9]
    assert [float(r["t"]) for r in rows] == [float(t) for t in completed]
    assert summary["objective"] == pytest.approx(sum(float(r["objective"]) for r in rows), abs=1e-6)
    verify = subprocess.run([str(Path(sys.executable).with_name("rerun")), "rrd", "verify",
                             str(out / "recording.rrd")], capture_output=True, text=True)
    assert verify.returncode == 0, verify.stderr


def test_exact_search_too_large_is_refused_and_memory_is_bounded(tmp_path, capsys):
    path = variant(tmp_path, (r"^N = 3", "N = 50"), (r"^\[planner\]", '[planner]\nmode = "exact"'))
    assert run_cli("run", str(path), "--out", str(tmp_path / "run"), "--quiet") == 2
    one_line_error(capsys, "planner.N: the exact search's tree would hold b^N = 18^50")
    assert not (tmp_path / "run").exists()
    tiny = variant(tmp_path, (r"^\[planner\]", "[planner]\nmax_memory = 1e-6"), name="tiny.toml")
    assert run_cli("run", str(tiny), "--out", str(tmp_path / "tiny"), "--quiet", "--no-record") == 2
    one_line_error(capsys, "planner.max_memory")
    info = json.loads((tmp_path / "tiny" / "run.json").read_text())
    assert info["status"] == "failed"


def test_cli_input_errors_are_one_line(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert run_cli("run", str(HILLS), "--out", str(blocker / "run"), "--quiet") == 2
    one_line_error(capsys, "--out: cannot write the run directory here")
    assert run_cli("run", str(HILLS), "--planner", "astar", "--quiet") == 2
    err = one_line_error(capsys, "--planner: planner 'astar': not a built-in name")
    assert "voronoi" in err and "mpc" in err
    odd = variant(tmp_path, (r"^duration = 30.0", "duration = 2.05"))
    assert run_cli("run", str(odd), "--out", str(tmp_path / "odd"), "--quiet") == 2
    one_line_error(capsys, "run.duration: must be a whole multiple of run.step_length")
    sweep = tmp_path / "s.toml"
    sweep.write_text(f'name = "s"\nscenario = "{HILLS}"\n[axes]\nseed = "0..1"\n')
    assert run_cli("sweep", str(sweep), "--out", str(tmp_path / "sw"), "--jobs", "0") == 2
    one_line_error(capsys, "--jobs: must be >= 1")
    (tmp_path / "sw2").mkdir()
    (tmp_path / "sw2" / "results.csv").write_text("run\n")
    assert run_cli("sweep", str(sweep), "--out", str(tmp_path / "sw2")) == 2
    one_line_error(capsys, "already holds a sweep")


def test_spawn_without_a_viewer_finishes_and_writes_everything(tmp_path):
    path = variant(tmp_path, (r"^duration = 30.0", "duration = 2.0"))
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "cosim.cli", "run", str(path), "--out", str(out), "--spawn",
                           "--quiet"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr.count("warning: no Rerun viewer") == 1 and len(proc.stderr.strip().splitlines()) == 1
    assert json.loads((out / "summary.json").read_text())["status"] == "finished"
    assert (out / "recording.rrd").stat().st_size > 0


def test_view_web_serves_on_localhost_only(tmp_path, monkeypatch, capsys):
    import cosim.cli

    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / "recording.rrd").write_bytes(b"")
    calls = []
    monkeypatch.setattr(cosim.cli.subprocess, "call", lambda cmd: calls.append(cmd) or 0)
    assert run_cli("view", str(run_dir), "--web") == 0
    cmd = calls[0]
    assert "--web-viewer" in cmd and cmd[cmd.index("--bind") + 1] == "127.0.0.1"
    assert "http://127.0.0.1:9090" in capsys.readouterr().out


def test_an_undraped_network_is_refused(tmp_path):
    scenario = load_scenario(HILLS)
    terrain = load_dem(scenario.terrain_path)
    scene = Scene.read(scenario.sumo)
    check_roads_on_surface(scenario, terrain, scene)  # the committed network lies on its DEM
    higher = Terrain(terrain.heights + 400.0, terrain.x0, terrain.y0, terrain.dx, terrain.dy)
    with pytest.raises(InputError, match=r"files.terrain: the network's roads lie 400.0 m below the DEM .*"
                                         r"cosim import --net hills.net.xml"):
        check_roads_on_surface(scenario, higher, scene)
    lower = Terrain(terrain.heights - 6.0, terrain.x0, terrain.y0, terrain.dx, terrain.dy)
    with pytest.raises(InputError, match="6.0 m above"):
        check_roads_on_surface(scenario, lower, scene)
    check_roads_on_surface(scenario, Terrain(terrain.heights + 4.0, terrain.x0, terrain.y0, terrain.dx,
                                             terrain.dy), scene)  # within the tolerance
    assert np.isfinite(terrain.heights).all()
