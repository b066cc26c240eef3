"""Rebuild a committed scenario's terrain, road network and demand.

Usage (from the repository root):

    python networks/build.py hills       # terrain/hills.tif + networks/hills/*
    python networks/build.py jacksboro   # networks/jacksboro/* on terrain/jacksboro.tif
                                         # (run terrain/convert_jacksboro.py first)
    python networks/build.py hills40     # networks/hills40/hills40.rou.xml: 40 random trips on the
                                         # hills network (SUMO's randomTrips, seed 40)
    python networks/build.py braunschweig  # terrain/braunschweig.tif (a generated relief in EPSG:4326
                                         # at the place of SUMO's Braunschweig network), then
                                         # networks/braunschweig/ by `cosim import` (BRAUNSCHWEIG_IMPORT)
    python networks/build.py berlin      # networks/berlin/: a 1.5 km square of SUMO's Berlin OSM network
                                         # (tools/game/DRT) cut by netconvert, then `cosim import` (BERLIN_IMPORT)
    python networks/build.py wusterhausen  # networks/wusterhausen/: the same for SUMO's A10KW network
                                         # (tools/game/A10KW, near Koenigs Wusterhausen), held out
                                         # for choosing the team planner's settings

Both are deterministic (fixed seeds).  The scenario files (``scenario.toml``) are
written by hand and are not touched.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import cosim  # noqa: F401  (pins PROJ to rasterio's database)
from cosim.app.importer import run_import
from cosim.model.dem import (
    generate_canyons,
    generate_city,
    generate_hills,
    generate_relief_lonlat,
    load_dem,
    save_geotiff,
)
from cosim.traffic.georef import read_location
from cosim.traffic import roads

ROOT = Path(__file__).resolve().parent.parent

SUMOCFG = """<configuration>
    <input>
        <net-file value="{name}.net.xml"/>
        <route-files value="{name}.rou.xml"/>
    </input>
    <time>
        <step-length value="0.1"/>
    </time>
