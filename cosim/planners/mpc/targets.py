"""What the MPC's trees look at: every hypothesis of every vehicle at the objective's
samples (``Targets``), the QoS of observers towards them (``node_qos``, the numpy
definition the compiled tree kernel is tested against) and the reachable-set bound of
the QoS at later samples (``reachable_qos_bound``, likewise).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from ...model.objective import qos
from ...model.terrain import Terrain
from ...model.uav import UavState
from ...model.visibility import in_cone, lift_to_surface
from ..base import Observation, PlanningProblem
from .kernels import reachable_qos, weighted_sums


@dataclass(frozen=True, eq=False)
class Targets:
    """All hypotheses of all vehicles at the objective's samples, flat.

    positions (S, H, 3) [m]; weights (H,); vehicle j's hypotheses are the contiguous
    block starting at ``starts[j]`` (L vehicles, H hypotheses in all).  For the terminal
    term (``objective`` module docstring): ``owned`` (K, H), each UAV's weights of the
    hypotheses of the vehicles it owns, kappa c / (Delta1 L) folded in (None: no
    terminal term); ``terminal`` (H,): the row of the UAV a tree is grown for
    (``for_uav``).
    """

    positions: np.ndarray
    weights: np.ndarray
    starts: np.ndarray
    _samples: dict = field(default_factory=dict, repr=False)
    owned: np.ndarray | None = None
    terminal: np.ndarray | None = None
    closest: float = 1e-9

    def with_closest(self, terrain: Terrain, constraints) -> "Targets":
        """The same targets with ``closest`` [m]: the least distance from any point that keeps
        (4) to any target.  A UAV r metres (horizontally) from a target at height z_t on a
        DEM of slope at most L is above p(target) - L r + s_m, and z_t is at most delta above
        p(target) (delta: the largest height of a target over the DEM, here), so its
        distance is at least sqrt(r^2 + max(0, s_m - delta - L r)^2) >= (s_m - delta) /
        sqrt(1 + L^2).  The reachable-set bound uses it for 1/d (instead of 1e-9)."""
        pts = self.positions.reshape(-1, 3)
        if len(pts) == 0:
            return self
        above = pts[:, 2] - terrain.height(pts[:, 0], pts[:, 1])
        self._samples["above"] = above.reshape(self.positions.shape[:2])  # for ``prefix``
        return self._closest_from(above, terrain, constraints)

    def _closest_from(self, above: np.ndarray, terrain: Terrain, constraints) -> "Targets":
        """``with_closest`` given every target's height over the DEM ``above`` [m]."""
        if len(above) == 0 or not np.isfinite(above).all():
            return self
        spare = constraints.terrain_margin - max(float(above.max()), 0.0)
        if spare <= 0:
            return self
        return replace(self, closest=max(1e-9, spare / float(np.hypot(1.0, terrain.max_slope))))

    def prefix(self, S: int, terrain: Terrain, constraints) -> "Targets":
        """The targets at the first S samples only (a shorter horizon over the same start),
        with their own ``closest`` and the sight-line end points read from this one's:
        the same as ``from_observation`` of the observation cut to S samples followed by
        ``with_closest``, without computing the DEM heights again."""
        cut = Targets(self.positions[:S], self.weights, self.starts, owned=self.owned)
        cut._samples["lifted"] = self.lifted(terrain)[:S]
        if "above" not in self._samples:
            return cut.with_closest(terrain, constraints)
        above = self._samples["above"][:S]
        cut._samples["above"] = above
        return cut._closest_from(above.reshape(-1), terrain, constraints)

    def for_uav(self, i: int) -> "Targets":
        """The same targets (sharing the sample cache) with UAV i's terminal weights."""
        return self if self.owned is None else replace(self, terminal=self.owned[i])

    @property
    def count(self) -> int:
        return len(self.weights)

    def lifted(self, terrain: Terrain) -> np.ndarray:
        """Every hypothesis' sight-line end point at every sample (S, H, 3) [m] (cached):
        ``visibility.lift_to_surface`` of ``positions``."""
        if "lifted" not in self._samples:
            flat = np.ascontiguousarray(self.positions, dtype=float).reshape(-1, 3)
            self._samples["lifted"] = np.ascontiguousarray(lift_to_surface(flat, terrain).reshape(self.positions.shape))
        return self._samples["lifted"]

    def sample(self, s: int, terrain: Terrain) -> "TargetSample":
        """The distinct targets of sample s and their sight-line end points (cached)."""
        if s not in self._samples:
            unique, inverse = unique_rows(self.positions[s])
            self._samples[s] = TargetSample(unique, inverse, lift_to_surface(unique, terrain))
        return self._samples[s]

    @staticmethod
    def from_observation(obs: Observation, problem: PlanningProblem | None = None) -> "Targets":
        """The observation's hypotheses; with a ``problem`` whose terminal weight is > 0,
        also the owners' terminal weights."""
        S = len(obs.sample_times)
        blocks = [np.swapaxes(p.positions[:, 1:], 0, 1) for p in obs.predictions]  # (S, n_j, 3)
        positions = np.concatenate(blocks, axis=1) if blocks else np.zeros((S, 0, 3))
        weights = np.concatenate([np.maximum(p.weights, 0.0) for p in obs.predictions]) if blocks else np.zeros(0)
        counts = [p.count for p in obs.predictions]
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.intp) if counts else np.zeros(0, np.intp)
        owned = None
        if problem is not None and problem.objective.terminal > 0:
            owned = terminal_weights(obs, weights, starts, problem)
        return Targets(positions, weights, starts, owned=owned)


