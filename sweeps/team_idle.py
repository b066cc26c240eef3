"""What the team study's idle time is made of (``cosim sweep sweeps/team.toml --out DIR``).

    python sweeps/team_idle.py DIR [--planner team]

The idle time of ``summary.json`` (``observers.metrics``) counts the samples at which a UAV
had v = 0 and u = 0, saw no vehicle, and some vehicle present was unseen.  This script
recounts it from each run's ``uavs.csv`` and ``visibility.csv`` and splits it: turning on the
spot (omega != 0: the footprint does not move, the UAV turns toward its next vehicle) and
still (omega = 0 too: hovering).  Prints, per group, the mean over the runs of the most idle
UAV's idle time, of the most still UAV's still time, the runs with no still time at all, and
the share of idle samples that are turns on the spot.
"""

from __future__ import annotations

import argparse
import csv
from collections import defaultdict
from pathlib import Path

import numpy as np


def idle_split(run_dir: Path) -> tuple[float, float, int, int]:
    """The most idle UAV's idle time [s], the most still UAV's still time [s], and the idle
    and the spot-turn sample counts of one run."""
    sees, present_unseen, vehicles = defaultdict(bool), defaultdict(bool), defaultdict(dict)
    with open(run_dir / "visibility.csv", newline="") as f:
        for r in csv.DictReader(f):
            seen = r["in_cone"] == "1" and r["los_clear"] == "1"
            sees[r["t"], r["uav"]] |= seen
            vehicles[r["t"]][r["vehicle"]] = vehicles[r["t"]].get(r["vehicle"], False) or seen
    for t, seen in vehicles.items():
        present_unseen[t] = not all(seen.values())
    idle, still, times = defaultdict(int), defaultdict(int), set()
    n_idle = n_spot = 0
    with open(run_dir / "uavs.csv", newline="") as f:
        for r in csv.DictReader(f):
            times.add(float(r["t"]))
            if float(r["v"]) == 0.0 and float(r["u"]) == 0.0 and not sees[r["t"], r["uav"]] \
                    and present_unseen[r["t"]]:
                idle[r["uav"]] += 1
                n_idle += 1
                if float(r["omega"]) != 0.0:
                    n_spot += 1
                else:
                    still[r["uav"]] += 1
    ts = np.array(sorted(times))
    dt = float(np.min(np.diff(ts))) if len(ts) > 1 else 0.0
    return max(idle.values(), default=0) * dt, max(still.values(), default=0) * dt, n_idle, n_spot


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir", type=Path)
    parser.add_argument("--planner", default="team")
    args = parser.parse_args()
    print("| group | runs | idle, most idle UAV [s] | still, most still UAV [s] | runs never still | "
          "idle samples turning on the spot |")
    print("|---|---|---|---|---|---|")
    for group in sorted(p for p in (args.sweep_dir / "runs").iterdir() if p.is_dir()):
        rows = [idle_split(d) for d in sorted(group.glob(f"*planner={args.planner}_*"))]
        if not rows:
            continue
        a = np.array(rows, dtype=float)
        share = a[:, 3].sum() / a[:, 2].sum() if a[:, 2].sum() else 0.0
        print(f"| {group.name} | {len(a)} | {a[:, 0].mean():.2f} | {a[:, 1].mean():.2f} (at most {a[:, 1].max():.1f}) "
              f"| {int((a[:, 1] == 0).sum())} | {share:.0%} |")


if __name__ == "__main__":
    main()
