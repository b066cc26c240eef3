"""Compiled exact line of sight over a bilinear heightfield (numba).

The same algorithm as ``Terrain._min_clearance_block`` (the plain numpy version,
kept as the reference the tests compare against), one segment at a time: the
segment is cut where it crosses grid lines, and on each piece the clearance
(segment z minus the bilinear surface) is a quadratic in the segment parameter
whose minimum is taken in closed form.  Work per segment is proportional to the
cells it crosses, with no padding to the longest segment of a batch.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def segment_min_clearance(heights, x0, y0, dx, dy, ax, ay, az, bx, by, bz):
    """Minimum clearance [m] of one segment over the grid; -inf if an end is outside it."""
    ny, nx = heights.shape
    xmax = x0 + (nx - 1) * dx
    ymax = y0 + (ny - 1) * dy
    if not (x0 <= ax <= xmax and y0 <= ay <= ymax and x0 <= bx <= xmax and y0 <= by <= ymax):
        return -np.inf
    gax, gay = (ax - x0) / dx, (ay - y0) / dy
    gbx, gby = (bx - x0) / dx, (by - y0) / dy
    qx, qy = gbx - gax, gby - gay
    nxc = int(abs(math.floor(gbx) - math.floor(gax)))
    nyc = int(abs(math.floor(gby) - math.floor(gay)))
    cuts = np.empty(nxc + nyc + 2)
    cuts[0], cuts[1] = 0.0, 1.0
    n = 2
    for axis in range(2):
        ga, gb, count, q = (gax, gbx, nxc, qx) if axis == 0 else (gay, gby, nyc, qy)
        for k in range(1, count + 1):
            line = math.floor(ga) + k if gb > ga else math.ceil(ga) - k
            t = (line - ga) / q
            if 0.0 < t < 1.0:
                cuts[n] = t
                n += 1
    ts = np.sort(cuts[:n])
    best = np.inf
    dz = bz - az
    for p in range(n - 1):
        t0, t1 = ts[p], ts[p + 1]
        tm = 0.5 * (t0 + t1)
        i = min(max(int(math.floor(gax + qx * tm)), 0), nx - 2)
        j = min(max(int(math.floor(gay + qy * tm)), 0), ny - 2)
        f = _piece_min(heights[j, i], heights[j, i + 1], heights[j + 1, i], heights[j + 1, i + 1], gax - i, gay - j,
                       qx, qy, az, dz, t0, t1)
        if f < best:
            best = f
    return best


@njit(cache=True, inline="always")
def _piece_min(h00, h01, h10, h11, px, py, qx, qy, az, dz, t0, t1):
    """The least clearance of the segment over one cell between parameters t0 and t1: the
    clearance is a quadratic in t there (corner heights h00 .. h11, the segment's start
    (px, py) in the cell's grid units and direction (qx, qy), height az + dz t)."""
    A = h00
    B = h01 - A
    C = h10 - A
    D = h11 - h01 - h10 + A
    c0 = az - (A + B * px + C * py + D * px * py)
    c1 = dz - (B * qx + C * qy + D * (px * qy + py * qx))
    c2 = -D * qx * qy
    f = min(c0 + c1 * t0 + c2 * t0 * t0, c0 + c1 * t1 + c2 * t1 * t1)
    if c2 > 0:
        tv = -c1 / (2 * c2)
        if t0 < tv < t1:
            f = min(f, c0 + c1 * tv + c2 * tv * tv)
    return f


@njit(cache=True)
def min_clearance_segments(heights, x0, y0, dx, dy, a, b):
    """Minimum clearance [m] of segments a -> b (M, 3) over the grid; -inf outside it."""
    out = np.empty(a.shape[0])
    for m in range(a.shape[0]):
        out[m] = segment_min_clearance(heights, x0, y0, dx, dy, a[m, 0], a[m, 1], a[m, 2], b[m, 0], b[m, 1], b[m, 2])
    return out


@njit(cache=True)
def block_max(heights, block):
    """The highest node of every block of ``block`` x ``block`` cells: (ceil((ny - 1) / block),
    ceil((nx - 1) / block)); block (bj, bi) covers the cells of rows bj block .. (bj + 1) block - 1
    and columns bi block .. (bi + 1) block - 1, so it bounds the bilinear surface there."""
    ny, nx = heights.shape
    by = (ny - 2) // block + 1
    bx = (nx - 2) // block + 1
    out = np.full((by, bx), -np.inf)
    for j in range(ny):
        for i in range(nx):
            h = heights[j, i]
            # a node is a corner of the cells on both sides of it
            for bj in (max(j - 1, 0) // block, min(j, ny - 2) // block):
                for bi in (max(i - 1, 0) // block, min(i, nx - 2) // block):
                    if h > out[bj, bi]:
                        out[bj, bi] = h
    return out


@njit(cache=True)
def highest_under(blocks, block, x0, y0, dx, dy, nx, ny, xa, ya, xb, yb):
    """An upper bound [m] of the surface over the box [xa, xb] x [ya, yb] [m] (inside the grid)
    from ``block_max``."""
    bi0 = min(max(int(math.floor((xa - x0) / dx)), 0), nx - 2) // block
    bi1 = min(max(int(math.floor((xb - x0) / dx)), 0), nx - 2) // block
    bj0 = min(max(int(math.floor((ya - y0) / dy)), 0), ny - 2) // block
    bj1 = min(max(int(math.floor((yb - y0) / dy)), 0), ny - 2) // block
    top = -np.inf
    for bj in range(bj0, bj1 + 1):
        for bi in range(bi0, bi1 + 1):
            if blocks[bj, bi] > top:
                top = blocks[bj, bi]
    return top


@njit(cache=True, inline="always")
def segment_visible(heights, x0, y0, dx, dy, ax, ay, az, bx, by, bz, tolerance):
    """``segment_min_clearance(...) >= -tolerance`` without its buffer and sort, stopping
    at the first occluded piece: the grid-line crossings of x and of y are merged in
    order as they are generated (the same cuts, cells and closed-form minima, so the
    same decision), and a piece above its cell's highest corner is clear without its
    minimum; False if an end is outside the grid."""
    ny, nx = heights.shape
    xmax = x0 + (nx - 1) * dx
    ymax = y0 + (ny - 1) * dy
    if not (x0 <= ax <= xmax and y0 <= ay <= ymax and x0 <= bx <= xmax and y0 <= by <= ymax):
        return False
    gax, gay = (ax - x0) / dx, (ay - y0) / dy
    gbx, gby = (bx - x0) / dx, (by - y0) / dy
    qx, qy = gbx - gax, gby - gay
    nxc = int(abs(math.floor(gbx) - math.floor(gax)))
    nyc = int(abs(math.floor(gby) - math.floor(gay)))
    dz = bz - az
    tx, kx = _next_cut(gax, gbx, qx, nxc, 1)
    ty, ky = _next_cut(gay, gby, qy, nyc, 1)
    t0 = 0.0
    while True:
        if tx <= ty:
            t1 = tx
        else:
            t1 = ty
        last = t1 > 1.0
        if last:
            t1 = 1.0
        tm = 0.5 * (t0 + t1)
        i = min(max(int(math.floor(gax + qx * tm)), 0), nx - 2)
        j = min(max(int(math.floor(gay + qy * tm)), 0), ny - 2)
        h00, h01, h10, h11 = heights[j, i], heights[j, i + 1], heights[j + 1, i], heights[j + 1, i + 1]
        # above the cell's highest corner all along the piece: clear, no minimum needed
        if min(az + dz * t0, az + dz * t1) <= max(max(h00, h01), max(h10, h11)):
            if _piece_min(h00, h01, h10, h11, gax - i, gay - j, qx, qy, az, dz, t0, t1) < -tolerance:
                return False
        if last:
            return True
        if tx <= ty:
            tx, kx = _next_cut(gax, gbx, qx, nxc, kx + 1)
        else:
            ty, ky = _next_cut(gay, gby, qy, nyc, ky + 1)
        t0 = t1


@njit(cache=True, inline="always")
def _next_cut(ga, gb, q, count, k):
    """The k-th (or the next after it) grid-line crossing of one axis strictly inside (0, 1),
    as ``segment_min_clearance`` computes it, and its k; (2.0, k) when there is none."""
    while k <= count:
        line = math.floor(ga) + k if gb > ga else math.ceil(ga) - k
        t = (line - ga) / q
        if 0.0 < t < 1.0:
            return t, k
        k += 1
    return 2.0, k
