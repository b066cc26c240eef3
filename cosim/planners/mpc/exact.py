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
2. *Cutting the trees while they grow* (from N = ``MpcTuning.deepen_from`` on).  A known
   feasible solution comes first: this planner's solution over N - 1 steps
   (recursively: its trees grown against its own shorter solution, and the best
   responses over them, without the search that would prove them optimal; any
   feasible solution serves, ``_known_solution``) followed by the best joint last
   inputs (hovering last keeps (2)-(4)), and from N = ``MpcTuning.beam_from`` on the better of
   that and the bounded mode's best response over beams (``best_response``).  (Where the N - 1 step
   trees were grown in full, their frontiers cut by the node bound below are this horizon's
   first N - 1 levels, ``MpcTuning.continue_full``.)  The K trees then grow one level at a time, in
   turn (smallest frontier first), each level in one compiled
   kernel (``grow.grow_level``), and a new node is dropped when an upper
   bound of every joint solution through it is below the known value: its exact QoS
   so far, at later samples the best QoS from anywhere it can reach by then
   (``reachable.reachable_qos_bound``: a sector of radius v_max t and half-angle
   omega_max t, altitudes within u_max t and (2)), its effort so far, and the other
   UAVs through their current frontiers bounded the same way (first with every sight
   line taken as clear, so that no sight line is computed for the nodes that bound
   cuts).  After each level every frontier is cut again against the
   others' (``TreeBuilder.prune``, once; frontiers of ``MpcTuning.prune_from`` nodes
   or more).  Before each of the last levels the known solution is raised to the best
   one that hovers from there on (a joint search over the frontiers, stopped after
   ``MpcTuning.raise_budget`` nodes with the best it found: any feasible value serves), and on the
   last level, before each UAV after the first grows, to the best responses over the last
   levels grown so far and the other frontiers hovering last (``MpcTuning.raise_between_from``).
   (4) is checked only on the nodes the bound keeps.  The last level leaves out the
   leaves that turn while hovering at the end: such a leaf moves exactly as the one with
   those turns straightened does, at more effort, so it is worse whatever the others fly
   (``MpcTuning.turn_margin``).
3. *Joint branch and bound* over the trees (``branch_and_bound.joint_search``, compiled, called
   once per search), from an incumbent: best responses from a feasible start
   (``JointSearch.incumbent``; one round where the start is a known solution, none for
   the best extension, ``MpcTuning.start_rounds`` from hovering).  UAVs are fixed one at a
   time, each walked from its tree's root through its *groups* (the leaves sharing their first inputs) down to a leaf; a
   group's aggregate (elementwise maxima of QoS and pairwise terms, least cost)
   dominates its leaves.  For a partial assignment, every term of (7) is bounded
   from above by replacing the free UAVs' QoS with their elementwise maxima over
   their feasible sequences and their effort with its minimum (each term is
   non-decreasing in every QoS value).  A group or leaf whose bound is below the best
   value found is cut with everything below it; constraint (3) is checked for every
   pair of UAVs when a leaf is fixed (for the last UAV, in order of value until the
   first feasible one).  From a group's second leaf on, the next UAV's nodes are first
   bounded once for the whole group, at its aggregate (``branch_and_bound``'s sibling bounds).
   When the largest tree's last level would hold more than ``MpcTuning.chunked_from``
   children, that level is never built at once: the other trees are finished first, and
   it is grown and searched in parts of its frontier, best part first, until the parts
   left cannot beat the best value found (``in_parts``).  A last
   level of at least ``MpcTuning.tiered_from`` children holds each leaf's QoS at its last
   piece's samples only, the earlier ones through its parent (``qos_table.QosTable``), and a
   frontier that large its optimistic QoS at the later samples beside its own table.
4. *Ties* are broken deterministically: among sequences of equal value (within
   1e-12 relative, which absorbs round-off) the one whose tuple of per-UAV sequence
   indices is lexicographically smallest wins, a UAV's sequences being numbered
   lexicographically by their inputs' indices in set (8) (``uav.control_set``) and the
   tuple taken in the search's UAV order (``JointSearch.search_order``, which depends
   on the instance: same scenario and seed, same choice; with the last level in parts,
   one order for all the parts, ``in_parts.parts_order``).
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from ...model.terrain import Terrain
from ...model.uav import UavState, control_set, hover_index, state_violations, step, substeps
from ..base import Observation, PlannerError, PlanningProblem, PlanResult, SearchCounters
from .best_response import BestResponse, Work, add_counters
from .hypotheses import Targets
from .search.in_parts import chunked_uav, search_in_parts
from .search.joint import JointSearch, NodeBound, optimistic_frontier, tie_tolerance
from .tree.builder import TreeBuilder, UavTree
from .tuning import DEFAULT_TUNING, MpcTuning


