"""Rerun recordings of runs: the only module that imports rerun.

An observer that logs every sample record to an explicit ``RecordingStream``
(never the global one), written to ``recording.rrd`` in the run directory and,
with ``spawn=True``, streamed live to a viewer too.  Z up, metres.

Entities (one per kind, many instances each; few entity paths keep the viewer fast):

    scenario                  text: the scenario's parameters (static)
    world/terrain             mesh coloured by height (static)
    world/roads               every lane as a 3D line strip (static)
    world/vehicles            points, labelled; green when some UAV sees them, red and larger
                              ("hidden by terrain") when in some UAV's cone but every such sight
                              line is blocked, grey otherwise
    world/vehicles/predicted  (observed mode) unseen known vehicles at their predicted position
    world/uavs                points, labelled;  world/uavs/body boxes turned to the heading
    world/uavs/heading        arrows;  world/uavs/trail  flown paths (per planner period)
    world/uavs/footprint      camera cone footprints draped on the terrain
    world/sight               sight lines of the (UAV, vehicle) pairs in the cone:
                              green when clear, red when the terrain occludes them
    world/predictions         route hypotheses over the horizon (per planner period)
    world/plans               planned UAV trajectories over the horizon (per planner period)
    world/assignment          (team planners: ``team``, ``assign``) a line from each UAV to the
                              vehicle the team layer sent it to, in the UAV's colour, by the
                              waypoint where the team planner's way goes round a building
    metrics/objective/*       planned objective (7), its terms (and the terminal term's, when on) and its
                              certified bound (per planner period)
    planner                   text log per planner period: why the search stopped (optimal, budget,
                              deadline: a warning), value, bound, gap
    world/background          background traffic (not targets: the scenario's [targets]), dimmed
    metrics/best_qos/<id>     each target's best QoS max_i Lc_ij (out of the layout with many targets)
    metrics/targets           over the targets: worst and mean best QoS, share seen
    metrics/age/<id>          each target's age of information: the time since some UAV last saw
                              it (since it appeared, before then) [s]
    metrics/separation        min pairwise UAV distance and delta_s
    metrics/clearance         min terrain clearance and s_m
    metrics/planner_time      planner wall time per step [s], from the second period on

Timelines: ``sim_time`` (simulated seconds) and ``step`` (sample index).  Time
series are buffered and sent as columns (``send_columns``) when the run ends.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import socket
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from ..config.scenario import Scenario
from ..model.terrain import Terrain
from ..sim.records import RunOutcome, SampleRecord
from ..traffic.scene import Scene
from .trace import jsonable

GREEN, RED, GREY = (40, 200, 70), (230, 40, 40), (150, 150, 150)
PINK = (255, 60, 200)  # route predictions: a colour no UAV has
DIM = (90, 90, 90, 110)  # background traffic (not a target): dark grey, translucent
UAV_COLOURS = [(31, 119, 180), (255, 127, 14), (148, 103, 189), (23, 190, 207), (214, 39, 40), (140, 86, 75)]


def terrain_mesh(terrain: Terrain, max_cells: int = 600) -> rr.Mesh3D:
    """The DEM as a triangle mesh coloured by height (vectorised; subsampled above max_cells)."""
    ny, nx = terrain.shape
    stride = max(1, math.ceil(max(nx, ny) / max_cells))
    xs, ys = terrain.grid_xy()
    xs, ys, h = xs[::stride], ys[::stride], terrain.heights[::stride, ::stride]
    X, Y = np.meshgrid(xs, ys)
    vertices = np.column_stack([X.ravel(), Y.ravel(), h.ravel()])
    rows, cols = h.shape
    idx = np.arange(rows * cols).reshape(rows, cols)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel()
    triangles = np.concatenate([np.column_stack([a, b, d]), np.column_stack([a, d, c])])
    t = (h.ravel() - h.min()) / max(float(np.ptp(h)), 1e-9)
    low, high = np.array([60, 120, 60]), np.array([230, 220, 200])
    colours = (low + t[:, None] * (high - low)).astype(np.uint8)
    return rr.Mesh3D(vertex_positions=vertices, triangle_indices=triangles, vertex_colors=colours)


#: with more targets than this the per-vehicle QoS series leave the layout (still recorded);
#: the summary series (worst, mean, share seen) stay
MANY_TARGETS = 12


def scene_frame(scenario: Scenario, terrain: Terrain) -> tuple[np.ndarray, np.ndarray, float]:
    """Where the 3D view opens: looking at the UAVs' start (the centre of their initial
    positions, on the ground) from the south-west above, far enough to hold all of them and
    a camera footprint; and the scene's length scale [m] (for marker sizes)."""
    start = np.array([[u.x, u.y, u.z] for u in scenario.initial], dtype=float)
    centre = start.mean(axis=0)
    ground = terrain.height(np.array([centre[0]]), np.array([centre[1]]))[0]
    centre[2] = float(ground) if np.isfinite(ground) else float(start[:, 2].min())
    footprint = (scenario.constraints.z_max - centre[2]) * math.tan(scenario.cone_angle / 2)
    reach = max(float(np.ptp(start[:, 0])), float(np.ptp(start[:, 1])), 2 * footprint, 40.0)
    eye = centre + np.array([-0.9, -0.9, 0.8]) * reach
    scale = max(1.0, reach / 150.0)
    return eye, centre, scale


