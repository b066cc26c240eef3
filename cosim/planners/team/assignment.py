"""The team layer: which UAV watches which vehicle, decided from reach times and ages.

Every ``TeamSettings.every`` planner periods the layer solves an assignment problem
(scipy's ``linear_sum_assignment``, the Hungarian method) on the cost

    cost_ij = reach_ij - age_weight * age_j - keep_bonus * [UAV i watched vehicle j before]   [s]

reach_ij [s]: the least time in which UAV i, flying straight at Delta1 (around what the
UAVs cannot overfly, with ``team.pull_path = "around"``: ``detours``), can bring
vehicle j under its camera footprint (its radius at the cruise altitude),
the vehicle moving along its predicted mean path (the route hypotheses' weighted mean at
the objective's samples; after the horizon it is taken to stay where the path ends).  With
``TeamSettings.lookahead`` > 0 the vehicle's hypotheses are followed that far instead
(``Observation.lookahead``), and reach_ij is the time to each hypothesis averaged with
their weights: a vehicle driving toward the UAV is reached sooner than one driving away.
age_j [s]: the time since some UAV last saw vehicle j (``planners.ages``; since the
layer first knew it, before then), judged at the plan times from the known positions, so
that in the observed-information mode a vehicle lost from view grows older and is
revisited.  With a revisit deadline D (``TeamSettings.deadline`` > 0) the cost also takes
off ``overdue_weight`` times how far past D the vehicle's age will be when the quickest UAV
can reach it (``overdue``), so that vehicles about to break a required revisit interval are
served first; the term is the same for every UAV, so it never prefers a farther UAV.  The
keep bonus is a hysteresis: without it UAVs swap vehicles whenever two
costs cross.  With more UAVs than vehicles the vehicles are repeated, so every UAV has
one and none idles; with more vehicles than UAVs each UAV gets one, the rest wait and
age until they outweigh the ones being watched.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import linear_sum_assignment

from ...model.terrain import Terrain
from ..ages import AgeTracker
from ..base import Observation, TeamSettings
from ..mpc.bounds.terminal import reach_time
from .detours import FreeSpace


def mean_paths(observation: Observation) -> np.ndarray:
    """(L, S + 1, 3) [m]: each known vehicle's hypotheses' weighted mean position at now and
    at the objective's samples."""
    if not observation.predictions:
        return np.zeros((0, len(observation.sample_times) + 1, 3))
    return np.array([np.einsum("n,nsd->sd", p.weights / p.weights.sum(), p.positions)
                     for p in observation.predictions])


def reach_times(x: np.ndarray, y: np.ndarray, paths: np.ndarray, times: np.ndarray, v_max: float,
                radius: np.ndarray, lengths: np.ndarray | None = None, heading: np.ndarray | None = None,
                omega_max: float = 0.0) -> np.ndarray:
    """(K, L) [s]: the first time t among ``times`` (S + 1,) [s] at which UAV i at (x_i, y_i)
    [m], flying straight at ``v_max`` [m/s], can be within ``radius`` (L,) [m] of vehicle j's
    path ``paths`` (L, S + 1, 3) [m]; beyond the last time, that time plus the distance
    still missing at ``v_max``.  ``lengths`` (K, L, S + 1) [m]: the ways' lengths to fly
    instead of the straight distances (``detours.FreeSpace.way_lengths``).  With the UAVs'
    ``heading`` (K,) [rad] the turn counts too (``team.reach_model = "turn"``): the time to
    each path point is the pull's, the quicker of turning on the spot and on the tightest
    circle at ``omega_max`` [rad/s] before flying straight (``bounds.terminal.reach_time``),
    plus the detour's excess length at ``v_max``."""
    K, L = len(x), len(paths)
    if L == 0:
        return np.zeros((K, 0))
    straight = np.hypot(x[:, None, None] - paths[None, :, :, 0], y[:, None, None] - paths[None, :, :, 1])
    if heading is not None:
        t = reach_time(x[:, None, None], y[:, None, None], heading[:, None, None], paths[None, :, :, 0],
                       paths[None, :, :, 1], radius[None, :, None], v_max, omega_max)
        if lengths is not None:
            t = t + np.maximum(lengths - straight, 0.0) / v_max
        reached = t <= times[None, None, :]
        return np.where(reached.any(axis=2), times[np.argmax(reached, axis=2)], t[:, :, -1])
    d = straight if lengths is None else lengths
    missing = d - radius[None, :, None] - v_max * times[None, None, :]  # (K, L, S + 1)
    reached = missing <= 0.0
    first = np.argmax(reached, axis=2)
    out = np.where(reached.any(axis=2), times[first], times[-1] + np.maximum(missing[:, :, -1], 0.0) / v_max)
    return out


def expected_reach_times(x: np.ndarray, y: np.ndarray, predictions, times: np.ndarray, v_max: float,
                         cruise: float, tan_half: float) -> np.ndarray:
    """(K, L) [s]: ``reach_times`` to each route hypothesis of each vehicle (``predictions``,
    positions at ``times`` (M + 1,) [s]), averaged with the hypotheses' weights: the expected
    time to bring vehicle j under UAV i's footprint at altitude ``cruise`` [m] (``tan_half``:
    tan(alpha / 2)) if it drives one of its hypotheses, each as likely as its weight."""
    if not predictions:
        return np.zeros((len(x), 0))
    hyps = np.concatenate([p.positions for p in predictions])                  # (H, M + 1, 3)
    weights = np.concatenate([p.weights / p.weights.sum() for p in predictions])
    starts = np.cumsum([0] + [p.count for p in predictions])[:-1]
    radius = np.maximum(cruise - hyps[:, 0, 2], 0.0) * tan_half
    return np.add.reduceat(reach_times(x, y, hyps, times, v_max, radius) * weights[None, :], starts, axis=1)


