"""Terrain: a heightfield on a regular grid, bilinear heights p(x, y), line of sight.

Frame: local metric, x east and y north in metres, z up in metres.  Grid nodes sit
at ``(x0 + col*dx, y0 + row*dy)``; ``heights[row, col]`` is the elevation there, so
row 0 is the southern edge.  Between nodes the surface is the bilinear interpolant,
and that surface *is* the terrain p(x, y) of the paper: heights, slopes, the
terrain constraint (4) and line of sight all use it.

Loading goes through rasterio (GeoTIFF, ESRI ASCII grid, SRTM ``.hgt`` and every
other GDAL raster).  Projected rasters are used in their own coordinates;
geographic (lon/lat) rasters are mapped to a local metric frame (see ``load_dem``).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError

#: Depth [m] below the surface a sight line may reach before it counts as occluded (round-off only).
LOS_TOLERANCE = 1e-6

#: Mean Earth radius [m] used to map geographic rasters to a local metric frame.
EARTH_RADIUS = 6_371_008.8


@dataclass(frozen=True, eq=False)
class Terrain:
    """A heightfield on a regular grid.

    Attributes:
        heights: elevations [m], shape (ny, nx), row 0 at y = y0 (south).
        x0, y0: coordinates of node (row 0, col 0) [m].
        dx, dy: node spacing east and north [m], both > 0.
        crs: CRS of the source raster as WKT, or "" for a local frame.
        source: where the heights came from (a path or a generator description).
    """

    heights: np.ndarray
    x0: float
    y0: float
    dx: float
    dy: float
    crs: str = ""
    source: str = ""

    def __post_init__(self) -> None:
        h = np.ascontiguousarray(self.heights, dtype=np.float64)
        if h.ndim != 2 or h.shape[0] < 2 or h.shape[1] < 2:
            raise ValueError(f"terrain heights must be a 2D grid of at least 2x2, got {h.shape}")
        if not np.all(np.isfinite(h)):
            raise ValueError("terrain heights contain NaN or infinite values (no-data cells)")
        if not (self.dx > 0 and self.dy > 0):
            raise ValueError("terrain cell sizes dx, dy must be positive")
        h.setflags(write=False)
        object.__setattr__(self, "heights", h)

    # ------------------------------------------------------------------ geometry
    @property
    def shape(self) -> tuple[int, int]:
        return self.heights.shape

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the area the heights cover [m]."""
        ny, nx = self.heights.shape
        return (self.x0, self.y0, self.x0 + (nx - 1) * self.dx, self.y0 + (ny - 1) * self.dy)

    @property
    def cell_size(self) -> float:
        """The smaller node spacing [m]."""
        return min(self.dx, self.dy)

    @functools.cached_property
    def max_slope(self) -> float:
        """An upper bound of |grad p| over the whole surface [m/m].

        Inside a cell the bilinear gradient's x part is a convex combination of the
        slopes of the cell's two x edges (likewise for y), so the largest edge slopes
        bound it.  Used as a Lipschitz constant for continuous constraint checks.
        """
        h = self.heights
        sx = np.abs(np.diff(h, axis=1)).max() / self.dx
        sy = np.abs(np.diff(h, axis=0)).max() / self.dy
        return float(np.hypot(sx, sy))

    def contains(self, x, y) -> np.ndarray:
        """True where (x, y) [m] lies inside the covered area."""
        xmin, ymin, xmax, ymax = self.bounds
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        return (x >= xmin) & (x <= xmax) & (y >= ymin) & (y <= ymax)

    def grid_xy(self) -> tuple[np.ndarray, np.ndarray]:
        """Node coordinates (x of each column, y of each row) [m]."""
        ny, nx = self.heights.shape
        return self.x0 + self.dx * np.arange(nx), self.y0 + self.dy * np.arange(ny)

    # ------------------------------------------------------------------ heights
    def _cell(self, gx: np.ndarray, gy: np.ndarray):
        ny, nx = self.heights.shape
        i = np.clip(np.floor(gx), 0, nx - 2).astype(np.intp)
        j = np.clip(np.floor(gy), 0, ny - 2).astype(np.intp)
        return i, j

    def height(self, x, y) -> np.ndarray:
        """Bilinear terrain height p(x, y) [m]; NaN outside the covered area."""
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        gx = (x - self.x0) / self.dx
        gy = (y - self.y0) / self.dy
        i, j = self._cell(gx, gy)
        fx = gx - i
        fy = gy - j
        h = self.heights
        z = (h[j, i] * (1 - fx) * (1 - fy) + h[j, i + 1] * fx * (1 - fy)
             + h[j + 1, i] * (1 - fx) * fy + h[j + 1, i + 1] * fx * fy)
        return np.where(self.contains(x, y), z, np.nan)

    # ------------------------------------------------------------------ line of sight
    def min_clearance(self, a, b) -> np.ndarray:
        """Exact minimum of (segment z - terrain z) along each segment a->b [m].

        ``a`` and ``b`` are arrays of shape (M, 3).  The segment is split where it
        crosses grid lines; inside one cell the bilinear surface restricted to a
        straight segment is a quadratic in the segment parameter, so the minimum of
        the clearance on each piece is found in closed form (ends and vertex).
        Points outside the covered area count as infinitely deep (clearance -inf).
        """
        from .los_kernel import min_clearance_segments

        a = np.ascontiguousarray(np.asarray(a, dtype=float).reshape(-1, 3))
        b = np.ascontiguousarray(np.asarray(b, dtype=float).reshape(-1, 3))
        return min_clearance_segments(self.heights, float(self.x0), float(self.y0), float(self.dx), float(self.dy),
                                      a, b)

    def min_clearance_reference(self, a, b, chunk: int = 8192) -> np.ndarray:
        """``min_clearance`` in plain numpy (the reference the compiled kernel is tested against)."""
        a = np.asarray(a, dtype=float).reshape(-1, 3)
        b = np.asarray(b, dtype=float).reshape(-1, 3)
        out = np.empty(len(a))
        for s in range(0, len(a), chunk):
            out[s:s + chunk] = self._min_clearance_block(a[s:s + chunk], b[s:s + chunk])
        return out

    def _min_clearance_block(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        ny, nx = self.heights.shape
        gax = (a[:, 0] - self.x0) / self.dx
        gay = (a[:, 1] - self.y0) / self.dy
        gbx = (b[:, 0] - self.x0) / self.dx
        gby = (b[:, 1] - self.y0) / self.dy
        cuts = [np.zeros((len(a), 1)), np.ones((len(a), 1))]
        for ga, gb in ((gax, gbx), (gay, gby)):
            n = np.abs(np.floor(gb) - np.floor(ga)).astype(np.intp)
            n_max = int(n.max(initial=0))
            if n_max == 0:
                continue
            k = np.arange(1, n_max + 1)[None, :]
            up = gb > ga
            lines = np.where(up[:, None], np.floor(ga)[:, None] + k, np.ceil(ga)[:, None] - k)
            span = gb - ga
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (lines - ga[:, None]) / span[:, None]
            t = np.where((k <= n[:, None]) & (t > 0) & (t < 1), t, 1.0)
            cuts.append(t)
        t = np.sort(np.concatenate(cuts, axis=1), axis=1)
        t0, t1 = t[:, :-1], t[:, 1:]
        tm = 0.5 * (t0 + t1)
        qx = (gbx - gax)[:, None]
        qy = (gby - gay)[:, None]
        i, j = self._cell(gax[:, None] + qx * tm, gay[:, None] + qy * tm)
        h = self.heights
        A = h[j, i]
        B = h[j, i + 1] - A
        C = h[j + 1, i] - A
        D = h[j + 1, i + 1] - h[j, i + 1] - h[j + 1, i] + A
        px = gax[:, None] - i
        py = gay[:, None] - j
        dz = (b[:, 2] - a[:, 2])[:, None]
        c0 = a[:, 2][:, None] - (A + B * px + C * py + D * px * py)
        c1 = dz - (B * qx + C * qy + D * (px * qy + py * qx))
        c2 = -D * qx * qy
        f0 = c0 + c1 * t0 + c2 * t0 * t0
        f1 = c0 + c1 * t1 + c2 * t1 * t1
        piece_min = np.minimum(f0, f1)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            tv = -c1 / (2 * c2)
            interior = (c2 > 0) & (tv > t0) & (tv < t1)
            fv = c0 + c1 * tv + c2 * tv * tv
        piece_min = np.where(interior, np.minimum(piece_min, fv), piece_min)
        result = piece_min.min(axis=1)
        inside = self.contains(a[:, 0], a[:, 1]) & self.contains(b[:, 0], b[:, 1])
        return np.where(inside, result, -np.inf)

    def line_of_sight(self, a, b, tolerance: float = LOS_TOLERANCE) -> np.ndarray:
        """True where the segment a->b [m] (arrays (M, 3)) is not occluded.

        A segment is occluded when any point of it lies more than ``tolerance`` [m]
        below the terrain surface.  The tolerance absorbs floating-point round-off
        only: a target lying exactly on the surface has clearance 0 at its end and
        stays visible.  The computation is exact up to round-off (see
        ``min_clearance``); tests compare it with dense sampling.
        """
        return self.min_clearance(a, b) >= -tolerance


# ---------------------------------------------------------------------- loading
def load_dem(path: str | Path) -> Terrain:
    """Read a DEM raster with rasterio into a ``Terrain``.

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
    if crs is not None and crs.is_geographic:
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
