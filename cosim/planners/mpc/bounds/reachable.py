"""The reachable-set bound of the QoS: at a sample t seconds after a node's end, the best
QoS from anywhere the UAV can reach by then (a sector of radius v_max t and half-angle
omega_max t, altitudes within u_max t and (2)).  Compiled (``reachable_qos``) and plain
(``reachable_qos_bound``, its definition), and a frontier's QoS so far followed by it
(``optimistic_qos``, ``later_qos``).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ....model.uav import UavState
from ...base import PlanningProblem
from ..hypotheses import Targets
from ..qos_table import QosTable


@njit(cache=True)
def reachable_qos(x, y, z, heading, delays, targets, v_max, omega_max, u_max, z_min, z_max, tan_half, c,
                  closest=1e-9):
    """``reachable.reachable_qos_bound`` (its numpy definition) for states (M,) in one pass:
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


def reachable_qos_bound(states: UavState, delays: np.ndarray, targets: np.ndarray, v_max: float,
                        omega_max: float, u_max: float, z_min: float, z_max: float, cone_angle: float,
                        c: float, closest: float = 1e-9) -> np.ndarray:
    """Upper bound of Lc over every point a UAV in ``states`` (M) can reach ``delays``
    (F,) [s] later, towards ``targets`` (F, H, 3): (M, F, H).

    In a time d the UAV's displacement is a positive combination of headings within
    omega_max d of its heading, at most v_max d long: it lies in the circular sector
    of that radius and half-angle (the disc once the half-angle reaches pi/2), and its
    altitude in [max(z_min, z - u_max d), min(z_max, z + u_max d)].  A target that no
    such point has in its cone (5) gets -c (unseen, exactly); any other gets 1/d_min,
    d_min being the least distance from that set to the target (no sight line can be
    closer), at least ``closest`` [m] (``Targets.with_closest``; the floor 1e-9 of
    ``objective.qos`` by default).
    """
    d = np.asarray(delays, dtype=float)[None, :, None]                  # (1, F, 1)
    x, y, z = (a[:, None, None] for a in (states.x, states.y, states.z))
    heading = states.heading[:, None, None]
    tx, ty, tz = targets[None, ..., 0], targets[None, ..., 1], targets[None, ..., 2]
    radius = v_max * d
    half = omega_max * d
    dx, dy = tx - x, ty - y
    rho = np.hypot(dx, dy)
    off = np.abs(np.angle(np.exp(1j * (np.arctan2(dy, dx) - heading))))  # angle from the heading, [0, pi]
    inside = (off <= half) | (half >= np.pi / 2)
    near = np.where(inside, np.maximum(rho - radius, 0.0), 0.0)
    if not inside.all():  # distance to the nearer edge of the sector (a segment from the UAV)
        edge = np.minimum(_segment_distance(dx, dy, heading + half, radius),
                          _segment_distance(dx, dy, heading - half, radius))
        near = np.where(inside, near, edge)
    z_hi = np.minimum(z_max, z + u_max * d)
    z_lo = np.maximum(z_min, z - u_max * d)
    possible = near <= (z_hi - tz) * np.tan(cone_angle / 2)
    d_min = np.hypot(near, np.maximum(z_lo - tz, 0.0))
    return np.where(possible, 1.0 / np.maximum(d_min, max(closest, 1e-9)), -c)


def _segment_distance(px, py, angle, length):
    """Distance from points (px, py) to the segment from the origin along ``angle``."""
    ux, uy = np.cos(angle), np.sin(angle)
    along = np.clip(px * ux + py * uy, 0.0, length)
    return np.hypot(px - along * ux, py - along * uy)


def optimistic_qos(qos: QosTable, ends: UavState, times: np.ndarray, targets: Targets,
                   problem: PlanningProblem) -> QosTable:
    """Nodes' QoS at the samples so far (n, P, H), extended to all samples (n, S, H) by
    ``later_qos`` (whole)."""
    if qos.shape[1] == len(times):
        return qos
    return qos.extended(later_qos(qos.shape[1], ends, times, targets, problem))


def later_qos(done: int, ends: UavState, times: np.ndarray, targets: Targets, problem: PlanningProblem) -> np.ndarray:
    """``reachable_qos_bound`` (compiled) at the samples after the first ``done`` (n, S - done,
    H), from nodes' end states (at the time of sample ``done``)."""
    sc = problem
    start = times[done - 1] if done else 0.0
    return reachable_qos(ends.x, ends.y, ends.z, ends.heading, np.ascontiguousarray(times[done:] - start),
                         np.ascontiguousarray(targets.positions[done:]), sc.limits.v_max, sc.limits.omega_max,
                         sc.limits.u_max, sc.constraints.z_min, sc.constraints.z_max, float(np.tan(sc.cone_angle / 2)),
                         sc.objective.c, targets.closest)
