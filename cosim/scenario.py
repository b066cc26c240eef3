"""Scenario files: TOML (stdlib ``tomllib``) into frozen dataclasses, with validation.

Every error is an ``InputError`` whose message is one line naming the file, the
key and the rule, e.g. ``scenario.toml: uav.z_min: must be < uav.z_max (30.0)``.
The layout, with the paper's symbol for every parameter, is documented in the
README and in the committed ``networks/*/scenario.toml`` files.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .check import Expectations, parse_expectations
from .errors import InputError
from .objective import AGGREGATIONS
from .predict import SPEED_MODELS, WEIGHTINGS, PredictionSettings
from .terrain import Terrain
from .traffic import SumoFiles, read_sumocfg
from .uav import FlightConstraints, QuantisationLevels, UavLimits, UavState, state_violations

PLANNERS = ("mpc", "voronoi", "standoff", "nearest")
INFORMATION = ("full", "observed")


@dataclass(frozen=True)
class InitialUav:
    """Initial state of one UAV: position [m] and heading [rad, counter-clockwise from east]."""

    x: float
    y: float
    z: float
    heading: float


@dataclass(frozen=True)
class ObjectiveWeights:
    """Weights of objective (7): beta (pairwise QoS sum), gamma (energy), c (QoS of unseen = -c),
    and how a vehicle's route hypotheses are combined ("worst" or "mean")."""

    beta: float
    gamma: float
    c: float
    aggregation: str = "worst"


@dataclass(frozen=True)
class PlannerSettings:
    """Planner choice and the OS/MPC parameters: period h [s], horizon steps N, levels (8).

    ``max_expanded`` (0: no limit, the exact optimum) caps the MPC search's joint
    nodes; when it binds, the best sequence found is used and its optimality gap
    (the largest bound left unexplored minus its value) is reported.
    """

    name: str
    h: float
    N: int
    levels: QuantisationLevels
    samples_per_step: int = 1
    max_expanded: int = 0

    @property
    def horizon(self) -> float:
        """T = N h [s]."""
        return self.N * self.h

    def sample_times(self):
        """Objective sample times [s] after the plan time and their weights [s].

        ``samples_per_step`` equally spaced samples in each of the N steps, each at the
        end of its sub-interval, each weighing h / samples_per_step (the paper: one
        sample at the end of each step, weight h).
        """
        k = np.arange(1, self.N * self.samples_per_step + 1)
        step = self.h / self.samples_per_step
        return k * step, np.full(len(k), step)


@dataclass(frozen=True)
class Scenario:
    """A fully resolved, validated scenario."""

    name: str
    path: Path
    sumo: SumoFiles
    terrain_path: Path
    duration: float
    step_length: float
    seed: int
    limits: UavLimits
    constraints: FlightConstraints
    cone_angle: float
    initial: tuple[InitialUav, ...]
    objective: ObjectiveWeights
    planner: PlannerSettings
    information: str = "full"
    prediction: PredictionSettings = PredictionSettings()
    description: str = ""
    expect: Expectations = Expectations()
    depart_offset: float = 0.0
    initial_jitter: float = 0.0

    @property
    def uav_count(self) -> int:
        return len(self.initial)

    def initial_state(self) -> UavState:
        """The UAVs' state at t = 0: ``uav.initial``, each horizontal position moved by a
        seeded offset drawn uniformly from the disc of radius ``initial_jitter`` [m]
        (a pure function of the listed states, the jitter and ``seed``)."""
        x = np.array([u.x for u in self.initial])
        y = np.array([u.y for u in self.initial])
        if self.initial_jitter > 0:
            rng = np.random.default_rng([self.seed, 0x5EED])
            radius = self.initial_jitter * np.sqrt(rng.uniform(size=len(x)))
            angle = rng.uniform(0.0, 2.0 * np.pi, size=len(x))
            x, y = x + radius * np.cos(angle), y + radius * np.sin(angle)
        return UavState.of(x, y, [u.z for u in self.initial], [u.heading for u in self.initial])

    def with_uav_count(self, count: int) -> "Scenario":
        """The first ``count`` UAVs of ``uav.initial`` (K in a sweep)."""
        if not 1 <= count <= len(self.initial):
            raise ValueError(f"must be between 1 and the {len(self.initial)} states listed in uav.initial")
        return replace(self, initial=self.initial[:count])

    def with_planner(self, name: str) -> "Scenario":
        return replace(self, planner=replace(self.planner, name=name))


