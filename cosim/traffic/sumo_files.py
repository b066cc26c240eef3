"""SUMO's data as plain values: vehicle states, snapshots, the files a ``.sumocfg`` names.

XML only (the standard library); nothing here starts SUMO.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

from ..errors import InputError


@dataclass(frozen=True)
class VehicleState:
    """One vehicle at one instant.

    x, y, z [m] (front bumper, on the draped road), speed [m/s], heading [rad,
    counter-clockwise from east], edge / lane ids (internal junction lanes start
    with ':'), lane_position [m] along the lane, route (edge ids) and route_index
    (index of the current edge in it).
    """

    id: str
    x: float
    y: float
    z: float
    speed: float
    heading: float
    edge: str
    lane: str
    lane_position: float
    route: tuple[str, ...]
    route_index: int
    vclass: str


@dataclass(frozen=True)
class TrafficSnapshot:
    """Every vehicle in the network at ``time`` [s], sorted by id, and what changed."""

    time: float
    vehicles: tuple[VehicleState, ...]
    appeared: frozenset[str]
    left: frozenset[str]

    @property
    def by_id(self) -> Mapping[str, VehicleState]:
        return MappingProxyType({v.id: v for v in self.vehicles})


@dataclass(frozen=True)
class SumoFiles:
    """The files a ``.sumocfg`` points at (resolved paths)."""

    config: Path
    net: Path
    routes: tuple[Path, ...]
    additionals: tuple[Path, ...]


def read_sumocfg(config: Path) -> SumoFiles:
    """Resolve net, route and additional files of a SUMO configuration; check they exist."""
    config = Path(config)
    if not config.is_file():
        raise InputError(config, None, "SUMO configuration file does not exist")
    try:
        root = ET.parse(config).getroot()
    except ET.ParseError as exc:
        raise InputError(config, None, f"not valid XML ({exc})") from None

    def values(tag: str) -> list[Path]:
        elem = root.find(f"input/{tag}")
        if elem is None or not elem.get("value"):
            return []
        return [(config.parent / v.strip()).resolve() for v in elem.get("value").split(",") if v.strip()]

    nets = values("net-file")
    if len(nets) != 1:
        raise InputError(config, "input/net-file", "must name exactly one network file")
    files = SumoFiles(config.resolve(), nets[0], tuple(values("route-files")), tuple(values("additional-files")))
    for path in (files.net, *files.routes, *files.additionals):
        if not path.is_file():
            raise InputError(config, "input", f"file {path} does not exist")
        try:
            for _ in ET.iterparse(path):
                pass
        except ET.ParseError as exc:
            raise InputError(path, None, f"not well-formed XML ({exc})") from None
    return files