class MpcPlanner:
    """OS + MPC (the paper's planner): the exact optimum of the quantised problem."""

    name = "mpc"

    def __init__(self, problem: PlanningProblem, terrain: Terrain, tuning: MpcTuning = DEFAULT_TUNING) -> None:
        """``tuning``: the search's settings (``MpcTuning``; the oracle tests lower
        ``deepen_from`` to cover the cut trees on small cases)."""
        if problem.objective.age > 0:
            raise ValueError("objective.age: the age-of-information term needs planner.mode = \"bounded\" (the "
                             "exact search's bounds do not have it)")
        self.tuning = tuning
        self.deepen_from = max(2, tuning.deepen_from)
        self.problem, self.terrain = problem, terrain
        self.controls = control_set(problem.limits, problem.planner.levels)
        self.n_sub = substeps(problem.planner.h, problem.limits, problem.constraints, terrain)
        self._shorter: MpcPlanner | None = None  # the same planner over N - 1 steps
        self._beam = None  # the bounded mode's best response (tuning.beam_from)
        # each input's straight twin (v = 0, omega != 0: (0, 0, u); else itself) and the least
        # cost a hovering turn adds to its twin's, gamma h (|v| + |omega| + |u| difference) [-]
        c = self.controls
        twin = [int(np.flatnonzero((c.v == 0) & (c.omega == 0) & (c.u == c.u[k]))[0]) if c.v[k] == 0 else k
                for k in range(len(c.v))]
        self._straight = np.array(twin, dtype=np.intp)
        extra = problem.objective.gamma * problem.planner.h * (c.effort() - c.effort()[self._straight])
        turns = np.flatnonzero(self._straight != np.arange(len(c.v)))
        self._turn_cost = float(extra[turns].min()) if len(turns) else 0.0
        # (off where even a value of 0 fails the margin, as at gamma = 0; off for a search redone)
        self.drop_turns = bool(self.tuning.turn_margin * tie_tolerance(0.0) < self._turn_cost)

    def plan(self, observation: Observation) -> PlanResult:
        started = time.perf_counter()
        sc = self.problem
        state = observation.uavs
        broken = state_violations(state, self.terrain, sc.constraints)
        if broken:
            raise PlannerError(f"t={observation.time:.2f} s: current state infeasible: {broken[0]}")
        trees, search, leaves, before, _ = self._solve(observation)
        if self.drop_turns and not self.tuning.turn_margin * tie_tolerance(search.best_value) < self._turn_cost:
            # a value so large that its ties could reach a hovering turn: searched again with them
            before = add_counters(before, self._counters(trees, search))
            self.drop_turns = False
            try:
                trees, search, leaves, again, _ = self._solve(observation)
            finally:
                self.drop_turns = True
            before = add_counters(before, again)
        return self._result(trees, search, leaves, state, started, before)

    def _solve(self, observation: Observation, prove: bool = True, targets: Targets | None = None):
        """OS on a feasible state: the trees, the search, each UAV's chosen leaf, the counters
        of the work done before the last search (the shorter horizon's, the beam's) and the
        trees' builders where they were grown in full (else None; ``_grow_against``).
        ``prove=False``: the leaves are the incumbent's (best responses, ``JointSearch.incumbent``),
        feasible but not searched for optimality (a known solution for a longer horizon);
        a last level searched in parts (``in_parts``) is searched all the same.  ``targets``:
        the observation's (``Targets.from_observation`` with ``with_closest``), when known."""
        sc = self.problem
        state = observation.uavs
        if targets is None:
            targets = Targets.from_observation(observation, sc).with_closest(self.terrain, sc.constraints)
        K = len(state.x)
        known, before, seeds = self._known_solution(observation, targets)
        grown = None  # the builders of trees grown in full (no known solution)
        if known is None:
            grown = [TreeBuilder(state[i], self.controls, sc, self.terrain, targets.for_uav(i), self.n_sub,
                                 self.tuning).grown()
                     for i in range(K)]
            trees = [b.tree() for b in grown]
            start = [self._hover_leaf(t) for t in trees]
        else:
            builders, frontiers, paths, value, chunked = self._grow_against(state, targets, observation, *known,
                                                                            seeds)
            del seeds
            if chunked is not None:  # the largest last level in parts (``in_parts``)
                trees, leaves, search = search_in_parts(builders, frontiers, chunked, paths, value,
                                                        observation.sample_times)
                return trees, search, leaves, before, None
            del frontiers  # the frontiers' per-leaf terms: the search computes its own
            trees = []
            while builders:  # each builder's frontier arrays released once its tree is made
                trees.append(builders.pop(0).tree())
            start = [t.leaf_of(path) for t, path in zip(trees, paths)]
        search = JointSearch(trees, targets, observation.sample_weights, sc, start, self.tuning)
        search.incumbent(rounds=1 if known is not None else self.tuning.start_rounds)
        if not prove:
            return trees, search, tuple(search.best), before, grown
        order = search.search_order()
        if order != sorted(order):
            search = search.permuted(order)
        search.run()
        leaves = [0] * len(order)
        for pos, i in enumerate(order):
            leaves[i] = search.best[pos]
        return trees, search, tuple(leaves), before, grown

    def _grow_against(self, state: UavState, targets: Targets, observation: Observation, paths: list, value: float,
                      seeds: list | None = None):
        """All UAVs' trees grown level by level, each new level cut by ``NodeBound``
        against the best known solution (``paths``, ``value``), the other UAVs entering
        through their current frontiers.  Before each of the last levels the known
        solution is improved to the best one that hovers from there on (a joint search over
        the frontiers, ``MpcTuning.raise_budget``), and before each later UAV's last level to the best
        responses over the last levels already grown (``_raised``).  When one UAV's last
        level is to be searched in parts (``in_parts.chunked_uav``), the others grow their last
        level and that UAV does not.  ``seeds``: the whole N - 1 step trees' builders to continue
        (``_continues``), whose frontiers, cut by the same bound, are the first N - 1 levels.
        Returns the builders, the frontier search, the paths and value of the best known
        solution, and that UAV (None: every tree is finished)."""
        floor = value - tie_tolerance(value)
        sc = self.problem
        K = len(state.x)
        times = observation.sample_times
        if seeds is not None:
            builders = [TreeBuilder.continuing(b, sc, targets.for_uav(i)) for i, b in enumerate(seeds)]
        else:
            builders = [TreeBuilder(state[i], self.controls, sc, self.terrain, targets.for_uav(i), self.n_sub,
                                    self.tuning)
                        for i in range(K)]
        if self.drop_turns:  # the known solution's last hovering inputs straightened (no worse)
            paths = [self._straightened(p) for p in paths]
            for b in builders:
                b.drop_hovering_turns = True
        frontiers = JointSearch([optimistic_frontier(b, times) for b in builders], targets,
                                observation.sample_weights, sc, [0] * K, self.tuning)
        N = sc.planner.N
        first = builders[0].level  # continued frontiers are cut once, before the raise or
        uncut = first > 0 and not self._cut_continued(builders, frontiers, floor, times)  # after it
        raising = 1 if N <= self.tuning.raise_one_up_to else self.tuning.raise_levels
        for level in range(first, N):
            if level >= N - raising and level > 0:  # raise the floor: the best solution hovering
                hovering = [self._hover_rest(b) for b in builders]
                starts = self._hovering_starts(hovering, builders, paths)
                paths, value = self._raised(hovering, starts, 1, True, targets, observation, paths, value)
                floor = value - tie_tolerance(value)
                del hovering  # not held while the next level grows
            if uncut:
                uncut = not self._cut_continued(builders, frontiers, floor, times)
            chunked = chunked_uav(builders, sc) if level == N - 1 else None
            # the smallest frontier grows first (ties by index): its children's cuts then tighten
            # the bounds of the larger ones' children
            order = sorted(range(K), key=lambda i: len(builders[i].effort))
            for n_grown, i in enumerate(order):
                builder = builders[i]
                if i == chunked:
                    continue
                if (level == N - 1 and n_grown > 0 and chunked is None
                        and len(builder.effort) * len(self.controls.v) >= self.tuning.raise_between_from):
                    # the last levels grown so far in full, the others hovering last: best responses
                    mixed = [b.tree() if b.level == N else self._hover_rest(b) for b in builders]
                    starts = self._hovering_starts(mixed, builders, paths)
                    paths, value = self._raised(mixed, starts, 1, False, targets, observation,
                                                paths, value)
                    floor = value - tie_tolerance(value)
                    del mixed
                builder.expand(NodeBound(frontiers, i, floor, times))
                frontiers.replace_tree(i, optimistic_frontier(builder, times))
                self._prune_frontiers(builders, frontiers, floor, times, i)
        return builders, frontiers, paths, value, chunked

    def _continues(self, seeds: list | None) -> bool:
        """Whether this horizon's trees continue the N - 1 step trees' builders ``seeds``."""
        return self.tuning.continue_full and seeds is not None and not any(b.qos.tiered for b in seeds)

    @staticmethod
    def _cut_continued(builders: list, frontiers: JointSearch, floor: float, times: np.ndarray) -> bool:
        """Continued frontiers (``TreeBuilder.continuing``) cut by the node bound against a finite
        ``floor`` (else not: returns False), each once, smallest first, against the others'."""
        if not np.isfinite(floor):
            return False
        for j in sorted(range(len(builders)), key=lambda i: len(builders[i].effort)):
            if builders[j].prune(NodeBound(frontiers, j, floor, times), frontiers.pairwise[j]):
                frontiers.replace_tree(j, optimistic_frontier(builders[j], times))
        return True

    def _straightened(self, path: np.ndarray) -> np.ndarray:
        """An input path with the turns of its last inputs that hover (v = 0, up to the last
        that moves) set to 0: the same positions at every sample at less effort, so the
        same (2)-(4) and a value higher by gamma h |omega| per turn."""
        out = np.array(path, dtype=np.intp)
        for k in range(len(out) - 1, -1, -1):
            if self.controls.v[out[k]] != 0:
                break
            out[k] = self._straight[out[k]]
        return out

    def _hovering_starts(self, trees: list[UavTree], builders: list, paths: list) -> list[int]:
        """Per UAV, the leaf of ``trees`` that follows the known solution's ``paths`` as far as
        its builder has grown and hovers after (the known solution cut short: feasible)."""
        hover, N = hover_index(self.controls), self.problem.planner.N
        return [t.leaf_of(np.append(p[:b.level], [hover] * (N - b.level))) for t, p, b in zip(trees, paths, builders)]

    def _raised(self, trees: list[UavTree], starts: list[int], rounds: int, prove: bool, targets: Targets,
                observation: Observation, paths: list, value: float):
        """The known solution (``paths``, ``value``) raised to the best found over ``trees`` (N-step
        sequences that keep (2)-(4)) from the leaves ``starts``: ``rounds`` rounds of best responses,
        then with ``prove`` the joint search, ``MpcTuning.raise_budget`` nodes at most; the paths and value kept."""
        search = JointSearch(trees, targets, observation.sample_weights, self.problem, starts, self.tuning)
        search.incumbent(rounds=rounds)
        if prove:
            if self.tuning.raise_budget:  # (and within planner.max_expanded, as every joint search is)
                limit = search.expanded + search.checked + self.tuning.raise_budget
                search.budget = min(search.budget, limit) if search.budget else limit
            search.run()
        if search.best_value > value:
            return [t.leaf_controls[leaf].copy() for t, leaf in zip(trees, search.best)], search.best_value
        return paths, value

    def _prune_frontiers(self, builders: list, frontiers: JointSearch, floor: float, times: np.ndarray,
                         grown: int) -> None:
        """Every UAV's frontier cut against the others' (``TreeBuilder.prune``) after UAV ``grown``
        grew a level, in one pass in index order; a frontier is cut when another one changed since
        (one that shrinks tightens the others') and it holds at least ``MpcTuning.prune_from`` nodes."""
        stale = [j != grown for j in range(len(builders))]
        for j, builder in enumerate(builders):
            if not stale[j] or len(builder.effort) < self.tuning.prune_from:
                continue
            # the frontier search holds this frontier's optimistic leaves and their pairwise terms
            if builder.prune(NodeBound(frontiers, j, floor, times), frontiers.pairwise[j]):
                frontiers.replace_tree(j, optimistic_frontier(builder, times))
                stale = [s or i != j for i, s in enumerate(stale)]

    def _hover_rest(self, builder: TreeBuilder) -> UavTree:
        """A tree grown to some levels, each node followed by hovering to the end: N-step sequences
        that keep (2)-(4) (the state stays where the node left it)."""
        sc, tree = self.problem, builder.tree()
        N, sps = sc.planner.N, sc.planner.samples_per_step
        n, rest = len(tree.leaf_effort), N - builder.level
        later = builder.standing_qos(builder.level * sps)
        # the hovering pieces all start where the node ends (one block of pieces, used by every later level)
        pieces = np.concatenate([tree.pieces, builder.ends4])
        offset = np.append(tree.piece_offset, np.full(rest, len(tree.pieces))).astype(np.intp)
        return UavTree(np.column_stack([tree.leaf_controls, np.full((n, rest), hover_index(self.controls))]),
                       tree.leaf_qos.extended(later), tree.leaf_effort,
                       np.vstack([tree.leaf_nodes, np.tile(np.arange(n), (rest, 1))]), pieces, offset, tree.inputs,
                       0, 0, 0, 0, builder.terminal_bound(builder.ends, builder.level, hovering=True))

    def _known_solution(self, observation: Observation, targets: Targets):
        """A feasible joint solution and its value (7), to cut the trees against (None below
        ``deepen_from``): a solution over N - 1 steps (this planner, recursively, from the same
        feasible state: its trees and the best responses over them, ``_solve(prove=False)``;
        proving it optimal costs more than the cuts it sharpens) followed by the best last
        inputs (hovering last keeps (2)-(4)) or, above ``MpcTuning.extend_up_to``, by hovering of
        value -inf.  Also the counters of the work it took and, where the N - 1 step trees
        were grown in full, their builders (this horizon's trees continue them)."""
        sc = self.problem
        N, sps = sc.planner.N, sc.planner.samples_per_step
        if N < self.deepen_from:
            return None, SearchCounters(), None
        if self._shorter is None:
            self._shorter = MpcPlanner(sc.with_horizon(N - 1), self.terrain, self.tuning)
        S = (N - 1) * sps
        cut = dataclasses.replace(
            observation, sample_times=observation.sample_times[:S], sample_weights=observation.sample_weights[:S],
            predictions=tuple(dataclasses.replace(p, positions=p.positions[:, :S + 1])
                              for p in observation.predictions))
        trees, search, leaves, before, seeds = self._shorter._solve(cut, False, targets.prefix(S, self.terrain,
                                                                                             sc.constraints))
        counters = add_counters(before, self._shorter._counters(trees, search))
        seeds = seeds if self._continues(seeds) else None  # (not held while the trees grow)
        if seeds is not None and len(self.controls.v) ** len(leaves) > self.tuning.extend_up_to:
            # followed by hovering, of no value known: the raise before the last level sets it
            hover = hover_index(self.controls)
            paths, value = [np.append(t.leaf_controls[leaf], hover) for t, leaf in zip(trees, leaves)], -np.inf
        else:
            paths, value = self._best_extension(observation, targets, trees, leaves)
        del trees, search  # not held while this horizon's trees grow
        if N >= self.tuning.beam_from:
            beam_paths, beam_value, beam_counters = self._beam_solution(observation, targets)
            counters = add_counters(counters, beam_counters)
            if not np.isfinite(value) or beam_value > value + tie_tolerance(value):
                paths, value = beam_paths, beam_value
        return (paths, value), counters, seeds

    def _beam_solution(self, observation: Observation, targets: Targets):
        """A feasible joint solution by the bounded mode's best response over beams (no exact
        attempt, no warm start: the same instance gives the same solution): the per-UAV
        paths, their value (7) and the work counters."""
        if self._beam is None:
            self._beam = BestResponse(self.problem, self.terrain, self.tuning.seed_beam_pairs, self.tuning)
        sequence, value, counters, _ = self._beam.best_response(observation, targets,
                                                                Work(self.problem.planner.budget, np.inf))
        return [np.asarray(row, dtype=np.intp) for row in sequence], value, counters

    def _best_extension(self, observation: Observation, targets: Targets, shorter: list[UavTree],
                        leaves: tuple[int, ...]):
        """The best joint solution that follows each UAV's leaf of the N - 1 step solution
        (``leaves`` of the ``shorter`` trees) with any last input (an exact search over those
        b^K sequences; hovering last is one of them and feasible).  Returns the per-UAV
        input paths and the value (7)."""
        sc = self.problem
        builders = [TreeBuilder.following(t, leaf, self.controls, sc, self.terrain, targets.for_uav(i), self.n_sub,
                                          self.tuning)
                    for i, (t, leaf) in enumerate(zip(shorter, leaves))]
        for builder in builders:
            builder.expand()
        trees = [b.tree() for b in builders]
        hover = hover_index(self.controls)
        start = [t.leaf_of(np.append(s.leaf_controls[leaf], hover)) for t, s, leaf in zip(trees, shorter, leaves)]
        search = JointSearch(trees, targets, observation.sample_weights, sc, start, self.tuning)
        search.incumbent(rounds=0)
        search.run()
        paths = [trees[i].leaf_controls[leaf] for i, leaf in enumerate(search.best)]
        return paths, search.best_value

    def _hover_leaf(self, tree: UavTree) -> int:
        """The leaf that hovers for all N steps (feasible whenever the start is)."""
        h = hover_index(self.controls)
        rows = np.flatnonzero((tree.leaf_controls == h).all(axis=1))
        if len(rows) == 0:
            raise PlannerError("hovering is infeasible from a feasible state (a bug in the constraint checks)")
        return int(rows[0])

    def _result(self, trees, search: JointSearch, leaves: tuple[int, ...], state: UavState,
                started: float, before: SearchCounters) -> PlanResult:
        sc = self.problem
        idx = np.array([trees[i].leaf_controls[leaf] for i, leaf in enumerate(leaves)])  # (K, N)
        seq = self.controls[idx]
        xs = [state]
        for k in range(sc.planner.N):
            xs.append(step(xs[-1], seq[:, k], sc.planner.h))
        predicted = UavState(*(np.stack([getattr(s, f) for s in xs], axis=1) for f in ("x", "y", "z", "heading")))
        terms = search.terms(trees, leaves)
        terminal = sum(float(trees[i].leaf_terminal[leaf]) for i, leaf in enumerate(leaves)
                       if trees[i].leaf_terminal is not None)
        counters = dataclasses.replace(add_counters(before, self._counters(trees, search)),
                                       wall_time=time.perf_counter() - started)
        gap = max(0.0, search.open_bound - search.best_value)
        # the shorter horizon's plan only seeds the cuts (any feasible value is valid there):
        # this plan is optimal unless its own search ran out of budget
        return PlanResult(seq, predicted, objective=search.best_value, terms=terms, counters=counters, gap=gap,
                          stop="budget" if np.isfinite(search.open_bound) else "optimal", terminal=terminal)

    @staticmethod
    def _counters(trees, search: JointSearch) -> SearchCounters:
        """The work of one horizon's trees and joint search (no wall time)."""
        return SearchCounters(
            expanded=sum(t.expanded for t in trees) + search.expanded,
            pruned_altitude=sum(t.pruned_altitude for t in trees),
            pruned_separation=search.pruned_separation,
            pruned_terrain=sum(t.pruned_terrain for t in trees),
            pruned_bound=search.pruned_bound + sum(t.pruned_bound for t in trees))
