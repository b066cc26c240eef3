"""What both learning environments share: one co-simulation run stepped period by period
(``sim.loop.Simulation``, the loop ``cosim run`` uses), actions through the tracking planners'
safety filter, fixed-size observations and the period's realised objective as the reward.

Settings (``EnvSettings``, the ``[env]`` table of a scenario or keyword arguments):

- ``action``: ``"continuous"``, an action per UAV is (v [m/s], omega [rad/s], u [m/s]) within
  (0..Delta1, -Delta2..Delta2, -Delta3..Delta3), or ``"discrete"``, an index into set (8)
  (``model.uav.control_set``: the inputs the MPC and the tracking planners fly).  Either way
  the team's inputs go through ``SafetyFilter`` (continuous: the action itself is admitted),
  so (2)-(4) hold over every period: each UAV gets the feasible input nearest its action, and
  ``info["changed"]`` (K,) says whose action was replaced.
- ``vehicles`` M: how many known vehicles an observation holds.

Observation of UAV i, float32, ``5 + 3 (K - 1) + 6 M`` values: its x, y, z [m], cos and sin of
its heading; each other UAV's (in index order) position minus its own [m]; the M known
vehicles horizontally nearest to it, nearest first: position (estimated now) minus its own
[m], velocity vx, vy [m/s] (along the mean predicted path over the first step), and 1 (0 for
the padding rows, all zeros, when fewer are known).

Reward: the period's realised terms of (7), as ``cosim run``'s metrics sum them
(``observers.metrics.period_objective``): coverage + pairwise - energy over the period's
samples after its start through its end.  It is the team's reward; the multi-agent
environment gives every UAV the whole of it (a shared reward: the paper's objective is not a
sum over UAVs, its min_j term is the team's).  Summed over an episode it is the run's
objective (7), as ``summary.json`` holds it.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from ..app.run import load_terrain
from ..config.scenario import Scenario
from ..config.sweep import with_overrides
from ..config.toml import read_toml
from ..errors import InputError
from ..model.uav import Control, control_set
from ..observers.metrics import MetricsObserver, period_objective
from ..observers.trace import TraceWriter, prepare_run_dir
from ..planners.tracking.guidance import SafetyFilter, tracking_result
from ..sim.loop import Simulation
from ..traffic.scene import Scene

ACTIONS = ("continuous", "discrete")


@dataclass(frozen=True)
class EnvSettings:
    """The environments' settings (module docstring): ``action`` kind and ``vehicles`` M."""

    action: str = "continuous"
    vehicles: int = 8

    @staticmethod
    def of(source, table: dict | None, **given: Any) -> "EnvSettings":
        """From a scenario's ``[env]`` table, then keyword arguments over it; one-line
        ``InputError`` naming ``source`` and the key for an unknown key or a bad value."""
        values = {**(table or {}), **given}
        known = {f.name for f in fields(EnvSettings)}
        for key in values:
            if key not in known:
                raise InputError(source, f"env.{key}", f"unknown key (known: {', '.join(sorted(known))})")
        out = EnvSettings(**values)
        if out.action not in ACTIONS:
            raise InputError(source, "env.action", f"must be one of {', '.join(ACTIONS)}, got {out.action!r}")
        if not isinstance(out.vehicles, int) or isinstance(out.vehicles, bool) or out.vehicles < 0:
            raise InputError(source, "env.vehicles", f"must be an integer >= 0, got {out.vehicles!r}")
        return out


class _Collector:
    """Observer keeping the period's samples (vehicle ids, QoS) for the reward."""

    def __init__(self) -> None:
        self.samples: list = []

    def sample(self, r) -> None:
        self.samples.append(([v.id for v in r.vehicles], r.qos))

    def finish(self, outcome) -> None:
        pass


