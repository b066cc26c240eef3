"""What one exact MPC plan costs before its search: the same states planned at N = 1, 2, 3.

    python benchmarks/plan_overhead.py [--steps 10] [--reps 5] [--horizons 1,2,3]

Every state of ``planner_table.py`` (K = 2, l = 1: 18 inputs per UAV) is planned with each
horizon N, best of ``--reps`` per state; the median over the states is printed with the
nodes expanded.  At N = 1 the search is two trees of 18 nodes and 324 pairs, so that plan's
time is nearly all fixed cost: the state check, the targets, the objects and calls around
the compiled kernels, the result.  Also printed, per state (median): the state check
(``uav.state_violations``) and the targets (``Targets.from_observation`` and
``with_closest``).  Run pinned to one core (``taskset -c 0``); compare with Table I line 1
(N = 3, paper 7.2 ms, target 0.72 ms per step).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from planner_table import table_states, with_samples  # noqa: E402

from cosim.model.uav import QuantisationLevels, state_violations  # noqa: E402
from cosim.planners.mpc import MpcPlanner  # noqa: E402
from cosim.planners.mpc.hypotheses import Targets  # noqa: E402


def best_of(f, reps: int) -> float:
    """The least wall time of ``reps`` calls of f() [s]."""
    best = np.inf
    for _ in range(reps):
        t = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t)
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=10, help="states (MPC steps)")
    parser.add_argument("--reps", type=int, default=5, help="plans per state; the best time is kept")
    parser.add_argument("--horizons", default="1,2,3", help="horizons N to plan with")
    args = parser.parse_args()
    base, terrain, observations = table_states(args.steps)
    print("| N | median s/step | nodes expanded (median) | state check s | targets s |")
    print("|---|---|---|---|---|")
    for N in [int(x) for x in args.horizons.split(",") if x]:
        sc = dataclasses.replace(base, planner=dataclasses.replace(base.planner, N=N, levels=QuantisationLevels()))
        planner = MpcPlanner(sc.problem, terrain)
        states = [with_samples(o, sc) for o in observations]
        planner.plan(states[0])  # compile the kernels outside the timing
        plan, check, targets, expanded = [], [], [], []
        for obs in states:
            plan.append(best_of(lambda: planner.plan(obs), args.reps))
            expanded.append(planner.plan(obs).counters.expanded)
            check.append(best_of(lambda: state_violations(obs.uavs, terrain, sc.problem.constraints), args.reps))
            targets.append(best_of(lambda: Targets.from_observation(obs, sc.problem).with_closest(
                terrain, sc.problem.constraints), args.reps))
        print(f"| {N} | {np.median(plan):.5f} | {int(np.median(expanded))} | {np.median(check):.5f} | "
              f"{np.median(targets):.5f} |", flush=True)


if __name__ == "__main__":
    main()