# --------------------------------------------------------------------- reading
_REQUIRED = object()


class Table:
    """Typed access to one TOML table that remembers which keys were read."""

    def __init__(self, source: Path, prefix: str, data: Any) -> None:
        if not isinstance(data, dict):
            raise InputError(source, prefix, "must be a table")
        self.source, self.prefix, self.data, self.seen = source, prefix, data, set()

    def key(self, name: str) -> str:
        return f"{self.prefix}.{name}" if self.prefix else name

    def get(self, name: str, kind: type, default: Any = _REQUIRED,
            check: Callable[[Any], bool] | None = None, rule: str = "") -> Any:
        self.seen.add(name)
        if name not in self.data:
            if default is _REQUIRED:
                raise InputError(self.source, self.key(name), "is required")
            return default
        value = self.data[name]
        if kind is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
            raise InputError(self.source, self.key(name),
                             f"must be {_KIND_NAMES[kind]}, got {type(value).__name__} {value!r}")
        if kind is float and not math.isfinite(value):
            raise InputError(self.source, self.key(name), "must be a finite number")
        if check is not None and not check(value):
            raise InputError(self.source, self.key(name), f"{rule}, got {value!r}")
        return value

    def table(self, name: str, required: bool = True) -> "Table":
        self.seen.add(name)
        if name not in self.data:
            if required:
                raise InputError(self.source, self.key(name), "table is required")
            return Table(self.source, self.key(name), {})
        return Table(self.source, self.key(name), self.data[name])

    def file(self, name: str) -> Path:
        path = (self.source.parent / self.get(name, str)).resolve()
        if not path.is_file():
            raise InputError(self.source, self.key(name), f"file {path} does not exist")
        return path

    def done(self) -> None:
        unknown = sorted(set(self.data) - self.seen)
        if unknown:
            raise InputError(self.source, self.key(unknown[0]), "unknown key")


_KIND_NAMES = {float: "a number", int: "an integer", str: "a string", list: "an array", dict: "a table"}
positive = (lambda v: v > 0, "must be > 0")
non_negative = (lambda v: v >= 0, "must be >= 0")
at_least_one = (lambda v: v >= 1, "must be >= 1")


