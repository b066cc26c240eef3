"""One UAV's tree of input sequences for the MPC search.

``build_tree`` expands a UAV's sequences from set (8) level by level (``TreeBuilder``,
each level one call of the compiled ``grow.grow_level``), cutting the nodes whose piece
breaks (2) or (4) and, when given a ``NodeFilter``, the nodes whose every continuation
is provably no better than a known solution; each node's QoS towards every hypothesis
(``hypotheses.Targets``) is computed at its samples.  ``reachable.optimistic_qos`` extends nodes
to later samples with the compiled reachable-set bound (``reachable.reachable_qos_bound``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ....model.terrain import LOS_TOLERANCE, Terrain
from ....model.uav import Control, UavState
from ...base import PlannerError, PlanningProblem, SearchTooLarge
from ..bounds.reachable import later_qos
from ..bounds.terminal import climb_cost, terminal_cost, turn_cost
from ..bundles import Flight, Free, Frontier, Inputs, LevelBound, Sight, Weights, grid_of, plain
from ..constraints import pieces_clear_of_terrain
from ..hypotheses import Targets
from ..qos_table import QosTable
from ..tuning import DEFAULT_TUNING, MpcTuning
from .grow import grow_level, piece_end, standing_qos, state_slots


@dataclass(frozen=True, eq=False)
class UavTree:
    """The feasible part of one UAV's tree after N levels.

    Per leaf (a feasible sequence of N inputs): its control indices (n, N), its
    QoS towards every hypothesis at every sample (n, S, H) (a ``qos_table.QosTable``: after
    N levels the first N - 1 pieces' samples by reference to the leaf's parent), its
    integrated effort
    [(m/s + rad/s) s] (n,), and, per level, the index of its node at that level
    (N, n).  For the checks of (3), the pieces' start states (x, y, z, heading) by
    reference, not per leaf: ``grow`` (P, 4) holds every node's start state, level
    after level, level k's from row ``piece_offset[k]`` on, so that leaf l's piece k
    starts at ``pieces[piece_offset[k] + leaf_nodes[k, l]]`` and its inputs (v, omega,
    u) are row ``leaf_controls[l, k]`` of ``inputs`` (b, 3), the input set (8).
    ``leaf_terminal`` (n,): the terminal term's cost [objective units] (of the end
    state after N levels; a lower bound over the completions of a node cut short);
    None: 0.
    """

    leaf_controls: np.ndarray
    leaf_qos: QosTable
    leaf_effort: np.ndarray
    leaf_nodes: np.ndarray
    pieces: np.ndarray
    piece_offset: np.ndarray
    inputs: np.ndarray
    expanded: int
    pruned_altitude: int
    pruned_terrain: int
    pruned_bound: int = 0
    leaf_terminal: np.ndarray | None = None

    def cost(self, gamma: float) -> np.ndarray:
        """What each leaf subtracts from (7) on its own: gamma effort + the terminal term (n,)."""
        cost = gamma * self.leaf_effort
        return cost if self.leaf_terminal is None else cost + self.leaf_terminal

    @property
    def leaf_starts(self) -> np.ndarray:
        """Each leaf's piece start states (n, N, 4) (built on demand)."""
        n, N = self.leaf_controls.shape
        if N == 0:
            return np.zeros((n, 0, 4))
        return np.stack([self.pieces[self.piece_offset[k] + self.leaf_nodes[k]] for k in range(N)], axis=1)

    @property
    def leaf_inputs(self) -> np.ndarray:
        """Each leaf's inputs (n, N, 3) (built on demand)."""
        return self.inputs[self.leaf_controls].reshape(*self.leaf_controls.shape, 3)

    def leaf_of(self, path: np.ndarray) -> int:
        """The leaf whose input indices are ``path`` (N,) (a known solution must be in the
        tree: the node bound never cuts it)."""
        rows = np.flatnonzero((self.leaf_controls == path).all(axis=1))
        if len(rows) == 0:
            raise PlannerError("the known solution was cut from the tree (a bug in the node bound)")
        return int(rows[0])

    def rows(self, rows) -> "UavTree":
        """The tree of some of its leaves (``rows``: indices or a slice; no counters)."""
        return UavTree(self.leaf_controls[rows], self.leaf_qos.rows(rows), self.leaf_effort[rows],
                       self.leaf_nodes[:, rows], self.pieces, self.piece_offset, self.inputs, 0, 0, 0, 0,
                       None if self.leaf_terminal is None else self.leaf_terminal[rows])


