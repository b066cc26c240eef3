"""Background traffic: the loop's cost with 0, 200 and 1000 background vehicles around fixed targets.

    python benchmarks/background_traffic.py [--duration 30] [--planner voronoi]

Takes the committed Braunschweig example (``networks/braunschweig``), fixes its targets
to the ones its seed draws (``[targets] ids``), and adds 0, 200 or 1000 background
vehicles from SUMO's randomTrips (seed 1, departures spread over the run, ids ``bg*``).
Prints the real-time factor and the wall time per part of the loop: only SUMO's share
should grow with the background (prediction, visibility and the planner see the targets
only).  The MPC's planning time varies with where the targets are, which does not depend
on the background; ``--planner voronoi`` isolates the loop's own cost.
"""

from __future__ import annotations

import argparse
import dataclasses
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.app.run import execute, prepare  # noqa: E402
from cosim.config.scenario import load_scenario  # noqa: E402
from cosim.traffic import roads  # noqa: E402
from cosim.traffic.targets import TargetRule  # noqa: E402

BACKGROUND = (0, 200, 1000)


def with_background(src: Path, folder: Path, count: int, duration: float) -> Path:
    """A copy of the scenario directory whose routes are the targets' plus ``count`` random trips."""
    scenario = load_scenario(src / "scenario.toml")
    drawn = sorted(TargetRule(scenario.targets, scenario.sumo.routes, scenario.seed).drawn)
    shutil.copytree(src, folder)
    routes = folder / "braunschweig.rou.xml"
    text = routes.read_text()
    head, body = text.split("<routes", 1)
    body = body.split(">", 1)[1].rsplit("</routes>", 1)[0]
    keep = [block for block in body.split("</vehicle>") if any(f'id="{i}"' in block for i in drawn)]
    files = ["braunschweig.rou.xml"]
    routes.write_text(head + '<routes>\n' + "".join(b + "</vehicle>\n" for b in keep) + "</routes>\n")
    if count:
        roads.run_sumo("randomTrips.py", ["-n", folder / "braunschweig.net.xml", "-r", folder / "bg.rou.xml",
                                          "-o", folder / "bg.trips.xml", "--seed", "1", "-b", "0",
                                          "-e", repr(duration), "--period", repr(duration / count), "--prefix", "bg",
                                          "--validate"])
        files.append("bg.rou.xml")
    (folder / "braunschweig.sumocfg").write_text(
        '<configuration>\n    <input>\n        <net-file value="braunschweig.net.xml"/>\n'
        f'        <route-files value="{",".join(files)}"/>\n    </input>\n</configuration>\n')
    toml = (folder / "scenario.toml").read_text().split("\n[targets]")[0]
    ids = ", ".join(f'"{i}"' for i in drawn)
    (folder / "scenario.toml").write_text(toml + f"\n[targets]\nids = [{ids}]\n")
    return folder / "scenario.toml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=30.0, help="simulated seconds per run (default 30)")
    parser.add_argument("--planner", default=None, help="override the scenario's planner")
    args = parser.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="cosim-bench-bg-"))
    print("| background | planner | wall [s] | x real time | SUMO [s] | prediction [s] | planner [s] "
          "| visibility [s] | observers [s] | targets seen (mean) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for count in BACKGROUND:
        path = with_background(ROOT / "networks" / "braunschweig", tmp / f"bg{count}", count, args.duration)
        scenario, terrain = prepare(path, planner=args.planner)
        scenario = dataclasses.replace(scenario, duration=args.duration)
        outcome, summary = execute(scenario, terrain, tmp / f"run{count}")
        t = outcome.times
        print(f"| {count} | {scenario.planner.name} | {t.total:.2f} | {scenario.duration / t.total:.1f} | "
              f"{t.sumo:.2f} | {t.prediction:.2f} | {t.planner:.2f} | {t.visibility:.2f} | {t.observers:.2f} | "
              f"{summary.mean_seen_fraction:.3f} |")
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
