"""A piece's QoS and bounds for ``grow.grow_level``, inlined into it (``inline="always"``).

The inputs of set (8) that differ in u only share their piece's horizontal path
(``_motions``; the inputs with v = 0 share one spot, ``_spots``): its positions and
horizontal distances are computed once per parent and path (``_motion_terms``), each
input's altitudes then give its QoS with every sight line taken as clear
(``_piece_qos``) and, traced, the QoS it has (``_traced_from_clear``).  The node bound of
``search.NodeBound`` is summed from a parent's samples so far (``_parent_sums``) and a
child's piece and later samples (``_child_bound``).

Note: numba keys ``grow_level``'s cache on the contents of ``grow.py`` only; after editing
this file, clear ``cosim/planners/mpc/__pycache__`` so that the kernel is compiled again
(touching ``grow.py`` is not enough).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ...model.exact_checks import position
from ...model.los_kernel import segment_visible
from .kernels import bound_finish


@njit(cache=True)
def _motions(controls):
    """Each input's number among the distinct (v, omega) pairs of set (8) (b,) and their count:
    inputs that differ in u only share their horizontal path."""
    b = controls.shape[0]
    out = np.empty(b, dtype=np.intp)
    n = 0
    for k in range(b):
        out[k] = -1
        for q in range(k):
            if controls[q, 0] == controls[k, 0] and controls[q, 1] == controls[k, 1]:
                out[k] = out[q]
                break
        if out[k] < 0:
            out[k] = n
            n += 1
    return out, n


@njit(cache=True)
def _spots(controls, motion_of):
    """Each input's number among the distinct horizontal paths of set (8) (b,): its motion's
    (``_motions``), but one number for every input with v = 0 (they turn on the spot: the
    same positions, bit for bit)."""
    b = controls.shape[0]
    out = motion_of.copy()
    still = -1
    for k in range(b):
        if controls[k, 0] == 0.0:
            if still < 0:
                still = motion_of[k]
            out[k] = still
    return out


@njit(cache=True, inline="always")
def _motion_terms(mi, x, y, hd, v, om, ex, ey, h, sps, level, targets, mpx, mpy, mhyp, mhsq):
    """The horizontal part of a piece's samples, shared by the inputs of motion ``mi``:
    positions mpx, mpy [mi, s] (``exact_checks.position``'s, the end last), and towards
    every target the horizontal distance (hypot) and its square's two terms summed."""
    H = targets.shape[1]
    for s in range(sps):
        if s < sps - 1:
            px, py, _ = position(x, y, 0.0, hd, v, om, 0.0, h * (s + 1) / sps)
        else:
            px, py = ex, ey
        mpx[mi, s] = px
        mpy[mi, s] = py
        g = level * sps + s
        for j in range(H):
            ddx = px - targets[g, j, 0]
            ddy = py - targets[g, j, 1]
            mhyp[mi, s, j] = np.hypot(ddx, ddy)
            mhsq[mi, s, j] = ddx * ddx + ddy * ddy


@njit(cache=True, inline="always")
def _piece_qos(out, sl, k, mi, z, u, ez, h, sps, level, targets, tan_half, c, mhyp, mhsq):
    """out[sl, k] (sps, H): the QoS of input k's piece at its samples (its end last) with
    every sight line taken as clear, from its motion's horizontal terms (``_motion_terms``)
    and its own altitudes: the formulas of ``grow.standing_qos`` in its order, so the same bits
    (``_traced_from_clear`` then traces the sight lines)."""
    H = targets.shape[1]
    for s in range(sps):
        pz = z + u * (h * (s + 1) / sps) if s < sps - 1 else ez
        g = level * sps + s
        for j in range(H):
            tz = targets[g, j, 2]
            if not mhyp[mi, s, j] <= (pz - tz) * tan_half:
                out[sl, k, s, j] = -c
            else:
                d = np.sqrt(mhsq[mi, s, j] + (pz - tz) * (pz - tz))
                out[sl, k, s, j] = 1.0 / max(d, 1e-9)


@njit(cache=True, inline="always")
def _traced_from_clear(out, clear_q, sl, k, mi, z, u, ez, h, sps, level, targets, lifted, c, heights, x0, y0, dx,
                       dy, tolerance, mpx, mpy, sp, seen_lo, hidden_hi):
    """The traced QoS from the clear ones ``clear_q`` (``_piece_qos``; may be ``out``): -c
    where the clear one is (outside the cone), -c where the sight line is blocked, the
    clear value elsewhere.  The kernel's one place that traces a sight line, so that it is
    compiled into it once.

    A sight line from the same horizontal point at a greater height lies above it all
    along (the same target end, the same horizontal path, so pointwise higher), so it is
    clear if the lower one is and blocked if the higher one is: per horizontal path ``sp``
    of the parent (``_spots``), sample and target, ``seen_lo`` holds the lowest UAV height
    [m] found clear and ``hidden_hi`` the highest found blocked, and a sight line between
    them is traced (the decision is the traced one but within rounding at the tolerance's
    edge)."""
    H = targets.shape[1]
    for s in range(sps):
        pz = z + u * (h * (s + 1) / sps) if s < sps - 1 else ez
        px, py = mpx[mi, s], mpy[mi, s]
        g = level * sps + s
        for j in range(H):
            q = clear_q[sl, k, s, j]
            if q == -c:
                out[sl, k, s, j] = -c
                continue
            if pz >= seen_lo[sp, s, j]:
                seen = True
            elif pz <= hidden_hi[sp, s, j]:
                seen = False
            else:
                seen = segment_visible(heights, x0, y0, dx, dy, px, py, pz, lifted[g, j, 0], lifted[g, j, 1],
                                       lifted[g, j, 2], tolerance)
                if seen:
                    seen_lo[sp, s, j] = pz
                else:
                    hidden_hi[sp, s, j] = pz
            out[sl, k, s, j] = q if seen else -c


@njit(cache=True, inline="always")
def _accumulate(own, free, ws, c, acc, gain, bsum):
    """One sample's terms of ``kernels.bound_one``'s sums (QoS ``own``, the free UAVs' ``free``,
    sample weight ``ws``), added to acc, gain and bsum in that function's order."""
    best = own if own > free else free
    acc += ws * best
    if own + c > 0.0:
        gain += ws * (own + c)
    return acc, gain, bsum + own * ws


@njit(cache=True, inline="always")
def _parent_sums(qos, r, q_free, w, c, Vp, Gp, Bp):
    """The sums of ``kernels.bound_one`` over a parent's P samples so far (they open every
    child's sums, in the same order): Vp, Gp, Bp (H,)."""
    P, H = qos.shape[1], qos.shape[2]
    for h in range(H):
        acc = 0.0
        gain = 0.0
        bsum = 0.0
        for s in range(P):
            acc, gain, bsum = _accumulate(qos[r, s, h], q_free[s, h], w[s], c, acc, gain, bsum)
        Vp[h] = acc
        Gp[h] = gain
        Bp[h] = bsum


@njit(cache=True, inline="always")
def _child_bound(Vp, Gp, Bp, P, new, later, cost, b_none, q_free, b_free, e_free, alone, own_free, w, starts,
                 hyp_weights, worst, beta, c, V, G, B):
    """``search.NodeBound`` of one child: its parent's sums over the P samples so far
    (``_parent_sums``), ``new`` (sps, H) its QoS at its piece's samples, ``later``
    (S - P - sps, H) the reachable-set bound after, its ``cost``; the other UAVs through
    their free terms (``kernels.bound_one`` on the child's optimistic leaf)."""
    H = new.shape[1]
    sps = new.shape[0]
    S = w.shape[0]
    for h in range(H):
        acc = Vp[h]
        gain = Gp[h]
        bsum = Bp[h]
        for s in range(P, S):
            own = new[s - P, h] if s < P + sps else later[s - P - sps, h]
            acc, gain, bsum = _accumulate(own, q_free[s, h], w[s], c, acc, gain, bsum)
        V[h] = acc
        G[h] = gain
        B[h] = bsum
    return bound_finish(V, G, b_none, B, 0.0, cost, b_free, e_free, alone, own_free, starts, hyp_weights, worst, beta,
                        1.0)


@njit(cache=True, inline="always")
def _same_rows(a, b, sl, k):
    """Whether a[sl, k] and b[sl, k] (sps, H) hold the same values."""
    for s in range(a.shape[2]):
        for j in range(a.shape[3]):
            if a[sl, k, s, j] != b[sl, k, s, j]:
                return False
    return True
