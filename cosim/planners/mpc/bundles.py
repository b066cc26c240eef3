"""The named tuples the compiled kernels take, so that no kernel signature needs an index comment.

The Python side builds them by name; a kernel receives each as a plain tuple (``plain``:
numba resolves a plain tuple's type in its compiled dispatcher, a ``NamedTuple``'s in Python,
about 10 us a call) and unpacks the fields it reads at its top, in the order documented
here, at no cost.  Kernels calling kernels pass plain tuples too, so that each kernel is
compiled for one type.  One exception shapes the signatures: numba drops the branch of
``if qp is None`` at compile time only when ``qp`` is an argument of its own, so a QoS
table's reference part (``qp``, ``par``; ``qos_table.QosTable.kernel``) is passed beside a
bundle, never inside one.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from ...model.terrain import BLOCK, Terrain


class Grid(NamedTuple):
    """The DEM as the kernels read it (``model.terrain.Terrain``): heights (ny, nx) [m], the
    per-block maxima ``blocks`` for early exits and the block size ``block`` [cells], the
    origin x0, y0 [m], the cell sizes dx, dy [m] and the largest slope [-]."""

    heights: np.ndarray
    blocks: np.ndarray
    block: int
    x0: float
    y0: float
    dx: float
    dy: float
    max_slope: float


def plain(*args) -> tuple:
    """``args`` with every bundle among them as a plain tuple, for a kernel's call:
    ``kernel(*plain(a, b, ...))`` (one level: a bundle inside a bundle, ``LevelBound.free``,
    is given as a plain tuple when built)."""
    return tuple(tuple(a) if type(a) in BUNDLES else a for a in args)


def grid_of(terrain: Terrain) -> Grid:
    """A ``Terrain``'s grid as the kernels read it."""
    return Grid(terrain.heights, terrain.blocks, BLOCK, float(terrain.x0), float(terrain.y0), float(terrain.dx),
                float(terrain.dy), terrain.max_slope)


class Weights(NamedTuple):
    """Objective (7)'s weights and the hypotheses' structure: ``w`` (S,) the samples' weights
    [s]; ``starts`` (L,) each vehicle's first hypothesis; ``hyp_weights`` (H,) (<= 0: left
    out); ``worst``: a vehicle's hypotheses combined by their minimum (else their weighted
    mean); beta, gamma, c of (7)."""

    w: np.ndarray
    starts: np.ndarray
    hyp_weights: np.ndarray
    worst: bool
    beta: float
    gamma: float
    c: float


class Fixed(NamedTuple):
    """The fixed UAVs' terms of (7): their elementwise QoS maxima q (S, H) (-inf: none), their
    summed pairwise terms b (H,) and their summed cost e (gamma effort + terminal term, or
    effort where gamma applies later)."""

    q: np.ndarray
    b: np.ndarray
    e: float


class Free(NamedTuple):
    """The free UAVs' terms of the bound: elementwise QoS maxima q (S, H), summed pairwise
    maxima b (H,), summed least costs e, the per-vehicle term ``alone`` (L,) of bound (b) and
    the sum ``own`` of their best separable parts (bound (c)).  Stacked per UAV of the search
    order (a leading axis K) where a kernel fixes the UAVs one at a time."""

    q: np.ndarray
    b: np.ndarray
    e: Any
    alone: np.ndarray
    own: Any


class Rows(NamedTuple):
    """Candidate rows of one UAV (leaves, or groups' aggregates): their QoS q (the table's own
    part: (n, S, H), or (n, S - P, H) with the reference part beside), pairwise terms b (n, H)
    and costs e (n,)."""

    q: np.ndarray
    b: np.ndarray
    e: np.ndarray