def pieces_of(tree: UavTree) -> tuple:
    """What the compiled checks of (3) read of a tree's pieces (``UavTree``): piece start
    states, level offsets, node indices per level, input indices."""
    return (np.ascontiguousarray(tree.pieces, dtype=float), np.ascontiguousarray(tree.piece_offset, dtype=np.intp),
            np.ascontiguousarray(tree.leaf_nodes, dtype=np.intp),
            np.ascontiguousarray(tree.leaf_controls, dtype=np.intp))


NodeFilter = Callable[[int, np.ndarray, np.ndarray, UavState, np.ndarray], np.ndarray]


def build_tree(start: UavState, controls: Control, problem: PlanningProblem, terrain: Terrain, targets: Targets,
               n_sub: int, node_filter: NodeFilter | None = None, tuning: MpcTuning = DEFAULT_TUNING) -> UavTree:
    """Expand one UAV's tree level by level, cutting nodes that break (2) or (4)
    (and those ``node_filter`` drops, see ``TreeBuilder.expand``)."""
    return TreeBuilder(start, controls, problem, terrain, targets, n_sub, tuning).grown(node_filter).tree()


class TreeBuilder:
    """One UAV's tree, grown one level at a time (``expand``), so that the trees of
    all UAVs can be cut against each other's frontiers as they grow.

    State: the frontier nodes (the ``level`` deepest, all feasible so far) with their end
    states, QoS at the samples so far (n, level sps, H) (a ``qos_table.QosTable``: of one tier
    below the last level, by reference to the parents once every sample is covered), effort
    so far (n,), input indices (n, level) and, per level, each node's index at that level.
    """

    def __init__(self, start: UavState, controls: Control, problem: PlanningProblem, terrain: Terrain,
                 targets: Targets, n_sub: int, tuning: MpcTuning = DEFAULT_TUNING) -> None:
        self.controls, self.problem, self.terrain, self.targets, self.n_sub = controls, problem, terrain, targets, n_sub
        self.tuning = tuning  # children_per_chunk, tiered_from, standing_once_from
        self.ends4 = np.column_stack([np.atleast_1d(a).astype(float) for a in (start.x, start.y, start.z,
                                                                              start.heading)])
        self.qos = QosTable.whole(np.zeros((1, 0, targets.count)))
        self.effort = np.zeros(1)
        self.path = np.zeros((1, 0), dtype=np.intp)
        self.nodes = np.zeros((1, 0), dtype=np.intp)
        self.level_starts: list[np.ndarray] = []  # per level, each node's piece start state (n_k, 4)
        self.expanded = self.pruned_altitude = self.pruned_terrain = self.pruned_bound = 0
        self._optimistic: np.ndarray | None = None  # ``optimistic`` of the frontier as it stands
        self._kernel_args: _KernelArgs | None = None
        #: whether the last level, grown against a floor (``joint.NodeBound``), leaves out the
        #: leaves whose last inputs that hover (v = 0) turn somewhere: each moves as the one with
        #: those turns set to 0, at gamma h |omega| more cost per turn, so it is worse whatever
        #: the others fly (set by ``MpcPlanner`` where that beats the tie tolerance)
        self.drop_hovering_turns = False

    @classmethod
    def following(cls, tree: UavTree, leaf: int, controls: Control, problem: PlanningProblem, terrain: Terrain,
                  targets: Targets, n_sub: int, tuning: MpcTuning = DEFAULT_TUNING) -> "TreeBuilder":
        """A builder whose frontier is one leaf of a shorter horizon's tree over the same first
        samples (its inputs, pieces, QoS, effort), to grow on from there: what growing this
        problem's tree along that leaf's inputs would hold."""
        N = tree.leaf_controls.shape[1]
        if N == 0:
            raise ValueError("a leaf of a tree of no levels has nothing to follow")
        starts = tree.pieces[tree.piece_offset + tree.leaf_nodes[:, leaf]]  # (N, 4)
        path = tree.leaf_controls[leaf]
        builder = cls(_state(starts[:1]), controls, problem, terrain, targets, n_sub, tuning)
        builder.ends4 = piece_end(np.ascontiguousarray(starts[-1]), tree.inputs[path[-1]], problem.planner.h)[None]
        builder.qos = QosTable.whole(tree.leaf_qos.row(leaf)[None])
        builder.effort = tree.leaf_effort[leaf:leaf + 1].copy()
        builder.path = path[None].astype(np.intp)
        builder.nodes = np.zeros((1, N), dtype=np.intp)
        builder.level_starts = [starts[k:k + 1].copy() for k in range(N)]
        return builder

    @classmethod
    def continuing(cls, grown: "TreeBuilder", problem: PlanningProblem, targets: Targets) -> "TreeBuilder":
        """A builder for ``problem`` (a longer horizon) whose frontier is a copy of ``grown``'s,
        a shorter horizon's tree grown in full (no filter) over the same first samples: what
        this problem's first levels hold before any node bound (the caller cuts it, ``prune``).
        Its counters start at 0 (``grown``'s work is the shorter horizon's)."""
        if grown.level == 0 or grown.qos.tiered:
            raise ValueError("a grown frontier of at least one level, its QoS whole, is continued")
        builder = cls(_state(grown.level_starts[0][:1]), grown.controls, problem, grown.terrain, targets,
                      grown.n_sub, grown.tuning)
        builder.ends4, builder.effort, builder.path, builder.nodes = (
            a.copy() for a in (grown.ends4, grown.effort, grown.path, grown.nodes))
        builder.qos = QosTable.whole(grown.qos.own.copy())
        builder.level_starts = list(grown.level_starts)  # read only: the frontier cuts copy none of them
        return builder

    def grown(self, node_filter: NodeFilter | None = None) -> "TreeBuilder":
        """This builder, ``expand``-ed (with ``node_filter``) to the horizon's N levels."""
        while self.level < self.problem.planner.N:
            self.expand(node_filter)
        return self

    @property
    def level(self) -> int:
        return self.path.shape[1]

    @property
    def ends(self) -> UavState:
        """The frontier nodes' end states."""
        return _state(self.ends4)

    def expand(self, node_filter: NodeFilter | None = None) -> None:
        """Add the next level: every input of set (8) from every frontier node, keeping the
        children whose piece keeps (2) and (4) and that ``node_filter(k, qos, cost, ends, path)``
        keeps, when given (k the new level's index; the children's QoS so far, ``cost`` so far:
        gamma effort plus ``terminal_bound``, end states, input indices), (4) then checked on
        those only.  A filter with ``bound_terms`` (``joint.NodeBound``) runs in the kernel."""
        b = len(self.controls.v)
        ps = self.problem.planner
        n = len(self.ends4)
        samples = ps.samples_per_step if self._own_only() else (self.level + 1) * ps.samples_per_step
        need = n * b * (samples * max(self.targets.count, 1) + 16) * 8
        if need > ps.max_memory * 1e9:
            raise SearchTooLarge(f"level {self.level + 1} of a UAV's search tree would hold up to {n * b:,} "
                                 f"nodes, {need / 1e9:.1f} GB, above planner.max_memory = {ps.max_memory:g} GB: "
                                 f"lower planner.N or the levels, or use planner.mode = \"bounded\"")
        per_chunk = max(1, self.tuning.children_per_chunk // b)  # bounded memory: children in chunks of parents
        level = _Level()
        for lo in range(0, n, per_chunk):
            hi = min(lo + per_chunk, n)
            part = list(self._children(np.arange(lo, hi), node_filter))
            part[1] = None  # the children's inputs: the path holds their indices
            if n <= per_chunk:  # one chunk: its arrays as they are
                level.parts = part
            else:  # several: each chunk's children copied into the level's buffers (``_Level``)
                level.add(part, capacity=n * b)
        src, _, ends, rows, qos, effort, path, later = level.arrays()
        self.nodes = np.concatenate([self.nodes[rows], np.arange(len(rows))[:, None]], axis=1)
        self.level_starts.append(src)
        table = QosTable.below(self.qos.own, rows, qos) if self._own_only() else QosTable.whole(qos)
        self.ends4, self.qos, self.effort, self.path = ends, table, effort, path
        # the kernel's reachable-set values at the later samples (a NodeBound level): the
        # frontier's optimistic QoS without computing them again
        self._optimistic = self._extension(later) if len(later) == len(qos) and later.shape[1] else None

    def _large(self) -> bool:
        """Whether the frontier's children would be at least ``MpcTuning.tiered_from``."""
        return len(self.ends4) * len(self.controls.v) >= self.tuning.tiered_from

    def _own_only(self) -> bool:
        """Whether the next level's children hold their own piece's QoS only, their parents' by
        reference (``qos_table.QosTable``): a last level of at least ``MpcTuning.tiered_from`` children."""
        last = (self.level + 1) * self.problem.planner.samples_per_step == len(self.targets.positions)
        return last and self._large()

    def _extension(self, later: np.ndarray) -> QosTable:
        """The frontier's QoS followed by ``later`` (n, S - P, H): by reference for a large
        frontier (``_large``; ``QosTable.followed_by``), else whole."""
        if self._large() and not self.qos.tiered:
            return self.qos.followed_by(later)
        return self.qos.extended(later)

    def optimistic(self, times: np.ndarray) -> QosTable:
        """The frontier's QoS at the samples so far extended to all ``times`` by
        ``optimistic_qos`` (n, S, H) (kept until the frontier changes; by reference for a
        large frontier, ``_extension``)."""
        if self._optimistic is None:
            if self.qos.shape[1] == len(times):
                self._optimistic = self.qos
            else:
                self._optimistic = self._extension(later_qos(self.qos.shape[1], self.ends, times, self.targets,
                                                             self.problem))
        return self._optimistic

    def forget_optimistic(self) -> None:
        """Release the frontier's optimistic QoS (``optimistic`` computes it again if asked)."""
        self._optimistic = None

    def prune(self, node_filter: NodeFilter, pairwise: np.ndarray | None = None) -> int:
        """Drop the frontier nodes that ``node_filter`` (called as in ``expand``, on the frontier
        as it stands) rejects: after the other UAVs' frontiers shrank, a bound against them
        may cut nodes it kept before.  ``pairwise``: the optimistic QoS's pairwise terms when
        known (n, H).  Returns how many were dropped (also counted in ``pruned_bound``).  The
        frontier's arrays are cut in place (``_compact``): a frontier handed out before
        (``joint.optimistic_frontier``) is stale once this drops a node and must be replaced."""
        if self.level == 0 or len(self.effort) == 0:
            return 0
        cost = self.frontier_cost()
        if hasattr(node_filter, "keeps"):  # a NodeBound: on the optimistic QoS kept for the frontier
            keep = np.flatnonzero(node_filter.keeps(self.optimistic(node_filter.times), cost, pairwise))
        else:
            keep = np.flatnonzero(node_filter(self.level - 1, self.qos.full(), cost, self.ends, self.path))
        dropped = len(self.effort) - len(keep)
        if dropped:
            opt = self._optimistic
            same = opt is self.qos  # after the last level: one table
            by_reference = opt is not None and opt.tiered and opt.prefix is self.qos.own  # ``_extension``
            self.ends4, self.effort, self.path, self.nodes = (
                _compact(a, keep) for a in (self.ends4, self.effort, self.path, self.nodes))
            self.qos = _compact_table(self.qos, keep)
            if by_reference:  # its prefix, the frontier's table, was cut in place: row i is node i
                self._optimistic = QosTable(self.qos.own, np.arange(len(keep), dtype=np.intp), _compact(opt.own, keep))
            elif opt is not None:
                self._optimistic = self.qos if same else _compact_table(opt, keep)
            self.pruned_bound += dropped
        return dropped

    def frontier_cost(self) -> np.ndarray:
        """The frontier nodes' cost so far (n,): gamma effort and the terminal term's lower
        bound over their completions."""
        cost = self.problem.objective.gamma * self.effort
        terminal = self.terminal_bound(self.ends, self.level)
        return cost if terminal is None else cost + terminal

    def children_tree(self, parents: np.ndarray, node_filter: NodeFilter | None) -> UavTree:
        """The children of some frontier nodes (``parents``, ascending rows) as the leaves of
        a tree, the frontier left as it is: ``expand`` then ``tree`` for those nodes only (the
        last level searched in parts, ``in_parts``).  Its counters are the builder's."""
        src, _, ends, rows, qos, effort, path, _ = self._children(np.asarray(parents, dtype=np.intp), node_filter)
        qos = QosTable.below(self.qos.own, rows, qos) if self._own_only() else QosTable.whole(qos)
        nodes = np.concatenate([self.nodes[rows], np.arange(len(rows))[:, None]], axis=1)
        before = sum(len(a) for a in self.level_starts)
        offset = np.append(np.cumsum([0] + [len(a) for a in self.level_starts])[:-1], before).astype(np.intp)
        return UavTree(path, qos, effort, np.ascontiguousarray(nodes.T), np.concatenate(self.level_starts + [src]),
                       offset, self.inputs_table(), 0, 0, 0, 0, self.terminal_bound(_state(ends), self.level + 1))

    def _children(self, parents: np.ndarray, node_filter: NodeFilter | None):
        """The surviving children of some frontier nodes (``grow.grow_level``, compiled):
        their piece start states (C, 4), inputs (C, 3), end states (C, 4), parent rows, QoS
        so far (this piece's only when it covers the last samples, ``_own_only``), effort so
        far, input indices.  Any filter without ``bound_terms`` is applied to the children
        that keep (2) (given their whole QoS), and (4) checked on those it keeps."""
        sc, targets = self.problem, self.targets
        ps = sc.planner
        k = self.level
        S, H = len(targets.positions), targets.count
        terms = getattr(node_filter, "bound_terms", None)
        if terms is not None:
            if targets.climb != 0.0 or targets.turning or targets.age_value is not None \
                    or targets.terminal_ends is not None:
                raise ValueError("the compiled node bound has no climb, turn, detour or age-of-information term: "
                                 "planners with them search by best response only")
            q_free, b_free, e_free, alone, own_free, floor, times, w = terms()
            mode = 1
        else:
            q_free, b_free, e_free = np.full((S, H), -np.inf), np.zeros(H), 0.0
            alone, own_free, floor = np.full(len(targets.starts), np.inf), 0.0, -np.inf
            times, w = np.zeros(S), np.zeros(S)
            mode = 0 if node_filter is None else 2
        parents = np.ascontiguousarray(parents, dtype=np.intp)
        slot = state_slots(self.ends4, parents)  # the same state, the same slot
        kernel = self._kernel()
        if self.qos.prefix.shape[1]:
            raise ValueError("a frontier that covers every sample has no next level")
        own_only = self._own_only()
        free = tuple(Free(q_free, b_free, float(e_free), np.asarray(alone, dtype=float), float(own_free)))
        bound = LevelBound(mode, floor, np.asarray(times, dtype=float), free, kernel.terminal, (ps.N - (k + 1)) * ps.h)
        weights = (np.asarray(w, dtype=float), *kernel.weights[1:])  # its Weights with this level's sample weights
        src, inputs, ends, rows, qos, effort, path, later, expanded, n_alt, n_ter, n_bnd = grow_level(*plain(
            Frontier(self.ends4, self.qos.own, self.effort, self.path), parents, slot, k, kernel.inputs, kernel.sight,
            kernel.grid, kernel.flight, weights, bound, own_only,
            not (self.drop_hovering_turns and mode == 1 and k == ps.N - 1)))
        self.expanded += int(expanded)
        self.pruned_altitude += int(n_alt)
        self.pruned_terrain += int(n_ter)
        self.pruned_bound += int(n_bnd)
        if mode == 2 and len(rows):
            cost = sc.objective.gamma * effort
            terminal_lb = self.terminal_bound(_state(ends), k + 1)
            if terminal_lb is not None:
                cost = cost + terminal_lb
            whole = QosTable.below(self.qos.own, rows, qos).full() if own_only else qos
            alive = np.flatnonzero(node_filter(k, whole, cost, _state(ends), path))
            self.pruned_bound += len(rows) - len(alive)
            alive = alive[self._clear_of_terrain(_state(src[alive]), _control(inputs[alive]))]
            src, inputs, ends, rows, qos, effort, path = (a[alive] for a in
                                                          (src, inputs, ends, rows, qos, effort, path))
            later = later[alive] if len(later) else later
        return src, inputs, ends, rows, qos, effort, path, later

    def _kernel(self) -> "_KernelArgs":
        """``grow_level``'s arguments that do not change while the tree grows (built once)."""
        if self._kernel_args is None:
            sc, terrain, targets = self.problem, self.terrain, self.targets
            con, lim, ob = sc.constraints, sc.limits, sc.objective
            self._kernel_args = _KernelArgs(*plain(
                Inputs(*self.controls.rows),
                Sight(np.ascontiguousarray(targets.positions, dtype=float), targets.lifted(terrain),
                      float(np.tan(sc.cone_angle / 2)), sc.line_of_sight, LOS_TOLERANCE, targets.closest),
                grid_of(terrain),
                Flight(sc.planner.h, sc.planner.samples_per_step, self.n_sub, con.terrain_margin, con.z_min, con.z_max,
                       lim.v_max, lim.omega_max, lim.u_max),
                Weights(np.zeros(0), targets.starts.astype(np.intp), targets.weights.astype(float),
                        ob.aggregation == "worst", ob.beta, ob.gamma, ob.c),
                targets.terminal if targets.terminal is not None else np.zeros(0), ob.c))
        return self._kernel_args

    def _clear_of_terrain(self, src: UavState, ctl: Control) -> np.ndarray:
        """(4) along each piece (compiled continuous check); counts the cut ones."""
        terrain, sc = self.terrain, self.problem
        ok = pieces_clear_of_terrain(
            np.column_stack([src.x, src.y, src.z, src.heading]), np.column_stack([ctl.v, ctl.omega, ctl.u]),
            sc.planner.h, self.n_sub, terrain.heights, float(terrain.x0), float(terrain.y0), float(terrain.dx),
            float(terrain.dy), terrain.max_slope, sc.constraints.terrain_margin)
        self.pruned_terrain += int((~ok).sum())
        return ok

    def tree(self) -> UavTree:
        """The frontier as leaves (after N levels: the UAV's feasible sequences)."""
        sizes = [len(a) for a in self.level_starts]
        offset = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.intp) if sizes else np.zeros(0, np.intp)
        pieces = np.concatenate(self.level_starts) if sizes else np.zeros((0, 4))
        return UavTree(self.path, self.qos, self.effort, np.ascontiguousarray(self.nodes.T), pieces, offset,
                       self.inputs_table(), self.expanded, self.pruned_altitude, self.pruned_terrain,
                       self.pruned_bound, self.terminal_bound(self.ends, self.level))

    def standing_qos(self, first: int) -> np.ndarray:
        """The QoS of the frontier nodes if each stays at its end state (hovering), at the
        samples from ``first`` on: (n, S - first, H) (compiled ``grow.standing_qos``; the
        same values as ``hypotheses.node_qos`` of the end positions at each sample)."""
        k = self._kernel()
        ends = self.ends4
        if len(ends) < self.tuning.standing_once_from:
            return standing_qos(ends, first, k.sight, k.c, k.grid)
        slot = state_slots(ends, np.arange(len(ends)))  # nodes in the same state (climbs in another order)
        rows = np.unique(slot, return_index=True)[1]
        qos = standing_qos(ends[rows], first, k.sight, k.c, k.grid)
        return qos if len(rows) == len(ends) else qos[slot]

    def inputs_table(self) -> np.ndarray:
        """The input set (8) as rows (v, omega, u) (b, 3), in the order of its indices."""
        return Inputs(*self._kernel().inputs).controls

    def terminal_bound(self, ends: UavState, level: int, hovering: bool = False) -> np.ndarray | None:
        """The terminal term's cost of nodes at ``level`` with end states ``ends``: exact at
        level N (or when ``hovering`` to the end), else a lower bound over their
        completions (``terminal.terminal_cost``), plus the team planner's climb term
        (``climb_cost``).  None without either."""
        t, climb = self.targets.terminal, self.targets.climb
        if t is None and climb == 0.0:
            return None
        sc = self.problem
        tau = 0.0 if hovering else (sc.planner.N - level) * sc.planner.h
        out = None
        if t is not None:
            out = terminal_cost(ends.x, ends.y, ends.z, tau, self.targets.pull_points(), t,
                                sc.limits.v_max, sc.limits.u_max, sc.constraints.z_max,
                                float(np.tan(sc.cone_angle / 2)))
        if t is not None and self.targets.turning and tau == 0.0:
            out = out + turn_cost(ends, self.targets.pull_points(), t, sc.limits.v_max,
                                  sc.limits.omega_max, float(np.tan(sc.cone_angle / 2)))
        if climb != 0.0:
            below = climb_cost(ends.z, tau, climb, sc.limits.u_max, sc.constraints.z_max)
            out = below if out is None else out + below
        return out


