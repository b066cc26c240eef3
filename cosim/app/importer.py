"""``cosim import``: a georeferenced SUMO network and a DEM (or flat ground) into a scenario directory.

    cosim import (--net NET.net.xml[.gz] | --osm FILE.osm[.gz|.pbf|.bz2]) (--dem DEM | --flat) --out DIR
                 [--routes FILE] [--vehicles N] [--seed S] [--uavs K] [--targets T] [--overwrite]

An OSM extract is first converted by netconvert with ``traffic.roads.OSM_OPTIONS``
(passenger roads, junctions joined, ramps, roundabouts and traffic lights guessed, UTM); a
``.osm.pbf`` or ``.osm.bz2`` one (netconvert reads neither) is written as OSM XML by pyosmium
first, in the temporary folder.

Writes into ``DIR`` (named after it): ``NAME.net.xml`` (the network draped over the DEM in
its own coordinates: z from the DEM at every node and shape point, see
``traffic.georef``), ``NAME.dem.tif`` (the DEM resampled in the network's frame, no CRS:
network coordinates; the georeference is written in the scenario's comments),
``NAME.rou.xml`` (the user's routes, or SUMO's randomTrips with the seed: ``vehicles``
departures, one every ``period`` seconds), ``NAME.sumocfg`` and a commented ``scenario.toml`` whose UAV states are
feasible (above the terrain plus the margin, separated, inside the altitude band) and
whose weights are scaled to the scene (the reasoning is in the file).  Everything is
written in a temporary directory beside ``DIR`` and moved into place at the end, so bad
input or a failure leaves nothing; an existing ``DIR`` is replaced only with
``overwrite``.
"""

from __future__ import annotations

import math
import shutil
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ..config.scenario import check_against_terrain, load_scenario
from ..errors import InputError
from ..model.dem import save_geotiff
from ..model.terrain import Terrain
from ..traffic import roads
from ..traffic.georef import dem_in_network_frame, read_location
from ..traffic.sumo_files import open_xml
from ..traffic.targets import defined_vehicles

SUMOCFG = """<configuration>
    <input>
        <net-file value="{name}.net.xml"/>
        <route-files value="{name}.rou.xml"/>
    </input>
</configuration>
"""


def _flat(net: Path, margin: float = 50.0, cell: float = 10.0) -> Terrain:
    xmin, ymin, xmax, ymax = read_location(net).conv_boundary
    nx = int(math.ceil((xmax - xmin + 2 * margin) / cell)) + 1
    ny = int(math.ceil((ymax - ymin + 2 * margin) / cell)) + 1
    return Terrain(np.zeros((ny, nx)), xmin - margin, ymin - margin, cell, cell, source="flat ground (cosim import)")


def _fast_lane_speed(net: Path) -> float:
    """The lane speed limit [m/s] that 90 % of the network's lane length is at or below
    (the largest one is often an unlimited motorway's placeholder)."""
    speeds, lengths = [0.0], [0.0]
    with open_xml(net) as f:
        for _, elem in ET.iterparse(f, events=("end",)):
            if elem.tag == "lane" and not (elem.get("id") or "").startswith(":"):
                speeds.append(float(elem.get("speed", 0.0)))
                lengths.append(float(elem.get("length", 0.0)))
    order = np.argsort(speeds)
    cumulative = np.cumsum(np.array(lengths)[order])
    at = int(np.searchsorted(cumulative, 0.9 * cumulative[-1])) if cumulative[-1] > 0 else len(order) - 1
    return float(np.array(speeds)[order][min(at, len(order) - 1)])


def _spread(points: np.ndarray, k: int, min_distance: float) -> np.ndarray:
    """k of the points, far apart (farthest-point sampling from the one nearest the centre)."""
    start = int(np.argmin(np.linalg.norm(points - points.mean(axis=0), axis=1)))
    chosen = [start]
    d = np.linalg.norm(points - points[start], axis=1)
    while len(chosen) < k:
        nxt = int(np.argmax(d))
        if d[nxt] < min_distance:
            raise InputError("--uavs", None, f"the network has too few junctions {min_distance:g} m apart for {k} UAVs")
        chosen.append(nxt)
        d = np.minimum(d, np.linalg.norm(points - points[nxt], axis=1))
    return points[chosen]


