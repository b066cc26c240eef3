"""Runs: one complete run (scenario + DEM -> planner, trace files, metrics, recording), and many.

Many runs: a ``BatchRun`` (scenario file + axis values + where to write) -> one row.

``execute_row`` is the one way the commands run a scenario in bulk: ``cosim check``
and ``cosim experiments`` map it over a process pool (``run_batch``), ``cosim
sweep`` submits it as Dask tasks.  It never raises for a failing run: the row says
``status = "failed"`` with a one-line error.  A run directory is written under a
temporary name beside its final one and moved into place only when the run
finished, so no half-written run directory ever carries a final name.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import shutil
import signal
import threading
import time
import traceback
import uuid
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

from ..config.scenario import Scenario, check_against_terrain, check_planner_name, load_scenario
from ..config.summary import METRICS, RunSummary
from ..config.sweep import resolve
from ..errors import InputError
from ..model.dem import load_dem
from ..model.terrain import Terrain
from ..observers.metrics import MetricsObserver
from ..observers.trace import ArrayTrace, TraceWriter, prepare_run_dir
from ..planners import Planner, PluginFailure, make_planner
from ..planners.base import SearchTooLarge
from ..planners.registry import CheckedPlanner
from ..sim.loop import StopRequest, run
from ..sim.records import RunOutcome
from ..traffic.georef import NetLocation
from ..traffic.scene import Scene
from ..traffic.session import check_files


def load(path: Path, planner: str | None = None, gamma: float | None = None) -> Scenario:
    """Load and validate a scenario (optionally with another planner or gamma)."""
    scenario = load_scenario(path)
    if planner:
        scenario = scenario.with_planner(planner)
    if gamma is not None:
        scenario = dataclasses.replace(scenario, objective=dataclasses.replace(scenario.objective, gamma=gamma))
    return scenario


def prepare(path: Path, planner: str | None = None, gamma: float | None = None) -> tuple[Scenario, Terrain]:
    """Load and validate a scenario (optionally with another planner or gamma) and its DEM."""
    scenario = load(path, planner, gamma)
    return scenario, load_terrain(scenario)


def load_terrain(scenario: Scenario, scene: Scene | None = None) -> Terrain:
    """The scenario's DEM, checked against the network (``scene``: its files as read for the
    run; read here when not given) and the initial UAV states."""
    terrain = load_dem(scenario.terrain_path)
    check_against_terrain(scenario, terrain, scene)
    return terrain


def execute(scenario: Scenario, terrain: Terrain, run_dir: Path | None, overwrite: bool = False,
            progress: Callable[[float, int], None] | None = None, observers: tuple = (),
            record: bool = False, spawn: bool = False, scene: Scene | None = None,
            planner: Planner | None = None) -> tuple[RunOutcome, RunSummary]:
    """Run to the end; write the run directory when one is given (with ``recording.rrd``
    when ``record``; ``spawn`` also streams to a live viewer).  ``scene``: the scenario's
    files as read once for the run (``traffic.scene.Scene``; read here when not given).
    ``planner``: a planner object to fly instead of the one ``planner.name`` names (checked
    each period as a plugin is, ``planners.registry.CheckedPlanner``).  A plugin that fails
    mid-run stops it with an ``InputError`` saying so; the run directory keeps the samples
    before it (status "failed")."""
    try:
        if planner is None:
            planner = make_planner(scenario.problem, terrain)
        elif not isinstance(planner, CheckedPlanner):
            planner = CheckedPlanner(planner, str(getattr(planner, "name", type(planner).__name__)),
                                     scenario.problem, terrain)
    except ValueError as exc:
        raise InputError(scenario.path, "planner.name", str(exc)) from None
    observers = list(observers)
    check_files(scenario.sumo, scenario.step_length, scenario.seed, scenario.depart_offset)  # before any file
    scene = scene if scene is not None else Scene.read(scenario.sumo)
    if run_dir is not None:
        run_dir = prepare_run_dir(run_dir, overwrite)
        observers.insert(0, TraceWriter(run_dir, scenario, {"georeference": georeference(scene.location, terrain)}))
        if record or spawn:
            from ..observers.record import Recorder  # rerun: a heavy import, only when recording

            observers.append(Recorder(run_dir / "recording.rrd", scenario, terrain, spawn=spawn, scene=scene))
    metrics = MetricsObserver(scenario, planner.name, run_dir)
    with deferred_interrupts() as stop:
        try:
            outcome = run(scenario, terrain, planner, [*observers, metrics], progress, stop, checked=True,
                          scene=scene)
        except SearchTooLarge as exc:
            raise InputError(scenario.path, "planner.max_memory", str(exc)) from None
        except PluginFailure as exc:
            kept = f"; {run_dir} keeps the samples up to t={metrics.time_reached:g} s" if run_dir else ""
            raise InputError(scenario.path, "planner.name", f"{exc}: the run stopped{kept}") from None
    return outcome, metrics.summary


@dataclass(frozen=True, eq=False)
class Run:
    """One finished run: its scenario, outcome (status, samples, wall times), summary (the
    metrics of ``summary.json``), run directory (None when none was written) and traces:
    ``uavs``, ``vehicles``, ``visibility``, each a dict of numpy arrays, one per column of the
    CSV file of that name (empty dicts when the run kept none)."""

    scenario: Scenario
    outcome: RunOutcome
    summary: RunSummary
    run_dir: Path | None
    traces: dict

    @property
    def uavs(self) -> dict:
        return self.traces.get("uavs", {})

    @property
    def vehicles(self) -> dict:
        return self.traces.get("vehicles", {})

    @property
    def visibility(self) -> dict:
        return self.traces.get("visibility", {})

    def frame(self, name: str):
        """The trace ``name`` (uavs, vehicles, visibility) as a pandas DataFrame."""
        try:
            import pandas
        except ImportError:
            raise ImportError('Run.frame needs pandas: pip install "cosim[pandas]"') from None
        return pandas.DataFrame(self.traces[name])


def run_scenario(scenario: Scenario, planner: Any = None, out: Path | None = None, *, overwrite: bool = False,
                 record: bool = False, spawn: bool = False, progress: Callable[[float, int], None] | None = None,
                 scene: Scene | None = None, terrain: Terrain | None = None, arrays: bool = True) -> Run:
    """The one way a scenario is run (``cosim run``, the batch runs, the Python API): its DEM
    loaded and checked, then ``execute``.  ``planner``: None (the scenario's), a name, a class
    or factory built with ``(problem, terrain)``, or a planner object (the last two checked as
    plugins are); ``scene``, ``terrain``: the scenario's files and DEM when already read (the
    DEM checked); ``arrays``: keep the traces in memory (``Run.traces``)."""
    if isinstance(planner, str):
        check_planner_name("planner", None, planner)
        scenario, planner = scenario.with_planner(planner), None
    scene = scene if scene is not None else Scene.read(scenario.sumo)
    terrain = terrain if terrain is not None else load_terrain(scenario, scene)
    if planner is not None and (isinstance(planner, type) or not callable(getattr(planner, "plan", None))):
        label = getattr(planner, "__name__", type(planner).__name__)
        try:
            built = planner(scenario.problem, terrain)
        except Exception as exc:
            raise InputError("planner", None, f"building {label} raised {type(exc).__name__}: {exc}") from None
        if not callable(getattr(built, "plan", None)):
            raise InputError("planner", None, f"{label} builds an object with no plan(observation) method")
        planner = CheckedPlanner(built, str(getattr(built, "name", label)), scenario.problem, terrain)
    trace = ArrayTrace() if arrays else None
    outcome, summary = execute(scenario, terrain, out, overwrite, progress, (trace,) if trace else (), record=record,
                               spawn=spawn, scene=scene, planner=planner)
    return Run(scenario, outcome, summary, out, trace.tables() if trace else {})


@contextlib.contextmanager
def deferred_interrupts():
    """SIGINT (Ctrl-C) and SIGTERM stop the run at the next sample boundary, so every file
    holds whole samples; a second signal interrupts at once.  Only in the main thread
    (signal handlers cannot be set elsewhere: there the run stops where Python raises)."""
    stop = StopRequest()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return

    def handler(signum, frame):
        if stop.requested:
            raise KeyboardInterrupt
        stop.requested = True

    saved = {sig: signal.signal(sig, handler) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield stop
    finally:
        for sig, old in saved.items():
            signal.signal(sig, old)


def georeference(loc: NetLocation, terrain: Terrain) -> dict[str, Any]:
    """What maps the trace's coordinates back to the Earth (for ``run.json``): the network's
    projection and offset ``loc`` (``vehicles.csv``/``uavs.csv`` are in network coordinates)
    and the DEM's own CRS and source."""
    projected = loc.georeferenced
    return {
        "network_projection": loc.proj if projected else "",
        "net_offset": list(loc.offset),
        "coordinates": ("x, y [m] are network coordinates: (x - net_offset[0], y - net_offset[1]) in "
                        "network_projection" if projected else "x, y [m] are the network's local coordinates"),
        "terrain_crs": terrain.crs,
        "terrain_source": terrain.source,
    }


