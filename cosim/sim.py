"""The co-simulation loop.

Every planner period h:  traffic snapshot -> ``planner.plan(observation)`` -> the
first input is applied (MPC2) -> UAVs integrated exactly to the next period, while
SUMO advances in steps of ``step_length``.  At every SUMO step a ``SampleRecord``
(UAV states and inputs, vehicle states, pairwise sight) goes to the observers
(trace files, recordings, metrics); observers never reach into the planner.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable, Protocol, Sequence

import numpy as np

from .planners import Observation, Planner, PlanResult, VehicleEstimate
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
    tuple; ``sight`` is (UAVs x vehicles); ``plan`` is set on samples where the
    planner ran (period starts), else None.
    """

    index: int
    time: float
    uavs: UavState
    controls: Control
    vehicles: tuple[VehicleState, ...]
    sight: Sight
    plan: PlanResult | None
    appeared: frozenset[str] = frozenset()
    left: frozenset[str] = frozenset()


@dataclass
class TimeShares:
    """Wall time [s] spent per part of the loop."""

    sumo: float = 0.0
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


def observe(snapshot: TrafficSnapshot) -> tuple[VehicleEstimate, ...]:
    """Full information: the planner gets every vehicle's true state."""
    return tuple(VehicleEstimate(v.id, v.x, v.y, v.z, v.speed, v.heading, v.edge, v.lane, v.lane_position)
                 for v in snapshot.vehicles)


def vehicle_positions(vehicles: Sequence[VehicleState]) -> np.ndarray:
    return np.array([[v.x, v.y, v.z] for v in vehicles], dtype=float).reshape(-1, 3)


def run(scenario: Scenario, terrain: Terrain, planner: Planner, observers: Sequence[Observer] = (),
        progress: Callable[[float, int], None] | None = None) -> RunOutcome:
    """Run a scenario to its duration.  SUMO is always closed; observers always finish."""
    outcome = RunOutcome()
    shares = outcome.times
    started = time.perf_counter()
    h = scenario.planner.h
    dt = scenario.step_length
    steps_per_period = int(round(h / dt))
    periods = int(np.ceil(scenario.duration / h - 1e-9))
    total_steps = int(round(scenario.duration / dt))
    state = scenario.initial_state()
    try:
        with TrafficSession(scenario.sumo, dt, scenario.seed) as traffic:
            snapshot = traffic.snapshot()
            index = 0
            for period in range(periods):
                t0 = period * h
                tick = time.perf_counter()
                plan = planner.plan(Observation(t0, state, observe(snapshot)))
                shares.planner += time.perf_counter() - tick
                control = plan.first
                for s in range(steps_per_period):
                    if index > total_steps:
                        break
                    now = step(state, control, s * dt)
                    _emit(index, t0 + s * dt, now, control, snapshot, plan if s == 0 else None,
                          scenario, terrain, observers, shares)
                    index += 1
                    if index > total_steps:
                        break
                    tick = time.perf_counter()
                    traffic.step()
                    snapshot = traffic.snapshot()
                    shares.sumo += time.perf_counter() - tick
                state = step(state, control, h)
                outcome.periods = period + 1
                if progress is not None:
                    progress((period + 1) * h, len(snapshot.vehicles))
            if index <= total_steps:  # the final sample at t = duration
                _emit(index, total_steps * dt, state, _hover(state), snapshot, None, scenario, terrain,
                      observers, shares)
                index += 1
            outcome.samples = index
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


def _emit(index: int, t: float, uavs: UavState, control: Control, snapshot: TrafficSnapshot,
          plan: PlanResult | None, scenario: Scenario, terrain: Terrain, observers: Sequence[Observer],
          shares: TimeShares) -> None:
    broken = state_violations(uavs, terrain, scenario.constraints)
    if broken:
        raise ConstraintViolation(f"t={t:.2f} s: {broken[0]}")
    tick = time.perf_counter()
    pairs = sight(uavs.position(), vehicle_positions(snapshot.vehicles), terrain, scenario.cone_angle)
    shares.visibility += time.perf_counter() - tick
    record = SampleRecord(index, round(t, 9), uavs, control, snapshot.vehicles, pairs, plan,
                          snapshot.appeared, snapshot.left)
    tick = time.perf_counter()
    for obs in observers:
        obs.sample(record)
    shares.observers += time.perf_counter() - tick
