"""Command line: ``cosim run|planners|examples|check|sweep|experiments|view|plot|import`` (``cosim -h``,
``cosim --version``).

Bad input (scenario, files, options) is one line on stderr and exit code 2,
with nothing written.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import time
from pathlib import Path

from . import __version__
from .app.check import run_check
from .app.examples import copy_examples
from .app.experiments import run_experiments
from .app.figures import topdown
from .app.importer import run_import
from .app.run import load, load_terrain, run_scenario
from .app.sweep import run_sweep
from .app.sweep_report import draw_figures, write_summary
from .config.scenario import default_scenario
from .config.sweep import load_sweep
from .errors import InputError
from .planners import PLANNERS, PlannerNotFound, resolve
from .planners.registry import describe, plugins
from .traffic.scene import Scene


class _Deprecated(argparse.Action):
    """An old option spelling: still works, with one line saying the new one."""

    def __init__(self, option_strings, dest, new: str, **kwargs) -> None:
        super().__init__(option_strings, dest, **kwargs)
        self.new = new

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        print(f"cosim: {option_string} is deprecated, use {self.new}", file=sys.stderr)
        setattr(namespace, self.dest, values)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="cosim", description="Multi-UAV surveillance of SUMO traffic on terrain")
    parser.add_argument("--version", action="version", version=f"cosim {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    exm = sub.add_parser("examples", help="copy the example scenarios and their DEMs into a folder to edit")
    exm.add_argument("dest", type=Path, help="folder to write (DEST/hills/scenario.toml, ..., DEST/terrain/)")
    exm.add_argument("--overwrite", action="store_true", help="replace an existing non-empty folder")
    run = sub.add_parser("run", help="run one scenario headless and write a run directory")
    run.add_argument("scenario", nargs="?", type=Path,
                     help="scenario TOML (default: networks/hills/scenario.toml)")
    run.add_argument("--out", type=Path, help="run directory (default: runs/<name>-<timestamp>)")
    run.add_argument("--overwrite", action="store_true", help="replace the files of an existing run directory")
    run.add_argument("--planner", help=f"override the scenario's planner: {', '.join(PLANNERS)}, an installed "
                                       "plugin or module:Class (cosim planners lists them)")
    run.add_argument("--quiet", action="store_true", help="no progress lines")
    run.add_argument("--record", action=argparse.BooleanOptionalAction, default=True,
                     help="write recording.rrd (default: yes)")
    run.add_argument("--spawn", action="store_true", help="also stream the recording live to a Rerun viewer")
    sub.add_parser("planners", help="list the planners --planner and planner.name take: built-in and installed")
    chk = sub.add_parser("check", help="run scenarios headless and check their [expect] tables")
    chk.add_argument("paths", nargs="*", type=Path, default=[Path("networks")],
                     help="scenario files or directories (searched for *.toml; default: networks)")
    chk.add_argument("--jobs", type=int, default=1, help="runs in parallel, one process each")
    chk.add_argument("--junit", type=Path, help="write a JUnit XML report")
    chk.add_argument("--json", type=Path, help="write a JSON report")
    chk.add_argument("--record", action=argparse.BooleanOptionalAction, default=False,
                     help="keep Rerun recordings of the runs (default: no)")
    view = sub.add_parser("view", help="open a run's recording in the Rerun viewer")
    view.add_argument("run_dir", type=Path)
    view.add_argument("--web", action="store_true",
                      help="serve the web viewer on 127.0.0.1 (no display needed) and print its URL")
    view.add_argument("--port", type=int, default=9090, help="web viewer port (default 9090)")
    imp = sub.add_parser("import", help="a georeferenced SUMO network or an OSM extract, and a DEM, into a "
                                        "scenario directory")
    imp.add_argument("--net", type=Path, help="SUMO network (.net.xml or .net.xml.gz)")
    imp.add_argument("--osm", type=Path, help="OSM extract (.osm, .osm.gz, .osm.pbf, .osm.bz2), converted by "
                                              "netconvert: passenger "
                                              "roads, junctions joined, ramps, roundabouts and signals guessed")
    imp.add_argument("--dem", type=Path, help="DEM raster in any CRS GDAL reads")
    imp.add_argument("--flat", action="store_true", help="flat ground at z = 0 instead of a DEM")
    imp.add_argument("--out", type=Path, required=True, help="scenario directory to write")
    imp.add_argument("--routes", type=Path, help="route file (default: SUMO's randomTrips)")
    imp.add_argument("--vehicles", type=int, default=30, help="random trips (default 30)")
    imp.add_argument("--period", type=float, default=1.0, help="seconds between random trips' departures (default 1)")
    imp.add_argument("--seed", type=int, default=0, help="randomTrips' seed and the scenario's")
    imp.add_argument("--uavs", type=int, default=3, help="K")
    imp.add_argument("--targets", type=int, default=0,
                     help="surveillance targets drawn among the vehicles (default 0: every vehicle)")
    imp.add_argument("--duration", type=float, default=60.0,
                     help="the scenario's run.duration [s] (default 60); targets depart in its first tenth")
    imp.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    plot = sub.add_parser("plot", help="a top-down picture of a run: terrain, roads, paths, blocked sight lines")
    plot.add_argument("run_dir", type=Path)
    plot.add_argument("--out", type=Path, required=True, help="image file (.png, .pdf, .svg)")
    swp = sub.add_parser("sweep", help="run a sweep file's runs on Dask: results.csv, summary.md, figures")
    swp.add_argument("sweep", type=Path, help="sweep TOML (a base scenario plus axes)")
    swp.add_argument("--out", type=Path, required=True, help="output directory")
    swp.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    swp.add_argument("--jobs", type=int, help="LocalCluster worker processes (default: one per core); "
                     "with --scheduler, wait for this many workers")
    swp.add_argument("--workers", type=int, dest="jobs", action=_Deprecated, new="--jobs", help=argparse.SUPPRESS)
    swp.add_argument("--resume", action="store_true", help="continue an interrupted sweep in --out")
    swp.add_argument("--record", action=argparse.BooleanOptionalAction, default=False,
                     help="keep a Rerun recording of every run (default: no)")
    exp = sub.add_parser("experiments", help="the paper's Cases 1-3, headless: table and figures")
    exp.add_argument("--out", type=Path, default=Path("runs") / "experiments", help="output directory")
    exp.add_argument("--jobs", type=int, default=1, help="runs in parallel (one process each)")
    exp.add_argument("--overwrite", action="store_true", help="replace an existing output directory's runs")
    exp.add_argument("--quiet", action="store_true")
    return parser


def cmd_run(args: argparse.Namespace) -> int:
    if args.planner is not None:
        try:
            resolve(args.planner)
        except PlannerNotFound as exc:
            raise InputError("--planner", None, str(exc)) from None
    scenario = load(args.scenario or default_scenario(), planner=args.planner)
    scene = Scene.read(scenario.sumo)  # the network and routes, read once for the whole run
    terrain = load_terrain(scenario, scene)
    out = args.out or Path("runs") / f"{scenario.name}-{time.strftime('%Y%m%d-%H%M%S')}"
    say = (lambda *a: None) if args.quiet else print
    say(f"cosim: {scenario.name}: {scenario.uav_count} UAVs, planner {scenario.planner.name}, "
        f"{scenario.duration:g} s, terrain {scenario.terrain_path.name} -> {out}")

    def progress(t: float, vehicles: int) -> None:
        if abs(t / 5 - round(t / 5)) < 1e-9 or t >= scenario.duration:
            say(f"  t = {t:6.1f} s   vehicles {vehicles:3d}")

    done = run_scenario(scenario, out=out, overwrite=args.overwrite, progress=progress, record=args.record,
                        spawn=args.spawn, scene=scene, terrain=terrain, arrays=False)
    outcome, summary = done.outcome, done.summary
    shares = outcome.times
    say(f"cosim: finished {outcome.samples} samples in {shares.total:.2f} s wall "
        f"({scenario.duration / max(shares.total, 1e-9):.1f}x real time); SUMO {shares.sumo:.2f} s, "
        f"prediction {shares.prediction:.2f} s, planner {shares.planner:.2f} s, "
        f"observers (trace, metrics, recording) {shares.observers:.2f} s")
    say(summary.table())
    say(f"cosim: wrote {out}")
    return 0


def cmd_planners(args: argparse.Namespace) -> int:
    names = list(PLANNERS)
    width = max(len(n) for n in [*names, *plugins()])
    for name in names:
        print(f"{name:<{width}}  built-in: {describe(name)}")
    for name, spec in plugins().items():
        print(f"{name:<{width}}  plugin ({spec}): {describe(name)}")
    print(f"{'module:Class':<{width}}  any class implementing the Planner protocol, importable from here "
          "(docs/dev/adding-a-planner.md)")
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    rrd = args.run_dir / "recording.rrd"
    if not rrd.is_file():
        raise InputError(args.run_dir, None, "has no recording.rrd (was it run with --no-record?)")
    exe = shutil.which("rerun") or str(Path(sys.executable).with_name("rerun"))
    if not args.web:
        return subprocess.call([exe, str(rrd)])
    print(f"cosim: serving the web viewer on http://127.0.0.1:{args.port} (localhost only; Ctrl-C to stop)",
          flush=True)
    try:
        return subprocess.call([exe, "--web-viewer", "--bind", "127.0.0.1", "--web-viewer-port", str(args.port),
                                str(rrd)])
    except KeyboardInterrupt:
        return 0


def cmd_experiments(args: argparse.Namespace) -> int:
    run_experiments(args.out, jobs=args.jobs, overwrite=args.overwrite, quiet=args.quiet)
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    sweep = load_sweep(args.sweep)
    try:
        rows = run_sweep(sweep, args.out, scheduler=args.scheduler, workers=args.jobs, resume=args.resume,
                         record=args.record)
    except KeyboardInterrupt:
        resume = " ".join(["cosim", *[a for a in sys.argv[1:] if a != "--resume"], "--resume"])
        print(f"\ncosim sweep: interrupted; finished runs are kept in {args.out / 'results.csv'}; "
              f"continue with: {resume}", file=sys.stderr)
        return 130
    summary = write_summary(sweep, args.out, command=" ".join(["cosim", *sys.argv[1:]]))
    figures = draw_figures(sweep, args.out)
    failed = [r for r in rows if r["status"] != "ok"]
    print(f"cosim sweep: wrote {args.out / 'results.csv'}, {summary} and {len(figures)} figures; "
          f"{len(rows) - len(failed)} runs ok, {len(failed)} failed", file=sys.stderr)
    return 1 if failed else 0


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            return cmd_run(args)
        if args.command == "examples":
            names = copy_examples(args.dest, overwrite=args.overwrite)
            print(f"cosim: wrote {len(names)} example scenarios to {args.dest} ({', '.join(names)}) and their DEMs "
                  f"to {args.dest / 'terrain'}; run one with: cosim run {args.dest / 'hills' / 'scenario.toml'}")
            return 0
        if args.command == "planners":
            return cmd_planners(args)
        if args.command == "experiments":
            return cmd_experiments(args)
        if args.command == "sweep":
            return cmd_sweep(args)
        if args.command == "view":
            return cmd_view(args)
        if args.command == "import":
            path = run_import(args.net, args.out, dem=args.dem, flat=args.flat, routes=args.routes,
                              vehicles=args.vehicles, seed=args.seed, uavs=args.uavs, overwrite=args.overwrite,
                              osm=args.osm, targets=args.targets, period=args.period, duration=args.duration)
            print(f"cosim: wrote {args.out} (network, DEM, routes, sumocfg, scenario.toml); "
                  f"run it with: cosim run {path}")
            return 0
        if args.command == "plot":
            print(f"cosim: wrote {topdown(args.run_dir, args.out)}")
            return 0
        if args.command == "check":
            return run_check(args.paths, jobs=args.jobs, junit=args.junit, json_path=args.json, record=args.record)
    except InputError as exc:
        print(f"cosim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cosim: interrupted; the run directory keeps what was simulated", file=sys.stderr)
        return 130
    return 1


if __name__ == "__main__":
    sys.exit(main())
