"""DEM files and generated terrains: rasters read with rasterio into a ``Terrain``, GeoTIFF out.

Loading goes through rasterio (GeoTIFF, ESRI ASCII grid, SRTM ``.hgt`` and every
other GDAL raster).  Projected rasters are used in their own coordinates;
geographic (lon/lat) rasters are mapped to a local metric frame (see ``load_dem``).
rasterio is imported when a file is read or written.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError
from .terrain import Terrain

#: Mean Earth radius [m] used to map geographic rasters to a local metric frame.
EARTH_RADIUS = 6_371_008.8


# ---------------------------------------------------------------------- loading
def load_dem(path: str | Path, native: bool = False) -> Terrain:
    """Read a DEM raster with rasterio into a ``Terrain``.

    ``native``: keep the raster's own coordinates, also for a geographic raster (x = lon,
    y = lat in degrees, for interpolating it at transformed points; ``crs`` is the raster's
    CRS as WKT).

    - Band 1 is used; no-data cells are an error (a DEM with holes is not a terrain).
    - Rasters are north-up; rows are flipped so that row 0 is the south edge.
    - Projected or CRS-less rasters: coordinates are used as they are (node centres).
    - Geographic rasters (lon/lat degrees): mapped to a local metric frame with an
      equirectangular projection about the raster's centre,
      ``x = R cos(lat0) (lon - lon0)``, ``y = R (lat - lat0)``, which keeps the grid
      regular.  Over the ~30 km of the committed Jacksboro DEM its scale error is
      below 0.4 %.
    """
    import rasterio
    from rasterio.errors import RasterioIOError

    path = Path(path)
    if not path.is_file():
        raise InputError(path, None, "DEM file does not exist")
    try:
        with rasterio.open(path) as ds:
            band = ds.read(1, masked=True).astype(np.float64)
            transform = ds.transform
            crs = ds.crs
    except RasterioIOError as exc:
        raise InputError(path, None, f"not a readable raster ({exc})") from None
    if transform.b != 0 or transform.d != 0:
        raise InputError(path, None, "rotated rasters are not supported")
    if np.ma.is_masked(band) and band.mask.any():
        raise InputError(path, None, f"{int(band.mask.sum())} no-data cells; fill them first")
    heights = np.asarray(band.filled(np.nan))
    xres, yres = transform.a, transform.e
    ny, nx = heights.shape
    # centre of the first column, and of the first row as stored in the file
    cx0 = transform.c + 0.5 * xres
    cy_first = transform.f + 0.5 * yres
    if yres < 0:  # north-up: flip so row 0 is south
        heights = heights[::-1]
        cy0, ystep = cy_first + (ny - 1) * yres, -yres
    else:
        cy0, ystep = cy_first, yres
    if crs is not None and crs.is_geographic and not native:
        lon0 = cx0 + 0.5 * (nx - 1) * xres
        lat0 = cy0 + 0.5 * (ny - 1) * ystep
        kx = EARTH_RADIUS * np.cos(np.radians(lat0)) * np.pi / 180.0
        ky = EARTH_RADIUS * np.pi / 180.0
        x0, y0 = (cx0 - lon0) * kx, (cy0 - lat0) * ky
        dx, dy = xres * kx, ystep * ky
        crs_text = f"local equirectangular about lon {lon0:.6f}, lat {lat0:.6f} of {crs.to_string()}"
    else:
        x0, y0, dx, dy = cx0, cy0, xres, ystep
        crs_text = crs.to_wkt() if crs is not None else ""
    try:
        return Terrain(heights, x0, y0, dx, dy, crs=crs_text, source=str(path))
    except ValueError as exc:
        raise InputError(path, None, str(exc)) from None


def save_geotiff(terrain: Terrain, path: str | Path, crs: str | None = None) -> None:
    """Write a terrain as a single-band float32 GeoTIFF (north-up, no CRS by default)."""
    import rasterio
    from affine import Affine

    ny, nx = terrain.shape
    west = terrain.x0 - 0.5 * terrain.dx
    north = terrain.y0 + (ny - 0.5) * terrain.dy
    profile = dict(driver="GTiff", height=ny, width=nx, count=1, dtype="float32",
                   transform=Affine(terrain.dx, 0.0, west, 0.0, -terrain.dy, north),
                   compress="deflate", predictor=3)
    if crs:
        profile["crs"] = crs
    with rasterio.open(path, "w", **profile) as ds:
        ds.write(terrain.heights[::-1].astype(np.float32), 1)


# ---------------------------------------------------------------------- generator
def _distance_to_polylines(x: np.ndarray, y: np.ndarray, polylines) -> np.ndarray:
    """Horizontal distance [m] from each point to the nearest of the polylines."""
    best = np.full(x.shape, np.inf)
    for line in polylines:
        p = np.asarray(line, dtype=float)[:, :2]
        for (ax, ay), (bx, by) in zip(p[:-1], p[1:]):
            ex, ey = bx - ax, by - ay
            L2 = ex * ex + ey * ey
            s = np.clip(((x - ax) * ex + (y - ay) * ey) / L2, 0, 1) if L2 > 0 else 0.0
            best = np.minimum(best, np.hypot(x - ax - s * ex, y - ay - s * ey))
    return best


def generate_hills(seed: int, bounds: tuple[float, float, float, float], cell: float = 2.0,
                   n_hills: int = 40, hill_height: tuple[float, float] = (18.0, 45.0),
                   hill_radius: tuple[float, float] = (12.0, 30.0),
                   valleys=(), valley_floor: float = 10.0, valley_slope: float = 1.0,
                   undulation: float = 1.5) -> Terrain:
    """A seeded mountain-like terrain: Gaussian hills on gently undulating ground.

    Hills have peak heights drawn from ``hill_height`` [m] and radii (standard
    deviations) from ``hill_radius`` [m].  Along ``valleys`` (polylines of (x, y)
    [m], typically the roads) the hills are faded out: fully removed within
    ``valley_floor`` [m] of a valley line, and beyond it capped by flanks that
    rise at ``valley_slope`` [m/m], so the valleys have no cliffs.  With the paper's Zmin = 10 m
    and Zmax = 30 m, hills taller than Zmax - s_m cannot be overflown and block sight
    lines between neighbouring valleys, which forces UAVs around them.
    """
    rng = np.random.default_rng(seed)
    xmin, ymin, xmax, ymax = bounds
    nx = int(round((xmax - xmin) / cell)) + 1
    ny = int(round((ymax - ymin) / cell)) + 1
    xs = xmin + cell * np.arange(nx)
    ys = ymin + cell * np.arange(ny)
    X, Y = np.meshgrid(xs, ys)
    ground = np.zeros_like(X)
    for _ in range(3):  # gentle large-scale undulation
        kx, ky = rng.uniform(0.5, 2.0, 2) * 2 * np.pi / max(xmax - xmin, ymax - ymin)
        ground += undulation * np.sin(kx * X + rng.uniform(0, 2 * np.pi)) * np.cos(ky * Y + rng.uniform(0, 2 * np.pi))
    ground -= ground.min()
    hills = np.zeros_like(X)
    for _ in range(n_hills):
        cx, cy = rng.uniform(xmin, xmax), rng.uniform(ymin, ymax)
        height = rng.uniform(*hill_height)
        radius = rng.uniform(*hill_radius)
        hills = np.maximum(hills, height * np.exp(-((X - cx) ** 2 + (Y - cy) ** 2) / (2 * radius ** 2)))
    if valleys:
        d = _distance_to_polylines(X, Y, valleys)
        hills = np.minimum(hills, valley_slope * np.maximum(d - valley_floor, 0.0))
    description = (f"generate_hills(seed={seed}, cell={cell}, n_hills={n_hills}, "
                   f"hill_height={hill_height}, hill_radius={hill_radius})")
    return Terrain(ground + hills, float(xmin), float(ymin), cell, cell, source=description)


def generate_canyons(seed: int, bounds: tuple[float, float, float, float], valleys, cell: float = 2.0,
                     plateau: tuple[float, float] = (30.0, 55.0), wavelength: float = 120.0,
                     valley_floor: float = 6.0, wall_slope: float = 2.5) -> Terrain:
    """A seeded plateau cut by canyons: the land is a plateau whose height varies smoothly
    within ``plateau`` [m] (a sum of random sinusoids of about ``wavelength`` [m]), and
    along ``valleys`` (polylines of (x, y) [m], the roads) canyons are carved: flat within
    ``valley_floor`` [m] of a valley line, walls rising at ``wall_slope`` [m/m] beyond it
    until they meet the plateau.  Where roads meet at an acute angle the plateau between
    them is a spur that hides one road from the other.
    """
    rng = np.random.default_rng(seed)
    xmin, ymin, xmax, ymax = bounds
    nx = int(round((xmax - xmin) / cell)) + 1
    ny = int(round((ymax - ymin) / cell)) + 1
    X, Y = np.meshgrid(xmin + cell * np.arange(nx), ymin + cell * np.arange(ny))
    wave = np.zeros_like(X)
    for _ in range(6):
        k = 2 * np.pi / (wavelength * rng.uniform(0.6, 1.6))
        angle = rng.uniform(0, np.pi)
        wave += np.sin(k * (X * np.cos(angle) + Y * np.sin(angle)) + rng.uniform(0, 2 * np.pi))
    wave = (wave - wave.min()) / max(wave.max() - wave.min(), 1e-9)
    top = plateau[0] + (plateau[1] - plateau[0]) * wave
    d = _distance_to_polylines(X, Y, valleys)
    heights = np.minimum(top, wall_slope * np.maximum(d - valley_floor, 0.0))
    description = (f"generate_canyons(seed={seed}, cell={cell}, plateau={plateau}, wavelength={wavelength}, "
                   f"valley_floor={valley_floor}, wall_slope={wall_slope})")
    return Terrain(heights, float(xmin), float(ymin), cell, cell, source=description)


def generate_city(seed: int, bounds: tuple[float, float, float, float], streets_x, streets_y, cell: float = 1.0,
                  street_half_width: float = 8.0, lots: tuple[int, int] = (2, 4), alley: float = 3.0,
                  building_height: tuple[float, float] = (10.0, 40.0), grade: float = 0.01) -> Terrain:
    """A seeded digital surface model of a street grid: gently sloping ground (``grade``
    [m/m] towards the north-east) with buildings on it.  The blocks between the streets
    (x = ``streets_x``, y = ``streets_y`` [m], kept free within ``street_half_width`` [m]
    of each centreline) are split into 2-4 lots a side (``lots``) separated by alleys
    ``alley`` [m] wide; each lot is a building whose roof stands a height drawn from
    ``building_height`` [m] above the ground.  The same surface is the terrain of line of
    sight and of constraint (4): UAVs fly above low roofs or along the streets.
    """
    rng = np.random.default_rng(seed)
    xmin, ymin, xmax, ymax = bounds
    nx = int(round((xmax - xmin) / cell)) + 1
    ny = int(round((ymax - ymin) / cell)) + 1
    xs, ys = xmin + cell * np.arange(nx), ymin + cell * np.arange(ny)
    X, Y = np.meshgrid(xs, ys)
    ground = grade * ((X - xmin) + (Y - ymin)) / np.sqrt(2.0)
    roofs = np.zeros_like(X)
    edges_x = [xmin - street_half_width, *sorted(streets_x), xmax + street_half_width]
    edges_y = [ymin - street_half_width, *sorted(streets_y), ymax + street_half_width]
    for x0, x1 in zip(edges_x[:-1], edges_x[1:]):
        for y0, y1 in zip(edges_y[:-1], edges_y[1:]):
            bx0, bx1, by0, by1 = x0 + street_half_width, x1 - street_half_width, y0 + street_half_width, \
                y1 - street_half_width
            if bx1 - bx0 < 4 * alley or by1 - by0 < 4 * alley:
                continue
            nlx, nly = (int(rng.integers(lots[0], lots[1] + 1)) for _ in range(2))
            cut_x = np.linspace(bx0, bx1, nlx + 1)
            cut_y = np.linspace(by0, by1, nly + 1)
            for i in range(nlx):
                for j in range(nly):
                    height = rng.uniform(*building_height)
                    inside = ((X >= cut_x[i] + alley / 2) & (X <= cut_x[i + 1] - alley / 2)
                              & (Y >= cut_y[j] + alley / 2) & (Y <= cut_y[j + 1] - alley / 2))
                    roofs = np.where(inside, height, roofs)
    description = (f"generate_city(seed={seed}, cell={cell}, street_half_width={street_half_width}, lots={lots}, "
                   f"alley={alley}, building_height={building_height}, grade={grade})")
    return Terrain(ground + roofs, float(xmin), float(ymin), cell, cell, source=description)


def generate_relief_lonlat(seed: int, lon: tuple[float, float], lat: tuple[float, float], arcsec: float = 0.5,
                           base: float = 75.0, n_hills: int = 30, hill_height: tuple[float, float] = (10.0, 40.0),
                           hill_radius: tuple[float, float] = (60.0, 180.0), tilt: float = 0.004) -> Terrain:
    """A seeded relief on a geographic (lon/lat, EPSG:4326) grid of ``arcsec`` arc-seconds:
    ``base`` [m] plus a plane rising ``tilt`` [m/m] to the north-east plus Gaussian hills
    (peaks ``hill_height`` [m], radii ``hill_radius`` [m]), the hills placed and sized in
    metres (equirectangular about the grid's centre).  The ``Terrain``'s x, y are lon, lat
    [deg]: write it with ``save_geotiff(..., crs="EPSG:4326")``."""
    rng = np.random.default_rng(seed)
    step = arcsec / 3600.0
    lons = np.arange(lon[0], lon[1] + step / 2, step)
    lats = np.arange(lat[0], lat[1] + step / 2, step)
    lon0, lat0 = 0.5 * (lon[0] + lon[1]), 0.5 * (lat[0] + lat[1])
    LON, LAT = np.meshgrid(lons, lats)
    X = np.radians(LON - lon0) * EARTH_RADIUS * np.cos(np.radians(lat0))
    Y = np.radians(LAT - lat0) * EARTH_RADIUS
    heights = base + tilt * (X + Y)
    for _ in range(n_hills):
        cx, cy = rng.uniform(X.min(), X.max()), rng.uniform(Y.min(), Y.max())
        height, radius = rng.uniform(*hill_height), rng.uniform(*hill_radius)
        heights = heights + height * np.exp(-((X - cx) ** 2 + (Y - cy) ** 2) / (2 * radius ** 2))
    description = (f"generate_relief_lonlat(seed={seed}, arcsec={arcsec}, base={base}, n_hills={n_hills}, "
                   f"hill_height={hill_height}, hill_radius={hill_radius}, tilt={tilt})")
    return Terrain(heights, float(lons[0]), float(lats[0]), step, step, crs="EPSG:4326", source=description)
