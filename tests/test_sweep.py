"""Sweeps: sweep-file validation, run specs, seeded variation, results, resume, Dask execution
(LocalCluster, an external scheduler, a worker killed mid-sweep) and reproducibility."""

from __future__ import annotations

import math
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from cosim.app.sweep import read_results, run_sweep, run_task
from cosim.app.sweep_report import Estimate, write_summary
from cosim.config.sweep import AXES, load_sweep
from cosim.errors import InputError

from .conftest import NETWORKS, ROOT, read_csv, run_cli

CASE2 = NETWORKS / "case2" / "scenario.toml"
TIMING = {"wall_time", "worker", "planner_time_mean", "planner_time_max", "planner_time_first"}


def write_sweep(tmp_path: Path, body: str, name: str = "sweep.toml") -> Path:
    path = tmp_path / name
    path.write_text(body)
    return path


def small(tmp_path: Path, axes: str, scenario: Path = CASE2) -> Path:
    return write_sweep(tmp_path, f'name = "small"\nscenario = "{scenario}"\n[axes]\n{axes}\n')


# ------------------------------------------------------------------ sweep files
def test_product_of_axes_is_the_set_of_runs(tmp_path):
    sweep = load_sweep(small(tmp_path, 'gamma = [0, 0.01]\nplanner = ["mpc", "voronoi", "standoff"]\n'
                                       'seed = "3..6"\nduration = 5.0'))
    assert len(sweep.runs) == 2 * 3 * 4
    assert len({r.key for r in sweep.runs}) == len(sweep.runs)
    assert {dict(r.params)["seed"] for r in sweep.runs} == {3, 4, 5, 6}
    assert {dict(r.params)["gamma"] for r in sweep.runs} == {0.0, 0.01}
    assert all(dict(r.params)["duration"] == 5.0 for r in sweep.runs)
    run = next(r for r in sweep.runs if r.planner == "voronoi" and dict(r.params)["gamma"] == 0.01)
    scenario = run.resolve()
    assert scenario.planner.name == "voronoi" and scenario.objective.gamma == 0.01 and scenario.duration == 5.0


def test_groups_and_uav_count_axis(tmp_path):
    path = write_sweep(tmp_path, f'''name = "g"
[[group]]
name = "a"
scenario = "{NETWORKS / 'case3' / 'scenario.toml'}"
[group.axes]
uavs = [1, 3]
[[group]]
name = "b"
scenario = "{CASE2}"
[group.axes]
N = [2, 3]
lu = 2
''')
    sweep = load_sweep(path)
    assert [r.key for r in sweep.runs] == ["a/uavs=1", "a/uavs=3", "b/N=2/lu=2", "b/N=3/lu=2"]
    assert [r.resolve().uav_count for r in sweep.runs[:2]] == [1, 3]
    assert sweep.runs[2].resolve().planner.levels.lu == 2


@pytest.mark.parametrize("axes, key, rule", [
    ("speed = [1, 2]", "axes.speed", "unknown axis"),
    ("gamma = []", "axes.gamma", "must not be empty"),
    ('seed = "5..2"', "axes.seed", "is empty"),
    ('seed = "a few"', "axes.seed", "range"),
    ("gamma = [0.1, -1]", "axes.gamma", "must be >= 0"),
    ('gamma = ["high"]', "axes.gamma", "must be numbers"),
    ("N = [1.5]", "axes.N", "must be integers"),
    ('planner = ["mpc", "fancy"]', "axes.planner", "must be a built-in planner, an installed plugin or module:Class"),
    ("seed = [1, 1]", "axes.seed", "listed twice"),
    ("uavs = [3]", "axes.uavs", "lists 2 states"),
    ("h = [0.25]", "axes.h", "whole multiple"),
])
def test_bad_axes_are_one_line_errors_exit_2_nothing_written(tmp_path, capsys, axes, key, rule):
    path = small(tmp_path, axes)
    with pytest.raises(InputError) as err:
        load_sweep(path)
    assert key in str(err.value) and rule in str(err.value) and str(path) in str(err.value)
    capsys.readouterr()
    assert run_cli("sweep", str(path), "--out", str(tmp_path / "out")) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and key in lines[0] and "Traceback" not in lines[0]
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("body, key", [
    ('name = "x"\nscenario = "missing.toml"\n', "scenario"),
    (f'name = "x"\nscenario = "{CASE2}"\ncolour = 1\n', "colour"),
    (f'name = "x"\nscenario = "{CASE2}"\n[[group]]\nname = "a"\nscenario = "{CASE2}"\n', "scenario"),
    ('name = "x"\ngroup = []\n', "group"),
    (f'name = "x"\n[[group]]\nname = "a b"\nscenario = "{CASE2}"\n', "group[0].name"),
    (f'name = "x"\n[[group]]\nname = "a"\nscenario = "{CASE2}"\n[[group]]\nname = "a"\nscenario = "{CASE2}"\n',
     "group"),
    ("name = [1", None),
])
def test_bad_sweep_files(tmp_path, body, key):
    path = write_sweep(tmp_path, body)
    with pytest.raises(InputError) as err:
        load_sweep(path)
    assert err.value.key == key and "\n" not in str(err.value)


