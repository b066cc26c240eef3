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

    def __init__(self, scenario: Scenario, terrain: Terrain, observers: Sequence[Observer],
                 outcome: RunOutcome, traffic: TrafficSession, scene: Scene) -> None:
        self.scenario, self.terrain, self.observers = scenario, terrain, observers
        self.outcome, self.shares, self.traffic = outcome, outcome.times, traffic
        self.information = InformationModel(scenario.information)
        self.predictor = RoutePredictor(scene.network, scenario.prediction)
        self.times, self.weights = scenario.planner.sample_times()
        self.lookahead_times = (scenario.team.lookahead_times(scenario.planner.h) if scenario.planner.name == "team"
                                else np.zeros(0))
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

    def predict(self, t: float) -> tuple[VehiclePrediction, ...]:
        """The known vehicles' route hypotheses at the objective's samples after ``t``."""
        with self.shares.timing("prediction"):
            return predict_known(self.predictor, self.information, t, np.concatenate([[0.0], self.times]))

    def observation(self, t: float, uavs: UavState, predictions: tuple[VehiclePrediction, ...]) -> Observation:
        """What a planner plans from; with the team layer's lookahead (``TeamSettings.lookahead`` > 0
        and the team planner) the known vehicles' hypotheses also at its samples."""
        if not len(self.lookahead_times):
            return Observation(t, uavs, predictions, self.times, self.weights)
        with self.shares.timing("prediction"):
            ahead = predict_known(self.predictor, self.information, t, np.concatenate([[0.0], self.lookahead_times]))
        return Observation(t, uavs, predictions, self.times, self.weights, ahead, self.lookahead_times)

    def record(self, index: int, t: float, uavs: UavState, control: Control, looked, plan: PlanResult | None,
               predictions: tuple[VehiclePrediction, ...]) -> None:
        """The sample's record to the observers (``looked``: what ``look`` returned)."""
        pairs, observed, known = looked
        snap = self.snapshot
        record = SampleRecord(index, t, uavs, control, snap.vehicles, pairs, observed, known,
                              qos(pairs.seen, pairs.distance, self.scenario.objective.c),
                              self.terrain.height(uavs.x, uavs.y), min_separation(uavs), plan, predictions,
                              snap.appeared, snap.left, snap.background)
        with self.shares.timing("observers"):
            for obs in self.observers:
                obs.sample(record)
        self.outcome.samples = index + 1

    def sample(self, index: int, uavs: UavState, control: Control) -> None:
        """A sample inside a period: look, tell the observers."""
        t = round(index * self.scenario.step_length, 9)
        self.record(index, t, uavs, control, self.look(t, uavs), None, ())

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


