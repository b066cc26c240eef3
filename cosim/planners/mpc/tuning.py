"""The MPC's search settings: one frozen object, passed to the planner, documented here once.

None of these changes what the exact mode returns (the optimum of the quantised problem,
ties broken the same way): they decide how much work the search does to prove it, and how
much memory it holds at once.  The bounded mode's settings (``exact_*``, ``beam_*``,
``rounds``) decide which plan it finds within ``planner.budget``; the committed scenarios'
traces were recorded with the defaults.  The measurements behind each default are in
``docs/dev/exact-planner-log.md``.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class MpcTuning:
    """Search settings of ``MpcPlanner`` (exact mode) and ``BoundedPlanner`` (bounded mode).

    Exact mode, the known solution and the cuts:

    - ``deepen_from``: the least horizon N at which the trees are cut against the N - 1
      step solution (below it the shorter plan costs more than it saves; at least 2).
    - ``continue_full``: where the N - 1 step trees were grown in full, this horizon's trees
      continue their frontiers (cut by the node bound) instead of growing them again.
    - ``extend_up_to``: the N - 1 solution is followed by the best joint last inputs (an exact
      search over their b^K combinations) where b^K is at most this; above it (continued
      trees only) by hovering, and the raise before the last level sets the floor.
    - ``beam_from``: from this N on, the known solution is also sought by the bounded mode's
      best response over beams with ``seed_beam_pairs`` (node, hypothesis) pairs per round,
      and the better of the two is kept.
    - ``raise_levels``, ``raise_one_up_to``: the known solution is raised to the best one that
      hovers from there on before each of the last ``raise_levels`` levels (one level while
      N is at most ``raise_one_up_to``), its joint search stopped after ``raise_budget``
      nodes (a floor needs a feasible value, not a proved one).
    - ``raise_between_from``: on the last level, before each UAV after the first grows a
      level of at least this many children, the floor is raised to the best responses over
      the last levels grown so far and the others hovering last.
    - ``prune_from``: a frontier of fewer nodes is not cut against the others after a level.
    - ``turn_margin``: the last level leaves out leaves that turn while hovering at the end
      when the optimum's tie tolerance times this is below the least extra cost of such a turn.
    - ``start_rounds``: best-response rounds of the joint search's incumbent when it starts
      from hovering (one round when it starts from a known solution).

    Exact mode, memory:

    - ``children_per_chunk``: children evaluated at once when a level grows.
    - ``tiered_from``: a last level of at least this many children holds each leaf's QoS at
      its own piece's samples only, the earlier ones through its parent.
    - ``standing_once_from``: from this many frontier nodes the hovering QoS is computed once
      per distinct end state.
    - ``chunked_from``: a last level of more children is grown and searched in parts of its
      frontier, best part first.

    Joint search:

    - ``share_siblings``: from a group's second leaf on, the next UAV's nodes are bounded
      once for the whole group at its aggregate.
    - ``pair_search_from``: the two-UAV search is used when at least this share of a UAV's
      sequences have a bound above the floor.

    Bounded mode:

    - ``exact_leaves``, ``exact_uavs``: the exact planner is tried (capped at the budget)
      when one UAV's unpruned tree has at most ``exact_leaves`` sequences and the team at most
      ``exact_uavs`` UAVs (0 leaves: never); with three or more UAVs its joint search gets
      1/``exact_share`` of the budget.
    - ``rounds``: best-response rounds at most (each: every UAV once).
    - ``beam_pairs``, ``beam_range``: the automatic beam (``planner.beam = 0``) keeps about
      ``beam_pairs`` / (K N b H) sequences per level, within ``beam_range``.
    - ``beam_separation``: each level of a UAV's beam keeps only nodes whose newest piece
      keeps (3) against the other UAVs' current sequences (False: (3) is checked at the
      leaves only, the paper's MPC's setting; the team planner's is True,
      ``team.planner.TEAM_TUNING``).
    """

    deepen_from: int = 3
    continue_full: bool = True
    extend_up_to: int = 3000
    beam_from: int = 6
    seed_beam_pairs: int = 100_000
    raise_levels: int = 2
    raise_one_up_to: int = 4
    raise_budget: int = 10_000
    raise_between_from: int = 5000
    prune_from: int = 100
    turn_margin: float = 1e3
    start_rounds: int = 4
    children_per_chunk: int = 200_000
    tiered_from: int = 500_000
    standing_once_from: int = 1000
    chunked_from: int = 2_000_000
    share_siblings: bool = True
    pair_search_from: float = 0.5
    exact_leaves: int = 20_000
    exact_uavs: int = 3
    exact_share: int = 8
    rounds: int = 4
    beam_pairs: int = 400_000
    beam_range: tuple[int, int] = (16, 256)
    beam_separation: bool = False

    def __post_init__(self) -> None:
        for name in ("extend_up_to", "beam_from", "seed_beam_pairs", "raise_levels", "raise_one_up_to",
                     "raise_budget", "raise_between_from", "prune_from", "start_rounds", "standing_once_from",
                     "tiered_from", "exact_leaves", "exact_uavs", "rounds"):
            if getattr(self, name) < 0:
                raise ValueError(f"MpcTuning.{name} must be >= 0, got {getattr(self, name)}")
        for name in ("deepen_from", "children_per_chunk", "chunked_from", "exact_share",
                     "beam_pairs"):
            if getattr(self, name) < 1:
                raise ValueError(f"MpcTuning.{name} must be >= 1, got {getattr(self, name)}")
        if not 0 < self.beam_range[0] <= self.beam_range[1]:
            raise ValueError(f"MpcTuning.beam_range must be (lo, hi) with 0 < lo <= hi, got {self.beam_range}")


#: the defaults (frozen: shared safely)
DEFAULT_TUNING = MpcTuning()
