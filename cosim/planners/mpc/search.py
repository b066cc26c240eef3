"""Joint branch and bound over the UAVs' trees (see ``mpc``'s module docstring)."""

from __future__ import annotations

import copy
import math

import numpy as np

from ...model.objective import aggregate_flat
from ...model.uav import pair_substeps
from ..base import PlanningProblem
from .kernels import bound_values, exact_values, leaves_separated, reachable_qos
from .tree import Targets, TreeBuilder, UavState, UavTree


def tie_tolerance(value):
    """Values closer than this to ``value`` are ties (1e-12 relative: absorbs the round-off
    between a bound and the value it bounds)."""
    return 1e-12 * (1.0 + np.abs(value))


#: the least number of the last UAV's sequences (surviving the root bound) from which its
#: leaves are bounded group by group (measured: below it the extra passes cost more)
GROUPED_FROM = 20_000


class JointSearch:
    """Branch and bound over the UAVs' trees (see the module docstring)."""

    def __init__(self, trees: list[UavTree], targets: Targets, weights: np.ndarray, problem: PlanningProblem,
                 start: list[int], grouped_from: int = GROUPED_FROM) -> None:
        """``start``: per UAV, the leaf of a feasible joint solution the incumbent starts from;
        ``grouped_from``: see ``last_is_large`` (the tests lower it to cover that path)."""
        self.grouped_from = grouped_from
        self.trees, self.targets, self.problem, self.start = list(trees), targets, problem, start
        self.w = weights  # (S,) sample weights [s]
        self.agg = problem.objective.aggregation
        self.beta, self.gamma = problem.objective.beta, problem.objective.gamma
        self.c = problem.objective.c
        # per UAV: what it subtracts from (7) on its own (gamma effort + terminal term) and
        # what the bounds need of its tree (``_aggregate``)
        self.cost, self.pairwise, self.q_max, self.b_max, self.e_min, self.alone, self.gain_max, self.own_max = (
            [list(x) for x in zip(*[self._aggregate(t) for t in trees])] if trees else [[] for _ in range(8)])
        self.best_value = -np.inf
        self.best: tuple[int, ...] | None = None
        self._static: list[np.ndarray] | None = None
        self._free_cache: dict[tuple[int, ...], tuple] = {}
        self._groups: dict[int, tuple] = {}
        self._large: bool | None = None
        self.budget = problem.planner.max_expanded
        self.n_pair = pair_substeps(problem.planner.h, problem.limits, problem.constraints)
        self.checked = 0  # (3) checks of candidate leaves against fixed ones (work, beside expanded)
        self.open_bound = -np.inf
        self.expanded = 0
        self.pruned_separation = 0
        self.pruned_bound = 0

    def _aggregate(self, t: UavTree) -> tuple:
        """What the bounds need of one UAV's tree, over its leaves: their cost (gamma
        effort + terminal term, (n,)); pairwise terms b_i (n, H); elementwise QoS maxima
        (S, H), pairwise maxima (H,), cost minimum; the best it achieves alone for each
        vehicle's coverage term (L,); the most it can add to a vehicle's term on top of
        any other view (L,); the best of its own separable part, max over leaves of
        beta sum_j max_r b_i[j, r] - cost_i."""
        cost = t.cost(self.gamma)
        p = np.einsum("nsh,s->nh", t.leaf_qos, self.w)
        alone = self.per_vehicle(p, p)[0].max(axis=0) if len(p) else np.zeros(0)
        gain = self.best_per_vehicle(np.einsum("nsh,s->nh", np.maximum(t.leaf_qos + self.c, 0.0), self.w)).max(axis=0)
        own = float((self.beta * self.best_per_vehicle(p).sum(axis=-1) - cost).max()) if len(cost) else -np.inf
        return cost, p, t.leaf_qos.max(axis=0), p.max(axis=0), cost.min() if len(cost) else 0.0, alone, gain, own

    def replace_tree(self, i: int, tree: UavTree) -> None:
        """UAV i's tree replaced (a grown frontier), its aggregates recomputed."""
        self.trees[i] = tree
        for name, value in zip(("cost", "pairwise", "q_max", "b_max", "e_min", "alone", "gain_max", "own_max"),
                               self._aggregate(tree)):
            getattr(self, name)[i] = value
        self._free_cache = {}
        self._groups = {}
        self._static = None

    def best_per_vehicle(self, b: np.ndarray) -> np.ndarray:
        """max over each vehicle's hypotheses: (..., H) -> (..., L)."""
        if len(self.targets.starts) == 0:
            return np.zeros(b.shape[:-1] + (0,))
        return np.maximum.reduceat(b, self.targets.starts, axis=-1)

    def per_vehicle(self, V: np.ndarray, B: np.ndarray):
        return aggregate_flat(V, B, self.targets.starts, self.targets.weights, self.agg)

    def values(self, assignment: list, m: int, cands: np.ndarray) -> np.ndarray:
        """Upper bounds of (7) for candidate leaves ``cands`` of UAV m, the other UAVs
        fixed to ``assignment[i]`` or free where that is None (exact when none is free):
        ``tests/references.py: search_values_reference`` computed by the compiled kernels."""
        fixed = [(i, leaf) for i, leaf in enumerate(assignment) if i != m and leaf is not None]
        free = [i for i, leaf in enumerate(assignment) if i != m and leaf is None]
        if not free:
            return self.exact(fixed, m, cands)
        tm = self.trees[m]
        return bound_values(*self._fixed_terms(fixed), *self._free_terms(tuple(free)), tm.leaf_qos,
                            self.pairwise[m], self.cost[m], np.asarray(cands, dtype=np.intp),
                            np.asarray(self.w, dtype=float), self.targets.starts, self.targets.weights,
                            self.agg == "worst", self.beta, 1.0, self.c)

    def _fixed_terms(self, fixed) -> tuple[np.ndarray, np.ndarray, float]:
        """What fixed UAVs ((uav, leaf) pairs) contribute: their max QoS (S, H) (-inf if
        none), summed pairwise terms (H,), summed cost."""
        S, H = self.trees[0].leaf_qos.shape[1:]
        q_fix, b_fix, e_fix = np.full((S, H), -np.inf), np.zeros(H), 0.0
        for i, leaf in fixed:
            q_fix = np.maximum(q_fix, self.trees[i].leaf_qos[leaf])
            b_fix = b_fix + self.pairwise[i][leaf]
            e_fix += float(self.cost[i][leaf])
        return q_fix, b_fix, e_fix

    def _free_terms(self, free: tuple[int, ...]):
        """What a set of free UAVs contributes to the bounds (cached: the search asks for
        few distinct sets)."""
        if free not in self._free_cache:
            q_free = np.max([self.q_max[i] for i in free], axis=0)
            b_free = np.sum([self.b_max[i] for i in free], axis=0)
            e_free = float(sum(self.e_min[i] for i in free))
            if len(self.targets.starts):
                gains = sum(self.gain_max[i] for i in free)
                alone = np.min([self.alone[f] + gains - self.gain_max[f] for f in free], axis=0)
            else:
                alone = np.zeros(0)
            own_free = float(sum(self.own_max[i] for i in free))
            self._free_cache[free] = (q_free, b_free, e_free, np.asarray(alone, dtype=float), own_free)
        return self._free_cache[free]

    def exact(self, fixed: list, m: int, cands: np.ndarray) -> np.ndarray:
        """(7) for candidates of UAV m with every other UAV fixed (compiled kernel)."""
        tm = self.trees[m]
        return exact_values(*self._fixed_terms(fixed), tm.leaf_qos, self.pairwise[m], self.cost[m],
                            np.asarray(cands, dtype=np.intp), np.asarray(self.w, dtype=float),
                            self.targets.starts, self.targets.weights, self.agg == "worst", self.beta, 1.0)

    def incumbent(self, rounds: int = 4) -> None:
        """A good feasible solution to bound against: best responses from ``start``.

        Each UAV in turn takes its best sequence given the others' (feasible for (3)
        against them); repeated until nothing changes.  ``start`` is feasible (hovering
        for all, or a shorter horizon's optimum followed by hovering), so this always
        yields a solution.
        """
        K = len(self.trees)
        current = [self.start[i] for i in range(K)]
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
        c = self.problem.constraints
        tm = self.trees[m]
        for i, leaf in zip(uavs, leaves):
            alive = np.flatnonzero(ok)
            if len(alive) == 0:
                break
            ti = self.trees[i]
            self.checked += len(alive)
            ok[alive] = leaves_separated(tm.leaf_starts, tm.leaf_inputs, np.asarray(cands[alive], dtype=np.intp),
                                         ti.leaf_starts[leaf], ti.leaf_inputs[leaf], self.problem.planner.h,
                                         self.n_pair, c.safe_distance)
        return ok

    def beats(self, bound: float, fixed: list[int], idx: int) -> bool:
        """Whether a branch (``fixed`` then ``idx``) with this bound may still hold a better
        solution (or an equal one that wins the tie).  Plain floats: called per candidate."""
        best = self.best_value
        if abs(bound - best) <= self.eps(bound):
            return self._smaller(fixed + [idx])
        return bound > best

    def permuted(self, order: list[int]) -> "JointSearch":
        """The same search with the UAVs taken in ``order`` (per-UAV data reordered, the
        incumbent and counters kept)."""
        other = copy.copy(self)
        for name in ("trees", "start", "cost", "pairwise", "q_max", "b_max", "e_min", "alone", "gain_max", "own_max"):
            setattr(other, name, [getattr(self, name)[i] for i in order])
        other._static = [self.static_bounds()[i] for i in order]
        other.best = tuple(self.best[i] for i in order)
        other._free_cache = {}
        other._groups = {}
        other._large = None
        return other

    def static_bounds(self) -> list[np.ndarray]:
        """Per UAV, the bound of each of its sequences with every other UAV free."""
        if self._static is None:
            K = len(self.trees)
            self._static = [self.values([None] * K, i, np.arange(len(t.leaf_effort))) for i, t in enumerate(self.trees)]
        return self._static

    def out_of_budget(self, bound: float) -> bool:
        """Whether the node budget is spent; then ``bound`` stays open (for the gap)."""
        if self.budget and self.expanded + self.checked >= self.budget:
            self.open_bound = max(self.open_bound, bound)
            return True
        return False

    def last_is_large(self) -> bool:
        """Whether the last UAV has so many sequences still worth evaluating that bounding
        it group by group (18 or so kernel passes per candidate before it) pays off."""
        if self._large is None:
            floor = self.best_value - self.eps(self.best_value)
            self._large = int((self.static_bounds()[-1] >= floor).sum()) >= self.grouped_from
        return self._large

    def groups(self, i: int) -> tuple[np.ndarray, list[tuple]]:
        """UAV i's leaves grouped by their first input (group index per leaf), and each
        group's terms for the bounds as the only free UAV (cached)."""
        if i not in self._groups:
            tree = self.trees[i]
            first = tree.leaf_nodes[0] if len(tree.leaf_nodes) else np.zeros(len(tree.leaf_effort), dtype=np.intp)
            terms = []
            for g in range(int(first.max()) + 1 if len(first) else 0):
                rows = np.flatnonzero(first == g)
                if len(rows) == 0:
                    terms.append(None)
                    continue
                _, _, q_max, b_max, e_min, alone, _, own = self._aggregate(tree.rows(rows))
                terms.append((q_max, b_max, float(e_min), np.asarray(alone, dtype=float), own))
            self._groups[i] = (first, terms)
        return self._groups[i]

    def group_bounds(self, fixed: list[int], m: int, cands: np.ndarray) -> np.ndarray:
        """For candidates of UAV m = K - 2 with UAVs 0..m-1 fixed: the bound with the last
        UAV restricted to each group of its leaves (G, n) (-inf for empty groups)."""
        K = len(self.trees)
        first, terms = self.groups(K - 1)
        tm = self.trees[m]
        q_fix, b_fix, e_fix = self._fixed_terms(list(enumerate(fixed)))
        out = np.full((len(terms), len(cands)), -np.inf)
        for g, t in enumerate(terms):
            if t is not None:
                out[g] = bound_values(q_fix, b_fix, e_fix, *t, tm.leaf_qos, self.pairwise[m], self.cost[m],
                                      np.asarray(cands, dtype=np.intp), np.asarray(self.w, dtype=float),
                                      self.targets.starts, self.targets.weights, self.agg == "worst", self.beta,
                                      1.0, self.c)
        return out

    def run(self, fixed: list[int], allowed: np.ndarray | None = None) -> None:
        """Extend the partial assignment ``fixed`` (UAVs 0..m-1) by UAV m; ``allowed``
        (for the last UAV): the groups of its leaves still worth evaluating."""
        m = len(fixed)
        K = len(self.trees)
        # a sequence whose bound with every other UAV free is below the best cannot improve it
        static = self.static_bounds()[m]
        floor = self.best_value - self.eps(self.best_value)
        live = static >= floor
        if allowed is not None:
            live &= allowed[self.groups(m)[0]]
        cands = np.flatnonzero(live)
        bounds = self.values(fixed + [None] * (K - m), m, cands)
        self.expanded += len(cands)
        grouped = None
        if m == K - 2 and len(cands) and self.last_is_large():  # tighter: the last UAV group by group
            grouped = self.group_bounds(fixed, m, cands)
            bounds = np.minimum(bounds, grouped.max(axis=0))
        keep = bounds >= floor
        self.pruned_bound += len(static) - int(keep.sum())
        cands, bounds = cands[keep], bounds[keep]
        order = np.lexsort((cands, -bounds))  # best bound first, then lowest index
        cands, bounds = cands[order], bounds[order]
        if grouped is not None:
            grouped = grouped[:, keep][:, order]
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
            if not self.beats(bound, fixed, idx):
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
            if grouped is not None:
                self.run(fixed + [idx], grouped[:, pos] >= self.best_value - self.eps(self.best_value))
            else:
                self.run(fixed + [idx])

    def beats_all(self, bounds: np.ndarray, fixed: list[int], cands: np.ndarray) -> np.ndarray:
        """``beats`` for many candidates of the next UAV at once."""
        tie = np.abs(bounds - self.best_value) <= tie_tolerance(bounds)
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
        """Values closer than this are ties (absorbs round-off between bound and value):
        ``tie_tolerance`` on one float, in plain Python (the same IEEE operations)."""
        return 1e-12 * (1.0 + abs(value)) if math.isfinite(value) else 0.0

    def _smaller(self, prefix: list[int]) -> bool:
        return self.best is None or tuple(prefix) < self.best[:len(prefix)]




