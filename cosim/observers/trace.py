"""Run output: a self-describing run directory, written incrementally.

    run.json         every resolved parameter, the DEM and SUMO files used, status
    uavs.csv         t, uav, x, y, z, heading, v, omega, u          (one row per UAV and sample)
    vehicles.csv     t, vehicle, x, y, z, speed, edge, observed, known (one row per vehicle and sample)
    visibility.csv   t, uav, vehicle, in_cone, los_clear, distance   (one row per pair and sample)
    plans.csv        t, uav, v, omega, u, expanded, pruned_*, wall_time, objective, gap, bound, stop,
                     fallback
                     (per UAV and period)
    predictions.csv  t, vehicle, observed_at, age, hypotheses, cut     (per known vehicle and period)

Units: seconds, metres, radians, m/s, rad/s.  Rows are flushed as they are written,
so an interrupted run keeps everything simulated so far; ``run.json`` says whether
the run finished.  Every file of a run directory, and which observer writes it, is in ``MANIFEST``;
``prepare_run_dir`` creates one or, with ``overwrite``, removes every manifest file
of the run that was there (files that are not a run's are left alone).
"""

from __future__ import annotations

import csv
import dataclasses
import json
import os
import sys
from pathlib import Path
from typing import Any

import numpy as np

from .. import __version__
from ..config.scenario import Scenario
from ..errors import InputError
from ..sim.records import RunOutcome, SampleRecord

#: file name -> (owner, what it holds)
MANIFEST: dict[str, tuple[str, str]] = {
    "run.json": ("trace", "every resolved parameter, the DEM and SUMO files used, status, samples, wall time"),
    "uavs.csv": ("trace", "state and applied input per UAV and sample"),
    "vehicles.csv": ("trace", "SUMO's vehicle states per sample, observed / known flags"),
    "visibility.csv": ("trace", "cone, line of sight and distance per (UAV, vehicle) pair and sample"),
    "plans.csv": ("trace", "first input, search counters, predicted objective and gap per UAV and period"),
    "predictions.csv": ("trace", "route hypotheses handed to the planner per known vehicle and period"),
    "objective.csv": ("metrics", "realised objective (7) and its terms per planner period"),
    "summary.json": ("metrics", "the run's metrics"),
    "recording.rrd": ("record", "the Rerun recording"),
}


def prepare_run_dir(path: Path, overwrite: bool) -> Path:
    """Create the run directory; refuse a non-empty existing one unless ``overwrite``,
    which removes every manifest file (and its temporary twin) first."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise InputError(path, "--out", "exists and is not a directory")
    if path.is_dir() and any(path.iterdir()):
        if not overwrite:
            raise InputError(path, "--out", "run directory exists and is not empty (use --overwrite)")
        for name in MANIFEST:
            (path / name).unlink(missing_ok=True)
            (path / f"{name}.tmp").unlink(missing_ok=True)
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / ".cosim-write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise InputError(path, "--out", f"cannot write the run directory here: {exc.strerror or exc}") from None
    return path


def jsonable(value: Any) -> Any:
    """Dataclasses, tuples, dicts and paths as JSON values."""
    if dataclasses.is_dataclass(value):
        return {f.name: jsonable(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, dict):
        return {k: jsonable(v) for k, v in value.items()}
    if isinstance(value, Path):
        return str(value)
    return value


def write_json(path: Path, data: dict) -> None:
    """Write JSON atomically (a temporary twin, then a rename)."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=False) + "\n")
    os.replace(tmp, path)


COLUMNS = {
    "uavs.csv": ["t", "uav", "x", "y", "z", "heading", "v", "omega", "u"],
    "vehicles.csv": ["t", "vehicle", "x", "y", "z", "speed", "edge", "observed", "known"],
    "visibility.csv": ["t", "uav", "vehicle", "in_cone", "los_clear", "distance"],
    "plans.csv": ["t", "uav", "v", "omega", "u", "expanded", "pruned_altitude", "pruned_separation",
                  "pruned_terrain", "pruned_bound", "wall_time", "objective", "gap", "bound", "stop",
                  "fallback"],
    "predictions.csv": ["t", "vehicle", "observed_at", "age", "hypotheses", "cut"],
}


def _num(v: float) -> str:
    return f"{v:.6f}"


