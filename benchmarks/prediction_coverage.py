"""Route predictions against SUMO ground truth, and the predictor's cost.

For every vehicle at every planner period of a full run, the constant-speed
hypotheses at h, 2h, ..., T = N h ahead are compared with where SUMO then really
puts the vehicle.  A vehicle-period is *covered* when one hypothesis is within the
tolerance of the real position at every one of those times.  Vehicle-periods
whose vehicle leaves the network before T are not scored.

    python benchmarks/prediction_coverage.py [--tolerance 0.5] [--relative 0.15]

Tolerance at lead time t: ``tolerance + relative * v * t`` [m] (v: observed speed).
The lanes are the same geometry SUMO drives on, so the lateral error is zero for
single-lane roads; the along-track error comes from speed changes: SUMO's driver
imperfection (sigma = 0.5) and slowing for turns, which the constant-speed model
of the paper ignores.  ``relative`` bounds that as a share of the distance driven.
A second, timing-free criterion checks the route enumeration alone: the lanes SUMO
puts the vehicle on at h, ..., T all belong to one hypothesis, enumerated to reach
1.5 times as far as the vehicle really drove (so a vehicle that waited at a junction
at speed 0 and then drove on still counts).
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.config.scenario import load_scenario  # noqa: E402
from cosim.traffic.predict import RoutePredictor  # noqa: E402
from cosim.traffic.session import TrafficSession  # noqa: E402


@dataclass
class Coverage:
    scenario: str
    scored: int
    covered: int
    on_route: int
    worst_miss: float
    median_miss: float
    along_track_p95: float
    predict_time_per_period: float
    hypotheses_mean: float
    period: float

    @property
    def share(self) -> float:
        return self.covered / max(self.scored, 1)


def measure(scenario_path: Path, tolerance: float, relative: float) -> Coverage:
    sc = load_scenario(scenario_path)
    h, N = sc.planner.h, sc.planner.N
    lead = h * np.arange(1, N + 1)
    predictor = RoutePredictor(sc.sumo.net, sc.prediction)
    steps_per_period = int(round(h / sc.step_length))
    total = int(round(sc.duration / sc.step_length))
    pending = []  # (time, vehicle, speed, prediction)
    truth: dict[tuple[float, str], np.ndarray] = {}
    lanes: dict[tuple[float, str], str] = {}
    predict_time, periods, counts = 0.0, 0, []
    with TrafficSession(sc.sumo, sc.step_length, sc.seed) as traffic:
        for index in range(total + 1):
            snap = traffic.snapshot()
            t = round(snap.time, 6)
            for v in snap.vehicles:
                truth[(t, v.id)] = np.array([v.x, v.y, v.z])
                lanes[(t, v.id)] = v.lane
            if index % steps_per_period == 0:
                tick = time.perf_counter()
                for v in snap.vehicles:
                    p = predictor.predict(v.id, v.lane, v.lane_position, v.speed, v.vclass, lead, t)
                    predict_time += time.perf_counter() - tick
                    pending.append((t, v.id, v.speed, p, v))
                    tick = time.perf_counter()
                    counts.append(p.count)
                predict_time += time.perf_counter() - tick
                periods += 1
            if index < total:
                traffic.step()
    scored = covered = on_route = 0
    misses, along = [], []
    for t, vid, speed, p, v in pending:
        keys = [(round(t + dt, 6), vid) for dt in lead]
        if not all(k in truth for k in keys):
            continue  # left the network (or the run ended) before T
        real = np.stack([truth[k] for k in keys])              # (N, 3)
        err = np.linalg.norm(p.positions - real[None], axis=-1)  # (n, N)
        allowed = tolerance + relative * speed * lead
        scored += 1
        best = int(np.argmin((err / allowed).max(axis=1)))
        covered += bool(np.all(err[best] <= allowed))
        misses.append(float(err[best].max()))
        # route-only criterion: the same enumeration, reaching at least as far as the vehicle
        # really drove (so speed errors, stops at junctions included, do not count)
        driven = float(np.linalg.norm(np.diff(np.vstack([truth[(round(t, 6), vid)], real]), axis=0), axis=1).sum())
        reach_speed = max(speed, 1.5 * driven / lead[-1], 0.1)
        longer = predictor.predict(vid, v.lane, v.lane_position, reach_speed, v.vclass, lead, t)
        real_lanes = {lanes[k] for k in keys}
        on_route += any(real_lanes <= set(seq) for seq in longer.lanes)
        along.append(float(err[best][-1]))
    return Coverage(sc.name, scored, covered, on_route, max(misses, default=0.0), float(np.median(misses)),
                    float(np.percentile(along, 95)), predict_time / max(periods, 1), float(np.mean(counts)), h)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tolerance", type=float, default=0.5, help="absolute tolerance [m]")
    parser.add_argument("--relative", type=float, default=0.15, help="share of the distance driven")
    parser.add_argument("scenarios", nargs="*", type=Path,
                        default=[ROOT / "networks" / "hills" / "scenario.toml",
                                 ROOT / "networks" / "jacksboro" / "scenario.toml"])
    args = parser.parse_args()
    print(f"tolerance at lead time t: {args.tolerance} m + {args.relative} x speed x t")
    print("| scenario | vehicle-periods | covered | share | on a hypothesis's lanes | median miss [m] "
          "| worst miss [m] | p95 miss at T [m] | hypotheses / vehicle | prediction per period [ms] | share of h |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for path in args.scenarios:
        c = measure(path, args.tolerance, args.relative)
        print(f"| {c.scenario} | {c.scored} | {c.covered} | {c.share:.3f} | {c.on_route / max(c.scored, 1):.3f} | "
              f"{c.median_miss:.3f} | "
              f"{c.worst_miss:.2f} | {c.along_track_p95:.2f} | {c.hypotheses_mean:.2f} | "
              f"{1e3 * c.predict_time_per_period:.2f} | {c.predict_time_per_period / c.period:.4f} |")


if __name__ == "__main__":
    main()
