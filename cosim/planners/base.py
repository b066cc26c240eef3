"""What every planner shares: its problem, its input, its result, its protocol.

A planner is built from a ``PlanningProblem`` (exactly what planners read: input
limits, constraints (2)-(4), the camera cone, the objective's weights and the
planner settings) and a ``Terrain``.  Each period it sees an ``Observation`` (time,
UAV team state, what is known of the vehicles) and returns a ``PlanResult`` whose
``first`` input the loop applies for one period h (MPC2).  Planners never import
SUMO or Rerun.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Protocol

import numpy as np

from ..model.objective import ObjectiveWeights
from ..model.uav import Control, FlightConstraints, QuantisationLevels, UavLimits, UavState
from ..traffic.predict import VehiclePrediction


@dataclass(frozen=True)
class PlannerSettings:
    """Planner choice and the OS/MPC parameters: period h [s], horizon steps N, levels (8).

    ``mode`` of the MPC: ``"exact"`` (the optimum of the quantised problem, as an
    exhaustive search finds it) or ``"bounded"`` (``mpc.bounded``: the best plan found
    within ``budget`` nodes per period, best response over beams of ``best_response``
    sequences per level (0: sized to the problem), with a certified bound and gap; ``deadline`` > 0 also stops
    it after that many seconds of wall time, which is not reproducible).
    ``max_expanded`` (exact mode; 0: no limit) caps the exact search's joint nodes;
    when it binds, the best sequence found is used and its optimality gap (the
    largest bound left unexplored minus its value) is reported.  ``max_sequences``
    (exact mode; 0: no limit): the most sequences b^N one UAV's tree may have (checked
    when the scenario is loaded); ``max_memory`` [GB]: the most one UAV's search tree
    may hold (``SearchTooLarge`` when a level would need more, never the OS's kill).
    """

    name: str
    h: float
    N: int
    levels: QuantisationLevels
    samples_per_step: int = 1
    max_expanded: int = 0
    mode: str = "bounded"
    budget: int = 2_000_000
    beam: int = 0
    deadline: float = 0.0
    max_sequences: int = 5_000_000
    max_memory: float = 4.0

    @property
    def horizon(self) -> float:
        """T = N h [s]."""
        return self.N * self.h

    def sample_times(self):
        """Objective sample times [s] after the plan time and their weights [s].

        ``samples_per_step`` equally spaced samples in each of the N steps, each at the
        end of its sub-interval, each weighing h / samples_per_step (the paper: one
        sample at the end of each step, weight h).
        """
        k = np.arange(1, self.N * self.samples_per_step + 1)
        step = self.h / self.samples_per_step
        return k * step, np.full(len(k), step)


#: ``TeamSettings.pull_path``'s values
PULL_PATHS = ("around", "straight")
#: ``TeamSettings.reach_model``'s values
REACH_MODELS = ("distance", "turn")


@dataclass(frozen=True)
class TeamSettings:
    """The team layer's settings (``[team]`` in a scenario; ``team.assignment`` has the cost).

    ``age_weight`` [s of flight per s of age]: 1 counts a second a vehicle has waited as
    much as a second of flight toward it; ``keep_bonus`` [s]: the cost taken off the
    current pairing (2, chosen on the held-out scenarios over 5 and 15,
    ``sweeps/team_calibration_keep.toml``); ``every``: the layer decides every this many
    planner periods, holding the pairing between (a vehicle no longer known is replaced at
    once; 5, chosen on the held-out scenarios over 1 and 3 with the keep bonus at 2,
    ``sweeps/team_calibration_every.toml``).
    The team planner's fast layer (``team.planner.TeamPlanner``, whose docstring has the
    objective): ``pull`` [dimensionless], the weight of its pull toward the assigned
    vehicle, (c + gamma Delta1) / Delta1 per metre beyond the footprint, times ``pull``;
    ``climb`` [dimensionless], the weight of its pull up to Zmax, where the footprint is
    widest, (c + gamma Delta3) / Delta3 per metre below Zmax at the end of the horizon, times
    ``climb``; ``age``
    eta [1/s], its age-of-information weight (``objective.age``'s term, ``model.objective``;
    the team planner reads this one, as its pull replaces the terminal term).  The three
    defaults were chosen on held-out scenarios (``sweeps/team_calibration.toml``,
    docs/studies.md): pull 1 (each second before the assigned vehicle can be seen costs c
    and the effort of the second of flight that saves it), climb 1 (each second of climb
    missing likewise), age 1/20 [1/s] (a second of view of a vehicle unseen for 20 s is worth
    c).  ``lookahead`` [s]: how far ahead the team layer
    follows each vehicle's route hypotheses for its reach times (sampled every h; 0: only
    over the horizon's samples, after which a vehicle is taken to stay where its mean path
    ends); ``terminal`` kappa [dimensionless]: the team planner's terminal term beside its
    pull, toward the vehicles each UAV is the nearest UAV to (0: none); ``deadline`` D [s]: a
    revisit interval the layer should keep (0: none); ``overdue_weight`` [s of flight per s]:
    what each second a vehicle's age will be past D when it can first be reached counts,
    beyond the age weight.  The lookahead, the terminal term and the deadline were checked on
    the held-out scenarios and are off by default (docs/studies.md).  ``pull_path``: how the
    pull measures the way to the vehicle, ``"around"`` what the UAVs cannot overfly (the
    terrain above Zmax - s_m; ``team.detours``) or ``"straight"`` through it.
    ``reach_model``: the team layer's reach times from the distance alone (``"distance"``, the
    heading ignored) or counting the turn toward the vehicle as the pull does (``"turn"``:
    worse on the held-out scenarios, docs/studies.md, so not the default).
    """

    age_weight: float = 1.0
    keep_bonus: float = 2.0
    every: int = 5
    pull: float = 1.0
    climb: float = 1.0
    age: float = 0.05
    lookahead: float = 0.0
    terminal: float = 0.0
    deadline: float = 0.0
    overdue_weight: float = 10.0
    pull_path: str = "around"
    reach_model: str = "distance"

    def lookahead_times(self, h: float) -> np.ndarray:
        """(M,) [s]: the team layer's lookahead samples, every ``h`` [s] up to ``lookahead``."""
        return h * np.arange(1, math.ceil(round(self.lookahead / h, 9)) + 1)


