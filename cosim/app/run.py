"""One complete run: scenario + DEM -> planner, trace files, metrics, recording (shared by the commands)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Callable

from ..config.scenario import Scenario, check_against_terrain, load_scenario
from ..config.summary import RunSummary
from ..errors import InputError
from ..model.dem import load_dem
from ..model.terrain import Terrain
from ..observers.metrics import MetricsObserver
from ..observers.rundir import prepare_run_dir
from ..observers.trace import TraceWriter
from ..planners import make_planner
from ..sim.loop import run
from ..sim.records import RunOutcome


def prepare(path: Path, planner: str | None = None, gamma: float | None = None) -> tuple[Scenario, Terrain]:
    """Load and validate a scenario (optionally with another planner or gamma) and its DEM."""
    scenario = load_scenario(path)
    if planner:
        scenario = scenario.with_planner(planner)
    if gamma is not None:
        scenario = dataclasses.replace(scenario, objective=dataclasses.replace(scenario.objective, gamma=gamma))
    return scenario, load_terrain(scenario)


def load_terrain(scenario: Scenario) -> Terrain:
    """The scenario's DEM, checked against the network and the initial UAV states."""
    terrain = load_dem(scenario.terrain_path)
    check_against_terrain(scenario, terrain)
    return terrain


def execute(scenario: Scenario, terrain: Terrain, run_dir: Path | None, overwrite: bool = False,
            progress: Callable[[float, int], None] | None = None, observers: tuple = (),
            record: bool = False, spawn: bool = False) -> tuple[RunOutcome, RunSummary]:
    """Run to the end; write the run directory when one is given (with ``recording.rrd``
    when ``record``; ``spawn`` also streams to a live viewer)."""
    try:
        planner = make_planner(scenario.problem, terrain)
    except ValueError as exc:
        raise InputError(scenario.path, "planner.name", str(exc)) from None
    observers = list(observers)
    if run_dir is not None:
        run_dir = prepare_run_dir(run_dir, overwrite)
        observers.insert(0, TraceWriter(run_dir, scenario))
        if record or spawn:
            from ..observers.record import (
                Recorder,  # rerun: a heavy import, only when recording
            )

            observers.append(Recorder(run_dir / "recording.rrd", scenario, terrain, spawn=spawn))
    metrics = MetricsObserver(scenario, planner.name, run_dir)
    outcome = run(scenario, terrain, planner, [*observers, metrics], progress)
    return outcome, metrics.summary
