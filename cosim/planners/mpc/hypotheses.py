"""The vehicles as the planner sees them: every route hypothesis of every known vehicle at
the objective's samples (``Targets``), with the plain numpy QoS of a node towards them
(``node_qos``: cone (5), line of sight, 1/d or -c), the definition the compiled tree kernel
is tested against.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ...model.objective import qos
from ...model.terrain import Terrain
from ...model.visibility import in_cone, lift_to_surface
from ..base import Observation, PlanningProblem


@dataclass(frozen=True, eq=False)
class Targets:
    """All hypotheses of all vehicles at the objective's samples, flat.

    positions (S, H, 3) [m]; weights (H,); vehicle j's hypotheses are the contiguous
    block starting at ``starts[j]`` (L vehicles, H hypotheses in all).  For the terminal
    term (``objective`` module docstring): ``owned`` (K, H), each UAV's weights of the
    hypotheses of the vehicles it owns, kappa c / (Delta1 L) folded in (None: no
    terminal term); ``terminal`` (H,): the row of the UAV a tree is grown for
    (``for_uav``); ``climb`` [objective units per m]: the team planner's cost of each metre a
    UAV ends the horizon below Zmax (0: none; ``team.planner``), and ``turning``: whether
    its pull also counts the turn toward the vehicle (``bounds.terminal.turn_cost``); ``age_value`` (L,)
    [objective units per s seen]: eta c a_j, the age-of-information term's value of each
    second vehicle j is seen (``model.objective``; None: no such term).  ``detours`` (K, H, 3)
    [m]: the team planner's points its pull is measured to instead of the hypotheses' end
    points (``team.detours``: a waypoint around what the UAV cannot overfly, at Zmax so that
    the footprint counts nothing), NaN where the end point stands (None: nowhere);
    ``terminal_ends`` (H, 3): the row of the UAV a tree is grown for (``pull_points``).
    """

    positions: np.ndarray
    weights: np.ndarray
    starts: np.ndarray
    _samples: dict = field(default_factory=dict, repr=False)
    owned: np.ndarray | None = None
    terminal: np.ndarray | None = None
    closest: float = 1e-9
    climb: float = 0.0
    age_value: np.ndarray | None = None
    turning: bool = False
    detours: np.ndarray | None = None
    terminal_ends: np.ndarray | None = None

    def with_closest(self, terrain: Terrain, constraints) -> "Targets":
        """The same targets with ``closest`` [m]: the least distance from any point that keeps
        (4) to any target.  A UAV r metres (horizontally) from a target at height z_t on a
        DEM of slope at most L is above p(target) - L r + s_m, and z_t is at most delta above
        p(target) (delta: the largest height of a target over the DEM, here), so its
        distance is at least sqrt(r^2 + max(0, s_m - delta - L r)^2) >= (s_m - delta) /
        sqrt(1 + L^2).  The reachable-set bound uses it for 1/d (instead of 1e-9)."""
        pts = self.positions.reshape(-1, 3)
        if len(pts) == 0:
            return self
        above = pts[:, 2] - terrain.height(pts[:, 0], pts[:, 1])
        self._samples["above"] = above.reshape(self.positions.shape[:2])  # for ``prefix``
        return self._closest_from(above, terrain, constraints)

    def _closest_from(self, above: np.ndarray, terrain: Terrain, constraints) -> "Targets":
        """``with_closest`` given every target's height over the DEM ``above`` [m]."""
        if len(above) == 0 or not np.isfinite(above).all():
            return self
        spare = constraints.terrain_margin - max(float(above.max()), 0.0)
        if spare <= 0:
            return self
        return replace(self, closest=max(1e-9, spare / float(np.hypot(1.0, terrain.max_slope))))

    def prefix(self, S: int, terrain: Terrain, constraints) -> "Targets":
        """The targets at the first S samples only (a shorter horizon over the same start),
        with their own ``closest`` and the sight-line end points read from this one's:
        the same as ``from_observation`` of the observation cut to S samples followed by
        ``with_closest``, without computing the DEM heights again."""
        cut = Targets(self.positions[:S], self.weights, self.starts, owned=self.owned, climb=self.climb,
                      age_value=self.age_value, turning=self.turning, detours=self.detours)
        cut._samples["lifted"] = self.lifted(terrain)[:S]
        if "above" not in self._samples:
            return cut.with_closest(terrain, constraints)
        above = self._samples["above"][:S]
        cut._samples["above"] = above
        return cut._closest_from(above.reshape(-1), terrain, constraints)

    def for_uav(self, i: int) -> "Targets":
        """The same targets (sharing the sample cache) with UAV i's terminal weights and the
        points they are measured to."""
        if self.owned is None:
            return self
        ends = None
        if self.detours is not None and not np.isnan(self.detours[i]).all():
            ends = np.where(np.isnan(self.detours[i]), self.positions[-1], self.detours[i])
        return replace(self, terminal=self.owned[i], terminal_ends=ends)

    def pull_points(self) -> np.ndarray:
        """(H, 3) [m]: the points the terminal weights of the tree's UAV are measured to: the
        hypotheses' end points, or ``terminal_ends``."""
        ends = self.positions[-1] if self.terminal_ends is None else self.terminal_ends
        return np.ascontiguousarray(ends, dtype=float)

    @property
    def count(self) -> int:
        return len(self.weights)

    def lifted(self, terrain: Terrain) -> np.ndarray:
        """Every hypothesis' sight-line end point at every sample (S, H, 3) [m] (cached):
        ``visibility.lift_to_surface`` of ``positions``."""
        if "lifted" not in self._samples:
            flat = np.ascontiguousarray(self.positions, dtype=float).reshape(-1, 3)
            self._samples["lifted"] = np.ascontiguousarray(lift_to_surface(flat, terrain).reshape(self.positions.shape))
        return self._samples["lifted"]

    def sample(self, s: int, terrain: Terrain) -> "TargetSample":
        """The distinct targets of sample s and their sight-line end points (cached)."""
        if s not in self._samples:
            unique, inverse = unique_rows(self.positions[s])
            self._samples[s] = TargetSample(unique, inverse, lift_to_surface(unique, terrain))
        return self._samples[s]

    @staticmethod
    def from_observation(obs: Observation, problem: PlanningProblem | None = None) -> "Targets":
        """The observation's hypotheses; with a ``problem`` whose terminal weight is > 0,
        also the owners' terminal weights."""
        S = len(obs.sample_times)
        blocks = [np.swapaxes(p.positions[:, 1:], 0, 1) for p in obs.predictions]  # (S, n_j, 3)
        positions = np.concatenate(blocks, axis=1) if blocks else np.zeros((S, 0, 3))
        weights = np.concatenate([np.maximum(p.weights, 0.0) for p in obs.predictions]) if blocks else np.zeros(0)
        counts = [p.count for p in obs.predictions]
        starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.intp) if counts else np.zeros(0, np.intp)
        owned = None
        if problem is not None and problem.objective.terminal > 0:
            owned = terminal_weights(obs, weights, starts, problem)
        return Targets(positions, weights, starts, owned=owned)