@dataclass(frozen=True)
class PlanningProblem:
    """Exactly what a planner reads of a scenario (paper symbols in brackets).

    ``limits`` (Δ1 [m/s], Δ2 [rad/s], Δ3 [m/s]), ``constraints`` (Zmin, Zmax [m],
    δs [m], s_m [m], the continuous checks' tolerance [m]), ``cone_angle`` α [rad],
    ``objective`` (β, γ, c, aggregation of route hypotheses) and ``planner`` (name,
    h [s], N, levels (8), samples per step, node budget).  ``line_of_sight``: whether the
    planner's model of visibility includes the terrain's line of sight (False: the cone
    only, the ablation planner ``mpc-nolos``; the simulation always judges the true one).
    ``team``: the team layer's settings (the ``assign`` and ``team`` planners).
    """

    limits: UavLimits
    constraints: FlightConstraints
    cone_angle: float
    objective: ObjectiveWeights
    planner: PlannerSettings
    line_of_sight: bool = True
    team: TeamSettings = TeamSettings()

    def with_horizon(self, N: int) -> "PlanningProblem":
        """The same problem over N steps."""
        return replace(self, planner=replace(self.planner, N=N))


@dataclass(frozen=True, eq=False)
class Observation:
    """Input of a planner at ``time`` [s]: the UAV team state and the known vehicles' predictions.

    ``sample_times`` (S,) [s after ``time``] and ``sample_weights`` (S,) [s] are the
    objective's samples; each prediction's ``positions`` has S + 1 samples, index 0
    being the estimated position now.  ``lookahead`` (empty unless the planner asks for it:
    the team planner with ``TeamSettings.lookahead`` > 0) has the same vehicles' hypotheses, in the
    same order, at ``lookahead_times`` (M,) [s after ``time``], beyond the horizon.
    """

    time: float
    uavs: UavState
    predictions: tuple[VehiclePrediction, ...]
    sample_times: np.ndarray
    sample_weights: np.ndarray
    lookahead: tuple[VehiclePrediction, ...] = ()
    lookahead_times: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def vehicle_positions(self) -> np.ndarray:
        """(L, 3) estimated current positions [m] (weighted mean over hypotheses)."""
        if not self.predictions:
            return np.zeros((0, 3))
        return np.array([(p.weights[:, None] * p.positions[:, 0]).sum(axis=0) for p in self.predictions])


@dataclass(frozen=True)
class SearchCounters:
    """Work done by one plan: nodes expanded, branches pruned per constraint (2), (3), (4)
    and by the objective bound, wall time [s]."""

    expanded: int = 0
    pruned_altitude: int = 0
    pruned_separation: int = 0
    pruned_terrain: int = 0
    pruned_bound: int = 0
    wall_time: float = 0.0


@dataclass(frozen=True, eq=False)
class PlanResult:
    """A plan: the input sequence per UAV (K, N), the predicted states (K, N+1), value.

    ``objective`` and ``terms`` (min-coverage term, beta-weighted sum term, gamma-weighted
    energy) are NaN for planners that do not evaluate objective (7).  ``gap`` bounds how
    far ``objective`` may be below the optimum (0: exact), so ``bound`` = objective + gap
    is a certified upper bound of (7) over the period.  ``stop`` says why the search
    ended: ``"optimal"`` (searched to the end), ``"budget"`` (the node budget ran out;
    the gap is then the largest bound left unexplored minus the value found) or
    ``"heuristic"`` (a planner that does not optimise (7)).  ``fallback``: the search was
    cut before it could improve on a feasible fallback (hovering or the shifted previous
    plan), which is returned.  ``terminal``: the terminal term's cost (beyond the paper;
    0 without it), which ``objective`` includes: objective = coverage + pairwise - energy
    - terminal where the terms are evaluated.  ``assignment``: the vehicle id each UAV is
    sent to by a planner with a team layer (None: none), () for the others; ``waypoints``:
    per UAV the point (x, y) [m] its way to that vehicle goes by, where the straight way is
    blocked (the team planner's ``team.detours``; None: straight), () for the others.
    """

    sequence: Control
    predicted: UavState
    objective: float = float("nan")
    terms: tuple[float, float, float] = (float("nan"), float("nan"), float("nan"))
    counters: SearchCounters = field(default_factory=SearchCounters)
    gap: float = 0.0
    stop: str = "optimal"
    fallback: bool = False
    terminal: float = 0.0
    assignment: tuple = ()
    waypoints: tuple = ()

    @property
    def bound(self) -> float:
        """Certified upper bound of (7) over this period (NaN where (7) is not evaluated)."""
        return self.objective + self.gap

    @property
    def first(self) -> Control:
        """The input applied now (MPC2), one per UAV."""
        return self.sequence[:, 0]


class Planner(Protocol):
    name: str

    def plan(self, observation: Observation) -> PlanResult: ...


class PlannerError(RuntimeError):
    """A planner was handed a state that breaks a constraint (a bug upstream)."""


class SearchTooLarge(PlannerError):
    """A search would need more memory than ``PlannerSettings.max_memory`` allows."""

