"""The bounded mode of the MPC: the best plan found within a work budget, a certified bound, the gap.

Per planner period, in this order, each step within ``planner.budget`` nodes (and,
optionally, before ``planner.deadline`` seconds of wall time):

1. *Exact, when it is small.*  If one UAV's unpruned tree has at most
   ``MpcTuning.exact_leaves`` sequences (b^N; b = |set (8)|) and the team at most ``MpcTuning.exact_uavs``
   UAVs, the exact planner runs with its joint search (its candidates and its checks of
   (3)) capped at the budget (two UAVs) or 1/``MpcTuning.exact_share`` of it (three).  When it
   finishes, its plan is the optimum
   (``stop = "optimal"``, gap 0) and nothing else runs: for the committed scenarios
   the bounded mode then flies exactly what the exact mode flies.
2. *Best response over beams* (``best_response.BestResponse``).  Otherwise (or when the cap bound), the UAVs improve
   their sequences one at a time given the others' current sequences, in rounds until
   no UAV improves: each UAV's tree is grown level by level keeping the ``planner.beam``
   nodes with the best upper bound of (7) over their completions (the other UAVs
   fixed; the node's exact QoS so far, at later samples the best QoS from anywhere it
   can reach by then, its effort so far: measured far better than ranking by the
   samples so far alone, which missed turns that pay off later), plus the hovering
   sequence and the previous period's plan shifted by one step and
   extended by hovering (warm start); its best leaf that keeps (3) against every
   other UAV's current sequence is taken when it beats the current value.  The start
   is the better of all hovering and the shifted previous plan, so every plan
   returned keeps (2), (3) and (4) exactly as the exact planner checks them.
3. *The bound.*  An upper bound of (7) over all feasible sequences: each UAV's QoS
   at each sample replaced by the best QoS from anywhere it can reach by then
   (``reachable.reachable_qos_bound``), efforts by 0 (each term of (7) is non-decreasing
   in every QoS value); the exact search's own bound when it ran and is tighter.
   ``gap`` = bound - value: certified, and loose where the horizon is long.

``stop``: ``"optimal"`` (proven: gap within the tie tolerance), ``"deadline"`` (the
wall-clock deadline cut the search; then not reproducible), else ``"budget"``.
``fallback`` marks a plan that is only the start of best response (hovering or the
shifted previous plan) because the budget or the deadline ran out before every UAV
had its turn: feasible, never better than what was flown before.
A work budget alone keeps the same scenario and seed giving the same trace.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from ...model.objective import age_term, aggregate_flat, combine
from ...model.terrain import Terrain
from ...model.uav import UavState, control_indices, state_violations, step
from ..ages import AgeTracker
from ..base import Observation, PlannerError, PlanningProblem, PlanResult, SearchCounters
from .best_response import BestResponse, Work, add_counters
from .bounds.reachable import reachable_qos_bound
from .bounds.terminal import climb_cost, terminal_cost
from .exact import MpcPlanner
from .hypotheses import Targets
from .search.joint import tie_tolerance
from .tuning import DEFAULT_TUNING, MpcTuning


class BoundedPlanner(BestResponse):
    """OS + MPC with a work budget (and optionally a deadline) per period; see the module docstring."""

    name = "mpc"

    def __init__(self, problem: PlanningProblem, terrain: Terrain, tuning: MpcTuning = DEFAULT_TUNING) -> None:
        """``tuning``: the search's settings (``MpcTuning``; ``exact_leaves = 0`` tests best
        response alone)."""
        super().__init__(problem, terrain, tuning=tuning)
        # the exact stage's bounds do not have the age-of-information term (model.objective)
        self.exact_possible = self.b ** problem.planner.N <= tuning.exact_leaves and problem.objective.age == 0
        self._exact: dict[int, MpcPlanner] = {}  # the capped exact planner, by its share of the budget
        # read only with the age-of-information term; the line of sight as the planner models it
        self.ages = AgeTracker(problem.cone_angle, terrain if problem.line_of_sight else None)

    # ------------------------------------------------------------------ the period
    def plan(self, observation: Observation) -> PlanResult:
        started = time.perf_counter()
        ps = self.problem.planner
        deadline = started + ps.deadline if ps.deadline > 0 else np.inf
        state = observation.uavs
        broken = state_violations(state, self.terrain, self.problem.constraints)
        if broken:
            raise PlannerError(f"t={observation.time:.2f} s: current state infeasible: {broken[0]}")
        targets = self.targets_of(observation)
        bound = self.root_bound(observation, targets)
        exact = None
        if self.exact_possible and len(state.x) <= self.tuning.exact_uavs:
            exact = self._exact_planner(len(state.x)).plan(observation)
            bound = min(bound, exact.bound)
            if exact.stop == "optimal":
                return self._finish(exact, exact.objective, bound, "optimal", started)
        work = Work(ps.budget - (exact.counters.expanded if exact is not None else 0), deadline)
        sequence, value, counters, fallback = self.best_response(observation, targets, work)
        stop = "deadline" if work.late else "budget"
        if exact is not None and exact.objective >= value:  # the exact search's incumbent is no worse
            result = dataclasses.replace(exact, counters=add_counters(counters, exact.counters))
            value = exact.objective
        else:
            result = self._result(state, sequence, value, add_counters(counters, exact.counters) if exact else counters)
            result = dataclasses.replace(result, fallback=fallback)
        if value >= bound - tie_tolerance(bound):
            stop = "optimal"
        return self._finish(result, value, bound, stop, started)

    def targets_of(self, observation: Observation) -> Targets:
        """The vehicles as this period's search sees them: their hypotheses, the terminal term's
        owners (``Targets.from_observation``), the age-of-information term's values
        (``with_ages``) and the least distance to them (``with_closest``)."""
        targets = Targets.from_observation(observation, self.problem)
        if self.problem.objective.age > 0:
            targets = self.with_ages(targets, self.ages.update(observation, observation.vehicle_positions()))
        return targets.with_closest(self.terrain, self.problem.constraints)

    def with_ages(self, targets: Targets, ages: np.ndarray) -> Targets:
        """``targets`` with the age-of-information term's value eta c a_j of each second
        vehicle j is seen, from the vehicles' ages ``ages`` (L,) [s] (unchanged when eta = 0)."""
        obj = self.problem.objective
        if obj.age == 0:
            return targets
        return dataclasses.replace(targets, age_value=obj.age * obj.c * np.asarray(ages, dtype=float))

    def _exact_planner(self, K: int) -> MpcPlanner:
        """The exact planner with its joint search capped (module docstring, 1; ``MpcTuning.exact_share``)."""
        share = 1 if K <= 2 else self.tuning.exact_share
        if share not in self._exact:
            ps = self.problem.planner
            capped = dataclasses.replace(self.problem, planner=dataclasses.replace(ps, max_expanded=ps.budget // share))
            self._exact[share] = MpcPlanner(capped, self.terrain, self.tuning)
        return self._exact[share]

    def _finish(self, result: PlanResult, value: float, bound: float, stop: str, started: float) -> PlanResult:
        self.previous = control_indices(self.controls, result.sequence)
        counters = dataclasses.replace(result.counters, wall_time=time.perf_counter() - started)
        gap = 0.0 if stop == "optimal" else max(0.0, bound - value)
        return dataclasses.replace(result, objective=value, gap=gap, stop=stop, counters=counters)

    # ------------------------------------------------------------------ the bound
    def root_bound(self, observation: Observation, targets: Targets) -> float:
        """Upper bound of (7) over every feasible joint sequence (module docstring, 3)."""
        lim, c, obj = self.problem.limits, self.problem.constraints, self.problem.objective
        if targets.count == 0:
            return 0.0
        q = reachable_qos_bound(observation.uavs, observation.sample_times, targets.positions, lim.v_max,
                                lim.omega_max, lim.u_max, c.z_min, c.z_max, self.problem.cone_angle, obj.c,
                                targets.closest)
        w = observation.sample_weights
        best = q.max(axis=0)
        V = np.einsum("sh,s->h", best, w)
        B = np.einsum("ksh,s->h", q, w)
        Vj, Bj = aggregate_flat(V, B, targets.starts, targets.weights, obj.aggregation)
        aged = 0.0
        if targets.age_value is not None:  # seen wherever the bound's QoS is: an upper bound too
            aged = float(age_term(best, w, targets.starts, targets.weights, obj.aggregation, targets.age_value))
        terminal = 0.0
        if targets.owned is not None:  # its lower bound from anywhere the UAVs can reach by the end
            s = observation.uavs
            tau, tan_half = self.problem.planner.horizon, float(np.tan(self.problem.cone_angle / 2))
            terminal = sum(float(terminal_cost(s.x[i:i + 1], s.y[i:i + 1], s.z[i:i + 1], tau,
                                               targets.for_uav(i).pull_points(), targets.owned[i],
                                               lim.v_max, lim.u_max, c.z_max, tan_half)[0]) for i in range(len(s.x)))
        if targets.climb != 0.0:  # its lower bound likewise: each UAV climbing all the way
            terminal += float(climb_cost(observation.uavs.z, self.problem.planner.horizon, targets.climb, lim.u_max,
                                         c.z_max).sum())
        return float(combine(Vj, Bj, 0.0, obj.beta, obj.gamma).total) + aged - terminal

    def _result(self, state: UavState, sequence: np.ndarray, value: float, counters: SearchCounters) -> PlanResult:
        seq = self.controls[sequence]
        xs = [state]
        for k in range(sequence.shape[1]):
            xs.append(step(xs[-1], seq[:, k], self.problem.planner.h))
        predicted = UavState(*(np.stack([getattr(s, f) for s in xs], axis=1) for f in ("x", "y", "z", "heading")))
        return PlanResult(seq, predicted, objective=value, counters=counters)
