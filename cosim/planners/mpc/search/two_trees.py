"""The exact joint search of two UAVs over pairs of nodes (numba): one call per search.

``branch_and_bound.joint_search`` walks the first UAV's tree down to a leaf before it enters the
second UAV's, so every leaf of the first UAV whose bound with the second UAV free may
win is paired with the second tree from its root.  Where both UAVs can see the same
vehicles that bound is loose, and on the slowest K = 2, N = 6 states hundreds of
thousands of the first UAV's leaves were each walked into the second tree.

Here the search space is the product of the two trees seen through their groups
(``groups.tree_groups``) as a tree of *pairs*: a pair (node of UAV 0, node of UAV 1),
each node a group or a leaf (or the whole tree), is split on one side into its
children, the side whose node is coarser (UAV 0 on equal levels), so the two trees are
refined in turn.  A pair's bound is ``bounds.objective.bound_one`` with the node of the side not
split as the fixed UAV (its aggregate dominates each of its leaves) and the child as the
candidate; with both sides leaves it is ``bounds.objective.exact_one``, the value (7), in the
bits of ``branch_and_bound.joint_search`` (the fixed and the candidate UAV enter through a maximum
and two sums, and IEEE addition commutes).  At the start, UAV 1 whole, UAV 0's first
nodes are bounded with UAV 1 free (``branch_and_bound.joint_search``'s free terms).  The frames, the
best-first order, the tie rule (``branch_and_bound.beats``: a pair region may win a tie when its
smallest index pair is lexicographically smaller than the best's) and the check of (3)
on a pair of leaves are those of ``branch_and_bound.joint_search``; so are the sibling bounds: from
the second leaf of a group of UAV 0 on, each node of UAV 1 is first bounded with that
group's aggregate, once per group, and cut for every leaf of the group when that bound
is below the best value by four tie tolerances.

Exact searches of two UAVs only (``joint.JointSearch.run``): a search with a budget
(the bounded mode, raising the floor) keeps ``branch_and_bound.joint_search``, so its results and
certified gaps do not move.  Memory: the frames, (levels of both trees + 2) x b numbers,
and the sibling bounds' stamps (one per group and per leaf of UAV 1).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..bounds.objective import bound_one, exact_one
from ..constraints import leaf_separated
from .branch_and_bound import _eps, _sort_best_first, beats


@njit(cache=True)
def _leaf_row(qp, par, q, b, e, node, q_out, b_out):
    """q_out (S, H), b_out (H,) := leaf ``node``'s QoS (``qos_table.QosTable.kernel``) and
    pairwise terms; returns its cost."""
    S, H = q_out.shape
    if qp is None:
        for s in range(S):
            for h in range(H):
                q_out[s, h] = q[node, s, h]
    else:
        P = qp.shape[1]
        for s in range(S):
            for h in range(H):
                q_out[s, h] = qp[par[node], s, h] if s < P else q[node, s - P, h]
    for h in range(H):
        b_out[h] = b[node, h]
    return e[node]


@njit(cache=True)
def _group_row(grp_q, grp_b, grp_e, g, q_out, b_out):
    """q_out, b_out := group g's aggregate; returns its cost."""
    S, H = q_out.shape
    for s in range(S):
        for h in range(H):
            q_out[s, h] = grp_q[g, s, h]
    for h in range(H):
        b_out[h] = grp_b[g, h]
    return grp_e[g]


@njit(cache=True, inline="always")
def _first(m, k, node, n_levels, level_off, grp_first):
    """The first leaf below UAV m's node ``node`` at level k (-1: the whole tree, its leaf 0)."""
    if k < 0:
        return 0
    if k == n_levels[m]:
        return node
    return grp_first[level_off[m, k] + node]


