"""Joint branch and bound over the UAVs' trees (see ``mpc``'s module docstring): the bounds' terms
of each tree, the incumbent, the UAV order, and the call into the compiled ``branch_and_bound.joint_search``;
``NodeBound``, the filter that cuts the trees while they grow.
"""

from __future__ import annotations

import copy
import functools
import math

import numpy as np

from ....model.objective import aggregate_flat, combine
from ....model.uav import UavState, pair_substeps
from ...base import PlanningProblem
from ..bounds.objective import bound_values, exact_values
from ..bounds.reachable import optimistic_qos
from ..bundles import Fixed, Free, Groups, Rows, Separation, Trees, Weights, plain
from ..constraints import leaves_separated
from ..hypotheses import Targets
from ..qos_table import QosTable
from ..tree.builder import TreeBuilder, UavTree, pieces_of
from ..tuning import DEFAULT_TUNING, MpcTuning
from .branch_and_bound import best_responses, joint_search
from .groups import tree_aggregates, tree_groups
from .two_trees import pair_search


def tie_tolerance(value):
    """Values closer than this to ``value`` are ties (1e-12 relative: absorbs the round-off
    between a bound and the value it bounds)."""
    return 1e-12 * (1.0 + np.abs(value))


class JointSearch:
    """Branch and bound over the UAVs' trees (see the module docstring)."""

    def __init__(self, trees: list[UavTree], targets: Targets, weights: np.ndarray, problem: PlanningProblem,
                 start: list[int], tuning: MpcTuning = DEFAULT_TUNING) -> None:
        """``start``: per UAV, the leaf of a feasible joint solution the incumbent starts from;
        ``tuning``: ``share_siblings`` and ``pair_search_from`` are read."""
        self.trees, self.targets, self.problem, self.start = list(trees), targets, problem, start
        self.tuning = tuning
        self.w = weights  # (S,) sample weights [s]
        self._weights: tuple | None = None  # ``weights()``
        self.agg = problem.objective.aggregation
        self.beta, self.gamma = problem.objective.beta, problem.objective.gamma
        self.c = problem.objective.c
        # per UAV: what it subtracts from (7) on its own (gamma effort + terminal term) and
        # what the bounds need of its tree (``_aggregate``)
        self.cost, self.pairwise, self.q_max, self.b_max, self.e_min, self.alone, self.gain_max, self.own_max = (
            [list(x) for x in zip(*[self._aggregate(t) for t in trees])] if trees else [[] for _ in range(8)])
        self.best_value = -np.inf
        self.best: tuple[int, ...] | None = None
        self._static: list[np.ndarray | None] | None = None  # ``static_bounds`` per UAV
        self._free_cache: dict[tuple[int, ...], tuple] = {}
        self._group_cache: dict[int, tuple] = {}  # ``tree_groups`` per UAV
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
        cost = np.asarray(t.cost(self.gamma), dtype=float)
        S, H = t.leaf_qos.shape[1:]
        if len(cost) == 0:
            L = len(self.targets.starts)
            return (cost, np.zeros((0, H)), np.full((S, H), -np.inf), np.full(H, -np.inf), 0.0, np.zeros(L),
                    np.zeros(L), -np.inf)
        # the pairwise terms in the same pass (einsum's bits when H > 1, ``tree_aggregates``)
        p = t.leaf_qos.weighted(self.w) if H == 1 else np.zeros((0, H))
        q_max, b_max, e_min, alone, gain, own, p = tree_aggregates(
            *t.leaf_qos.kernel, p, cost, np.asarray(self.w, dtype=float),
            self.targets.starts.astype(np.intp), self.targets.weights.astype(float), self.agg == "worst", self.beta,
            self.c)
        return cost, p, q_max, b_max, float(e_min), alone, gain, float(own)

    def replace_tree(self, i: int, tree: UavTree) -> None:
        """UAV i's tree replaced (a grown frontier), its aggregates recomputed (the old
        tree's per-leaf arrays released first)."""
        self.release(i)
        self.trees[i] = tree
        for name, value in zip(("cost", "pairwise", "q_max", "b_max", "e_min", "alone", "gain_max", "own_max"),
                               self._aggregate(tree)):
            getattr(self, name)[i] = value
        self._free_cache = {}
        self._static = None
        self._group_cache.pop(i, None)

    def best_per_vehicle(self, b: np.ndarray) -> np.ndarray:
        """max over each vehicle's hypotheses: (..., H) -> (..., L)."""
        if len(self.targets.starts) == 0:
            return np.zeros(b.shape[:-1] + (0,))
        return np.maximum.reduceat(b, self.targets.starts, axis=-1)

    def per_vehicle(self, V: np.ndarray, B: np.ndarray):
        return aggregate_flat(V, B, self.targets.starts, self.targets.weights, self.agg)

    def terms(self, trees: list[UavTree], leaves) -> tuple[float, float, float]:
        """The three terms of (7) (coverage, pairwise, energy) of the leaves ``leaves`` of
        ``trees`` (one per UAV, in the same order)."""
        rows = [trees[i].leaf_qos.row(leaf) for i, leaf in enumerate(leaves)]
        q = np.max(rows, axis=0)
        V = np.einsum("sh,s->h", q, self.w)
        B = np.sum([np.einsum("sh,s->h", row, self.w) for row in rows], axis=0)
        Vj, Bj = self.per_vehicle(V, B)
        effort = sum(trees[i].leaf_effort[leaf] for i, leaf in enumerate(leaves))
        t = combine(Vj, Bj, effort, self.beta, self.gamma)
        return float(t.coverage), float(t.pairwise), float(t.energy)

    def values(self, assignment: list, m: int, cands: np.ndarray) -> np.ndarray:
        """Upper bounds of (7) for candidate leaves ``cands`` of UAV m, the other UAVs
        fixed to ``assignment[i]`` or free where that is None (exact when none is free):
        ``tests/references.py: search_values_reference`` computed by the compiled kernels."""
        fixed = [(i, leaf) for i, leaf in enumerate(assignment) if i != m and leaf is not None]
        free = [i for i, leaf in enumerate(assignment) if i != m and leaf is None]
        if not free:
            return self.exact(fixed, m, cands)
        qp, par, q = self.trees[m].leaf_qos.kernel
        return bound_values(*plain(self._fixed_terms(fixed), self._free_terms(tuple(free)), qp, par,
                                   Rows(q, self.pairwise[m], self.cost[m]), np.asarray(cands, dtype=np.intp),
                                   self.weights()))

    def weights(self) -> tuple:
        """(7)'s ``bundles.Weights`` as the kernels take them (a plain tuple, made once; gamma 1:
        the costs hold gamma effort)."""
        if self._weights is None:
            self._weights = plain(Weights(np.asarray(self.w, dtype=float), self.targets.starts.astype(np.intp),
                                          self.targets.weights.astype(float), self.agg == "worst", self.beta, 1.0,
                                          self.c))[0]
        return self._weights

    def _fixed_terms(self, fixed) -> Fixed:
        """What fixed UAVs ((uav, leaf) pairs) contribute: their max QoS (S, H) (-inf if
        none), summed pairwise terms (H,), summed cost."""
        S, H = self.trees[0].leaf_qos.shape[1:]
        q_fix, b_fix, e_fix = np.full((S, H), -np.inf), np.zeros(H), 0.0
        for i, leaf in fixed:
            q_fix = np.maximum(q_fix, self.trees[i].leaf_qos.row(leaf))
            b_fix = b_fix + self.pairwise[i][leaf]
            e_fix += float(self.cost[i][leaf])
        return Fixed(q_fix, b_fix, e_fix)

    def _free_terms(self, free: tuple[int, ...]):
        """What a set of free UAVs contributes to the bounds (cached: the search asks for
        few distinct sets)."""
        if free not in self._free_cache and len(free) == 1:  # the same values as below, without the lists
            (f,) = free
            gains = 0 + self.gain_max[f]
            alone = self.alone[f] + gains - self.gain_max[f] if len(self.targets.starts) else np.zeros(0)
            self._free_cache[free] = Free(self.q_max[f], self.b_max[f].copy(), float(0 + self.e_min[f]),
                                          np.asarray(alone, dtype=float), float(0 + self.own_max[f]))
        if free not in self._free_cache:  # elementwise in the order of ``free`` (np.max's and np.sum's values)
            q_free = functools.reduce(np.maximum, [self.q_max[i] for i in free])
            b_free = functools.reduce(np.add, [self.b_max[i] for i in free])
            e_free = float(sum(self.e_min[i] for i in free))
            if len(self.targets.starts):
                gains = sum(self.gain_max[i] for i in free)
                alone = functools.reduce(np.minimum, [self.alone[f] + gains - self.gain_max[f] for f in free])
            else:
                alone = np.zeros(0)
            own_free = float(sum(self.own_max[i] for i in free))
            self._free_cache[free] = Free(q_free, b_free, e_free, np.asarray(alone, dtype=float), own_free)
        return self._free_cache[free]

    def exact(self, fixed: list, m: int, cands: np.ndarray) -> np.ndarray:
        """(7) for candidates of UAV m with every other UAV fixed (compiled kernel)."""
        qp, par, q = self.trees[m].leaf_qos.kernel
        return exact_values(*plain(self._fixed_terms(fixed), qp, par, Rows(q, self.pairwise[m], self.cost[m]),
                                   np.asarray(cands, dtype=np.intp), self.weights()))

    def incumbent(self, rounds: int = 4) -> None:
        """A good feasible solution to bound against: best responses from ``start``.

        Each UAV in turn takes its best sequence given the others' (feasible for (3)
        against them); repeated until nothing changes, at most ``rounds`` times (0: the
        start itself).  ``start`` is feasible (hovering for all, or a shorter horizon's
        solution followed by hovering), so this always yields a solution.  Compiled, one
        call (``branch_and_bound.best_responses``; ``tests/test_core.py`` holds it to the plain loop,
        one candidate at a time).
        """
        value, best, expanded, checked = best_responses(*plain(
            self._leaf_arrays(), np.asarray(self.start, dtype=np.intp), int(rounds), self.weights(), self._separation(),
            int(self.expanded), int(self.checked)))
        self.expanded, self.checked = int(expanded), int(checked)
        self.best_value, self.best = float(value), tuple(int(x) for x in best)

    def _separation(self) -> Separation:
        """How the compiled searches check (3)."""
        return Separation(self.problem.planner.h, self.n_pair, self.problem.constraints.safe_distance)

    def _leaf_arrays(self) -> Trees:
        """What the compiled searches read of the UAVs' leaves, as tuples over the UAVs (in
        this search's order): QoS tables (``qos_table.QosTable.kernel``, every one in the form by
        reference when any is), pairwise terms, costs, pieces (``builder.pieces_of``); then the
        input table and the number of leaves per UAV."""
        tiered = any(t.leaf_qos.tiered for t in self.trees)
        tables = [t.leaf_qos.kernel_as_tiered() if tiered else t.leaf_qos.kernel for t in self.trees]
        return Trees(*(tuple(a[i] for a in tables) for i in range(3)), tuple(self.pairwise),
                     tuple(np.asarray(x, dtype=float) for x in self.cost), tuple(pieces_of(t) for t in self.trees),
                     self.trees[0].inputs, np.array([len(t.leaf_effort) for t in self.trees], dtype=np.intp))

    def separated_from(self, uavs: list[int], leaves: list[int], m: int, cands: np.ndarray) -> np.ndarray:
        """(3) between candidate leaves of UAV m and UAVs ``uavs`` at ``leaves``, along all N pieces
        (compiled kernel, the same decision as ``uav.separation_ok``)."""
        ok = np.ones(len(cands), dtype=bool)
        c = self.problem.constraints
        tm = self.trees[m]
        for i, leaf in zip(uavs, leaves):  # each candidate against the UAVs in turn, up to its first failure
            alive = np.flatnonzero(ok)
            if len(alive) == 0:
                break
            self.checked += len(alive)
            ok[alive] = leaves_separated(*pieces_of(tm), np.asarray(cands[alive], dtype=np.intp),
                                         *pieces_of(self.trees[i]), leaf, tm.inputs, self.problem.planner.h,
                                         self.n_pair, c.safe_distance)
        return ok

    def release(self, i: int) -> None:
        """Drop UAV i's tree and the per-leaf arrays computed from it, keeping its aggregates
        (the other UAVs' bounds stay valid): memory is freed until ``replace_tree(i, ...)``,
        and nothing may read UAV i's leaves in between."""
        self.trees[i] = None
        self.cost[i] = self.pairwise[i] = None
        self._group_cache.pop(i, None)
        self._static = None

    def permuted(self, order: list[int]) -> "JointSearch":
        """The same search with the UAVs taken in ``order`` (per-UAV data reordered, the
        incumbent and counters kept)."""
        other = copy.copy(self)
        for name in ("trees", "start", "cost", "pairwise", "q_max", "b_max", "e_min", "alone", "gain_max", "own_max"):
            setattr(other, name, [getattr(self, name)[i] for i in order])
        other._static = None if self._static is None else [self._static[i] for i in order]
        other.best = None if self.best is None else tuple(self.best[i] for i in order)
        other._free_cache = {}
        other._group_cache = {}
        return other

    def static_bounds(self, i: int) -> np.ndarray:
        """The bound of each of UAV i's sequences with every other UAV free (kept until a tree
        changes)."""
        K = len(self.trees)
        if self._static is None:
            self._static = [None] * K
        if self._static[i] is None:
            self._static[i] = self.values([None] * K, i, np.arange(len(self.trees[i].leaf_effort)))
        return self._static[i]

    def _mostly_surviving(self, i: int) -> bool:
        """Whether at least ``MpcTuning.pair_search_from`` of UAV i's sequences have a bound (every other
        UAV free) that may beat the incumbent, where those bounds are known (False where not)."""
        if self._static is None or self._static[i] is None:
            return False
        floor = self.best_value - self.eps(self.best_value) if self.best is not None else -np.inf
        return bool(np.count_nonzero(self._static[i] >= floor) >= self.tuning.pair_search_from * len(self._static[i]))

    def _groups(self, i: int):
        """``tree_groups`` of UAV i's tree (kept until the tree is replaced)."""
        if i not in self._group_cache:
            t = self.trees[i]
            self._group_cache[i] = tree_groups(t.leaf_nodes, t.leaf_qos, self.pairwise[i],
                                               np.asarray(self.cost[i], dtype=float))
        return self._group_cache[i]

    def run(self) -> None:
        """The joint branch and bound from the incumbent (``branch_and_bound.joint_search``: compiled,
        the UAVs in this search's order, each tree through its groups ``tree_groups``)."""
        K = len(self.trees)
        if K == 0:
            return
        S, H = self.trees[0].leaf_qos.shape[1:]
        groups = [self._groups(i) for i in range(K)]
        n_levels = np.array([len(g[0]) for g in groups], dtype=np.intp)
        maxlev = max(1, int(n_levels.max()))
        level_off = np.zeros((K, maxlev), dtype=np.intp)
        parts = {name: [] for name in ("q", "b", "e", "first", "lo", "hi")}
        total = 0
        width = 1
        root_hi = np.zeros(K, dtype=np.intp)
        for m, (levels, aggs) in enumerate(groups):
            root_hi[m] = len(levels[0][0]) - 1 if len(levels) else len(self.trees[m].leaf_effort)
            width = max(width, int(root_hi[m]))
            for k, ((bounds, lo, hi), (qa, ba, ea)) in enumerate(zip(levels, aggs)):
                level_off[m, k] = total
                total += len(ea)
                parts["q"].append(qa)
                parts["b"].append(ba)
                parts["e"].append(ea)
                parts["first"].append(bounds[:-1])
                parts["lo"].append(lo)
                parts["hi"].append(hi)
                if len(lo):
                    width = max(width, int((hi - lo).max()))
        cat = {name: (np.concatenate(v) if v else None) for name, v in parts.items()}
        if cat["q"] is None:
            cat = {"q": np.zeros((0, S, H)), "b": np.zeros((0, H)), "e": np.zeros(0),
                   "first": np.zeros(0, np.intp), "lo": np.zeros(0, np.intp), "hi": np.zeros(0, np.intp)}
        L = len(self.targets.starts)
        q_free = np.full((K, S, H), -np.inf)
        b_free = np.zeros((K, H))
        e_free = np.zeros(K)
        alone = np.full((K, L), np.inf)
        own_free = np.zeros(K)
        for m in range(K - 1):
            q_free[m], b_free[m], e_free[m], alone[m], own_free[m] = self._free_terms(tuple(range(m + 1, K)))
        have = self.best is not None
        best = np.array(self.best if have else [0] * K, dtype=np.intp)
        share = self.tuning.share_siblings and not self.budget  # (the pair search takes the sibling bounds always)
        groups = Groups(np.ascontiguousarray(cat["q"]), np.ascontiguousarray(cat["b"]), cat["e"].astype(float),
                        cat["first"].astype(np.intp), cat["lo"].astype(np.intp), cat["hi"].astype(np.intp), level_off,
                        n_levels, root_hi)
        args = plain(self._leaf_arrays(), groups, Free(q_free, b_free, e_free, alone, own_free), self.weights(),
                     self._separation(), self.best_value if have else -np.inf, best)
        if share and K == 2 and self._mostly_surviving(0):
            found = pair_search(*args, int(self.expanded), int(self.checked), width)
        else:
            found = joint_search(*args, int(self.budget or 0), int(self.expanded), int(self.checked), width, share)
        value, best, open_bound, expanded, checked, pruned_bound, pruned_sep = found
        self.expanded, self.checked = int(expanded), int(checked)
        self.pruned_bound += int(pruned_bound)
        self.pruned_separation += int(pruned_sep)
        if np.isfinite(value) and (not have or value != self.best_value or tuple(best) != self.best):
            self.best_value, self.best = float(value), tuple(int(x) for x in best)
        self.open_bound = max(self.open_bound, float(open_bound))

    def search_order(self, floor: float | None = None, given: dict[int, int] | None = None) -> list[int]:
        """UAVs sorted by how many of their sequences survive the root bound (every other UAV
        free) against ``floor`` (default: the incumbent's value less the tie tolerance)
        when they are fixed first: fewest first, ties by UAV index.  ``given``: the counts of
        UAVs whose sequences are not built (their bounds are not computed)."""
        if floor is None:
            floor = self.best_value - self.eps(self.best_value)
        given = given or {}
        counts = [given[i] if i in given else int((self.static_bounds(i) >= floor).sum())
                  for i in range(len(self.trees))]
        return sorted(range(len(self.trees)), key=lambda i: (counts[i], i))

    def eps(self, value: float) -> float:
        """Values closer than this are ties (absorbs round-off between bound and value):
        ``tie_tolerance`` on one float, in plain Python (the same IEEE operations)."""
        return 1e-12 * (1.0 + abs(value)) if math.isfinite(value) else 0.0


