"""The compiled joint branch and bound (numba): one call per search, no Python per node.

The search space is the product of the UAVs' trees (``builder.UavTree``: each UAV's
feasible sequences, numbered lexicographically).  Every tree is seen through its
*groups*: at each level, the leaves that share their first inputs, with an aggregate
that dominates every leaf in the group (elementwise maximum of the QoS and of the
pairwise terms, minimum of the cost: ``groups.tree_groups``).  Because every term of (7) and
every bound is non-decreasing in each QoS value and non-increasing in cost,
``bounds.objective.bound_one`` applied to a group's aggregate bounds every joint solution
through any of its leaves.

The search is depth first with an explicit stack of frames, one per (UAV, level):
UAV m's tree is walked from its root down to a leaf, that leaf fixed, then UAV m + 1's
tree from its root, and so on.  A frame holds the children of one node with their
bounds, sorted best first (ties: lower index first); a child is entered only if its
bound may beat the best value found (``beats``: above it by more than the tie
tolerance, or tied and holding a lexicographically smaller index tuple).  The UAVs
not fixed yet enter every bound through their whole trees (``free`` terms); the last
UAV's leaves are evaluated exactly (``bounds.objective.exact_one``).  Constraint (3) is checked
when a leaf is fixed, against every UAV fixed before it.  Memory: the frames, K x
levels x b numbers; the leaves that cannot win are never evaluated below a group
whose bound cannot win.

*Sibling bounds* (``share``, the exact search only): the leaves of one group of UAV m
differ in their last piece only, so the walks of UAV m + 1's tree below them cut
nearly the same nodes.  From the group's second leaf on, each node of UAV m + 1 (and
after) is first bounded with UAV m at the group's aggregate instead of its leaf, once
per group (a bound for every leaf of the group, since the aggregate dominates each), and
a node whose sibling bound is below the best value found (by four tie tolerances: no
leaf of the group can then tie) is cut without its own bound.  The same optimum and the
same tie winner; fewer evaluations where the groups' walks repeat.

An exact search of two UAVs where most of the first UAV's sequences survive its root
bound goes to ``two_trees.pair_search`` instead, which refines both trees in turn
(``MpcTuning.pair_search_from``).

``best_responses``: the incumbent of ``joint.JointSearch`` (best responses from a feasible
joint solution, ``JointSearch.incumbent``) in one call over the same per-UAV arrays.

Stopping rules of the search: none (exact) or a work budget (``budget`` > 0: candidates evaluated
plus checks of (3)); when it is spent, ``open`` is the largest bound of the branches
left unexplored (the certified gap is ``open`` - best).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..bounds.objective import bound_one, exact_one
from ..constraints import leaf_separated


@njit(cache=True, inline="always")
def _eps(value):
    """``joint.tie_tolerance`` of one float (0 when it is not finite)."""
    if np.isfinite(value):
        return 1e-12 * (1.0 + abs(value))
    return 0.0


@njit(cache=True, inline="always")
def _smaller(chosen, m, first, best):
    """Whether (chosen[:m], first) < best[:m + 1] lexicographically."""
    for i in range(m):
        if chosen[i] != best[i]:
            return chosen[i] < best[i]
    return first < best[m]


@njit(cache=True, inline="always")
def beats(bound, best_value, chosen, m, first, best, have_best):
    """Whether a branch with this bound (UAVs 0..m-1 at ``chosen``, UAV m at a node whose
    first leaf is ``first``) may hold a better solution, or an equal one that wins the
    tie (``joint.JointSearch.beats``)."""
    if abs(bound - best_value) <= _eps(bound):
        return (not have_best) or _smaller(chosen, m, first, best)
    return bound > best_value


#: frames with more children than this are sorted by ``np.argsort`` (insertion sort below)
SORT_IN_PLACE_UP_TO = 64


@njit(cache=True)
def _sort_best_first(cand, bnd, n):
    """The first n entries of ``bnd`` (bounds) and ``cand`` (their nodes) sorted by bound,
    best first, ties in their order (a stable sort of -bnd: the order of
    ``np.argsort(-bnd, kind="mergesort")``), in place: an insertion sort for small frames,
    without allocating; argsort for large ones or when a bound is NaN."""
    small = n <= SORT_IN_PLACE_UP_TO
    for t in range(n):
        if np.isnan(bnd[t]):
            small = False
    if not small:
        order = np.argsort(-bnd[:n], kind="mergesort")
        tmp_c = cand[:n][order]
        tmp_b = bnd[:n][order]
        cand[:n] = tmp_c
        bnd[:n] = tmp_b
        return
    for t in range(1, n):
        b, c = bnd[t], cand[t]
        u = t
        while u > 0 and -bnd[u - 1] > -b:  # strictly worse moves back: equal bounds keep their order
            bnd[u] = bnd[u - 1]
            cand[u] = cand[u - 1]
            u -= 1
        bnd[u] = b
        cand[u] = c


@njit(cache=True)
def joint_search(trees, groups, free, weights, separation, best_value, best, budget, expanded, checked, width,
                 share):
    """The search (module docstring).

    ``trees`` (``bundles.Trees``): every UAV's leaves, in search order.  ``groups``
    (``bundles.Groups``): every UAV's groups, flat (the leaves are level n_levels[m]).
    ``free`` (``bundles.Free``, stacked per m: UAVs m+1.. free; neutral for the last).
    ``weights`` (``bundles.Weights``, gamma 1: the costs hold gamma effort); ``separation``
    (``bundles.Separation``) for (3).  ``best``: the incumbent's leaves (K,), ``best_value``
    its value (-inf: none).  ``share``: sibling bounds (``_sibling_bound``) from the second
    sibling on.  Returns best_value, best, open bound, expanded, checked, pruned by bound,
    pruned by (3).
    """
    leaf_qp, leaf_par, leaf_q, leaf_b, leaf_e, pieces, table, n_leaves = trees
    grp_q, grp_b, grp_e, grp_first, child_lo, child_hi, level_off, n_levels, root_hi = groups
    q_free, b_free, e_free, alone, own_free = free
    w, starts, hyp_weights, worst, beta, _, c = weights
    dt, n_pair, safe_distance = separation
    K = n_leaves.shape[0]
    S, H = w.shape[0], hyp_weights.shape[0]
    have_best = np.isfinite(best_value)
    best = best.copy()
    V = np.empty(H)
    Gw = np.empty(H)
    # fixed terms of UAVs 0..m-1
    q_fix = np.empty((K + 1, S, H))
    b_fix = np.zeros((K + 1, H))
    e_fix = np.zeros(K + 1)
    q_fix[0] = -np.inf
    chosen = np.zeros(K, dtype=np.intp)
    # frames: (UAV, level) -> depth base[m] + level
    base = np.zeros(K + 1, dtype=np.intp)
    for m in range(K):
        base[m + 1] = base[m] + n_levels[m] + 1
    D = base[K]
    f_uav = np.empty(D, dtype=np.intp)
    f_level = np.empty(D, dtype=np.intp)
    for m in range(K):
        for k in range(n_levels[m] + 1):
            f_uav[base[m] + k] = m
            f_level[base[m] + k] = k
    cand = np.empty((D, width), dtype=np.intp)
    bnd = np.empty((D, width))
    count = np.zeros(D, dtype=np.intp)
    pos = np.zeros(D, dtype=np.intp)
    open_bound = -np.inf
    pruned_bound = 0
    pruned_sep = 0
    stop = False
    # sibling bounds: per UAV m >= 1, the fixed terms with UAV m - 1 at its leaf's group
    # aggregate instead of the leaf (``_sibling_bound``), numbered by generation
    gen = np.zeros(K, dtype=np.intp)
    sib = np.zeros(K, dtype=np.intp)  # the group's leaves that entered UAV m's tree so far
    sib_ok = np.zeros(K, dtype=np.bool_)
    q_sib = np.empty((K, S, H))
    b_sib = np.zeros((K, H))
    e_sib = np.zeros(K)
    leaf_off = np.zeros(K + 1, dtype=np.intp)
    for m in range(K):
        leaf_off[m + 1] = leaf_off[m] + n_leaves[m]
    n_sib_g = grp_e.shape[0] if share else 0
    n_sib_l = leaf_off[K] if share else 0
    stamp_g = np.zeros(n_sib_g, dtype=np.intp)
    value_g = np.empty(n_sib_g)
    stamp_l = np.zeros(n_sib_l, dtype=np.intp)
    value_l = np.empty(n_sib_l)

    d = 0
    parent = -1
    while True:
        # ---- fill frame d: the children of ``parent`` (-1: the root) of UAV m at level k
        m, k = f_uav[d], f_level[d]
        last_level = k == n_levels[m]
        gid = -1
        if parent < 0:
            lo, hi = 0, root_hi[m]
        else:
            gid = level_off[m, k - 1] + parent
            lo, hi = child_lo[gid], child_hi[gid]
        if share and last_level and m < K - 1:  # a new group of m's leaves: UAV m + 1's next generation
            gen[m + 1] += 1
            sib[m + 1] = 0
            sib_ok[m + 1] = parent >= 0
            if parent >= 0:
                _fix_group(q_sib, b_sib, e_sib, q_fix, b_fix, e_fix, m, grp_q, grp_b, grp_e, gid)
        shared = share and m > 0 and sib_ok[m] and sib[m] >= 2 and have_best
        if shared:
            cut_below = best_value - 4.0 * _eps(best_value)
        n = 0
        # this frame's terms, the same for every child (built once: not per node)
        fixed = (q_fix[m], b_fix[m], e_fix[m])
        sibling = (q_sib[m], b_sib[m], e_sib[m])
        free_m = (q_free[m], b_free[m], e_free[m], alone[m], own_free[m])
        leaves = (leaf_q[m], leaf_b[m], leaf_e[m])
        aggregates = (grp_q, grp_b, grp_e)
        for t in range(hi - lo):
            node = lo + t
            if shared:  # first the bound of every sibling at once (computed once per generation)
                if last_level:
                    at = leaf_off[m] + node
                    if stamp_l[at] != gen[m]:
                        stamp_l[at] = gen[m]
                        expanded += 1
                        value_l[at] = _sibling_bound(sibling, free_m, leaf_qp[m], leaf_par[m], leaves, node,
                                                     m == K - 1, weights, V, Gw)
                    if value_l[at] < cut_below:
                        pruned_bound += 1
                        continue
                else:
                    at = level_off[m, k] + node
                    if stamp_g[at] != gen[m]:
                        stamp_g[at] = gen[m]
                        expanded += 1
                        value_g[at] = bound_one(sibling, free_m, None, None, aggregates, at, weights, V, Gw)
                    if value_g[at] < cut_below:
                        pruned_bound += 1
                        continue
            cand[d, n] = node
            if last_level and m == K - 1:
                bnd[d, n] = exact_one(fixed, leaf_qp[m], leaf_par[m], leaves, node, weights, V)
            elif last_level:
                bnd[d, n] = bound_one(fixed, free_m, leaf_qp[m], leaf_par[m], leaves, node, weights, V, Gw)
            else:
                bnd[d, n] = bound_one(fixed, free_m, None, None, aggregates, level_off[m, k] + node, weights, V, Gw)
            n += 1
        expanded += n
        _sort_best_first(cand[d], bnd[d], n)
        count[d] = n
        pos[d] = 0
        # ---- walk: the next child of the deepest frame with one left
        parent = -1
        while d >= 0:
            if pos[d] >= count[d]:
                d -= 1
                continue
            m, k = f_uav[d], f_level[d]
            last_level = k == n_levels[m]
            i = pos[d]
            pos[d] += 1
            node, bound = cand[d, i], bnd[d, i]
            first = node if last_level else grp_first[level_off[m, k] + node]
            if not beats(bound, best_value, chosen, m, first, best, have_best):
                pruned_bound += count[d] - i  # every later child is no better, and none earlier in the tie order
                pos[d] = count[d]
                continue
            if last_level and m > 0:  # (3) against the UAVs fixed before
                ok = True
                for j in range(m):
                    checked += 1
                    pm, pj = pieces[m], pieces[j]
                    if not leaf_separated(pm[0], pm[1], pm[2], pm[3], node, pj[0], pj[1], pj[2], pj[3], chosen[j],
                                          table, dt, n_pair, safe_distance):
                        ok = False
                        break
                if not ok:
                    pruned_sep += 1
                    continue
            if last_level and m == K - 1:  # exact and feasible: the best of this frame
                chosen[m] = node
                best_value = bound
                best[:] = chosen
                have_best = True
                pruned_bound += count[d] - i - 1
                pos[d] = count[d]
                continue
            if budget > 0 and expanded + checked >= budget:
                stop = True
                open_bound = max(open_bound, bound)
                break
            if last_level:  # fix UAV m's leaf, enter UAV m + 1's tree at its root
                chosen[m] = node
                sib[m + 1] += 1
                _fix_row(q_fix, m, leaf_qp[m], leaf_par[m], leaf_q[m], node)
                b_fix[m + 1] = b_fix[m] + leaf_b[m][node]
                e_fix[m + 1] = e_fix[m] + leaf_e[m][node]
                d = base[m + 1]
                parent = -1
            else:
                d += 1
                parent = node
            break
        if stop:
            # the other open branches: each frame's next child that could still win
            for dd in range(d + 1):
                m, k = f_uav[dd], f_level[dd]
                for i in range(pos[dd], count[dd]):
                    node = cand[dd, i]
                    first = node if k == n_levels[m] else grp_first[level_off[m, k] + node]
                    if beats(bnd[dd, i], best_value, chosen, m, first, best, have_best):
                        open_bound = max(open_bound, bnd[dd, i])
                        break
            break
        if d < 0:
            break
    return best_value, best, open_bound, expanded, checked, pruned_bound, pruned_sep


@njit(cache=True, inline="always")
def _sibling_bound(sib, free, qp, par, rows, node, last, weights, V, Gw):
    """A bound of a leaf of UAV m for every leaf of UAV m - 1's group at once (``sib``, a
    ``bundles.Fixed``: the fixed terms with that group's aggregate, which dominates each of
    its leaves, so every term is at least the leaf's): exact for the last UAV."""
    if last:
        return exact_one(sib, qp, par, rows, node, weights, V)
    return bound_one(sib, free, qp, par, rows, node, weights, V, Gw)