class Simulation:
    """One run, stepped one planner period at a time: the loop of ``run``, opened so that a
    caller (``run`` itself, a learning environment) supplies each period's plan::

        with Simulation(scenario, terrain, observers) as sim:
            while not sim.done:
                observation = sim.observe()      # a period starts: look, predict the known vehicles
                sim.fly(planner.plan(observation))  # its first input held over the period's SUMO steps

    ``fly`` also observes the last sample (t = duration) after the last period.  Leaving the
    ``with`` block closes SUMO and finishes the observers: status "finished" when every
    sample ran, "interrupted" on KeyboardInterrupt or when left before the end, "failed" on
    any other exception (re-raised).  ``stop``: checked before every sample; ``checked``:
    SUMO's preflight of the files already passed; ``scene``: the scenario's files as read for
    the run (read here when not given).
    """

    def __init__(self, scenario: Scenario, terrain: Terrain, observers: Sequence[Observer] = (),
                 progress: Callable[[float, int], None] | None = None, stop: StopRequest | None = None,
                 checked: bool = False, scene: Scene | None = None) -> None:
        self.scenario, self.terrain, self.observers = scenario, terrain, list(observers)
        self.progress, self.stop, self.checked, self.scene = progress, stop, checked, scene
        self.outcome = RunOutcome()
        self.total = int(round(scenario.duration / scenario.step_length))
        self.per_period = scenario.steps_per_period
        self.first = 0                             # the index of the period's first sample
        self.state = scenario.initial_state()      # the UAVs at the period's start
        self.control = _hover(self.state)
        self._looked = None
        self._traffic = None
        self._loop: _Loop | None = None

    @property
    def done(self) -> bool:
        return self.first >= self.total

    @property
    def time(self) -> float:
        """The current period's start [s]."""
        return round(self.first * self.scenario.step_length, 9)

    @property
    def vehicles(self) -> tuple[VehicleState, ...]:
        """The targets now (the SUMO snapshot of the current sample)."""
        return self._loop.snapshot.vehicles

    def __enter__(self) -> "Simulation":
        self._started = time.perf_counter()
        try:
            sc = self.scenario
            scene = self.scene if self.scene is not None else Scene.read(sc.sumo)
            rule = TargetRule(sc.targets, sc.sumo.routes, sc.seed, sc.path, scene.vehicles)
            self._traffic = TrafficSession(sc.sumo, sc.step_length, sc.seed, sc.depart_offset, rule, self.checked)
            self._loop = _Loop(sc, self.terrain, self.observers, self.outcome, self._traffic.__enter__(), scene)
        except BaseException as exc:
            self.__exit__(type(exc), exc, exc.__traceback__)
            raise
        return self

    def observe(self) -> Observation:
        """At a period's start: the constraint check, sight and information update of its first
        sample, and the known vehicles' predictions; what a planner plans from."""
        if self.stop is not None and self.stop.requested:
            raise KeyboardInterrupt
        t = self.time
        self._looked = self._loop.look(t, self.state)
        self._predictions = self._loop.predict(t)
        return self._loop.observation(t, self.state, self._predictions)

    def qos_now(self) -> tuple[list[str], np.ndarray]:
        """The ids of the targets at ``observe()``'s sample and their QoS Lc_ij (K, L) [1/m]
        there (what that sample's record will hold)."""
        pairs = self._looked[0]
        return [v.id for v in self.vehicles], qos(pairs.seen, pairs.distance, self.scenario.objective.c)

    def plan(self, planner: Planner) -> PlanResult:
        """``planner``'s plan from ``observe()`` (timed as the planner's share)."""
        observation = self.observe()
        with self.outcome.times.timing("planner"):
            return planner.plan(observation)

    def fly(self, plan: PlanResult) -> None:
        """The period from ``observe()``'s sample: its record (with ``plan``), then ``plan.first``
        held over the period's SUMO steps (fast clock); after the last period, the last sample."""
        loop, sc, dt = self._loop, self.scenario, self.scenario.step_length
        self.outcome.periods += 1
        self.control = plan.first
        loop.record(self.first, self.time, self.state, self.control, self._looked, plan, self._predictions)
        loop.advance()
        steps = min(self.per_period, self.total - self.first)
        for offset in range(1, steps):                                   # fast clock: SUMO steps
            if self.stop is not None and self.stop.requested:
                raise KeyboardInterrupt
            loop.sample(self.first + offset, step(self.state, self.control, offset * dt), self.control)
            loop.advance()
        if steps == self.per_period:
            self.state = step(self.state, self.control, sc.planner.h)
            if self.progress is not None:
                self.progress(round((self.first + steps) * dt, 9), len(loop.snapshot.vehicles))
        else:
            self.state = step(self.state, self.control, steps * dt)
        self.first += steps
        if self.done:                                                    # t = duration: observed only
            loop.sample(self.total, self.state, self.control)

    def __exit__(self, kind, exc, tb) -> None:
        outcome = self.outcome
        if kind is None:
            outcome.status = "finished" if self.done else "interrupted"
            outcome.error = "" if self.done else "left before the end"
        elif issubclass(kind, KeyboardInterrupt):
            outcome.status, outcome.error = "interrupted", "KeyboardInterrupt"
        else:
            outcome.status, outcome.error = "failed", f"{kind.__name__}: {exc}"
        try:
            if self._traffic is not None:
                self._traffic.__exit__(kind, exc, tb)
        finally:
            outcome.times.total = time.perf_counter() - self._started
            for obs in self.observers:
                obs.finish(outcome)


def run(scenario: Scenario, terrain: Terrain, planner: Planner, observers: Sequence[Observer] = (),
        progress: Callable[[float, int], None] | None = None, stop: StopRequest | None = None,
        checked: bool = False, scene: Scene | None = None) -> RunOutcome:
    """Run a scenario to its duration with ``planner`` (``Simulation``, one period at a time).
    SUMO is always closed; observers always finish; exceptions are re-raised."""
    with Simulation(scenario, terrain, observers, progress, stop, checked, scene) as sim:
        while not sim.done:
            sim.fly(sim.plan(planner))
    return sim.outcome


def _hover(state: UavState) -> Control:
    zeros = np.zeros(len(state.x))
    return Control(zeros, zeros.copy(), zeros.copy())
