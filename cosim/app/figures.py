"""``cosim plot RUN_DIR --out FILE``: a top-down picture of one run, from its run directory only.

The terrain (shaded by height), the roads, every vehicle's path (grey), every UAV's
path (one colour each, a dot where it started) and, in red, every sight line that
was in a camera cone but blocked by the terrain (from ``visibility.csv``: the
segment from the UAV to the vehicle at that sample), so one sees where the terrain
hid vehicles.  matplotlib is imported when a figure is drawn.
"""

from __future__ import annotations

import csv
import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..model.dem import load_dem
from ..traffic.roads import lane_shapes


def _read(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def topdown(run_dir: Path, out: Path, title: str | None = None) -> Path:
    """Draw the run in ``run_dir`` to ``out`` (PNG, PDF or SVG by its suffix)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    run_dir = Path(run_dir)
    if not (run_dir / "run.json").is_file():
        raise InputError(run_dir, None, "is not a run directory (no run.json)")
    info = json.loads((run_dir / "run.json").read_text())
    terrain = load_dem(info["files"]["terrain"])
    uavs: dict[str, list] = defaultdict(list)
    at: dict[tuple[str, str], tuple[float, float]] = {}
    for r in _read(run_dir / "uavs.csv"):
        uavs[r["uav"]].append((float(r["x"]), float(r["y"])))
        at[("u" + r["uav"], r["t"])] = (float(r["x"]), float(r["y"]))
    cars: dict[str, list] = defaultdict(list)
    for r in _read(run_dir / "vehicles.csv"):
        cars[r["vehicle"]].append((float(r["x"]), float(r["y"])))
        at[("v" + r["vehicle"], r["t"])] = (float(r["x"]), float(r["y"]))
    blocked = [(at[("u" + r["uav"], r["t"])], at[("v" + r["vehicle"], r["t"])])
               for r in _read(run_dir / "visibility.csv") if r["in_cone"] == "1" and r["los_clear"] == "0"]
    fig, ax = plt.subplots(figsize=(7.5, 6.5))
    xs, ys = terrain.grid_xy()
    image = ax.imshow(terrain.heights, origin="lower", extent=[xs[0], xs[-1], ys[0], ys[-1]], cmap="terrain",
                      alpha=0.85)
    fig.colorbar(image, ax=ax, shrink=0.7, label="terrain height [m]")
    for lane in lane_shapes(Path(info["files"]["net"])):
        ax.plot(lane[:, 0], lane[:, 1], color="0.15", lw=0.4)
    for path in cars.values():
        p = np.array(path)
        ax.plot(p[:, 0], p[:, 1], color="white", lw=1.2, alpha=0.9)
    if blocked:
        ax.add_collection(LineCollection(np.array(blocked), colors=(0.85, 0.1, 0.1, 0.25), linewidths=0.6,
                                         label=f"blocked sight lines ({len(blocked)} samples)"))
    for i, path in sorted(uavs.items(), key=lambda kv: int(kv[0])):
        p = np.array(path)
        ax.plot(p[:, 0], p[:, 1], lw=1.8, label=f"UAV {i}")
        ax.plot(*p[0], "o", color=ax.lines[-1].get_color())
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.set_title(title or f"{info['scenario']['name']}: {info['scenario']['planner']['name']}, "
                 f"seed {info['scenario']['seed']}", fontsize=10)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    out = Path(out)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
