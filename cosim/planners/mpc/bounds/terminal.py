"""The terminal term beyond the paper (``objective.terminal`` = kappa): the cost of a UAV's
end state, kappa c / (Delta1 L) times the weighted horizontal distance beyond the camera
footprint to the vehicles it owns, exact at the end of the horizon and a lower bound over
the completions of a node cut short (compiled).
"""

from __future__ import annotations

import numpy as np
from numba import njit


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
