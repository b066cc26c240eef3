"""One UAV's tree of input sequences for the MPC search, and the targets it looks at.

``build_tree`` expands a UAV's sequences from set (8) level by level, cutting the
nodes whose piece breaks (2) or (4) and, when given a ``NodeFilter``, the nodes
whose every continuation is provably no better than a known solution; each node's
QoS towards every hypothesis is computed at its samples.  ``reachable_qos_bound``
bounds the QoS a UAV can achieve at later samples from where it can fly by then.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..objective import qos
from ..scenario import Scenario
from ..terrain import Terrain
from ..uav import Control, UavState, altitude_ok, step
from ..visibility import in_cone, lift_to_surface
from . import Observation
from .kernels import pieces_clear_of_terrain


@dataclass(frozen=True, eq=False)
class Targets:
    """All hypotheses of all vehicles at the objective's samples, flat.

    positions (S, H, 3) [m]; weights (H,); vehicle j's hypotheses are the contiguous
    block starting at ``starts[j]`` (L vehicles, H hypotheses in all).
    """

    positions: np.ndarray
    weights: np.ndarray
    starts: np.ndarray

    @property
    def count(self) -> int:
        return len(self.weights)

    @staticmethod
    def from_observation(obs: Observation) -> "Targets":
        S = len(obs.sample_times)
        blocks = [np.swapaxes(p.positions[:, 1:], 0, 1) for p in obs.predictions]  # (S, n_j, 3)
        positions = np.concatenate(blocks, axis=1) if blocks else np.zeros((S, 0, 3))
        weights = np.concatenate([np.maximum(p.weights, 0.0) for p in obs.predictions]) if blocks else np.zeros(0)
        counts = [p.count for p in obs.predictions]
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.intp) if counts else np.zeros(0, np.intp)
        return Targets(positions, weights, starts)


@dataclass(frozen=True, eq=False)
class UavTree:
    """The feasible part of one UAV's tree after N levels.

    Per leaf (a feasible sequence of N inputs): its control indices (n, N), its
    QoS towards every hypothesis at every sample (n, S, H), its integrated effort
    [(m/s + rad/s) s] (n,), and, per level, the index of its node at that level
    (N, n).  For the checks of (3), each leaf's piece start states (n, N, 4: x, y, z,
    heading) and inputs (n, N, 3: v, omega, u).
    """

    leaf_controls: np.ndarray
    leaf_qos: np.ndarray
    leaf_effort: np.ndarray
    leaf_nodes: np.ndarray
    leaf_starts: np.ndarray
    leaf_inputs: np.ndarray
    expanded: int
    pruned_altitude: int
    pruned_terrain: int


def node_qos(positions: np.ndarray, targets: np.ndarray, terrain: Terrain, cone_angle: float, c: float):
    """Lc of observers (M, 3) towards targets (H, 3): (M, H).

    Each distinct pair of positions is evaluated once: hypotheses coincide until
    their routes branch, and tree nodes coincide when their climb inputs differ
    only in order (same x, y and the same sum of climbs).
    """
    if len(targets) == 0:
        return np.zeros((len(positions), 0))
    observers, back = unique_rows(positions)
    return _qos_unique(observers, targets, terrain, cone_angle, c)[back]


def unique_rows(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct rows of a 2D array and, for each row, the index of its distinct row
    (np.unique(axis=0) without its slow structured sort)."""
    order = np.lexsort(a.T[::-1])
    ranked = a[order]
    new = np.ones(len(a), dtype=bool)
    new[1:] = np.any(ranked[1:] != ranked[:-1], axis=1)
    group = np.cumsum(new) - 1
    inverse = np.empty(len(a), dtype=np.intp)
    inverse[order] = group
    return ranked[new], inverse


def _qos_unique(positions: np.ndarray, targets: np.ndarray, terrain: Terrain, cone_angle: float, c: float):
    unique, inverse = unique_rows(targets)
    cone = in_cone(positions, unique, cone_angle)
    distance = np.linalg.norm(positions[:, None, :] - unique[None, :, :], axis=-1)
    seen = np.zeros_like(cone)
    if cone.any():
        lifted = lift_to_surface(unique, terrain)
        i, j = np.nonzero(cone)
        seen[i, j] = terrain.line_of_sight(positions[i], lifted[j])
    return qos(seen, distance, c)[:, inverse]


def build_tree(start: UavState, controls: Control, scenario: Scenario, terrain: Terrain, targets: Targets,
               n_sub: int) -> UavTree:
    """Expand one UAV's tree level by level, cutting nodes that break (2) or (4)."""
    h, N, sps = scenario.planner.h, scenario.planner.N, scenario.planner.samples_per_step
    b = len(controls.v)
    offsets = h * np.arange(1, sps + 1) / sps
    parents = UavState(*(np.atleast_1d(a).astype(float) for a in (start.x, start.y, start.z, start.heading)))
    parent_qos = np.zeros((1, 0, targets.count))
    parent_effort = np.zeros(1)
    parent_path = np.zeros((1, 0), dtype=np.intp)
    parent_nodes = np.zeros((1, 0), dtype=np.intp)
    level_starts, level_controls = [], []
    expanded = pruned_alt = pruned_ter = 0
    for k in range(N):
        m = len(parents.x)
        rep = np.repeat(np.arange(m), b)
        ctl_idx = np.tile(np.arange(b), m)
        src = parents[rep]
        ctl = controls[ctl_idx]
        ends = step(src, ctl, h)
        alt = altitude_ok(ends, scenario.constraints)
        ter = np.zeros_like(alt)
        idx = np.flatnonzero(alt)
        ter[idx] = pieces_clear_of_terrain(
            np.column_stack([src.x[idx], src.y[idx], src.z[idx], src.heading[idx]]),
            np.column_stack([ctl.v[idx], ctl.omega[idx], ctl.u[idx]]), h, n_sub, terrain.heights,
            float(terrain.x0), float(terrain.y0), float(terrain.dx), float(terrain.dy), terrain.max_slope,
            scenario.constraints.terrain_margin)
        expanded += len(rep)
        pruned_alt += int((~alt).sum())
        pruned_ter += int((alt & ~ter).sum())
        keep = np.flatnonzero(alt & ter)
        src, ctl, ends = src[keep], ctl[keep], ends[keep]
        q = np.empty((len(keep), sps, targets.count))
        for s, off in enumerate(offsets):
            pos = step(src, ctl, off).position() if s < sps - 1 else ends.position()
            q[:, s] = node_qos(pos, targets.positions[k * sps + s], terrain, scenario.cone_angle,
                               scenario.objective.c)
        parent_qos = np.concatenate([parent_qos[rep[keep]], q], axis=1)
        parent_effort = parent_effort[rep[keep]] + h * ctl.effort()
        parent_path = np.concatenate([parent_path[rep[keep]], ctl_idx[keep, None]], axis=1)
        parent_nodes = np.concatenate([parent_nodes[rep[keep]], np.arange(len(keep))[:, None]], axis=1)
        level_starts.append(np.column_stack([src.x, src.y, src.z, src.heading]))
        level_controls.append(np.column_stack([ctl.v, ctl.omega, ctl.u]))
        parents = ends
    nodes = parent_nodes.T
    leaf_starts = np.stack([level_starts[k][nodes[k]] for k in range(N)], axis=1)
    leaf_inputs = np.stack([level_controls[k][nodes[k]] for k in range(N)], axis=1)
    return UavTree(parent_path, parent_qos, parent_effort, nodes.copy(), leaf_starts, leaf_inputs,
                   expanded, pruned_alt, pruned_ter)


