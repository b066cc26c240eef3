"""SHA-256 of the traces of every committed scenario, for a refactoring that must not change them.

Runs each scenario file under ``networks/`` with its own planner, and the paper's Cases 1-3
with every built-in planner, headless and without a recording, and prints one row per run:
the scenario, the planner and the first 16 hex digits of ``uavs.csv``, ``vehicles.csv`` and
``visibility.csv``.  Run it on two checkouts and ``diff`` the outputs::

    python benchmarks/trace_digests.py --out /tmp/digests-new > new.txt
    (cd ../other-checkout && python benchmarks/trace_digests.py --out /tmp/digests-old) > old.txt
    diff old.txt new.txt

``--only NAME`` (repeatable) runs only the scenarios of those names.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import time
from pathlib import Path

# this checkout's package first: with an editable install of another checkout, a bare import
# would trace that one's code, and two checkouts' digests would compare a package with itself
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from cosim.app.run import execute, prepare  # noqa: E402
from cosim.planners import PLANNERS  # noqa: E402

TRACES = ("uavs.csv", "vehicles.csv", "visibility.csv")
CASES = ("case1", "case2", "case3")


def runs(root: Path) -> list[tuple[Path, str | None]]:
    """(scenario file, planner or None for its own) for every committed scenario and every case x planner."""
    rows: list[tuple[Path, str | None]] = []
    for path in sorted(root.glob("*/*.toml")):
        if path.parent.name in CASES:
            rows.extend((path, name) for name in PLANNERS)
        else:
            rows.append((path, None))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="folder for the run directories")
    parser.add_argument("--only", action="append", help="scenario directory names to run (default: all)")
    args = parser.parse_args()
    root = Path("networks")
    print(f"{'scenario':<28} {'planner':<10} " + " ".join(f"{t:<16}" for t in TRACES))
    for path, planner in runs(root):
        if args.only and path.parent.name not in args.only:
            continue
        scenario, terrain = prepare(path, planner=planner)
        label = str(path.relative_to(root))
        out = args.out / f"{label.replace('/', '-')}-{scenario.planner.name}"
        started = time.perf_counter()
        execute(scenario, terrain, out, overwrite=True)
        digests = [hashlib.sha256((out / t).read_bytes()).hexdigest()[:16] for t in TRACES]
        print(f"{label:<28} {scenario.planner.name:<10} " + " ".join(f"{d:<16}" for d in digests), flush=True)
        print(f"  {label} {scenario.planner.name}: {time.perf_counter() - started:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
