"""(3) and (4) decided continuously along pieces of constant input (compiled): a pair of
UAVs' pieces keeps the separation delta_s, a UAV's piece keeps the clearance s_m over the
DEM.  The exact decisions themselves live in ``cosim.model.exact_checks``; these run them
over the trees' pieces and leaves.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ...model.exact_checks import KEPT, certify_clearance, certify_separation
from ...model.exact_checks import height as _height
from ...model.exact_checks import position as _position
from ...model.los_kernel import highest_under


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
    tree's pieces by reference (``builder.UavTree``): start states (P, 4), level offsets (N,),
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
