"""The co-simulation loop: the fast clock (SUMO steps) nested inside the slow one (planner periods).

Every planner period h (slow clock): route prediction of the known vehicles ->
``planner.plan(observation)``; its first input is then held (MPC2) over the
period's SUMO steps (fast clock).  Only the scenario's targets (``traffic.targets``)
are predicted, seen and planned for; background traffic is only recorded.  At every
SUMO step (``step_length``): the UAVs' exact positions, the pairwise sight (cone and
line of sight), the information update (which vehicles the team knows), the
``SampleRecord`` to the observers
(trace files, recordings, metrics), then SUMO advances.  The last sample, at
t = duration, is observed but not planned from.  Observers never reach into the
planner.
"""

from __future__ import annotations

import time
from typing import Callable, Sequence

import numpy as np

from ..config.scenario import Scenario
from ..model.objective import qos
from ..model.terrain import Terrain
from ..model.uav import Control, UavState, min_separation, state_violations, step
from ..model.visibility import Sight, sight
from ..planners import Observation, Planner, PlanResult
from ..traffic.information import InformationModel
from ..traffic.predict import RoutePredictor, VehiclePrediction
from ..traffic.scene import Scene
from ..traffic.session import TrafficSession
from ..traffic.sumo_files import TrafficSnapshot, VehicleState
from ..traffic.targets import TargetRule
from .records import ConstraintViolation, Observer, RunOutcome, SampleRecord


def vehicle_positions(vehicles: Sequence[VehicleState]) -> np.ndarray:
    return np.array([[v.x, v.y, v.z] for v in vehicles], dtype=float).reshape(-1, 3)


def predict_known(predictor: RoutePredictor, information: InformationModel, now: float,
                  times: np.ndarray) -> tuple[VehiclePrediction, ...]:
    """Route hypotheses of every vehicle the planner knows, at ``times`` [s] after ``now``."""
    out = []
    for obs in information.known():
        v = obs.state
        out.append(predictor.predict(v.id, v.lane, v.lane_position, v.speed, v.vclass, times, obs.time,
                                     age=round(now - obs.time, 9), route=v.route))
    return tuple(out)


class _Loop:
    """One run's mutable bookkeeping (kept out of the pure parts)."""

    def __init__(self, scenario: Scenario, terrain: Terrain, planner: Planner, observers: Sequence[Observer],
                 outcome: RunOutcome, traffic: TrafficSession, scene: Scene) -> None:
        self.scenario, self.terrain, self.planner, self.observers = scenario, terrain, planner, observers
        self.outcome, self.shares, self.traffic = outcome, outcome.times, traffic
        self.information = InformationModel(scenario.information)
        self.predictor = RoutePredictor(scene.network, scenario.prediction)
        self.times, self.weights = scenario.planner.sample_times()
        self.snapshot: TrafficSnapshot = traffic.snapshot()

    def look(self, t: float, uavs: UavState) -> tuple[Sight, np.ndarray, np.ndarray]:
        """Constraint check, sight of every pair, and the information update at one sample."""
        broken = state_violations(uavs, self.terrain, self.scenario.constraints)
        if broken:
            raise ConstraintViolation(f"t={t:.2f} s: {broken[0]}")
        with self.shares.timing("visibility"):
            pairs = sight(uavs.position(), vehicle_positions(self.snapshot.vehicles), self.terrain,
                          self.scenario.cone_angle)
        observed = pairs.seen.any(axis=0)
        self.information.update(t, self.snapshot.vehicles, observed)
        known = np.array([self.information.is_known(v.id) for v in self.snapshot.vehicles], dtype=bool)
        return pairs, observed, known

    def plan(self, t: float, uavs: UavState) -> tuple[PlanResult, tuple[VehiclePrediction, ...]]:
        with self.shares.timing("prediction"):
            predictions = predict_known(self.predictor, self.information, t, np.concatenate([[0.0], self.times]))
        with self.shares.timing("planner"):
            result = self.planner.plan(Observation(t, uavs, predictions, self.times, self.weights))
        self.outcome.periods += 1
        return result, predictions

    def sample(self, index: int, uavs: UavState, control: Control, plan_here: bool) -> Control:
        """One sample: look, plan when a period starts here, tell the observers.  Returns
        the input held from here on (the new plan's first input, or ``control``)."""
        t = round(index * self.scenario.step_length, 9)
        pairs, observed, known = self.look(t, uavs)
        plan, predictions = None, ()
        if plan_here:
            plan, predictions = self.plan(t, uavs)
            control = plan.first
        snap = self.snapshot
        record = SampleRecord(index, t, uavs, control, snap.vehicles, pairs, observed, known,
                              qos(pairs.seen, pairs.distance, self.scenario.objective.c),
                              self.terrain.height(uavs.x, uavs.y), min_separation(uavs), plan, predictions,
                              snap.appeared, snap.left, snap.background)
        with self.shares.timing("observers"):
            for obs in self.observers:
                obs.sample(record)
        self.outcome.samples = index + 1
        return control

    def advance(self) -> None:
        """SUMO's next step."""
        with self.shares.timing("sumo"):
            self.traffic.step()
            self.snapshot = self.traffic.snapshot()