LEGEND = """### Colour code

- **UAVs**: points, boxes and heading arrows in their own colour ({uavs}); **thick lines**: flown
  paths (trails); **thin light lines**: the current plan over the horizon; circles: camera footprints
- **targets**: green = seen, red = in a camera cone but hidden by the terrain (labelled), grey = unseen
- **background traffic** (not targets): small dark grey points
- **sight lines**: green = clear, red = blocked by the terrain
- **assignment** (team planners): a line from each UAV to the vehicle it is sent to, in its colour,
  bent at the waypoint where the way goes round what the UAVs cannot overfly
- **route predictions**: pink lines over the horizon; pink points: predicted positions of known,
  unseen vehicles (observed information mode)
- time series: `sim_time` (seconds) and `step` (sample index) timelines
"""


def blueprint(many: bool = False, eye: np.ndarray | None = None, target: np.ndarray | None = None) -> rrb.Blueprint:
    per_vehicle = [] if many else [rrb.TimeSeriesView(origin="metrics/best_qos", name="best QoS per vehicle")]
    controls = None if eye is None else rrb.EyeControls3D(position=eye.tolist(), look_target=target.tolist(),
                                                          eye_up=[0.0, 0.0, 1.0])
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial3DView(origin="world", name="world", eye_controls=controls),
                rrb.Tabs(rrb.TextDocumentView(origin="legend", name="colour code"),
                         rrb.TextDocumentView(origin="scenario", name="scenario"),
                         rrb.TextLogView(origin="planner", name="planner stops")),
                row_shares=[4, 1],
            ),
            rrb.Vertical(
                rrb.TimeSeriesView(origin="metrics/objective", name="objective (7), planned"),
                *per_vehicle,
                rrb.TimeSeriesView(origin="metrics/targets", name="targets: worst and mean best QoS, share seen"),
                rrb.TimeSeriesView(origin="metrics/age", name="age of information per target [s]"),
                rrb.TimeSeriesView(origin="metrics/separation", name="min separation"),
                rrb.TimeSeriesView(origin="metrics/clearance", name="min terrain clearance"),
                rrb.TimeSeriesView(origin="metrics/planner_time", name="planner time (after the first period)"),
            ),
            column_shares=[3, 1],
        ),
        rrb.TimePanel(timeline="sim_time"),
        collapse_panels=True,
    )


def live_viewer(port: int = 9876, wait: float = 5.0) -> bool:
    """Start a Rerun viewer listening on ``port`` and wait until it does; False with one
    warning line when none can be started or stays up (no display, no ``rerun``
    executable): the run then records to its file only and never blocks on a stream nobody
    reads.  The viewer's own log goes nowhere (it is a separate, detached process)."""
    def unavailable(why: str) -> bool:
        print(f"cosim: warning: no Rerun viewer ({why}); recording to the file only "
              "(open it with: cosim view RUN_DIR, or cosim view RUN_DIR --web)", file=sys.stderr)
        return False

    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return unavailable("no display: neither DISPLAY nor WAYLAND_DISPLAY is set")
    exe = shutil.which("rerun") or str(Path(sys.executable).with_name("rerun"))
    try:
        viewer = subprocess.Popen([exe, "--port", str(port)], stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL, start_new_session=True)
    except OSError as exc:
        return unavailable(f"cannot start {exe}: {exc.strerror or exc}")
    deadline = time.monotonic() + wait
    while time.monotonic() < deadline and viewer.poll() is None:
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.5):
                time.sleep(0.5)  # a viewer that cannot open its window exits right after binding
                if viewer.poll() is None:
                    return True
        except OSError:
            time.sleep(0.2)
    return unavailable(f"{exe} exited with code {viewer.returncode}" if viewer.poll() is not None
                       else f"nothing listens on 127.0.0.1:{port}")