@njit(cache=True)
def _fix_group(q_sib, b_sib, e_sib, q_fix, b_fix, e_fix, m, grp_q, grp_b, grp_e, gid):
    """UAV m + 1's sibling terms: the fixed terms of UAVs 0..m-1 with UAV m's group ``gid``
    (its aggregate) added."""
    S, H = q_fix.shape[1], q_fix.shape[2]
    for s in range(S):
        for h in range(H):
            a = q_fix[m, s, h]
            x = grp_q[gid, s, h]
            q_sib[m + 1, s, h] = a if a >= x else x
    for h in range(H):
        b_sib[m + 1, h] = b_fix[m, h] + grp_b[gid, h]
    e_sib[m + 1] = e_fix[m] + grp_e[gid]


@njit(cache=True)
def _fix_row(q_fix, m, qp, par, q, node):
    """q_fix[m + 1] = max(q_fix[m], QoS of leaf ``node``) elementwise (np.maximum's values)."""
    S, H = q_fix.shape[1], q_fix.shape[2]
    if qp is None:
        for s in range(S):
            for h in range(H):
                x = q[node, s, h]
                a = q_fix[m, s, h]
                q_fix[m + 1, s, h] = a if a >= x else x
    else:
        P = qp.shape[1]
        for s in range(S):
            for h in range(H):
                x = qp[par[node], s, h] if s < P else q[node, s - P, h]
                a = q_fix[m, s, h]
                q_fix[m + 1, s, h] = a if a >= x else x