class TraceWriter:
    """Observer writing the CSV files and ``run.json`` of one run."""

    def __init__(self, run_dir: Path, scenario: Scenario, extra: dict | None = None) -> None:
        self.run_dir = Path(run_dir)
        self.info = {
            "cosim_version": __version__,
            "command": sys.argv,
            "status": "running",
            "scenario": jsonable(scenario),
            "files": {"scenario": str(scenario.path), "terrain": str(scenario.terrain_path),
                      "sumocfg": str(scenario.sumo.config), "net": str(scenario.sumo.net),
                      "routes": [str(p) for p in scenario.sumo.routes]},
            **(extra or {}),
        }
        write_json(self.run_dir / "run.json", self.info)
        self.samples = 0  # whole samples written (run.json's count)
        self._files = {name: open(self.run_dir / name, "w", newline="") for name in COLUMNS}
        self._writers = {name: csv.writer(f) for name, f in self._files.items()}
        for name, cols in COLUMNS.items():
            self._writers[name].writerow(cols)

    def sample(self, r: SampleRecord) -> None:
        t = f"{r.time:.3f}"
        u, c = r.uavs, r.controls
        w = self._writers["uavs.csv"]
        for i in range(len(u.x)):
            w.writerow([t, i, _num(u.x[i]), _num(u.y[i]), _num(u.z[i]), _num(u.heading[i]),
                        _num(c.v[i]), _num(c.omega[i]), _num(c.u[i])])
        w = self._writers["vehicles.csv"]
        for v, seen, known in zip(r.vehicles, r.observed, r.known):
            w.writerow([t, v.id, _num(v.x), _num(v.y), _num(v.z), _num(v.speed), v.edge, int(seen), int(known)])
        w = self._writers["visibility.csv"]
        for i in range(len(u.x)):
            for j, v in enumerate(r.vehicles):
                w.writerow([t, i, v.id, int(r.sight.in_cone[i, j]), int(r.sight.clear[i, j]),
                            _num(r.sight.distance[i, j])])
        if r.plan is not None:
            w = self._writers["plans.csv"]
            first, k = r.plan.first, r.plan.counters
            for i in range(len(u.x)):
                w.writerow([t, i, _num(first.v[i]), _num(first.omega[i]), _num(first.u[i]), k.expanded,
                            k.pruned_altitude, k.pruned_separation, k.pruned_terrain, k.pruned_bound,
                            f"{k.wall_time:.6f}", f"{r.plan.objective:.9g}", f"{r.plan.gap:.9g}",
                            f"{r.plan.bound:.9g}", r.plan.stop, int(r.plan.fallback)])
        w = self._writers["predictions.csv"]
        for p in r.predictions:
            w.writerow([t, p.id, f"{p.observed_at:.3f}", f"{p.age:.3f}", p.count, p.cut])
        for f in self._files.values():
            f.flush()
        self.samples += 1

    def finish(self, outcome: RunOutcome) -> None:
        for f in self._files.values():
            f.close()
        self.info.update(status=outcome.status, error=outcome.error, samples=self.samples,
                         periods=outcome.periods, wall_time=dataclasses.asdict(outcome.times))
        write_json(self.run_dir / "run.json", self.info)


class ArrayTrace:
    """Observer keeping the trace files' columns in memory: ``tables()`` gives, for
    ``uavs``, ``vehicles`` and ``visibility``, one numpy array per column of the CSV file of
    that name (``COLUMNS``; the same values, unrounded; ids as strings, flags as bool)."""

    def __init__(self) -> None:
        self._rows: dict[str, list] = {"uavs": [], "vehicles": [], "visibility": []}

    def sample(self, r: SampleRecord) -> None:
        u, c, t = r.uavs, r.controls, r.time
        K = len(u.x)
        self._rows["uavs"] += [(t, i, u.x[i], u.y[i], u.z[i], u.heading[i], c.v[i], c.omega[i], c.u[i])
                               for i in range(K)]
        self._rows["vehicles"] += [(t, v.id, v.x, v.y, v.z, v.speed, v.edge, bool(seen), bool(known))
                                   for v, seen, known in zip(r.vehicles, r.observed, r.known)]
        self._rows["visibility"] += [(t, i, v.id, bool(r.sight.in_cone[i, j]), bool(r.sight.clear[i, j]),
                                      float(r.sight.distance[i, j]))
                                     for i in range(K) for j, v in enumerate(r.vehicles)]

    def finish(self, outcome: RunOutcome) -> None:
        pass

    def tables(self) -> dict[str, dict[str, np.ndarray]]:
        out = {}
        for name, rows in self._rows.items():
            columns = COLUMNS[f"{name}.csv"]
            values = list(zip(*rows)) if rows else [()] * len(columns)
            out[name] = {col: np.array(v, dtype=_KINDS.get(col, float)) for col, v in zip(columns, values)}
        return out


#: column types of ``ArrayTrace`` (float unless named)
_KINDS = {"uav": int, "vehicle": str, "edge": str, "observed": bool, "known": bool, "in_cone": bool,
          "los_clear": bool}