@njit(cache=True)
def pair_search(trees, groups, free, weights, separation, best_value, best, expanded, checked, width):
    """The search (module docstring), for K = 2; the arguments are ``branch_and_bound.joint_search``'s
    (without its budget and ``share``).  Returns best_value, best, the open bound (-inf:
    searched to the end), expanded, checked, pruned by bound, pruned by (3)."""
    leaf_qp, leaf_par, leaf_q, leaf_b, leaf_e, pieces, table, n_leaves = trees
    grp_q, grp_b, grp_e, grp_first, child_lo, child_hi, level_off, n_levels, root_hi = groups
    q_free, b_free, e_free, alone, own_free = free
    w, starts, hyp_weights, worst, beta, _, c = weights
    dt, n_pair, safe_distance = separation
    S, H = w.shape[0], hyp_weights.shape[0]
    L = starts.shape[0]
    have_best = np.isfinite(best_value)
    best = best.copy()
    V = np.empty(H)
    Gw = np.empty(H)
    q_none = np.full((S, H), -np.inf)
    b_none = np.zeros(H)
    alone_none = np.full(L, np.inf)
    none = (q_none, b_none, 0.0)  # no UAV fixed
    no_free = (q_none, b_none, 0.0, alone_none, 0.0)  # no UAV free
    first_free = (q_free[0], b_free[0], e_free[0], alone[0], own_free[0])  # UAV 1 free
    fix_q = np.empty((S, H))
    fix_b = np.empty(H)
    fix_e = 0.0
    sib_q = np.empty((S, H))
    sib_b = np.empty(H)
    sib_e = 0.0
    D = n_levels[0] + n_levels[1] + 2
    cand = np.empty((D, width), dtype=np.intp)
    bnd = np.empty((D, width))
    count = np.zeros(D, dtype=np.intp)
    pos = np.zeros(D, dtype=np.intp)
    f_side = np.zeros(D, dtype=np.intp)  # the side split in frame d, the level of its children,
    f_level = np.zeros(D, dtype=np.intp)
    o_level = np.zeros(D, dtype=np.intp)  # and the other side's node (level -1: the whole tree)
    o_node = np.zeros(D, dtype=np.intp)
    chosen = np.zeros(2, dtype=np.intp)
    lev = np.full(2, -1, dtype=np.intp)  # the pair to split: per side its level and node
    idx = np.zeros(2, dtype=np.intp)
    gen = 0  # sibling bounds: numbered by UAV 0's group
    sib = 0  # that group's leaves entered so far
    stamp_g = np.zeros(grp_e.shape[0], dtype=np.intp)
    value_g = np.empty(grp_e.shape[0])
    stamp_l = np.zeros(n_leaves[1], dtype=np.intp)
    value_l = np.empty(n_leaves[1])
    pruned_bound = 0
    pruned_sep = 0
    cut_below = 0.0
    p0, p1 = pieces[0], pieces[1]
    d = 0
    while True:
        # ---- fill frame d: the pair (lev, idx) split on its coarser side
        if lev[0] == n_levels[0]:
            side = 1
        elif lev[1] == n_levels[1]:
            side = 0
        else:
            side = 0 if lev[0] <= lev[1] else 1
        o = 1 - side
        ko, io = lev[o], idx[o]
        if ko == n_levels[o]:
            fix_e = _leaf_row(leaf_qp[o], leaf_par[o], leaf_q[o], leaf_b[o], leaf_e[o], io, fix_q, fix_b)
        elif ko >= 0:
            fix_e = _group_row(grp_q, grp_b, grp_e, level_off[o, ko] + io, fix_q, fix_b)
        if lev[side] < 0:
            lo, hi = 0, root_hi[side]
        else:
            gid = level_off[side, lev[side]] + idx[side]
            lo, hi = child_lo[gid], child_hi[gid]
        k = lev[side] + 1
        leaves = k == n_levels[side]
        if side == 0 and leaves and lev[0] >= 0:  # a group of UAV 0's leaves: UAV 1's next generation
            gen += 1
            sib = 0
            sib_e = _group_row(grp_q, grp_b, grp_e, level_off[0, lev[0]] + idx[0], sib_q, sib_b)
        # (UAV 0's leaves are a group's when its tree has groups)
        shared = side == 1 and ko == n_levels[0] and n_levels[0] > 0 and sib >= 2 and have_best
        if shared:
            cut_below = best_value - 4.0 * _eps(best_value)
        n = 0
        # this frame's terms, the same for every child (built once: not per node)
        fixed = (fix_q, fix_b, fix_e)
        sibling = (sib_q, sib_b, sib_e)
        mine = (leaf_q[side], leaf_b[side], leaf_e[side])
        aggregates = (grp_q, grp_b, grp_e)
        for t in range(hi - lo):
            node = lo + t
            if shared:  # first the bound of every leaf of UAV 0's group at once
                if leaves:
                    if stamp_l[node] != gen:
                        stamp_l[node] = gen
                        expanded += 1
                        value_l[node] = exact_one(sibling, leaf_qp[1], leaf_par[1], mine, node, weights, V)
                    if value_l[node] < cut_below:
                        pruned_bound += 1
                        continue
                else:
                    at = level_off[1, k] + node
                    if stamp_g[at] != gen:
                        stamp_g[at] = gen
                        expanded += 1
                        value_g[at] = bound_one(sibling, no_free, None, None, aggregates, at, weights, V, Gw)
                    if value_g[at] < cut_below:
                        pruned_bound += 1
                        continue
            cand[d, n] = node
            if ko < 0:  # UAV 1 whole (the first frame): UAV 0's nodes with UAV 1 free
                if leaves:
                    bnd[d, n] = bound_one(none, first_free, leaf_qp[0], leaf_par[0], mine, node, weights, V, Gw)
                else:
                    bnd[d, n] = bound_one(none, first_free, None, None, aggregates, level_off[0, k] + node, weights,
                                          V, Gw)
            elif leaves and ko == n_levels[o]:  # two leaves: the value (7)
                bnd[d, n] = exact_one(fixed, leaf_qp[side], leaf_par[side], mine, node, weights, V)
            elif leaves:
                bnd[d, n] = bound_one(fixed, no_free, leaf_qp[side], leaf_par[side], mine, node, weights, V, Gw)
            else:
                bnd[d, n] = bound_one(fixed, no_free, None, None, aggregates, level_off[side, k] + node, weights, V,
                                      Gw)
            n += 1
        expanded += n
        _sort_best_first(cand[d], bnd[d], n)
        count[d] = n
        pos[d] = 0
        f_side[d] = side
        f_level[d] = k
        o_level[d] = ko
        o_node[d] = io
        # ---- walk: the next child of the deepest frame with one left
        entered = False
        while d >= 0:
            if pos[d] >= count[d]:
                d -= 1
                continue
            i = pos[d]
            pos[d] += 1
            side, k, ko, io = f_side[d], f_level[d], o_level[d], o_node[d]
            o = 1 - side
            node, bound = cand[d, i], bnd[d, i]
            first_s = _first(side, k, node, n_levels, level_off, grp_first)
            first_o = _first(o, ko, io, n_levels, level_off, grp_first)
            chosen[0] = first_s if side == 0 else first_o
            if not beats(bound, best_value, chosen, 1, first_o if side == 0 else first_s, best, have_best):
                pruned_bound += count[d] - i  # every later child is no better, and none earlier in the tie order
                pos[d] = count[d]
                continue
            if k == n_levels[side] and ko == n_levels[o]:  # two leaves: (3), then the best of this frame
                l0 = node if side == 0 else io
                l1 = io if side == 0 else node
                checked += 1
                if not leaf_separated(p1[0], p1[1], p1[2], p1[3], l1, p0[0], p0[1], p0[2], p0[3], l0, table, dt,
                                      n_pair, safe_distance):
                    pruned_sep += 1
                    continue
                best_value = bound
                best[0] = l0
                best[1] = l1
                have_best = True
                pruned_bound += count[d] - i - 1
                pos[d] = count[d]
                continue
            if side == 0 and k == n_levels[0]:
                sib += 1
            lev[side] = k
            idx[side] = node
            lev[o] = ko
            idx[o] = io
            d += 1
            entered = True
            break
        if not entered:
            break
    return best_value, best, -np.inf, expanded, checked, pruned_bound, pruned_sep
