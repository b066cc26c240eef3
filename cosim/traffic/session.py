"""SUMO through libsumo: the only module that imports libsumo (on the first session).

One ``TrafficSession`` wraps one in-process SUMO simulation (libsumo allows one per
process).  Its clock is SUMO's step time: the first snapshot is the state after
step 0 (time 0, vehicles departing at 0 already inserted), like SUMO's FCD output.  Each
``snapshot()`` is an immutable record of every vehicle's state plus the sets of vehicles
that appeared and left since the previous snapshot, in the style of CARLA's SUMO bridge.
The session is always closed, also when a run fails.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import tempfile
from pathlib import Path

import numpy as np

from ..errors import InputError
from .roads import SumoToolError, run_sumo
from .sumo_files import SumoFiles, TrafficSnapshot, VehicleState, run_config
from .targets import TargetRule


def _libsumo():
    """The libsumo module, imported on the first session (a large native library that
    also prints a pyarrow version check on import, silenced here)."""
    with contextlib.redirect_stdout(io.StringIO()):
        import libsumo
    return libsumo


def sumo_args(config: Path, step_length: float, seed: int, depart_offset: float = 0.0) -> list[str]:
    """SUMO's command line for a run of ``config`` (a ``<gui_only>``-free configuration)."""
    args = ["sumo", "-c", str(config), "--step-length", repr(float(step_length)), "--seed", str(int(seed)),
            "--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true", "--begin", "0"]
    if depart_offset > 0:
        args += ["--random-depart-offset", repr(float(depart_offset))]
    return args


def check_files(files: SumoFiles, step_length: float, seed: int, depart_offset: float = 0.0) -> None:
    """SUMO's own check of a run's network and every route (``preflight``), before anything
    of the run is written; InputError with SUMO's reason."""
    with tempfile.TemporaryDirectory(prefix="cosim-sumo-") as folder:
        preflight(sumo_args(run_config(files, Path(folder)), step_length, seed, depart_offset), files.config)


def preflight(args: list[str], config: Path) -> None:
    """Load the simulation once in a separate ``sumo`` process (one second of it: ``--end 1``;
    ``--end 0`` is refused by configurations with mean-data outputs), with every route file
    read at once (``--route-steps 0``), so that a vehicle on an unknown edge departing late
    is found too.

    libsumo crashes the whole process on some broken inputs instead of raising;
    a child process turns that into a clear error with SUMO's own reason.
    """
    try:
        run_sumo("sumo", args[1:] + ["--end", "1", "--route-steps", "0"])
    except SumoToolError as exc:
        reason = str(exc).removeprefix("sumo failed: ").strip() or "sumo could not load it"
        raise InputError(config, None, f"SUMO refused it: {reason}") from None


@contextlib.contextmanager
def _captured_stderr():
    """Capture what the C++ core writes to file descriptor 2 (SUMO's error reasons)."""
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        saved = os.dup(2)
        os.dup2(tmp.fileno(), 2)
        text = io.StringIO()
        try:
            yield text
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            text.write(tmp.read().decode(errors="replace"))


class TrafficSession:
    """An in-process SUMO simulation.  Use as a context manager; always closed on exit."""

    def __init__(self, files: SumoFiles, step_length: float, seed: int, depart_offset: float = 0.0,
                 targets: TargetRule | None = None, checked: bool = False) -> None:
        """``depart_offset`` [s]: SUMO's ``--random-depart-offset`` (every vehicle departs
        up to that much later, drawn from SUMO's RNG with ``seed``); ``targets``: which
        vehicles are surveillance targets (None: all); the others are background traffic,
        of which snapshots carry only the positions; ``checked``: ``check_files`` already
        passed (no second preflight)."""
        libsumo = self._sumo = _libsumo()
        if libsumo.simulation.isLoaded():
            raise RuntimeError("a libsumo simulation is already running in this process")
        self.files = files
        self.step_length = float(step_length)
        self._folder = tempfile.TemporaryDirectory(prefix="cosim-sumo-")  # a <gui_only>-free config, if needed
        args = sumo_args(run_config(files, Path(self._folder.name)), self.step_length, seed, depart_offset)
        if not checked:
            preflight(args, files.config)
        with _captured_stderr() as err:
            try:
                libsumo.start(args)
            except libsumo.TraCIException:
                failed = True
            else:
                failed = False
        if failed:
            reason = " ".join(line.strip() for line in err.getvalue().splitlines() if line.strip())
            reason = reason or "SUMO could not load the simulation"
            raise InputError(files.config, None, f"SUMO refused it: {reason}")
        self._known: frozenset[str] = frozenset()
        self._targets = targets
        self._is_target: dict[str, bool] = {}
        self._closed = False
        libsumo.simulationStep()  # execute step 0: vehicles departing at t = 0 are inserted

    # ------------------------------------------------------------------ lifecycle
    def close(self) -> None:
        if not self._closed:
            self._closed = True
            with contextlib.suppress(Exception):
                self._sumo.close()
            self._folder.cleanup()

    def __enter__(self) -> "TrafficSession":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # ------------------------------------------------------------------ stepping
    @property
    def time(self) -> float:
        """Time [s] of the state SUMO holds: the last executed step, as in SUMO's FCD output.

        (libsumo's ``getTime()`` already names the next step to run.)
        """
        return round(self._sumo.simulation.getTime() - self.step_length, 9)

    def step(self) -> None:
        """Advance SUMO by one step of ``step_length`` [s]."""
        self._sumo.simulationStep()

    def snapshot(self) -> TrafficSnapshot:
        """Immutable state of every target vehicle now, plus the targets that appeared/left
        since the last snapshot, and the background vehicles' positions."""
        veh = self._sumo.vehicle
        states, background = [], []
        for vid in sorted(veh.getIDList()):
            x, y, z = veh.getPosition3D(vid)
            if not self._target(vid):
                background.append((x, y, z))
                continue
            states.append(VehicleState(
                id=vid, x=x, y=y, z=z, speed=veh.getSpeed(vid),
                heading=math.remainder(math.pi / 2 - math.radians(veh.getAngle(vid)), 2 * math.pi),
                edge=veh.getRoadID(vid), lane=veh.getLaneID(vid), lane_position=veh.getLanePosition(vid),
                route=tuple(veh.getRoute(vid)), route_index=veh.getRouteIndex(vid),
                vclass=veh.getVehicleClass(vid)))
        ids = frozenset(v.id for v in states)
        snap = TrafficSnapshot(self.time, tuple(states), ids - self._known, self._known - ids,
                               np.array(background, dtype=float).reshape(-1, 3))
        self._known = ids
        return snap

    def _target(self, vid: str) -> bool:
        """Whether a vehicle is a target (decided once, when it first appears)."""
        if self._targets is None:
            return True
        if vid not in self._is_target:
            veh = self._sumo.vehicle
            self._is_target[vid] = self._targets(vid, lambda: veh.getTypeID(vid), lambda: veh.getRouteID(vid))
        return self._is_target[vid]
