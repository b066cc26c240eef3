"""``cosim sweep``: the runs of a sweep file as Dask tasks, from a laptop to a cluster.

Each run is one ``dask.distributed`` task executed by ``run_task`` in a worker
process.  libsumo holds one simulation per process, so a worker process never runs
two runs at once (a process-wide lock serialises them if the worker has several
threads).  Without ``--scheduler`` a ``LocalCluster`` of one-thread worker
processes is started; with it, any running Dask scheduler is used.

The client writes ``DIR/results.csv`` as runs finish: one row per run (flushed
at once, so Ctrl-C loses nothing finished).  A run that fails is a row with
``status = failed`` and its error; a worker that dies is retried by Dask (a task
that kills ``allowed-failures`` workers is recorded as failed).  ``--resume``
keeps the finished rows (keyed by the run's parameters) and runs the others.
Each run's trace files go to ``DIR/runs/<group>/<axis=value_...>/``, written in a
temporary directory and moved into place when the run finished.
"""

from __future__ import annotations

import csv
import math
import os
import shutil
import signal
import sys
import threading
import time
import uuid
from pathlib import Path
from typing import Any, TextIO

from ..config.summary import METRICS
from ..config.sweep import RunSpec, Sweep, format_value
from ..errors import InputError
from .run import BatchRun, execute_row


def columns(sweep: Sweep) -> list[str]:
    """results.csv's columns: the run's key and group, every axis, the planner, status,
    error, the run summary's metrics, wall time [s] and the worker that ran it."""
    axes = [a for a in sweep.axes if a != "planner"]
    return ["run", "group", *axes, "planner", "status", "error", *METRICS, "wall_time", "worker"]


def identity(spec: RunSpec) -> dict[str, Any]:
    """The columns of a run's row that its spec decides: key, group, planner, axis values."""
    return {"run": spec.key, "group": spec.group, "planner": spec.planner,
            **{n: format_value(v) for n, v in spec.params}}


def run_task(spec: RunSpec, out: str, record: bool) -> dict[str, Any]:
    """Execute one run (in a worker process) and return its results row (never raises for
    a failing run: the error goes into the row; see ``run.execute_row``)."""
    result = execute_row(BatchRun(spec.scenario, spec.params, Path(out) / "runs" / spec.slug, record))
    row = identity(spec)
    row.update({k: v for k, v in result.items() if k in (*METRICS, "status", "error", "wall_time")},
               worker=_worker_name())
    return row


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):
        return f"local:{os.getpid()}"


class ResultsFile:
    """DIR/results.csv, appended one flushed row at a time."""

    def __init__(self, path: Path, fields: list[str], resume: bool) -> None:
        self.path, self.fields = path, fields
        self.done: dict[str, dict] = {}
        if path.exists():
            if not resume:
                raise InputError(path.parent, "--out", "already holds a sweep (results.csv); "
                                 "use --resume to continue it, or another --out")
            self.done = {r["run"]: r for r in read_results(path) if r["status"] == "ok"}
            tmp = path.with_suffix(".csv.tmp")  # keep only finished runs, atomically
            with open(tmp, "w", newline="") as f:
                writer = csv.DictWriter(f, fieldnames=fields, restval="", extrasaction="ignore")
                writer.writeheader()
                writer.writerows(self.done.values())
            os.replace(tmp, path)
        else:
            with open(path, "w", newline="") as f:
                csv.DictWriter(f, fieldnames=fields).writeheader()
        self._file: TextIO = open(path, "a", newline="")
        self._writer = csv.DictWriter(self._file, fieldnames=fields, restval="", extrasaction="ignore")

    def add(self, row: dict) -> None:
        self._writer.writerow(row)
        self._file.flush()

    def close(self) -> None:
        self._file.close()


