"""How small the exact planner's trees get when the known solution is the optimum itself.

    python benchmarks/perfect_floor.py [--lines 1,8] [--steps 10]

The trees are cut against a known solution (``MpcPlanner._known_solution``): the better it
is, the fewer nodes survive. Here every state of ``planner_table.py`` is planned twice: as
the planner runs, and with the known solution replaced by the optimum that the first plan
found (so the floor is the optimum from the first level on: no known solution can cut more
with these bounds; the planner's own is still computed, and timed, first). Prints per
Table I line the medians over the states of the children the tree kernel
(``grow.grow_level``) was given (frontier nodes x inputs, every horizon of the step), the
kernel's time and the step's, each way. The two plans of a state must be equal. If even
the optimum leaves the kernel above a line's target (paper / 10 per step), no better known
solution reaches it: the bounds or the trees must change.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from planner_table import TABLE_I, line_scenario, table_states, with_samples  # noqa: E402

import cosim.planners.mpc.exact as planner_module  # noqa: E402
import cosim.planners.mpc.tree.builder as tree_module  # noqa: E402
from cosim.model.uav import control_indices  # noqa: E402
from cosim.planners.mpc import MpcPlanner  # noqa: E402


class Instrumented:
    """The tree kernel timed and its children counted; the known solution replaceable."""

    def __init__(self) -> None:
        self.kernel, self.children, self.known = 0.0, 0, None
        kernel, grow = tree_module.grow_level, planner_module.MpcPlanner._grow_against

        def timed(*args):
            t = time.perf_counter()
            out = kernel(*args)
            self.kernel += time.perf_counter() - t
            self.children += args[4].shape[0] * args[6].shape[0]  # parents x inputs
            return out

        def against(planner, state, targets, observation, paths, value):
            if self.known is not None and planner.problem.planner.N == self.known[2]:
                paths, value = list(self.known[0]), self.known[1]
            return grow(planner, state, targets, observation, paths, value)

        tree_module.grow_level = timed
        planner_module.MpcPlanner._grow_against = against

    def plan(self, planner, observation, known=None):
        self.kernel, self.children, self.known = 0.0, 0, known
        t = time.perf_counter()
        result = planner.plan(observation)
        return result, self.children, self.kernel, time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lines", default="1,8")
    ap.add_argument("--steps", type=int, default=10)
    args = ap.parse_args()
    base, terrain, observations = table_states(args.steps)
    probe = Instrumented()
    print("| line | target s/step | children, as run | children, optimum known | kernel s, as run | "
          "kernel s, optimum known | step s, as run | step s, optimum known |")
    print("|---|---|---|---|---|---|---|---|")
    for line in [int(x) for x in args.lines.split(",") if x]:
        sc = line_scenario(base, line)
        planner = MpcPlanner(sc.problem, terrain)
        probe.plan(planner, with_samples(observations[0], sc))  # compile outside the timing
        rows = []
        for obs in observations:
            obs = with_samples(obs, sc)
            run, n_run, k_run, t_run = probe.plan(planner, obs)
            optimum = (control_indices(planner.controls, run.sequence), run.objective - 1e-9, sc.planner.N)
            best, n_best, k_best, t_best = probe.plan(planner, obs, optimum)
            for f in ("v", "omega", "u"):
                if not np.array_equal(getattr(run.sequence, f), getattr(best.sequence, f)):
                    sys.exit(f"line {line}: the plan with the optimum known differs")
            rows.append((n_run, n_best, k_run, k_best, t_run, t_best))
        med = np.median(np.array(rows, dtype=float), axis=0)
        target = TABLE_I[line][4] / 10
        print(f"| {line} | {target:.5f} | {med[0]:.0f} | {med[1]:.0f} | {med[2]:.5f} | {med[3]:.5f} | "
              f"{med[4]:.5f} | {med[5]:.5f} |")


if __name__ == "__main__":
    main()
