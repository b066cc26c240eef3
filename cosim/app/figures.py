"""``cosim plot RUN_DIR --out FILE``: a top-down picture of one run, from its run directory only.

The terrain (shaded by height, with a colour bar; flat ground plain, without one), the roads,
every target's path (solid black where some UAV saw it, dashed yellow where none did, with a
legend), every UAV's path (one colour each, a dot where it started) and, in red, every sight line that
was in a camera cone but blocked by the terrain (from ``visibility.csv``: the
segment from the UAV to the vehicle at that sample), so one sees where the terrain
hid vehicles.  matplotlib is imported when a figure is drawn.
"""

from __future__ import annotations

import csv
import json
import os
from collections import defaultdict
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..model.dem import load_dem
from ..traffic.roads import lane_shapes


def _read(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


#: the image formats ``cosim plot`` writes, by suffix
FORMATS = (".png", ".pdf", ".svg")
TRACES = ("uavs.csv", "vehicles.csv", "visibility.csv")


def _checked(run_dir: Path, out: Path) -> dict:
    """The run directory's ``run.json``, after checking the directory and the output path
    (one-line InputErrors naming what the user typed; nothing is drawn before)."""
    if not run_dir.is_dir():
        raise InputError(run_dir, None, "is not a run directory (no such folder)")
    if not (run_dir / "run.json").is_file():
        raise InputError(run_dir, None, "is not a run directory (no run.json)")
    try:
        info = json.loads((run_dir / "run.json").read_text())
        files = info["files"]
        files["terrain"], files["net"], info["scenario"]["name"]  # noqa: B018 (the keys the figure reads)
    except (json.JSONDecodeError, UnicodeDecodeError):
        raise InputError(run_dir / "run.json", None, "is not valid JSON (a corrupt run directory)") from None
    except (KeyError, TypeError) as exc:
        raise InputError(run_dir / "run.json", None, f"lacks {exc} (not a cosim run directory)") from None
    for name in TRACES:
        if not (run_dir / name).is_file():
            raise InputError(run_dir, None, f"has no {name} (was the run cut off before its first sample?)")
    if out.suffix.lower() not in FORMATS:
        raise InputError(out, "--out", f"unknown image format {out.suffix or '(no suffix)'!r}: "
                         f"use one of {', '.join(FORMATS)}")
    if out.is_dir():
        raise InputError(out, "--out", "is a folder, not an image file")
    parent = out.absolute().parent
    if not parent.is_dir():
        raise InputError(out, "--out", f"its folder {parent} does not exist")
    if not os.access(parent, os.W_OK) or (out.exists() and not os.access(out, os.W_OK)):
        raise InputError(out, "--out", "cannot be written (no permission)")
    return info


def topdown(run_dir: Path, out: Path, title: str | None = None) -> Path:
    """Draw the run in ``run_dir`` to ``out`` (PNG, PDF or SVG by its suffix)."""
    run_dir, out = Path(run_dir), Path(out)
    info = _checked(run_dir, out)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D

    terrain = load_dem(info["files"]["terrain"])
    uavs: dict[str, list] = defaultdict(list)
    at: dict[tuple[str, str], tuple[float, float]] = {}
    for r in _read(run_dir / "uavs.csv"):
        uavs[r["uav"]].append((float(r["x"]), float(r["y"])))
        at[("u" + r["uav"], r["t"])] = (float(r["x"]), float(r["y"]))
    cars: dict[str, list] = defaultdict(list)
    for r in _read(run_dir / "vehicles.csv"):
        cars[r["vehicle"]].append((float(r["x"]), float(r["y"]), r["observed"] == "1"))
        at[("v" + r["vehicle"], r["t"])] = (float(r["x"]), float(r["y"]))
    blocked = [(at[("u" + r["uav"], r["t"])], at[("v" + r["vehicle"], r["t"])])
               for r in _read(run_dir / "visibility.csv") if r["in_cone"] == "1" and r["los_clear"] == "0"]
    fig, ax = plt.subplots(figsize=(7.5, 6.5))
    xs, ys = terrain.grid_xy()
    extent = [xs[0], xs[-1], ys[0], ys[-1]]
    flat = float(np.ptp(terrain.heights)) < 1e-6
    if flat:  # no relief: a plain ground, no height scale
        ax.imshow(np.zeros((2, 2)), origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=8)
    else:
        image = ax.imshow(terrain.heights, origin="lower", extent=extent, cmap="terrain", alpha=0.85)
        fig.colorbar(image, ax=ax, shrink=0.7, label="terrain height [m]")
    for lane in lane_shapes(Path(info["files"]["net"])):
        ax.plot(lane[:, 0], lane[:, 1], color="0.15", lw=0.4)
    seen_segments, unseen_segments = [], []
    for path in cars.values():
        for a, b in zip(path[:-1], path[1:], strict=True):
            (seen_segments if a[2] else unseen_segments).append([a[:2], b[:2]])
    ax.add_collection(LineCollection(unseen_segments, colors=[(0.9, 0.7, 0.0, 1.0)], linewidths=1.4,
                                     linestyles=(0, (2, 2))))
    ax.add_collection(LineCollection(seen_segments, colors=[(0.0, 0.0, 0.0, 1.0)], linewidths=2.2))
    handles = [Line2D([], [], color="black", lw=2.2, label="target path, seen"),
               Line2D([], [], color=(0.9, 0.7, 0.0), lw=1.4, ls=(0, (2, 2)), label="target path, unseen")]
    if blocked:
        ax.add_collection(LineCollection(np.array(blocked), colors=(0.85, 0.1, 0.1, 0.25), linewidths=0.6))
        handles.append(Line2D([], [], color=(0.85, 0.1, 0.1), lw=0.6,
                              label=f"blocked sight lines ({len(blocked)} samples)"))
    for i, path in sorted(uavs.items(), key=lambda kv: int(kv[0])):
        p = np.array(path)
        line, = ax.plot(p[:, 0], p[:, 1], lw=1.8, label=f"UAV {i}")
        ax.plot(*p[0], "o", color=line.get_color())
        handles.append(line)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.set_title(title or f"{info['scenario']['name']}: {info['scenario']['planner']['name']}, "
                 f"seed {info['scenario']['seed']}" + (" (flat ground)" if flat else ""), fontsize=10)
    ax.legend(handles=handles, fontsize=7, loc="upper right")
    fig.tight_layout()
    try:
        fig.savefig(out, dpi=110)
    except OSError as exc:
        raise InputError(out, "--out", f"cannot be written: {exc.strerror or exc}") from None
    finally:
        plt.close(fig)
    return out
