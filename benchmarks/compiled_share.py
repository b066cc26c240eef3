"""How much of an exact MPC step runs inside compiled code: the floor of a step without Python.

    python benchmarks/compiled_share.py [--lines 1,8] [--steps 10] [--reps 5]

Every numba dispatcher that the planner's modules (``cosim.planners.mpc.*``,
``cosim.model.*``) hold at module level is wrapped by a timer for the run (outermost
calls only: a kernel calling another is counted once), and the states of
``planner_table.py`` are planned with each Table I line.  Printed per line, for the
pass over the states with the least total time: the time per step, the time inside
compiled calls (including numba's dispatch: unboxing the arguments, which a fully
compiled step would not pay either), its share, the compiled calls per step and the
kernels that take most.  The time inside compiled calls is what a step would still take
if every line of Python around the kernels cost nothing, with the same kernels doing the
same work; a target below it needs cheaper kernels or less work, not less Python.
The timer adds about a microsecond per call (some 55 calls per line 1 step).  Run pinned
to one core (``taskset -c 0``).
"""

from __future__ import annotations

import argparse
import collections
import importlib
import pkgutil
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from numba.core.registry import CPUDispatcher  # noqa: E402
from planner_table import TABLE_I, line_scenario, table_states, with_samples  # noqa: E402

import cosim.model  # noqa: E402
import cosim.planners.mpc  # noqa: E402
from cosim.planners.mpc import MpcPlanner  # noqa: E402


class KernelTimer:
    """Wraps the module-level numba dispatchers of the given packages with one timer."""

    def __init__(self, packages):
        self.seconds: collections.Counter = collections.Counter()
        self.calls: collections.Counter = collections.Counter()
        self._inside = False
        wrapped = {}
        for package in packages:
            for info in pkgutil.walk_packages(package.__path__, f"{package.__name__}."):  # subpackages too
                module = importlib.import_module(info.name)
                for name, f in list(vars(module).items()):
                    if isinstance(f, CPUDispatcher):
                        if id(f) not in wrapped:
                            wrapped[id(f)] = self._timed(f, name)
                        setattr(module, name, wrapped[id(f)])

    def _timed(self, f, name: str):
        def call(*args, **kwargs):
            if self._inside:  # a compiled call made from Python inside another one's timing
                return f(*args, **kwargs)
            self._inside = True
            t = time.perf_counter()
            try:
                return f(*args, **kwargs)
            finally:
                self.seconds[name] += time.perf_counter() - t
                self.calls[name] += 1
                self._inside = False
        return call

    def clear(self) -> None:
        self.seconds.clear()
        self.calls.clear()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lines", default="1,8", help="Table I lines to run")
    parser.add_argument("--steps", type=int, default=10, help="MPC states per line")
    parser.add_argument("--reps", type=int, default=5, help="passes over the states; the least is kept")
    args = parser.parse_args()
    timer = KernelTimer([cosim.planners.mpc, cosim.model])
    base, terrain, observations = table_states(args.steps)
    print("| line | target s/step | step s | inside compiled calls s | share | compiled calls/step | largest |")
    print("|---|---|---|---|---|---|---|")
    for line in (int(x) for x in args.lines.split(",")):
        scenario = line_scenario(base, line)
        planner = MpcPlanner(scenario.problem, terrain)
        states = [with_samples(o, scenario) for o in observations]
        for o in states:  # compiled code loaded, not timed
            planner.plan(o)
        best = None
        for _ in range(args.reps):
            timer.clear()
            t = time.perf_counter()
            for o in states:
                planner.plan(o)
            total = (time.perf_counter() - t) / len(states)
            if best is None or total < best[0]:
                best = (total, dict(timer.seconds), dict(timer.calls))
        total, seconds, calls = best
        inside = sum(seconds.values()) / len(states)
        top = sorted(seconds.items(), key=lambda kv: -kv[1])[:4]
        largest = ", ".join(f"{k} {1000 * v / len(states):.2f} ms" for k, v in top)
        print(f"| {line} | {TABLE_I[line][4] / 10:.5f} | {total:.5f} | {inside:.5f} | {100 * inside / total:.0f} % "
              f"| {sum(calls.values()) / len(states):.0f} | {largest} |")


if __name__ == "__main__":
    main()
