"""Objective (7) for partial joint assignments (compiled): the exact value of candidate
leaves of one UAV with the others fixed (``exact_values``), and its upper bound with some
UAVs free, their QoS replaced by elementwise maxima over their feasible sequences and their
effort by its minimum (``bound_values``; each term of (7) is non-decreasing in every QoS
value).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def exact_values(fixed, qp, par, rows, cands, weights):
    """(7) for candidates ``cands`` of one UAV.

    ``fixed`` (``bundles.Fixed``): the other UAVs' max QoS, summed pairwise terms and summed
    effort; qp, par and ``rows`` (``bundles.Rows``): the candidate UAV's leaves' QoS
    (``qos_table.QosTable.kernel``: rows.q (n, S, H) with qp and par None, or by reference:
    sample s < P of leaf l is qp[par[l], s], later ones q[l, s - P]), pairwise terms and
    costs; ``weights`` (``bundles.Weights``; its c is not read).
    """
    out = np.empty(cands.shape[0])
    V = np.empty(fixed[0].shape[1])
    for k in range(cands.shape[0]):
        out[k] = exact_one(fixed, qp, par, rows, cands[k], weights, V)
    return out


@njit(cache=True)
def exact_one(fixed, qp, par, rows, c, weights, V):
    """``exact_values`` of one candidate row ``c`` (V: a work array (H,))."""
    q_fix, b_fix, e_fix = fixed
    q, b, e = rows
    w, starts, hyp_weights, worst, beta, gamma, _ = weights
    S, H = q_fix.shape
    L = starts.shape[0]
    # the same sums for both forms of the table; numba compiles the branch of the form it
    # is given only (qp None: the (n, S, H) array, as fast as before the form by reference)
    if qp is None:
        for h in range(H):
            acc = 0.0
            for s in range(S):
                a = q_fix[s, h]
                x = q[c, s, h]
                acc += w[s] * (a if a > x else x)
            V[h] = acc
    else:
        P = qp.shape[1]
        pr = par[c]
        for h in range(H):
            acc = 0.0
            for s in range(S):
                a = q_fix[s, h]
                x = qp[pr, s, h] if s < P else q[c, s - P, h]
                acc += w[s] * (a if a > x else x)
            V[h] = acc
    coverage = np.inf
    pairwise = 0.0
    for j in range(L):
        lo = starts[j]
        hi = starts[j + 1] if j + 1 < L else H
        if worst:
            vj = np.inf
            bj = np.inf
            for h in range(lo, hi):
                if hyp_weights[h] > 0:
                    bh = b_fix[h] + b[c, h]
                    if V[h] < vj:
                        vj = V[h]
                    if bh < bj:
                        bj = bh
        else:
            total = 0.0
            vj = 0.0
            bj = 0.0
            for h in range(lo, hi):
                if hyp_weights[h] > 0:
                    total += hyp_weights[h]
                    vj += hyp_weights[h] * V[h]
                    bj += hyp_weights[h] * (b_fix[h] + b[c, h])
            total = max(total, 1e-300)
            vj /= total
            bj /= total
        if vj < coverage:
            coverage = vj
        pairwise += bj
    if L == 0:
        coverage = 0.0
    return coverage + beta * pairwise - gamma * (e_fix + e[c])


@njit(cache=True)
def bound_values(fixed, free, qp, par, rows, cands, weights):
    """Upper bounds (a), (b), (c) of (7) for candidates ``cands`` of one UAV with some
    other UAVs free: what ``_Search.values_reference`` computes, in one pass.

    ``fixed`` (``bundles.Fixed``): the fixed UAVs' max QoS (-inf if none), summed pairwise
    terms, summed effort; ``free`` (``bundles.Free``): the free UAVs' elementwise QoS maxima,
    summed pairwise maxima, summed effort minima, bound (b)'s per-vehicle term and bound
    (c)'s sum of their best separable parts; qp, par, ``rows``: the candidate UAV's leaves
    (as in ``exact_values``).
    """
    out = np.empty(cands.shape[0])
    V = np.empty(fixed[0].shape[1])
    G = np.empty(fixed[0].shape[1])
    for k in range(cands.shape[0]):
        out[k] = bound_one(fixed, free, qp, par, rows, cands[k], weights, V, G)
    return out


@njit(cache=True)
def bound_one(fixed, free, qp, par, rows, cd, weights, V, G):
    """``bound_values`` of one candidate row ``cd`` (V, G: work arrays (H,)).  A row that
    dominates some leaves (QoS and pairwise terms at least theirs, cost at most theirs:
    a group's aggregate) gets a bound of all of them (every term is monotone)."""
    q_fix, b_fix, e_fix = fixed
    q_free, b_free, e_free, alone, own_free = free
    q, b, e = rows
    w, starts, hyp_weights, worst, beta, gamma, c = weights
    S, H = q_fix.shape
    if qp is None:  # the table's two forms, as in ``exact_one``
        for h in range(H):
            acc = 0.0
            gain = 0.0
            for s in range(S):
                own = q[cd, s, h]
                if q_fix[s, h] > own:
                    own = q_fix[s, h]
                best = own if own > q_free[s, h] else q_free[s, h]
                acc += w[s] * best
                if own + c > 0.0:
                    gain += w[s] * (own + c)
            V[h] = acc
            G[h] = gain
    else:
        P = qp.shape[1]
        pr = par[cd]
        for h in range(H):
            acc = 0.0
            gain = 0.0
            for s in range(S):
                own = qp[pr, s, h] if s < P else q[cd, s - P, h]
                if q_fix[s, h] > own:
                    own = q_fix[s, h]
                best = own if own > q_free[s, h] else q_free[s, h]
                acc += w[s] * best
                if own + c > 0.0:
                    gain += w[s] * (own + c)
            V[h] = acc
            G[h] = gain
    return bound_finish(V, G, b_fix, b[cd], e_fix, e[cd], b_free, e_free, alone, own_free, starts, hyp_weights, worst,
                        beta, gamma)


@njit(cache=True, inline="always")
def bound_finish(V, G, b_fix, b_row, e_fix, e, b_free, e_free, alone, own_free, starts, hyp_weights, worst, beta,
                 gamma):
    """``bound_one`` from its sums over the samples: V (H,) the QoS integrals with the free
    UAVs' maxima, G (H,) the gains over -c; b_row (H,), e the candidate's pairwise terms and
    cost."""
    H = V.shape[0]
    L = starts.shape[0]
    coverage = np.inf
    pairwise = 0.0
    pairwise_own = 0.0
    for j in range(L):
        lo = starts[j]
        hi = starts[j + 1] if j + 1 < L else H
        if worst:
            vj = np.inf
            bj = np.inf
            oj = np.inf
            extra = -np.inf
            for h in range(lo, hi):
                if G[h] > extra:
                    extra = G[h]
                if hyp_weights[h] > 0:
                    own_b = b_fix[h] + b_row[h]
                    if V[h] < vj:
                        vj = V[h]
                    if own_b + b_free[h] < bj:
                        bj = own_b + b_free[h]
                    if own_b < oj:
                        oj = own_b
        else:
            total = 0.0
            vj = 0.0
            bj = 0.0
            oj = 0.0
            extra = 0.0
            for h in range(lo, hi):
                if hyp_weights[h] > 0:
                    wt = hyp_weights[h]
                    own_b = b_fix[h] + b_row[h]
                    total += wt
                    vj += wt * V[h]
                    bj += wt * (own_b + b_free[h])
                    oj += wt * own_b
                    extra += wt * G[h]
            total = max(total, 1e-300)
            vj /= total
            bj /= total
            oj /= total
            extra /= total
        if alone[j] + extra < vj:
            vj = alone[j] + extra
        if vj < coverage:
            coverage = vj
        pairwise += bj
        pairwise_own += oj
    if L == 0:
        coverage = 0.0
    value = coverage + beta * pairwise - gamma * (e_fix + e + e_free)
    other = coverage + beta * pairwise_own - gamma * (e_fix + e) + own_free
    return value if value < other else other
