"""UAV model: kinematics (1), input limits, the quantised control set (8), constraints (2)-(4).

Everything here is a pure function on explicit arrays.  A ``UavState`` holds
arrays of any (broadcast-compatible) shape, one element per UAV, branch or sample,
so a tree search evaluates thousands of branches in one call:

    x' = v cos(heading),  y' = v sin(heading),  heading' = omega,  z' = u

with 0 <= v <= v_max (Delta1), |omega| <= omega_max (Delta2), |u| <= u_max (Delta3).
Inputs are piecewise constant and the integration over a piece is exact (arcs).

Constraints, checked *continuously* along a piece:
  (2) z_min <= z <= z_max            -- z is linear in time: the piece's ends decide.
  (3) |p_i - p_k| >= safe_distance   -- pairwise 3D distance, for every pair.
  (4) z > p(x, y) + terrain_margin   -- terrain clearance, strictly.
(3) and (4) are sampled every ``tau`` seconds with a Lipschitz margin: between two
samples a distance moving at rate at most L can dip at most L*tau/2 below the
smaller sampled value, so a piece whose every sample clears its bound by that much
passes at once.  A piece with a sample inside that margin but none breaking the
constraint is decided exactly, to ``exact_checks.EXACT_TOL`` = 1e-6 m, by bisection
with the same Lipschitz bound (``exact_checks``): it passes when the constraint is
proven to hold to 1e-6 m, and fails only where a violating point is found (or, for a
piece grazing the constraint over a long stretch, after ``MAX_EVALUATIONS`` points,
conservatively).  No violation between samples goes unseen; ``tolerance`` sets tau
(see ``substeps``) and so only how often the refinement runs.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass

import numpy as np

from .exact_checks import KEPT, certify_clearance, certify_separation
from .terrain import Terrain


@dataclass(frozen=True)
class UavLimits:
    """Input limits: v_max = Delta1 [m/s], omega_max = Delta2 [rad/s], u_max = Delta3 [m/s]."""

    v_max: float
    omega_max: float
    u_max: float


@dataclass(frozen=True)
class FlightConstraints:
    """Constraints (2)-(4): altitude band [m], safe distance delta_s [m], terrain margin s_m [m].

    ``tolerance`` [m] bounds how conservative the continuous checks of (3) and (4) are.
    """

    z_min: float
    z_max: float
    safe_distance: float
    terrain_margin: float
    tolerance: float = 0.05


@dataclass(frozen=True)
class QuantisationLevels:
    """Levels of the control set (8): l_v, l_omega, l_u (each >= 1)."""

    lv: int = 1
    lw: int = 1
    lu: int = 1


@dataclass(frozen=True, eq=False)
class UavState:
    """Positions [m] and heading [rad, counter-clockwise from east] of UAVs, as arrays."""

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    heading: np.ndarray

    def __getitem__(self, index) -> "UavState":
        return UavState(self.x[index], self.y[index], self.z[index], self.heading[index])

    @property
    def shape(self) -> tuple[int, ...]:
        return np.broadcast_shapes(np.shape(self.x), np.shape(self.y), np.shape(self.z),
                                   np.shape(self.heading))

    def position(self) -> np.ndarray:
        """Positions stacked on a last axis of length 3 [m]."""
        return np.stack(np.broadcast_arrays(self.x, self.y, self.z), axis=-1)

    @staticmethod
    def of(x, y, z, heading) -> "UavState":
        arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (x, y, z, heading)))
        return UavState(*(np.array(a) for a in arrays))


@dataclass(frozen=True, eq=False)
class Control:
    """Piecewise-constant inputs: speed v [m/s], turn rate omega [rad/s], climb rate u [m/s]."""

    v: np.ndarray
    omega: np.ndarray
    u: np.ndarray

    def __getitem__(self, index) -> "Control":
        return Control(self.v[index], self.omega[index], self.u[index])

    @staticmethod
    def of(v, omega, u) -> "Control":
        arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (v, omega, u)))
        return Control(*(np.array(a) for a in arrays))

    def effort(self) -> np.ndarray:
        """|v| + |omega| + |u|, the integrand of the energy term of (7)."""
        return np.abs(self.v) + np.abs(self.omega) + np.abs(self.u)

    @functools.cached_property
    def rows(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The inputs as the compiled kernels take them (computed once per input set; the
        arrays are not to be written): rows (v [m/s], omega [rad/s], u [m/s]) (b, 3), the
        distinct turn rates ascending [rad/s], each input's index among them (b,), and each
        input's ``effort`` (b,)."""
        table = np.column_stack([self.v, self.omega, self.u]).astype(float)
        turns = np.array(sorted(set(np.asarray(self.omega, dtype=float).tolist())))  # np.unique's
        turn_of = np.ascontiguousarray(np.searchsorted(turns, self.omega), dtype=np.intp)
        return table, turns, turn_of, np.asarray(self.effort(), dtype=float)


