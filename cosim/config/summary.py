"""The run summary's schema, and ``[expect]`` tables: what a scenario's run must show.

``RunSummary``'s fields marked as metrics are what ``summary.json`` holds, what an
``[expect]`` table may bound, what ``cosim experiments`` tabulates and what a sweep's
``results.csv`` and ``summary.md`` report: ``METRICS`` is derived from them, so a
new metric is added in one place.  An ``[expect]`` table::

    [expect]
    worst_seen_fraction = ">= 0.8"     # OPERATOR NUMBER, OPERATOR one of >= <= > <
    min_separation = ">= 10"
    beats = ["voronoi", "standoff"]    # the scenario's planner scores higher than each ...
    beats_metric = "objective"         # ... on this metric (default: objective)
    beats_by = "higher"                # "lower" for metrics where less is better (default: higher)

is parsed and validated here; ``cosim check`` (``cosim.app.check``) runs and compares.
"""

from __future__ import annotations

import math
import operator
import re
from dataclasses import dataclass, field, fields
from pathlib import Path

from ..errors import InputError
from ..planners import PlannerNotFound, resolve


def metric(default, label: str, reported: bool = False):
    """A ``RunSummary`` field that is a metric (numeric, boundable in ``[expect]``), with its
    label in tables and figures; ``reported``: one of the columns of a sweep's summary.md."""
    return field(default=default, metadata={"metric": True, "label": label, "reported": reported})


@dataclass
class RunSummary:
    """The metrics of one run (units: s, m; objective terms as in (7)).

    ``planner_time_mean`` and ``planner_time_max`` are over the planner periods after the
    first, whose time (``planner_time_first``) also covers compiling or loading the
    compiled kernels; with a single period they are that period's.
    """

    scenario: str
    planner: str
    duration: float
    objective: float = metric(0.0, "objective (7), accumulated", reported=True)
    coverage: float = metric(0.0, "min_j integral Lc_j")
    pairwise: float = metric(0.0, "beta sum_ij integral Lc_ij")
    energy_term: float = metric(0.0, "gamma * energy")
    energy: float = metric(0.0, "energy [(m/s + rad/s) s]", reported=True)
    worst_seen_fraction: float = metric(float("nan"), "worst vehicle's seen fraction", reported=True)
    mean_seen_fraction: float = metric(float("nan"), "mean seen fraction", reported=True)
    mean_distance_seen: float = metric(float("nan"), "mean distance when seen [m]", reported=True)
    occluded_share: float = metric(float("nan"), "share of in-cone samples the terrain occludes", reported=True)
    longest_unseen: float = metric(0.0, "longest time a vehicle stayed unseen [s]", reported=True)
    longest_unseen_mean: float = metric(float("nan"), "mean over vehicles of each one's longest unseen time [s]",
                                        reported=True)
    unseen_interval_mean: float = metric(float("nan"), "mean unseen interval (revisit time) [s]", reported=True)
    age_mean: float = metric(float("nan"), "mean age of information (time since last seen) [s]")
    idle_time_max: float = metric(float("nan"), "idle time of the most idle UAV [s] (still, seeing nothing, "
                                  "a vehicle unseen)", reported=True)
    min_separation: float = metric(float("inf"), "min separation [m]")
    min_clearance: float = metric(float("inf"), "min terrain clearance [m]")
    planner_time_mean: float = metric(0.0, "planner time per step [s]", reported=True)
    planner_time_max: float = metric(0.0, "worst planner time per step [s]")
    planner_time_first: float = metric(0.0, "planner time of the first step [s] (with loading the kernels)")
    periods: int = metric(0, "planner periods")
    optimal_share: float = metric(float("nan"), "share of planner periods solved to optimality")
    gap_max: float = metric(float("nan"), "worst optimality gap of a period's plan")
    fallback_periods: int = metric(0, "planner periods that fell back to hovering or the previous plan")
    seen_fraction: dict = field(default_factory=dict)
    longest_unseen_by_vehicle: dict = field(default_factory=dict)
    age_integral_by_vehicle: dict = field(default_factory=dict)
    idle_time_by_uav: list = field(default_factory=list)

    def table(self) -> str:
        """A short human-readable summary."""
        rows = [("objective (7), accumulated", f"{self.objective:.4f}"),
                ("  coverage / pairwise / energy",
                 f"{self.coverage:.4f} / {self.pairwise:.4f} / {self.energy_term:.4f}"),
                ("worst / mean vehicle seen", f"{self.worst_seen_fraction:.3f} / {self.mean_seen_fraction:.3f}"),
                ("longest unseen, max / mean [s]",
                 f"{self.longest_unseen:.1f} / {self.longest_unseen_mean:.1f}"),
                ("revisit / age of information [s]", f"{self.unseen_interval_mean:.1f} / {self.age_mean:.1f}"),
                ("idle time, most idle UAV [s]", f"{self.idle_time_max:.1f}"),
                ("mean distance while seen [m]", f"{self.mean_distance_seen:.2f}"),
                ("energy, integral of |v|+|w|+|u|", f"{self.energy:.1f}"),
                ("min separation / clearance [m]", f"{self.min_separation:.2f} / {self.min_clearance:.2f}"),
                ("planner time per step [s]", f"{self.planner_time_mean:.4f} (max {self.planner_time_max:.4f})")]
        if math.isfinite(self.optimal_share):
            rows.append(("periods optimal / worst gap", f"{self.optimal_share:.3f} / {self.gap_max:.4g}"
                         + (f" ({self.fallback_periods} fell back)" if self.fallback_periods else "")))
        return "\n".join(f"  {k:<34} {v}" for k, v in rows)


