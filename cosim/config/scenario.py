"""Scenario files: TOML (stdlib ``tomllib``) into frozen dataclasses, with validation.

Every error is an ``InputError`` whose message is one line naming the file, the
key and the rule, e.g. ``scenario.toml: uav.z_min: must be < uav.z_max (30.0)``.
The layout, with the paper's symbol for every parameter, is documented in the
README and in the committed ``networks/*/scenario.toml`` files.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..model.objective import AGGREGATIONS, ObjectiveWeights
from ..model.terrain import Terrain
from ..model.uav import FlightConstraints, QuantisationLevels, UavLimits, UavState, state_violations
from ..planners import MPC_MODES, PlannerNotFound, PlannerSettings, PlanningProblem, resolve
from ..planners.base import PULL_PATHS, REACH_MODELS, TeamSettings
from ..traffic.predict import SPEED_MODELS, WEIGHTINGS, PredictionSettings
from ..traffic.scene import Scene
from ..traffic.sumo_files import SumoFiles, read_sumocfg
from ..traffic.targets import TargetRule, TargetSettings
from .summary import Expectations, parse_expectations
from .toml import Table, at_least_one, non_negative, positive, read_toml, whole_multiple

INFORMATION = ("full", "observed")


@dataclass(frozen=True)
class InitialUav:
    """Initial state of one UAV: position [m] and heading [rad, counter-clockwise from east]."""

    x: float
    y: float
    z: float
    heading: float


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
    targets: TargetSettings = TargetSettings()
    team: TeamSettings = TeamSettings()

    @property
    def uav_count(self) -> int:
        return len(self.initial)

    @property
    def problem(self) -> PlanningProblem:
        """What the planner reads of this scenario."""
        return PlanningProblem(self.limits, self.constraints, self.cone_angle, self.objective, self.planner,
                               team=self.team)

    @property
    def steps_per_period(self) -> int:
        """SUMO steps per planner period h (h is a whole multiple of the step)."""
        return int(round(self.planner.h / self.step_length))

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


def check_planner_name(source, key: str, name: str) -> None:
    """``name`` names a built-in planner, an installed plugin or an importable ``module:Class``
    (``planners.registry``); else an ``InputError`` naming ``source`` and ``key``."""
    try:
        resolve(name)
    except PlannerNotFound as exc:
        raise InputError(source, key, str(exc)) from None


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
                                                   f"must be one of {', '.join(AGGREGATIONS)}"),
                               terminal=obj.get("terminal", float, 0.0, check=non_negative[0], rule=non_negative[1]),
                               age=obj.get("age", float, 0.0, check=non_negative[0], rule=non_negative[1]))
    obj.done()

    pred = top.table("prediction", required=False)
    prediction = PredictionSettings(
        speed_model=pred.get("speed_model", str, "constant", lambda v: v in SPEED_MODELS,
                             f"must be one of {', '.join(SPEED_MODELS)}"),
        weights=pred.get("weights", str, "uniform", lambda v: v in WEIGHTINGS,
                         f"must be one of {', '.join(WEIGHTINGS)}"),
        max_hypotheses=pred.get("max_hypotheses", int, 64, *at_least_one))
    pred.done()

    tg = top.table("targets", required=False)
    names = {}
    for key in ("ids", "types", "routes"):
        value = tg.get(key, list, [])
        if not all(isinstance(v, str) and v for v in value):
            raise InputError(path, f"targets.{key}", "must be a list of non-empty strings")
        names[key] = tuple(value)
    targets = TargetSettings(count=tg.get("count", int, 0, *non_negative),
                             depart_before=tg.get("depart_before", float, 0.0, *non_negative), **names)
    tg.done()
    TargetRule(targets, sumo.routes, seed, path)  # checks the ids and the count against the route files

    plan = top.table("planner")
    planner = PlannerSettings(
        name=plan.get("name", str, "mpc"),
        h=plan.get("h", float, check=positive[0], rule=positive[1]),
        N=plan.get("N", int, check=at_least_one[0], rule=at_least_one[1]),
        levels=QuantisationLevels(lv=plan.get("lv", int, 1, *at_least_one), lw=plan.get("lw", int, 1, *at_least_one),
                                  lu=plan.get("lu", int, 1, *at_least_one)),
        samples_per_step=plan.get("samples_per_step", int, 1, *at_least_one),
        max_expanded=plan.get("max_expanded", int, 0, *non_negative),
        mode=plan.get("mode", str, "bounded", lambda v: v in MPC_MODES, f"must be one of {', '.join(MPC_MODES)}"),
        budget=plan.get("budget", int, PlannerSettings.budget, *positive),
        beam=plan.get("beam", int, PlannerSettings.beam, *non_negative),
        deadline=plan.get("deadline", float, 0.0, *positive),
        max_sequences=plan.get("max_sequences", int, PlannerSettings.max_sequences, *non_negative),
        max_memory=plan.get("max_memory", float, PlannerSettings.max_memory, *positive))
    plan.done()
    check_planner_name(path, "planner.name", planner.name)
    b = (2 * planner.levels.lw + 1) * (planner.levels.lv + 1) * (2 * planner.levels.lu + 1)
    if planner.name in ("mpc", "mpc-nolos") and planner.mode == "exact" and planner.max_sequences \
            and b ** planner.N > planner.max_sequences:
        raise InputError(path, "planner.N", f"the exact search's tree would hold b^N = {b}^{planner.N} = "
                         f"{b ** planner.N:,} sequences per UAV, above planner.max_sequences = "
                         f"{planner.max_sequences:,}: lower planner.N or the levels, or use planner.mode = \"bounded\"")
    if weights.age > 0 and planner.name in ("mpc", "mpc-nolos") and planner.mode == "exact":
        raise InputError(path, "objective.age", "the age-of-information term needs planner.mode = \"bounded\" "
                         "(the exact search's bounds do not have it)")
    tm = top.table("team", required=False)
    team = TeamSettings(age_weight=tm.get("age_weight", float, TeamSettings.age_weight, *non_negative),
                        keep_bonus=tm.get("keep_bonus", float, TeamSettings.keep_bonus, *non_negative),
                        every=tm.get("every", int, TeamSettings.every, *at_least_one),
                        pull=tm.get("pull", float, TeamSettings.pull, *non_negative),
                        climb=tm.get("climb", float, TeamSettings.climb, *non_negative),
                        age=tm.get("age", float, TeamSettings.age, *non_negative),
                        lookahead=tm.get("lookahead", float, TeamSettings.lookahead, *non_negative),
                        terminal=tm.get("terminal", float, TeamSettings.terminal, *non_negative),
                        deadline=tm.get("deadline", float, TeamSettings.deadline, *non_negative),
                        overdue_weight=tm.get("overdue_weight", float, TeamSettings.overdue_weight,
                                              *non_negative),
                        pull_path=tm.get("pull_path", str, TeamSettings.pull_path, lambda v: v in PULL_PATHS,
                                         f"must be one of {', '.join(PULL_PATHS)}"),
                        reach_model=tm.get("reach_model", str, TeamSettings.reach_model,
                                           lambda v: v in REACH_MODELS, f"must be one of {', '.join(REACH_MODELS)}"))
    tm.done()
    top.seen.add("env")  # the learning environments' settings: read and checked by cosim.envs
    if not isinstance(data.get("env", {}), dict):
        raise InputError(path, "env", "must be a table")
    top.seen.add("expect")
    expect = parse_expectations(path, data.get("expect"))
    if not whole_multiple(duration, step_length):
        raise InputError(path, "run.duration", f"must be a whole multiple of run.step_length ({step_length})")
    if not whole_multiple(planner.h, step_length):
        raise InputError(path, "planner.h", f"must be a whole multiple of run.step_length ({step_length})")
    top.done()
    return Scenario(name=name, path=path.resolve(), sumo=sumo, terrain_path=terrain_path, duration=duration,
                    step_length=step_length, seed=seed, limits=limits, constraints=constraints,
                    cone_angle=cone_angle, initial=tuple(initial), objective=weights, planner=planner,
                    information=information, prediction=prediction, description=description, expect=expect,
                    depart_offset=depart_offset, initial_jitter=initial_jitter, targets=targets, team=team)


def check_against_terrain(scenario: Scenario, terrain: Terrain, scene: Scene | None = None) -> None:
    """The DEM covers the network, and the initial UAV states satisfy (2)-(4).  ``scene``: the
    scenario's files as read for the run (``traffic.scene.Scene``; read here when not given)."""
    scene = scene if scene is not None else Scene.read(scenario.sumo)
    xmin, ymin, xmax, ymax = scene.boundary
    txmin, tymin, txmax, tymax = terrain.bounds
    if xmin < txmin or ymin < tymin or xmax > txmax or ymax > tymax:
        raise InputError(scenario.path, "files.terrain",
                         f"DEM {scenario.terrain_path.name} covers x {txmin:.1f}..{txmax:.1f}, "
                         f"y {tymin:.1f}..{tymax:.1f} but the network spans x {xmin:.1f}..{xmax:.1f}, "
                         f"y {ymin:.1f}..{ymax:.1f}")
    check_roads_on_surface(scenario, terrain, scene)
    for v in state_violations(scenario.initial_state(), terrain, scenario.constraints):
        raise InputError(scenario.path, f"uav.initial[{v.uavs[0]}]", f"initial state breaks constraints: {v}")