def read_results(path: Path) -> list[dict]:
    """The complete rows of a results.csv (a line cut short by a crash is dropped)."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return [r for r in reader if None not in r and all(v is not None for v in r.values()) and r.get("status")]


class Progress:
    """One status line: runs done, failed, running, ETA (redrawn in place on a terminal)."""

    def __init__(self, total: int, stream: TextIO) -> None:
        self.total, self.stream = total, stream
        self.started = time.monotonic()
        self.tty = stream.isatty()
        self.last = ""

    def show(self, done: int, failed: int, running: int, final: bool = False) -> None:
        finished = done + failed
        elapsed = time.monotonic() - self.started
        eta = elapsed / finished * (self.total - finished) if finished else math.nan
        eta_text = "--" if not math.isfinite(eta) else time.strftime("%H:%M:%S", time.gmtime(eta))
        line = (f"cosim sweep: {finished}/{self.total} runs ({done} ok, {failed} failed), {running} running, "
                f"elapsed {time.strftime('%H:%M:%S', time.gmtime(elapsed))}, ETA {eta_text}")
        if self.tty:
            self.stream.write("\r" + line.ljust(len(self.last)) + ("\n" if final else ""))
        elif final or line.split(", elapsed")[0] != self.last.split(", elapsed")[0]:
            self.stream.write(line + "\n")
        self.stream.flush()
        self.last = line


def _client(scheduler: str | None, workers: int | None):
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout="15s")
        except (OSError, TimeoutError) as exc:
            raise InputError("--scheduler", None, f"cannot reach a Dask scheduler at {scheduler} ({exc})") from None
        if workers:
            client.wait_for_workers(workers, timeout=120)
        return client, None
    import logging

    # the worker processes start with Ctrl-C ignored (inherited): the sweep's own process
    # handles it, cancels the runs and closes the cluster, without a traceback per worker
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if _main_thread() else None
    try:
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.CRITICAL,
                               # no dashboard; the scheduler's HTTP routes on a free port, not 8787
                               scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)
    return Client(cluster), cluster


def _main_thread() -> bool:
    return threading.current_thread() is threading.main_thread()


def _running(client) -> int:
    try:
        threads = client.nthreads()
        return sum(min(len(keys), threads.get(w, 1)) for w, keys in client.processing().items())
    except Exception:  # a status line must never stop a sweep
        return 0


def run_sweep(sweep: Sweep, out: Path, scheduler: str | None = None, workers: int | None = None,
              resume: bool = False, record: bool = False, stream: TextIO | None = None) -> list[dict]:
    """Run every run of the sweep not finished yet; returns the rows of this sweep's runs."""
    stream = stream if stream is not None else sys.stderr  # the current one (it may be replaced)
    if workers is not None and workers < 1:
        raise InputError("--jobs", None, f"must be >= 1, got {workers}")
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(out, "--out", "exists and is not a directory")
    if (out / "results.csv").exists() and not resume:
        raise InputError(out, "--out", "already holds a sweep (results.csv); use --resume to continue it, "
                         "or another --out")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(out, "--out", f"cannot create it: {exc.strerror or exc}") from None
    results = ResultsFile(out / "results.csv", columns(sweep), resume)
    print(f"cosim sweep: {sweep.name}: {len(sweep.runs)} runs -> {out}", file=stream)
    todo = [r for r in sweep.runs if r.key not in results.done]
    rows = {k: r for k, r in results.done.items() if k in {s.key for s in sweep.runs}}
    progress = Progress(len(sweep.runs), stream)
    done = len(rows)
    failed = 0
    if not todo:
        progress.show(done, failed, 0, final=True)
        results.close()
        return [rows[r.key] for r in sweep.runs]
    client, cluster = _client(scheduler, workers)
    token = uuid.uuid4().hex[:8]
    order = {spec.key: i for i, spec in enumerate(todo)}  # rows finished together: in sweep order
    futures = {}
    try:
        for spec in todo:
            fut = client.submit(run_task, spec, str(out.resolve()), record, key=f"cosim-{token}-{spec.key}",
                                pure=False)
            futures[fut] = spec
        pending = set(futures)
        progress.show(done, failed, 0)
        while pending:
            finished = {f for f in pending if f.done()}
            if not finished:
                time.sleep(0.25)
            pending -= finished
            for fut in sorted(finished, key=lambda f: order[futures[f].key]):
                row = _row_of(fut, futures[fut])
                results.add(row)
                rows[row["run"]] = row
                done, failed = done + (row["status"] == "ok"), failed + (row["status"] != "ok")
            progress.show(done, failed, _running(client))
        progress.show(done, failed, 0, final=True)
        for stale in (out / "runs").glob("*/.*.tmp"):  # left by workers that died mid-run
            shutil.rmtree(stale, ignore_errors=True)
    except KeyboardInterrupt:
        for fut in futures:
            fut.cancel()
        raise
    finally:
        results.close()
        client.close()
        if cluster is not None:
            cluster.close()
    return [rows[r.key] for r in sweep.runs if r.key in rows]


def _row_of(fut, spec: RunSpec) -> dict:
    """The row a finished future stands for (a task Dask gave up on is a failed run)."""
    if fut.status == "finished":
        return fut.result()
    try:
        exc = fut.exception()
    except Exception as raised:  # cancelled
        exc = raised
    row = identity(spec)
    row.update(status="failed", worker="", error=" ".join(f"{type(exc).__name__}: {exc}".split()))
    return row