HOVER = Control(np.array(0.0), np.array(0.0), np.array(0.0))


def step(state: UavState, control: Control, dt) -> UavState:
    """Exact solution of (1) after ``dt`` [s] under constant inputs (broadcasts)."""
    dt = np.asarray(dt, dtype=float)
    v, w = control.v, control.omega
    h1 = state.heading + w * dt
    turning = np.abs(w) > 1e-12
    safe_w = np.where(turning, w, 1.0)
    arc_x = v / safe_w * (np.sin(h1) - np.sin(state.heading))
    arc_y = v / safe_w * (np.cos(state.heading) - np.cos(h1))
    line_x = v * dt * np.cos(state.heading)
    line_y = v * dt * np.sin(state.heading)
    return UavState(state.x + np.where(turning, arc_x, line_x),
                    state.y + np.where(turning, arc_y, line_y),
                    state.z + control.u * dt,
                    h1)


def control_set(limits: UavLimits, levels: QuantisationLevels) -> Control:
    """The quantised inputs (8), as 1-D arrays of length (2lw+1)(lv+1)(2lu+1).

    Order (used for deterministic tie-breaking): v ascending, then omega ascending,
    then u ascending; so index 0 is (v=0, omega=-Delta2, u=-Delta3) and hovering
    (0, 0, 0) comes early.
    """
    vs = [j * limits.v_max / levels.lv for j in range(0, levels.lv + 1)]
    ws = [j * limits.omega_max / levels.lw for j in range(-levels.lw, levels.lw + 1)]
    us = [j * limits.u_max / levels.lu for j in range(-levels.lu, levels.lu + 1)]
    rows = np.array(list(itertools.product(vs, ws, us)), dtype=float)
    return Control(rows[:, 0].copy(), rows[:, 1].copy(), rows[:, 2].copy())


def hover_index(controls: Control) -> int:
    """Index of (0, 0, 0) in a control set."""
    idx = np.flatnonzero((controls.v == 0) & (controls.omega == 0) & (controls.u == 0))
    if len(idx) == 0:
        raise ValueError("control set has no hover input")
    return int(idx[0])


def control_indices(controls: Control, sequence: Control) -> np.ndarray:
    """Indices in the control set ``controls`` of each input of ``sequence`` (any shape)."""
    flat = [int(np.flatnonzero((controls.v == v) & (controls.omega == w) & (controls.u == u))[0])
            for v, w, u in zip(np.ravel(sequence.v), np.ravel(sequence.omega), np.ravel(sequence.u))]
    return np.array(flat, dtype=np.intp).reshape(np.shape(sequence.v))


# --------------------------------------------------------------------- constraints
def substeps(dt: float, limits: UavLimits, constraints: FlightConstraints, terrain: Terrain) -> int:
    """Number of samples per piece of length ``dt`` [s] for the continuous checks.

    Chosen so that the Lipschitz margin L*tau/2 is at most ``constraints.tolerance``
    for the fastest admissible motion, for both (3) (relative speed of two UAVs) and
    (4) (climb rate plus terrain slope times speed), and so that a UAV moves at most
    half a DEM cell between samples.
    """
    rate_terrain = limits.u_max + terrain.max_slope * limits.v_max
    rate_pair = 2.0 * math.hypot(limits.v_max, limits.u_max)
    rate = max(rate_terrain, rate_pair, 1e-9)
    tau = min(2.0 * constraints.tolerance / rate, 0.5 * terrain.cell_size / max(limits.v_max, 1e-9))
    return max(1, math.ceil(dt / tau - 1e-9))


