"""SUMO's data as plain values: vehicle states, snapshots, the files a ``.sumocfg`` names.

XML only (the standard library); nothing here starts SUMO.  Files may be gzipped
(``.net.xml.gz``, as SUMO reads them), and a configuration may carry a ``<gui_only>``
section (as SUMO's shipped examples do): ``run_config`` gives SUMO a copy without it.
"""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

import numpy as np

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


@dataclass(frozen=True, eq=False)
class TrafficSnapshot:
    """Every target vehicle in the network at ``time`` [s], sorted by id, and what changed;
    ``background`` (n, 3) [m]: where the other vehicles (background traffic) are."""

    time: float
    vehicles: tuple[VehicleState, ...]
    appeared: frozenset[str]
    left: frozenset[str]
    background: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))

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
    gui_only: bool = False  # the configuration has a <gui_only> section (which libsumo refuses)


def open_xml(path: Path):
    """A SUMO XML file opened for reading as bytes, gunzipped when its name ends in ``.gz``."""
    path = Path(path)
    return gzip.open(path, "rb") if path.suffix == ".gz" else open(path, "rb")


def run_config(files: SumoFiles, folder: Path) -> Path:
    """The configuration to hand SUMO: ``files.config`` itself, or, when it has a ``<gui_only>``
    section, a copy in ``folder`` without it and with every file name made absolute."""
    if not files.gui_only:
        return files.config
    root = ET.parse(files.config).getroot()
    for gui in root.findall("gui_only"):
        root.remove(gui)
    for elem in root.find("input") or []:
        if elem.get("value") and (elem.tag.endswith("-files") or elem.tag.endswith("-file")):
            elem.set("value", ",".join(str((files.config.parent / v.strip()).resolve())
                                       for v in elem.get("value", "").split(",") if v.strip()))
    out = Path(folder) / files.config.name
    ET.ElementTree(root).write(out, encoding="utf-8", xml_declaration=True)
    return out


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
    files = SumoFiles(config.resolve(), nets[0], tuple(values("route-files")), tuple(values("additional-files")),
                      gui_only=root.find("gui_only") is not None)
    for path in (files.net, *files.routes, *files.additionals):
        if not path.is_file():
            raise InputError(config, "input", f"file {path} does not exist")
        try:
            with open_xml(path) as f:
                for _ in ET.iterparse(f):
                    pass
        except (ET.ParseError, OSError, EOFError) as exc:
            raise InputError(path, None, f"not well-formed XML ({exc})") from None
    return files
