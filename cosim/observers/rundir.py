"""The run directory's manifest: every file a run writes, and the observer that owns it.

``prepare_run_dir`` creates a run directory, or with ``overwrite`` removes every
manifest file of the run that was there before (so nothing of an old run can sit
beside a new one's files); files that are not a run's are left alone.
"""

from __future__ import annotations

import dataclasses
import json
import os
from pathlib import Path
from typing import Any

from ..errors import InputError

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
    path.mkdir(parents=True, exist_ok=True)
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