class NodeBound:
    """A ``build_tree`` node filter: keeps the nodes of UAV m that may lead to a joint
    solution better than ``floor`` (the value of a known feasible solution minus the
    tie tolerance).

    A node's bound is the search's bound with every other UAV free (``values`` with
    no UAV fixed) applied to an optimistic leaf: the node's exact QoS at the samples
    so far, ``reachable_qos_bound`` from its end state at the later ones, its cost
    so far (gamma effort so far and the terminal term's lower bound).  The other UAVs
    enter through ``others``, a search over trees whose leaves dominate theirs (their
    trees themselves, or the optimistic leaves of their trees cut short).  Every term of (7) and every bound is non-decreasing in the QoS
    values and non-increasing in cost, so a node's bound is at least that of every
    leaf below it, which is at least the value of every joint solution through it.
    """

    def __init__(self, others: JointSearch, m: int, floor: float, sample_times: np.ndarray) -> None:
        self.search, self.m, self.floor = others, m, floor
        self.times = np.asarray(sample_times, dtype=float)
        self.others = tuple(i for i in range(len(others.trees)) if i != m)

    def __call__(self, k: int, qos: np.ndarray, cost: np.ndarray, ends: UavState, path=None) -> np.ndarray:
        s = self.search
        qos = optimistic_qos(qos, ends, self.times, s.targets, s.problem)
        pairwise = np.einsum("nsh,s->nh", qos, s.w)
        cands = np.arange(len(cost), dtype=np.intp)
        S, H = qos.shape[1:]
        if not self.others:
            bound = exact_values(np.full((S, H), -np.inf), np.zeros(H), 0.0, qos, pairwise, cost, cands,
                                 np.asarray(s.w, dtype=float), s.targets.starts, s.targets.weights,
                                 s.agg == "worst", s.beta, 1.0)
        else:
            bound = bound_values(np.full((S, H), -np.inf), np.zeros(H), 0.0, *s._free_terms(self.others), qos,
                                 pairwise, cost, cands, np.asarray(s.w, dtype=float), s.targets.starts,
                                 s.targets.weights, s.agg == "worst", s.beta, 1.0, s.c)
        return bound >= self.floor


