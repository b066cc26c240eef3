"""The paper's planner: optimisation procedure OS inside the MPC loop MPC1-MPC3.

OS searches all input sequences of the K UAVs from the quantised set (8),
piecewise constant over N steps of length h, for the one maximising objective (7)
subject to (2), (3), (4) checked continuously along every branch; MPC applies its
first input and re-plans every h.

How the search is organised (exact: it returns the maximum over all feasible
sequences, as a plain exhaustive search would; the test suite checks this):

1. *One tree per UAV.*  Constraints (2) and (4), the camera cone and the line of
   sight depend on one UAV's own trajectory only, so each UAV's tree of b^N
   sequences (b = |set (8)|) is expanded level by level, a node's children only if
   the node's piece keeps (2) and (4) (the paper's Fig. 3 cuts), sharing prefixes:
   b + b^2 + ... + b^N nodes, not b^(NK).  Each node's QoS Lc_ijr towards every
   hypothesis r of every vehicle j is computed at the node's samples.
2. *Joint branch and bound.*  UAVs are fixed one at a time.  For a partial
   assignment, every term of (7) is bounded from above by replacing the free UAVs'
   QoS with their elementwise maxima over their feasible sequences and their
   effort with its minimum (each term is non-decreasing in every QoS value).  A
   branch whose bound is below the best value found is cut; constraint (3) is
   checked for every pair of UAVs before a branch is extended (and, for the last
   UAV, in order of value until the first feasible one).
3. *Ties* are broken deterministically: among sequences of equal value (within
   1e-12 relative, which absorbs round-off) the one whose tuple of per-UAV sequence
   indices is lexicographically smallest wins, a UAV's sequences being numbered
   lexicographically by their inputs' indices in set (8) (``uav.control_set``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..objective import aggregate_flat, combine, qos
from ..scenario import Scenario
from ..terrain import Terrain
from ..uav import (Control, UavState, altitude_ok, control_set, hover_index, state_violations, step,
                   substeps)
from ..visibility import in_cone, lift_to_surface
from . import Observation, PlannerError, PlanResult, SearchCounters
from .kernels import exact_values, leaves_separated, pieces_clear_of_terrain


@dataclass(frozen=True, eq=False)
class Targets:
    """All hypotheses of all vehicles at the objective's samples, flat.

    positions (S, H, 3) [m]; weights (H,); vehicle j's hypotheses are the contiguous
    block starting at ``starts[j]`` (L vehicles, H hypotheses in all).
    """

    positions: np.ndarray
    weights: np.ndarray
    starts: np.ndarray

    @property
    def count(self) -> int:
        return len(self.weights)

    @staticmethod
    def from_observation(obs: Observation) -> "Targets":
        S = len(obs.sample_times)
        blocks = [np.swapaxes(p.positions[:, 1:], 0, 1) for p in obs.predictions]  # (S, n_j, 3)
        positions = np.concatenate(blocks, axis=1) if blocks else np.zeros((S, 0, 3))
        weights = np.concatenate([np.maximum(p.weights, 0.0) for p in obs.predictions]) if blocks else np.zeros(0)
        counts = [p.count for p in obs.predictions]
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.intp) if counts else np.zeros(0, np.intp)
        return Targets(positions, weights, starts)


@dataclass(frozen=True, eq=False)
class UavTree:
    """The feasible part of one UAV's tree after N levels.

    Per leaf (a feasible sequence of N inputs): its control indices (n, N), its
    QoS towards every hypothesis at every sample (n, S, H), its integrated effort
    [(m/s + rad/s) s] (n,), and, per level, the index of its node at that level
    (N, n).  For the checks of (3), each leaf's piece start states (n, N, 4: x, y, z,
    heading) and inputs (n, N, 3: v, omega, u).
    """

    leaf_controls: np.ndarray
    leaf_qos: np.ndarray
    leaf_effort: np.ndarray
    leaf_nodes: np.ndarray
    leaf_starts: np.ndarray
    leaf_inputs: np.ndarray
    expanded: int
    pruned_altitude: int
    pruned_terrain: int


def node_qos(positions: np.ndarray, targets: np.ndarray, terrain: Terrain, cone_angle: float, c: float):
    """Lc of observers (M, 3) towards targets (H, 3): (M, H).

    Each distinct pair of positions is evaluated once: hypotheses coincide until
    their routes branch, and tree nodes coincide when their climb inputs differ
    only in order (same x, y and the same sum of climbs).
    """
    if len(targets) == 0:
        return np.zeros((len(positions), 0))
    observers, back = unique_rows(positions)
    return _qos_unique(observers, targets, terrain, cone_angle, c)[back]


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


def _qos_unique(positions: np.ndarray, targets: np.ndarray, terrain: Terrain, cone_angle: float, c: float):
    unique, inverse = unique_rows(targets)
    cone = in_cone(positions, unique, cone_angle)
    distance = np.linalg.norm(positions[:, None, :] - unique[None, :, :], axis=-1)
    seen = np.zeros_like(cone)
    if cone.any():
        lifted = lift_to_surface(unique, terrain)
        i, j = np.nonzero(cone)
        seen[i, j] = terrain.line_of_sight(positions[i], lifted[j])
    return qos(seen, distance, c)[:, inverse]


def build_tree(start: UavState, controls: Control, scenario: Scenario, terrain: Terrain, targets: Targets,
               n_sub: int) -> UavTree:
    """Expand one UAV's tree level by level, cutting nodes that break (2) or (4)."""
    h, N, sps = scenario.planner.h, scenario.planner.N, scenario.planner.samples_per_step
    b = len(controls.v)
    offsets = h * np.arange(1, sps + 1) / sps
    parents = UavState(*(np.atleast_1d(a).astype(float) for a in (start.x, start.y, start.z, start.heading)))
    parent_qos = np.zeros((1, 0, targets.count))
    parent_effort = np.zeros(1)
    parent_path = np.zeros((1, 0), dtype=np.intp)
    parent_nodes = np.zeros((1, 0), dtype=np.intp)
    level_starts, level_controls = [], []
    expanded = pruned_alt = pruned_ter = 0
    for k in range(N):
        m = len(parents.x)
        rep = np.repeat(np.arange(m), b)
        ctl_idx = np.tile(np.arange(b), m)
        src = parents[rep]
        ctl = controls[ctl_idx]
        ends = step(src, ctl, h)
        alt = altitude_ok(ends, scenario.constraints)
        ter = np.zeros_like(alt)
        idx = np.flatnonzero(alt)
        ter[idx] = pieces_clear_of_terrain(
            np.column_stack([src.x[idx], src.y[idx], src.z[idx], src.heading[idx]]),
            np.column_stack([ctl.v[idx], ctl.omega[idx], ctl.u[idx]]), h, n_sub, terrain.heights,
            float(terrain.x0), float(terrain.y0), float(terrain.dx), float(terrain.dy), terrain.max_slope,
            scenario.constraints.terrain_margin)
        expanded += len(rep)
        pruned_alt += int((~alt).sum())
        pruned_ter += int((alt & ~ter).sum())
        keep = np.flatnonzero(alt & ter)
        src, ctl, ends = src[keep], ctl[keep], ends[keep]
        q = np.empty((len(keep), sps, targets.count))
        for s, off in enumerate(offsets):
            pos = step(src, ctl, off).position() if s < sps - 1 else ends.position()
            q[:, s] = node_qos(pos, targets.positions[k * sps + s], terrain, scenario.cone_angle,
                               scenario.objective.c)
        parent_qos = np.concatenate([parent_qos[rep[keep]], q], axis=1)
        parent_effort = parent_effort[rep[keep]] + h * ctl.effort()
        parent_path = np.concatenate([parent_path[rep[keep]], ctl_idx[keep, None]], axis=1)
        parent_nodes = np.concatenate([parent_nodes[rep[keep]], np.arange(len(keep))[:, None]], axis=1)
        level_starts.append(np.column_stack([src.x, src.y, src.z, src.heading]))
        level_controls.append(np.column_stack([ctl.v, ctl.omega, ctl.u]))
        parents = ends
    nodes = parent_nodes.T
    leaf_starts = np.stack([level_starts[k][nodes[k]] for k in range(N)], axis=1)
    leaf_inputs = np.stack([level_controls[k][nodes[k]] for k in range(N)], axis=1)
    return UavTree(parent_path, parent_qos, parent_effort, nodes.copy(), leaf_starts, leaf_inputs,
                   expanded, pruned_alt, pruned_ter)


