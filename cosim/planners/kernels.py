"""Compiled inner loop of the MPC search (numba).

``exact_values`` evaluates objective (7) for one UAV's candidate sequences with
every other UAV fixed: the hot path of the branch and bound, where numpy's
per-operation passes over (candidates x samples x hypotheses) arrays dominated.
It computes exactly what ``_Search.values`` computes with no free UAV (the
oracle tests run through it).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def exact_values(q_fix, b_fix, e_fix, q, b, e, cands, w, starts, hyp_weights, worst, beta, gamma):
    """(7) for candidates ``cands`` of one UAV.

    q_fix (S, H), b_fix (H,), e_fix: the other UAVs' max QoS, summed pairwise terms,
    summed effort; q (n, S, H), b (n, H), e (n,): the candidate UAV's leaves;
    w (S,) sample weights; starts (L,) first hypothesis of each vehicle; hyp_weights
    (H,) (<= 0: ignored); worst: aggregation "worst" (else "mean").
    """
    S, H = q_fix.shape
    L = starts.shape[0]
    out = np.empty(cands.shape[0])
    V = np.empty(H)
    for k in range(cands.shape[0]):
        c = cands[k]
        for h in range(H):
            acc = 0.0
            for s in range(S):
                a = q_fix[s, h]
                x = q[c, s, h]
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
        out[k] = coverage + beta * pairwise - gamma * (e_fix + e[c])
    return out