#: the largest median distance [m] between the network's lane points and the DEM under them
#: (the committed networks: at most 0.01 m; SUMO's flat junctions on slopes add a few metres
#: at single points, which the median ignores)
OFF_SURFACE = 5.0


def check_roads_on_surface(scenario: Scenario, terrain: Terrain, scene: Scene) -> None:
    """The network lies on the DEM: SUMO's vehicle heights come from the lanes' z, so a
    network that was never draped (z = 0) or a DEM of another place would put every vehicle
    under or above the surface."""
    shapes = [s for s in scene.lanes if len(s)]
    if not shapes:
        return
    pts = np.vstack(shapes)
    ground = terrain.height(pts[:, 0], pts[:, 1])
    ok = np.isfinite(ground)
    if not ok.any():
        return
    offset = float(np.median(pts[ok, 2] - ground[ok]))
    if abs(offset) > OFF_SURFACE:
        where = "below" if offset < 0 else "above"
        raise InputError(scenario.path, "files.terrain",
                         f"the network's roads lie {abs(offset):.1f} m {where} the DEM {scenario.terrain_path.name} "
                         f"(median over its lane points; at most {OFF_SURFACE:g} m): drape the network over the DEM "
                         f"with `cosim import --net {scenario.sumo.net.name} --dem DEM --out DIR`")


# --------------------------------------------------------------------- committed scenarios
def examples_root() -> Path | None:
    """The folder holding the example scenarios (``networks/``) and their DEMs (``terrain/``):
    the wheel's copy inside the package (``cosim/_examples``, found through importlib.resources),
    else the repository's root of a checkout (an editable install); None when neither exists."""
    from importlib.resources import files

    packaged = Path(str(files("cosim") / "_examples"))
    for root in (packaged, Path(__file__).resolve().parents[2]):
        if (root / "networks" / "hills" / "scenario.toml").is_file():
            return root
    return None


def scenarios_dir() -> Path:
    """The ``networks/`` folder of the committed scenarios: the working directory's, else the
    installed examples' (``examples_root``); InputError when there is none."""
    here = Path.cwd() / "networks"
    if (here / "hills" / "scenario.toml").is_file():
        return here
    root = examples_root()
    if root is not None:
        return root / "networks"
    raise InputError("networks", None, "the example scenarios are not here and not installed: name a scenario "
                     "file, or reinstall cosim")


def default_scenario() -> Path:
    """``networks/hills/scenario.toml`` (``scenarios_dir``)."""
    return scenarios_dir() / "hills" / "scenario.toml"