class _Search:
    """Branch and bound over the UAVs' trees (see the module docstring)."""

    def __init__(self, trees: list[UavTree], targets: Targets, weights: np.ndarray, scenario: Scenario,
                 hover: list[int], n_sub: int) -> None:
        self.trees, self.targets, self.scenario, self.hover, self.n_sub = trees, targets, scenario, hover, n_sub
        self.w = weights  # (S,) sample weights [s]
        self.agg = scenario.objective.aggregation
        self.beta, self.gamma = scenario.objective.beta, scenario.objective.gamma
        # per UAV: elementwise maxima of QoS over its feasible sequences, and effort minimum
        self.pairwise = [np.einsum("nsh,s->nh", t.leaf_qos, self.w) for t in trees]  # b_i (n, H)
        self.q_max = [t.leaf_qos.max(axis=0) for t in trees]
        self.b_max = [p.max(axis=0) for p in self.pairwise]
        self.e_min = [t.leaf_effort.min() for t in trees]
        # the best a free UAV's own separable part can add: max over its sequences of
        # beta * sum_j max_r b_i[j, r] - gamma * effort_i
        self.c = scenario.objective.c
        # what each UAV alone achieves at best for each vehicle's coverage term (L,)
        self.alone = [self.per_vehicle(p, p)[0].max(axis=0) if len(p) else np.zeros(0) for p in self.pairwise]
        # the most each UAV can add to a vehicle's term on top of any other view (L,)
        self.gain_max = [self.best_per_vehicle(np.einsum("nsh,s->nh", np.maximum(t.leaf_qos + self.c, 0.0),
                                                         self.w)).max(axis=0) for t in trees]
        self.own_max = [float((self.beta * self.best_per_vehicle(p).sum(axis=-1) - self.gamma * t.leaf_effort).max())
                        for p, t in zip(self.pairwise, trees)]
        self.best_value = -np.inf
        self.best: tuple[int, ...] | None = None
        self._static: list[np.ndarray] | None = None
        self.budget = scenario.planner.max_expanded
        self.open_bound = -np.inf
        self.expanded = 0
        self.pruned_separation = 0
        self.pruned_bound = 0

    def best_per_vehicle(self, b: np.ndarray) -> np.ndarray:
        """max over each vehicle's hypotheses: (..., H) -> (..., L)."""
        if len(self.targets.starts) == 0:
            return np.zeros(b.shape[:-1] + (0,))
        return np.maximum.reduceat(b, self.targets.starts, axis=-1)

    def per_vehicle(self, V: np.ndarray, B: np.ndarray):
        return aggregate_flat(V, B, self.targets.starts, self.targets.weights, self.agg)

    def values(self, assignment: list, m: int, cands: np.ndarray) -> np.ndarray:
        """Upper bounds of (7) for candidate leaves ``cands`` of UAV m, the other UAVs
        fixed to ``assignment[i]`` or free where that is None (exact when none is free).

        Three valid bounds, the smallest is kept (each term of (7) is non-decreasing
        in every QoS value, and the aggregations are monotone):
        (a) the free UAVs' QoS replaced by their elementwise maxima, efforts by minima;
        (b) max(a, b) <= b + (a + c)^+ for b >= -c, so each vehicle's term is at most
            what one free UAV f alone achieves for it, plus the most the other free
            UAVs could add on top of any view (their largest sum of (q + c)^+), plus what
            the fixed UAVs add;
        (c) min_r (x_r + y_r) <= min_r x_r + max_r y_r: the free UAVs' pairwise terms
            and efforts bounded together, per UAV.
        """
        trees = self.trees
        S, H = trees[0].leaf_qos.shape[1:]
        fixed = [(i, leaf) for i, leaf in enumerate(assignment) if i != m and leaf is not None]
        free = [i for i, leaf in enumerate(assignment) if i != m and leaf is None]
        if not free:
            return self.exact(fixed, m, cands)
        q_own = trees[m].leaf_qos[cands]                                   # (M, S, H)
        b_own = self.pairwise[m][cands]
        e_own = trees[m].leaf_effort[cands]
        for i, leaf in fixed:
            q_own = np.maximum(q_own, trees[i].leaf_qos[leaf])
            b_own = b_own + self.pairwise[i][leaf]
            e_own = e_own + trees[i].leaf_effort[leaf]
        q = q_own
        B = b_own
        e = e_own
        for i in free:
            q = np.maximum(q, self.q_max[i])
            B = B + self.b_max[i]
            e = e + self.e_min[i]
        V = np.einsum("msh,s->mh", q, self.w)
        Vj, Bj = self.per_vehicle(V, B)
        if free and Vj.shape[-1]:                                          # bound (b)
            gain = np.einsum("msh,s->mh", np.maximum(q_own + self.c, 0.0), self.w)
            extra = self.best_per_vehicle(gain) if self.agg == "worst" else self.per_vehicle(gain, gain)[0]
            # one free UAV f alone, the others' most possible gains on top of it
            gains = sum(self.gain_max[i] for i in free)
            alone = np.min([self.alone[f] + gains - self.gain_max[f] for f in free], axis=0)
            Vj = np.minimum(Vj, alone + extra)
        value = combine(Vj, Bj, e, self.beta, self.gamma).total
        if free:                                                           # bound (c)
            _, Bj_own = self.per_vehicle(V, b_own)
            cover = Vj.min(axis=-1) if Vj.shape[-1] else np.zeros(len(cands))
            other = cover + self.beta * Bj_own.sum(axis=-1) - self.gamma * e_own + sum(self.own_max[i] for i in free)
            value = np.minimum(value, other)
        return value

    def exact(self, fixed: list, m: int, cands: np.ndarray) -> np.ndarray:
        """(7) for candidates of UAV m with every other UAV fixed (compiled kernel)."""
        tm = self.trees[m]
        S, H = tm.leaf_qos.shape[1:]
        q_fix = np.full((S, H), -np.inf)
        b_fix = np.zeros(H)
        e_fix = 0.0
        for i, leaf in fixed:
            q_fix = np.maximum(q_fix, self.trees[i].leaf_qos[leaf])
            b_fix = b_fix + self.pairwise[i][leaf]
            e_fix += float(self.trees[i].leaf_effort[leaf])
        return exact_values(q_fix, b_fix, e_fix, tm.leaf_qos, self.pairwise[m], tm.leaf_effort,
                            np.asarray(cands, dtype=np.intp), np.asarray(self.w, dtype=float),
                            self.targets.starts, self.targets.weights, self.agg == "worst", self.beta, self.gamma)

    def incumbent(self, rounds: int = 4) -> None:
        """A good feasible solution to bound against: best responses from hovering.

        Each UAV in turn takes its best sequence given the others' (feasible for (3)
        against them); repeated until nothing changes.  Hovering for all is feasible,
        so this always yields a solution.
        """
        K = len(self.trees)
        current = [self.hover[i] for i in range(K)]
        value = float(self.values(current, 0, np.array([current[0]]))[0])
        for _ in range(rounds):
            changed = False
            for m in range(K):
                cands = np.arange(len(self.trees[m].leaf_effort))
                vals = self.values(current, m, cands)
                self.expanded += len(cands)
                for idx in np.lexsort((cands, -vals)):
                    if vals[idx] <= value + self.eps(value):
                        break
                    others = [current[i] for i in range(K) if i != m]
                    order = [i for i in range(K) if i != m]
                    if self.separated_from(order, others, m, np.array([idx]))[0]:
                        current[m], value, changed = int(idx), float(vals[idx]), True
                        break
            if not changed:
                break
        self.best_value, self.best = value, tuple(current)

    def separated(self, fixed: list[int], m: int, cands: np.ndarray) -> np.ndarray:
        """(3) between candidates of UAV m and the fixed UAVs 0..m-1."""
        return self.separated_from(list(range(len(fixed))), fixed, m, cands)

    def separated_from(self, uavs: list[int], leaves: list[int], m: int, cands: np.ndarray) -> np.ndarray:
        """(3) between candidate leaves of UAV m and UAVs ``uavs`` at ``leaves``, along all N pieces
        (compiled kernel, the same decision as ``uav.separation_ok``)."""
        ok = np.ones(len(cands), dtype=bool)
        c = self.scenario.constraints
        tm = self.trees[m]
        for i, leaf in zip(uavs, leaves):
            alive = np.flatnonzero(ok)
            if len(alive) == 0:
                break
            ti = self.trees[i]
            ok[alive] = leaves_separated(tm.leaf_starts, tm.leaf_inputs, np.asarray(cands[alive], dtype=np.intp),
                                         ti.leaf_starts[leaf], ti.leaf_inputs[leaf], self.scenario.planner.h,
                                         self.n_sub, c.safe_distance)
        return ok

    def beats(self, bound: float, prefix: list[int]) -> bool:
        """Whether a branch with this bound may still hold a better solution (or an equal one
        that wins the tie)."""
        if abs(bound - self.best_value) <= self.eps(bound):
            return self._smaller(prefix)
        return bound > self.best_value

    def static_bounds(self) -> list[np.ndarray]:
        """Per UAV, the bound of each of its sequences with every other UAV free."""
        if self._static is None:
            K = len(self.trees)
            self._static = [self.values([None] * K, i, np.arange(len(t.leaf_effort))) for i, t in enumerate(self.trees)]
        return self._static

    def out_of_budget(self, bound: float) -> bool:
        """Whether the node budget is spent; then ``bound`` stays open (for the gap)."""
        if self.budget and self.expanded >= self.budget:
            self.open_bound = max(self.open_bound, bound)
            return True
        return False

    def run(self, fixed: list[int]) -> None:
        m = len(fixed)
        K = len(self.trees)
        # a sequence whose bound with every other UAV free is below the best cannot improve it
        static = self.static_bounds()[m]
        floor = self.best_value - self.eps(self.best_value)
        cands = np.flatnonzero(static >= floor)
        bounds = self.values(fixed + [None] * (K - m), m, cands)
        self.expanded += len(cands)
        keep = bounds >= floor
        self.pruned_bound += len(static) - int(keep.sum())
        cands, bounds = cands[keep], bounds[keep]
        order = np.lexsort((cands, -bounds))  # best bound first, then lowest index
        cands, bounds = cands[order], bounds[order]
        if m == K - 1:  # bounds are exact values here: the first feasible candidate that beats the best wins
            start, size = 0, 1
            while start < len(cands):  # growing chunks: the best candidate is usually feasible
                chunk = cands[start:start + size]
                live = self.beats_all(bounds[start:start + size], fixed, chunk)
                stop = not live.all()
                if stop:
                    chunk = chunk[:int(np.argmin(live))]
                feasible = self.separated(fixed, m, chunk) if m > 0 else np.ones(len(chunk), dtype=bool)
                if feasible.any():
                    first = int(np.argmax(feasible))
                    self.pruned_separation += first
                    self.best_value, self.best = float(bounds[start + first]), tuple(fixed + [int(chunk[first])])
                    self.pruned_bound += len(cands) - start - first - 1
                    return
                self.pruned_separation += len(chunk)
                if stop:
                    self.pruned_bound += len(cands) - start - len(chunk)
                    return
                start, size = start + size, min(4 * size, 256)
            return
        feasible = np.ones(len(cands), dtype=bool)
        checked = 0 if m > 0 else len(cands)
        for pos, (idx, bound) in enumerate(zip(cands.tolist(), bounds.tolist())):
            if not self.beats(bound, fixed + [idx]):
                # every later candidate is no better, and no earlier in the tie order
                self.pruned_bound += len(cands) - pos
                return
            if pos >= checked:  # check (3) against the fixed UAVs for the next block at once
                end = min(len(cands), checked + max(8, checked))
                feasible[checked:end] = self.separated(fixed, m, cands[checked:end])
                checked = end
            if not feasible[pos]:
                self.pruned_separation += 1
                continue
            if self.out_of_budget(bound):
                return
            self.run(fixed + [idx])

    def beats_all(self, bounds: np.ndarray, fixed: list[int], cands: np.ndarray) -> np.ndarray:
        """``beats`` for many candidates of the next UAV at once."""
        tie = np.abs(bounds - self.best_value) <= 1e-12 * (1.0 + np.abs(bounds))
        out = bounds > self.best_value
        out &= ~tie
        for k in np.flatnonzero(tie):
            out[k] = self._smaller(fixed + [int(cands[k])])
        return out

    def search_order(self) -> list[int]:
        """UAVs sorted by how many of their sequences survive the root bound against the
        incumbent when they are fixed first (fewest first; ties by UAV index)."""
        floor = self.best_value - self.eps(self.best_value)
        counts = [int((b >= floor).sum()) for b in self.static_bounds()]
        return sorted(range(len(self.trees)), key=lambda i: (counts[i], i))

    def eps(self, value: float) -> float:
        """Values closer than this are ties (absorbs round-off between bound and value)."""
        return 1e-12 * (1.0 + abs(value)) if np.isfinite(value) else 0.0

    def _smaller(self, prefix: list[int]) -> bool:
        return self.best is None or tuple(prefix) < self.best[:len(prefix)]