#: rows moved at once by ``_compact``
COMPACT_ROWS = 1 << 16


def _compact(a: np.ndarray, keep: np.ndarray) -> np.ndarray:
    """``a[keep]`` for ascending ``keep``, in place: the kept rows moved to the front of
    ``a`` in blocks (row keep[i] >= i is read before row i is written), and a view of
    them returned.  The frontier is not held twice while it is cut; arrays that share
    ``a`` (an ``optimistic_frontier`` handed out before) see the moved rows."""
    k = len(keep)
    for lo in range(0, k, COMPACT_ROWS):
        hi = min(lo + COMPACT_ROWS, k)
        if keep[lo] != lo or keep[hi - 1] != hi - 1:
            a[lo:hi] = a[keep[lo:hi]]
    return a[:k]


def _compact_table(t: QosTable, keep: np.ndarray) -> QosTable:
    """``_compact`` of a table's rows (its prefix shared, not cut)."""
    parent = _compact(t.parent, keep) if len(t.parent) else t.parent
    return QosTable(t.prefix, parent, _compact(t.own, keep))


@dataclass(frozen=True)
class _KernelArgs:
    """What ``grow.grow_level`` reads of a builder that does not change while it grows: set
    (8), the QoS's sight lines, the DEM, the piece and its constraints, the objective's
    weights (their ``w`` set per level) and the terminal weights (empty: none)."""

    inputs: tuple  # a bundles.Inputs as a plain tuple (bundles.plain), and so on
    sight: tuple
    grid: tuple
    flight: tuple
    weights: tuple
    terminal: np.ndarray
    c: float  # the QoS of an unseen vehicle is -c


