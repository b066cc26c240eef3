"""(3) and (4) decided along a whole piece to ``EXACT_TOL`` (compiled, numba).

A piece (constant inputs over dt) keeps (4) when its clearance f(t) = z(t) - p(x(t), y(t))
- s_m stays > 0 for every t in [0, dt], and (3) when the distance of two UAVs stays
>= delta_s.  The fast checks in ``uav`` and the planners sample n + 1 points and demand a
margin L tau / 2 at each (L: a global rate bound): a piece that passes keeps the constraint,
but one that keeps it with less to spare is handed here, and decided:

- *Straight pieces, by a closed form.*  With omega = 0 the path is a line: between the
  DEM's grid lines the bilinear p is a quadratic in t and z is linear, so the clearance is a
  quadratic on each cell the piece crosses, and its least value there is found exactly (the
  ends and the vertex); two straight pieces' distance vector is linear in t, so the least
  distance is at the one point a quadratic gives.  Exact up to rounding, whatever the
  clearance or separation kept (a level flight 1e-4 m above s_m, two UAVs side by side at
  delta_s + 3e-4 m).
- *Turning pieces, by bisection with a local rate.*  Both functions are Lipschitz: the
  clearance with rate |u| + S |v|, S the largest slope of the DEM cells the piece can reach
  (not the DEM's global one: over flat ground the rate is |u|); the distance with the pair's
  largest relative speed, sqrt(v_a^2 + v_b^2 - 2 v_a v_b cos(max |heading difference|)) and
  |u_a - u_b| (0 for two UAVs turning alike side by side).  On an interval [a, b] the
  function is at least (f(a) + f(b)) / 2 - L (b - a) / 2; an interval whose bound is not
  enough is bisected until a sample breaks the constraint (rejected: a violating point is
  known) or every interval's bound is within ``EXACT_TOL`` (1e-6 m) of it (accepted).

A turning piece that grazes the constraint along a long stretch with a rate well above zero
(a turn at a constant 1e-4 m clearance on a slope) may need more than ``MAX_EVALUATIONS``
evaluations: it is then rejected (``UNDECIDED``: conservative).  No committed scenario and
none of the random instances of the tests reaches it.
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
def _quadratic_min(fa, fm, fb):
    """The least value on [0, 1] of the quadratic through (0, fa), (1/2, fm), (1, fb)."""
    c1 = -3.0 * fa + 4.0 * fm - fb
    c2 = 2.0 * fa - 4.0 * fm + 2.0 * fb
    low = min(fa, fb)
    if c2 > 0.0:
        s = -c1 / (2.0 * c2)
        if 0.0 < s < 1.0:
            low = min(low, fa + c1 * s + c2 * s * s)
    return low


@njit(cache=True)
def _straight_clearance(start, control, dt, heights, x0, y0, dx, dy, terrain_margin):
    """(4) along a straight piece by the closed form (module docstring): ``KEPT`` or ``VIOLATED``."""
    v = control[0]
    cx, cy = v * np.cos(start[3]), v * np.sin(start[3])
    cuts = [0.0, dt]
    for axis in range(2):  # the times the line crosses the DEM's grid lines
        p0 = start[axis] - (x0 if axis == 0 else y0)
        rate = cx if axis == 0 else cy
        cell = dx if axis == 0 else dy
        if abs(rate) < 1e-300:
            continue
        k0, k1 = p0 / cell, (p0 + rate * dt) / cell
        first, last = int(np.floor(min(k0, k1))) + 1, int(np.ceil(max(k0, k1))) - 1
        for k in range(first, last + 1):
            t = (k * cell - p0) / rate
            if 0.0 < t < dt:
                cuts.append(t)
    times = np.sort(np.array(cuts))
    for i in range(times.shape[0] - 1):
        a, b = times[i], times[i + 1]
        if b - a <= 0.0:
            continue
        fa = _clearance(start, control, a, heights, x0, y0, dx, dy, terrain_margin)
        fm = _clearance(start, control, 0.5 * (a + b), heights, x0, y0, dx, dy, terrain_margin)
        fb = _clearance(start, control, b, heights, x0, y0, dx, dy, terrain_margin)
        if not _quadratic_min(fa, fm, fb) > 0.0:
            return VIOLATED
    return KEPT


@njit(cache=True)
def local_slope(xs, ys, reach, heights, x0, y0, dx, dy):
    """The largest slope [m/m] of the bilinear DEM over the cells within ``reach`` [m] of the
    points (xs, ys) [m] (their bounding box, grown by ``reach``): per cell, the gradient's
    components are bounded by the largest of its edges' differences."""
    ny, nx = heights.shape
    i0 = max(int(np.floor((xs.min() - reach - x0) / dx)), 0)
    i1 = min(int(np.floor((xs.max() + reach - x0) / dx)), nx - 2)
    j0 = max(int(np.floor((ys.min() - reach - y0) / dy)), 0)
    j1 = min(int(np.floor((ys.max() + reach - y0) / dy)), ny - 2)
    out = 0.0
    for j in range(j0, j1 + 1):
        for i in range(i0, i1 + 1):
            gx = max(abs(heights[j, i + 1] - heights[j, i]), abs(heights[j + 1, i + 1] - heights[j + 1, i])) / dx
            gy = max(abs(heights[j + 1, i] - heights[j, i]), abs(heights[j + 1, i + 1] - heights[j, i + 1])) / dy
            out = max(out, np.sqrt(gx * gx + gy * gy))
    return out