class StopRequest:
    """Set ``requested`` (from a signal handler) to stop a run at the next sample: the run
    then ends as if interrupted by Ctrl-C, with every sample before it whole."""

    def __init__(self) -> None:
        self.requested = False


def run(scenario: Scenario, terrain: Terrain, planner: Planner, observers: Sequence[Observer] = (),
        progress: Callable[[float, int], None] | None = None, stop: StopRequest | None = None,
        checked: bool = False, scene: Scene | None = None) -> RunOutcome:
    """Run a scenario to its duration.  SUMO is always closed; observers always finish.
    ``stop``: checked before every sample (KeyboardInterrupt when requested); ``checked``:
    SUMO's preflight of the files already passed (``traffic.session.check_files``);
    ``scene``: the scenario's files as read for the run (``traffic.scene.Scene``; read here
    when not given)."""
    outcome = RunOutcome()
    started = time.perf_counter()
    h, dt = scenario.planner.h, scenario.step_length
    per_period = scenario.steps_per_period
    total = int(round(scenario.duration / dt))
    period_start = scenario.initial_state()
    control = _hover(period_start)
    try:
        scene = scene if scene is not None else Scene.read(scenario.sumo)
        rule = TargetRule(scenario.targets, scenario.sumo.routes, scenario.seed, scenario.path, scene.vehicles)
        with TrafficSession(scenario.sumo, dt, scenario.seed, scenario.depart_offset, rule, checked) as traffic:
            loop = _Loop(scenario, terrain, planner, observers, outcome, traffic, scene)
            for first in range(0, total, per_period):                    # slow clock: planner periods
                steps = min(per_period, total - first)
                for offset in range(steps):                              # fast clock: SUMO steps
                    if stop is not None and stop.requested:
                        raise KeyboardInterrupt
                    uavs = step(period_start, control, offset * dt) if offset else period_start
                    control = loop.sample(first + offset, uavs, control, plan_here=offset == 0)
                    loop.advance()
                if steps == per_period:
                    period_start = step(period_start, control, h)
                    if progress is not None:
                        progress(round((first + steps) * dt, 9), len(loop.snapshot.vehicles))
            offset = total % per_period                                  # t = duration: observed only
            loop.sample(total, step(period_start, control, offset * dt) if offset else period_start, control,
                        plan_here=False)
        outcome.status = "finished"
    except KeyboardInterrupt:
        outcome.status, outcome.error = "interrupted", "KeyboardInterrupt"
        raise
    except BaseException as exc:
        outcome.status, outcome.error = "failed", f"{type(exc).__name__}: {exc}"
        raise
    finally:
        outcome.times.total = time.perf_counter() - started
        for obs in observers:
            obs.finish(outcome)
    return outcome


def _hover(state: UavState) -> Control:
    zeros = np.zeros(len(state.x))
    return Control(zeros, zeros.copy(), zeros.copy())
