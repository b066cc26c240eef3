"""Command line: ``cosim run [SCENARIO] [--out DIR] [--planner NAME]``.

Bad input (scenario, files, options) is one line on stderr and exit code 2,
with nothing written.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from .errors import InputError
from .scenario import PLANNERS

DEFAULT_SCENARIO = Path(__file__).resolve().parent.parent / "networks" / "hills" / "scenario.toml"


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="cosim", description="Multi-UAV surveillance of SUMO traffic on terrain")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run one scenario headless and write a run directory")
    run.add_argument("scenario", nargs="?", type=Path, default=DEFAULT_SCENARIO,
                     help="scenario TOML (default: the hills scenario)")
    run.add_argument("--out", type=Path, help="run directory (default: runs/<name>-<timestamp>)")
    run.add_argument("--overwrite", action="store_true", help="replace the files of an existing run directory")
    run.add_argument("--planner", choices=PLANNERS, help="override the scenario's planner")
    run.add_argument("--quiet", action="store_true", help="no progress lines")
    return parser


def cmd_run(args: argparse.Namespace) -> int:
    from .metrics import MetricsObserver
    from .planners import make_planner
    from .scenario import check_against_terrain, load_scenario
    from .sim import run
    from .terrain import load_dem
    from .trace import TraceWriter, prepare_run_dir

    scenario = load_scenario(args.scenario)
    if args.planner:
        scenario = scenario.with_planner(args.planner)
    terrain = load_dem(scenario.terrain_path)
    check_against_terrain(scenario, terrain)
    try:
        planner = make_planner(scenario, terrain)
    except ValueError as exc:
        raise InputError(scenario.path, "planner.name", str(exc)) from None
    out = args.out or Path("runs") / f"{scenario.name}-{time.strftime('%Y%m%d-%H%M%S')}"
    run_dir = prepare_run_dir(out, args.overwrite)
    trace = TraceWriter(run_dir, scenario)
    say = (lambda *a: None) if args.quiet else print
    say(f"cosim: {scenario.name}: {scenario.uav_count} UAVs, planner {planner.name}, "
        f"{scenario.duration:g} s, terrain {scenario.terrain_path.name} -> {run_dir}")

    def progress(t: float, vehicles: int) -> None:
        if abs(t / 5 - round(t / 5)) < 1e-9 or t >= scenario.duration:
            say(f"  t = {t:6.1f} s   vehicles {vehicles:3d}")

    metrics = MetricsObserver(scenario, terrain, planner.name, run_dir)
    outcome = run(scenario, terrain, planner, [trace, metrics], progress)
    shares = outcome.times
    say(f"cosim: finished {outcome.samples} samples in {shares.total:.2f} s wall "
        f"({scenario.duration / max(shares.total, 1e-9):.1f}x real time); "
        f"SUMO {shares.sumo:.2f} s, prediction {shares.prediction:.2f} s, planner {shares.planner:.2f} s")
    say(metrics.summary.table())
    say(f"cosim: wrote {run_dir}")
    return 0


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            return cmd_run(args)
    except InputError as exc:
        print(f"cosim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cosim: interrupted; the run directory keeps what was simulated", file=sys.stderr)
        return 130
    return 1


if __name__ == "__main__":
    sys.exit(main())
