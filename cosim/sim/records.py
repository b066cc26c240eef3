"""What the loop hands its observers: one ``SampleRecord`` per SUMO step, and the run's outcome.

Also the ``Observer`` protocol (trace files, metrics, recordings implement it) and
the loop's time shares.
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass, field
from typing import Iterator, Protocol

import numpy as np

from ..model.uav import Control, UavState
from ..model.visibility import Sight
from ..planners import PlanResult
from ..traffic.predict import VehiclePrediction
from ..traffic.sumo_files import VehicleState


class ConstraintViolation(RuntimeError):
    """The flown trajectory broke (2), (3) or (4): a planner bug, never silent."""


@dataclass(frozen=True, eq=False)
class SampleRecord:
    """Everything observed at one sample time [s] (every SUMO step).

    ``uavs`` and ``controls`` are arrays over UAVs; ``vehicles`` is the SUMO snapshot's
    tuple; ``sight`` is (UAVs x vehicles); ``observed`` (per vehicle) says whether some
    UAV saw it at this sample and ``known`` whether the planner knows it (always in the
    full information mode).  ``qos`` (UAVs x vehicles) is Lc_ij [1/m] (-c unseen),
    ``ground`` the terrain height under each UAV [m], ``separation`` the smallest
    pairwise UAV distance [m] (inf for one UAV).  On samples where the planner ran
    (period starts) ``plan`` and ``predictions`` are set, else None and ().  ``vehicles``
    are the surveillance targets only; ``background`` (n, 3) [m] where the background
    traffic is (the scenario's ``[targets]``; empty when every vehicle is a target).
    """

    index: int
    time: float
    uavs: UavState
    controls: Control
    vehicles: tuple[VehicleState, ...]
    sight: Sight
    observed: np.ndarray
    known: np.ndarray
    qos: np.ndarray
    ground: np.ndarray
    separation: float
    plan: PlanResult | None = None
    predictions: tuple[VehiclePrediction, ...] = ()
    appeared: frozenset[str] = frozenset()
    left: frozenset[str] = frozenset()
    background: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))

    @property
    def clearance(self) -> float:
        """The smallest height of a UAV above the terrain under it [m]."""
        return float(np.min(self.uavs.z - self.ground))


@dataclass
class TimeShares:
    """Wall time [s] spent per part of the loop."""

    sumo: float = 0.0
    prediction: float = 0.0
    planner: float = 0.0
    visibility: float = 0.0
    observers: float = 0.0
    total: float = 0.0

    @contextlib.contextmanager
    def timing(self, part: str) -> Iterator[None]:
        """Add the wall time of the ``with`` block to ``part`` [s]."""
        tick = time.perf_counter()
        try:
            yield
        finally:
            setattr(self, part, getattr(self, part) + time.perf_counter() - tick)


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
