"""One level of a UAV's tree, compiled (numba): ``TreeBuilder.expand``'s inner loop.

For every frontier node and every input of set (8): the piece's end state, (2) at its
end, the QoS towards every hypothesis at the piece's samples (cone (5), line of sight
over the DEM, 1/d or -c), its effort, and, with a floor, the node bound of
``joint.NodeBound`` (exact QoS so far, the reachable-set bound at later samples, cost
so far with the terminal term's lower bound, the other UAVs through their free terms:
first with every sight line taken as clear, then, unless no sight line was blocked, with
them traced); (4) last, on the children the bound keeps (first, without a floor).  The same
formulas in the same order as the numpy definitions (``uav.step``, ``visibility.in_cone``,
``Terrain.line_of_sight``, ``objective.qos``, ``bounds``), so the same children survive
with the same values; the tests compare both.

Three things keep the work per child small.  The inputs that differ in u only (``_motions``)
share their piece's horizontal path, so a parent's positions, horizontal distances and
reachable sectors are computed once per (v, omega).  Along one path a sight line from
higher up is clear where a lower one is, so of a parent's climbs only those between the
lowest clear and the highest blocked height are traced (``_traced_from_clear``).  And the
helpers called per child are inlined into the kernel (``inline="always"``): numba calls a
compiled function that takes arrays with reference counting on each of them, which costs
more than the bound itself.  (Measurements: docs/dev/exact-planner-log.md.)
"""

from __future__ import annotations

import numpy as np
from numba import njit, uint64

from ....model.exact_checks import position
from ....model.los_kernel import segment_visible
from ..bounds.objective import bound_finish
from ..bounds.reachable import reachable_finish, reachable_near
from ..bounds.terminal import terminal_one
from ..constraints import piece_clear_fast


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
def _motion_terms(mi, start, v, om, end, h, sps, level, targets, terms):
    """The horizontal part of a piece's samples, shared by the inputs of motion ``mi`` (from
    ``start`` (x, y, heading) to ``end`` (x, y)): ``terms`` (mpx, mpy, mhyp, mhsq): positions
    mpx, mpy [mi, s] (``exact_checks.position``'s, the end last), and towards every target
    the horizontal distance (hypot) and its square's two terms summed."""
    x, y, hd = start
    ex, ey = end
    mpx, mpy, mhyp, mhsq = terms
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
def _traced_from_clear(out, clear_q, sl, k, mi, heights_of, h, sps, level, sight, c, grid, positions, sp, bracket):
    """The traced QoS from the clear ones ``clear_q`` (``_piece_qos``; may be ``out``) of the
    piece whose altitudes are ``heights_of`` (z, u, ez) and horizontal positions ``positions``
    (mpx, mpy; ``_motion_terms``), ``sight`` a ``bundles.Sight``, ``grid`` a ``bundles.Grid``: -c
    where the clear one is (outside the cone), -c where the sight line is blocked, the
    clear value elsewhere.  The kernel's one place that traces a sight line, so that it is
    compiled into it once.

    A sight line from the same horizontal point at a greater height lies above it all
    along (the same target end, the same horizontal path, so pointwise higher), so it is
    clear if the lower one is and blocked if the higher one is: per horizontal path ``sp``
    of the parent (``_spots``), sample and target, ``bracket`` (seen_lo, hidden_hi): seen_lo
    holds the lowest UAV height [m] found clear and hidden_hi the highest found blocked, and
    a sight line between them is traced (the decision is the traced one but within rounding
    at the tolerance's edge)."""
    z, u, ez = heights_of
    targets, lifted, _, _, tolerance, _ = sight
    heights, _, _, x0, y0, dx, dy, _ = grid
    mpx, mpy = positions
    seen_lo, hidden_hi = bracket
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
    """One sample's terms of ``bounds.objective.bound_one``'s sums (QoS ``own``, the free UAVs' ``free``,
    sample weight ``ws``), added to acc, gain and bsum in that function's order."""
    best = own if own > free else free
    acc += ws * best
    if own + c > 0.0:
        gain += ws * (own + c)
    return acc, gain, bsum + own * ws


