"""Run metrics, computed by an observer from the sample records (never from the planner).

The realised objective (7) is evaluated per planner period [t_k, t_k + h] on what
really happened: the vehicles' true positions and the UAVs' flown trajectories,
at every sample of the period after t_k (weight = the sample step), over the
vehicles present through the whole period:

    coverage_k = min_j sum_s dt Lc_j(s),  pairwise_k = beta sum_j sum_i sum_s dt Lc_ij(s),
    energy_k = gamma h sum_i (|v_i| + |omega_i| + |u_i|),   objective_k = coverage_k + pairwise_k - energy_k,

and the run's accumulated objective is the sum over periods.  Seen fractions count
the samples at which a vehicle was in some UAV's cone with a clear line of sight,
over the samples at which it was in the network.  The occluded share counts the
(UAV, vehicle, sample) triples in the cone whose line of sight the terrain blocks,
over all triples in the cone; the longest unseen time is the longest run of
consecutive samples at which one vehicle was seen by no UAV, times the sample step.

Revisit (beyond the paper), per vehicle: its unseen intervals (the maximal runs of
samples at which no UAV saw it, the time before it is first seen included, a run still
open when it leaves or the run ends counted as it stands), their longest and mean
length [s], and its age of information, the time since it was last seen (since it
appeared, before it is first seen) integrated over its presence [s^2].  Per UAV, its idle
time [s]: the samples at which it did not move (v = 0 and u = 0: turning on the spot does
not move the footprint) and saw no vehicle while some vehicle present was unseen, times
the sample step (a UAV hovering over a vehicle it watches is working, not idle).
"""

from __future__ import annotations

import csv
import math
from collections import defaultdict
from dataclasses import asdict
from pathlib import Path

import numpy as np

from ..config.scenario import Scenario
from ..config.summary import RunSummary
from ..sim.records import RunOutcome, SampleRecord
from .trace import write_json

OBJECTIVE_COLUMNS = ["t", "coverage", "pairwise", "energy", "objective", "vehicles"]


