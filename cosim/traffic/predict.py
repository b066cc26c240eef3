"""Route prediction: every continuation of every vehicle through the road network.

From a vehicle's lane and lane position, the predictor follows the network's lane
connections (through the internal junction lanes, so junction geometry is SUMO's
own) that the vehicle's class may use, until the vehicle has covered the distance
it drives in the horizon.  Each continuation (hypothesis) is sampled at the
planner's sample times into 3D positions on the draped lanes: the paper's n_j
possible trajectories of vehicle j (its Fig. 2).

Rules: a dead end or the network's edge ends a hypothesis (the vehicle is held at
the lane's end); U-turns exist only where the network has a turnaround connection;
a route may come back to a lane it used (loops), and enumeration terminates
because every lane has positive length; a vehicle at speed 0 has one hypothesis,
standing still.  Lane changes are not enumerated: a hypothesis stays in the lane
sequence its connections give.

Reads the network with sumolib (``roads.read_network``); never imports libsumo.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .roads import read_network

SPEED_MODELS = ("constant", "limits")
WEIGHTINGS = ("uniform", "route", "turns")


@dataclass(frozen=True)
class PredictionSettings:
    """How hypotheses are built.

    speed_model: "constant" (the observed or estimated speed over the whole horizon,
    as in the paper) or "limits" (each lane's speed limit along the hypothesis).
    weights: "uniform" (every hypothesis equal), "turns" (each junction's choices
    equally likely, so a hypothesis weighs the product of 1/choices), or "route" (an
    oracle setting: the UAVs are granted each vehicle's SUMO route; hypotheses that
    follow it share the weight, others get none).
    max_hypotheses: cap per vehicle; when it binds the most likely (by junction
    choices) are kept and the number cut is reported.
    """

    speed_model: str = "constant"
    weights: str = "uniform"
    max_hypotheses: int = 64


@dataclass(frozen=True, eq=False)
class VehiclePrediction:
    """The hypotheses of one vehicle over the horizon.

    positions: (n, S, 3) [m] at the S sample times; weights: (n,), summing to 1;
    lanes: the lane sequence of each hypothesis; observed_at: time [s] of the state
    the prediction starts from; age: plan time minus observed_at [s]; cut: number of
    hypotheses dropped by the cap.
    """

    id: str
    positions: np.ndarray
    weights: np.ndarray
    lanes: tuple[tuple[str, ...], ...]
    observed_at: float
    age: float = 0.0
    cut: int = 0

    @property
    def count(self) -> int:
        return len(self.weights)


@dataclass
class _LaneGeometry:
    shape: np.ndarray          # (m, 3)
    cumulative: np.ndarray     # (m,) arc length along the shape [m]
    length: float              # SUMO lane length [m]
    speed: float               # speed limit [m/s]
    edge: str
    successors: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class _Path:
    lanes: tuple[str, ...]
    start: float          # position on the first lane [m]
    probability: float    # product of 1/choices at each branching


class RoutePredictor:
    """Enumerates route hypotheses on one SUMO network."""

    def __init__(self, network, settings: PredictionSettings = PredictionSettings()) -> None:
        """``network``: a ``.net.xml`` path, or the sumolib network already read
        (``scene.Scene.network``)."""
        self.settings = settings
        self._vclass_cache: dict[tuple[str, str], list[str]] = {}
        net = read_network(network) if isinstance(network, (str, Path)) else network
        self._net = net
        self.lanes: dict[str, _LaneGeometry] = {}
        for edge in net.getEdges(withInternal=True):
            for lane in edge.getLanes():
                shape = np.array(lane.getShape3D(), dtype=float)
                seg = np.linalg.norm(np.diff(shape, axis=0), axis=1)
                succ = []
                for conn in lane.getOutgoing():
                    succ.append(conn.getViaLaneID() or conn.getToLane().getID())
                self.lanes[lane.getID()] = _LaneGeometry(
                    shape, np.concatenate([[0.0], np.cumsum(seg)]), lane.getLength(), lane.getSpeed(),
                    edge.getID(), succ)

    # ------------------------------------------------------------------ enumeration
    def successors(self, lane_id: str, vclass: str) -> list[str]:
        """Lanes a vehicle of ``vclass`` may enter after ``lane_id`` (sorted, deterministic)."""
        key = (lane_id, vclass)
        if key not in self._vclass_cache:
            allowed = [s for s in self.lanes[lane_id].successors if self._net.getLane(s).allows(vclass)]
            self._vclass_cache[key] = sorted(set(allowed))
        return self._vclass_cache[key]

    def _travel(self, lane: str, length: float) -> float:
        """Time [s] (speed model "limits") or distance [m] ("constant") one lane piece costs."""
        if self.settings.speed_model == "limits":
            return length / max(self.lanes[lane].speed, 1e-6)
        return length

    def enumerate_paths(self, lane_id: str, position: float, reach: float, vclass: str) -> list[_Path]:
        """Every lane sequence from (lane, position) that covers ``reach``.

        ``reach`` is a distance [m] for the constant-speed model and a time [s] for
        the speed-limit model.  Depth-first, successors in sorted order.
        """
        if lane_id not in self.lanes:
            raise KeyError(f"lane {lane_id!r} is not in the network")
        position = min(max(position, 0.0), self.lanes[lane_id].length)
        paths: list[_Path] = []
        first = self._travel(lane_id, self.lanes[lane_id].length - position)
        stack = [((lane_id,), first, 1.0)]
        while stack:
            lanes, covered, prob = stack.pop()
            nxt = self.successors(lanes[-1], vclass) if covered < reach else []
            if not nxt:
                paths.append(_Path(lanes, position, prob))
                continue
            for succ in reversed(nxt):  # reversed so the stack pops them in sorted order
                stack.append((lanes + (succ,), covered + self._travel(succ, self.lanes[succ].length),
                              prob / len(nxt)))
        return paths

    # ------------------------------------------------------------------ geometry
    def _point(self, lane: str, offset: float) -> np.ndarray:
        g = self.lanes[lane]
        s = min(max(offset, 0.0), g.length) * (g.cumulative[-1] / g.length if g.length > 0 else 0.0)
        k = int(np.clip(np.searchsorted(g.cumulative, s, side="right") - 1, 0, len(g.shape) - 2))
        seg = g.cumulative[k + 1] - g.cumulative[k]
        f = 0.0 if seg <= 0 else (s - g.cumulative[k]) / seg
        return g.shape[k] + f * (g.shape[k + 1] - g.shape[k])

    def sample(self, path: _Path, times: np.ndarray, speed: float) -> np.ndarray:
        """Positions (S, 3) [m] along a path at ``times`` [s] after its start.

        Past the end of the path (a dead end or the network's edge) the vehicle is
        held at the end.
        """
        pieces = []  # (lane, start offset on the lane [m], length [m], speed on it [m/s])
        for i, lane in enumerate(path.lanes):
            start = path.start if i == 0 else 0.0
            v = self.lanes[lane].speed if self.settings.speed_model == "limits" else speed
            pieces.append((lane, start, self.lanes[lane].length - start, v))
        out = np.empty((len(times), 3))
        for k, t in enumerate(np.asarray(times, dtype=float)):
            remaining = t
            lane, start, length, v = pieces[0]
            offset = start
            for lane, start, length, v in pieces:
                duration = length / v if v > 0 else math.inf
                if remaining <= duration:
                    offset = start + remaining * v
                    break
                remaining -= duration
            else:
                offset = start + length
            out[k] = self._point(lane, offset)
        return out

    # ------------------------------------------------------------------ prediction
    def predict(self, vehicle_id: str, lane: str, position: float, speed: float, vclass: str,
                times: np.ndarray, observed_at: float, age: float = 0.0,
                route: tuple[str, ...] = ()) -> VehiclePrediction:
        """Hypotheses of one vehicle at ``times`` [s] after now (``age`` [s] since observed)."""
        times = np.asarray(times, dtype=float) + age
        t_max = float(times.max(initial=0.0))
        speed = max(float(speed), 0.0)
        reach = t_max if self.settings.speed_model == "limits" else speed * t_max
        paths = self.enumerate_paths(lane, position, reach, vclass)
        cut = 0
        if len(paths) > self.settings.max_hypotheses:
            order = sorted(range(len(paths)), key=lambda i: (-paths[i].probability, paths[i].lanes))
            keep = sorted(order[: self.settings.max_hypotheses])
            cut = len(paths) - len(keep)
            paths = [paths[i] for i in keep]
        positions = np.stack([self.sample(p, times, speed) for p in paths])
        weights = self._weights(paths, route)
        return VehiclePrediction(vehicle_id, positions, weights, tuple(p.lanes for p in paths),
                                 observed_at, age, cut)

    def _weights(self, paths: list[_Path], route: tuple[str, ...]) -> np.ndarray:
        mode = self.settings.weights
        if mode == "turns":
            w = np.array([p.probability for p in paths])
        elif mode == "route" and route:
            w = np.array([float(self._follows(p, route)) for p in paths])
            if w.sum() == 0:
                w = np.ones(len(paths))
        else:
            w = np.ones(len(paths))
        return w / w.sum()

    def _follows(self, path: _Path, route: tuple[str, ...]) -> bool:
        """Whether a path's normal edges are a contiguous piece of ``route``."""
        edges = [self.lanes[lane].edge for lane in path.lanes if not lane.startswith(":")]
        if not edges:
            return True
        n = len(edges)
        return any(list(route[i:i + n]) == edges for i in range(len(route) - n + 1)) or \
            any(list(route[i:]) == edges[: len(route) - i] for i in range(len(route)))