class MpcPlanner:
    """OS + MPC (the paper's planner): the exact optimum of the quantised problem."""

    name = "mpc"

    def __init__(self, scenario: Scenario, terrain: Terrain) -> None:
        self.scenario = scenario
        self.terrain = terrain
        self.controls = control_set(scenario.limits, scenario.planner.levels)
        self.n_sub = substeps(scenario.planner.h, scenario.limits, scenario.constraints, terrain)

    def plan(self, observation: Observation) -> PlanResult:
        started = time.perf_counter()
        sc = self.scenario
        state = observation.uavs
        broken = state_violations(state, self.terrain, sc.constraints)
        if broken:
            raise PlannerError(f"t={observation.time:.2f} s: current state infeasible: {broken[0]}")
        targets = Targets.from_observation(observation)
        trees = [build_tree(state[i], self.controls, sc, self.terrain, targets, self.n_sub)
                 for i in range(len(state.x))]
        for i, tree in enumerate(trees):
            if len(tree.leaf_effort) == 0:  # cannot happen: hovering keeps a feasible state feasible
                raise PlannerError(f"t={observation.time:.2f} s: UAV {i} has no feasible input sequence")
        hover = [self._hover_leaf(t) for t in trees]
        search = _Search(trees, targets, observation.sample_weights, sc, hover, self.n_sub)
        search.incumbent()
        order = search.search_order()
        if order != sorted(order):
            permuted = _Search([trees[i] for i in order], targets, observation.sample_weights, sc,
                               [hover[i] for i in order], self.n_sub)
            permuted.best_value, permuted.best = search.best_value, tuple(search.best[i] for i in order)
            permuted.expanded = search.expanded
            permuted._static = [search.static_bounds()[i] for i in order]
            permuted.open_bound = search.open_bound
            search = permuted
        search.run([])
        leaves = [0] * len(order)
        for pos, i in enumerate(order):
            leaves[i] = search.best[pos]
        return self._result(trees, search, tuple(leaves), state, started)

    def _hover_leaf(self, tree: UavTree) -> int:
        """The leaf that hovers for all N steps (feasible whenever the start is)."""
        h = hover_index(self.controls)
        rows = np.flatnonzero((tree.leaf_controls == h).all(axis=1))
        if len(rows) == 0:
            raise PlannerError("hovering is infeasible from a feasible state (a bug in the constraint checks)")
        return int(rows[0])

    def _result(self, trees, search: _Search, leaves: tuple[int, ...], state: UavState,
                started: float) -> PlanResult:
        sc = self.scenario
        idx = np.array([trees[i].leaf_controls[leaf] for i, leaf in enumerate(leaves)])  # (K, N)
        seq = self.controls[idx]
        xs = [state]
        for k in range(sc.planner.N):
            xs.append(step(xs[-1], seq[:, k], sc.planner.h))
        predicted = UavState(*(np.stack([getattr(s, f) for s in xs], axis=1) for f in ("x", "y", "z", "heading")))
        terms = self._terms(trees, search, leaves)
        counters = SearchCounters(
            expanded=sum(t.expanded for t in trees) + search.expanded,
            pruned_altitude=sum(t.pruned_altitude for t in trees),
            pruned_separation=search.pruned_separation,
            pruned_terrain=sum(t.pruned_terrain for t in trees),
            pruned_bound=search.pruned_bound,
            wall_time=time.perf_counter() - started)
        gap = max(0.0, search.open_bound - search.best_value)
        return PlanResult(seq, predicted, objective=search.best_value, terms=terms, counters=counters, gap=gap)

    def _terms(self, trees, search: _Search, leaves) -> tuple[float, float, float]:
        q = np.max([trees[i].leaf_qos[leaf] for i, leaf in enumerate(leaves)], axis=0)
        V = np.einsum("sh,s->h", q, search.w)
        B = np.sum([np.einsum("sh,s->h", trees[i].leaf_qos[leaf], search.w) for i, leaf in enumerate(leaves)], axis=0)
        Vj, Bj = search.per_vehicle(V, B)
        effort = sum(trees[i].leaf_effort[leaf] for i, leaf in enumerate(leaves))
        t = combine(Vj, Bj, effort, search.beta, search.gamma)
        return float(t.coverage), float(t.pairwise), float(t.energy)