class SurveillanceCore:
    """One scenario as an episode stepped by planner periods (module docstring)."""

    def __init__(self, scenario: str | Path | None = None, *, record: str | Path | None = None,
                 spawn: bool = False, out: str | Path | None = None, overrides: dict | None = None,
                 **settings: Any) -> None:
        """``scenario``: a scenario file (default: the default scenario); ``overrides``: sweep
        axis values applied to it (``duration``, ``uavs``, ...; ``seed`` is ``reset``'s);
        ``record``: write a Rerun recording of each episode to this file (the last episode's is
        kept), also streamed to a live Rerun viewer with ``spawn`` (when one can be started:
        ``observers.record.live_viewer``); ``out``: write each episode's trace files there, as
        ``cosim run`` writes a run directory (the last episode's are kept); ``settings``:
        ``EnvSettings`` keys over the file's ``[env]`` table."""
        from ..config.scenario import default_scenario

        path = Path(scenario) if scenario is not None else default_scenario()
        _, data = read_toml(path, "scenario")
        self.settings = EnvSettings.of(path, data.get("env"), **settings)
        self.base = with_overrides(path, dict(overrides or {}))
        self.scene = Scene.read(self.base.sumo)
        self.terrain = load_terrain(self.base, self.scene)
        self.problem = self.base.problem
        self.K = self.base.uav_count
        self.M = self.settings.vehicles
        self.dim = 5 + 3 * (self.K - 1) + 6 * self.M
        self.filter = SafetyFilter(self.problem, self.terrain, continuous=self.settings.action == "continuous")
        self.inputs = control_set(self.problem.limits, self.problem.planner.levels)
        self.record = Path(record) if record is not None else None
        self.spawn = spawn
        self.out = Path(out) if out is not None else None
        self.sim: Simulation | None = None
        self.scenario: Scenario | None = None

    @classmethod
    def rendered(cls, scenario, render_mode: str | None, record, out, overrides, settings: dict) -> "SurveillanceCore":
        """The core for an environment with ``render_mode`` None or ``"rerun"`` (a recording of
        each episode in ``record``, default runs/env.rrd, streamed live when a viewer starts)."""
        if render_mode not in (None, "rerun"):
            raise ValueError(f"render_mode must be None or 'rerun', got {render_mode!r}")
        if render_mode == "rerun" and record is None:
            record = Path("runs") / "env.rrd"
        return cls(scenario, record=record if render_mode else None, spawn=render_mode == "rerun", out=out,
                   overrides=overrides, **settings)

    # ------------------------------------------------------------------ episode
    def reset(self, seed: int | None = None) -> tuple[np.ndarray, dict]:
        """A new episode: the scenario with ``seed`` as its run.seed (None: the file's)."""
        self.close()
        self.scenario = self.base if seed is None else with_overrides(self.base, {"seed": int(seed)})
        self.collector = _Collector()
        self.metrics = MetricsObserver(self.scenario, "env")
        observers = [self.collector, self.metrics]
        if self.out is not None:
            run_dir = prepare_run_dir(self.out, overwrite=True)
            observers.insert(0, TraceWriter(run_dir, self.scenario))
        if self.record is not None:
            from ..observers.record import Recorder

            observers.append(Recorder(self.record, self.scenario, self.terrain, spawn=self.spawn, scene=self.scene))
        self.sim = Simulation(self.scenario, self.terrain, observers, scene=self.scene).__enter__()
        self.observation = self.sim.observe()
        return self.observe(), {"time": self.sim.time}

    def step(self, action) -> tuple[np.ndarray, float, bool, dict]:
        """Fly one period with the team's ``action`` ((K, 3) continuous or (K,) indices into
        set (8)): observations, reward, whether the episode ended, info."""
        if self.sim is None or self.sim.done:
            raise RuntimeError("step() called on an ended episode: call reset()")
        started = time.perf_counter()
        state = self.observation.uavs
        command = self.command(action)
        chosen, pruned = self.filter.apply(self.observation.time, state, command)
        changed = ~(np.isclose(chosen.v, command.v, rtol=0, atol=1e-12)
                    & np.isclose(chosen.omega, command.omega, rtol=0, atol=1e-12)
                    & np.isclose(chosen.u, command.u, rtol=0, atol=1e-12))
        plan = tracking_result(state, chosen, self.problem.planner.h, pruned, len(self.filter.candidates.v),
                               started)
        start = self.sim.time
        self.collector.samples = []
        self.sim.fly(plan)
        samples = self.collector.samples[1:]  # after the period's start ...
        done = self.sim.done
        if not done:
            self.observation = self.sim.observe()  # ... through its end: the next period's first sample
            samples.append(self.sim.qos_now())
        h = (self.sim.time if not done else self.scenario.duration) - start
        reward = 0.0
        if samples:
            reward = period_objective(samples, self.scenario.step_length, float(chosen.effort().sum()) * h,
                                      self.scenario.objective)[3]
        info = {"time": self.sim.time, "changed": changed, "input": np.column_stack([chosen.v, chosen.omega,
                                                                                    chosen.u])}
        if done:
            self.close()
        return self.observe(), float(reward), done, info

    def command(self, action) -> Control:
        a = np.asarray(action)
        if self.settings.action == "discrete":
            index = a.astype(int).reshape(self.K)
            if (index < 0).any() or (index >= len(self.inputs.v)).any():
                raise ValueError(f"discrete actions are indices 0..{len(self.inputs.v) - 1} into set (8)")
            return self.inputs[index]
        a = a.astype(float).reshape(self.K, 3)
        lim = self.problem.limits
        return Control(np.clip(a[:, 0], 0.0, lim.v_max), np.clip(a[:, 1], -lim.omega_max, lim.omega_max),
                       np.clip(a[:, 2], -lim.u_max, lim.u_max))

    def close(self) -> None:
        if self.sim is not None:
            sim, self.sim = self.sim, None
            sim.__exit__(None, None, None)

    # ------------------------------------------------------------------ observations
    def observe(self) -> np.ndarray:
        """(K, dim) float32 (module docstring)."""
        obs = self.observation
        s = obs.uavs
        pos = np.column_stack([s.x, s.y, s.z])
        out = np.zeros((self.K, self.dim), dtype=np.float32)
        now, velocity = self._vehicles(obs)
        for i in range(self.K):
            row = [s.x[i], s.y[i], s.z[i], math.cos(s.heading[i]), math.sin(s.heading[i])]
            for k in range(self.K):
                if k != i:
                    row.extend(pos[k] - pos[i])
            block = np.zeros((self.M, 6))
            if len(now) and self.M:
                order = np.argsort(np.hypot(now[:, 0] - s.x[i], now[:, 1] - s.y[i]), kind="stable")[:self.M]
                block[:len(order), :3] = now[order] - pos[i]
                block[:len(order), 3:5] = velocity[order]
                block[:len(order), 5] = 1.0
            out[i] = np.concatenate([row, block.ravel()])
        return out

    @staticmethod
    def _vehicles(obs):
        if not obs.predictions:
            return np.zeros((0, 3)), np.zeros((0, 2))
        now, velocity = [], []
        t1 = float(obs.sample_times[0])
        for p in obs.predictions:
            w = p.weights / p.weights.sum()
            mean = np.einsum("n,nsd->sd", w, p.positions)
            now.append(mean[0])
            velocity.append((mean[1, :2] - mean[0, :2]) / t1)
        return np.array(now), np.array(velocity)