def scenario_text(name: str, terrain: Terrain, net: Path, georef: str, uavs: int, seed: int,
                  watched: int = 0, duration: float = 60.0) -> str:
    """A commented scenario for the imported network (see the module docstring); ``watched``:
    the number of vehicles to watch (the targets, or every vehicle): above ``uavs``, the team
    planner is the scenario's planner."""
    nodes = []
    with open_xml(net) as f:
        for _, elem in ET.iterparse(f, events=("end",)):
            if elem.tag == "junction" and elem.get("type") not in ("internal", None):
                nodes.append((float(elem.get("x")), float(elem.get("y"))))
    nodes = np.array(nodes)
    roads_z = terrain.height(nodes[:, 0], nodes[:, 1])
    v_road = _fast_lane_speed(net)
    v_max = float(min(30.0, max(5.0, 1.5 * v_road)))
    safe = 10.0
    margin = 2.0 if terrain.cell_size <= 10 else round(terrain.cell_size / 5.0, 1)
    z_min = float(np.floor(roads_z.min() + 10.0))
    z_max = float(np.ceil(roads_z.max() + 40.0))
    start = _spread(nodes, uavs, 2 * safe)
    ground = terrain.height(start[:, 0], start[:, 1])
    z0 = np.clip(ground + margin + 15.0, z_min, z_max)
    typical = 20.0                                   # [m]: a view from about 20 m above a road
    c = round(1.0 / (2 * safe), 4)
    gamma = round(0.01 * (1.0 / typical) / (v_max + 0.5 + 0.5), 7)  # full-speed step = 1 % of a 20 m view
    blocks = "".join(f"""
[[uav.initial]]
x = {x:.2f}
y = {y:.2f}
z = {z:.2f}
heading = 0.0
""" for (x, y), z in zip(start, z0))
    planner = PLANNER_TEAM.format(watched=watched, uavs=uavs) if watched > uavs else PLANNER_MPC
    return f'''# {name}: imported by `cosim import`. Georeference of the network: {georef}.
# Network coordinates (x east, y north, metres) are the projection's minus netOffset; the DEM
# {name}.dem.tif is in the same frame (no CRS in the file).
# Chosen by the import, and why (change any of them):
# - UAV speed v_max = max(5, 1.5 x {v_road:.1f} m/s), at most 30 m/s, so a UAV can catch up with
#   the traffic ({v_road:.1f} m/s: the speed limit of 90 % of the lane length); omega_max and
#   u_max the paper's;
# - altitude band: from 10 m above the lowest junction ({roads_z.min():.1f} m) to 40 m above the
#   highest ({roads_z.max():.1f} m), absolute heights as the paper's Zmin, Zmax;
# - terrain margin s_m = {margin:g} m (2 m, or a fifth of the DEM cell on DEMs coarser than 10 m);
# - UAVs start above junctions spread over the network (farthest-point sampling), {margin:g} + 15 m
#   above the ground, inside the band;
# - the objective's scale depends on distances: a seen vehicle is worth 1/d (0.05 at d = 20 m,
#   0.007 at 150 m), an unseen one -c. c = 1/(2 delta_s) = {c:g}, so being seen at any distance
#   beyond 2 delta_s beats being unseen by less than being seen close; gamma = {gamma:g}, so that
#   flying at full speed for one step costs about a hundredth of the QoS of a view from {typical:g} m
#   (the paper's 0.001 over vehicles 10-20 m away would make hovering optimal over a city where
#   vehicles are 150 m apart).
name = "{name}"
description = "imported: {uavs} UAVs over {net.name}"
information = "full"

[files]
sumocfg = "{name}.sumocfg"
terrain = "{name}.dem.tif"

[run]
duration = {duration!r}               # [s]
step_length = 0.1             # SUMO step [s]
seed = {seed}

[uav]
count = {uavs}                     # K
v_max = {v_max:g}                   # Delta1 [m/s]
omega_max = 0.5               # Delta2 [rad/s]
u_max = 0.5                   # Delta3 [m/s]
z_min = {z_min:g}                  # Zmin [m]
z_max = {z_max:g}                  # Zmax [m]
safe_distance = {safe:g}          # delta_s [m]
terrain_margin = {margin:g}          # s_m [m]
cone_angle = 1.5707963267948966  # alpha [rad] = pi/2
constraint_tolerance = 0.25   # [m]
{blocks}
[objective]
beta = 0.1                    # beta
gamma = {gamma:g}              # gamma
c = {c:g}                      # c
aggregation = "worst"
terminal = 1.0                # beyond the paper: values the plan's end state by the distance to the
                              # vehicles each UAV owns (their Voronoi cell), kappa c / (Delta1 L) per m;
                              # 1 estimates the coverage lost after the horizon (README); 0: the paper's (7)

{planner}
h = 1.0                       # h [s]
N = 4                         # N; the bounded mode (default) plans over T = 4 s in real time
'''