def terminal_weights(obs: Observation, weights: np.ndarray, starts: np.ndarray, problem: PlanningProblem):
    """(K, H): kappa c / (Delta1 L) times each hypothesis' weight normalised over its vehicle,
    in the row of the vehicle's owner (the UAV horizontally nearest to its estimated
    position now; ties: the lower index), 0 elsewhere."""
    K, L = len(obs.uavs.x), len(starts)
    out = np.zeros((K, len(weights)))
    if L == 0 or K == 0:
        return out
    cars = obs.vehicle_positions()
    d = np.hypot(obs.uavs.x[:, None] - cars[None, :, 0], obs.uavs.y[:, None] - cars[None, :, 1])
    owner = np.argmin(d, axis=0)
    scale = problem.objective.terminal * problem.objective.c / (problem.limits.v_max * L)
    bounds = np.append(starts, len(weights))
    for j in range(L):
        block = slice(bounds[j], bounds[j + 1])
        total = weights[block].sum()
        if total > 0:
            out[owner[j], block] = scale * weights[block] / total
    return out


@dataclass(frozen=True, eq=False)
class TargetSample:
    """One sample's distinct target positions (U, 3) [m], the index of each hypothesis'
    position among them (H,), and the positions lifted onto the DEM (U, 3) [m]."""

    unique: np.ndarray
    inverse: np.ndarray
    lifted: np.ndarray

    @property
    def count(self) -> int:
        return len(self.inverse)


def node_qos(positions: np.ndarray, sample: "TargetSample", terrain: Terrain, cone_angle: float, c: float,
             line_of_sight: bool = True):
    """Lc of observers (M, 3) towards the targets of one sample: (M, H).  Without
    ``line_of_sight`` a target in the cone counts as seen whatever the terrain (the
    ablation planner's model).

    Each distinct pair of positions is evaluated once: hypotheses coincide until
    their routes branch, and tree nodes coincide when their climb inputs differ
    only in order (same x, y and the same sum of climbs).
    """
    if sample.count == 0:
        return np.zeros((len(positions), 0))
    observers, back = unique_rows(positions)
    cone = in_cone(observers, sample.unique, cone_angle)
    distance = np.linalg.norm(observers[:, None, :] - sample.unique[None, :, :], axis=-1)
    seen = np.zeros_like(cone)
    if not line_of_sight:
        seen = cone
    elif cone.any():
        i, j = np.nonzero(cone)
        seen[i, j] = terrain.line_of_sight(observers[i], sample.lifted[j])
    return qos(seen, distance, c)[back][:, sample.inverse]


