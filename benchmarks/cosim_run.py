"""Whole co-simulation: real-time factor with and without recording, and where the time goes.

    python benchmarks/cosim_run.py [--planner mpc]

Runs ``hills`` and ``jacksboro`` once with and once without a Rerun recording and
prints simulated seconds per wall second, the wall time per part of the loop, the
recording's share of the wall time (the difference between the two runs) and the
size of ``recording.rrd``.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.app.run import execute, prepare  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planner", default=None, help="override the scenarios' planner")
    args = parser.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="cosim-bench-"))
    os.environ.setdefault("XDG_CONFIG_HOME", str(tmp / "xdg"))
    os.environ.setdefault("XDG_DATA_HOME", str(tmp / "xdg"))
    print("| scenario | planner | recording | wall [s] | x real time | SUMO [s] | prediction [s] | planner [s] "
          "| visibility [s] | observers [s] | recording share | .rrd [MB] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name in ("hills", "jacksboro"):
        scenario, terrain = prepare(ROOT / "networks" / name / "scenario.toml", planner=args.planner)
        walls = {}
        for record in (False, True):
            out = tmp / f"{name}-{record}"
            outcome, _ = execute(scenario, terrain, out, record=record)
            t = outcome.times
            walls[record] = t.total
            size = (out / "recording.rrd").stat().st_size / 1e6 if record else 0.0
            share = f"{(walls[True] - walls[False]) / walls[True]:.1%}" if record else "-"
            print(f"| {name} | {scenario.planner.name} | {'yes' if record else 'no'} | {t.total:.2f} | "
                  f"{scenario.duration / t.total:.1f} | {t.sumo:.2f} | {t.prediction:.2f} | {t.planner:.2f} | "
                  f"{t.visibility:.2f} | {t.observers:.2f} | {share} | {size:.1f} |")


if __name__ == "__main__":
    main()