@njit(cache=True)
def certify_clearance(start, control, dt, n, heights, x0, y0, dx, dy, max_slope, terrain_margin):
    """(4) along one piece (start (4,): x, y, z, heading; control (3,): v, omega, u) from
    n + 1 samples: ``KEPT``, ``VIOLATED`` or ``UNDECIDED`` (module docstring).  ``max_slope``:
    the DEM's largest slope, a bound for the local one."""
    times = np.empty(n + 1)
    values = np.empty(n + 1)
    for i in range(n + 1):
        times[i] = dt if i == n else i * (dt / n)
        values[i] = _clearance(start, control, times[i], heights, x0, y0, dx, dy, terrain_margin)
        if not values[i] > 0.0:
            return VIOLATED
    if abs(control[1]) <= 1e-12:
        return _straight_clearance(start, control, dt, heights, x0, y0, dx, dy, terrain_margin)
    xs = np.empty(n + 1)
    ys = np.empty(n + 1)
    for i in range(n + 1):  # the sampled path, for the cells it can reach
        xs[i], ys[i], _ = position(start[0], start[1], start[2], start[3], control[0], control[1], control[2],
                                   times[i])
    slope = min(max_slope, local_slope(xs, ys, abs(control[0]) * dt / n, heights, x0, y0, dx, dy))
    rate = abs(control[2]) + slope * abs(control[0])
    return _bisect(values, times, rate, True, 0, start, control, start, control, heights, x0, y0, dx, dy,
                   terrain_margin)


@njit(cache=True)
def relative_speed(control_a, heading_a, control_b, heading_b, dt):
    """The largest speed [m/s] of one UAV relative to the other over a piece of ``dt`` [s]:
    horizontally sqrt(v_a^2 + v_b^2 - 2 v_a v_b cos(delta)), delta the largest heading
    difference over the piece (it changes linearly, at omega_a - omega_b), vertically
    |u_a - u_b|."""
    va, vb = abs(control_a[0]), abs(control_b[0])
    d0 = heading_a - heading_b
    d0 = (d0 + np.pi) % (2 * np.pi) - np.pi
    d1 = d0 + (control_a[1] - control_b[1]) * dt  # linear over the piece: |.| is largest at an end ...
    delta = max(abs(d0), abs(d1)) if -np.pi <= d1 <= np.pi else np.pi  # ... unless it wraps past pi
    horizontal = np.sqrt(max(va * va + vb * vb - 2.0 * va * vb * np.cos(delta), 0.0))
    return np.hypot(horizontal, abs(control_a[2] - control_b[2]))


@njit(cache=True)
def certify_separation(start_a, control_a, start_b, control_b, dt, n, safe_distance):
    """(3) along one piece of two UAVs from n + 1 samples: ``KEPT``, ``VIOLATED`` or
    ``UNDECIDED`` (module docstring)."""
    times = np.empty(n + 1)
    values = np.empty(n + 1)
    for i in range(n + 1):
        times[i] = dt if i == n else i * (dt / n)
        values[i] = _distance(start_a, control_a, start_b, control_b, times[i], safe_distance)
        if not values[i] >= 0.0:
            return VIOLATED
    if abs(control_a[1]) <= 1e-12 and abs(control_b[1]) <= 1e-12:
        # straight, both: the distance vector is linear in t; its least norm where a quadratic says
        ex = control_a[0] * np.cos(start_a[3]) - control_b[0] * np.cos(start_b[3])
        ey = control_a[0] * np.sin(start_a[3]) - control_b[0] * np.sin(start_b[3])
        ez = control_a[2] - control_b[2]
        px, py, pz = start_a[0] - start_b[0], start_a[1] - start_b[1], start_a[2] - start_b[2]
        speed2 = ex * ex + ey * ey + ez * ez
        if speed2 > 0.0:
            t = -(px * ex + py * ey + pz * ez) / speed2
            if 0.0 < t < dt and not _distance(start_a, control_a, start_b, control_b, t, safe_distance) >= 0.0:
                return VIOLATED
        return KEPT
    rate = relative_speed(control_a, start_a[3], control_b, start_b[3], dt)
    dummy = np.zeros((2, 2))
    return _bisect(values, times, rate, False, 1, start_a, control_a, start_b, control_b, dummy, 0.0, 0.0, 1.0, 1.0,
                   safe_distance)