PLANNER_MPC = '[planner]\nname = "mpc"'

PLANNER_TEAM = '''[planner]
# {watched} vehicles to watch, {uavs} UAVs: more vehicles than UAVs, so some are out of every
# UAV's reach within the horizon.  The paper's MPC ("mpc") is myopic there (its worst-vehicle
# term is -c for every plan, nothing draws a UAV toward vehicles beyond the horizon's flight);
# "team" first assigns each UAV a vehicle by reach time and time unseen, then plans with the
# MPC toward it (docs/user-guide.md, "The team planners").
name = "team"'''

TARGETS = """
[targets]
count = {count}                     # surveillance targets, drawn with run.seed among the vehicles of the
                              # route files departing before depart_before; the others are
                              # background traffic (driven and recorded, not planned for)
depart_before = {before!r}           # [s]: a tenth of the run, so that the targets are there most of it
"""

#: the import's targets are drawn among the vehicles departing in this share of the run
TARGETS_DEPART_SHARE = 0.1


#: the OSM formats read through pyosmium into the OSM XML netconvert takes
PYOSMIUM_SUFFIXES = (".osm.pbf", ".pbf", ".osm.bz2")


def _check_options(net, out: Path, dem, flat: bool, routes, vehicles: int, seed: int, uavs: int, overwrite: bool,
                   osm, targets: int, period: float, duration: float) -> None:
    """Every option as the user typed it, before anything is written (one-line InputErrors)."""
    if (net is None) == (osm is None):
        raise InputError("--net", None, "give exactly one of --net NET.net.xml and --osm FILE.osm")
    if osm is not None and not Path(osm).is_file():
        raise InputError(osm, "--osm", "OSM file does not exist")
    if net is not None and not Path(net).is_file():
        raise InputError(net, "--net", "network file does not exist")
    if (dem is None) == (not flat):
        raise InputError("--dem", None, "give exactly one of --dem DEM and --flat")
    if dem is not None and not Path(dem).is_file():
        raise InputError(dem, "--dem", "DEM file does not exist")
    if routes is not None and not Path(routes).is_file():
        raise InputError(routes, "--routes", "route file does not exist")
    for option, value, least in (("--uavs", uavs, 1), ("--vehicles", vehicles, 1), ("--targets", targets, 0),
                                 ("--seed", seed, 0)):
        if value < least:
            raise InputError(option, None, f"must be >= {least}, got {value}")
    if not (math.isfinite(period) and period > 0):
        raise InputError("--period", None, f"must be a finite number > 0, got {period!r}")
    if not (math.isfinite(duration) and duration > 0 and round(duration * 10) == duration * 10):
        raise InputError("--duration", None, "must be a positive whole multiple of 0.1 s (the SUMO step)")
    if routes is None and targets > vehicles:
        raise InputError("--targets", None, f"must be at most --vehicles ({vehicles})")
    if out.exists() and not out.is_dir():
        raise InputError(out, "--out", "exists and is not a directory")
    if out.exists() and not overwrite:
        raise InputError(out, "--out", "exists (use --overwrite to replace it)")


def _existing_ancestor(path: Path) -> Path:
    """The nearest folder above ``path`` that exists (where the import works until it succeeds)."""
    here = path.absolute().parent
    while not here.is_dir():
        here = here.parent
    return here


def osm_xml(osm: Path, tmp: Path) -> Path:
    """``osm`` as OSM XML netconvert reads: as it is (.osm, .osm.gz), or written from a PBF or
    bzip2 file by pyosmium into ``tmp``."""
    if not str(osm).lower().endswith(PYOSMIUM_SUFFIXES):
        return osm
    import osmium

    xml = tmp / ".osm-extract.osm"
    try:
        with osmium.SimpleWriter(str(xml)) as writer:
            for obj in osmium.FileProcessor(str(osm)):
                writer.add(obj)
    except Exception as exc:  # pyosmium's reader: a RuntimeError naming what it could not read
        raise InputError(osm, "--osm", f"pyosmium could not read it: {' '.join(str(exc).split())}") from None
    return xml