</configuration>
"""


#: The hills demand: two groups (the paper's "groups of ground vehicles"), each
#: departing together at t = 0 and splitting at the next junctions.
#: (vehicle id, route edges, departure position on the first edge [m])
HILLS_GROUPS = [
    ("a0", "A1B1 B1C1 C1C2", 72.0), ("a1", "A1B1 B1C1 C1C0", 64.0), ("a2", "A1B1 B1B2 B2C2", 56.0),
    ("b0", "B0B1 B1B2 B2A2", 60.0), ("b1", "B0B1 B1A1 A1A2", 52.0),
]


#: The jacksboro demand, in the same style: an eastbound group on row 2, a northbound one on column D.
JACKSBORO_GROUPS = [
    ("a0", "B2C2 C2D2 D2E2", 400.0), ("a1", "B2C2 C2C3 C3C4", 380.0), ("a2", "B2C2 C2C1 C1C0", 360.0),
    ("b0", "D0D1 D1D2 D2D3", 300.0), ("b1", "D0D1 D1E1 E1E2", 280.0),
]


def write_groups(out: Path, name: str, vehicles, speed: float, accel: float, decel: float, comment: str) -> None:
    """Hand-written routes, validated by duarouter (which also checks that they connect)."""
    lines = ["<routes>", f"    <!-- {comment} -->",
             f'    <vType id="car" vClass="passenger" maxSpeed="{speed}" accel="{accel}" decel="{decel}" '
             'sigma="0.5" length="4.5"/>']
    for vid, edges, pos in vehicles:
        lines.append(f'    <vehicle id="{vid}" type="car" depart="0" departPos="{pos}" departSpeed="max">'
                     f'<route edges="{edges}"/></vehicle>')
    lines.append("</routes>")
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "groups.rou.xml"
        raw.write_text("\n".join(lines) + "\n")
        roads.run_sumo("duarouter", ["--net-file", out / f"{name}.net.xml", "--route-files", raw,
                                     "--output-file", out / f"{name}.rou.xml", "--no-step-log", "true"])
    (out / f"{name}.sumocfg").write_text(SUMOCFG.format(name=name))
    for path in (out / f"{name}.net.xml", out / f"{name}.rou.xml"):
        roads.strip_generated_comments(path)
    (out / "vtypes.add.xml").unlink(missing_ok=True)
    (out / f"{name}.rou.alt.xml").unlink(missing_ok=True)


def build_hills() -> None:
    """3x3 grid of roads 120 m apart in valleys between Gaussian hills up to 45 m."""
    out = ROOT / "networks" / "hills"
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        flat = Path(tmp) / "flat.net.xml"
        roads.generate_grid(flat, nx=3, ny=3, spacing=120.0, speed=8.0)
        valleys = [shape[:, :2] for shape in roads.lane_shapes(flat)]
        terrain = generate_hills(seed=7, bounds=(-80.0, -80.0, 320.0, 320.0), cell=2.0, n_hills=60,
                                 hill_height=(18.0, 45.0), hill_radius=(16.0, 30.0), valleys=valleys,
                                 valley_floor=8.0, valley_slope=1.0)
        save_geotiff(terrain, ROOT / "terrain" / "hills.tif")
        roads.drape_network(flat, terrain, out / "hills.net.xml", max_spacing=2.0)
    write_groups(out, "hills", HILLS_GROUPS, speed=3.0, accel=0.8, decel=2.0,
                 comment="two groups of slow vehicles that split at the junctions; the paper's UAVs fly at most 5 m/s")
    print(f"built {out} and terrain/hills.tif")


def build_jacksboro() -> None:
    """5x5 grid of roads 650 m apart on the lowland south-east of the Jacksboro fault ridge."""
    out = ROOT / "networks" / "jacksboro"
    out.mkdir(parents=True, exist_ok=True)
    terrain = load_dem(ROOT / "terrain" / "jacksboro.tif")
    with tempfile.TemporaryDirectory() as tmp:
        flat = Path(tmp) / "flat.net.xml"
        roads.generate_grid(flat, nx=5, ny=5, spacing=650.0, speed=15.0)
        roads.drape_network(flat, terrain, out / "jacksboro.net.xml", max_spacing=10.0,
                            offset=(6400.0, -8400.0))
    write_groups(out, "jacksboro", JACKSBORO_GROUPS, speed=12.0, accel=2.0, decel=4.5,
                 comment="two groups of rural traffic at up to 12 m/s that split at junctions; UAVs fly at up to 25 m/s")
    print(f"built {out}")


def build_hills40() -> None:
    """40 vehicles on the hills network: SUMO's randomTrips (seed 40), one departure a second
    over the first 40 s, trips at least 200 m long (so at 3 m/s most drive the whole 60 s run)."""
    out = ROOT / "networks" / "hills40"
    out.mkdir(parents=True, exist_ok=True)
    net = ROOT / "networks" / "hills" / "hills.net.xml"
    with tempfile.TemporaryDirectory() as tmp:
        vtype = Path(tmp) / "car.add.xml"
        vtype.write_text('<additional>\n    <vType id="car" vClass="passenger" maxSpeed="3.0" accel="0.8" '
                         'decel="2.0" sigma="0.5" length="4.5"/>\n</additional>\n')
        roads.run_sumo("randomTrips.py", ["-n", net, "-r", out / "hills40.rou.xml", "-o", Path(tmp) / "trips.xml",
                                       "--seed", "40", "-b", "0", "-e", "40", "--period", "1",
                                       "--min-distance", "200", "--fringe-factor", "1",
                                       "--additional-file", vtype, "--random-departpos",
                                       "--trip-attributes", 'type="car" departSpeed="max"'])
    sumocfg = SUMOCFG.format(name="hills40").replace('"hills40.net.xml"', '"../hills/hills.net.xml"')
    (out / "hills40.sumocfg").write_text(sumocfg)
    roads.strip_generated_comments(out / "hills40.rou.xml")
    (out / "hills40.rou.alt.xml").unlink(missing_ok=True)
    print(f"built {out}")


def random_trips(net: Path, out: Path, name: str, seed: int, count: int, min_distance: float) -> None:
    """``count`` random trips on ``net`` (SUMO's randomTrips, ``seed``), one departure a second
    from t = 0, each at least ``min_distance`` [m], by slow cars (3 m/s, as on hills)."""
    with tempfile.TemporaryDirectory() as tmp:
        vtype = Path(tmp) / "car.add.xml"
        vtype.write_text('<additional>\n    <vType id="car" vClass="passenger" maxSpeed="3.0" accel="0.8" '
                         'decel="2.0" sigma="0.5" length="4.5"/>\n</additional>\n')
        roads.run_sumo("randomTrips.py", ["-n", net, "-r", out / f"{name}.rou.xml", "-o", Path(tmp) / "trips.xml",
                                          "--seed", str(seed), "-b", "0", "-e", str(count), "--period", "1",
                                          "--min-distance", str(min_distance), "--fringe-factor", "1",
                                          "--additional-file", vtype, "--random-departpos",
                                          "--trip-attributes", 'type="car" departSpeed="max"'])
    roads.strip_generated_comments(out / f"{name}.rou.xml")
    (out / f"{name}.rou.alt.xml").unlink(missing_ok=True)


def with_random_trips(out: Path, name: str, seed: int, count: int, min_distance: float) -> None:
    """The demand and the sumocfg of a network just built as ``out/name.net.xml`` (draped over
    ``terrain/name.tif``)."""
    roads.strip_generated_comments(out / f"{name}.net.xml")
    random_trips(out / f"{name}.net.xml", out, name, seed=seed, count=count, min_distance=min_distance)
    (out / f"{name}.sumocfg").write_text(SUMOCFG.format(name=name))
    print(f"built {out} and terrain/{name}.tif")


def build_canyon() -> None:
    """A random road network (netgenerate --rand, seed 14) in narrow canyons cut into a
    plateau 15-35 m high (mostly below Zmax - s_m = 28 m, so UAVs can cut across it, but
    not everywhere); the walls rise at slope 4 (76 degrees, steeper than the 45 degrees of
    a sight line at the edge of a pi/2 cone) from 5 m off each road's centreline, so a UAV
    above the plateau a few metres back from the rim cannot see the canyon floor, and a
    vehicle that turns round a spur is hidden from a UAV on the other side of it."""
    out = ROOT / "networks" / "canyon"
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        flat = Path(tmp) / "flat.net.xml"
        roads.run_sumo("netgenerate", ["--rand", "--seed", "14", "--rand.iterations", "8",
                                       "--rand.min-distance", "80", "--rand.max-distance", "130",
                                       "--rand.min-angle", "35", "--default.lanenumber", "1",
                                       "--default.speed", "8", "--no-turnarounds", "false",
                                       "--offset.disable-normalization", "--output-file", flat])
        valleys = [shape[:, :2] for shape in roads.lane_shapes(flat)]
        xmin, ymin, xmax, ymax = roads.network_boundary(flat)
        terrain = generate_canyons(seed=15, bounds=(xmin - 60.0, ymin - 60.0, xmax + 60.0, ymax + 60.0),
                                   valleys=valleys, cell=2.0, plateau=(15.0, 35.0), wavelength=120.0,
                                   valley_floor=5.0, wall_slope=4.0)
        save_geotiff(terrain, ROOT / "terrain" / "canyon.tif")
        roads.drape_network(flat, terrain, out / "canyon.net.xml", max_spacing=2.0)
    with_random_trips(out, "canyon", seed=14, count=12, min_distance=150.0)


def build_urban() -> None:
    """A 4x4 street grid 90 m apart on a digital surface model with buildings 10-40 m tall
    (terrain/urban.tif, generate_city seed 21, 2 m cells): streets 12 m wide between blocks
    of 2-4 x 2-4 buildings with 3 m alleys; the streets are draped on the ground, and the
    UAVs (Zmax = 30 m) fly above the lower roofs or along the streets."""
    out = ROOT / "networks" / "urban"
    out.mkdir(parents=True, exist_ok=True)
    spacing, n = 90.0, 4
    lines = [spacing * k for k in range(n)]
    terrain = generate_city(seed=21, bounds=(-60.0, -60.0, lines[-1] + 60.0, lines[-1] + 60.0), streets_x=lines,
                            streets_y=lines, cell=2.0, street_half_width=6.0)
    save_geotiff(terrain, ROOT / "terrain" / "urban.tif")
    with tempfile.TemporaryDirectory() as tmp:
        flat = Path(tmp) / "flat.net.xml"
        roads.generate_grid(flat, nx=n, ny=n, spacing=spacing, speed=8.0)
        roads.drape_network(flat, terrain, out / "urban.net.xml", max_spacing=2.0)
    with_random_trips(out, "urban", seed=21, count=12, min_distance=150.0)


#: the committed Braunschweig example: the equivalent command line is
#: cosim import --net $SUMO_HOME/tools/game/bs3d/bs.net.xml --dem terrain/braunschweig.tif
#:   --out networks/braunschweig --vehicles 400 --period 0.15 --targets 8 --uavs 4 --seed 0 --overwrite
BRAUNSCHWEIG_IMPORT = dict(vehicles=400, period=0.15, targets=8, uavs=4, seed=0)


def build_braunschweig() -> None:
    net = roads.sumo_home() / "tools" / "game" / "bs3d" / "bs.net.xml"
    lon0, lat0, lon1, lat1 = read_location(net).orig_boundary
    pad = 0.004  # [deg]: about 270 m east-west, 450 m north-south beyond the network
    relief = generate_relief_lonlat(seed=52, lon=(lon0 - pad, lon1 + pad), lat=(lat0 - pad, lat1 + pad))
    save_geotiff(relief, ROOT / "terrain" / "braunschweig.tif", crs="EPSG:4326")
    run_import(net, ROOT / "networks" / "braunschweig", dem=ROOT / "terrain" / "braunschweig.tif", overwrite=True,
               **BRAUNSCHWEIG_IMPORT)


#: the city-scale team scenario (issue 43), chosen before any run: 8 UAVs (the real-time target's
#: K), 24 targets (3 per UAV, more than the team can keep in view) among 400 vehicles departing
#: one every 0.3 s (all within the 120 s run: 376 background vehicles), flat ground (no DEM of
#: the place is at hand), randomTrips seed 0.  The equivalent command line, on BERLIN_CUT's output:
#: cosim import --net berlin.net.xml --flat --out networks/berlin --vehicles 400 --period 0.3
#:   --targets 24 --uavs 8 --duration 120 --seed 0 --overwrite
BERLIN_IMPORT = dict(vehicles=400, period=0.3, targets=24, uavs=8, seed=0, duration=120.0)
#: netconvert's cut: the 1.5 km square around the centre of SUMO's tools/game/DRT/osm.net.xml
#: (Berlin-Adlershof, OpenStreetMap), passenger roads, its largest connected part
BERLIN_CUT = ["--keep-edges.in-boundary", "564,917,2064,2417", "--keep-edges.by-vclass", "passenger",
              "--remove-edges.isolated", "--keep-edges.components", "1", "--no-warnings"]


#: appended to the imported scenario: regression gates for `cosim check`, set from the committed
#: run (team: (7) -93.64, mean seen 0.395, longest unseen 30.1 s, mean longest unseen per target
#: 22.9 s; Voronoi: (7) -96.30; the MPC with the terminal term: -93.58) with room for the solver's
#: ties, and the issue's revisit targets (60 s, 30 s) as the limits; not claims (docs/studies.md
#: has the 20-seed study)
BERLIN_EXPECT = """
[expect]
min_separation = ">= 10.0"
min_clearance = "> 2.0"
mean_seen_fraction = ">= 0.35"
longest_unseen = "<= 60"
longest_unseen_mean = "<= 30"
beats = ["voronoi"]             # on (7); the MPC with the terminal term is ahead on (7) (docs/studies.md)
"""


def build_berlin(out: Path = ROOT / "networks" / "berlin") -> None:
    source = roads.sumo_home() / "tools" / "game" / "DRT" / "osm.net.xml"
    with tempfile.TemporaryDirectory() as tmp:
        net = Path(tmp) / "berlin.net.xml"
        roads.run_sumo("netconvert", ["-s", source, *BERLIN_CUT, "-o", net])
        path = run_import(net, out, flat=True, overwrite=True, **BERLIN_IMPORT)
    path.write_text(path.read_text() + BERLIN_EXPECT)


#: a second city-scale scenario, for choosing the team planner's settings on a scenario outside its
#: comparison (sweeps/team_calibration.toml): SUMO's other Berlin-area OpenStreetMap network
#: (tools/game/A10KW: the A10 motorway and the town beside it), cut and imported exactly as
#: berlin is (the 1.5 km square around its centre, BERLIN_IMPORT's options)
WUSTERHAUSEN_CUT = ["--keep-edges.in-boundary", "824,837,2324,2337", *BERLIN_CUT[2:]]


def build_wusterhausen(out: Path = ROOT / "networks" / "wusterhausen") -> None:
    source = roads.sumo_home() / "tools" / "game" / "A10KW" / "osm.net.xml"
    with tempfile.TemporaryDirectory() as tmp:
        net = Path(tmp) / "wusterhausen.net.xml"
        roads.run_sumo("netconvert", ["-s", source, *WUSTERHAUSEN_CUT, "-o", net])
        run_import(net, out, flat=True, overwrite=True, **BERLIN_IMPORT)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    builders = {"hills": build_hills, "jacksboro": build_jacksboro, "hills40": build_hills40,
                "canyon": build_canyon, "urban": build_urban, "braunschweig": build_braunschweig,
                "berlin": build_berlin, "wusterhausen": build_wusterhausen}
    parser.add_argument("scenario", choices=list(builders))
    builders[parser.parse_args().scenario]()


if __name__ == "__main__":
    main()
