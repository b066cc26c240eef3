"""Best response over beams: a good feasible joint plan within a work budget.

The UAVs improve their sequences one at a time given the others' current sequences,
in rounds until no UAV improves: each UAV's tree is grown level by level keeping the
``planner.beam`` nodes with the best upper bound of (7) over their completions (the
other UAVs fixed; the node's exact QoS so far, at later samples the best QoS from
anywhere it can reach by then, its effort so far), plus the hovering sequence and,
when given, the previous plan shifted by one step and extended by hovering (warm
start); its best leaf that keeps (3) against every other UAV's current sequence is
taken when it beats the current value.  The start is the better of all hovering and
the shifted previous plan, so every plan keeps (2), (3) and (4) exactly as the exact
planner checks them.  Used by the bounded mode (``bounded``) and, to seed its cuts at
long horizons, by the exact mode (``MpcTuning.beam_from``).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from ...model.objective import age_term, aggregate_flat, combine
from ...model.terrain import Terrain
from ...model.uav import UavState, control_set, hover_index, pair_substeps, step, substeps
from ..base import Observation, PlanningProblem, SearchCounters
from .bounds.reachable import optimistic_qos
from .constraints import leaves_separated, pieces_separated
from .hypotheses import Targets
from .qos_table import QosTable
from .search.joint import tie_tolerance
from .tree.builder import TreeBuilder, UavTree, pieces_of
from .tuning import DEFAULT_TUNING, MpcTuning


class _OutOfWork(Exception):
    """The work budget is spent or the wall-clock deadline passed."""


class BestResponse:
    """Best response over beams for one planning problem (module docstring).
    ``previous``: (K, N) control indices of the last plan, the warm start (None: none).
    ``two_trees``: the automatic beam's (node, hypothesis) evaluations per round (None:
    ``MpcTuning.beam_pairs``; the exact mode's seed uses ``MpcTuning.seed_beam_pairs``)."""

    def __init__(self, problem: PlanningProblem, terrain: Terrain, pairs: int | None = None,
                 tuning: MpcTuning = DEFAULT_TUNING) -> None:
        self.problem, self.terrain, self.tuning = problem, terrain, tuning
        self.pairs = tuning.beam_pairs if pairs is None else pairs
        ps = problem.planner
        self.controls = control_set(problem.limits, ps.levels)
        self.b = len(self.controls.v)
        self.hover = hover_index(self.controls)
        self.n_sub = substeps(ps.h, problem.limits, problem.constraints, terrain)
        self.n_pair = pair_substeps(ps.h, problem.limits, problem.constraints)
        self.max_width = max(1, tuning.children_per_chunk // self.b)
        self.previous: np.ndarray | None = None

    # ------------------------------------------------------------------ best response
    def best_response(self, observation: Observation, targets: Targets, work: "Work"):
        """Sequences (K, N indices), their value of (7), the work counters, and whether the
        budget or deadline cut it before every UAV had its first turn (the start, hovering
        or the shifted previous plan, is then returned: a fallback).  Module docstring, 2."""
        state, N, K = observation.uavs, self.problem.planner.N, len(observation.uavs.x)
        w = observation.sample_weights
        hover = np.full(N, self.hover, dtype=np.intp)
        forced = [[hover] for _ in range(K)]
        if self.previous is not None and self.previous.shape == (K, N):
            for i in range(K):
                forced[i].append(np.append(self.previous[i, 1:], self.hover))
        counters = SearchCounters()
        # the start: everyone hovering, or the shifted previous plan if it keeps (2)-(4)
        current = [self._path_tree(state[i], targets.for_uav(i), hover) for i in range(K)]
        value = self._value(current, targets, w)
        if len(forced[0]) > 1:
            shifted = [self._path_tree(state[i], targets.for_uav(i), forced[i][1]) for i in range(K)]
            if all(len(t.leaf_effort) for t in shifted) and self._all_separated(shifted):
                shifted_value = self._value(shifted, targets, w)
                if shifted_value > value + tie_tolerance(value):
                    current, value = shifted, shifted_value
        turns = 0
        try:
            for _ in range(self.tuning.rounds):
                changed = False
                for m in range(K):
                    if work.spent():
                        raise _OutOfWork
                    others = [current[i] for i in range(K) if i != m]
                    apart = self._near(state, m, current) if self.tuning.beam_separation else None
                    tree, values = self._beam_tree(state[m], targets.for_uav(m), others, observation.sample_times, w,
                                                   forced[m], work, apart)
                    counters = add_counters(counters, SearchCounters(tree.expanded, tree.pruned_altitude, 0,
                                                             tree.pruned_terrain, tree.pruned_bound))
                    for leaf in np.lexsort((np.arange(len(values)), -values)):  # best first, ties: first leaf
                        if values[leaf] <= value + tie_tolerance(value):
                            break
                        if all(self._separated(tree, leaf, o) for o in others):
                            current[m], value, changed = _leaf(tree, leaf), float(values[leaf]), True
                            break
                        counters = dataclasses.replace(counters, pruned_separation=counters.pruned_separation + 1)
                    turns += 1
                if not changed:
                    break
        except _OutOfWork:
            pass
        return np.array([t.leaf_controls[0] for t in current]), value, counters, turns < K

    def width(self, K: int, H: int) -> int:
        """Sequences kept per level: ``planner.beam``, or automatic (``two_trees``) when 0."""
        beam = self.problem.planner.beam
        if beam == 0:
            lo, hi = self.tuning.beam_range
            beam = int(np.clip(self.pairs // (K * self.problem.planner.N * self.b * max(H, 1)), lo, hi))
        return int(min(beam, self.max_width))

    def _path_tree(self, start: UavState, targets: Targets, path: np.ndarray) -> UavTree:
        """The one-leaf tree of a given sequence of input indices (no leaf if it breaks (2) or (4))."""
        builder = TreeBuilder(start, self.controls, self.problem, self.terrain, targets, self.n_sub, self.tuning)
        for k in range(len(path)):
            builder.expand(lambda level, qos, effort, ends, p: (p == path[:level + 1]).all(axis=1))
        return builder.tree()

    def _beam_tree(self, start, targets, others, times, w, forced, work, apart=None):
        """UAV's tree grown level by level keeping the ``width`` nodes with the best upper
        bound of (7) over their completions, ``others`` fixed (exact QoS so far, at later
        samples the reachable-set bound, cost so far: gamma effort and the terminal term's
        lower bound), plus the prefixes of the ``forced``
        sequences; returns the tree and each leaf's value of (7).  ``apart``: the other
        UAVs' pieces (``_near``); when given, only nodes whose newest piece keeps (3)
        against each of them at the same step count toward the width
        (``MpcTuning.beam_separation``)."""
        builder = TreeBuilder(start, self.controls, self.problem, self.terrain, targets, self.n_sub, self.tuning)
        width = self.width(len(others) + 1, targets.count)

        def keep(level, qos, cost, ends, path):
            work.charge(len(cost))
            optimistic = optimistic_qos(QosTable.whole(qos), ends, times, targets, self.problem).full()
            value = self._partial_value(optimistic, cost, others, targets, w)
            order = np.lexsort((np.arange(len(value)), -value))
            if apart is not None:
                order = order[self._apart(start, path, level, apart)[order]]
            chosen = np.zeros(len(value), dtype=bool)
            chosen[order[:width]] = True
            for f in forced:
                chosen |= (path == f[:level + 1]).all(axis=1)
            return chosen

        for _ in range(self.problem.planner.N):
            builder.expand(keep)
        tree = builder.tree()
        cost = tree.cost(self.problem.objective.gamma)
        return tree, self._partial_value(tree.leaf_qos.full(), cost, others, targets, w)

    def _near(self, state: UavState, m: int, current: list[UavTree]):
        """The pieces (start states (N, 4), inputs (N, 3)) of the other UAVs' current
        sequences, as their one-leaf trees hold them, that UAV m could come
        within delta_s of over the horizon: those now nearer than delta_s + (N + 1) h times the
        fastest closing speed of two UAVs, hypot(2 Delta1, 2 Delta3) [m]; None when there is
        none, for then every node of m's beam keeps (3) (``_apart`` would keep them all)."""
        lim, c, ps = self.problem.limits, self.problem.constraints, self.problem.planner
        rate = float(np.hypot(2.0 * lim.v_max, 2.0 * lim.u_max))
        reach = c.safe_distance + rate * (ps.N + 1) * ps.h
        out = []
        for i in range(len(state.x)):
            d = float(np.sqrt((state.x[i] - state.x[m]) ** 2 + (state.y[i] - state.y[m]) ** 2
                              + (state.z[i] - state.z[m]) ** 2))
            if i != m and d < reach:
                out.append((current[i].leaf_starts[0], current[i].leaf_inputs[0]))
        return out or None

    def _apart(self, start: UavState, path: np.ndarray, level: int, apart) -> np.ndarray:
        """(n,): whether each node's piece at ``level`` (inputs ``path`` (n, level + 1) from
        ``start``) keeps (3) against each other UAV's piece at that step (``apart``)."""
        c = self.controls
        n = len(path)
        s = UavState.of(np.full(n, float(start.x)), np.full(n, float(start.y)), np.full(n, float(start.z)),
                        np.full(n, float(start.heading)))
        for k in range(level):
            s = step(s, c[path[:, k]], self.problem.planner.h)
        starts = np.ascontiguousarray(np.column_stack([s.x, s.y, s.z, s.heading]))
        last = c[path[:, level]]
        inputs = np.ascontiguousarray(np.column_stack([last.v, last.omega, last.u]))
        ok = np.ones(n, dtype=bool)
        cs = self.problem.constraints
        for o_starts, o_inputs in apart:
            ok &= pieces_separated(starts, inputs, o_starts[level], o_inputs[level], self.problem.planner.h,
                                   self.n_pair, cs.safe_distance)
        return ok

    def _partial_value(self, qos, cost, others, targets, w) -> np.ndarray:
        """(7) over the first len(w) samples for nodes (n, s, H) of cost (n,) (gamma effort
        + terminal term) with the ``others`` fixed."""
        obj = self.problem.objective
        s = len(w)
        q_fix = np.full(qos.shape[1:], -np.inf)
        b_fix, e_fix = np.zeros(qos.shape[2]), 0.0
        for t in others:
            q_fix = np.maximum(q_fix, t.leaf_qos.row(0)[:s])
            b_fix = b_fix + np.einsum("sh,s->h", t.leaf_qos.row(0)[:s], w)
            e_fix += float(t.cost(obj.gamma)[0]) if s == t.leaf_qos.shape[1] else 0.0
        best = np.maximum(qos[:, :s], q_fix)
        V = np.einsum("nsh,s->nh", best, w)
        B = np.einsum("nsh,s->nh", qos[:, :s], w) + b_fix
        Vj, Bj = aggregate_flat(V, B, targets.starts, targets.weights, obj.aggregation)
        total = combine(Vj, Bj, cost + e_fix, obj.beta, 1.0).total
        if targets.age_value is not None:  # the age-of-information term (model.objective)
            total = total + age_term(best, w, targets.starts, targets.weights, obj.aggregation, targets.age_value)
        return total

    def _value(self, trees: list[UavTree], targets: Targets, w) -> float:
        """(7) of one leaf per UAV."""
        if not trees:
            return 0.0
        cost = trees[0].cost(self.problem.objective.gamma)[:1]
        return float(self._partial_value(trees[0].leaf_qos.full(slice(0, 1)), cost, trees[1:], targets, w)[0])

    def _separated(self, tree: UavTree, leaf: int, other: UavTree) -> bool:
        c = self.problem.constraints
        return bool(leaves_separated(*pieces_of(tree), np.array([leaf], dtype=np.intp), *pieces_of(other), 0,
                                     tree.inputs, self.problem.planner.h, self.n_pair, c.safe_distance)[0])

    def _all_separated(self, trees: list[UavTree]) -> bool:
        return all(self._separated(trees[i], 0, trees[j]) for i in range(len(trees)) for j in range(i))


class Work:
    """Nodes left in the budget, and the deadline [perf_counter s]."""

    def __init__(self, nodes: int, deadline: float) -> None:
        self.nodes, self.deadline, self.late = nodes, deadline, False

    def charge(self, n: int) -> None:
        self.nodes -= n

    def spent(self) -> bool:
        if time.perf_counter() > self.deadline:
            self.late = True
        return self.late or self.nodes <= 0


def _leaf(tree: UavTree, leaf: int) -> UavTree:
    """A one-leaf tree of one of ``tree``'s leaves."""
    return tree.rows(slice(leaf, leaf + 1))


def add_counters(a: SearchCounters, b: SearchCounters) -> SearchCounters:
    """The field-by-field sum of two work counters."""
    return SearchCounters(*(getattr(a, f.name) + getattr(b, f.name) for f in dataclasses.fields(SearchCounters)))