def optimistic_qos(qos: np.ndarray, ends: UavState, times: np.ndarray, targets: Targets,
                   problem: PlanningProblem) -> np.ndarray:
    """Nodes' QoS at the samples so far (n, P, H), extended to all samples (n, S, H) by
    ``tree.reachable_qos_bound`` (compiled) from their end states (at the time of sample P)."""
    done = qos.shape[1]
    if done == len(times):
        return qos
    sc = problem
    start = times[done - 1] if done else 0.0
    later = reachable_qos(ends.x, ends.y, ends.z, ends.heading, np.ascontiguousarray(times[done:] - start),
                          np.ascontiguousarray(targets.positions[done:]), sc.limits.v_max, sc.limits.omega_max,
                          sc.limits.u_max, sc.constraints.z_min, sc.constraints.z_max, float(np.tan(sc.cone_angle / 2)),
                          sc.objective.c, targets.closest)
    return np.concatenate([qos, later], axis=1)


def optimistic_frontier(builder: TreeBuilder, times: np.ndarray) -> UavTree:
    """A growing tree's frontier nodes as leaves that dominate every leaf below them:
    QoS extended by ``optimistic_qos``, effort so far (effort only grows) and the terminal
    term's lower bound over their completions."""
    qos = optimistic_qos(builder.qos, builder.ends, times, builder.targets, builder.problem)
    n = len(builder.effort)
    # only the QoS and effort enter the bounds; no separation check is run on a frontier
    return UavTree(builder.path, qos, builder.effort, builder.nodes.T, np.zeros((n, 0, 4)), np.zeros((n, 0, 3)),
                   0, 0, 0, 0, builder.terminal_bound(builder.ends, builder.level))
