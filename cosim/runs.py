"""One complete run: scenario + DEM -> planner, trace files, metrics (shared by the commands)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Callable

from .errors import InputError
from .metrics import MetricsObserver, RunSummary
from .planners import make_planner
from .scenario import Scenario, check_against_terrain, load_scenario
from .sim import RunOutcome, run
from .terrain import Terrain, load_dem
from .trace import TraceWriter, prepare_run_dir


def prepare(path: Path, planner: str | None = None, gamma: float | None = None) -> tuple[Scenario, Terrain]:
    """Load and validate a scenario (optionally with another planner or gamma) and its DEM."""
    scenario = load_scenario(path)
    if planner:
        scenario = scenario.with_planner(planner)
    if gamma is not None:
        scenario = dataclasses.replace(scenario, objective=dataclasses.replace(scenario.objective, gamma=gamma))
    terrain = load_dem(scenario.terrain_path)
    check_against_terrain(scenario, terrain)
    return scenario, terrain


def execute(scenario: Scenario, terrain: Terrain, run_dir: Path | None, overwrite: bool = False,
            progress: Callable[[float, int], None] | None = None, observers: tuple = (),
            record: bool = False, spawn: bool = False) -> tuple[RunOutcome, RunSummary]:
    """Run to the end; write the run directory when one is given (with ``recording.rrd``
    when ``record``; ``spawn`` also streams to a live viewer)."""
    try:
        planner = make_planner(scenario, terrain)
    except ValueError as exc:
        raise InputError(scenario.path, "planner.name", str(exc)) from None
    observers = list(observers)
    if run_dir is not None:
        run_dir = prepare_run_dir(run_dir, overwrite)
        observers.insert(0, TraceWriter(run_dir, scenario))
        if record or spawn:
            from .record import Recorder

            observers.append(Recorder(run_dir / "recording.rrd", scenario, terrain, spawn=spawn))
    metrics = MetricsObserver(scenario, terrain, planner.name, run_dir)
    outcome = run(scenario, terrain, planner, [*observers, metrics], progress)
    return outcome, metrics.summary
