"""The terminal term beyond the paper (``objective.terminal`` = kappa): the cost of a UAV's
end state, kappa c / (Delta1 L) times the weighted horizontal distance beyond the camera
footprint to the vehicles it owns, exact at the end of the horizon and a lower bound over
the completions of a node cut short (compiled); and the team planner's two further costs of
the end state (``team.planner``): the turn toward its vehicle (``turn_cost``, at the end of
the horizon only) and the climb missing to Zmax (``climb_cost``).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ....model.uav import UavState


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


def turn_cost(ends: UavState, points: np.ndarray, w: np.ndarray, v_max: float, omega_max: float,
              tan_half: float) -> np.ndarray:
    """The team planner's pull counts the turn too (``Targets.turning``): for nodes at the end
    of the horizon ``ends`` (n,), sum_h w[h] (v_max t_h - e_h) over the hypotheses whose end
    point ``points[h]`` (H, 3) [m] lies beyond the node's camera footprint, e_h > 0 [m] the
    distance beyond it and t_h [s] the time of the quicker of two ways to bring it into the
    footprint (``reach_time``): turning on the spot toward it, then flying straight; or
    turning at full speed on the tightest circle (radius v_max / omega_max) until heading for
    it, then straight.  v_max t_h >= e_h, so the pull's e_h + this is at least e_h: the
    terminal term's lower bounds stay lower bounds.  Without it the pull does not see that a
    UAV faces away from its vehicle, and such a UAV hovers (every move within a few seconds
    takes it farther).  (n,)."""
    out = np.zeros(len(ends.x))
    for h in np.flatnonzero(w):
        ex, ey, ez = points[h]
        radius = np.maximum(ends.z - ez, 0.0) * tan_half
        e = np.hypot(ends.x - ex, ends.y - ey) - radius
        t = reach_time(ends.x, ends.y, ends.heading, ex, ey, radius, v_max, omega_max)
        out += np.where(e > 0.0, w[h] * (v_max * t - e), 0.0)
    return out


def reach_time(x, y, heading, px, py, radius, v_max: float, omega_max: float) -> np.ndarray:
    """The time [s] in which a UAV at (x, y) [m] with ``heading`` [rad] (arrays) brings the
    point (px, py) within ``radius`` [m] (horizontally) the quicker of two ways (``turn_cost``):
    on the spot, |phi| / omega_max + (d - radius) / v_max, phi the bearing's angle off the
    heading, d the distance; or on the circle of radius R = v_max / omega_max on the side of
    the point, psi / omega_max + (L - radius) / v_max, psi the angle swept until the point is
    straight ahead, L the tangent's length from there (only when the point is not inside the
    circle).  Both are times of flyable paths; 0 within ``radius``."""
    dx, dy = px - x, py - y
    d = np.hypot(dx, dy)
    phi = np.arctan2(dy, dx) - heading
    phi = np.abs((phi + np.pi) % (2 * np.pi) - np.pi)
    spot = phi / omega_max + np.maximum(d - radius, 0.0) / v_max
    R = v_max / omega_max
    side = np.where(np.cos(heading) * dy - np.sin(heading) * dx >= 0.0, 1.0, -1.0)  # 1: the point on the left
    cx, cy = x - side * R * np.sin(heading), y + side * R * np.cos(heading)
    D = np.hypot(px - cx, py - cy)
    outside = D >= R  # on the circle itself: reached along it, L = 0
    L = np.sqrt(np.maximum(D * D - R * R, 0.0))
    start = np.arctan2(y - cy, x - cx)
    tangent = np.arctan2(py - cy, px - cx) - side * np.arccos(np.minimum(R / np.maximum(D, 1e-12), 1.0))
    psi = (side * (tangent - start)) % (2 * np.pi)
    arc = np.where(outside, psi / omega_max + np.maximum(L - radius, 0.0) / v_max, np.inf)
    return np.where(d <= radius, 0.0, np.minimum(spot, arc))


def climb_cost(z: np.ndarray, tau: float, climb: float, u_max: float, z_max: float) -> np.ndarray:
    """The team planner's climb term of nodes at altitudes ``z`` (n,) [m] with ``tau`` [s] of
    the horizon left: ``climb`` [objective units per m] times how far below ``z_max`` [m]
    they end the horizon, at least (no completion climbs faster than ``u_max`` [m/s]):
    exact when tau = 0, a lower bound over their completions otherwise."""
    return climb * np.maximum(0.0, z_max - np.minimum(z_max, np.asarray(z, dtype=float) + u_max * tau))
