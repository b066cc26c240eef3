"""Terrain: a heightfield on a regular grid, bilinear heights p(x, y), line of sight.

Frame: local metric, x east and y north in metres, z up in metres.  Grid nodes sit
at ``(x0 + col*dx, y0 + row*dy)``; ``heights[row, col]`` is the elevation there, so
row 0 is the southern edge.  Between nodes the surface is the bilinear interpolant,
and that surface *is* the terrain p(x, y) of the paper: heights, slopes, the
terrain constraint (4) and line of sight all use it.

Pure numpy/numba: files are read and written by ``cosim.model.dem``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from .los_kernel import block_max, min_clearance_segments

#: Depth [m] below the surface a sight line may reach before it counts as occluded (round-off only).
LOS_TOLERANCE = 1e-6
#: cells per side of the blocks of ``Terrain.blocks`` (the compiled checks skip pieces above them)
BLOCK = 4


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

    @functools.cached_property
    def blocks(self) -> np.ndarray:
        """The highest node [m] of every block of ``BLOCK`` x ``BLOCK`` cells
        (``los_kernel.block_max``): an upper bound of the surface over the block."""
        return block_max(self.heights, BLOCK)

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
        a = np.ascontiguousarray(np.asarray(a, dtype=float).reshape(-1, 3))
        b = np.ascontiguousarray(np.asarray(b, dtype=float).reshape(-1, 3))
        return min_clearance_segments(self.heights, float(self.x0), float(self.y0), float(self.dx), float(self.dy),
                                      a, b)

    def line_of_sight(self, a, b, tolerance: float = LOS_TOLERANCE) -> np.ndarray:
        """True where the segment a->b [m] (arrays (M, 3)) is not occluded.

        A segment is occluded when any point of it lies more than ``tolerance`` [m]
        below the terrain surface.  The tolerance absorbs floating-point round-off
        only: a target lying exactly on the surface has clearance 0 at its end and
        stays visible.  The computation is exact up to round-off (see
        ``min_clearance``); tests compare it with dense sampling.
        """
        return self.min_clearance(a, b) >= -tolerance