def test_bad_base_scenario_names_the_sweep_and_the_scenario(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(CASE2.read_text().replace("z_min = 10.0", "z_min = 40.0").replace(
        '"../hills/', f'"{NETWORKS}/hills/').replace('"../../terrain/', f'"{NETWORKS.parent}/terrain/'))
    with pytest.raises(InputError, match=r"sweep.toml: scenario: base scenario is invalid: .*bad.toml: uav.z_min"):
        load_sweep(small(tmp_path, "seed = 1", scenario=bad))


# ------------------------------------------------------------------ seeds
def test_seed_moves_initial_states_reproducibly(tmp_path):
    sweep = load_sweep(small(tmp_path, 'seed = "0..2"\ninitial_jitter = 5.0'))
    states = [r.resolve().initial_state() for r in sweep.runs]
    again = [r.resolve().initial_state() for r in load_sweep(tmp_path / "sweep.toml").runs]
    nominal = load_sweep(small(tmp_path, "seed = 0")).runs[0].resolve().initial_state()
    for s, t in zip(states, again):
        assert np.array_equal(s.x, t.x) and np.array_equal(s.y, t.y)
        offset = np.hypot(s.x - nominal.x, s.y - nominal.y)
        assert np.all(offset <= 5.0) and np.all(offset > 0)
        assert np.array_equal(s.z, nominal.z)
    assert not np.array_equal(states[0].x, states[1].x)


def test_failing_run_is_a_row_not_a_crash(tmp_path):
    sweep = load_sweep(small(tmp_path, 'planner = "voronoi"\nduration = 2.0\ninitial_jitter = 400.0\nseed = 1'))
    row = run_task(sweep.runs[0], str(tmp_path / "out"), record=False)
    assert row["status"] == "failed" and "initial" in row["error"] and "\n" not in row["error"]
    assert row["run"] == sweep.runs[0].key and not (tmp_path / "out" / "runs" / sweep.runs[0].slug).exists()


def test_confidence_interval_matches_scipy():
    x = [0.3, 0.5, 0.45, 0.9, 0.1]
    est = Estimate.of(x)
    low, high = stats.t.interval(0.95, len(x) - 1, loc=np.mean(x), scale=stats.sem(x))
    assert est.n == 5 and math.isclose(est.low, low) and math.isclose(est.high, high)
    assert math.isclose(est.sd, np.std(x, ddof=1))
    one = Estimate.of([2.0])
    assert one.mean == 2.0 and math.isnan(one.low)


# ------------------------------------------------------------------ Dask
def _comparable(rows: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k not in TIMING} for r in rows]


