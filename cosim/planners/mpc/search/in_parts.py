"""The last level of the largest tree, grown and searched in parts (exact mode).

When one UAV's last level would hold more than ``MpcTuning.chunked_from`` children (its frontier
one level up, N - 1, times b, the size of set (8)), its leaves are never all built:

1. The other UAVs finish their trees first (``MpcPlanner._grow_against`` grows them
   before this one at the last level), so this UAV's frontier nodes are bounded
   against their finished trees (``joint.NodeBound``: every other UAV free).
2. The frontier is split into *parts* of ``MpcTuning.children_per_chunk // b`` consecutive
   nodes; a part's bound is the largest bound of its nodes, which bounds every joint
   solution through any leaf below it.
3. The parts are taken best first.  A part is grown (``TreeBuilder.children_tree``,
   cut against the best value so far) and searched jointly with the other trees
   (``branch_and_bound.joint_search``: an exact search of the joint solutions through its leaves);
   once a part's bound is below the best value found, it and every later part are
   skipped.  The best over the parts is therefore the optimum.

Memory: the other trees, this UAV's frontier at N - 1 and one part, not its b times
larger last level.

Ties: the search order is one for all parts (``parts_order``): as in the search without
parts, fewest sequences surviving the root bound first, this UAV counted as its
surviving frontier nodes times b.  (Always taking this UAV last, as an earlier version did,
made one K = 3 instance 150x slower than the search without parts: with two other trees
above it, the pairs of their leaves were bounded with the part free, which ignores (3),
and almost every pair was expanded.)  Its
leaves are compared by the key node * b + last input (``node``: the index of the
leaf's parent at level N - 1, which numbers those nodes lexicographically), which
orders them as the whole tree's lexicographic numbering does; the best solution so
far enters each part's search with its key mapped into the part's numbering (below
the part: -1, above it: the part's size), so that ``branch_and_bound.beats`` decides every tie
as one search over the whole tree would.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ...base import PlannerError, PlanningProblem
from ..tree.builder import TreeBuilder, UavTree
from .joint import JointSearch, NodeBound, tie_tolerance


def chunked_uav(builders: list[TreeBuilder], problem: PlanningProblem) -> int | None:
    """The UAV whose last level is searched in parts: the one with the most last-level
    children, if they are at least its ``MpcTuning.chunked_from``; None otherwise, and when a node
    budget (``planner.max_expanded``) stops the search (its open bound needs every
    branch built)."""
    if problem.planner.max_expanded or not builders:
        return None
    sizes = [len(b.effort) * len(b.controls.v) for b in builders]
    c = int(np.argmax(sizes))
    return c if sizes[c] >= builders[c].tuning.chunked_from else None


def search_in_parts(builders: list[TreeBuilder], frontiers: JointSearch, c: int, paths: list, value: float,
                    sample_times: np.ndarray):
    """The exact joint optimum with UAV c's last level searched in parts (module
    docstring); the other builders hold finished trees, UAV c's is at level N - 1, and
    ``paths`` with ``value`` is a feasible joint solution; ``frontiers`` is the search
    over the frontiers the trees were grown against (``sample_times``: the objective's [s]).

    Returns per UAV the tree to read the result from (UAV c's: its best leaf alone, with
    its builder's counters), the chosen leaf of each, and the last part's search (its
    counters summed over all parts, the optimum's value)."""
    K = len(builders)
    others = [i for i in range(K) if i != c]
    bc = builders[c]
    b = len(bc.controls.v)
    times = np.asarray(sample_times, dtype=float)
    trees = {i: builders[i].tree() for i in others}
    best_value = value
    best_key = _key(bc, paths[c], b)
    best = {i: trees[i].leaf_of(paths[i]) for i in others}  # the best solution's leaves of the others
    best_tree: UavTree | None = None
    floor = best_value - tie_tolerance(best_value)
    bound = NodeBound(frontiers, c, floor, times).bounds(bc.optimistic(times), bc.frontier_cost(),
                                                         frontiers.pairwise[c])
    n = len(bound)
    per = max(1, bc.tuning.children_per_chunk // b)
    starts = np.arange(0, n, per)
    part_bound = np.maximum.reduceat(bound, starts) if n else np.zeros(0)
    order = parts_order(frontiers, c, int((bound >= floor).sum()) * b, floor)
    pos = order.index(c)  # the parts' place in the search order
    # the joint search over the parts: the others' aggregates are those the frontier search
    # holds (their frontiers are their finished trees), read through their trees with pieces
    search = frontiers.permuted(order)
    for k, i in enumerate(order):
        if i != c:
            search.trees[k] = trees[i]
    search.best, search.expanded, search.checked, search.pruned_bound, search.pruned_separation = None, 0, 0, 0, 0
    # UAV c's frontier enters no bound from here on (the parts grow against the others'
    # aggregates): its optimistic QoS is not held while the parts are searched
    search.release(pos)
    frontiers.release(c)
    bc.forget_optimistic()
    for j in np.lexsort((starts, -part_bound)):  # best first, then the lower part
        lo, hi = int(starts[j]), int(min(starts[j] + per, n))
        floor = best_value - tie_tolerance(best_value)
        if part_bound[j] < floor:
            bc.pruned_bound += _skipped(part_bound, floor, starts, per, n)
            break
        part = bc.children_tree(np.arange(lo, hi), NodeBound(frontiers, c, floor, times))
        if len(part.leaf_effort) == 0:
            continue
        keys = part.leaf_nodes[-2] * b + part.leaf_controls[:, -1]
        local = _position(keys, best_key, int(bc.nodes[lo, -1]) * b, int(bc.nodes[hi - 1, -1]) * b + b)
        search.replace_tree(pos, part)
        search.best_value, search.best = best_value, tuple(local if i == c else best[i] for i in order)
        search.run()
        leaf = search.best[pos]
        if 0 <= leaf < len(keys):
            best_value, best_key = search.best_value, int(keys[leaf])
            best = {i: int(search.best[k]) for k, i in enumerate(order) if i != c}
            best_tree = part.rows(np.array([leaf]))  # a copy: the part itself is not kept
        search.release(pos)  # nor held while the next part grows
        del part
    if best_tree is None:
        raise PlannerError("the known solution was cut from the last level (a bug in the node bound)")
    out = [trees.get(i) for i in range(K)]
    out[c] = dataclasses.replace(best_tree, expanded=bc.expanded, pruned_altitude=bc.pruned_altitude,
                                 pruned_terrain=bc.pruned_terrain, pruned_bound=bc.pruned_bound)
    leaves = [0] * K
    for i, leaf in best.items():
        leaves[i] = int(leaf)
    search.best_value = best_value
    return out, tuple(leaves), search


def parts_order(frontiers: JointSearch, c: int, c_count: int, floor: float) -> list[int]:
    """The UAVs' order in the search over the parts, the same for every part (ties are
    decided in it): as ``JointSearch.search_order``, fewest sequences that survive the
    root bound (every other UAV free) against ``floor`` first, ties by UAV index; UAV c's
    count is ``c_count`` (its surviving frontier nodes times b: its leaves are not built)."""
    return frontiers.search_order(floor, {c: c_count})


def _skipped(part_bound: np.ndarray, floor: float, starts: np.ndarray, per: int, n: int) -> int:
    """Frontier nodes in the parts whose bound is below ``floor`` (cut by the bound)."""
    below = np.flatnonzero(part_bound < floor)
    return int(sum(min(starts[j] + per, n) - starts[j] for j in below))


def _key(builder: TreeBuilder, path: np.ndarray, b: int) -> int:
    """The tie key of the leaf ``path`` (N input indices) below the builder's frontier."""
    rows = np.flatnonzero((builder.path == path[:-1]).all(axis=1))
    if len(rows) == 0:
        raise PlannerError("the known solution was cut from the tree (a bug in the node bound)")
    return int(builder.nodes[rows[0], -1]) * b + int(path[-1])


def _position(keys: np.ndarray, key: int, lo: int, hi: int) -> int:
    """The index standing for the leaf of tie key ``key`` in a part whose leaves have
    ``keys`` (ascending) and whose keys lie in [lo, hi): its index, -1 below the part,
    the part's size above it."""
    if key < lo:
        return -1
    if key >= hi:
        return len(keys)
    at = int(np.searchsorted(keys, key))
    if at == len(keys) or keys[at] != key:
        raise PlannerError("the best known solution was cut from its part (a bug in the node bound)")
    return at
