"""The surveillance objective (7) and its hypothesis aggregation, as pure functions on arrays.

QoS of vehicle j from UAV i at a sample: Lc_ij = 1 / d_ij if seen, else -c.
For each route hypothesis r of vehicle j (evaluated like a vehicle):
    V_jr = sum_s w_s max_i Lc_ijr(s)            (the integral of Lc_j)
    B_jr = sum_s w_s sum_i Lc_ijr(s)            (the integral of sum_i Lc_ij)
combined per vehicle by ``aggregation``: "worst" (min over its hypotheses, each term
separately) or "mean" (weighted by the hypothesis weights).  Then
    objective = min_j V_j + beta sum_j B_j - gamma * effort,
effort = sum_i integral (|v_i| + |omega_i| + |u_i|) dt.  Integrals are sums over
sample times with weights w_s (the paper's rule: one sample at the end of each of
the N steps, weight h).

Beyond the paper, an optional terminal term (``terminal`` = kappa > 0; 0, the paper's
objective, by default) values the plan's end state, so that a UAV is drawn toward
vehicles it cannot reach within the horizon:
    objective - kappa * c / (Delta1 L) * sum_j sum_r w_jr e_jr,
e_jr = max(0, horizontal distance from the vehicle's owner UAV at the end of the
horizon to hypothesis r's end point - that UAV's camera footprint radius there) [m],
w_jr its hypothesis weights normalised per vehicle, the owner being the UAV
horizontally nearest to the vehicle at the plan time (the Voronoi cells of the
tracking benchmark).  e / Delta1 is the least time [s] the owner needs to bring the
vehicle into its footprint, during which the vehicle's QoS is -c: with kappa = 1 the
term estimates the coverage term's loss after the horizon, averaged over the L
vehicles.  It is additive over UAVs and every planner bound includes it
(``terminal_cost``), so the exact mode stays exact for the extended objective.

Beyond the paper too, an optional age-of-information term (``age`` = eta >= 0 [1/s]; 0, the
paper's objective, by default) values seeing a vehicle by how long it went unseen before:
    objective + eta * c * sum_j a_j A_j,
a_j [s] the vehicle's age at the plan time (the time since it was last under some UAV's
footprint, ``planners.ages``), A_j [s] the time over the horizon at which some UAV sees
it (sum_s w_s [max_i Lc_ij(s) > 0] per hypothesis, combined by ``aggregation`` as V_j is).
With eta = 1/a a second of view of a vehicle unseen for a seconds is worth c, what a second
of it unseen costs the coverage term; with many vehicles and few UAVs it tells the plan
which of the vehicles within reach is the stale one.  It is not additive over UAVs (the
max), like V_j, and only the MPC's bounded mode (and the team planner) evaluates it: the
exact mode's compiled bounds do not have it.  The realised objective of a run (metrics)
stays (7).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

AGGREGATIONS = ("worst", "mean")


@dataclass(frozen=True)
class ObjectiveWeights:
    """Weights of objective (7): beta (pairwise QoS sum), gamma (energy), c (QoS of unseen = -c),
    how a vehicle's route hypotheses are combined ("worst" or "mean"), the terminal
    term's weight kappa and the age-of-information weight eta [1/s] (0: the paper's
    objective; module docstring)."""

    beta: float
    gamma: float
    c: float
    aggregation: str = "worst"
    terminal: float = 0.0
    age: float = 0.0


@dataclass(frozen=True)
class ObjectiveTerms:
    """Value of (7) and its terms: coverage = min_j V_j, pairwise = beta sum_j B_j, energy = gamma effort."""

    coverage: float
    pairwise: float
    energy: float

    @property
    def total(self) -> float:
        return self.coverage + self.pairwise - self.energy


def qos(seen: np.ndarray, distance: np.ndarray, c: float) -> np.ndarray:
    """Lc = 1/d where seen, -c elsewhere (elementwise)."""
    with np.errstate(divide="ignore"):
        return np.where(seen, 1.0 / np.maximum(distance, 1e-9), -c)


def aggregate_hypotheses(V: np.ndarray, B: np.ndarray, weights: np.ndarray, aggregation: str):
    """Per-vehicle V_j, B_j from per-hypothesis V_jr, B_jr (arrays (..., L, R)).

    ``weights`` (L, R): hypothesis weights; entries <= 0 mark padding (vehicles have
    different numbers of hypotheses) or hypotheses ruled out, and are ignored.
    """
    valid = weights > 0
    if aggregation == "worst":
        big = np.finfo(float).max
        return np.where(valid, V, big).min(axis=-1), np.where(valid, B, big).min(axis=-1)
    if aggregation == "mean":
        w = np.where(valid, weights, 0.0)
        w = w / np.maximum(w.sum(axis=-1, keepdims=True), 1e-300)
        return (np.where(valid, V, 0.0) * w).sum(axis=-1), (np.where(valid, B, 0.0) * w).sum(axis=-1)
    raise ValueError(f"unknown aggregation {aggregation!r}")


def aggregate_flat(V: np.ndarray, B: np.ndarray, starts: np.ndarray, weights: np.ndarray, aggregation: str):
    """``aggregate_hypotheses`` on a flat layout: V, B (..., H) over all hypotheses of all
    vehicles, each vehicle's hypotheses contiguous from ``starts[j]``; ``weights`` (H,)
    (<= 0: ignored).  Returns V_j, B_j (..., L).  No padding, so less work when the
    vehicles have unequal numbers of hypotheses."""
    if len(starts) == 0:
        shape = V.shape[:-1] + (0,)
        return np.zeros(shape), np.zeros(shape)
    valid = weights > 0
    if aggregation == "worst":
        big = np.finfo(float).max
        return (np.minimum.reduceat(np.where(valid, V, big), starts, axis=-1),
                np.minimum.reduceat(np.where(valid, B, big), starts, axis=-1))
    if aggregation == "mean":
        w = np.where(valid, weights, 0.0)
        total = np.maximum(np.add.reduceat(w, starts), 1e-300)
        return (np.add.reduceat(V * w, starts, axis=-1) / total, np.add.reduceat(B * w, starts, axis=-1) / total)
    raise ValueError(f"unknown aggregation {aggregation!r}")


def combine(Vj: np.ndarray, Bj: np.ndarray, effort, beta: float, gamma: float) -> ObjectiveTerms:
    """Objective (7) from per-vehicle terms (..., L) and the integrated effort (...)."""
    coverage = Vj.min(axis=-1) if Vj.shape[-1] else np.zeros(Vj.shape[:-1])
    return ObjectiveTerms(coverage, beta * Bj.sum(axis=-1), gamma * np.asarray(effort, dtype=float))


def age_term(qos: np.ndarray, w: np.ndarray, starts: np.ndarray, weights: np.ndarray, aggregation: str,
             age_value: np.ndarray) -> np.ndarray:
    """The age-of-information term (module docstring), sum_j A_j age_value_j (...,): A_j the
    time vehicle j is seen, from each hypothesis' best QoS over the UAVs ``qos`` (..., S, H)
    (seen where > 0) and the sample weights ``w`` (S,) [s], its hypotheses combined as V_j is
    (``aggregate_flat``); ``age_value`` (L,) [objective units per s seen]: eta c a_j."""
    A = np.einsum("...sh,s->...h", (qos > 0.0).astype(float), w)
    return aggregate_flat(A, A, starts, weights, aggregation)[0] @ age_value