def test_sweep_reproducible_with_one_and_two_workers_resume_and_report(tmp_path, capsys):
    path = small(tmp_path, 'planner = ["voronoi", "mpc"]\nseed = "0..2"\nduration = 4.0\n'
                           'depart_offset = 2.0\ninitial_jitter = 3.0')
    one, two = tmp_path / "one", tmp_path / "two"
    assert run_cli("sweep", str(path), "--out", str(one), "--jobs", "1") == 0
    assert run_cli("sweep", str(path), "--out", str(two), "--jobs", "2") == 0
    rows1, rows2 = read_results(one / "results.csv"), read_results(two / "results.csv")
    assert len(rows1) == 6 and all(r["status"] == "ok" for r in rows1)
    key = lambda r: r["run"]  # noqa: E731  (rows arrive in completion order)
    assert _comparable(sorted(rows1, key=key)) == _comparable(sorted(rows2, key=key))
    assert len({r["worker"] for r in rows2}) == 2
    for spec in load_sweep(path).runs:  # the traces agree too, byte for byte
        a, b = one / "runs" / spec.slug, two / "runs" / spec.slug
        assert (a / "uavs.csv").read_bytes() == (b / "uavs.csv").read_bytes()
        assert (a / "vehicles.csv").read_bytes() == (b / "vehicles.csv").read_bytes()
    # seeds change the outcome (demand and initial states)
    voronoi = [r for r in rows1 if r["planner"] == "voronoi"]
    assert len({r["objective"] for r in voronoi}) == 3
    summary = (one / "summary.md").read_text()
    assert "| voronoi | 3 | 0 |" in summary and "| mpc | 3 | 0 |" in summary
    assert (one / "fig_small_planner.png").stat().st_size > 10_000
    capsys.readouterr()

    # an existing sweep is never overwritten; --resume re-runs only failed and missing runs
    assert run_cli("sweep", str(path), "--out", str(one)) == 2
    assert "--resume" in capsys.readouterr().err
    lines = (one / "results.csv").read_text().splitlines()
    kept = lines[:4]  # header + 3 finished runs
    kept[3] = kept[3].replace(",ok,", ",failed,", 1)  # one failed run
    (one / "results.csv").write_text("\n".join(kept) + "\n" + lines[4][:30])  # and a line cut short
    assert run_cli("sweep", str(path), "--out", str(one), "--jobs", "1", "--resume") == 0
    resumed = read_results(one / "results.csv")
    assert sorted(r["run"] for r in resumed) == sorted(s.key for s in load_sweep(path).runs)
    assert [r["wall_time"] for r in resumed[:2]] == [r.split(",")[-2] for r in kept[1:3]]  # not re-run
    assert _comparable(sorted(resumed, key=key)) == _comparable(sorted(rows1, key=key))


def _dask_cli() -> str:
    return str(Path(sys.executable).with_name("dask"))


def _sweep_process(sweep: Path, out: Path, scheduler: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "cosim.cli", "sweep", str(sweep), "--out", str(out),
                             "--scheduler", scheduler], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _kill_a_busy_worker(scheduler: str, out: Path, proc: subprocess.Popen) -> int:
    """Once a run has finished, SIGKILL a worker process that is running another; its pid."""
    from distributed import Client

    with Client(scheduler, timeout="20s") as client:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and proc.poll() is None:
            busy = [w for w, keys in client.processing().items() if keys]
            finished = len(read_results(out / "results.csv")) if (out / "results.csv").exists() else 0
            if busy and finished >= 1:
                pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
                os.kill(pid, signal.SIGKILL)
                return pid
            time.sleep(0.1)
    raise AssertionError("the sweep finished before a worker could be killed mid-sweep")


def _check_every_run_once(sweep_path: Path, out: Path, proc: subprocess.Popen, killed: int) -> None:
    stdout, stderr = proc.communicate(timeout=600)
    assert proc.returncode == 0, stderr
    rows = read_csv(out / "results.csv")
    keys = [r["run"] for r in rows]
    assert sorted(keys) == sorted(s.key for s in load_sweep(sweep_path).runs)  # each exactly once
    assert all(r["status"] == "ok" for r in rows), [r["error"] for r in rows]
    assert not list((out / "runs").glob("*/.*.tmp"))  # no half-written run directory is left
    assert all((out / "runs" / s.slug / "summary.json").is_file() for s in load_sweep(sweep_path).runs)
    assert killed > 0


@pytest.fixture
def kill_sweep(tmp_path) -> Path:
    return small(tmp_path, 'planner = "mpc"\nseed = "0..7"\nduration = 8.0\ninitial_jitter = 2.0')