def unique_rows(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct rows of a 2D array and, for each row, the index of its distinct row
    (np.unique(axis=0) without its slow structured sort)."""
    order = np.lexsort(a.T[::-1])
    ranked = a[order]
    new = np.ones(len(a), dtype=bool)
    new[1:] = np.any(ranked[1:] != ranked[:-1], axis=1)
    group = np.cumsum(new) - 1
    inverse = np.empty(len(a), dtype=np.intp)
    inverse[order] = group
    return ranked[new], inverse


def reachable_qos_bound(states: UavState, delays: np.ndarray, targets: np.ndarray, v_max: float,
                        omega_max: float, u_max: float, z_min: float, z_max: float, cone_angle: float,
                        c: float, closest: float = 1e-9) -> np.ndarray:
    """Upper bound of Lc over every point a UAV in ``states`` (M) can reach ``delays``
    (F,) [s] later, towards ``targets`` (F, H, 3): (M, F, H).

    In a time d the UAV's displacement is a positive combination of headings within
    omega_max d of its heading, at most v_max d long: it lies in the circular sector
    of that radius and half-angle (the disc once the half-angle reaches pi/2), and its
    altitude in [max(z_min, z - u_max d), min(z_max, z + u_max d)].  A target that no
    such point has in its cone (5) gets -c (unseen, exactly); any other gets 1/d_min,
    d_min being the least distance from that set to the target (no sight line can be
    closer), at least ``closest`` [m] (``Targets.with_closest``; the floor 1e-9 of
    ``objective.qos`` by default).
    """
    d = np.asarray(delays, dtype=float)[None, :, None]                  # (1, F, 1)
    x, y, z = (a[:, None, None] for a in (states.x, states.y, states.z))
    heading = states.heading[:, None, None]
    tx, ty, tz = targets[None, ..., 0], targets[None, ..., 1], targets[None, ..., 2]
    radius = v_max * d
    half = omega_max * d
    dx, dy = tx - x, ty - y
    rho = np.hypot(dx, dy)
    off = np.abs(np.angle(np.exp(1j * (np.arctan2(dy, dx) - heading))))  # angle from the heading, [0, pi]
    inside = (off <= half) | (half >= np.pi / 2)
    near = np.where(inside, np.maximum(rho - radius, 0.0), 0.0)
    if not inside.all():  # distance to the nearer edge of the sector (a segment from the UAV)
        edge = np.minimum(_segment_distance(dx, dy, heading + half, radius),
                          _segment_distance(dx, dy, heading - half, radius))
        near = np.where(inside, near, edge)
    z_hi = np.minimum(z_max, z + u_max * d)
    z_lo = np.maximum(z_min, z - u_max * d)
    possible = near <= (z_hi - tz) * np.tan(cone_angle / 2)
    d_min = np.hypot(near, np.maximum(z_lo - tz, 0.0))
    return np.where(possible, 1.0 / np.maximum(d_min, max(closest, 1e-9)), -c)


def _segment_distance(px, py, angle, length):
    """Distance from points (px, py) to the segment from the origin along ``angle``."""
    ux, uy = np.cos(angle), np.sin(angle)
    along = np.clip(px * ux + py * uy, 0.0, length)
    return np.hypot(px - along * ux, py - along * uy)


#: leaves materialised at once by ``QosTable.weighted`` (bounds its temporary memory)
WEIGHTED_ROWS = 1 << 14


@dataclass(frozen=True, eq=False)
class QosTable:
    """The QoS of n nodes towards H hypotheses at S samples [1/m, or -c where not seen],
    held by reference: node l's first P samples are row ``parent[l]`` of ``prefix``
    (m, P, H) (the nodes one level up, shared by their children), its later ones
    ``own[l]`` (n, S - P, H).  A large last level of a tree is held so
    (``MpcTuning.tiered_from``): a leaf stores its last piece's samples, not its whole
    sequence's; so is a large frontier's optimistic extension to the later samples
    (``followed_by``: the frontier's own table is the prefix).  With P = 0 (``whole``)
    ``own`` is the whole table.

    The compiled kernels take ``kernel``: (None, None, own) for a whole table, else
    (prefix, parent, own), read as ``prefix[parent[l], s]`` for s < P and
    ``own[l, s - P]`` after; numba compiles each kernel once for each form."""

    prefix: np.ndarray
    parent: np.ndarray
    own: np.ndarray

    @classmethod
    def whole(cls, q: np.ndarray) -> "QosTable":
        """A table of one tier (n, S, H)."""
        return cls(np.zeros((0, 0, q.shape[2])), np.zeros(0, dtype=np.intp), q)

    @classmethod
    def below(cls, prefix: np.ndarray, parent: np.ndarray, own: np.ndarray) -> "QosTable":
        """Children's table: their parents' QoS ``prefix`` (m, P, H) (of one tier), each
        child's parent row ``parent`` (n,) and its own samples ``own`` (n, S - P, H)."""
        if prefix.shape[1] == 0:
            return cls.whole(own)
        return cls(prefix, np.asarray(parent, dtype=np.intp), own)

    @property
    def shape(self) -> tuple[int, int, int]:
        n, later, H = self.own.shape
        return n, self.prefix.shape[1] + later, H

    @property
    def tiered(self) -> bool:
        """Whether the table holds samples by reference (P > 0)."""
        return self.prefix.shape[1] > 0

    @cached_property
    def kernel(self) -> tuple:
        """What the compiled kernels read (class docstring; contiguous arrays)."""
        own = np.ascontiguousarray(self.own, dtype=float)
        if not self.tiered:
            return None, None, own
        return np.ascontiguousarray(self.prefix, dtype=float), np.ascontiguousarray(self.parent, dtype=np.intp), own

    def kernel_as_tiered(self) -> tuple:
        """``kernel`` in the form by reference, also for a whole table (no sample held by
        the parents; for searches over several tables, which take one form)."""
        if self.tiered:
            return self.kernel
        return np.zeros((1, 0, self.own.shape[2])), np.zeros(len(self.own), dtype=np.intp), self.kernel[2]

    def row(self, node: int) -> np.ndarray:
        """One node's QoS (S, H) (a copy)."""
        if not self.tiered:
            return self.own[node].copy()
        return np.concatenate([self.prefix[self.parent[node]], self.own[node]])

    def full(self, rows=slice(None)) -> np.ndarray:
        """Some nodes' QoS as one array (n, S, H) (materialised: for small tables and tests)."""
        if not self.tiered:
            return self.own[rows]
        return np.concatenate([self.prefix[self.parent[rows]], self.own[rows]], axis=1)

    def rows(self, rows) -> "QosTable":
        """The table of some of its nodes (indices or a slice), the prefix shared."""
        if not self.tiered:
            return QosTable(self.prefix, self.parent, self.own[rows])
        return QosTable(self.prefix, self.parent[rows], self.own[rows])

    def extended(self, later: np.ndarray) -> "QosTable":
        """The same nodes with QoS at further samples appended (n, S', H), whole (a table by
        reference covers every sample: nothing is appended to it)."""
        if later.shape[1] == 0:
            return self
        return QosTable.whole(np.concatenate([self.full(), later], axis=1))

    def followed_by(self, later: np.ndarray) -> "QosTable":
        """The same nodes with QoS at further samples ``later`` (n, S', H) appended, by
        reference: this table (whole) is the prefix and each node its own parent, so that
        its samples are not copied."""
        if later.shape[1] == 0:
            return self
        if self.tiered:
            raise ValueError("a table by reference covers every sample: nothing follows it")
        return QosTable(self.own, np.arange(len(self.own), dtype=np.intp), later)

    def weighted(self, w: np.ndarray) -> np.ndarray:
        """sum_s w_s q[l, s, h] per node (n, H), as ``np.einsum("nsh,s->nh")`` of the whole
        table computes it (the same sums, bit for bit), a block of rows at a time."""
        if not self.tiered:
            return np.einsum("nsh,s->nh", self.own, w)
        n, _, H = self.shape
        if H > 1:  # einsum adds the samples in order for each (l, h) then: the compiled sums do too
            return weighted_sums(*self.kernel, np.asarray(w, dtype=float))
        out = np.empty((n, H))
        for lo in range(0, n, WEIGHTED_ROWS):
            hi = min(lo + WEIGHTED_ROWS, n)
            out[lo:hi] = np.einsum("nsh,s->nh", self.full(slice(lo, hi)), w)
        return out


def optimistic_qos(qos: QosTable, ends: UavState, times: np.ndarray, targets: Targets,
                   problem: PlanningProblem) -> QosTable:
    """Nodes' QoS at the samples so far (n, P, H), extended to all samples (n, S, H) by
    ``later_qos`` (whole)."""
    if qos.shape[1] == len(times):
        return qos
    return qos.extended(later_qos(qos.shape[1], ends, times, targets, problem))


def later_qos(done: int, ends: UavState, times: np.ndarray, targets: Targets, problem: PlanningProblem) -> np.ndarray:
    """``reachable_qos_bound`` (compiled) at the samples after the first ``done`` (n, S - done,
    H), from nodes' end states (at the time of sample ``done``)."""
    sc = problem
    start = times[done - 1] if done else 0.0
    return reachable_qos(ends.x, ends.y, ends.z, ends.heading, np.ascontiguousarray(times[done:] - start),
                         np.ascontiguousarray(targets.positions[done:]), sc.limits.v_max, sc.limits.omega_max,
                         sc.limits.u_max, sc.constraints.z_min, sc.constraints.z_max, float(np.tan(sc.cone_angle / 2)),
                         sc.objective.c, targets.closest)
