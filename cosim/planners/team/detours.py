"""The way around what the UAVs cannot overfly, for the team planner's pull (``FreeSpace``).

The pull (``team.planner``) measures the way to a UAV's vehicle as straight flight.  Where
the terrain rises above Zmax - s_m (a building or a ridge no UAV can overfly: the city
scenario urban, the hills, the canyon's walls), the straight line can cross it; then every move
around the obstacle first lengthens the straight distance, the pull prefers hovering, and
the UAV waits behind the obstacle (urban, seed 15 of the team study: a UAV hovered 25 s
behind a 32 m building with Zmax 30 m, its vehicle 130 m beyond it).

``FreeSpace`` is the DEM's grid of nodes over which a UAV at Zmax keeps (4) with a
clearance (the highest node within ``clearance`` metres; the team planner takes one step of
flight, Delta1 h: a UAV led along a wall's foot has no full step left that keeps (4), and
with the inputs' few speeds it hovers there), an 8-neighbour graph of them, and scipy's
Dijkstra on it.  When the straight segment from a UAV to its vehicle crosses a node that is
not free (``blocked``), the pull is measured to a waypoint instead (``waypoint``): the
farthest node of the shortest free way that the UAV reaches in a straight free line, or
the node the horizon's flight along the way when that is nearer; each period it is found
again from where the UAV is, so it moves ahead around the obstacle.  The team layer's reach
times fly the way's length (``way_lengths``).  On a DEM that nowhere reaches Zmax - s_m
there is no graph and nothing is ever blocked.  It is a model of the way, not a safety
check: constraint (4) is the MPC's, along every piece.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from ...model.terrain import Terrain

#: the most an 8-neighbour grid way exceeds the straight line it follows: sqrt(4 - 2 sqrt(2)) - 1
GRID_EXCESS = math.sqrt(4.0 - 2.0 * math.sqrt(2.0)) - 1.0
#: the most nodes searched: one Dijkstra search over 40,000 nodes takes about 6 ms here, and
#: the team planner runs one per UAV per period (the committed DEMs have at most 138,000 nodes:
#: jacksboro, searched on blocks of 2 x 2)
MAX_NODES = 1 << 16


class FreeSpace:
    """The nodes a UAV at Zmax may fly over, and the shortest free way between two points
    (module docstring)."""

    def __init__(self, terrain: Terrain, z_max: float, terrain_margin: float, clearance: float) -> None:
        """``z_max`` Zmax [m], ``terrain_margin`` s_m [m], ``clearance`` [m]: how far the way
        keeps from any node a UAV at Zmax cannot overfly (``free``: the nodes it may)."""
        h = terrain.heights
        ry, rx = math.ceil(clearance / terrain.dy), math.ceil(clearance / terrain.dx)
        yy, xx = np.mgrid[-ry:ry + 1, -rx:rx + 1]
        disk = (yy * terrain.dy) ** 2 + (xx * terrain.dx) ** 2 <= clearance ** 2
        free = ndimage.maximum_filter(h, footprint=disk, mode="nearest") + terrain_margin < z_max  # (ny, nx)
        # a DEM of more than MAX_NODES nodes is searched on blocks of k x k of its nodes, a block
        # free where all its nodes are, its node at the block's centre
        k = max(1, math.ceil(math.sqrt(free.size / MAX_NODES)))
        if k > 1:
            ny, nx = (free.shape[0] // k) * k, (free.shape[1] // k) * k
            free = free[:ny, :nx].reshape(ny // k, k, nx // k, k).all(axis=(1, 3))
        self.free = free
        self.dx, self.dy = k * terrain.dx, k * terrain.dy
        self.x0, self.y0 = terrain.x0 + 0.5 * (k - 1) * terrain.dx, terrain.y0 + 0.5 * (k - 1) * terrain.dy
        self.graph = None if self.free.all() else self._graph()
        self._trees: dict = {}  # the last way_lengths' searches (distances, predecessors) by source node
        if self.graph is not None:  # the nearest free node of every node
            _, self._nearest = ndimage.distance_transform_edt(~self.free, sampling=(self.dy, self.dx),
                                                              return_indices=True)

    def _graph(self):
        """The free nodes' 8-neighbour graph, edges weighted by their length [m] (each edge
        once; searched undirected); a diagonal edge only where the two nodes beside it are
        free too (it crosses their cell)."""
        ny, nx = self.free.shape
        J, I = np.mgrid[0:ny, 0:nx]
        rows, cols, lengths = [], [], []
        for dj, di in ((0, 1), (1, 0), (1, 1), (1, -1)):
            J2, I2 = J + dj, I + di
            ok = (J2 < ny) & (I2 >= 0) & (I2 < nx)
            J2, I2 = np.minimum(J2, ny - 1), np.clip(I2, 0, nx - 1)
            ok &= self.free & self.free[J2, I2]
            if dj and di:
                ok &= self.free[J2, I] & self.free[J, I2]
            rows.append((J * nx + I)[ok])
            cols.append((J2 * nx + I2)[ok])
            lengths.append(np.full(int(ok.sum()), math.hypot(dj * self.dy, di * self.dx)))
        r, c, w = np.concatenate(rows), np.concatenate(cols), np.concatenate(lengths)
        return coo_matrix((w, (r, c)), shape=(ny * nx, ny * nx)).tocsr()

    def _at(self, row: int, col: int) -> tuple[float, float]:
        """(x, y) [m] of the node at (``row``, ``col``)."""
        return self.x0 + col * self.dx, self.y0 + row * self.dy

    def _node(self, x: float, y: float) -> tuple[int, int]:
        """(row, col) of the free node nearest to the grid node nearest to (x, y) [m]."""
        ny, nx = self.free.shape
        j = int(np.clip(round((y - self.y0) / self.dy), 0, ny - 1))
        i = int(np.clip(round((x - self.x0) / self.dx), 0, nx - 1))
        return int(self._nearest[0][j, i]), int(self._nearest[1][j, i])

    def blocked(self, x0: float, y0: float, x1: float, y1: float) -> bool:
        """Whether the straight segment from (x0, y0) to (x1, y1) [m] passes a grid node that
        is not free (sampled at a third of the node spacing, each sample's nearest node),
        leaving out the node spacing's diagonal at either end: a UAV at the foot of a wall
        has a node of the wall nearest to it, yet flies away from it."""
        if self.graph is None:
            return False
        length = math.hypot(x1 - x0, y1 - y0)
        n = int(length / (min(self.dx, self.dy) / 3)) + 2
        s = np.linspace(0.0, 1.0, n)
        end = math.hypot(self.dx, self.dy) / max(length, 1e-9)
        s = s[(s > end) & (s < 1.0 - end)]
        ny, nx = self.free.shape
        j = np.clip(np.rint((y0 + s * (y1 - y0) - self.y0) / self.dy).astype(int), 0, ny - 1)
        i = np.clip(np.rint((x0 + s * (x1 - x0) - self.x0) / self.dx).astype(int), 0, nx - 1)
        return not bool(self.free[j, i].all())

    def way_lengths(self, x: np.ndarray, y: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
        """(K, M) [m]: the length of the way from each UAV at (x_i, y_i) (K,) [m] to each point
        (px_m, py_m) (M,) [m]: the shortest free way (Dijkstra from the UAV's node to the
        point's, plus the steps to the nodes) where it is longer than the grid makes of a
        straight line (8-neighbour steps: at most 8.3 % more, plus a node's diagonal at each
        end), that is, where something blocks the straight one; else, and where no free way
        joins them, the straight distance."""
        straight = np.hypot(x[:, None] - px[None, :], y[:, None] - py[None, :])
        if self.graph is None or straight.size == 0:
            return straight
        nx = self.free.shape[1]

        def nodes(u, v):
            rc = [self._node(float(a), float(b)) for a, b in zip(u, v)]
            at = np.array([self._at(r, c) for r, c in rc]).reshape(-1, 2)
            return [r * nx + c for r, c in rc], np.hypot(at[:, 0] - u, at[:, 1] - v)

        (src, to_src), (dst, to_dst) = nodes(x, y), nodes(px, py)
        self._trees = dict(zip(src, zip(*dijkstra(self.graph, directed=False, indices=src, return_predecessors=True))))
        way = np.array([self._trees[k][0] for k in src])[:, dst] + to_src[:, None] + to_dst[None, :]
        around = np.isfinite(way) & (way > (1.0 + GRID_EXCESS) * straight + 2.0 * math.hypot(self.dx, self.dy))
        return np.where(around, way, straight)

    def waypoint(self, x: float, y: float, tx: float, ty: float, ahead: float = 0.0) -> tuple[float, float] | None:
        """The point [m] to fly straight to on the shortest free way from (x, y) to (tx, ty)
        [m]: the farthest node of the way that is reached in a straight free line, or, when
        that is nearer than ``ahead`` [m], the first node at least ``ahead`` along the way
        (the way's end when it is shorter); None when nothing blocks the straight segment or
        no free way joins the two.  With ``ahead`` the horizon's flight, no plan reaches the
        point before its end, so none ends beside it facing past it (the pull's turn would
        count that as a turn back)."""
        if not self.blocked(x, y, tx, ty):
            return None
        nx = self.free.shape[1]
        (sj, si), (tj, ti) = self._node(x, y), self._node(tx, ty)
        source, target = sj * nx + si, tj * nx + ti
        # the reach times (``way_lengths``) of this period searched from the UAVs' nodes already
        dist, pred = self._trees[source] if source in self._trees else \
            dijkstra(self.graph, directed=False, indices=source, return_predecessors=True)
        if not np.isfinite(dist[target]):
            return None
        way = [target]
        while way[-1] != source:
            way.append(int(pred[way[-1]]))
        way.reverse()  # from the UAV's node to the vehicle's
        points = [self._at(k // nx, k % nx) for k in way]
        best = points[min(1, len(points) - 1)]
        for p in points[1:]:
            if self.blocked(x, y, *p):
                break
            best = p
        if math.hypot(best[0] - x, best[1] - y) < ahead:
            along = math.hypot(points[0][0] - x, points[0][1] - y) + np.concatenate(
                [[0.0], np.cumsum(np.hypot(*np.diff(np.array(points), axis=0).T))])
            best = points[min(int(np.searchsorted(along, ahead)), len(points) - 1)]
        return best