class NodeBound:
    """A ``build_tree`` node filter: keeps the nodes of UAV m that may lead to a joint
    solution better than ``floor`` (the value of a known feasible solution minus the
    tie tolerance).

    A node's bound is the search's bound with every other UAV free (``values`` with
    no UAV fixed) applied to an optimistic leaf: the node's exact QoS at the samples
    so far, ``reachable_qos_bound`` from its end state at the later ones, its cost
    so far (gamma effort so far and the terminal term's lower bound).  The other UAVs
    enter through ``others``, a search over trees whose leaves dominate theirs (their
    trees themselves, or the optimistic leaves of their trees cut short).  Every term of (7)
    and every bound is non-decreasing in the QoS
    values and non-increasing in cost, so a node's bound is at least that of every
    leaf below it, which is at least the value of every joint solution through it.
    """

    def __init__(self, others: JointSearch, m: int, floor: float, sample_times: np.ndarray) -> None:
        self.search, self.m, self.floor = others, m, floor
        self.times = np.asarray(sample_times, dtype=float)
        self.others = tuple(i for i in range(len(others.trees)) if i != m)

    def bound_terms(self) -> tuple:
        """What the compiled tree kernel (``grow.grow_level``) needs to apply this filter:
        the other UAVs' free terms (neutral without others), the floor, the sample times
        and weights."""
        s = self.search
        S, H = s.targets.positions.shape[:2]
        if self.others:
            free = s._free_terms(self.others)
        else:
            free = (np.full((S, H), -np.inf), np.zeros(H), 0.0, np.full(len(s.targets.starts), np.inf), 0.0)
        return (*free, self.floor, self.times, np.asarray(s.w, dtype=float))

    def __call__(self, k: int, qos: np.ndarray, cost: np.ndarray, ends: UavState, path=None) -> np.ndarray:
        s = self.search
        return self.keeps(optimistic_qos(QosTable.whole(qos), ends, self.times, s.targets, s.problem), cost)

    def keeps(self, qos: QosTable, cost: np.ndarray, pairwise: np.ndarray | None = None) -> np.ndarray:
        """The filter on nodes whose optimistic QoS at all samples (n, S, H) is given (and,
        when known, its pairwise terms (n, H))."""
        return self.bounds(qos, cost, pairwise) >= self.floor

    def bounds(self, qos: QosTable, cost: np.ndarray, pairwise: np.ndarray | None = None) -> np.ndarray:
        """The nodes' bounds (n,) (``keeps`` compares them with the floor)."""
        s = self.search
        if pairwise is None:
            pairwise = qos.weighted(s.w)
        cands = np.arange(len(cost), dtype=np.intp)
        S, H = qos.shape[1:]
        none = Fixed(np.full((S, H), -np.inf), np.zeros(H), 0.0)
        qp, par, q = qos.kernel
        if not self.others:
            bound = exact_values(*plain(none, qp, par, Rows(q, pairwise, cost), cands, s.weights()))
        else:
            bound = bound_values(*plain(none, s._free_terms(self.others), qp, par, Rows(q, pairwise, cost), cands,
                                        s.weights()))
        return bound


def optimistic_frontier(builder: TreeBuilder, times: np.ndarray) -> UavTree:
    """A growing tree's frontier nodes as leaves that dominate every leaf below them:
    QoS extended by ``optimistic_qos``, effort so far (effort only grows) and the terminal
    term's lower bound over their completions."""
    qos = builder.optimistic(times)
    # only the QoS and effort enter the bounds; no separation check is run on a frontier
    return UavTree(builder.path, qos, builder.effort, builder.nodes.T, np.zeros((0, 4)), np.zeros(0, np.intp),
                   builder.inputs_table(), 0, 0, 0, 0, builder.terminal_bound(builder.ends, builder.level))
