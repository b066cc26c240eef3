"""The co-simulation loop.

At every SUMO step (``step_length``): the UAVs' exact positions, the pairwise sight
(cone and line of sight) and the information update (which vehicles the team
knows).  Every planner period h: route prediction of the known vehicles ->
``planner.plan(observation)`` -> its first input is applied (MPC2) until the next
period.  Each step's ``SampleRecord`` goes to the observers (trace files,
recordings, metrics); observers never reach into the planner.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Protocol, Sequence

import numpy as np

from .information import InformationModel
from .planners import Observation, Planner, PlanResult
from .predict import RoutePredictor, VehiclePrediction
from .scenario import Scenario
from .terrain import Terrain
from .traffic import TrafficSession, TrafficSnapshot, VehicleState
from .uav import Control, UavState, state_violations, step
from .visibility import Sight, sight


class ConstraintViolation(RuntimeError):
    """The flown trajectory broke (2), (3) or (4): a planner bug, never silent."""


@dataclass(frozen=True, eq=False)
class SampleRecord:
    """Everything observed at one sample time [s] (every SUMO step).

    ``uavs`` and ``controls`` are arrays over UAVs; ``vehicles`` is the SUMO snapshot's
    tuple; ``sight`` is (UAVs x vehicles); ``observed`` (per vehicle) says whether some
    UAV saw it at this sample and ``known`` whether the planner knows it (always in the
    full information mode).  On samples where the planner ran (period starts) ``plan``
    and ``predictions`` are set, else None and ().
    """

    index: int
    time: float
    uavs: UavState
    controls: Control
    vehicles: tuple[VehicleState, ...]
    sight: Sight
    observed: np.ndarray
    known: np.ndarray
    plan: PlanResult | None = None
    predictions: tuple[VehiclePrediction, ...] = ()
    appeared: frozenset[str] = frozenset()
    left: frozenset[str] = frozenset()


@dataclass
class TimeShares:
    """Wall time [s] spent per part of the loop."""

    sumo: float = 0.0
    prediction: float = 0.0
    planner: float = 0.0
    visibility: float = 0.0
    observers: float = 0.0
    total: float = 0.0


@dataclass
class RunOutcome:
    samples: int = 0
    periods: int = 0
    status: str = "running"
    error: str = ""
    times: TimeShares = field(default_factory=TimeShares)


class Observer(Protocol):
    def sample(self, record: SampleRecord) -> None: ...

    def finish(self, outcome: RunOutcome) -> None: ...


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
                 shares: TimeShares) -> None:
        self.scenario, self.terrain, self.planner, self.observers, self.shares = \
            scenario, terrain, planner, observers, shares
        self.information = InformationModel(scenario.information)
        self.predictor = RoutePredictor(scenario.sumo.net, scenario.prediction)
        self.times, self.weights = scenario.planner.sample_times()

    def look(self, t: float, uavs: UavState, snapshot: TrafficSnapshot) -> tuple[Sight, np.ndarray, np.ndarray]:
        """Constraint check, sight of every pair, and the information update at one sample."""
        broken = state_violations(uavs, self.terrain, self.scenario.constraints)
        if broken:
            raise ConstraintViolation(f"t={t:.2f} s: {broken[0]}")
        tick = time.perf_counter()
        pairs = sight(uavs.position(), vehicle_positions(snapshot.vehicles), self.terrain,
                      self.scenario.cone_angle)
        self.shares.visibility += time.perf_counter() - tick
        observed = pairs.seen.any(axis=0)
        self.information.update(t, snapshot.vehicles, observed)
        known = np.array([self.information.is_known(v.id) for v in snapshot.vehicles], dtype=bool)
        return pairs, observed, known

    def plan(self, t: float, uavs: UavState) -> tuple[PlanResult, tuple[VehiclePrediction, ...]]:
        tick = time.perf_counter()
        predictions = predict_known(self.predictor, self.information, t, np.concatenate([[0.0], self.times]))
        self.shares.prediction += time.perf_counter() - tick
        tick = time.perf_counter()
        result = self.planner.plan(Observation(t, uavs, predictions, self.times, self.weights))
        self.shares.planner += time.perf_counter() - tick
        return result, predictions

    def emit(self, record: SampleRecord) -> None:
        tick = time.perf_counter()
        for obs in self.observers:
            obs.sample(record)
        self.shares.observers += time.perf_counter() - tick


def run(scenario: Scenario, terrain: Terrain, planner: Planner, observers: Sequence[Observer] = (),
        progress: Callable[[float, int], None] | None = None) -> RunOutcome:
    """Run a scenario to its duration.  SUMO is always closed; observers always finish."""
    outcome = RunOutcome()
    shares = outcome.times
    started = time.perf_counter()
    h, dt = scenario.planner.h, scenario.step_length
    steps_per_period = int(round(h / dt))
    total_steps = int(round(scenario.duration / dt))
    state = scenario.initial_state()
    loop = _Loop(scenario, terrain, planner, observers, shares)
    control = _hover(state)
    try:
        with TrafficSession(scenario.sumo, dt, scenario.seed, scenario.depart_offset) as traffic:
            snapshot = traffic.snapshot()
            period_start = state
            for index in range(total_steps + 1):
                t = round(index * dt, 9)
                offset = index % steps_per_period
                uavs = step(period_start, control, offset * dt) if offset else period_start
                pairs, observed, known = loop.look(t, uavs, snapshot)
                plan, predictions = None, ()
                if offset == 0 and index < total_steps:
                    plan, predictions = loop.plan(t, uavs)
                    control = plan.first
                    outcome.periods += 1
                loop.emit(SampleRecord(index, t, uavs, control, snapshot.vehicles, pairs, observed, known,
                                       plan, predictions, snapshot.appeared, snapshot.left))
                outcome.samples = index + 1
                if index == total_steps:
                    break
                tick = time.perf_counter()
                traffic.step()
                snapshot = traffic.snapshot()
                shares.sumo += time.perf_counter() - tick
                if (index + 1) % steps_per_period == 0:
                    period_start = step(period_start, control, h)
                    if progress is not None:
                        progress(round((index + 1) * dt, 9), len(snapshot.vehicles))
        outcome.status = "finished"
    except KeyboardInterrupt:
        outcome.status, outcome.error = "interrupted", "KeyboardInterrupt"
        raise
    except BaseException as exc:
        outcome.status, outcome.error = "failed", f"{type(exc).__name__}: {exc}"
        raise
    finally:
        shares.total = time.perf_counter() - started
        for obs in observers:
            obs.finish(outcome)
    return outcome


def _hover(state: UavState) -> Control:
    zeros = np.zeros(len(state.x))
    return Control(zeros, zeros.copy(), zeros.copy())
