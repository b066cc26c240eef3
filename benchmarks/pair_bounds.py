"""Would bounds over pairs of nodes cut the trees of two UAVs more than the bound of one?

    python benchmarks/pair_bounds.py [--lines 1,8] [--steps 10]

The trees are cut while they grow by ``joint.NodeBound``: a node of one UAV against the
other UAV's whole frontier, free.  A search that grew both trees together could bound a
pair of nodes (one per UAV) instead, each with its exact QoS at the samples so far and the
reachable-set bound at the later ones (``joint.optimistic_frontier``): the exact value of
(7) of those two optimistic leaves bounds every pair of sequences below them ((3) left
out, so it is a bound).  Here every state of ``planner_table.py`` (K = 2) is planned to
find its optimum, then both UAVs' trees are grown whole, level by level, and at each
level before the last the nodes are bounded both ways with the optimum itself as the
floor (no known solution can cut more).  A tree grown in pairs must still grow the
children of every node that is in some surviving pair, so the figure that tells is the
distinct nodes in surviving pairs, against the nodes the bound of one UAV keeps.
Prints per line and level the sums over the states: nodes, nodes kept by the one-UAV
bound, pairs kept by the pair bound, distinct nodes in those pairs, and their ratio to
the one-UAV bound's (its range over the states in brackets).  It stops if either bound cuts the
optimum's own nodes.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from planner_table import line_scenario, table_states, with_samples  # noqa: E402

from cosim.model.uav import control_indices  # noqa: E402
from cosim.planners.mpc import MpcPlanner  # noqa: E402
from cosim.planners.mpc.hypotheses import Targets  # noqa: E402
from cosim.planners.mpc.search.joint import JointSearch, optimistic_frontier, tie_tolerance  # noqa: E402
from cosim.planners.mpc.tree.builder import TreeBuilder  # noqa: E402

#: the most node pairs bounded at one level (a matrix of that many bounds is held)
MAX_PAIRS = 40_000_000


def level_counts(planner: MpcPlanner, terrain, observation) -> list[tuple]:
    """Per level before the last, for one state: (level, nodes, kept by the one-UAV bound,
    pairs kept by the pair bound, distinct nodes in those pairs), nodes counted over both
    UAVs, the optimum of the state as the floor; a level of more than ``MAX_PAIRS`` pairs
    is left out."""
    problem = planner.problem
    result = planner.plan(observation)
    floor = result.objective - tie_tolerance(result.objective)
    optimum = control_indices(planner.controls, result.sequence)  # (K, N) input indices
    targets = Targets.from_observation(observation, problem).with_closest(terrain, problem.constraints)
    builders = [TreeBuilder(observation.uavs[i], planner.controls, problem, terrain, targets.for_uav(i),
                            planner.n_sub) for i in range(2)]
    rows = []
    for level in range(1, problem.planner.N):
        for builder in builders:
            builder.expand()
        frontiers = [optimistic_frontier(b, observation.sample_times) for b in builders]
        search = JointSearch(frontiers, targets, observation.sample_weights, problem, [0, 0])
        n = [len(f.leaf_effort) for f in frontiers]
        if n[0] * n[1] > MAX_PAIRS:
            break
        # the frontier node on the optimum's path, per UAV: both bounds must keep it
        on_path = [int(np.flatnonzero((b.path == optimum[i, :level]).all(axis=1))[0]) for i, b in enumerate(builders)]
        kept = [search.values([None, None], m, np.arange(n[m])) >= floor for m in range(2)]
        if not (kept[0][on_path[0]] and kept[1][on_path[1]]):
            sys.exit(f"level {level}: the one-UAV bound cut the optimum's node (not a bound)")
        one = [int(k.sum()) for k in kept]
        pairs = np.empty((n[0], n[1]), dtype=bool)
        first = np.arange(n[0])
        for j in range(n[1]):
            pairs[:, j] = search.values([None, j], 0, first) >= floor
        if not pairs[on_path[0], on_path[1]]:
            sys.exit(f"level {level}: the optimum's pair of nodes was cut (not a bound)")
        distinct = int(pairs.any(axis=1).sum() + pairs.any(axis=0).sum())
        rows.append((level, sum(n), sum(one), int(pairs.sum()), distinct))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lines", default="1,8")
    ap.add_argument("--steps", type=int, default=10)
    args = ap.parse_args()
    base, terrain, observations = table_states(args.steps)
    print("| line | level | nodes | kept, one-UAV bound | pairs kept, pair bound | nodes in kept pairs | "
          "nodes in kept pairs / kept by one-UAV bound |")
    print("|---|---|---|---|---|---|---|")
    for line in [int(x) for x in args.lines.split(",") if x]:
        sc = line_scenario(base, line)
        planner = MpcPlanner(sc.problem, terrain)
        per_state = [level_counts(planner, terrain, with_samples(obs, sc)) for obs in observations]
        for k in range(min(len(rows) for rows in per_state)):
            a = np.array([rows[k][1:] for rows in per_state], dtype=float)
            share = a[:, 3] / np.maximum(a[:, 1], 1)
            print(f"| {line} | {k + 1} | {a[:, 0].sum():.0f} | {a[:, 1].sum():.0f} | {a[:, 2].sum():.0f} | "
                  f"{a[:, 3].sum():.0f} | {a[:, 3].sum() / max(a[:, 1].sum(), 1):.2f} "
                  f"({share.min():.2f}-{share.max():.2f}) |")


if __name__ == "__main__":
    main()
