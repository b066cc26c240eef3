"""Sweep files: a base scenario plus axes; the product of the axes is the set of runs.

A sweep file (TOML) holds one or more groups, each a base scenario and its axes::

    name = "paper"
    [[group]]
    name = "case1"
    scenario = "../networks/case1/scenario.toml"   # relative to the sweep file
    [group.axes]
    gamma = [0.0, 0.001, 0.01]     # a list: one value per run
    seed = "0..9"                  # an inclusive integer range (seed only)
    initial_jitter = 5.0           # a single value: the same for every run of the group

(a file with a single group may give ``scenario`` and ``[axes]`` at the top level).
Every run is a ``RunSpec``: its group, its base scenario and one value per axis;
its ``key`` names it in ``results.csv`` and its run directory, so a resumed sweep
recognises finished runs.  A run's result depends only on its spec.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

from ..errors import InputError
from ..model.objective import AGGREGATIONS
from ..planners import MPC_MODES, PlannerNotFound
from ..planners import resolve as resolve_planner
from ..planners.base import PULL_PATHS, REACH_MODELS
from .scenario import INFORMATION, Scenario, load_scenario
from .toml import Table, at_least_one, non_negative, positive, read_toml, whole_multiple


@dataclass(frozen=True)
class Axis:
    """A sweepable parameter: its value type, validity rule and how it changes a scenario."""

    name: str
    kind: type
    valid: Callable[[Any], bool]
    rule: str
    apply: Callable[[Scenario, Any], Scenario]
    doc: str


def _objective(field: str):
    return lambda s, v: dataclasses.replace(s, objective=dataclasses.replace(s.objective, **{field: v}))


def _planner(field: str):
    return lambda s, v: dataclasses.replace(s, planner=dataclasses.replace(s.planner, **{field: v}))


def _levels(field: str):
    return lambda s, v: dataclasses.replace(
        s, planner=dataclasses.replace(s.planner, levels=dataclasses.replace(s.planner.levels, **{field: v})))


def _team(field: str):
    return lambda s, v: dataclasses.replace(s, team=dataclasses.replace(s.team, **{field: v}))


def _top(field: str):
    return lambda s, v: dataclasses.replace(s, **{field: v})


_NON_NEG, _POS, _ONE = non_negative, positive, at_least_one


def _is_planner(name: str) -> bool:
    try:
        resolve_planner(name)
    except PlannerNotFound:
        return False
    return True
AXES = {a.name: a for a in (
    Axis("seed", int, *_NON_NEG, _top("seed"), "run.seed (SUMO's seed, depart offsets, initial jitter)"),
    Axis("planner", str, _is_planner, "must be a built-in planner, an installed plugin or module:Class",
         lambda s, v: s.with_planner(v), "planner.name"),
    Axis("gamma", float, *_NON_NEG, _objective("gamma"), "objective.gamma"),
    Axis("beta", float, *_NON_NEG, _objective("beta"), "objective.beta"),
    Axis("c", float, *_POS, _objective("c"), "objective.c"),
    Axis("aggregation", str, lambda v: v in AGGREGATIONS, f"must be one of {', '.join(AGGREGATIONS)}",
         _objective("aggregation"), "objective.aggregation"),
    Axis("terminal", float, *_NON_NEG, _objective("terminal"), "objective.terminal (terminal term's weight)"),
    Axis("age", float, *_NON_NEG, _objective("age"), "objective.age (age-of-information weight eta [1/s])"),
    Axis("N", int, *_ONE, _planner("N"), "planner.N"),
    Axis("h", float, *_POS, _planner("h"), "planner.h [s]"),
    Axis("lv", int, *_ONE, _levels("lv"), "planner.lv"),
    Axis("lw", int, *_ONE, _levels("lw"), "planner.lw"),
    Axis("lu", int, *_ONE, _levels("lu"), "planner.lu"),
    Axis("samples_per_step", int, *_ONE, _planner("samples_per_step"), "planner.samples_per_step"),
    Axis("max_expanded", int, *_NON_NEG, _planner("max_expanded"), "planner.max_expanded"),
    Axis("mode", str, lambda v: v in MPC_MODES, f"must be one of {', '.join(MPC_MODES)}", _planner("mode"),
         "planner.mode"),
    Axis("budget", int, *_POS, _planner("budget"), "planner.budget [nodes]"),
    Axis("beam", int, *_NON_NEG, _planner("beam"), "planner.beam (0: automatic)"),
    Axis("age_weight", float, *_NON_NEG, _team("age_weight"), "team.age_weight [s of flight per s of age]"),
    Axis("keep_bonus", float, *_NON_NEG, _team("keep_bonus"), "team.keep_bonus [s]"),
    Axis("team_every", int, *_ONE, _team("every"), "team.every (the team layer decides every this many periods)"),
    Axis("pull", float, *_NON_NEG, _team("pull"), "team.pull (the team planner's pull toward its vehicle)"),
    Axis("climb", float, *_NON_NEG, _team("climb"), "team.climb (the team planner's pull up to Zmax)"),
    Axis("team_age", float, *_NON_NEG, _team("age"), "team.age (the team planner's age-of-information weight [1/s])"),
    Axis("lookahead", float, *_NON_NEG, _team("lookahead"), "team.lookahead (the team layer's lookahead [s])"),
    Axis("deadline", float, *_NON_NEG, _team("deadline"), "team.deadline (the team layer's revisit deadline [s])"),
    Axis("pull_path", str, lambda v: v in PULL_PATHS, f"must be one of {', '.join(PULL_PATHS)}", _team("pull_path"),
         "team.pull_path (the team planner's pull around what the UAVs cannot overfly, or straight)"),
    Axis("reach_model", str, lambda v: v in REACH_MODELS, f"must be one of {', '.join(REACH_MODELS)}",
         _team("reach_model"), "team.reach_model (the team layer's reach times: distance, or counting the turn)"),
    Axis("team_terminal", float, *_NON_NEG, _team("terminal"),
         "team.terminal (the team planner's terminal term toward every vehicle, kappa)"),
    Axis("uavs", int, *_ONE, lambda s, v: s.with_uav_count(v), "K: the first K states of uav.initial"),
    Axis("information", str, lambda v: v in INFORMATION, f"must be one of {', '.join(INFORMATION)}",
         _top("information"), "information"),
    Axis("duration", float, *_POS, _top("duration"), "run.duration [s]"),
    Axis("depart_offset", float, *_NON_NEG, _top("depart_offset"), "run.depart_offset [s]"),
    Axis("initial_jitter", float, *_NON_NEG, _top("initial_jitter"), "run.initial_jitter [m]"),
)}
NUMERIC_AXES = tuple(n for n, a in AXES.items() if a.kind in (int, float))


def format_value(value: Any) -> str:
    """How a parameter value is written in keys, directory names and results.csv."""
    return repr(value) if isinstance(value, float) else str(value)


def with_overrides(scenario: Scenario | Path, overrides: dict[str, Any]) -> Scenario:
    """``scenario`` (or the scenario file at that path) with one value per axis name
    (``AXES``: the sweep axes, the same names, types and rules), applied in ``AXES``'s order
    (raises InputError naming the file and the override)."""
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    path = scenario.path
    unknown = sorted(set(overrides) - set(AXES))
    if unknown:
        raise InputError(path, unknown[0], f"unknown override (choose from {', '.join(AXES)})")
    params = []
    for name in AXES:
        if name in overrides:
            raw = overrides[name]
            if isinstance(raw, list) or (name == "seed" and isinstance(raw, str)):
                raise InputError(path, name, f"an override is one value, got {raw!r}")
            params.append((name, _axis_values(path, name, name, raw)[0]))
    return apply(scenario, tuple(params))


@dataclass(frozen=True)
class RunSpec:
    """One run of a sweep: group, base scenario, one value per axis (in axis order) and
    the base scenario's planner (used unless ``planner`` is an axis)."""

    group: str
    scenario: Path
    params: tuple[tuple[str, Any], ...]
    base_planner: str = "mpc"

    @property
    def planner(self) -> str:
        return dict(self.params).get("planner", self.base_planner)

    @property
    def key(self) -> str:
        """``group/axis=value/...``: unique within a sweep, stable across sessions."""
        return "/".join([self.group] + [f"{n}={format_value(v)}" for n, v in self.params])

    @property
    def slug(self) -> str:
        """The run directory's path below ``DIR/runs``."""
        return f"{self.group}/" + ("_".join(f"{n}={format_value(v)}" for n, v in self.params) or "base")

    def resolve(self) -> Scenario:
        """The base scenario with this run's values (raises InputError)."""
        return resolve(self.scenario, self.params)


