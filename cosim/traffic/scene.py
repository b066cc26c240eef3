"""A run's road network and demand, read once from the scenario's SUMO files.

Every part of a run that needs the files takes them from one ``Scene``: the check of the
DEM against the network (its boundary, its lanes' shapes), the georeference in
``run.json`` (its ``<location>``), the route predictor (the lane graph), the target rule
and the recording (the vehicles the route files define).  SUMO itself (libsumo) still reads
the files it simulates.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError
from .georef import NetLocation
from .roads import read_network
from .sumo_files import SumoFiles
from .targets import defined_vehicles


@dataclass(frozen=True, eq=False)
class Scene:
    """The network (a sumolib ``Net`` with internal lanes), its ``location``, every lane's 3D
    shape [m] (normal and internal lanes, as (n, 3) arrays) and the vehicles the route files
    define, as (id, depart [s]) in file order."""

    files: SumoFiles
    network: Any = field(repr=False)
    location: NetLocation
    lanes: tuple[np.ndarray, ...] = field(repr=False)
    vehicles: tuple[tuple[str, float], ...] = field(repr=False)

    @classmethod
    def read(cls, files: SumoFiles) -> "Scene":
        """Read the network once (sumolib) and the route files once."""
        try:
            net = read_network(files.net)
        except Exception as exc:  # sumolib's own errors, on a well-formed file it cannot use
            raise InputError(files.net, None, f"sumolib cannot read this network: {exc}") from None
        attrs = getattr(net, "_location", {})
        if not attrs.get("convBoundary"):
            raise InputError(files.net, "location", "network file has no <location convBoundary=...>")
        lanes = tuple(np.array(lane.getShape3D(), dtype=float).reshape(-1, 3)
                      for edge in net.getEdges(withInternal=True) for lane in edge.getLanes())
        return cls(files, net, NetLocation.from_attributes(attrs), lanes,
                   tuple(defined_vehicles(files.routes, with_departures=True)))

    @property
    def boundary(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) [m] of the network (its ``convBoundary``)."""
        return self.location.conv_boundary
