"""The bounded MPC at scale: seconds per period, certified gap and value against the exact optimum.

    python benchmarks/scaling.py [--steps 3] [--K 2,3,4,6,8] [--N 3,4,5,6] [--vehicles 5,20,40]
                                 [--exact-cap 60]

Problem instances are real states of runs: the UAV team and the vehicles' route
hypotheses at consecutive planner periods, recorded once per source and team size by
running the Voronoi planner (so they do not depend on the planner under test), with
predictions for the longest horizon, cut to each cell's N and to its first
``vehicles`` vehicles (by id).  Sources: ``hills`` (5 vehicles), ``jacksboro`` (5
vehicles, its own 2 UAVs) and ``hills40`` (the committed larger scenario: 20 and 40
of its vehicles).  Teams larger than a scenario's own take the first K of eight
states above the hills roads.

Per cell, on one core: median and worst seconds per period of the bounded mode
(default budget and beam, a fresh planner per instance: no warm start, so
conservative; the first call, which loads the compiled kernels, is not timed), median
and worst certified gap, the share of periods it proved optimal, and, where the exact
search finishes within ``--exact-cap`` seconds (in a child process, memory capped at
6 GB), the bounded value against the exact optimum: worst shortfall relative to
|optimum| and the share of periods within 1 %.  Peak RSS is this process's
(cumulative down the table); the exact searches' children are not counted.  Targets
(the planner issue): worst <= 1 s everywhere, median <= 0.1 s for K <= 4 and N <= 4,
peak RSS < 2 GB, within 1 % of the optimum on >= 95 % of periods and never worse than
5 %.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import dataclasses
import multiprocessing
import resource
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from planner_table import Recorder, with_samples  # noqa: E402

from cosim.app.run import prepare  # noqa: E402
from cosim.config.scenario import InitialUav  # noqa: E402
from cosim.planners.mpc import BoundedPlanner, MpcPlanner  # noqa: E402
from cosim.sim.loop import run  # noqa: E402

#: eight UAV states above the hills roads (mid-segments), z = 20 m
HILLS_TEAM = [InitialUav(x, y, 20.0, 1.5707963267948966) for x, y in
              [(0, 60), (120, 60), (240, 60), (0, 180), (120, 180), (240, 180)]] + \
             [InitialUav(x, y, 20.0, 0.0) for x, y in [(60, 0), (180, 240)]]
#: source: (scenario, the first recorded period [s]: hills40's 40 vehicles have all departed by 40 s)
SOURCES = {"hills": ("networks/hills/scenario.toml", 5), "jacksboro": ("networks/jacksboro/scenario.toml", 5),
           "hills40": ("networks/hills40/scenario.toml", 42)}


def instances(source: str, K: int, steps: int, longest: int):
    """``steps`` observations of a Voronoi run of ``source`` with K UAVs (None if the source
    has no such team)."""
    path, start = SOURCES[source]
    scenario, terrain = prepare(ROOT / path)
    if source == "jacksboro":
        if K != scenario.uav_count:
            return None, None, None
        initial = scenario.initial
    else:
        initial = tuple(HILLS_TEAM[:K])
    scenario = dataclasses.replace(scenario, initial=initial, duration=float(start + steps),
                                   planner=dataclasses.replace(scenario.planner, N=longest))
    rec = Recorder(scenario.problem, terrain)
    run(scenario, terrain, rec)
    return scenario, terrain, rec.seen[start:start + steps]


def cut(observation, scenario, vehicles: int):
    obs = with_samples(observation, scenario)
    return dataclasses.replace(obs, predictions=tuple(sorted(obs.predictions, key=lambda p: p.id)[:vehicles]))


def _limit_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30))


def _exact_value(problem, terrain, observation) -> float:
    return float(MpcPlanner(problem, terrain).plan(observation).objective)


def exact_values(problem, terrain, observations, cap: float) -> list[float | None]:
    """The exact optimum of each instance, or None where it takes longer than ``cap`` s or 6 GB."""
    out = []
    for obs in observations:
        ctx = multiprocessing.get_context("fork")
        pool = concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=ctx, initializer=_limit_memory)
        try:
            out.append(pool.submit(_exact_value, problem, terrain, obs).result(timeout=cap))
        except (concurrent.futures.TimeoutError, MemoryError, concurrent.futures.process.BrokenProcessPool):
            out.append(None)
        finally:
            for p in list(pool._processes.values()):
                p.kill()
            pool.shutdown(wait=False, cancel_futures=True)
    return out


def measure(scenario, terrain, observations, cap: float, try_exact: bool) -> str:
    problem = scenario.problem
    BoundedPlanner(problem, terrain).plan(observations[0])  # load/compile the kernels outside the timing
    times, gaps, stops, values = [], [], [], []
    for obs in observations:
        planner = BoundedPlanner(problem, terrain)
        t = time.perf_counter()
        r = planner.plan(obs)
        times.append(time.perf_counter() - t)
        gaps.append(r.gap)
        stops.append(r.stop)
        values.append(r.objective)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    vs = "not run"
    if try_exact:
        exact = exact_values(problem, terrain, observations, cap)
        pairs = [(v, e) for v, e in zip(values, exact) if e is not None]
        if pairs:
            short = [max(0.0, (e - v) / max(abs(e), 1e-9)) for v, e in pairs]
            vs = (f"worst {100 * max(short):.2f} %, within 1 %: {sum(s <= 0.01 for s in short)}/{len(short)}"
                  + (f" ({len(exact) - len(pairs)} over the cap)" if len(pairs) < len(exact) else ""))
        else:
            vs = f"exact over the {cap:g} s cap"
    optimal = sum(s == "optimal" for s in stops)
    return (f"{np.median(times):.4f} | {max(times):.4f} | {np.median(gaps):.3g} | {max(gaps):.3g} | "
            f"{optimal}/{len(stops)} | {vs} | {peak:.0f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=3, help="planner periods per cell")
    parser.add_argument("--K", default="2,3,4,6,8")
    parser.add_argument("--N", default="3,4,5,6")
    parser.add_argument("--vehicles", default="5,20,40")
    parser.add_argument("--exact-cap", type=float, default=60.0, help="seconds per exact reference")
    parser.add_argument("--exact-upto", type=int, default=10,
                        help="try the exact reference where K * N is at most this")
    args = parser.parse_args()
    Ks = [int(k) for k in args.K.split(",")]
    Ns = [int(n) for n in args.N.split(",")]
    Vs = [int(v) for v in args.vehicles.split(",")]
    print("| source | K | N | vehicles | median s/period | worst s/period | median gap | worst gap | "
          "proved optimal | value vs exact optimum | peak RSS [MB] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for K in Ks:
        for source, vehicles in [("hills", 5), ("jacksboro", 5), ("hills40", 20), ("hills40", 40)]:
            if vehicles not in Vs:
                continue
            base, terrain, observations = instances(source, K, args.steps, max(Ns))
            if observations is None:
                continue
            for N in Ns:
                sc = dataclasses.replace(base, planner=dataclasses.replace(base.planner, N=N, mode="bounded"))
                obs = [cut(o, sc, vehicles) for o in observations]
                present = min(len(o.predictions) for o in obs)
                row = measure(sc, terrain, obs, args.exact_cap, K * N <= args.exact_upto)
                print(f"| {source} | {K} | {N} | {present} | {row}", flush=True)


if __name__ == "__main__":
    main()