class _Level:
    """A tree level's children gathered chunk by chunk (``TreeBuilder.expand``): each
    chunk's rows copied once, out of the kernel's buffers into the level's, made for every
    child of the level (``capacity``: n x b rows, checked against ``planner.max_memory``
    before it grows) and cut to the rows held at the end: memory never written is never
    resident, and the cut (``ndarray.resize``, a shrinking realloc) does not copy (joining
    copies of the chunks had copied every row twice)."""

    def __init__(self) -> None:
        self.parts: list | None = None  # one chunk's arrays (a level of one chunk, or no child yet)
        self.mine: list[bool] = []  # the fields with a row per child (the others hold no rows)
        self.buffers: list | None = None
        self.used = 0

    def add(self, part: list, capacity: int) -> None:
        """Append a chunk's arrays (None: not kept; an array of 0 rows where the kernel
        returned none for any child); ``capacity``: the most rows the level can hold."""
        rows = len(part[3])
        if rows == 0:
            if self.parts is None:  # the level's arrays if no chunk has a child
                self.parts = part
            return
        if self.buffers is None:
            self.mine = [a is not None and len(a) == rows for a in part]
            self.buffers = [np.empty((capacity,) + a.shape[1:], dtype=a.dtype) if mine else a
                            for a, mine in zip(part, self.mine)]
        if self.used + rows > len(self.buffers[3]):
            raise ValueError(f"a tree level of more than {capacity} children")
        for buf, a, mine in zip(self.buffers, part, self.mine):
            if mine:
                buf[self.used:self.used + rows] = a
        self.used += rows

    def arrays(self) -> list:
        """The level's arrays, each of the rows held."""
        if self.buffers is None:
            return self.parts
        for buf, mine in zip(self.buffers, self.mine):
            if mine:
                buf.resize((self.used,) + buf.shape[1:], refcheck=False)
        return self.buffers


def _state(a: np.ndarray) -> UavState:
    """(n, 4) rows x, y, z, heading as a UavState."""
    return UavState(a[:, 0], a[:, 1], a[:, 2], a[:, 3])


def _control(a: np.ndarray) -> Control:
    """(n, 3) rows v, omega, u as a Control."""
    return Control(a[:, 0], a[:, 1], a[:, 2])