def pair_substeps(dt: float, limits: UavLimits, constraints: FlightConstraints) -> int:
    """Number of samples per piece of length ``dt`` [s] for the continuous check of (3)
    alone: the Lipschitz margin L*tau/2 at most ``constraints.tolerance`` for the largest
    relative speed of two UAVs (the terrain's slope, which sets ``substeps`` for (4) on
    steep DEMs, does not enter)."""
    rate = max(2.0 * math.hypot(limits.v_max, limits.u_max), 1e-9)
    return max(1, math.ceil(dt / (2.0 * constraints.tolerance / rate) - 1e-9))


def sample_piece(state: UavState, control: Control, dt: float, n: int) -> UavState:
    """States at n+1 equally spaced times of a piece, on a new last axis."""
    return step(_expand(state), _expand(control), np.linspace(0.0, dt, n + 1))


def altitude_ok(end: UavState, constraints: FlightConstraints) -> np.ndarray:
    """(2) at the end of a piece (z is linear in time, so ends decide) [bool]."""
    eps = 1e-9
    return (end.z >= constraints.z_min - eps) & (end.z <= constraints.z_max + eps)


def terrain_ok(samples: UavState, control: Control, dt: float, terrain: Terrain,
               constraints: FlightConstraints) -> np.ndarray:
    """(4) along a piece, from ``sample_piece`` output (last axis = samples) [bool].

    Outside the DEM the terrain is unknown and the check fails.
    """
    n = samples.x.shape[-1] - 1
    tau = dt / max(n, 1)
    rate = np.abs(control.u) + terrain.max_slope * np.abs(control.v)
    margin = np.asarray(rate * tau / 2)[..., None]
    clearance = samples.z - terrain.height(samples.x, samples.y) - constraints.terrain_margin
    ok = np.array((clearance > margin).all(axis=-1))
    # inside the sampling margin but above s_m at every sample: decided to 1e-6 m
    graze = np.flatnonzero((~ok & (clearance > 0).all(axis=-1)).ravel())
    if len(graze):
        start = _flat(UavState(samples.x[..., 0], samples.y[..., 0], samples.z[..., 0], samples.heading[..., 0]),
                      ok.shape)
        ctl = _flat(control, ok.shape)
        h = np.ascontiguousarray(terrain.heights, dtype=float)
        for k in graze:
            ok.ravel()[k] = certify_clearance(
                np.array([start.x[k], start.y[k], start.z[k], start.heading[k]]), np.array([ctl.v[k], ctl.omega[k],
                                                                                           ctl.u[k]]),
                float(dt), max(n, 1), h, float(terrain.x0), float(terrain.y0), float(terrain.dx), float(terrain.dy),
                float(terrain.max_slope), float(constraints.terrain_margin)) == KEPT
    return ok