def test_local_cluster_survives_a_killed_worker(tmp_path, kill_sweep):
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      scheduler_kwargs={"dashboard_address": "127.0.0.1:0"}) as cluster:
        out = tmp_path / "out"
        proc = _sweep_process(kill_sweep, out, cluster.scheduler_address)
        killed = _kill_a_busy_worker(cluster.scheduler_address, out, proc)
        _check_every_run_once(kill_sweep, out, proc, killed)


def test_external_scheduler_and_workers_survive_a_killed_worker(tmp_path, kill_sweep):
    file = tmp_path / "scheduler.json"
    scheduler = subprocess.Popen([_dask_cli(), "scheduler", "--host", "127.0.0.1", "--port", "0",
                                  "--no-dashboard", "--scheduler-file", str(file)],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    workers = None
    try:
        deadline = time.monotonic() + 60
        while not file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        workers = subprocess.Popen([_dask_cli(), "worker", "--scheduler-file", str(file), "--nworkers", "2",
                                    "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        from distributed import Client

        with Client(scheduler_file=str(file), timeout="30s") as client:
            client.wait_for_workers(2, timeout=120)
            address = client.scheduler.address
        out = tmp_path / "out"
        proc = _sweep_process(kill_sweep, out, address)
        killed = _kill_a_busy_worker(address, out, proc)
        _check_every_run_once(kill_sweep, out, proc, killed)
    finally:
        for p in (workers, scheduler):
            if p is not None:
                p.terminate()
                try:
                    p.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    p.kill()


def test_interrupt_keeps_finished_rows(tmp_path):
    """KeyboardInterrupt in the client: what finished stays in results.csv, then --resume completes."""
    path = small(tmp_path, 'planner = "voronoi"\nseed = "0..3"\nduration = 3.0')
    out = tmp_path / "out"
    sweep = load_sweep(path)
    main = threading.main_thread().ident

    def interrupt_after_first_row():
        while not (out / "results.csv").exists() or len(read_results(out / "results.csv")) < 1:
            time.sleep(0.05)
        import ctypes

        ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(main), ctypes.py_object(KeyboardInterrupt))

    watcher = threading.Thread(target=interrupt_after_first_row, daemon=True)
    watcher.start()
    with pytest.raises(KeyboardInterrupt):
        run_sweep(sweep, out, workers=1, stream=open(os.devnull, "w"))
    first = read_results(out / "results.csv")
    assert 1 <= len(first) < 4
    rows = run_sweep(sweep, out, workers=1, resume=True, stream=open(os.devnull, "w"))
    assert sorted(r["run"] for r in rows) == sorted(s.key for s in sweep.runs)
    assert len(read_results(out / "results.csv")) == 4
    write_summary(sweep, out)


def test_paired_comparison_by_seed():
    from cosim.app.sweep_report import PAIRED, Cell, paired

    def rows(values):
        return tuple({"seed": str(k), **{m: str(v + (0.5 if m == "longest_unseen" else 0.0)) for m in PAIRED}}
                     for k, v in enumerate(values))

    mpc = Cell("g", (("planner", "mpc"),), rows([1.0, 2.0, 4.0]), 0)
    other = Cell("g", (("planner", "voronoi"),), rows([0.0, 2.5, 3.0]), 0)
    lines = paired([mpc, other])
    row = next(line for line in lines if line.startswith("| voronoi"))
    cells = row.strip("| ").split(" | ")[1:]
    assert cells[0].startswith("+0.5 [") and cells[0].endswith("ahead on 2/3")   # objective: higher is better
    assert cells[-1].endswith("ahead on 1/3")                                   # longest unseen: lower is better
    assert paired([mpc, Cell("g", (("planner", "voronoi"), ("N", "4")), rows([0.0]), 0)]) == []


def test_every_sweep_axis_is_named_in_the_user_guide():
    """The user guide's list of sweep axes names every axis a sweep file may use (an axis
    added to ``config.sweep.AXES`` without it is one a user cannot find)."""
    guide = (ROOT / "docs" / "user-guide.md").read_text()
    listed = guide[guide.index("Axes: `seed`"):guide.index("A seed\nsets `run.seed`")]
    named = set(re.findall(r"`(\w+)`", listed))
    assert sorted(set(AXES) - named) == []
