"""Bring your own planner: plugins by module:Class and by entry point, in run, check and sweep;
bad plugins as one line with exit 2; the Python API; the docs' examples."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pytest

from cosim.errors import InputError

from .conftest import HILLS, ROOT, read_csv, run_cli
from .helpers import variant

EXAMPLES = ROOT / "docs" / "examples"

BROKEN = {
    "raises.py": '''
import numpy as np

from cosim.planners.tracking.guidance import TrackingPlanner


class Boom(TrackingPlanner):
    name = "boom"

    def goals(self, observation):
        if observation.time >= 2.0:
            raise RuntimeError("out of ideas")
        here = np.column_stack([observation.uavs.x, observation.uavs.y])
        return here, self.cruise_altitude(len(here))
''',
    "climbs.py": '''
import numpy as np

from cosim.model.uav import Control
from cosim.planners.base import PlanResult


class Climb:
    """Climbs at full rate forever: breaks (2) once at Zmax."""

    name = "climb"

    def __init__(self, problem, terrain):
        self.problem = problem

    def plan(self, observation):
        K = len(observation.uavs.x)
        u = np.full((K, 1), self.problem.limits.u_max)
        return PlanResult(Control(np.zeros((K, 1)), np.zeros((K, 1)), u), observation.uavs)
''',
    "noplan.py": "class Nothing:\n    def __init__(self, problem, terrain):\n        pass\n",
    "badimport.py": "import not_a_module_anywhere\n",
}


@pytest.fixture
def plugin_dir(tmp_path, monkeypatch):
    """A working directory holding the docs' example planner and the broken ones."""
    shutil.copy(EXAMPLES / "myplanner.py", tmp_path / "myplanner.py")
    for name, text in BROKEN.items():
        (tmp_path / name).write_text(text)
    monkeypatch.chdir(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    for name in ("myplanner", "raises", "climbs", "noplan", "badimport"):
        sys.modules.pop(name, None)
    return tmp_path


def entry_point(site, name="mine", value="myplanner:LongestUnseen"):
    """An installed distribution registering ``value`` as planner ``name`` (a dist-info directory)."""
    info = site / "myplanners-0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: myplanners\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(f"[cosim.planners]\n{name} = {value}\n")


def test_a_plugin_runs_by_module_and_class(plugin_dir, capsys):
    out = plugin_dir / "run"
    assert run_cli("run", str(HILLS), "--planner", "myplanner:LongestUnseen", "--out", str(out), "--quiet") == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["planner"] == "longest-unseen" and summary["status"] == "finished"
    assert summary["min_separation"] >= 10.0
    assert (out / "recording.rrd").stat().st_size > 0  # recorded like the built-ins
    assert len(read_csv(out / "uavs.csv")) == 2 * 301


def test_a_plugin_runs_by_entry_point_and_is_listed(plugin_dir, monkeypatch, capsys):
    site = plugin_dir / "site"
    entry_point(site)
    monkeypatch.syspath_prepend(str(site))
    assert run_cli("planners") == 0
    listing = capsys.readouterr().out
    assert "mine" in listing and "myplanner:LongestUnseen" in listing and "A custom planner in 30 lines" in listing
    path = variant(plugin_dir, (r'^name = "mpc".*$', 'name = "mine"'), (r"^duration = .*$", "duration = 5.0"))
    assert run_cli("run", str(path), "--out", str(plugin_dir / "ep"), "--quiet", "--no-record") == 0
    assert json.loads((plugin_dir / "ep" / "summary.json").read_text())["planner"] == "longest-unseen"


def test_cosim_check_and_a_dask_sweep_find_the_plugin(plugin_dir, capsys):
    path = variant(plugin_dir, (r'^name = "mpc".*$', 'name = "myplanner:LongestUnseen"'),
                   (r"^duration = .*$", "duration = 5.0"))
    text = path.read_text()
    path.write_text(text[:text.index("[expect]")] + '[expect]\nmin_separation = ">= 10"\n')
    assert run_cli("check", str(path)) == 0
    sweep = plugin_dir / "sweep.toml"
    sweep.write_text(f'name = "plug"\nscenario = "{path}"\n[axes]\nplanner = ["myplanner:LongestUnseen", "nearest"]\n'
                     'seed = "0..1"\n')
    assert run_cli("sweep", str(sweep), "--out", str(plugin_dir / "sw"), "--jobs", "2") == 0
    rows = read_csv(plugin_dir / "sw" / "results.csv")
    ok = sorted(r["planner"] for r in rows if r["status"] == "ok")
    assert ok == ["myplanner:LongestUnseen"] * 2 + ["nearest"] * 2


@pytest.mark.parametrize("name, says", [
    ("nosuch", "not a built-in name"),
    ("missing_module:Planner", "no module named 'missing_module'"),
    ("myplanner:Missing", "module myplanner has no 'Missing'"),
    ("noplan:Nothing", "does not implement the Planner protocol"),
    ("badimport:X", "importing badimport raised ModuleNotFoundError"),
])
def test_bad_plugins_are_one_line_exit_2_nothing_written(plugin_dir, capsys, name, says):
    out = plugin_dir / "run"
    assert run_cli("run", str(HILLS), "--planner", name, "--out", str(out)) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and says in err and "--planner" in err and "Traceback" not in err
    assert not out.exists()
    path = variant(plugin_dir, (r'^name = "mpc".*$', f'name = "{name}"'))
    with pytest.raises(InputError, match="planner.name"):
        from cosim.app.run import load
        load(path)


@pytest.mark.parametrize("name, says", [("raises:Boom", "raised at t=2.00 s: RuntimeError: out of ideas"),
                                        ("climbs:Climb", "breaks (2) altitude band")])
def test_a_plugin_failing_mid_run_stops_it_in_one_line_and_keeps_the_samples(plugin_dir, capsys, name, says):
    out = plugin_dir / "run"
    assert run_cli("run", str(HILLS), "--planner", name, "--out", str(out), "--quiet") == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and says in err and name in err and "keeps the samples" in err
    info = json.loads((out / "run.json").read_text())
    assert info["status"] == "failed" and info["samples"] > 0
    assert json.loads((out / "summary.json").read_text())["status"] == "failed"
    rows = read_csv(out / "uavs.csv")
    assert rows and all(float(r["z"]) <= 30.0 + 1e-9 for r in rows)  # nothing unflyable was flown


def test_the_python_api_runs_with_overrides_and_returns_the_traces(tmp_path):
    import cosim.api as api
    from cosim.planners.tracking import NearestPlanner

    run = api.run(HILLS, planner="nearest", out=tmp_path / "run", duration=5.0, seed=2)
    assert run.scenario.seed == 2 and run.summary.planner == "nearest" and run.outcome.status == "finished"
    csv_rows = read_csv(tmp_path / "run" / "vehicles.csv")
    assert len(run.vehicles["t"]) == len(csv_rows)
    assert [f"{x:.6f}" for x in run.vehicles["x"]] == [r["x"] for r in csv_rows]
    assert list(run.vehicles["observed"].astype(int).astype(str)) == [r["observed"] for r in csv_rows]
    by_class = api.run(api.load(HILLS, duration=5.0, seed=2), planner=NearestPlanner)
    assert np.array_equal(by_class.uavs["x"], run.uavs["x"])  # a class is built and flown the same
    with pytest.raises(InputError, match="speed: unknown override"):
        api.load(HILLS, speed=3)
    with pytest.raises(InputError, match="duration: values must be numbers"):
        api.load(HILLS, duration="long")
    import pandas

    frame = run.frame("uavs")
    assert isinstance(frame, pandas.DataFrame) and list(frame.columns)[:3] == ["t", "uav", "x"]


def test_the_notebook_example_runs_and_plots(tmp_path):
    out = tmp_path / "seen.png"
    done = subprocess.run([sys.executable, str(EXAMPLES / "seen_share.py"), "5", str(out)], cwd=ROOT,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert out.stat().st_size > 10_000
