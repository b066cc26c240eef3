"""Surveillance targets among background traffic: which of SUMO's vehicles the UAVs watch.

A scenario's ``[targets]`` table names them: ``count`` vehicles drawn with the run's seed
among the vehicles the route files define (``<vehicle>``, ``<trip>``, and the ``number``
vehicles of each ``<flow>``, named ``FLOW.k`` as SUMO names them, departing from its
``begin``) that depart before ``depart_before`` [s] (0: any), explicit ``ids``,
vehicle ``types`` or ``routes`` (a vehicle is a target when any of these picks it).
Without the table every vehicle is a target, as in the paper.  Everything else is
background traffic: SUMO drives it, the recording shows it dimmed, and prediction,
the information model, visibility, the planners and the metrics never see it (the
session reads only its position).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError
from .sumo_files import open_xml


@dataclass(frozen=True)
class TargetSettings:
    """``count``: targets drawn with the seed (0: none drawn) among the vehicles departing
    before ``depart_before`` [s] (0: all); ``ids``, ``types``, ``routes``: vehicles picked by
    id, by vehicle type, by route id.  All empty: every vehicle."""

    count: int = 0
    depart_before: float = 0.0
    ids: tuple[str, ...] = ()
    types: tuple[str, ...] = ()
    routes: tuple[str, ...] = ()

    @property
    def everyone(self) -> bool:
        return not (self.count or self.ids or self.types or self.routes)


def _seconds(text: str | None) -> float:
    """A departure time [s] (SUMO also accepts words such as "triggered": then 0)."""
    try:
        return float(text) if text is not None else 0.0
    except ValueError:
        return 0.0


def defined_vehicles(route_files, with_departures: bool = False) -> list:
    """The ids of the vehicles the route files define, in file order (with their departure
    times [s] as (id, depart) pairs if ``with_departures``)."""
    ids = []
    for path in route_files:
        try:
            with open_xml(path) as f:
                for _, elem in ET.iterparse(f, events=("end",)):
                    if elem.tag in ("vehicle", "trip") and elem.get("id") is not None:
                        ids.append((elem.get("id"), _seconds(elem.get("depart"))))
                    elif elem.tag == "flow" and elem.get("id") is not None and elem.get("number") is not None:
                        begin = _seconds(elem.get("begin"))
                        ids.extend((f"{elem.get('id')}.{k}", begin) for k in range(int(float(elem.get("number")))))
                    if elem.tag in ("vehicle", "trip", "flow"):
                        elem.clear()
        except (ET.ParseError, OSError, ValueError) as exc:
            raise InputError(path, None, f"cannot read the vehicles of this route file: {exc}") from None
    return ids if with_departures else [i for i, _ in ids]


class TargetRule:
    """Decides, once per vehicle, whether it is a target (see the module docstring)."""

    def __init__(self, settings: TargetSettings, route_files, seed: int, source: Path | str = "scenario",
                 defined: list | tuple | None = None) -> None:
        """``defined``: the route files' vehicles as (id, depart) pairs when already read
        (``scene.Scene.vehicles``); else they are read from ``route_files``."""
        self.settings = settings
        self.drawn: frozenset[str] = frozenset()
        if settings.everyone:
            return
        if defined is None:
            defined = defined_vehicles(route_files, with_departures=True)
        known = {i for i, _ in defined}
        missing = [i for i in settings.ids if i not in known]
        if missing:
            raise InputError(source, "targets.ids", f"vehicle {missing[0]!r} is not defined in the route files")
        if settings.count:
            before = settings.depart_before
            pool = sorted({i for i, depart in defined if before <= 0 or depart < before})
            if settings.count > len(pool):
                where = f" departing before {before:g} s" if before > 0 else ""
                raise InputError(source, "targets.count",
                                 f"must be at most the {len(pool)} vehicles the route files define{where}")
            rng = np.random.default_rng([int(seed), 0x7A9E75])  # its own stream: SUMO's RNG is untouched
            self.drawn = frozenset(pool[k] for k in rng.choice(len(pool), settings.count, replace=False))
        self._ids = frozenset(settings.ids) | self.drawn
        self._types, self._routes = frozenset(settings.types), frozenset(settings.routes)

    def __call__(self, vehicle_id: str, type_id, route_id) -> bool:
        """Whether the vehicle is a target; ``type_id()`` and ``route_id()`` are asked only when
        the rule names types or routes."""
        if self.settings.everyone or vehicle_id in self._ids:
            return True
        return bool((self._types and type_id() in self._types) or (self._routes and route_id() in self._routes))