def resolve(path: Path, params: tuple[tuple[str, Any], ...] = ()) -> Scenario:
    """The scenario file at ``path`` with axis values applied, in order (raises InputError)."""
    return apply(load_scenario(path), params)


def apply(scenario: Scenario, params: tuple[tuple[str, Any], ...]) -> Scenario:
    """``scenario`` with axis values applied, in order (raises InputError naming its file)."""
    path = scenario.path
    for name, value in params:
        if name not in AXES:
            raise InputError(path, name, f"unknown axis (choose from {', '.join(AXES)})")
        try:
            scenario = AXES[name].apply(scenario, value)
        except ValueError as exc:
            raise InputError(path, name, str(exc)) from None
    if not whole_multiple(scenario.planner.h, scenario.step_length):
        raise InputError(path, "planner.h",
                         f"{scenario.planner.h} must be a whole multiple of run.step_length ({scenario.step_length})")
    return scenario


@dataclass(frozen=True)
class Sweep:
    """A validated sweep file: its runs in a fixed order (groups in file order, then the
    product of the axes, taken in the order of ``AXES``, the last varying fastest)."""

    name: str
    path: Path
    description: str
    runs: tuple[RunSpec, ...]

    @property
    def axes(self) -> tuple[str, ...]:
        """Every axis used by some group, in the registry's order."""
        used = {n for r in self.runs for n, _ in r.params}
        return tuple(n for n in AXES if n in used)