@njit(cache=True, inline="always")
def _parent_sums(qos, r, q_free, w, c, Vp, Gp, Bp):
    """The sums of ``bounds.objective.bound_one`` over a parent's P samples so far (they open every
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
def _child_bound(sums, P, new, later, cost, b_none, free, weights, work):
    """``joint.NodeBound`` of one child: its parent's sums ``sums`` (Vp, Gp, Bp) over the P
    samples so far (``_parent_sums``), ``new`` (sps, H) its QoS at its piece's samples,
    ``later`` (S - P - sps, H) the reachable-set bound after, its ``cost``; the other UAVs
    through their ``free`` terms (``bounds.objective.bound_one`` on the child's optimistic
    leaf); ``work`` (V, G, B): work arrays (H,)."""
    Vp, Gp, Bp = sums
    q_free, b_free, e_free, alone, own_free = free
    w, starts, hyp_weights, worst, beta, _, c = weights
    V, G, B = work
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


@njit(cache=True)
def standing_qos(ends, first, sight, c, grid):
    """The QoS of UAVs that stay at their end states ``ends`` (n, 4) at the samples from
    ``first`` on: (n, S - first, H): at every sample and hypothesis, -c outside the cone
    (5) or behind the terrain of ``grid`` (``sight``'s sight lines), else 1/d (the formulas
    of ``hypotheses.node_qos``).

    The rows at one horizontal point (climbs to other heights) are taken together: a sight
    line from higher up there lies above a lower one all along, so it is clear where a
    lower one is and blocked where a higher one is, and only a sight line between the
    lowest clear and the highest blocked height found so far is traced (as
    ``grow._traced_from_clear`` does for a parent's climbs)."""
    targets, lifted, tan_half, los, tolerance, _ = sight
    heights, _, _, x0, y0, dx, dy, _ = grid
    n, S, H = ends.shape[0], targets.shape[0], targets.shape[1]
    out = np.empty((n, S - first, H))
    flat = np.zeros((n, 4))
    flat[:, 0] = ends[:, 0]
    flat[:, 1] = ends[:, 1]
    spot = state_slots(flat, np.arange(n))  # one number per horizontal point (-0.0 is 0.0)
    n_spots = 0
    for r in range(n):
        n_spots = max(n_spots, spot[r] + 1)
    start = np.zeros(n_spots + 1, dtype=np.intp)  # the rows of each point, in row order
    for r in range(n):
        start[spot[r] + 1] += 1
    for q in range(n_spots):
        start[q + 1] += start[q]
    fill = start[:-1].copy()
    rows = np.empty(n, dtype=np.intp)
    for r in range(n):
        rows[fill[spot[r]]] = r
        fill[spot[r]] += 1
    seen_lo = np.empty((S - first, H))
    hidden_hi = np.empty((S - first, H))
    for q in range(n_spots):
        seen_lo[:] = np.inf
        hidden_hi[:] = -np.inf
        for t in range(start[q], start[q + 1]):
            r = rows[t]
            ox, oy, oz = ends[r, 0], ends[r, 1], ends[r, 2]
            for g in range(first, S):
                for j in range(H):
                    # the cone, then the sight line (decided from the point's other heights), then 1/d
                    tx, ty, tz = targets[g, j, 0], targets[g, j, 1], targets[g, j, 2]
                    if not np.hypot(ox - tx, oy - ty) <= (oz - tz) * tan_half:
                        out[r, g - first, j] = -c
                        continue
                    if los:
                        if oz >= seen_lo[g - first, j]:
                            seen = True
                        elif oz <= hidden_hi[g - first, j]:
                            seen = False
                        else:
                            seen = segment_visible(heights, x0, y0, dx, dy, ox, oy, oz, lifted[g, j, 0],
                                                   lifted[g, j, 1], lifted[g, j, 2], tolerance)
                            if seen:
                                seen_lo[g - first, j] = oz
                            else:
                                hidden_hi[g - first, j] = oz
                        if not seen:
                            out[r, g - first, j] = -c
                            continue
                    d = np.sqrt((ox - tx) * (ox - tx) + (oy - ty) * (oy - ty) + (oz - tz) * (oz - tz))
                    out[r, g - first, j] = 1.0 / max(d, 1e-9)
    return out


@njit(cache=True)
def piece_end(start, control, h):
    """The end state (4,) of the piece from ``start`` (x, y, z, heading) under ``control``
    (v, omega, u) for h [s]: ``grow_level``'s formulas, operation for operation (the
    same bits)."""
    x, y, z, hd = start[0], start[1], start[2], start[3]
    v, om, u = control[0], control[1], control[2]
    out = np.empty(4)
    sin0, cos0 = np.sin(hd), np.cos(hd)
    if abs(om) > 1e-12:
        turned = hd + om * h
        out[0] = x + v / om * (np.sin(turned) - sin0)
        out[1] = y + v / om * (cos0 - np.cos(turned))
    else:
        out[0] = x + v * h * cos0
        out[1] = y + v * h * sin0
    out[2] = z + u * h
    out[3] = hd + om * h
    return out


@njit(cache=True)
def state_slots(ends, parents):
    """A number per row ``parents`` of ``ends`` (n, 4), the same for the same state and
    distinct otherwise (0, 1, ... in order of first appearance; -0.0 is 0.0, as for
    ``hypotheses.unique_rows``): ``grow_level``'s ``slot``.  An open-addressing hash table on
    the states' bits (faster than a numba typed dict of tuples)."""
    n = parents.shape[0]
    size = 16
    while size < 2 * n:
        size *= 2
    mask = uint64(size - 1)
    table = np.full(size, -1, dtype=np.intp)  # slot at each position, -1 empty
    first = np.empty(n, dtype=np.intp)  # the row of each slot's first parent
    out = np.empty(n, dtype=np.intp)
    key = np.empty(4)
    bits = key.view(np.uint64)
    count = 0
    for i in range(n):
        r = parents[i]
        for q in range(4):
            key[q] = ends[r, q] + 0.0  # -0.0 + 0.0 is 0.0: the same bits for equal states
        hsh = uint64(14695981039346656037)  # FNV-1a over the four words, with a shift to mix
        for q in range(4):
            hsh = (hsh ^ bits[q]) * uint64(1099511628211)
            hsh ^= hsh >> uint64(29)
        pos = hsh & mask
        while True:
            s = table[pos]
            if s < 0:
                table[pos] = count
                first[count] = r
                out[i] = count
                count += 1
                break
            f = first[s]
            if ends[f, 0] == key[0] and ends[f, 1] == key[1] and ends[f, 2] == key[2] and ends[f, 3] == key[3]:
                out[i] = s
                break
            pos = (pos + uint64(1)) & mask
    return out


@njit(cache=True, inline="always")
def _clear_once(clear, sl, k, start, control, h, n_sub, grid, terrain_margin):
    """(4) along the piece of input k from parent slot sl, decided once per slot and input
    (``clear``: -1 not yet, 0 cut, 1 clear) by ``constraints.piece_clear_fast`` over ``grid``."""
    heights, blocks, block, x0, y0, dx, dy, max_slope = grid
    if clear[sl, k] < 0:
        clear[sl, k] = piece_clear_fast(start, control, h, n_sub, heights, blocks, block, x0, y0, dx, dy,
                                        max_slope, terrain_margin)
    return clear[sl, k] != 0


@njit(cache=True)
def grow_level(frontier, parents, slot, level, inputs, sight, grid, flight, weights, bound, own_only, hovering_turns):
    """The surviving children of ``frontier`` (``bundles.Frontier``: P = level sps samples so
    far) rows ``parents``, whose states are numbered by ``slot`` (the same number for the same
    state), under set (8) (``bundles.Inputs``), with the QoS of ``sight`` (``bundles.Sight``)
    over ``grid`` (``bundles.Grid``), the piece and constraints of ``flight``
    (``bundles.Flight``), the objective's ``weights`` (``bundles.Weights``) and the cut of
    ``bound`` (``bundles.LevelBound``: mode 0: (2), (4), then QoS; 1: (2), QoS, the node bound
    >= floor, then (4); 2: (2) and QoS only ((4) is left to the caller, after its own
    filter)).

    Returns piece starts (C, 4), inputs (C, 3), ends (C, 4), parent rows (C,), QoS
    (C, P + sps, H) (``own_only``: this piece's samples only, (C, sps, H): the parents'
    are theirs, ``qos_table.QosTable``), effort (C,), paths (C, level + 1), in mode 1 the reachable-set
    bound at the later samples (C, S - P - sps, H) (else (0, ., H)), and the counts
    expanded, cut by (2), cut by (4), cut by the bound.  Without ``hovering_turns`` the
    children that hover (v = 0) and turn, or whose parent's last inputs that hover turn,
    are not made (counted as cut by the bound): on the last level they move as the same
    leaf with those turns set to 0 does, at more effort (``TreeBuilder.drop_hovering_turns``).
    """
    ends, qos, effort, path = frontier
    controls, turn_rates, turn_of, ctl_effort = inputs
    targets, lifted, tan_half, los, los_tolerance, closest = sight
    h, sps, n_sub, terrain_margin, z_min, z_max, v_max, omega_max, u_max = flight
    w, starts, hyp_weights, worst, beta, gamma, c = weights
    mode, floor, times, free, terminal, tau = bound
    q_free = free[0]
    b = controls.shape[0]
    P, H = qos.shape[1], qos.shape[2]
    S = targets.shape[0]
    M = parents.shape[0] * b
    out_src = np.empty((M, 4))
    out_ctl = np.empty((M, 3))
    out_end = np.empty((M, 4))
    out_rows = np.empty(M, dtype=np.intp)
    first = 0 if own_only else P  # where this piece's samples go in out_q
    out_q = np.empty((M, first + sps, H))
    out_e = np.empty(M)
    out_path = np.empty((M, level + 1), dtype=np.intp)
    out_later = np.empty((M if mode == 1 else 0, S - P - sps, H))
    sin1 = np.empty(turn_rates.shape[0])
    cos1 = np.empty(turn_rates.shape[0])
    Vp = np.empty(H)
    Gp = np.empty(H)
    Bp = np.empty(H)
    Bw = np.empty(H)
    V = np.empty(H)
    G = np.empty(H)
    b_none = np.zeros(H)
    start_t = times[P + sps - 1]
    # parents in the same state (climbs in another order) have the same children but for
    # their paths and efforts: their pieces' (4) and QoS are computed once (per ``slot``)
    U = 0
    for pi in range(parents.shape[0]):
        U = max(U, slot[pi] + 1)
    done = P + sps
    known_q = np.zeros((U, b), dtype=np.bool_)
    cache_q = np.empty((U, b, sps, H))
    known_c = np.zeros((U if mode == 1 and los else 0, b), dtype=np.bool_)
    cache_c = np.empty((U if mode == 1 and los else 0, b, sps, H))
    known_r = np.zeros((U if mode == 1 else 0, b), dtype=np.bool_)
    cache_r = np.empty((U if mode == 1 else 0, b, S - done, H))
    clear = np.full((U, b), -1, dtype=np.int8)  # (4): -1 not checked yet, 0 broken, 1 kept
    motion_of, n_mot = _motions(controls)
    mpx = np.empty((n_mot, sps))
    mpy = np.empty((n_mot, sps))
    mhyp = np.empty((n_mot, sps, H))
    mhsq = np.empty((n_mot, sps, H))
    terms = (mpx, mpy, mhyp, mhsq)
    mdone = np.zeros(n_mot, dtype=np.bool_)
    spot_of = _spots(controls, motion_of)
    seen_lo = np.empty((n_mot, sps, H))  # per horizontal path: ``_traced_from_clear``
    hidden_hi = np.empty((n_mot, sps, H))
    sdone = np.zeros(n_mot, dtype=np.bool_)
    mnear = np.empty((n_mot if mode == 1 else 0, S - done, H))
    rdone = np.zeros(n_mot, dtype=np.bool_)
    n_alt = 0
    n_ter = 0
    n_bnd = 0
    C = 0
    for pi in range(parents.shape[0]):
        r = parents[pi]
        sl = slot[pi]
        x, y, z, hd = ends[r, 0], ends[r, 1], ends[r, 2], ends[r, 3]
        if mode == 1:
            _parent_sums(qos, r, q_free, w, c, Vp, Gp, Bp)
        # exact_checks.position's terms, once per parent and turn rate
        sin0, cos0 = np.sin(hd), np.cos(hd)
        for i in range(turn_rates.shape[0]):
            turned = hd + turn_rates[i] * h
            sin1[i], cos1[i] = np.sin(turned), np.cos(turned)
        mdone[:] = False
        sdone[:] = False
        rdone[:] = False
        # whether this parent's last inputs that hover (v = 0) turn somewhere
        run_turns = False
        if not hovering_turns:
            for i in range(level - 1, -1, -1):
                if controls[path[r, i], 0] != 0.0:
                    break
                if controls[path[r, i], 1] != 0.0:
                    run_turns = True
                    break
        for k in range(b):
            v, om, u = controls[k, 0], controls[k, 1], controls[k, 2]
            if not hovering_turns and v == 0.0 and (om != 0.0 or run_turns):
                n_bnd += 1
                continue
            ez = z + u * h
            if not (ez >= z_min - 1e-9 and ez <= z_max + 1e-9):
                n_alt += 1
                continue
            ti = turn_of[k]
            if abs(om) > 1e-12:
                ex = x + v / om * (sin1[ti] - sin0)
                ey = y + v / om * (cos0 - cos1[ti])
            else:
                ex = x + v * h * cos0
                ey = y + v * h * sin0
            eh = hd + om * h
            if mode == 0:
                if not _clear_once(clear, sl, k, ends[r], controls[k], h, n_sub, grid, terrain_margin):
                    n_ter += 1
                    continue
            eff = effort[r] + h * ctl_effort[k]
            if mode == 1:
                cost = gamma * eff
                if terminal.shape[0]:
                    cost = cost + terminal_one(ex, ey, ez, tau, targets[S - 1], terminal, v_max, u_max, z_max,
                                               tan_half)
                if not known_r[sl, k]:  # the reachable-set bound at the later samples
                    mi = motion_of[k]
                    if not rdone[mi]:
                        for s in range(done, S):
                            reachable_near(ex, ey, eh, times[s] - start_t, targets[s], v_max, omega_max,
                                           mnear[mi, s - done])
                        rdone[mi] = True
                    for s in range(done, S):
                        reachable_finish(mnear[mi, s - done], ez, times[s] - start_t, targets[s], u_max, z_min,
                                         z_max, tan_half, c, closest, cache_r[sl, k, s - done])
                    known_r[sl, k] = True
                cleared = False  # whether ``bound`` holds this child's bound with clear sight lines
                if los and not known_q[sl, k]:
                    # first with every sight line taken as clear (a bound of the bound: no
                    # sight line is computed for the children it cuts)
                    cleared = True
                    if not known_c[sl, k]:
                        mi = motion_of[k]
                        if not mdone[mi]:
                            _motion_terms(mi, (x, y, hd), v, om, (ex, ey), h, sps, level, targets, terms)
                            mdone[mi] = True
                        _piece_qos(cache_c, sl, k, mi, z, u, ez, h, sps, level, targets, tan_half, c, mhyp, mhsq)
                        known_c[sl, k] = True
                    value = _child_bound((Vp, Gp, Bp), P, cache_c[sl, k], cache_r[sl, k], cost, b_none, free,
                                         weights, (V, G, Bw))
                    if not value >= floor:
                        n_bnd += 1
                        continue
            if not known_q[sl, k]:  # QoS at this piece's samples
                mi = motion_of[k]
                if not mdone[mi]:
                    _motion_terms(mi, (x, y, hd), v, om, (ex, ey), h, sps, level, targets, terms)
                    mdone[mi] = True
                if los and known_c.shape[0] and known_c[sl, k]:
                    clear_q = cache_c
                else:
                    _piece_qos(cache_q, sl, k, mi, z, u, ez, h, sps, level, targets, tan_half, c, mhyp, mhsq)
                    clear_q = cache_q
                if los:
                    sp = spot_of[k]
                    if not sdone[sp]:  # this parent's first sight lines along that path
                        seen_lo[sp] = np.inf
                        hidden_hi[sp] = -np.inf
                        sdone[sp] = True
                    _traced_from_clear(cache_q, clear_q, sl, k, mi, (z, u, ez), h, sps, level, sight, c, grid,
                                       (mpx, mpy), sp, (seen_lo, hidden_hi))
                known_q[sl, k] = True
            if mode == 1:
                # the bound again with the sight lines traced, unless none of them was blocked:
                # then its QoS are the clear ones and so is its bound, bit for bit
                if not (cleared and _same_rows(cache_q, cache_c, sl, k)):
                    value = _child_bound((Vp, Gp, Bp), P, cache_q[sl, k], cache_r[sl, k], cost, b_none, free, weights,
                                         (V, G, Bw))
                if not value >= floor:
                    n_bnd += 1
                    continue
                if not _clear_once(clear, sl, k, ends[r], controls[k], h, n_sub, grid, terrain_margin):
                    n_ter += 1
                    continue
            for s in range(first):
                for j in range(H):
                    out_q[C, s, j] = qos[r, s, j]
            for s in range(sps):
                for j in range(H):
                    out_q[C, first + s, j] = cache_q[sl, k, s, j]
            out_src[C, 0], out_src[C, 1], out_src[C, 2], out_src[C, 3] = x, y, z, hd
            out_ctl[C, 0], out_ctl[C, 1], out_ctl[C, 2] = v, om, u
            out_end[C, 0], out_end[C, 1], out_end[C, 2], out_end[C, 3] = ex, ey, ez, eh
            out_rows[C] = r
            out_e[C] = eff
            for i in range(level):
                out_path[C, i] = path[r, i]
            out_path[C, level] = k
            if mode == 1:
                out_later[C] = cache_r[sl, k]
            C += 1
    return (out_src[:C], out_ctl[:C], out_end[:C], out_rows[:C], out_q[:C], out_e[:C], out_path[:C],
            out_later[:C], M, n_alt, n_ter, n_bnd)
