"""What the UAV team knows of the vehicles: the information model of the scenario.

``full``: the planner gets every vehicle's true state every period.
``observed`` (the paper's statement): a vehicle's state reaches the planner only at
samples where at least one UAV sees it (cone and line of sight); an unseen vehicle
is predicted from its last observed state, its hypotheses fanning out over the
time since it was seen; a vehicle never seen is unknown.  A vehicle that leaves
the SUMO network is forgotten (a simplification: the network's exits are taken to
be observable).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .sumo_files import VehicleState


@dataclass(frozen=True)
class LastObservation:
    """The latest known state of a vehicle and when [s] it was taken."""

    time: float
    state: VehicleState


class InformationModel:
    """Tracks the last observation of every vehicle."""

    def __init__(self, mode: str) -> None:
        if mode not in ("full", "observed"):
            raise ValueError(f"unknown information mode {mode!r}")
        self.mode = mode
        self._last: dict[str, LastObservation] = {}

    def update(self, time: float, vehicles: Sequence[VehicleState], seen: np.ndarray) -> None:
        """Take in one sample: vehicle states and which of them some UAV sees."""
        present = {v.id for v in vehicles}
        for vid in [v for v in self._last if v not in present]:
            del self._last[vid]
        for vehicle, is_seen in zip(vehicles, np.asarray(seen, dtype=bool)):
            if self.mode == "full" or is_seen:
                self._last[vehicle.id] = LastObservation(time, vehicle)

    def known(self) -> list[LastObservation]:
        """Last observations of the vehicles the planner knows, sorted by vehicle id."""
        return [self._last[k] for k in sorted(self._last)]

    def is_known(self, vehicle_id: str) -> bool:
        return vehicle_id in self._last
