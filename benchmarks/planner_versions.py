"""Two versions of the exact MPC planner on planner_table.py's states, in one process.

    python benchmarks/planner_versions.py REV [--lines 1,2,3] [--extra] [--reps 3]

REV, a git revision of this repository, is exported (``git archive``) as the package
``cosim_<sha>`` into the system's temporary directory (kept there, so that its numba
cache is reused by the next run) and imported beside this checkout's ``cosim``.  Every
state of each line is planned by both in turn, which one first alternating from state to
state, ``--reps`` times; the best time per state is kept.  The two plans of every state
must be equal (the same sequences, and objectives within the tie tolerance, 1e-12
relative: a search that fixes the UAVs in another order sums the same terms in another
order): the script stops at the first that differs.  Prints per line the median
s/step of each version over the states and three ratios, this checkout / REV: of the
medians, of the sums, and the median of the per-state ratios.

Why in one process: on this shared 2-core machine, two benchmark processes run at the
same time (one per core) drift apart, and the host's load then hits them unequally (on
2026-12-18 such a pair gave ratios from 0.8 to 1.7 on lines whose work had changed by
3 %).  Here both versions see the machine at the same moments.  REV's planner must
accept this checkout's problems and observations (``PlanningProblem``, ``Observation``).
"""

from __future__ import annotations

import argparse
import importlib
import io
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from planner_table import EXTRA, ROOT, extra_scenario, instances, line_scenario, table_states, with_samples  # noqa: E402

from cosim.planners.mpc import MpcPlanner  # noqa: E402


def exported(rev: str, cls: str = "MpcPlanner"):
    """REV's planner class ``cls`` (of ``cosim.planners.mpc``), from its ``cosim`` package
    exported under another name, and REV's short hash."""
    sha = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short=12", rev], check=True,
                         capture_output=True, text=True).stdout.strip()
    name = f"cosim_{sha}"
    home = Path(tempfile.gettempdir()) / "cosim-planner-versions"
    if not (home / name).is_dir():
        tar = subprocess.run(["git", "-C", str(ROOT), "archive", "--format=tar", sha, "cosim"], check=True,
                             capture_output=True).stdout
        home.mkdir(exist_ok=True)
        staging = Path(tempfile.mkdtemp(dir=home))
        with tarfile.open(fileobj=io.BytesIO(tar)) as archive:
            archive.extractall(staging, filter="data")
        (staging / "cosim").rename(home / name)  # whole or not at all
        staging.rmdir()
    sys.path.insert(0, str(home))
    return getattr(importlib.import_module(f"{name}.planners.mpc"), cls), sha


def compare(label: str, scenario, terrain, observations, other, reps: int) -> str:
    obs = [with_samples(o, scenario) for o in observations]
    planners = [MpcPlanner(scenario.problem, terrain), other(scenario.problem, terrain)]
    for p in planners:  # compile (or load) the kernels outside the timing
        p.plan(obs[0])
    times = np.full((2, reps, len(obs)), np.inf)
    for r in range(reps):
        for i, o in enumerate(obs):
            plans = [None, None]
            for v in ((0, 1) if (r + i) % 2 == 0 else (1, 0)):
                t = time.perf_counter()
                result = planners[v].plan(o)
                times[v, r, i] = time.perf_counter() - t
                s = result.sequence
                plans[v] = (result.objective, s.v.tobytes(), s.omega.tobytes(), s.u.tobytes())
            if plans[0][1:] != plans[1][1:] or abs(plans[0][0] - plans[1][0]) > 1e-12 * (1.0 + abs(plans[0][0])):
                raise SystemExit(f"line {label}, state {i}: the two versions plan differently")
    best = times.min(axis=1)
    new, old = best
    return (f"| {label} | {np.median(new):.4f} | {np.median(old):.4f} | {np.median(new) / np.median(old):.3f} | "
            f"{new.sum() / old.sum():.3f} | {np.median(new / old):.3f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rev", help="the git revision to compare this checkout with")
    parser.add_argument("--steps", type=int, default=10, help="MPC steps per line")
    parser.add_argument("--lines", default="1,2,3,4,5,6,7,8,9", help="Table I lines to run")
    parser.add_argument("--extra", action="store_true", help="also K = 3, K = 4 and N = 6 (N = 6 once per state)")
    parser.add_argument("--reps", type=int, default=3, help="plans of each state by each version (best kept)")
    args = parser.parse_args()
    other, sha = exported(args.rev)
    base, terrain, observations = table_states(args.steps, max_memory=16.0)
    print(f"| line | this checkout, median s/step | {sha}, median s/step | ratio of medians | ratio of sums "
          "| median per-state ratio |")
    print("|---|---|---|---|---|---|")
    for line in [int(x) for x in args.lines.split(",") if x]:
        print(compare(str(line), line_scenario(base, line), terrain, observations, other, args.reps), flush=True)
    if args.extra:
        for label in EXTRA:
            sc = extra_scenario(base, label)
            reps = 1 if sc.planner.N >= 6 else args.reps
            print(compare(label, sc, terrain, instances(sc, terrain, args.steps), other, reps), flush=True)


if __name__ == "__main__":
    main()
