"""The Python API: load a scenario with overrides, run it with any planner, get the results back.

    import cosim.api as cosim

    scenario = cosim.load("networks/hills/scenario.toml", seed=3, duration=20.0)
    run = cosim.run(scenario, planner="nearest")      # a name, a Planner class or a planner object
    run.summary.mean_seen_fraction                     # the metrics of summary.json
    run.vehicles["t"], run.vehicles["observed"]        # a numpy array per column of vehicles.csv
    run.frame("vehicles")                              # the same as a pandas DataFrame (pandas installed)

``load`` takes the sweep axes' names as overrides (``seed``, ``planner``, ``gamma``, ``N``,
``uavs``, ``duration``, ...: ``cosim.config.sweep.AXES``), with their rules.  ``run`` writes a run
directory (and ``recording.rrd`` with ``record=True``) only when given ``out``.  ``cosim run`` and
the batch runs (``cosim check``, ``cosim experiments``, ``cosim sweep``) run through the same
function (``cosim.app.run.run_scenario``).  Bad input raises ``cosim.errors.InputError`` with the
one-line message the command line prints.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .app.run import Run, run_scenario
from .config.scenario import Scenario, default_scenario
from .config.sweep import with_overrides
from .planners.base import Observation, Planner, PlanningProblem, PlanResult

__all__ = ["load", "run", "Run", "Scenario", "Planner", "PlanningProblem", "Observation", "PlanResult"]


def load(path: str | Path | None = None, **overrides: Any) -> Scenario:
    """The scenario file at ``path`` (default: the default scenario) with ``overrides`` applied
    (sweep axis names; module docstring)."""
    return with_overrides(Path(path) if path is not None else default_scenario(), overrides)


def run(scenario: Scenario | str | Path | None = None, planner: str | type | Planner | None = None,
        out: str | Path | None = None, *, record: bool = False, overwrite: bool = False,
        **overrides: Any) -> Run:
    """Run ``scenario`` (a ``Scenario`` or a file, loaded with ``overrides``) to its end with
    ``planner`` (None: the scenario's; a name as ``planner.name`` takes; a class or factory
    built with ``(problem, terrain)``; or a planner object) and return the ``Run``: summary,
    outcome, trace arrays, and the run directory when ``out`` is given."""
    scenario = with_overrides(scenario, overrides) if isinstance(scenario, Scenario) else load(scenario, **overrides)
    return run_scenario(scenario, planner=planner, out=Path(out) if out is not None else None, record=record,
                        overwrite=overwrite)
