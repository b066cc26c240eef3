"""The team planner at city scale: the worst planner period against h, and the co-simulation's
speed with a recording.

    python benchmarks/team_realtime.py

Two scenes, both imported by ``cosim import`` from the Berlin cut of ``networks/build.py``
(``BERLIN_CUT``), flat ground:

- ``networks/berlin`` as committed (8 UAVs, 24 targets among 400 vehicles, 120 s), run with
  and without a recording: simulated seconds per wall second (target: at least 5 with the
  recording);
- the issue's real-time cell: 8 UAVs, 40 targets among 1,040 vehicles departing one every
  0.05 s (1,000 background vehicles), 60 s, without a recording: the worst planner period
  after the first, against h = 1 s (target: at most h).

Prints one row per run: vehicles, targets, K, wall time, times real time, planner time mean
and worst [s], SUMO's share.  Wall-clock figures: take them on a quiet machine.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "networks"))

from build import BERLIN_CUT  # noqa: E402

from cosim.app.importer import run_import  # noqa: E402
from cosim.app.run import execute, prepare  # noqa: E402
from cosim.traffic import roads  # noqa: E402

#: the real-time cell (issue 43): K = 8, 40 targets, 1,000 background vehicles
CELL = dict(vehicles=1040, period=0.05, targets=40, uavs=8, seed=0, duration=60.0)


def row(name: str, vehicles: int, scenario, outcome, summary, record: bool) -> str:
    t = outcome.times
    return (f"| {name} | {len(scenario.initial)} | {scenario.targets.count} | {vehicles:,} "
            f"| {'yes' if record else 'no'} | {t.total:.1f} | {scenario.duration / t.total:.1f} "
            f"| {summary.planner_time_mean:.3f} "
            f"| {summary.planner_time_max:.3f} | {t.sumo / t.total:.0%} |")


def main() -> None:
    tmp = Path(tempfile.mkdtemp(prefix="cosim-team-"))
    os.environ.setdefault("XDG_CONFIG_HOME", str(tmp / "xdg"))
    os.environ.setdefault("XDG_DATA_HOME", str(tmp / "xdg"))
    print("| scene | K | targets | vehicles | recording | wall [s] | x real time | planner mean [s] "
          "| planner worst [s] | SUMO share |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    scenario, terrain = prepare(ROOT / "networks" / "berlin" / "scenario.toml")
    for record in (False, True):
        outcome, summary = execute(scenario, terrain, tmp / f"berlin-{record}", record=record)
        print(row("berlin", 400, scenario, outcome, summary, record), flush=True)
    net = tmp / "cut.net.xml"
    source = roads.sumo_home() / "tools" / "game" / "DRT" / "osm.net.xml"
    roads.run_sumo("netconvert", ["-s", source, *BERLIN_CUT, "-o", net])
    path = run_import(net, tmp / "berlin1000", flat=True, **CELL)
    scenario, terrain = prepare(path)
    outcome, summary = execute(scenario, terrain, tmp / "cell", record=False)
    print(row("berlin, real-time cell", CELL["vehicles"], scenario, outcome, summary, False))


if __name__ == "__main__":
    main()