class Trees(NamedTuple):
    """Every UAV's leaves for the joint search, tuples of K (in search order): QoS ``qp``,
    ``par``, ``q`` (``qos_table.QosTable.kernel``, every UAV's of the same form), pairwise terms
    ``b`` (n_m, H), costs ``e`` (n_m,), ``pieces`` (``tree.builder.pieces_of``), the input set
    ``table`` (b, 3) and the leaf counts ``n_leaves`` (K,)."""

    qp: tuple
    par: tuple
    q: tuple
    b: tuple
    e: tuple
    pieces: tuple
    table: np.ndarray
    n_leaves: np.ndarray


class Groups(NamedTuple):
    """Every UAV's groups (the leaves sharing their first inputs), flat: aggregates q (G, S, H),
    b (G, H), e (G,), each group's first leaf ``first`` (G,), its children ``lo``..``hi`` (local
    indices in the next level, or leaf rows at the deepest level), ``level_off`` (K, levels)
    the offset of UAV m's level k, ``n_levels`` (K,) group levels per UAV and ``root_hi`` (K,)
    the nodes at the first level."""

    q: np.ndarray
    b: np.ndarray
    e: np.ndarray
    first: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    level_off: np.ndarray
    n_levels: np.ndarray
    root_hi: np.ndarray


class Separation(NamedTuple):
    """How (3) is checked along pieces: the piece length dt = h [s], the samples per piece
    ``n_pair`` and delta_s [m]."""

    dt: float
    n_pair: int
    safe_distance: float


class Frontier(NamedTuple):
    """A tree's frontier as its level kernel reads it: end states ``ends`` (n, 4) (x, y, z,
    heading), QoS so far ``qos`` (n, P, H), effort so far (n,), input indices ``path`` (n, level)."""

    ends: np.ndarray
    qos: np.ndarray
    effort: np.ndarray
    path: np.ndarray


class Inputs(NamedTuple):
    """Set (8) as rows ``controls`` (b, 3) (v, omega, u), its distinct turn rates
    ``turn_rates``, each input's index among them ``turn_of`` (b,) and each input's effort
    |v| + |omega| + |u| ``effort`` (b,)."""

    controls: np.ndarray
    turn_rates: np.ndarray
    turn_of: np.ndarray
    effort: np.ndarray


class Sight(NamedTuple):
    """What the QoS of a piece reads: the hypotheses' positions ``targets`` (S, H, 3) and
    their sight lines' end points ``lifted`` (S, H, 3), tan(alpha / 2), whether the terrain's
    line of sight counts (``los``; False: the cone alone), the sight line's tolerance [m] and
    each sample's closest approach ``closest`` (``hypotheses.Targets.closest``)."""

    targets: np.ndarray
    lifted: np.ndarray
    tan_half: float
    los: bool
    tolerance: float
    closest: np.ndarray


class Flight(NamedTuple):
    """A piece and the constraints along it: length h [s], objective samples per piece
    ``sps``, sub-steps ``n_sub`` of (4)'s check, s_m [m], Zmin and Zmax [m] of (2), and the
    input limits Delta1 [m/s], Delta2 [rad/s], Delta3 [m/s]."""

    h: float
    sps: int
    n_sub: int
    terrain_margin: float
    z_min: float
    z_max: float
    v_max: float
    omega_max: float
    u_max: float


class LevelBound(NamedTuple):
    """How a tree level is cut: ``mode`` 0 ((2), (4), then QoS), 1 ((2), QoS, the node bound
    >= ``floor``, then (4)) or 2 ((2) and QoS only); the objective's sample ``times`` [s]; the
    other UAVs' ``free`` terms (a ``Free`` as a plain tuple); this UAV's terminal weights ``terminal`` (H,)
    (empty: none) and the horizon left after the level ``tau`` [s]."""

    mode: int
    floor: float
    times: np.ndarray
    free: tuple
    terminal: np.ndarray
    tau: float


#: the bundles ``plain`` converts
BUNDLES = frozenset({Grid, Weights, Fixed, Free, Rows, Trees, Groups, Separation, Frontier, Inputs, Sight, Flight,
                     LevelBound})