def expected_targets(scenario: Scenario, scene: Scene) -> int:
    """How many targets the run will have at most (for the layout): the vehicles the route
    files define, or the ``[targets]`` table's count and ids (types and routes: many)."""
    t = scenario.targets
    if t.everyone:
        return len(scene.vehicles)
    return MANY_TARGETS + 1 if (t.types or t.routes) else t.count + len(t.ids)


def _circle(x: float, y: float, radius: float, terrain: Terrain, n: int = 36) -> np.ndarray:
    a = np.linspace(0, 2 * np.pi, n)
    px, py = x + radius * np.cos(a), y + radius * np.sin(a)
    ground = terrain.height(px, py)
    return np.column_stack([px, py, np.where(np.isnan(ground), 0.0, ground) + 0.3])


class Recorder:
    """Observer writing a Rerun recording of one run."""

    def __init__(self, path: Path, scenario: Scenario, terrain: Terrain, spawn: bool = False,
                 recording_id: str | None = None, scene: Scene | None = None) -> None:
        """``scene``: the scenario's files as read for the run (read here when not given)."""
        scene = scene if scene is not None else Scene.read(scenario.sumo)
        self.path = Path(path)
        self.scenario, self.terrain = scenario, terrain
        self.rec = rr.RecordingStream("cosim", recording_id=recording_id or f"{scenario.name}")
        eye, target, self.scale = scene_frame(scenario, terrain)
        sinks = [rr.FileSink(str(self.path))]
        if spawn and live_viewer():
            sinks.insert(0, rr.GrpcSink("rerun+http://127.0.0.1:9876/proxy"))
        many = expected_targets(scenario, scene) > MANY_TARGETS
        self.rec.set_sinks(*sinks, default_blueprint=blueprint(many, eye, target))
        self.rec.log("scenario", rr.TextDocument("```json\n" + json.dumps(jsonable(scenario), indent=2) + "\n```",
                                                 media_type=rr.MediaType.MARKDOWN), static=True)
        uavs = ", ".join(f"UAV {i}: rgb{UAV_COLOURS[i % len(UAV_COLOURS)]}" for i in range(len(scenario.initial)))
        self.rec.log("legend", rr.TextDocument(LEGEND.format(uavs=uavs), media_type=rr.MediaType.MARKDOWN),
                     static=True)
        self.rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        self.rec.log("world/terrain", terrain_mesh(terrain), static=True)
        # lanes 0.3 m above their draped height: the mesh between its vertices is a plane, not the DEM
        lanes = [shape + np.array([0.0, 0.0, 0.3]) for shape in scene.lanes]
        self.rec.log("world/roads", rr.LineStrips3D(lanes, colors=(60, 60, 60), radii=0.3 * self.scale), static=True)
        self.trails: list[list[np.ndarray]] = [[] for _ in scenario.initial]
        self.series: dict[str, list[tuple[float, list[float]]]] = defaultdict(list)
        self.tan = math.tan(scenario.cone_angle / 2)
        self.had_background = False
        self.last_seen: dict[str, float] = {}   # per target: when some UAV last saw it [s]
        self.assignment: tuple = ()             # the latest plan's vehicle per UAV
        self.waypoints: tuple = ()              # and the waypoint of its way, where it has one

    # --------------------------------------------------------------- per sample
    def sample(self, r: SampleRecord) -> None:
        rec, sc = self.rec, self.scenario
        rec.set_time("sim_time", duration=r.time)
        rec.set_time("step", sequence=r.index)
        cars = np.array([[v.x, v.y, v.z] for v in r.vehicles]).reshape(-1, 3)
        seen = r.sight.seen.any(axis=0)
        hidden = r.sight.in_cone.any(axis=0) & ~seen  # in some cone, every such sight line blocked
        rec.log("world/vehicles", rr.Points3D(
            cars, labels=[f"{v.id} (hidden by terrain)" if h else v.id for v, h in zip(r.vehicles, hidden)],
            radii=np.where(hidden, 2.0, 1.2) * self.scale, colors=np.array([GREEN if s else RED if h else GREY
                                                                for s, h in zip(seen, hidden)], dtype=np.uint8)))
        uavs = r.uavs.position()
        K = len(uavs)
        colours = [UAV_COLOURS[i % len(UAV_COLOURS)] for i in range(K)]
        rec.log("world/uavs", rr.Points3D(uavs, labels=[f"UAV {i}" for i in range(K)], radii=0.6 * self.scale,
                                          colors=colours))
        if len(r.background) or self.had_background:
            rec.log("world/background", rr.Points3D(r.background, radii=0.8 * self.scale, colors=DIM))
            self.had_background = True
        half = np.tile([1.5, 1.5, 0.3], (K, 1)) * self.scale
        quats = [rr.Quaternion(xyzw=[0.0, 0.0, math.sin(h / 2), math.cos(h / 2)]) for h in r.uavs.heading]
        rec.log("world/uavs/body", rr.Boxes3D(centers=uavs, half_sizes=half, quaternions=quats, colors=colours))
        heading = np.column_stack([np.cos(r.uavs.heading), np.sin(r.uavs.heading), np.zeros(K)]) * 4.0 * self.scale
        rec.log("world/uavs/heading", rr.Arrows3D(origins=uavs, vectors=heading, colors=colours))
        ground = r.ground
        # strips of equal length as one (n, m, 3) array and colours as uint8: Rerun converts
        # those about twice as fast as lists
        rec.log("world/uavs/footprint", rr.LineStrips3D(
            np.array([_circle(x, y, max(z - g, 0.0) * self.tan, self.terrain) for x, y, z, g in
                      zip(r.uavs.x, r.uavs.y, r.uavs.z, ground)]).reshape(K, -1, 3),
            colors=np.array(colours, dtype=np.uint8), radii=0.15 * self.scale))
        i, j = np.nonzero(r.sight.in_cone)
        rec.log("world/sight", rr.LineStrips3D(np.stack([uavs[i], cars[j]], axis=1).reshape(-1, 2, 3),
                                               colors=np.where(r.sight.clear[i, j, None], GREEN, RED).astype(np.uint8),
                                               radii=0.1 * self.scale))
        if sc.information == "observed" and r.plan is not None:
            self._predicted(r)
        for k in range(K):
            self.trails[k].append(uavs[k])
        if r.plan is not None:
            self._period(r)
        if self.assignment:
            self._assignment(r, uavs, cars, colours)
        self._scalars(r)

    def _assignment(self, r: SampleRecord, uavs: np.ndarray, cars: np.ndarray, colours: list) -> None:
        where = {v.id: j for j, v in enumerate(r.vehicles)}
        pairs = [(i, where[vid]) for i, vid in enumerate(self.assignment) if vid in where and i < len(uavs)]
        strips = []
        for i, j in pairs:
            w = self.waypoints[i] if i < len(self.waypoints) else None
            strips.append(np.array([uavs[i], cars[j]] if w is None else [uavs[i], (w[0], w[1], uavs[i][2]), cars[j]],
                                   dtype=float))
        self.rec.log("world/assignment", rr.LineStrips3D(
            strips, colors=np.array([colours[i] for i, _ in pairs], dtype=np.uint8).reshape(-1, 3),
            radii=0.12 * self.scale))

    def _predicted(self, r: SampleRecord) -> None:
        unseen = {v.id for v, seen in zip(r.vehicles, r.observed) if not seen}
        pts, labels = [], []
        for p in r.predictions:
            if p.id in unseen:
                pts.append((p.weights[:, None] * p.positions[:, 0]).sum(axis=0))
                labels.append(f"{p.id} (predicted, {p.age:.1f} s old)")
        self.rec.log("world/vehicles/predicted", rr.Points3D(np.array(pts).reshape(-1, 3), labels=labels,
                                                             colors=PINK, radii=1.0 * self.scale))

    def _period(self, r: SampleRecord) -> None:
        rec = self.rec
        rec.log("world/uavs/trail", rr.LineStrips3D([np.array(t) for t in self.trails],
                                                    colors=[UAV_COLOURS[i % 6] for i in range(len(self.trails))],
                                                    radii=0.3 * self.scale))
        strips = [p.positions[k] for p in r.predictions for k in range(p.count)]
        rec.log("world/predictions", rr.LineStrips3D(strips, colors=PINK, radii=0.2 * self.scale))
        pred = r.plan.predicted
        plans = [np.column_stack([pred.x[i], pred.y[i], pred.z[i]]) for i in range(len(pred.x))]
        light = [tuple(int(c + 0.6 * (255 - c)) for c in UAV_COLOURS[i % 6]) for i in range(len(plans))]
        rec.log("world/plans", rr.LineStrips3D(plans, colors=light, radii=0.08 * self.scale))
        self.assignment, self.waypoints = r.plan.assignment, r.plan.waypoints
        coverage, pairwise, energy = r.plan.terms
        terminal = -r.plan.terminal if self.scenario.objective.terminal > 0 else float("nan")
        for name, value in (("coverage", coverage), ("pairwise", pairwise), ("energy", -energy),
                            ("terminal", terminal), ("total", r.plan.objective), ("bound", r.plan.bound)):
            if np.isfinite(value):
                self.series[f"metrics/objective/{name}"].append((r.time, [float(value)]))
        if r.plan.stop != "heuristic":
            rec.log("planner", rr.TextLog(f"{r.plan.stop}: (7) planned {r.plan.objective:.6g}, certified bound "
                                          f"{r.plan.bound:.6g}, gap {r.plan.gap:.3g}",
                                          level=rr.TextLogLevel.INFO if r.plan.stop == "optimal"
                                          else rr.TextLogLevel.WARN))
        if r.index > 0:  # the first period also loads or compiles the kernels (summary: planner_time_first)
            self.series["metrics/planner_time"].append((r.time, [r.plan.counters.wall_time]))

    def _scalars(self, r: SampleRecord) -> None:
        c = self.scenario.constraints
        lc = r.qos
        for j, v in enumerate(r.vehicles):
            self.series[f"metrics/best_qos/{v.id}"].append((r.time, [float(lc[:, j].max())]))
            if r.observed[j] or v.id not in self.last_seen:
                self.last_seen[v.id] = r.time
            self.series[f"metrics/age/{v.id}"].append((r.time, [r.time - self.last_seen[v.id]]))
        if len(r.vehicles):
            best = lc.max(axis=0)
            self.series["metrics/targets"].append((r.time, [float(best.min()), float(best.mean()),
                                                            float(r.observed.mean())]))
        sep = r.separation
        if np.isfinite(sep):
            self.series["metrics/separation"].append((r.time, [sep, c.safe_distance]))
        clearance = r.clearance
        self.series["metrics/clearance"].append((r.time, [clearance, c.terrain_margin]))

    # --------------------------------------------------------------- the end
    def finish(self, outcome: RunOutcome) -> None:
        names = {"metrics/separation": ["min separation [m]", "delta_s [m]"],
                 "metrics/clearance": ["min clearance [m]", "s_m [m]"],
                 "metrics/targets": ["worst best QoS", "mean best QoS", "share seen"]}
        for entity, rows in self.series.items():
            if entity in names:
                self.rec.log(entity, rr.SeriesLines(names=names[entity],
                                                    colors=[(31, 119, 180), (214, 39, 40), (44, 160, 44)][
                                                        :len(names[entity])]), static=True)
            times = np.array([t for t, _ in rows])
            values = np.array([v for _, v in rows])
            steps = np.round(times / self.scenario.step_length).astype(np.int64)
            columns = rr.Scalars.columns(scalars=values.ravel()).partition(lengths=[values.shape[1]] * len(rows))
            self.rec.send_columns(entity, indexes=[rr.TimeColumn("sim_time", duration=times),
                                                   rr.TimeColumn("step", sequence=steps)], columns=columns)
        self.rec.flush()
        self.rec.disconnect()