def read_toml(path: str | Path, what: str) -> tuple[Path, dict]:
    """A TOML file's tables; one-line InputErrors for a missing, undecodable or invalid file
    (``what``: "scenario", "sweep", for the message)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(path, None, f"{what} file does not exist")
    try:
        return path, tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise InputError(path, None, f"not valid TOML ({exc})") from None
    except UnicodeDecodeError:
        raise InputError(path, None, "not a UTF-8 text file") from None


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file (everything but the checks against the DEM)."""
    path, data = read_toml(path, "scenario")
    top = Table(path, "", data)
    name = top.get("name", str)
    description = top.get("description", str, "")
    information = top.get("information", str, "full", lambda v: v in INFORMATION,
                          f"must be one of {', '.join(INFORMATION)}")

    files = top.table("files")
    sumocfg = files.file("sumocfg")
    terrain_path = files.file("terrain")
    files.done()
    sumo = read_sumocfg(sumocfg)

    run = top.table("run")
    duration = run.get("duration", float, check=positive[0], rule=positive[1])
    step_length = run.get("step_length", float, 0.1, *positive)
    seed = run.get("seed", int, 0, *non_negative)
    depart_offset = run.get("depart_offset", float, 0.0, *non_negative)
    initial_jitter = run.get("initial_jitter", float, 0.0, *non_negative)
    run.done()

    uav = top.table("uav")
    limits = UavLimits(v_max=uav.get("v_max", float, check=positive[0], rule=positive[1]),
                       omega_max=uav.get("omega_max", float, check=positive[0], rule=positive[1]),
                       u_max=uav.get("u_max", float, check=positive[0], rule=positive[1]))
    z_min = uav.get("z_min", float)
    z_max = uav.get("z_max", float)
    if not z_min < z_max:
        raise InputError(path, "uav.z_min", f"must be < uav.z_max ({z_max}), got {z_min}")
    constraints = FlightConstraints(
        z_min=z_min, z_max=z_max,
        safe_distance=uav.get("safe_distance", float, check=positive[0], rule=positive[1]),
        terrain_margin=uav.get("terrain_margin", float, check=positive[0], rule=positive[1]),
        tolerance=uav.get("constraint_tolerance", float, 0.05, *positive))
    cone_angle = uav.get("cone_angle", float, check=lambda a: 0 < a < math.pi, rule="must be in (0, pi)")
    count = uav.get("count", int, check=at_least_one[0], rule=at_least_one[1])
    raw_initial = uav.get("initial", list)
    if len(raw_initial) != count:
        raise InputError(path, "uav.initial", f"must list uav.count = {count} states, got {len(raw_initial)}")
    initial = []
    for i, item in enumerate(raw_initial):
        t = Table(path, f"uav.initial[{i}]", item)
        initial.append(InitialUav(t.get("x", float), t.get("y", float), t.get("z", float),
                                  t.get("heading", float, 0.0)))
        t.done()
    uav.done()

    obj = top.table("objective")
    weights = ObjectiveWeights(beta=obj.get("beta", float, check=non_negative[0], rule=non_negative[1]),
                               gamma=obj.get("gamma", float, check=non_negative[0], rule=non_negative[1]),
                               c=obj.get("c", float, check=positive[0], rule=positive[1]),
                               aggregation=obj.get("aggregation", str, "worst", lambda v: v in AGGREGATIONS,
                                                   f"must be one of {', '.join(AGGREGATIONS)}"))
    obj.done()

    pred = top.table("prediction", required=False)
    prediction = PredictionSettings(
        speed_model=pred.get("speed_model", str, "constant", lambda v: v in SPEED_MODELS,
                             f"must be one of {', '.join(SPEED_MODELS)}"),
        weights=pred.get("weights", str, "uniform", lambda v: v in WEIGHTINGS,
                         f"must be one of {', '.join(WEIGHTINGS)}"),
        max_hypotheses=pred.get("max_hypotheses", int, 64, *at_least_one))
    pred.done()

    plan = top.table("planner")
    planner = PlannerSettings(
        name=plan.get("name", str, "mpc", lambda v: v in PLANNERS, f"must be one of {', '.join(PLANNERS)}"),
        h=plan.get("h", float, check=positive[0], rule=positive[1]),
        N=plan.get("N", int, check=at_least_one[0], rule=at_least_one[1]),
        levels=QuantisationLevels(lv=plan.get("lv", int, 1, *at_least_one), lw=plan.get("lw", int, 1, *at_least_one),
                                  lu=plan.get("lu", int, 1, *at_least_one)),
        samples_per_step=plan.get("samples_per_step", int, 1, *at_least_one),
        max_expanded=plan.get("max_expanded", int, 0, *non_negative))
    plan.done()
    top.seen.add("expect")
    expect = parse_expectations(path, data.get("expect"))
    ratio = planner.h / step_length
    if abs(ratio - round(ratio)) > 1e-9:
        raise InputError(path, "planner.h", f"must be a whole multiple of run.step_length ({step_length})")
    top.done()
    return Scenario(name=name, path=path.resolve(), sumo=sumo, terrain_path=terrain_path, duration=duration,
                    step_length=step_length, seed=seed, limits=limits, constraints=constraints,
                    cone_angle=cone_angle, initial=tuple(initial), objective=weights, planner=planner,
                    information=information, prediction=prediction, description=description, expect=expect,
                    depart_offset=depart_offset, initial_jitter=initial_jitter)


def check_against_terrain(scenario: Scenario, terrain: Terrain) -> None:
    """The DEM covers the network, and the initial UAV states satisfy (2)-(4)."""
    from .roads import network_boundary

    xmin, ymin, xmax, ymax = network_boundary(scenario.sumo.net)
    txmin, tymin, txmax, tymax = terrain.bounds
    if xmin < txmin or ymin < tymin or xmax > txmax or ymax > tymax:
        raise InputError(scenario.path, "files.terrain",
                         f"DEM {scenario.terrain_path.name} covers x {txmin:.1f}..{txmax:.1f}, "
                         f"y {tymin:.1f}..{tymax:.1f} but the network spans x {xmin:.1f}..{xmax:.1f}, "
                         f"y {ymin:.1f}..{ymax:.1f}")
    for v in state_violations(scenario.initial_state(), terrain, scenario.constraints):
        raise InputError(scenario.path, f"uav.initial[{v.uavs[0]}]", f"initial state breaks constraints: {v}")