# --------------------------------------------------------------------- many runs
_SUMO_PROCESS = threading.Lock()  # libsumo: one simulation per process


@dataclass(frozen=True)
class BatchRun:
    """One run of a batch: the scenario file, axis values applied to it in order (names
    as in sweep files: ``planner``, ``gamma``, ``seed``, ...), and the run directory to
    write (None: metrics only), with or without a recording."""

    scenario: Path
    params: tuple[tuple[str, Any], ...] = ()
    out: Path | None = None
    record: bool = False


def describe(exc: BaseException) -> str:
    """A failed run's error on one line: an input error as it reads, anything else with its
    type and where it was raised."""
    if isinstance(exc, InputError):
        return " ".join(str(exc).split())
    where = ""
    frames = traceback.extract_tb(exc.__traceback__)
    if frames:
        where = f" ({Path(frames[-1].filename).name}:{frames[-1].lineno})"
    return " ".join(f"{type(exc).__name__}: {exc}{where}".split())


def execute_row(job: BatchRun) -> dict[str, Any]:
    """Run one ``BatchRun`` (in this process) and return its row: ``planner``, ``status``
    ("ok" or "failed"), ``error``, every metric of the run summary (absent when failed),
    ``wall_time`` [s] and ``summary`` (the whole run summary as a dict, None when failed)."""
    row: dict[str, Any] = {"planner": dict(job.params).get("planner"), "status": "failed", "error": "",
                           "summary": None}
    tmp = None
    if job.out is not None:
        final = Path(job.out)
        tmp = final.parent / f".{final.name}.{uuid.uuid4().hex[:8]}.tmp"
    with _SUMO_PROCESS:
        started = time.perf_counter()
        try:
            scenario = resolve(job.scenario, job.params)
            row["planner"] = scenario.planner.name
            summary = run_scenario(scenario, out=tmp, record=job.record, arrays=False).summary
            values = dataclasses.asdict(summary)
            row.update({m: values[m] for m in METRICS}, summary=values, status="ok")
            if tmp is not None:
                shutil.rmtree(final, ignore_errors=True)  # an earlier attempt's, or --overwrite
                os.replace(tmp, final)
        except Exception as exc:  # a failing run is a result, not a crash of the batch
            row["error"] = describe(exc)
        finally:
            if tmp is not None:
                shutil.rmtree(tmp, ignore_errors=True)
        row["wall_time"] = round(time.perf_counter() - started, 3)
    return row


def run_batch(runs: Iterable[BatchRun], jobs: int = 1,
              on_row: Callable[[BatchRun, dict], None] | None = None) -> list[dict]:
    """Every run's row, in the order given: in this process (``jobs`` = 1) or over a pool
    of ``jobs`` worker processes.  ``on_row`` is told of each row as it is collected."""
    runs = list(runs)
    rows: list[dict] = []
    if jobs > 1 and len(runs) > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for job, row in zip(runs, pool.map(execute_row, runs)):
                rows.append(row)
                if on_row:
                    on_row(job, row)
    else:
        for job in runs:
            rows.append(execute_row(job))
            if on_row:
                on_row(job, rows[-1])
    return rows