def run_import(net: Path | None, out: Path, dem: Path | None = None, flat: bool = False, routes: Path | None = None,
               vehicles: int = 30, seed: int = 0, uavs: int = 3, overwrite: bool = False, osm: Path | None = None,
               targets: int = 0, period: float = 1.0, duration: float = 60.0) -> Path:
    """Build the scenario directory ``out`` (see the module docstring); returns the scenario file.
    ``targets`` > 0: that many surveillance targets drawn among the vehicles (``[targets]``)
    departing in the first tenth of ``duration`` [s], the scenario's ``run.duration``.  The
    options are checked first, as the user typed them; the work happens in a temporary folder
    beside the nearest existing folder above ``out``, and ``out``'s missing parents are made
    only when it succeeded.  A SUMO tool's failure is one line naming the tool and its first
    error line."""
    out = Path(out)
    _check_options(net, out, dem, flat, routes, vehicles, seed, uavs, overwrite, osm, targets, period, duration)
    name = out.name
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", dir=_existing_ancestor(out)))
    source, option = (osm, "--osm") if osm is not None else (net, "--net")
    try:
        try:
            if osm is not None:
                net = tmp / ".osm-converted.net.xml"
                roads.osm_to_net(osm_xml(Path(osm), tmp), net)
            net = Path(net)
            location = read_location(net)
            georef = (f"projParameter {location.proj!r}, netOffset {location.offset}" if location.georeferenced
                      else "none (local coordinates)")
            terrain = _flat(net) if flat else dem_in_network_frame(Path(dem), net, label=Path(source))
            save_geotiff(terrain, tmp / f"{name}.dem.tif")
            roads.drape_network(net, terrain, tmp / f"{name}.net.xml", max_spacing=max(terrain.cell_size, 2.0))
            if routes is not None:
                shutil.copyfile(routes, tmp / f"{name}.rou.xml")
            else:
                roads.run_sumo("randomTrips.py", ["-n", tmp / f"{name}.net.xml", "-r", tmp / f"{name}.rou.xml",
                                                  "-o", tmp / "trips.xml", "--seed", str(seed), "-b", "0",
                                                  "-e", repr((vehicles - 0.5) * period), "--period", repr(period),
                                                  "--validate"])
                for extra in ("trips.xml", f"{name}.rou.alt.xml"):
                    (tmp / extra).unlink(missing_ok=True)
        except roads.SumoToolError as exc:
            raise InputError(source, option, f"{exc.program} failed on it: {exc.first}") from None
        for written in (f"{name}.net.xml", f"{name}.rou.xml"):
            roads.strip_generated_comments(tmp / written)
        (tmp / f"{name}.sumocfg").write_text(SUMOCFG.format(name=name))
        departures = defined_vehicles([tmp / f"{name}.rou.xml"], with_departures=True)
        watched = targets or len(departures)
        text = scenario_text(name, terrain, tmp / f"{name}.net.xml", georef, uavs, seed, watched, duration)
        if targets:
            before = duration * TARGETS_DEPART_SHARE
            early = [i for i, depart in departures if depart < before]
            if targets > len(early):
                raise InputError("--targets", None, f"only {len(early)} vehicles depart in the first "
                                 f"{before:g} s, among which the targets are drawn: lower --targets "
                                 "or --period")
            text += TARGETS.format(count=targets, before=round(before, 6))
        (tmp / "scenario.toml").write_text(text)
        try:
            check_against_terrain(load_scenario(tmp / "scenario.toml"), terrain)
        except InputError as exc:  # the scenario the import wrote: say it in the user's terms
            raise InputError(source, option, f"the imported scenario fails its own check: {exc.rule}") from None
        for extra in (".osm-converted.net.xml", ".osm-extract.osm"):
            (tmp / extra).unlink(missing_ok=True)
        out.parent.mkdir(parents=True, exist_ok=True)  # only now: a failed import leaves no folder behind
        if out.exists():
            shutil.rmtree(out)
        tmp.rename(out)
        out.chmod(0o755)  # mkdtemp made it private
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out / "scenario.toml"