_RANGE = re.compile(r"^\s*(\d+)\s*\.\.\s*(\d+)\s*$")


def _axis_values(source: Path, key: str, name: str, raw: Any) -> list:
    if name not in AXES:
        raise InputError(source, key, f"unknown axis (choose from {', '.join(AXES)})")
    axis = AXES[name]
    if name == "seed" and isinstance(raw, str):
        m = _RANGE.match(raw)
        if not m:
            raise InputError(source, key, f"must be an integer, a list or a range \"first..last\", got {raw!r}")
        first, last = int(m.group(1)), int(m.group(2))
        if last < first:
            raise InputError(source, key, f"range {raw!r} is empty (last < first)")
        return list(range(first, last + 1))
    values = raw if isinstance(raw, list) else [raw]
    if not values:
        raise InputError(source, key, "must not be empty (the sweep would have no runs)")
    out = []
    for v in values:
        if axis.kind is float and isinstance(v, int) and not isinstance(v, bool):
            v = float(v)
        if not isinstance(v, axis.kind) or isinstance(v, bool):
            raise InputError(source, key, f"values must be {_KIND[axis.kind]}, got {v!r}")
        if axis.kind is float and not math.isfinite(v):
            raise InputError(source, key, f"values must be finite, got {v!r}")
        if not axis.valid(v):
            raise InputError(source, key, f"{axis.rule}, got {v!r}")
        if v in out:
            raise InputError(source, key, f"value {v!r} is listed twice")
        out.append(v)
    return out


_KIND = {int: "integers", float: "numbers", str: "strings"}
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


def _group(source: Path, prefix: str, table: Table, default_name: str | None) -> list[RunSpec]:
    name = table.get("name", str, default_name) if default_name is not None else table.get("name", str)
    if not _NAME.match(name):
        raise InputError(source, table.key("name"), f"must be letters, digits, '_', '.', '-', got {name!r}")
    scenario = table.file("scenario")
    try:
        base = load_scenario(scenario)
    except InputError as exc:
        raise InputError(source, table.key("scenario"), f"base scenario is invalid: {exc}") from None
    axes = table.table("axes", required=False)
    names = list(axes.data)
    values = [_axis_values(source, axes.key(n), n, axes.data[n]) for n in names]
    axes.seen.update(names)
    names_values = sorted(zip(names, values), key=lambda nv: list(AXES).index(nv[0]))
    names = [n for n, _ in names_values]
    for n, vals in names_values:  # values that need the base scenario to be judged
        if n == "uavs" and max(vals) > base.uav_count:
            raise InputError(source, axes.key(n), f"K = {max(vals)} but the base scenario lists "
                             f"{base.uav_count} states in uav.initial")
        if n == "h":
            for h in vals:
                if not whole_multiple(h, base.step_length):
                    raise InputError(source, axes.key(n), f"{h} must be a whole multiple of run.step_length "
                                     f"({base.step_length})")
    table.done()
    return [RunSpec(name, scenario, tuple(zip(names, combo)), base.planner.name)
            for combo in itertools.product(*[v for _, v in names_values])]


def load_sweep(path: str | Path) -> Sweep:
    """Read and validate a sweep file (each base scenario is loaded and validated too)."""
    path, data = read_toml(path, "sweep")
    top = Table(path, "", data)
    name = top.get("name", str)
    description = top.get("description", str, "")
    runs: list[RunSpec] = []
    if "group" in data:
        groups = top.get("group", list)
        if not groups:
            raise InputError(path, "group", "must list at least one group")
        for i, raw in enumerate(groups):
            runs += _group(path, f"group[{i}]", Table(path, f"group[{i}]", raw), None)
        for key in ("scenario", "axes"):
            if key in data:
                raise InputError(path, key, "give either [[group]] tables or a top-level scenario, not both")
    else:
        single = {k: v for k, v in data.items() if k in ("scenario", "axes")}
        runs += _group(path, "", Table(path, "", single), name)
        top.seen.update(single)
    top.done()
    keys = [r.key for r in runs]
    if len(set(keys)) != len(keys):
        dup = next(k for k in keys if keys.count(k) > 1)
        raise InputError(path, "group", f"run {dup!r} appears twice (two groups share a name?)")
    return Sweep(name, path.resolve(), description, tuple(runs))
