"""The MPC planner against the paper's Table I (seconds per MPC step, K = 2, 5 vehicles).

    python benchmarks/planner_table.py [--steps 10] [--lines 1,2,4] [--extra] [--profile] [--reps 3]

Problem instances are real states of a ``hills`` run: the UAV team state and the
route hypotheses of the 5 vehicles at consecutive planner periods (recorded once
by running the Voronoi planner, so the instances do not depend on the planner
under test).  Each Table I line re-plans those instances with its quantisation
levels and horizon and reports the median and worst wall time per step (one
core), the paper's time, the ratio paper / ours, nodes expanded and pruned, and
the peak resident memory of the process.  ``--extra`` adds K = 3 and K = 4 (N = 3,
l = 1) and K = 2 with N = 6; ``--profile`` adds where the time goes (cProfile).
The vehicles' predictions are recorded for the longest horizon (N = 6) and cut to each
line's.  ``--reps R`` plans the states R times over, in turn, and keeps each state's least
time (default 1: one plan per state): on a shared machine whose speed varies, the least of a
few is the steadier measure of the code (``--profile`` then covers all R passes).
"""

from __future__ import annotations

import argparse
import cProfile
import dataclasses
import pstats
import resource
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.app.run import prepare  # noqa: E402
from cosim.config.scenario import InitialUav  # noqa: E402
from cosim.model.uav import QuantisationLevels  # noqa: E402
from cosim.planners.base import SearchTooLarge  # noqa: E402
from cosim.planners.mpc import MpcPlanner  # noqa: E402
from cosim.planners.tracking import VoronoiPlanner  # noqa: E402
from cosim.sim.loop import run  # noqa: E402

#: line: (lu, lv, lw, N, paper seconds per step)
TABLE_I = {1: (1, 1, 1, 3, 0.0072), 2: (1, 1, 1, 4, 0.44), 3: (1, 1, 1, 5, 3.08), 4: (2, 1, 1, 3, 0.15),
           5: (3, 1, 1, 3, 1.07), 6: (1, 1, 2, 3, 0.14), 7: (1, 1, 3, 3, 1.12), 8: (1, 2, 1, 3, 0.036),
           9: (1, 3, 1, 3, 0.45)}
EXTRA = {"K=3": (3, 1, 1, 1, 3), "K=4": (4, 1, 1, 1, 3), "N=6": (2, 1, 1, 1, 6)}  # K, lu, lv, lw, N


class Recorder(VoronoiPlanner):
    """Voronoi planner that keeps every observation it was given."""

    def __init__(self, problem, terrain):
        super().__init__(problem, terrain)
        self.seen = []

    def plan(self, observation):
        self.seen.append(observation)
        return super().plan(observation)


def instances(scenario, terrain, count: int, start: int = 5):
    rec = Recorder(scenario.problem, terrain)
    run(dataclasses.replace(scenario, duration=float(start + count)), terrain, rec)
    return rec.seen[start:start + count]


def table_states(steps: int, max_memory: float | None = None):
    """The benchmark's base scenario (``hills``, planner.mode = "exact", and
    planner.max_memory [GB] when given), its terrain and ``steps`` recorded states
    (``instances``) with predictions for the longest horizon of ``TABLE_I`` and ``EXTRA``,
    which each line cuts to its own (``with_samples``)."""
    base, terrain = prepare(ROOT / "networks" / "hills" / "scenario.toml")
    base = dataclasses.replace(base, planner=dataclasses.replace(base.planner, mode="exact"))
    if max_memory:
        base = dataclasses.replace(base, planner=dataclasses.replace(base.planner, max_memory=max_memory))
    longest = max([N for _, _, _, N, _ in TABLE_I.values()] + [N for *_, N in EXTRA.values()])
    observations = instances(dataclasses.replace(base, planner=dataclasses.replace(base.planner, N=longest)),
                             terrain, steps)
    return base, terrain, observations


def with_samples(observation, scenario):
    """The same state and vehicles, with prediction samples for this scenario's horizon."""
    times, weights = scenario.planner.sample_times()
    S = len(times)
    preds = []
    for p in observation.predictions:
        positions = p.positions
        if positions.shape[1] < S + 1:  # (not needed: instances are recorded for the longest horizon)
            pad = np.repeat(positions[:, -1:], S + 1 - positions.shape[1], axis=1)
            positions = np.concatenate([positions, pad], axis=1)
        preds.append(dataclasses.replace(p, positions=positions[:, :S + 1]))
    return dataclasses.replace(observation, predictions=tuple(preds), sample_times=times, sample_weights=weights)


#: where the time goes, by function (cumulative, so nested shares overlap: the N - 1
#: solution contains its own tree growth and search)
PARTS = {"N-1 solution": ("planner.py", "_known_solution"), "beam": ("planner.py", "_beam_solution"),
         "tree growth": ("planner.py", "_grow_against"), "  tree kernel": ("grow.py", "grow_level"),
         "  frontier cuts": ("planner.py", "_prune_frontiers"), "  raising the floor": ("planner.py", "_hover_rest"),
         "  tree aggregates": ("groups.py", "tree_aggregates"), "last level in parts": ("chunks.py", "search_in_parts"),
         "joint search": ("core.py", "joint_search"),
         "incumbent": ("search.py", "incumbent")}


