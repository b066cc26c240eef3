"""Two versions of the bounded MPC planner on some of scaling.py's cells, in one process.

    python benchmarks/bounded_versions.py REV [--reps 3]

As ``planner_versions.py`` does for the exact mode: REV's package is exported beside this
checkout's, and every state of each cell is planned by both in turn (which one first
alternating), ``--reps`` times, each time by a fresh planner (no warm start, as
``scaling.py`` measures); the best time per state is kept.  The two plans of a state must
have the same value and certified gap: the script stops at the first that differs.  Prints
per cell the median s/period of each version over its three states and their ratio, this
checkout / REV.  The cells: the ones of ``scaling.py``'s targets (K <= 4, N <= 4) and its
largest (K = 8, N = 6, 39 vehicles).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from planner_versions import exported  # noqa: E402
from scaling import cut, instances  # noqa: E402

from cosim.planners.mpc import BoundedPlanner  # noqa: E402

#: (source, K, N, vehicles)
CELLS = [("hills", 2, 4, 5), ("hills", 2, 6, 5), ("hills", 3, 4, 5), ("hills", 4, 3, 5), ("hills40", 4, 4, 39),
         ("hills40", 8, 6, 39)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rev", help="git revision to compare with")
    parser.add_argument("--reps", type=int, default=3)
    args = parser.parse_args()
    other, sha = exported(args.rev, "BoundedPlanner")
    print(f"| cell | this checkout, median s/period | {sha}, median s/period | ratio of medians |")
    print("|---|---|---|---|")
    for source, K, N, vehicles in CELLS:
        scenario, terrain, recorded = instances(source, K, 3, 6)
        scenario = dataclasses.replace(scenario, planner=dataclasses.replace(scenario.planner, N=N))
        obs = [cut(o, scenario, vehicles) for o in recorded]
        versions = (BoundedPlanner, other)
        for v in versions:  # compile (or load) the kernels outside the timing
            v(scenario.problem, terrain).plan(obs[0])
        times = np.full((2, args.reps, len(obs)), np.inf)
        for r in range(args.reps):
            for i, o in enumerate(obs):
                plans = [None, None]
                for v in ((0, 1) if (r + i) % 2 == 0 else (1, 0)):
                    planner = versions[v](scenario.problem, terrain)
                    t = time.perf_counter()
                    result = planner.plan(o)
                    times[v, r, i] = time.perf_counter() - t
                    plans[v] = (result.objective, result.gap)
                if plans[0] != plans[1]:
                    raise SystemExit(f"{source} K={K} N={N}, state {i}: the two versions plan differently")
        new, old = np.median(times.min(axis=1), axis=1)
        print(f"| {source} K={K} N={N} {vehicles} vehicles | {new:.4f} | {old:.4f} | {new / old:.3f} |", flush=True)


if __name__ == "__main__":
    main()