def separation_ok(samples_a: UavState, control_a: Control, samples_b: UavState, control_b: Control,
                  dt: float, constraints: FlightConstraints) -> np.ndarray:
    """(3) along a piece for two UAVs (arrays broadcast against each other) [bool]."""
    n = samples_a.x.shape[-1] - 1
    tau = dt / max(n, 1)
    rate = np.hypot(np.abs(control_a.v) + np.abs(control_b.v), np.abs(control_a.u) + np.abs(control_b.u))
    margin = np.asarray(rate * tau / 2)[..., None]
    d = np.sqrt((samples_a.x - samples_b.x) ** 2 + (samples_a.y - samples_b.y) ** 2
                + (samples_a.z - samples_b.z) ** 2)
    ok = np.array((d >= constraints.safe_distance + margin).all(axis=-1))
    # inside the sampling margin but not below delta_s at any sample: decided to 1e-6 m
    graze = np.flatnonzero((~ok & (d >= constraints.safe_distance).all(axis=-1)).ravel())
    if len(graze):
        sa = _flat(UavState(samples_a.x[..., 0], samples_a.y[..., 0], samples_a.z[..., 0], samples_a.heading[..., 0]),
                   ok.shape)
        sb = _flat(UavState(samples_b.x[..., 0], samples_b.y[..., 0], samples_b.z[..., 0], samples_b.heading[..., 0]),
                   ok.shape)
        ca, cb = _flat(control_a, ok.shape), _flat(control_b, ok.shape)
        for k in graze:
            ok.ravel()[k] = certify_separation(
                np.array([sa.x[k], sa.y[k], sa.z[k], sa.heading[k]]), np.array([ca.v[k], ca.omega[k], ca.u[k]]),
                np.array([sb.x[k], sb.y[k], sb.z[k], sb.heading[k]]), np.array([cb.v[k], cb.omega[k], cb.u[k]]),
                float(dt), max(n, 1), float(constraints.safe_distance)) == KEPT
    return ok


def _coarse_indices(n: int, stride: int) -> np.ndarray:
    return np.unique(np.r_[np.arange(0, n + 1, stride), n])


def terrain_ok_along(state: UavState, control: Control, dt: float, n: int, terrain: Terrain,
                     constraints: FlightConstraints, stride: int = 8) -> np.ndarray:
    """The decision of ``terrain_ok(sample_piece(state, control, dt, n), ...)``, computed faster.

    Every ``stride``-th of the n+1 samples is looked at first.  A piece fails if one
    of them breaks the margin; it passes if all clear it by a further rate*stride*tau/2
    (then, by the Lipschitz bound, so does every sample between them); only the rest
    are sampled in full.  Equal to the full check by construction (and tested so).
    """
    tau = dt / max(n, 1)
    rate = np.abs(control.u) + terrain.max_slope * np.abs(control.v)
    margin = rate * tau / 2
    idx = _coarse_indices(n, stride)
    coarse = step(_expand(state), _expand(control), dt * idx / max(n, 1))
    clearance = coarse.z - terrain.height(coarse.x, coarse.y) - constraints.terrain_margin
    # a coarse sample below s_m fails the piece; one inside the margin leaves it to the full check
    fail = ~(clearance > 0).all(axis=-1)
    sure = (clearance > (margin + rate * stride * tau / 2)[..., None]).all(axis=-1)
    ok = sure & ~fail
    open_ = np.flatnonzero((~fail & ~sure).ravel())
    if len(open_):
        flat_state, flat_control = _flat(state, ok.shape), _flat(control, ok.shape)
        sub_s, sub_c = flat_state[open_], flat_control[open_]
        ok.ravel()[open_] = terrain_ok(sample_piece(sub_s, sub_c, dt, n), sub_c, dt, terrain, constraints)
    return ok


def separation_ok_along(state_a: UavState, control_a: Control, state_b: UavState, control_b: Control,
                        dt: float, n: int, constraints: FlightConstraints, stride: int = 8) -> np.ndarray:
    """The decision of ``separation_ok`` on ``sample_piece(..., n)`` of both UAVs, computed faster
    (same coarse-then-fine scheme as ``terrain_ok_along``)."""
    tau = dt / max(n, 1)
    rate = np.hypot(np.abs(control_a.v) + np.abs(control_b.v), np.abs(control_a.u) + np.abs(control_b.u))
    margin = rate * tau / 2
    limit = constraints.safe_distance + margin
    # far apart: even closing at full rate for the whole piece keeps every sample clear
    d0 = np.sqrt((state_a.x - state_b.x) ** 2 + (state_a.y - state_b.y) ** 2 + (state_a.z - state_b.z) ** 2)
    far = d0 - rate * dt >= limit
    shape = np.broadcast_shapes(np.shape(far), np.shape(control_a.v), np.shape(control_b.v))
    ok = np.broadcast_to(far, shape).copy()
    near = np.flatnonzero(~ok.ravel())
    if len(near) == 0:
        return ok
    sa, ca = _flat(state_a, shape)[near], _flat(control_a, shape)[near]
    sb, cb = _flat(state_b, shape)[near], _flat(control_b, shape)[near]
    sub = _separation_coarse_fine(sa, ca, sb, cb, dt, n, constraints, stride)
    ok.ravel()[near] = sub
    return ok