class MetricsObserver:
    """Accumulates the run metrics; writes ``summary.json`` and ``objective.csv`` if given a directory."""

    def __init__(self, scenario: Scenario, planner_name: str, run_dir: Path | None = None) -> None:
        self.scenario, self.run_dir = scenario, run_dir
        self.summary = RunSummary(scenario.name, planner_name, scenario.duration)
        self.steps: list[dict] = []
        self._present = defaultdict(int)
        self._seen = defaultdict(int)
        self._distance_sum = 0.0
        self._distance_count = 0
        self._in_cone = 0
        self._occluded = 0
        self._unseen_run = defaultdict(int)  # per vehicle: samples unseen in a row, now
        self._unseen_longest = 0
        self._longest = defaultdict(int)     # per vehicle: its longest unseen run [samples]
        self._intervals = defaultdict(list)  # per vehicle: its closed unseen runs [samples]
        self._age = defaultdict(int)         # per vehicle: sum of its unseen runs' lengths over samples
        self._idle = None                    # per UAV: idle samples
        self._period: list[SampleRecord] = []
        self._plan_times: list[float] = []
        self._stops: list[tuple[str, float]] = []
        self._control = None
        self._start = 0.0
        self._dt = scenario.step_length
        self._last_time = 0.0
        self._objective = None
        if run_dir is not None:  # one row per completed planner period, written as it completes
            self._objective_file = open(Path(run_dir) / "objective.csv", "w", newline="")
            self._objective = csv.DictWriter(self._objective_file, fieldnames=OBJECTIVE_COLUMNS)
            self._objective.writeheader()
            self._objective_file.flush()

    @property
    def time_reached(self) -> float:
        """The last sample's time [s]."""
        return self._last_time

    def sample(self, r: SampleRecord) -> None:
        s = self.summary
        self._last_time = r.time
        s.min_separation = min(s.min_separation, r.separation)
        s.min_clearance = min(s.min_clearance, r.clearance)
        seen = r.sight.seen
        self._in_cone += int(r.sight.in_cone.sum())
        self._occluded += int((r.sight.in_cone & ~r.sight.clear).sum())
        for j, v in enumerate(r.vehicles):
            self._present[v.id] += 1
            previous = self._unseen_run[v.id]
            run = 0 if seen[:, j].any() else previous + 1
            if run == 0 and previous > 0:
                self._intervals[v.id].append(previous)
            self._unseen_run[v.id] = run
            self._unseen_longest = max(self._unseen_longest, run)
            self._longest[v.id] = max(self._longest[v.id], run)
            self._age[v.id] += run
            if seen[:, j].any():
                self._seen[v.id] += 1
                self._distance_sum += float(r.sight.distance[seen[:, j], j].min())
                self._distance_count += 1
        if self._idle is None:
            self._idle = np.zeros(len(r.uavs.x), dtype=int)
        if len(r.vehicles) and not seen.any(axis=0).all():
            self._idle += (r.controls.v == 0.0) & (r.controls.u == 0.0) & ~seen.any(axis=1)
        for vid in r.left:  # a vehicle that left closes its open run
            if self._unseen_run.get(vid, 0) > 0:
                self._intervals[vid].append(self._unseen_run[vid])
                self._unseen_run[vid] = 0
        if self._control is not None:
            self._period.append(r)  # a period's samples run from after its start to its end, inclusive
        if r.plan is not None:
            self._close_period()
            self._plan_times.append(r.plan.counters.wall_time)
            self._stops.append((r.plan.stop, r.plan.gap))
            self.summary.fallback_periods += int(r.plan.fallback)
            self._control, self._start, self._period = r.controls, r.time, []

    def _close_period(self) -> None:
        if self._control is None or not self._period:
            return
        h = self._period[-1].time - self._start
        effort = float(self._control.effort().sum()) * h
        row = period_objective([([v.id for v in r.vehicles], r.qos) for r in self._period], self._dt, effort,
                               self.scenario.objective)
        coverage, pairwise, energy_term, total, count = row
        row = dict(t=round(self._start, 6), coverage=coverage, pairwise=pairwise, energy=energy_term,
                   objective=total, vehicles=count)
        self.steps.append(row)
        if self._objective is not None:
            self._objective.writerow({k: (f"{v:.9g}" if isinstance(v, float) else v) for k, v in row.items()})
            self._objective_file.flush()
        s = self.summary
        s.coverage += coverage
        s.pairwise += pairwise
        s.energy_term += energy_term
        s.energy += effort
        s.objective += total
        s.periods += 1
        self._period = []
        self._control = None

    def finish(self, outcome: RunOutcome) -> None:
        if outcome.status == "finished":  # an interrupted run's last period is incomplete: not counted
            self._close_period()
        s = self.summary
        fractions = {vid: self._seen[vid] / n for vid, n in sorted(self._present.items()) if n > 0}
        s.seen_fraction = fractions
        if fractions:
            s.worst_seen_fraction = min(fractions.values())
            s.mean_seen_fraction = float(np.mean(list(fractions.values())))
        if self._distance_count:
            s.mean_distance_seen = self._distance_sum / self._distance_count
        if self._in_cone:
            s.occluded_share = self._occluded / self._in_cone
        s.longest_unseen = round(self._unseen_longest * self._dt, 9)
        self._revisit(s)
        if self._plan_times:
            s.planner_time_first = self._plan_times[0]
            steady = self._plan_times[1:] or self._plan_times
            s.planner_time_mean = float(np.mean(steady))
            s.planner_time_max = float(np.max(steady))
        searched = [(stop, gap) for stop, gap in self._stops if stop != "heuristic"]
        if searched:
            s.optimal_share = sum(stop == "optimal" for stop, _ in searched) / len(searched)
            s.gap_max = max(gap for _, gap in searched)
        if self.run_dir is not None:
            self._objective_file.close()
            write_summary(self.run_dir, s, outcome.status, self._last_time)


    def _revisit(self, s: RunSummary) -> None:
        """The revisit metrics (module docstring) into ``s``."""
        dt = self._dt
        intervals = {vid: self._intervals[vid] + ([run] if run > 0 else []) for vid, run in self._unseen_run.items()}
        ids = sorted(self._present)
        s.longest_unseen_by_vehicle = {vid: round(self._longest[vid] * dt, 9) for vid in ids}
        s.age_integral_by_vehicle = {vid: round(self._age[vid] * dt * dt, 9) for vid in ids}
        if ids:
            s.longest_unseen_mean = float(np.mean([self._longest[vid] for vid in ids])) * dt
            s.age_mean = sum(self._age.values()) * dt / sum(self._present.values())
        every = [n for vid in ids for n in intervals.get(vid, [])]
        s.unseen_interval_mean = float(np.mean(every)) * dt if every else 0.0
        if self._idle is not None:
            s.idle_time_by_uav = [round(float(n) * dt, 9) for n in self._idle]
            s.idle_time_max = max(s.idle_time_by_uav)


def period_objective(samples: list, dt: float, effort: float, weights) -> tuple[float, float, float, float, int]:
    """The realised objective (7) of one planner period (module docstring): ``samples``, the
    period's samples after its start through its end as (vehicle ids, QoS Lc_ij (K, L)) pairs;
    ``dt`` [s] each sample's weight; ``effort`` the flown sum_i integral (|v|+|omega|+|u|) dt;
    ``weights`` the objective's (beta, gamma).  Returns (coverage, pairwise, energy term,
    objective, number of vehicles present through the period)."""
    ids = set.intersection(*[set(names) for names, _ in samples])
    V = defaultdict(float)
    B = 0.0
    for names, lc in samples:
        for j, vid in enumerate(names):
            if vid in ids:
                V[vid] += dt * float(lc[:, j].max())
                B += dt * float(lc[:, j].sum())
    coverage = min(V.values()) if V else 0.0
    pairwise = weights.beta * B
    energy_term = weights.gamma * effort
    return coverage, pairwise, energy_term, coverage + pairwise - energy_term, len(ids)


def _clean(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    return value


def write_summary(run_dir: Path, summary: RunSummary, status: str, time_reached: float) -> None:
    """``summary.json``: the metrics over the samples simulated, the run's status
    ("finished", "interrupted", "failed") and the last sample's time [s]."""
    data = {k: _clean(v) for k, v in asdict(summary).items()}
    data.update(status=status, time_reached=round(time_reached, 9))
    write_json(Path(run_dir) / "summary.json", data)