def overdue(ages: np.ndarray, reach: np.ndarray, deadline: float) -> np.ndarray:
    """(L,) [s]: how far past ``deadline`` [s] each vehicle's age (``ages`` (L,) [s]) will be
    when the quickest UAV can reach it (``reach`` (K, L) [s]), 0 if not past it.  The same for
    every UAV, so that it ranks the vehicles and leaves which UAV goes to the reach times."""
    return np.maximum(0.0, ages + reach.min(axis=0) - deadline)


def assign(cost: np.ndarray) -> np.ndarray:
    """(K,): the vehicle index each UAV is given, minimising the summed cost (K, L); with
    more UAVs than vehicles the vehicles are repeated (each at most ceil(K / L) times), so
    every UAV has one; -1 for all when there is no vehicle."""
    K, L = cost.shape
    if L == 0:
        return np.full(K, -1)
    copies = max(1, math.ceil(K / L))
    rows, cols = linear_sum_assignment(np.tile(cost, (1, copies)))
    out = np.full(K, -1)
    out[rows] = cols % L
    return out


class Assigner:
    """The team layer's state over a run: when each vehicle was last under a footprint,
    the current pairing, and the periods since the last decision."""

    def __init__(self, settings: TeamSettings, cone_angle: float, v_max: float, cruise: float,
                 predicted: bool = True, terrain: Terrain | None = None,
                 free_space: FreeSpace | None = None, omega_max: float = 0.0) -> None:
        """``cone_angle`` alpha [rad], ``v_max`` Delta1 [m/s], ``cruise`` [m]: the altitude
        footprints are judged at for reach times; ``predicted``: reach the predicted paths
        (False: the vehicles' positions now only, radius 0, the reference ``assign`` rule);
        ``terrain``: the ages count the line of sight on it (``planners.ages``; None: the cone
        only); ``free_space``: the reach times fly its ways around what the UAVs cannot
        overfly (None: straight); ``omega_max`` Delta2 [rad/s], for ``reach_model = "turn"``."""
        self.settings, self.tan_half, self.v_max, self.cruise = settings, math.tan(cone_angle / 2), v_max, cruise
        self.predicted = predicted
        self.tracker = AgeTracker(cone_angle, terrain)
        self.free_space, self.omega_max = free_space, omega_max
        self.last_ages = np.zeros(0)
        self.pairing: tuple[str | None, ...] = ()
        self._periods = 0

    def ages(self, observation: Observation, now: np.ndarray) -> np.ndarray:
        """(L,) [s]: each known vehicle's age (``planners.ages``), after updating who is under
        a footprint now (``now`` (L, 3) [m], the vehicles' estimated positions); kept as
        ``last_ages`` for the fast layer."""
        self.last_ages = self.tracker.update(observation, now)
        return self.last_ages

    def reach(self, observation: Observation) -> tuple[np.ndarray, np.ndarray]:
        """(K, L) [s] the reach times (module docstring) and the mean paths (L, S + 1, 3) [m]
        they were judged on (their first sample only for the reference rule)."""
        paths = mean_paths(observation)
        times = np.concatenate([[0.0], observation.sample_times])
        if not self.predicted:
            paths, times = paths[:, :1], times[:1]
        radius = (np.maximum(self.cruise - paths[:, 0, 2], 0.0) * self.tan_half if self.predicted
                  else np.zeros(len(paths)))
        s = observation.uavs
        if self.predicted and observation.lookahead:
            reach = expected_reach_times(s.x, s.y, observation.lookahead,
                                         np.concatenate([[0.0], observation.lookahead_times]), self.v_max,
                                         self.cruise, self.tan_half)
        else:
            lengths = None
            if self.free_space is not None and self.predicted and paths.size:
                K, L, S1 = len(s.x), paths.shape[0], paths.shape[1]
                lengths = self.free_space.way_lengths(s.x, s.y, paths[:, :, 0].ravel(),
                                                      paths[:, :, 1].ravel()).reshape(K, L, S1)
            turn = self.predicted and self.settings.reach_model == "turn"
            reach = reach_times(s.x, s.y, paths, times, self.v_max, radius, lengths,
                                s.heading if turn else None, self.omega_max)
        return reach, paths

    def cost(self, observation: Observation) -> np.ndarray:
        """(K, L) [s]: the assignment's cost (module docstring)."""
        cost, paths = self.reach(observation)
        ages = self.ages(observation, paths[:, 0])
        if self.settings.deadline > 0 and cost.size:
            cost -= self.settings.overdue_weight * overdue(ages, cost, self.settings.deadline)[None, :]
        cost -= self.settings.age_weight * ages[None, :]
        ids = [p.id for p in observation.predictions]
        for i, vid in enumerate(self.pairing):
            if vid in ids and i < len(observation.uavs.x):
                cost[i, ids.index(vid)] -= self.settings.keep_bonus
        return cost

    def decide(self, observation: Observation) -> tuple[str | None, ...]:
        """The vehicle id each UAV watches this period (None: no vehicle known)."""
        ids = [p.id for p in observation.predictions]
        cost = self.cost(observation)  # updates the ages every period
        stale = any(vid is not None and vid not in ids for vid in self.pairing) or len(self.pairing) != len(cost)
        if self._periods % self.settings.every == 0 or stale:
            self.pairing = tuple(ids[j] if j >= 0 else None for j in assign(cost))
        self._periods += 1
        return self.pairing