def measure(label, scenario, terrain, observations, paper=None, profile=False, reps=1) -> str:
    planner = MpcPlanner(scenario.problem, terrain)
    planner.plan(with_samples(observations[0], scenario))  # compile the kernels outside the timing
    states = [o for o in (with_samples(o, scenario) for o in observations) if len(o.uavs.x) == scenario.uav_count]
    times = np.full(len(states), np.inf)
    expanded, pruned = [], []
    prof = cProfile.Profile() if profile else None
    profiled = 0.0  # the wall time of every plan profiled [s]
    for rep in range(reps):  # passes over all the states: each state's least time
        for i, obs in enumerate(states):
            if prof:
                prof.enable()
            t = time.perf_counter()
            r = planner.plan(obs)
            elapsed = time.perf_counter() - t
            times[i] = min(times[i], elapsed)
            if prof:
                prof.disable()
                profiled += elapsed
            if rep == 0:
                c = r.counters
                expanded.append(c.expanded)
                pruned.append(c.pruned_altitude + c.pruned_separation + c.pruned_terrain + c.pruned_bound)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    lv, lw, lu = scenario.planner.levels.lv, scenario.planner.levels.lw, scenario.planner.levels.lu
    med, worst = float(np.median(times)), float(np.max(times))
    ratio = f"{paper / med:.2f}" if paper else "-"
    target = ("met" if paper / med >= 10 else "missed") if paper else "-"
    row = (f"| {label} | K={scenario.uav_count} lu={lu} lv={lv} lw={lw} N={scenario.planner.N} | {med:.4f} | "
           f"{worst:.4f} | {paper if paper else '-'} | {ratio} | {target} | {int(np.median(expanded))} | "
           f"{int(np.median(pruned))} | {peak:.0f} |")
    if prof:
        stats = pstats.Stats(prof).stats
        total = profiled
        shares = []
        for name, (file, func) in PARTS.items():
            cum = sum(v[3] for (f, _, fn), v in stats.items() if f.endswith(file) and fn == func)
            shares.append(f"{name.strip()} {100 * cum / total:.0f}%")
        row += "\n  profile: " + ", ".join(shares)
    return row


def line_scenario(base, line: int):
    """The scenario of Table I line ``line`` (its levels and horizon on ``base``)."""
    lu, lv, lw, N, _ = TABLE_I[line]
    return dataclasses.replace(base, planner=dataclasses.replace(base.planner, N=N,
                                                                 levels=QuantisationLevels(lv=lv, lw=lw, lu=lu)))


def extra_scenario(base, label: str):
    """The scenario of an ``EXTRA`` line: K UAVs (the added ones 30 m apart), its levels and horizon."""
    K, lu, lv, lw, N = EXTRA[label]
    initial = base.initial + tuple(InitialUav(121.0 + 30.0 * k, 121.0, 20.0, 0.0) for k in range(K - 2))
    return dataclasses.replace(base, initial=initial[:K], planner=dataclasses.replace(
        base.planner, N=N, levels=QuantisationLevels(lv=lv, lw=lw, lu=lu)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=10, help="MPC steps per line")
    parser.add_argument("--lines", default="1,2,3,4,5,6,7,8,9", help="Table I lines to run")
    parser.add_argument("--extra", action="store_true", help="also K = 3, K = 4 and N = 6")
    parser.add_argument("--profile", action="store_true", help="also where the time goes (cProfile)")
    parser.add_argument("--reps", type=int, default=1, help="plans per state; the least time is kept")
    parser.add_argument("--max-memory", type=float, default=None,
                        help="planner.max_memory [GB] for every line (default: the scenario's, 4 GB)")
    args = parser.parse_args()
    if args.reps < 1:
        parser.error("--reps must be at least 1")
    base, terrain, observations = table_states(args.steps, args.max_memory)
    print("| line | settings | median s/step | worst s/step | paper s/step | paper / ours | 10x target "
          "| nodes expanded | pruned | peak RSS [MB] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for line in [int(x) for x in args.lines.split(",") if x]:
        print(measure(str(line), line_scenario(base, line), terrain, observations, TABLE_I[line][4], args.profile,
                      args.reps),
              flush=True)
    if args.extra:
        for label in EXTRA:
            sc = extra_scenario(base, label)
            try:
                print(measure(label, sc, terrain, instances(sc, terrain, args.steps), None, args.profile,
                              args.reps), flush=True)
            except SearchTooLarge as exc:  # the planner's memory bound, not the OS's kill
                print(f"| {label} | refused: {exc} |", flush=True)


if __name__ == "__main__":
    main()