#: The metrics' names, in ``RunSummary``'s order.
METRICS = tuple(f.name for f in fields(RunSummary) if f.metadata.get("metric"))
#: Each metric's label.
LABELS = {f.name: f.metadata["label"] for f in fields(RunSummary) if f.metadata.get("metric")}
#: The metrics a sweep's summary.md tabulates.
REPORTED = tuple(f.name for f in fields(RunSummary) if f.metadata.get("reported"))


# --------------------------------------------------------------------- [expect]
OPERATORS = {">=": operator.ge, "<=": operator.le, ">": operator.gt, "<": operator.lt}
_BOUND = re.compile(r"^\s*(>=|<=|>|<)\s*([-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?)\s*$")


@dataclass(frozen=True)
class Bound:
    metric: str
    op: str
    value: float

    def holds(self, measured: float) -> bool:
        return measured is not None and math.isfinite(measured) and OPERATORS[self.op](measured, self.value)

    def __str__(self) -> str:
        return f"{self.metric} {self.op} {self.value:g}"


@dataclass(frozen=True)
class Expectations:
    bounds: tuple[Bound, ...] = ()
    beats: tuple[str, ...] = ()
    beats_metric: str = "objective"
    beats_by: str = "higher"        # "lower": beating means a lower value (occluded_share, longest_unseen)

    @property
    def empty(self) -> bool:
        return not self.bounds and not self.beats


def parse_expectations(source: Path, table) -> Expectations:
    """The ``[expect]`` table, validated (one-line errors naming file, key and rule)."""
    if table is None:
        return Expectations()
    if not isinstance(table, dict):
        raise InputError(source, "expect", "must be a table")
    bounds, beats, metric, by = [], (), "objective", "higher"
    for key, value in table.items():
        if key == "beats":
            if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
                raise InputError(source, "expect.beats", "must be a list of planner names")
            for name in value:
                try:
                    resolve(name)
                except PlannerNotFound as exc:
                    raise InputError(source, "expect.beats", str(exc)) from None
            beats = tuple(value)
        elif key == "beats_metric":
            if value not in METRICS:
                raise InputError(source, "expect.beats_metric",
                                 f"unknown metric {value!r} (known: {', '.join(METRICS)})")
            metric = value
        elif key == "beats_by":
            if value not in ("higher", "lower"):
                raise InputError(source, "expect.beats_by", f'must be "higher" or "lower", got {value!r}')
            by = value
        elif key not in METRICS:
            raise InputError(source, f"expect.{key}", f"unknown metric (known: {', '.join(METRICS)})")
        else:
            match = _BOUND.match(value) if isinstance(value, str) else None
            if not match:
                raise InputError(source, f"expect.{key}",
                                 f'must be a bound like ">= 0.8" (>=, <=, > or <), got {value!r}')
            bounds.append(Bound(key, match.group(1), float(match.group(2))))
    return Expectations(tuple(bounds), beats, metric, by)
