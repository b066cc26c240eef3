"""Group aggregates and tree aggregates (numba): what the bounds of the joint search
need of each UAV's tree.

``aggregate_groups``: per group of consecutive leaves, the elementwise maxima of the QoS
and pairwise terms and the least cost; ``tree_groups``: a tree's group levels, coarse to
fine, with their aggregates (``branch_and_bound.joint_search`` walks them); ``tree_aggregates``: the
whole tree's maxima and the free UAVs' terms (``joint.JointSearch._aggregate``).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..qos_table import QosTable


@njit(cache=True)
def aggregate_groups(qp, par, q, b, e, bounds):
    """Aggregates of groups of consecutive rows (``bounds``: G + 1 row boundaries) of
    the QoS qp, par, q (n, S, H) (``qos_table.QosTable.kernel``), b (n, H), e (n,): the
    elementwise maxima of the QoS and b, the minimum of e."""
    G = bounds.shape[0] - 1
    P = 0 if qp is None else qp.shape[1]
    S, H = P + q.shape[1], q.shape[2]
    qa = np.empty((G, S, H))
    ba = np.empty((G, H))
    ea = np.empty(G)
    for g in range(G):
        lo, hi = bounds[g], bounds[g + 1]
        if qp is None:  # the table's two forms (``bounds.objective.exact_one``)
            for s in range(S):
                for h in range(H):
                    x = q[lo, s, h]
                    for r in range(lo + 1, hi):
                        if q[r, s, h] > x:
                            x = q[r, s, h]
                    qa[g, s, h] = x
        else:
            for s in range(S):
                for h in range(H):
                    x = qp[par[lo], s, h] if s < P else q[lo, s - P, h]
                    for r in range(lo + 1, hi):
                        y = qp[par[r], s, h] if s < P else q[r, s - P, h]
                        if y > x:
                            x = y
                    qa[g, s, h] = x
        for h in range(H):
            x = b[lo, h]
            for r in range(lo + 1, hi):
                if b[r, h] > x:
                    x = b[r, h]
            ba[g, h] = x
        x = e[lo]
        for r in range(lo + 1, hi):
            if e[r] < x:
                x = e[r]
        ea[g] = x
    return qa, ba, ea


def tree_groups(leaf_nodes: np.ndarray, q: QosTable, b: np.ndarray, e: np.ndarray):
    """One tree's group levels, coarse to fine, for ``joint_search``: per level (row
    boundaries into the leaves (G + 1,), children lo (G,), children hi (G,)) and the
    aggregates (``aggregate_groups``: q (G, S, H), b (G, H), e (G,)).

    ``leaf_nodes`` (N, n): each leaf's node index after 1..N inputs (non-decreasing down
    the leaves, which are in lexicographic order); q, b, e: the leaves' QoS (a
    ``qos_table.QosTable``), pairwise terms and cost.  A level is kept when it has more
    than one group and fewer than the next finer kept level (a level that does not split
    is skipped), so the deepest kept level's children are leaves.
    """
    n = len(e)
    finer = n
    kept = []
    for k in range(leaf_nodes.shape[0] - 2, -1, -1):  # the last row is the leaves themselves
        row = leaf_nodes[k]
        bounds = np.concatenate([[0], np.flatnonzero(row[1:] != row[:-1]) + 1, [n]]).astype(np.intp)
        G = len(bounds) - 1
        if 1 < G < finer:
            kept.append(bounds)
            finer = G
    kept.reverse()
    levels, aggs = [], []
    below = None  # the aggregates of the next finer level
    for k in range(len(kept) - 1, -1, -1):
        bounds = kept[k]
        if k == len(kept) - 1:
            lo, hi = bounds[:-1], bounds[1:]
            agg = aggregate_groups(*q.kernel, b, e, bounds)
        else:
            at = np.searchsorted(kept[k + 1], bounds).astype(np.intp)  # boundaries among the finer groups
            lo, hi = at[:-1], at[1:]
            agg = aggregate_groups(None, None, *below, at)
        below = agg
        levels.append((bounds, np.ascontiguousarray(lo), np.ascontiguousarray(hi)))
        aggs.append(agg)
    levels.reverse()
    aggs.reverse()
    return levels, aggs


@njit(cache=True)
def tree_aggregates(qp, par, q, p, cost, w, starts, hyp_weights, worst, beta, c):
    """What the bounds need of one tree's leaves (``joint.JointSearch._aggregate``, its
    numpy definition, in one pass): qp, par, q (n, S, H) QoS (``qos_table.QosTable.kernel``),
    p (n, H) pairwise terms, or (0, H): computed here, sum_s w_s q in the order of the
    samples (``qos_table.weighted_sums``: ``np.einsum("nsh,s->nh")``'s bits when H > 1);
    cost (n,).
    Returns the elementwise maxima of q (S, H) and p (H,), the least cost, per vehicle
    the best coverage term alone (L,) (its aggregation of p over valid hypotheses, max
    over leaves) and the most a leaf adds on top of any view (L,) (max over hypotheses
    of sum_s w_s max(q + c, 0)), max over leaves of beta sum_j max_r p - cost, and p."""
    P = 0 if qp is None else qp.shape[1]
    n, S, H = q.shape[0], P + q.shape[1], q.shape[2]
    L = starts.shape[0]
    fill = p.shape[0] != n
    pw = np.empty((n, H)) if fill else p
    q_max = np.full((S, H), -np.inf)
    b_max = np.full(H, -np.inf)
    alone = np.full(L, -np.inf)
    gain = np.full(L, -np.inf)
    own = -np.inf
    e_min = np.inf
    big = np.finfo(np.float64).max
    acc = np.empty(H)  # per hypothesis: sum_s w_s max(q + c, 0), the samples added in order
    for k in range(n):
        if cost[k] < e_min:
            e_min = cost[k]
        # one pass over the leaf's QoS: the maxima and the gains over -c
        acc[:] = 0.0
        if fill:
            pw[k, :] = 0.0
        pr = 0
        if qp is not None:
            pr = par[k]
        for s in range(S):
            ws = w[s]
            for h in range(H):
                if qp is None:  # the table's two forms (``bounds.objective.exact_one``)
                    x = q[k, s, h]
                else:
                    x = qp[pr, s, h] if s < P else q[k, s - P, h]
                if x > q_max[s, h]:
                    q_max[s, h] = x
                if fill:
                    pw[k, h] += x * ws
                x = x + c
                if x > 0.0:
                    acc[h] += ws * x
        for h in range(H):
            if pw[k, h] > b_max[h]:
                b_max[h] = pw[k, h]
        sep = 0.0
        for j in range(L):
            lo = starts[j]
            hi = starts[j + 1] if j + 1 < L else H
            if worst:
                a = big
                for h in range(lo, hi):
                    if hyp_weights[h] > 0 and pw[k, h] < a:
                        a = pw[k, h]
            else:
                total = 0.0
                a = 0.0
                for h in range(lo, hi):
                    if hyp_weights[h] > 0:
                        total += hyp_weights[h]
                        a += pw[k, h] * hyp_weights[h]
                a /= max(total, 1e-300)
            if a > alone[j]:
                alone[j] = a
            g = -np.inf
            top = -np.inf
            for h in range(lo, hi):
                if acc[h] > g:
                    g = acc[h]
                if pw[k, h] > top:
                    top = pw[k, h]
            if g > gain[j]:
                gain[j] = g
            sep += top
        value = beta * sep - cost[k]
        if value > own:
            own = value
    return q_max, b_max, e_min, alone, gain, own, pw