def _separation_coarse_fine(state_a, control_a, state_b, control_b, dt, n, constraints, stride):
    tau = dt / max(n, 1)
    rate = np.hypot(np.abs(control_a.v) + np.abs(control_b.v), np.abs(control_a.u) + np.abs(control_b.u))
    margin = rate * tau / 2
    idx = _coarse_indices(n, stride)
    times = dt * idx / max(n, 1)
    pa = step(_expand(state_a), _expand(control_a), times)
    pb = step(_expand(state_b), _expand(control_b), times)
    d = np.sqrt((pa.x - pb.x) ** 2 + (pa.y - pb.y) ** 2 + (pa.z - pb.z) ** 2)
    limit = constraints.safe_distance + margin
    fail = ~(d >= constraints.safe_distance).all(axis=-1)  # below delta_s at a coarse sample
    sure = (d >= np.asarray(limit + rate * stride * tau / 2)[..., None]).all(axis=-1)
    ok = sure & ~fail
    open_ = np.flatnonzero((~fail & ~sure).ravel())
    if len(open_):
        shape = ok.shape
        sa, ca = _flat(state_a, shape)[open_], _flat(control_a, shape)[open_]
        sb, cb = _flat(state_b, shape)[open_], _flat(control_b, shape)[open_]
        ok.ravel()[open_] = separation_ok(sample_piece(sa, ca, dt, n), ca, sample_piece(sb, cb, dt, n), cb, dt,
                                          constraints)
    return ok


def _expand(a):
    fields = [np.asarray(getattr(a, f), dtype=float)[..., None] for f in a.__dataclass_fields__]
    return type(a)(*fields)


def _flat(a, shape):
    fields = [np.broadcast_to(np.asarray(getattr(a, f), dtype=float), shape).ravel() for f in a.__dataclass_fields__]
    return type(a)(*fields)


@dataclass(frozen=True)
class Violation:
    """A broken constraint at a state: which UAV(s), which constraint, by how much [m]."""

    uavs: tuple[int, ...]
    constraint: str
    margin: float

    def __str__(self) -> str:
        who = "UAV " + " and ".join(str(i) for i in self.uavs)
        return f"{who} breaks {self.constraint} (margin {self.margin:.3f} m)"


def state_violations(state: UavState, terrain: Terrain, constraints: FlightConstraints) -> list[Violation]:
    """Constraints (2)-(4) at one team state (1-D arrays over UAVs)."""
    out: list[Violation] = []
    grounds = np.atleast_1d(terrain.height(state.x, state.y))  # (one call for the team)
    for i in range(len(state.x)):
        lo = state.z[i] - constraints.z_min
        hi = constraints.z_max - state.z[i]
        if lo < -1e-9 or hi < -1e-9:
            out.append(Violation((i,), "(2) altitude band", float(min(lo, hi))))
        clearance = state.z[i] - float(grounds[i]) - constraints.terrain_margin
        if not clearance > 0:  # NaN (outside the DEM) counts as broken
            out.append(Violation((i,), "(4) terrain clearance", float(clearance)))
    positions = state.position()
    for i, k in itertools.combinations(range(len(state.x)), 2):
        d = math.dist(positions[i], positions[k])
        if d < constraints.safe_distance:
            out.append(Violation((i, k), "(3) safe distance", d - constraints.safe_distance))
    return out


def min_separation(state: UavState) -> float:
    """Smallest pairwise 3D distance of a team state [m] (inf for one UAV)."""
    p = state.position()
    if len(p) < 2:
        return math.inf
    d = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=-1)
    return float(d[np.triu_indices(len(p), 1)].min())
