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

import numpy as np

from ..objective import combine
from ..scenario import Scenario
from ..terrain import Terrain
from ..uav import UavState, control_set, hover_index, state_violations, step, substeps
from . import Observation, PlannerError, PlanResult, SearchCounters
from .search import JointSearch
from .tree import Targets, UavTree, build_tree

__all__ = ["MpcPlanner", "JointSearch", "Targets", "UavTree", "build_tree"]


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
        search = JointSearch(trees, targets, observation.sample_weights, sc, hover, self.n_sub)
        search.incumbent()
        order = search.search_order()
        if order != sorted(order):
            search = search.permuted(order)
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

    def _result(self, trees, search: JointSearch, leaves: tuple[int, ...], state: UavState,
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

    def _terms(self, trees, search: JointSearch, leaves) -> tuple[float, float, float]:
        q = np.max([trees[i].leaf_qos[leaf] for i, leaf in enumerate(leaves)], axis=0)
        V = np.einsum("sh,s->h", q, search.w)
        B = np.sum([np.einsum("sh,s->h", trees[i].leaf_qos[leaf], search.w) for i, leaf in enumerate(leaves)], axis=0)
        Vj, Bj = search.per_vehicle(V, B)
        effort = sum(trees[i].leaf_effort[leaf] for i, leaf in enumerate(leaves))
        t = combine(Vj, Bj, effort, search.beta, search.gamma)
        return float(t.coverage), float(t.pairwise), float(t.energy)
