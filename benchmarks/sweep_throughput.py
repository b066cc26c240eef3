"""Sweep throughput: runs per minute of `cosim sweep` with 1 and 2 LocalCluster workers.

    python benchmarks/sweep_throughput.py [--seeds 6] [--workers 1,2]

The sweep is Case 2 (30 s runs, 2 UAVs) with the MPC and Voronoi planners over
``--seeds`` seeds (depart offsets and initial jitter on), each worker count in a
fresh output directory.  Wall time includes starting the cluster; the table also
gives the mean time of one run inside its worker, and checks that every worker count
produced the same results (timing columns aside).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.app.sweep import run_sweep  # noqa: E402
from cosim.config.sweep import load_sweep  # noqa: E402

TIMING = {"wall_time", "worker", "planner_time_mean", "planner_time_max"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=6)
    parser.add_argument("--workers", default="1,2")
    args = parser.parse_args()
    counts = [int(w) for w in args.workers.split(",")]
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "throughput.toml"
        path.write_text(f'name = "throughput"\nscenario = "{ROOT / "networks" / "case2" / "scenario.toml"}"\n'
                        f'[axes]\nplanner = ["mpc", "voronoi"]\nseed = "0..{args.seeds - 1}"\n'
                        'depart_offset = 2.0\ninitial_jitter = 5.0\n')
        sweep = load_sweep(path)
        print(f"machine: {os.cpu_count()} cores; sweep: case2, mpc + voronoi, {args.seeds} seeds, "
              f"{len(sweep.runs)} runs of {sweep.runs[0].resolve().duration:g} s")
        print("| workers | runs | failed | wall [s] | runs/min | mean run in worker [s] |")
        print("|---|---|---|---|---|---|")
        reference = None
        for workers in counts:
            started = time.perf_counter()
            rows = run_sweep(sweep, Path(tmp) / f"w{workers}", workers=workers, stream=open(os.devnull, "w"))
            wall = time.perf_counter() - started
            failed = sum(r["status"] != "ok" for r in rows)
            mean_run = sum(float(r["wall_time"]) for r in rows) / len(rows)
            print(f"| {workers} | {len(rows)} | {failed} | {wall:.1f} | {60 * len(rows) / wall:.1f} | {mean_run:.2f} |")
            same = sorted(({k: v for k, v in r.items() if k not in TIMING} for r in rows), key=lambda r: r["run"])
            if reference is None:
                reference = same
            elif same != reference:
                print(f"  results with {workers} workers differ from those with {counts[0]}")


if __name__ == "__main__":
    main()
