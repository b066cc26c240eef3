"""Many runs: a ``BatchRun`` (scenario file + axis values + where to write) -> one row.

``execute_row`` is the one way the commands run a scenario in bulk: ``cosim check``
and ``cosim experiments`` map it over a process pool (``run_batch``), ``cosim
sweep`` submits it as Dask tasks.  It never raises for a failing run: the row says
``status = "failed"`` with a one-line error.  A run directory is written under a
temporary name beside its final one and moved into place only when the run
finished, so no half-written run directory ever carries a final name.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import threading
import time
import traceback
import uuid
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

from ..config.summary import METRICS
from ..config.sweep import resolve
from ..errors import InputError
from .run import execute, load_terrain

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


def execute_row(run: BatchRun) -> dict[str, Any]:
    """Run one ``BatchRun`` (in this process) and return its row: ``planner``, ``status``
    ("ok" or "failed"), ``error``, every metric of the run summary (absent when failed),
    ``wall_time`` [s] and ``summary`` (the whole run summary as a dict, None when failed)."""
    row: dict[str, Any] = {"planner": dict(run.params).get("planner"), "status": "failed", "error": "",
                           "summary": None}
    tmp = None
    if run.out is not None:
        final = Path(run.out)
        tmp = final.parent / f".{final.name}.{uuid.uuid4().hex[:8]}.tmp"
    with _SUMO_PROCESS:
        started = time.perf_counter()
        try:
            scenario = resolve(run.scenario, run.params)
            row["planner"] = scenario.planner.name
            terrain = load_terrain(scenario)
            _, summary = execute(scenario, terrain, tmp, record=run.record)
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
            for run, row in zip(runs, pool.map(execute_row, runs)):
                rows.append(row)
                if on_row:
                    on_row(run, row)
    else:
        for run in runs:
            rows.append(execute_row(run))
            if on_row:
                on_row(run, rows[-1])
    return rows