def terminal_weights(obs: Observation, weights: np.ndarray, starts: np.ndarray, problem: PlanningProblem):
    """(K, H): kappa c / (Delta1 L) times each hypothesis' weight normalised over its vehicle,
    in the row of the vehicle's owner (the UAV horizontally nearest to its estimated
    position now; ties: the lower index), 0 elsewhere."""
    K, L = len(obs.uavs.x), len(starts)
    out = np.zeros((K, len(weights)))
    if L == 0 or K == 0:
        return out
    cars = obs.vehicle_positions()
    d = np.hypot(obs.uavs.x[:, None] - cars[None, :, 0], obs.uavs.y[:, None] - cars[None, :, 1])
    owner = np.argmin(d, axis=0)
    scale = problem.objective.terminal * problem.objective.c / (problem.limits.v_max * L)
    bounds = np.append(starts, len(weights))
    for j in range(L):
        block = slice(bounds[j], bounds[j + 1])
        total = weights[block].sum()
        if total > 0:
            out[owner[j], block] = scale * weights[block] / total
    return out


@dataclass(frozen=True, eq=False)
class TargetSample:
    """One sample's distinct target positions (U, 3) [m], the index of each hypothesis'
    position among them (H,), and the positions lifted onto the DEM (U, 3) [m]."""

    unique: np.ndarray
    inverse: np.ndarray
    lifted: np.ndarray

    @property
    def count(self) -> int:
        return len(self.inverse)


def node_qos(positions: np.ndarray, sample: "TargetSample", terrain: Terrain, cone_angle: float, c: float,
             line_of_sight: bool = True):
    """Lc of observers (M, 3) towards the targets of one sample: (M, H).  Without
    ``line_of_sight`` a target in the cone counts as seen whatever the terrain (the
    ablation planner's model).

    Each distinct pair of positions is evaluated once: hypotheses coincide until
    their routes branch, and tree nodes coincide when their climb inputs differ
    only in order (same x, y and the same sum of climbs).
    """
    if sample.count == 0:
        return np.zeros((len(positions), 0))
    observers, back = unique_rows(positions)
    cone = in_cone(observers, sample.unique, cone_angle)
    distance = np.linalg.norm(observers[:, None, :] - sample.unique[None, :, :], axis=-1)
    seen = np.zeros_like(cone)
    if not line_of_sight:
        seen = cone
    elif cone.any():
        i, j = np.nonzero(cone)
        seen[i, j] = terrain.line_of_sight(observers[i], sample.lifted[j])
    return qos(seen, distance, c)[back][:, sample.inverse]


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