@njit(cache=True)
def best_responses(trees, start, rounds, weights, separation, expanded, checked):
    """``joint.JointSearch.incumbent`` in one call: best responses from the feasible joint
    solution ``start`` (K,), at most ``rounds`` rounds (0: ``start`` itself).

    ``trees``, ``weights``, ``separation``: as for ``joint_search``.
    In a round each UAV m in turn takes its best leaf given the others': every leaf of m is
    valued exactly (``bounds.objective.exact_one``, the others' terms from ``_others_fixed``), those
    above the current value by more than the tie tolerance are taken best first (ties: the
    lower leaf), and the first that keeps (3) against every other UAV (checked in UAV order
    up to the first failure, each check counted) replaces m's leaf.  The rounds end early
    when one changes nothing.
    Returns the value (7), the leaves (K,), expanded (+ the leaves valued) and checked."""
    leaf_qp, leaf_par, leaf_q, leaf_b, leaf_e, pieces, table, n_leaves = trees
    dt, n_pair, safe_distance = separation
    K = n_leaves.shape[0]
    S, H = weights[0].shape[0], weights[2].shape[0]
    current = start.copy()
    V = np.empty(H)
    q_fix = np.empty((2, S, H))
    b_fix = np.zeros(H)
    width = 1
    for m in range(K):
        width = max(width, n_leaves[m])
    vals = np.empty(width)
    ranked = np.empty(width, dtype=np.intp)
    e_fix = _others_fixed(q_fix, b_fix, leaf_qp, leaf_par, leaf_q, leaf_b, leaf_e, current, 0)
    value = exact_one((q_fix[0], b_fix, e_fix), leaf_qp[0], leaf_par[0], (leaf_q[0], leaf_b[0], leaf_e[0]),
                      current[0], weights, V)
    for _ in range(rounds):
        changed = False
        for m in range(K):
            e_fix = _others_fixed(q_fix, b_fix, leaf_qp, leaf_par, leaf_q, leaf_b, leaf_e, current, m)
            n = n_leaves[m]
            expanded += n
            cut = value + _eps(value)
            n_better = 0
            fixed = (q_fix[0], b_fix, e_fix)
            rows = (leaf_q[m], leaf_b[m], leaf_e[m])
            for c in range(n):
                vals[c] = exact_one(fixed, leaf_qp[m], leaf_par[m], rows, c, weights, V)
                if vals[c] > cut:
                    ranked[n_better] = c
                    n_better += 1
            # best first, ties by leaf: a stable sort of -value over the leaves in order
            order = np.argsort(-vals[ranked[:n_better]], kind="mergesort")
            pm = pieces[m]
            for t in range(n_better):
                c = ranked[order[t]]
                ok = True
                for i in range(K):
                    if i == m:
                        continue
                    checked += 1
                    pi = pieces[i]
                    if not leaf_separated(pm[0], pm[1], pm[2], pm[3], c, pi[0], pi[1], pi[2], pi[3], current[i],
                                          table, dt, n_pair, safe_distance):
                        ok = False
                        break
                if ok:
                    current[m] = c
                    value = vals[c]
                    changed = True
                    break
        if not changed:
            break
    return value, current, expanded, checked


@njit(cache=True)
def _others_fixed(q_fix, b_fix, leaf_qp, leaf_par, leaf_q, leaf_b, leaf_e, current, m):
    """The terms of every UAV but m at its leaf ``current[i]``, added in UAV order
    (``joint.JointSearch._fixed_terms``'s values): their QoS maxima into q_fix[0] (q_fix[1]
    a work row), their pairwise terms summed into b_fix; returns their summed cost."""
    q_fix[0] = -np.inf
    b_fix[:] = 0.0
    e_fix = 0.0
    for i in range(len(current)):
        if i == m:
            continue
        _fix_row(q_fix, 0, leaf_qp[i], leaf_par[i], leaf_q[i], current[i])
        q_fix[0] = q_fix[1]
        b_fix += leaf_b[i][current[i]]
        e_fix += leaf_e[i][current[i]]
    return e_fix
