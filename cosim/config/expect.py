"""``[expect]`` tables: what a scenario's run must show, as bounds on its summary's metrics.

    [expect]
    worst_seen_fraction = ">= 0.8"     # OPERATOR NUMBER, OPERATOR one of >= <= > <
    min_separation = ">= 10"
    beats = ["voronoi", "standoff"]    # the scenario's planner scores higher than each ...
    beats_metric = "objective"         # ... on this metric (default: objective)

The metric names are ``RunSummary``'s (``cosim.config.summary.METRICS``).  Parsed
and validated here; ``cosim check`` (``cosim.app.check``) runs and compares.
"""

from __future__ import annotations

import math
import operator
import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError
from ..planners import PLANNERS
from .summary import METRICS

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

    @property
    def empty(self) -> bool:
        return not self.bounds and not self.beats


def parse_expectations(source: Path, table) -> Expectations:
    """The ``[expect]`` table, validated (one-line errors naming file, key and rule)."""
    if table is None:
        return Expectations()
    if not isinstance(table, dict):
        raise InputError(source, "expect", "must be a table")
    bounds, beats, metric = [], (), "objective"
    for key, value in table.items():
        if key == "beats":
            if not isinstance(value, list) or not all(isinstance(v, str) and v in PLANNERS for v in value):
                raise InputError(source, "expect.beats", f"must be a list of planners from {', '.join(PLANNERS)}")
            beats = tuple(value)
        elif key == "beats_metric":
            if value not in METRICS:
                raise InputError(source, "expect.beats_metric", f"unknown metric {value!r} (known: {', '.join(METRICS)})")
            metric = value
        elif key not in METRICS:
            raise InputError(source, f"expect.{key}", f"unknown metric (known: {', '.join(METRICS)})")
        else:
            match = _BOUND.match(value) if isinstance(value, str) else None
            if not match:
                raise InputError(source, f"expect.{key}", f'must be a bound like ">= 0.8" (>=, <=, > or <), got {value!r}')
            bounds.append(Bound(key, match.group(1), float(match.group(2))))
    return Expectations(tuple(bounds), beats, metric)
