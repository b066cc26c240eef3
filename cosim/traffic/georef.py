"""Where a SUMO network is on Earth, and a DEM in any CRS sampled in the network's own frame.

A SUMO network records its georeference in ``<location netOffset=... projParameter=...
convBoundary=... origBoundary=...>``: a network point (x, y) is the projected point
(x - offset_x, y - offset_y) of ``projParameter`` (SUMO's OSM imports: UTM).  A DEM
in any CRS GDAL reads is put into that frame point by point: every node of a regular
grid over the network (in network coordinates) is taken to the DEM's CRS (rasterio's
PROJ), and the DEM is interpolated bilinearly there, so a network point gets the height
of the DEM at the same place on Earth, whatever the DEM's CRS (a geographic DEM, a UTM
one, one in the network's projection).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..model.dem import load_dem
from ..model.terrain import Terrain
from .sumo_files import open_xml


@dataclass(frozen=True)
class NetLocation:
    """A network's ``<location>``: offset [m], projection (PROJ string, "" if none or "!"),
    its boundary in network coordinates and in the original (projection's input) ones."""

    offset: tuple[float, float]
    proj: str
    conv_boundary: tuple[float, float, float, float]
    orig_boundary: tuple[float, float, float, float]

    @property
    def georeferenced(self) -> bool:
        return bool(self.proj) and self.proj != "!"

    @classmethod
    def from_attributes(cls, attrs) -> "NetLocation":
        """From the ``<location>`` element's attributes (a mapping of strings)."""
        def four(key):
            return tuple(float(v) for v in (attrs.get(key) or "0,0,0,0").split(","))

        offset = tuple(float(v) for v in (attrs.get("netOffset") or "0,0").split(","))
        return cls(offset, (attrs.get("projParameter") or "").strip(), four("convBoundary"), four("origBoundary"))

    def to_projected(self, x, y):
        """Network coordinates [m] to the projection's coordinates [m]."""
        return np.asarray(x, dtype=float) - self.offset[0], np.asarray(y, dtype=float) - self.offset[1]


def read_location(net: Path) -> NetLocation:
    """The ``<location>`` element of a ``.net.xml[.gz]``."""
    with open_xml(net) as f:
        for _, elem in ET.iterparse(f, events=("start",)):
            if elem.tag == "location":
                return NetLocation.from_attributes(elem.attrib)
    raise InputError(net, "location", "network file has no <location> element")


def dem_in_network_frame(dem: Path, net: Path, cell: float | None = None, margin: float = 50.0,
                         label: Path | None = None) -> Terrain:
    """The DEM ``dem`` resampled on a regular grid in ``net``'s coordinates, covering the
    network's boundary plus ``margin`` [m], every ``cell`` [m] (default: the DEM's own
    resolution in metres, at most 10 m).  A network without a projection is accepted only
    with a DEM in a local metric frame (no CRS), used as it is.  A DEM that does not cover
    the network is an InputError naming both extents (in the DEM's CRS, or the local frame).
    ``label``: the network as the user named it, for messages (default ``net``).  GDAL's and
    PROJ's own error lines are kept off stderr (``rasterio.Env``): the InputError says it."""
    import rasterio
    import rasterio.crs
    import rasterio.warp

    label = Path(label) if label is not None else Path(net)
    loc = read_location(net)
    native = load_dem(dem, native=True)
    if not loc.georeferenced:
        if native.crs:
            raise InputError(label, "location", f"the network has no projection (projParameter), so the DEM "
                             f"{Path(dem).name} in a CRS cannot be placed on it; use a DEM in the network's "
                             "local frame (no CRS)")
        terrain = load_dem(dem)
        xmin, ymin, xmax, ymax = loc.conv_boundary
        tx0, ty0, tx1, ty1 = terrain.bounds
        if xmin < tx0 or ymin < ty0 or xmax > tx1 or ymax > ty1:
            raise InputError(dem, None, f"does not cover the network {label.name}: the DEM spans x "
                             f"{tx0:.1f}..{tx1:.1f}, y {ty0:.1f}..{ty1:.1f} and the network x {xmin:.1f}..{xmax:.1f}, "
                             f"y {ymin:.1f}..{ymax:.1f} (both in the network's local frame, no CRS)")
        return terrain
    if not native.crs:
        raise InputError(dem, None, "the DEM has no CRS, so it cannot be placed on a georeferenced network")
    with rasterio.Env():  # routes GDAL's and PROJ's own messages away from stderr
        try:
            net_crs = rasterio.crs.CRS.from_user_input(loc.proj)
            dem_crs = rasterio.crs.CRS.from_user_input(native.crs)
        except rasterio.errors.CRSError as exc:
            raise InputError(label, "location.projParameter",
                             f"unknown projection {loc.proj!r} ({' '.join(str(exc).split())})") from None
        xmin, ymin, xmax, ymax = loc.conv_boundary
        xmin, ymin, xmax, ymax = xmin - margin, ymin - margin, xmax + margin, ymax + margin
        if cell is None:
            cell = _metric_resolution(native, dem_crs)
        nx = int(math.ceil((xmax - xmin) / cell)) + 1
        ny = int(math.ceil((ymax - ymin) / cell)) + 1
        X, Y = np.meshgrid(xmin + cell * np.arange(nx), ymin + cell * np.arange(ny))
        E, N = loc.to_projected(X.ravel(), Y.ravel())
        u, v = rasterio.warp.transform(net_crs, dem_crs, E, N)
        heights = native.height(np.asarray(u), np.asarray(v)).reshape(ny, nx)
        if np.isnan(heights).any():
            bu, bv = rasterio.warp.transform(net_crs, dem_crs, *loc.to_projected([xmin, xmax, xmax, xmin],
                                                                               [ymin, ymin, ymax, ymax]))
            tx0, ty0, tx1, ty1 = native.bounds
            raise InputError(dem, None, f"does not cover the network {label.name}: the DEM spans "
                             f"{tx0:.6g}..{tx1:.6g}, {ty0:.6g}..{ty1:.6g} and the network (with {margin:g} m "
                             f"around it) {min(bu):.6g}..{max(bu):.6g}, {min(bv):.6g}..{max(bv):.6g} in "
                             f"{dem_crs.to_string()}")
    return Terrain(heights, xmin, ymin, cell, cell, crs=f"{loc.proj} shifted by netOffset {loc.offset}",
                   source=f"{dem} resampled in the frame of {Path(net).name}")


def _metric_resolution(native: Terrain, crs) -> float:
    """The DEM's cell size in metres (degrees at its centre for a geographic one), at most 10 m."""
    if crs.is_geographic:
        x0, y0, x1, y1 = native.bounds
        lat = math.radians(0.5 * (y0 + y1))
        size = min(abs(native.dx) * 111_320.0 * math.cos(lat), abs(native.dy) * 110_540.0)
    else:
        size = min(abs(native.dx), abs(native.dy))
    return float(min(size, 10.0))
