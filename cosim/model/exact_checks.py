"""(3) and (4) decided along a whole piece to ``EXACT_TOL`` (compiled, numba).

A piece (constant inputs over dt) keeps (4) when its clearance f(t) = z(t) - p(x(t), y(t))
- s_m stays > 0 for every t in [0, dt], and (3) when the distance of two UAVs stays
>= delta_s.  Both functions of t are Lipschitz (rates: |u| + max_slope |v| for the
clearance, hypot(|v_a| + |v_b|, |u_a| + |u_b|) for the distance), so on an interval
[a, b] the function is at least (f(a) + f(b)) / 2 - L (b - a) / 2.  The fast checks in
``uav`` and the planners sample n + 1 points and demand a margin L tau / 2 at each: a
piece that passes keeps the constraint, but one that keeps it with less to spare is
rejected although feasible.  ``certify_*`` decide such pieces: starting from the same
n + 1 samples, an interval whose bound is not enough is bisected, until

- a sample breaks the constraint (f <= 0 for (4), d < delta_s for (3)): rejected, a
  violating point is known;
- or every interval's bound is within ``EXACT_TOL`` (1e-6 m) of the constraint:
  accepted; the piece then keeps it to 1e-6 m.

At most ``MAX_EVALUATIONS`` evaluations per piece: a piece that grazes the constraint
along a long stretch (flying level at exactly s_m over a slope) may need more, and is
then rejected (``UNDECIDED``: conservative, as the sampled check was).
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: pieces accepted by the refinement keep (3) and (4) to this many metres
EXACT_TOL = 1e-6
#: evaluations of the clearance or distance per piece at most (then: rejected, undecided)
MAX_EVALUATIONS = 1 << 14

# decisions
VIOLATED, KEPT, UNDECIDED = 0, 1, 2


@njit(cache=True)
def position(x, y, z, heading, v, w, u, t):
    """Where a UAV starting at (x, y, z, heading) with inputs (v, w, u) is after t [s]
    (the same formulas, in the same order, as ``uav.step``)."""
    h1 = heading + w * t
    if abs(w) > 1e-12:
        px = x + v / w * (np.sin(h1) - np.sin(heading))
        py = y + v / w * (np.cos(heading) - np.cos(h1))
    else:
        px = x + v * t * np.cos(heading)
        py = y + v * t * np.sin(heading)
    return px, py, z + u * t


@njit(cache=True)
def height(heights, x0, y0, dx, dy, x, y):
    """The DEM's bilinear height (the same formula, in the same order, as
    ``Terrain.height``); NaN outside the grid."""
    ny, nx = heights.shape
    if not (x0 <= x <= x0 + (nx - 1) * dx and y0 <= y <= y0 + (ny - 1) * dy):
        return np.nan
    gx = (x - x0) / dx
    gy = (y - y0) / dy
    i = min(max(int(np.floor(gx)), 0), nx - 2)
    j = min(max(int(np.floor(gy)), 0), ny - 2)
    fx = gx - i
    fy = gy - j
    return (heights[j, i] * (1 - fx) * (1 - fy) + heights[j, i + 1] * fx * (1 - fy)
            + heights[j + 1, i] * (1 - fx) * fy + heights[j + 1, i + 1] * fx * fy)


@njit(cache=True)
def _clearance(s, c, t, heights, x0, y0, dx, dy, terrain_margin):
    px, py, pz = position(s[0], s[1], s[2], s[3], c[0], c[1], c[2], t)
    f = pz - height(heights, x0, y0, dx, dy, px, py) - terrain_margin
    return f if f == f else -np.inf  # outside the DEM: the terrain is unknown, the check fails


@njit(cache=True)
def _distance(sa, ca, sb, cb, t, safe_distance):
    ax, ay, az = position(sa[0], sa[1], sa[2], sa[3], ca[0], ca[1], ca[2], t)
    bx, by, bz = position(sb[0], sb[1], sb[2], sb[3], cb[0], cb[1], cb[2], t)
    return np.sqrt((ax - bx) ** 2 + (ay - by) ** 2 + (az - bz) ** 2) - safe_distance


@njit(cache=True)
def _bisect(values, times, rate, strict, evaluate_kind, s, c, sb, cb, heights, x0, y0, dx, dy, offset):
    """The refinement of the module docstring from samples ``values`` at ``times``
    (f: clearance - s_m, or distance - delta_s; ``strict``: f must be > 0, else >= 0)."""
    n = values.shape[0]
    for i in range(n):
        if (strict and not values[i] > 0.0) or (not strict and not values[i] >= 0.0):
            return VIOLATED
    stack_a = np.empty(64 + n)
    stack_b = np.empty(64 + n)
    stack_fa = np.empty(64 + n)
    stack_fb = np.empty(64 + n)
    top = 0
    for i in range(n - 1):
        stack_a[top], stack_b[top], stack_fa[top], stack_fb[top] = times[i], times[i + 1], values[i], values[i + 1]
        top += 1
    evaluations = n
    while top > 0:
        top -= 1
        a, b, fa, fb = stack_a[top], stack_b[top], stack_fa[top], stack_fb[top]
        half = rate * (b - a) / 2
        if (fa + fb) / 2 - half >= -EXACT_TOL or half <= EXACT_TOL:
            continue  # kept on [a, b] to EXACT_TOL
        if evaluations >= MAX_EVALUATIONS:
            return UNDECIDED
        m = 0.5 * (a + b)
        if evaluate_kind == 0:
            fm = _clearance(s, c, m, heights, x0, y0, dx, dy, offset)
        else:
            fm = _distance(s, c, sb, cb, m, offset)
        evaluations += 1
        if (strict and not fm > 0.0) or (not strict and not fm >= 0.0):
            return VIOLATED
        if top + 2 > stack_a.shape[0]:  # depth grows by one per bisection: rarely more than 64
            stack_a = np.concatenate((stack_a, np.empty(stack_a.shape[0])))
            stack_b = np.concatenate((stack_b, np.empty(stack_b.shape[0])))
            stack_fa = np.concatenate((stack_fa, np.empty(stack_fa.shape[0])))
            stack_fb = np.concatenate((stack_fb, np.empty(stack_fb.shape[0])))
        stack_a[top], stack_b[top], stack_fa[top], stack_fb[top] = m, b, fm, fb
        top += 1
        stack_a[top], stack_b[top], stack_fa[top], stack_fb[top] = a, m, fa, fm
        top += 1
    return KEPT


@njit(cache=True)
def certify_clearance(start, control, dt, n, heights, x0, y0, dx, dy, max_slope, terrain_margin):
    """(4) along one piece (start (4,): x, y, z, heading; control (3,): v, omega, u) from
    n + 1 samples: ``KEPT``, ``VIOLATED`` or ``UNDECIDED`` (module docstring)."""
    times = np.empty(n + 1)
    values = np.empty(n + 1)
    for i in range(n + 1):
        times[i] = dt if i == n else i * (dt / n)
        values[i] = _clearance(start, control, times[i], heights, x0, y0, dx, dy, terrain_margin)
    rate = abs(control[2]) + max_slope * abs(control[0])
    return _bisect(values, times, rate, True, 0, start, control, start, control, heights, x0, y0, dx, dy,
                   terrain_margin)


@njit(cache=True)
def certify_separation(start_a, control_a, start_b, control_b, dt, n, safe_distance):
    """(3) along one piece of two UAVs from n + 1 samples: ``KEPT``, ``VIOLATED`` or
    ``UNDECIDED`` (module docstring)."""
    times = np.empty(n + 1)
    values = np.empty(n + 1)
    for i in range(n + 1):
        times[i] = dt if i == n else i * (dt / n)
        values[i] = _distance(start_a, control_a, start_b, control_b, times[i], safe_distance)
    rate = np.hypot(abs(control_a[0]) + abs(control_b[0]), abs(control_a[2]) + abs(control_b[2]))
    dummy = np.zeros((2, 2))
    return _bisect(values, times, rate, False, 1, start_a, control_a, start_b, control_b, dummy, 0.0, 0.0, 1.0, 1.0,
                   safe_distance)
