"""Compiled pieces of the MPC search (numba), each for one candidate and vectorised.

``exact_one`` / ``exact_values``: objective (7) of a UAV's sequence with every other UAV
fixed; ``bound_one`` / ``bound_values``: its upper bounds with some UAVs free (what
``tests/references.py: search_values_reference`` computes); ``piece_separated``,
``piece_clear_of_terrain`` (and ``piece_clear_fast``): (3) and (4) along a piece, exact to
``exact_checks.EXACT_TOL``; ``reachable_row``: the reachable-set bound of the QoS;
``terminal_one``: the terminal term.  ``core`` and ``grow`` build the search from them.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ...model.exact_checks import KEPT, certify_clearance, certify_separation
from ...model.exact_checks import height as _height
from ...model.exact_checks import position as _position
from ...model.los_kernel import highest_under


@njit(cache=True)
def exact_values(q_fix, b_fix, e_fix, qp, par, q, b, e, cands, w, starts, hyp_weights, worst, beta, gamma):
    """(7) for candidates ``cands`` of one UAV.

    q_fix (S, H), b_fix (H,), e_fix: the other UAVs' max QoS, summed pairwise terms,
    summed effort; qp, par, q: the candidate UAV's leaves' QoS (``targets.QosTable.kernel``:
    q (n, S, H) with qp and par None, or by reference: sample s < P of leaf l is
    qp[par[l], s], later ones q[l, s - P]), b (n, H), e (n,) their pairwise terms and costs;
    w (S,) sample weights; starts (L,) first hypothesis of each vehicle; hyp_weights
    (H,) (<= 0: ignored); worst: aggregation "worst" (else "mean").
    """
    out = np.empty(cands.shape[0])
    V = np.empty(q_fix.shape[1])
    for k in range(cands.shape[0]):
        out[k] = exact_one(q_fix, b_fix, e_fix, qp, par, q, b, e, cands[k], w, starts, hyp_weights, worst, beta,
                           gamma, V)
    return out


@njit(cache=True)
def exact_one(q_fix, b_fix, e_fix, qp, par, q, b, e, c, w, starts, hyp_weights, worst, beta, gamma, V):
    """``exact_values`` of one candidate row ``c`` (V: a work array (H,))."""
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
def pieces_separated(starts, controls, other_start, other_control, dt, n, safe_distance):
    """(3) along one piece for many pieces of one UAV (starts (M, 4): x, y, z, heading;
    controls (M, 3): v, omega, u) against one piece of another UAV.

    The decision of ``uav.separation_ok`` on ``uav.sample_piece(..., n)``: every one of
    the n+1 samples (at numpy.linspace(0, dt, n+1)) at least safe_distance plus the
    Lipschitz margin rate*tau/2 apart passes; a piece with a sample inside the margin but
    not below safe_distance is decided by ``exact_checks.certify_separation`` (to 1e-6 m).
    """
    M = starts.shape[0]
    out = np.ones(M, dtype=np.bool_)
    for k in range(M):
        out[k] = piece_separated(starts[k], controls[k], other_start, other_control, dt, n, safe_distance)
    return out


@njit(cache=True, inline="always")
def piece_separated(start, control, other_start, other_control, dt, n, safe_distance):
    """``pieces_separated`` of one piece (start (4,), control (3,))."""
    xb, yb, zb, hb = other_start[0], other_start[1], other_start[2], other_start[3]
    vb, wb, ub = other_control[0], other_control[1], other_control[2]
    step_t = dt / n
    xa, ya, za, ha = start[0], start[1], start[2], start[3]
    va, wa, ua = control[0], control[1], control[2]
    rate = np.hypot(abs(va) + abs(vb), abs(ua) + abs(ub))
    limit = safe_distance + rate * (dt / n) / 2
    d0 = np.sqrt((xa - xb) ** 2 + (ya - yb) ** 2 + (za - zb) ** 2)
    if d0 - rate * dt >= limit:
        return True  # too far apart to come close within the piece
    for i in range(n + 1):
        t = dt if i == n else i * step_t
        pxa, pya, pza = _position(xa, ya, za, ha, va, wa, ua, t)
        pxb, pyb, pzb = _position(xb, yb, zb, hb, vb, wb, ub, t)
        d = np.sqrt((pxa - pxb) ** 2 + (pya - pyb) ** 2 + (pza - pzb) ** 2)
        if not d >= limit:
            # within the sampling margin but not below delta_s: decided by refinement
            return d >= safe_distance and certify_separation(start, control, other_start, other_control, dt, n,
                                                             safe_distance) == KEPT
    return True


@njit(cache=True, inline="always")
def leaf_separated(pieces, offset, nodes, path, leaf, o_pieces, o_offset, o_nodes, o_path, other, table, dt, n,
                   safe_distance):
    """(3) along all N pieces of one leaf against one leaf (``other``) of another UAV.  Each
    tree's pieces by reference (``tree.UavTree``): start states (P, 4), level offsets (N,),
    node indices per level (N, n), input indices (n, N); ``table`` (b, 3) the inputs."""
    for k in range(path.shape[1]):
        if not piece_separated(pieces[offset[k] + nodes[k, leaf]], table[path[leaf, k]],
                               o_pieces[o_offset[k] + o_nodes[k, other]], table[o_path[other, k]], dt, n,
                               safe_distance):
            return False
    return True


@njit(cache=True)
def leaves_separated(pieces, offset, nodes, path, cands, o_pieces, o_offset, o_nodes, o_path, other, table, dt, n,
                     safe_distance):
    """``leaf_separated`` for candidate leaves ``cands`` of one UAV against one leaf of another."""
    out = np.ones(cands.shape[0], dtype=np.bool_)
    for c in range(cands.shape[0]):
        out[c] = leaf_separated(pieces, offset, nodes, path, cands[c], o_pieces, o_offset, o_nodes, o_path, other,
                                table, dt, n, safe_distance)
    return out


@njit(cache=True)
def pieces_clear_of_terrain(starts, controls, dt, n, heights, x0, y0, dx, dy, max_slope, terrain_margin):
    """(4) along one piece for many pieces (starts (M, 4), controls (M, 3)).

    The decision of ``uav.terrain_ok`` on ``uav.sample_piece(..., n)``: a piece whose
    clearance above terrain_margin exceeds the Lipschitz margin (|u| + max_slope |v|) tau / 2
    at each of the n+1 samples passes; one with a sample inside the margin but above
    terrain_margin is decided by ``exact_checks.certify_clearance`` (to 1e-6 m); outside
    the DEM fails.
    """
    out = np.ones(starts.shape[0], dtype=np.bool_)
    for k in range(starts.shape[0]):
        out[k] = piece_clear_of_terrain(starts[k], controls[k], dt, n, heights, x0, y0, dx, dy, max_slope,
                                        terrain_margin)
    return out


@njit(cache=True)
def piece_clear_of_terrain(start, control, dt, n, heights, x0, y0, dx, dy, max_slope, terrain_margin):
    """``pieces_clear_of_terrain`` of one piece (start (4,), control (3,))."""
    step_t = dt / n
    stride = 8
    x, y, z, h = start[0], start[1], start[2], start[3]
    v, w, u = control[0], control[1], control[2]
    rate = abs(u) + max_slope * abs(v)
    margin = rate * (dt / n) / 2
    # every stride-th sample first: a failure there fails the piece; clearing the
    # margin by a further rate * stride * tau / 2 at all of them passes it (Lipschitz)
    sure = True
    failed = False
    i = 0
    while True:
        t = dt if i == n else i * step_t
        px, py, pz = _position(x, y, z, h, v, w, u, t)
        clearance = pz - _height(heights, x0, y0, dx, dy, px, py) - terrain_margin
        if not clearance > margin:
            failed = True
            sure = False
            break
        if not clearance > margin + rate * stride * (dt / n) / 2:
            sure = False
        if i == n:
            break
        i = min(i + stride, n)
    if sure:
        return True
    if failed and not clearance > 0:  # a sample breaks (4): no refinement can save it
        return False
    for i in range(n + 1):
        t = dt if i == n else i * step_t
        px, py, pz = _position(x, y, z, h, v, w, u, t)
        clearance = pz - _height(heights, x0, y0, dx, dy, px, py) - terrain_margin
        if not clearance > margin:
            # within the sampling margin but above s_m: decided by refinement
            return clearance > 0 and certify_clearance(start, control, dt, n, heights, x0, y0, dx, dy, max_slope,
                                                       terrain_margin) == KEPT
    return True


@njit(cache=True)
def piece_clear_fast(start, control, dt, n, heights, blocks, block, x0, y0, dx, dy, max_slope, terrain_margin):
    """``piece_clear_of_terrain`` with a shortcut: a piece whose lowest altitude is above the
    highest node under the box it can reach (|v| dt around its start; ``Terrain.blocks``)
    by more than the sampling margin passes every sample of that check, so it is accepted
    without them (the same decision)."""
    ny, nx = heights.shape
    v, u = control[0], control[2]
    r = abs(v) * dt + 1e-9
    x, y, z = start[0], start[1], start[2]
    if x - r >= x0 and x + r <= x0 + (nx - 1) * dx and y - r >= y0 and y + r <= y0 + (ny - 1) * dy:
        top = highest_under(blocks, block, x0, y0, dx, dy, nx, ny, x - r, y - r, x + r, y + r)
        margin = (abs(u) + max_slope * abs(v)) * (dt / n) / 2
        if min(z, z + u * dt) - top - terrain_margin > margin + 1e-9:
            return True
    return piece_clear_of_terrain(start, control, dt, n, heights, x0, y0, dx, dy, max_slope, terrain_margin)


@njit(cache=True)
def bound_values(q_fix, b_fix, e_fix, q_free, b_free, e_free, alone, own_free, qp, par, q, b, e, cands, w, starts,
                 hyp_weights, worst, beta, gamma, c):
    """Upper bounds (a), (b), (c) of (7) for candidates ``cands`` of one UAV with some
    other UAVs free: what ``_Search.values_reference`` computes, in one pass.

    q_fix, b_fix, e_fix: the fixed UAVs' max QoS (S, H) (-inf if none), summed pairwise
    terms (H,), summed effort; q_free (S, H), b_free (H,), e_free: the free UAVs'
    elementwise QoS maxima, summed pairwise maxima, summed effort minima; alone (L,):
    bound (b)'s per-vehicle term of the free UAVs; own_free: bound (c)'s sum of the free
    UAVs' best separable parts; qp, par, q (QoS as in ``exact_values``), b (n, H), e (n,):
    the candidate UAV's leaves.
    """
    out = np.empty(cands.shape[0])
    V = np.empty(q_fix.shape[1])
    G = np.empty(q_fix.shape[1])
    for k in range(cands.shape[0]):
        out[k] = bound_one(q_fix, b_fix, e_fix, q_free, b_free, e_free, alone, own_free, qp, par, q, b, e, cands[k], w,
                           starts, hyp_weights, worst, beta, gamma, c, V, G)
    return out


@njit(cache=True)
def bound_one(q_fix, b_fix, e_fix, q_free, b_free, e_free, alone, own_free, qp, par, q, b, e, cd, w, starts,
              hyp_weights, worst, beta, gamma, c, V, G):
    """``bound_values`` of one candidate row ``cd`` (V, G: work arrays (H,)).  A row that
    dominates some leaves (QoS and pairwise terms at least theirs, cost at most theirs:
    a group's aggregate) gets a bound of all of them (every term is monotone)."""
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


@njit(cache=True)
def weighted_sums(qp, par, q, w):
    """sum_s w_s Lc[l, s, h] (n, H) of a table by reference (qp, par, q as in
    ``exact_values``), each sum in the order of the samples (as ``np.einsum("nsh,s->nh")``
    adds them when H > 1)."""
    n, H = q.shape[0], q.shape[2]
    P = qp.shape[1]
    S = P + q.shape[1]
    out = np.empty((n, H))
    for k in range(n):
        pr = par[k]
        for h in range(H):
            acc = 0.0
            for s in range(S):
                acc += (qp[pr, s, h] if s < P else q[k, s - P, h]) * w[s]
            out[k, h] = acc
    return out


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


@njit(cache=True)
def reachable_qos(x, y, z, heading, delays, targets, v_max, omega_max, u_max, z_min, z_max, tan_half, c,
                  closest=1e-9):
    """``targets.reachable_qos_bound`` (its numpy definition) for states (M,) in one pass:
    (M, F, H).  A state in the same horizontal state (x, y, heading) as the one before it
    (a tree level's children that differ in u only lie next to each other) reuses its
    horizontal part (``reachable_near``): the same values, computed once."""
    M = x.shape[0]
    F, H = targets.shape[0], targets.shape[1]
    out = np.empty((M, F, H))
    near = np.empty(H)
    for f in range(F):
        for m in range(M):
            if not (m > 0 and x[m] == x[m - 1] and y[m] == y[m - 1] and heading[m] == heading[m - 1]):
                reachable_near(x[m], y[m], heading[m], delays[f], targets[f], v_max, omega_max, near)
            reachable_finish(near, z[m], delays[f], targets[f], u_max, z_min, z_max, tan_half, c, closest, out[m, f])
    return out


@njit(cache=True, inline="always")
def reachable_row(x, y, z, heading, d, targets, v_max, omega_max, u_max, z_min, z_max, tan_half, c, closest, out):
    """``reachable_qos`` of one state towards every target ``targets`` (H, 3) ``d`` [s]
    later, into ``out`` (H,): its horizontal part (``reachable_near``), then the altitude's
    (``reachable_finish``)."""
    reachable_near(x, y, heading, d, targets, v_max, omega_max, out)
    reachable_finish(out, z, d, targets, u_max, z_min, z_max, tan_half, c, closest, out)


@njit(cache=True, inline="always")
def reachable_near(x, y, heading, d, targets, v_max, omega_max, out):
    """The least horizontal distance [m] to every target (H, 3) from the sector a UAV at
    (x, y, heading) can reach in d [s] (radius v_max d, half-angle omega_max d), into out
    (H,); the turn's edge directions computed once, when first needed.  It depends on the
    horizontal state only, so inputs that differ in u share it (``grow_level``)."""
    radius = v_max * d
    half = omega_max * d
    wide = half >= np.pi / 2
    edges = False
    ux1 = uy1 = ux2 = uy2 = 0.0
    for h in range(targets.shape[0]):
        dx = targets[h, 0] - x
        dy = targets[h, 1] - y
        rho = np.hypot(dx, dy)
        off = abs(np.arctan2(dy, dx) - heading) % (2 * np.pi)
        if off > np.pi:
            off = 2 * np.pi - off
        if wide or off <= half:
            near = max(rho - radius, 0.0)
        else:
            near = np.inf
            if not edges:
                ux1, uy1 = np.cos(heading + 1.0 * half), np.sin(heading + 1.0 * half)
                ux2, uy2 = np.cos(heading + -1.0 * half), np.sin(heading + -1.0 * half)
                edges = True
            for side in range(2):
                ux, uy = (ux1, uy1) if side == 0 else (ux2, uy2)
                along = min(max(dx * ux + dy * uy, 0.0), radius)
                e = np.hypot(dx - along * ux, dy - along * uy)
                if e < near:
                    near = e
        out[h] = near


@njit(cache=True, inline="always")
def reachable_finish(near, z, d, targets, u_max, z_min, z_max, tan_half, c, closest, out):
    """The reachable-set bound of the QoS from its horizontal part ``near`` (H,) [m] at
    altitude z [m] (the altitudes within u_max d and (2)), into out (H,) (may be ``near``):
    1/(the least 3D distance) where the target can be in the cone, -c elsewhere."""
    z_hi = min(z_max, z + u_max * d)
    z_lo = max(z_min, z - u_max * d)
    for h in range(targets.shape[0]):
        tz = targets[h, 2]
        n = near[h]
        if n <= (z_hi - tz) * tan_half:
            dmin = np.hypot(n, max(z_lo - tz, 0.0))
            out[h] = 1.0 / max(dmin, closest, 1e-9)
        else:
            out[h] = -c


@njit(cache=True)
def terminal_cost(x, y, z, tau, ends, w, v_max, u_max, z_max, tan_half):
    """The terminal term's cost (``objective`` module docstring) of nodes at (x, y, z)
    (n,) [m], or a lower bound of it over their completions when ``tau`` [s] of the
    horizon remain: sum_h w[h] max(0, horizontal distance to ``ends[h]`` - v_max tau -
    footprint radius), the radius max(0, min(z_max, z + u_max tau) - ends[h, 2]) tan(alpha/2)
    (no completion gets closer or higher).  ``w`` (H,) [1/m, objective units]: 0 for the
    hypotheses of vehicles another UAV owns.  (n,)."""
    out = np.zeros(x.shape[0])
    for k in range(x.shape[0]):
        out[k] = terminal_one(x[k], y[k], z[k], tau, ends, w, v_max, u_max, z_max, tan_half)
    return out


@njit(cache=True, inline="always")
def terminal_one(x, y, z, tau, ends, w, v_max, u_max, z_max, tan_half):
    """``terminal_cost`` of one node."""
    out = 0.0
    reach = v_max * tau
    for h in range(ends.shape[0]):
        if w[h] == 0.0:
            continue
        ex, ey, ez = ends[h, 0], ends[h, 1], ends[h, 2]
        radius = max(0.0, min(z_max, z + u_max * tau) - ez) * tan_half
        e = np.hypot(x - ex, y - ey) - reach - radius
        if e > 0.0:
            out += w[h] * e
    return out
