"""The single-agent Gymnasium environment: the team's joint action (``core`` has the rest).

    from cosim.envs import SurveillanceEnv
    env = SurveillanceEnv("networks/hills/scenario.toml", action="continuous", vehicles=8)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Action: (K, 3) ``Box`` (continuous) or ``MultiDiscrete([b] * K)`` (set (8)); observation:
(K, 5 + 3 (K - 1) + 6 M) float32 ``Box``, one row per UAV.  An episode ends at the scenario's
duration: truncated (a time limit, not a terminal state), never terminated.
``render_mode="rerun"`` records each episode (``record=``: the .rrd file, default runs/env.rrd)
and streams it to a live Rerun viewer when one can be started (a display; otherwise one
warning line, and the file only).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from .core import SurveillanceCore


class SurveillanceEnv(gymnasium.Env):
    metadata = {"render_modes": ["rerun"]}

    def __init__(self, scenario: str | Path | None = None, *, render_mode: str | None = None,
                 record: str | Path | None = None, out: str | Path | None = None, overrides: dict | None = None,
                 **settings: Any) -> None:
        self.render_mode = render_mode
        self.core = SurveillanceCore.rendered(scenario, render_mode, record, out, overrides, settings)
        lim, K = self.core.problem.limits, self.core.K
        if self.core.settings.action == "discrete":
            self.action_space = spaces.MultiDiscrete([len(self.core.inputs.v)] * K)
        else:
            low = np.tile(np.array([0.0, -lim.omega_max, -lim.u_max], dtype=np.float32), (K, 1))
            self.action_space = spaces.Box(low, -low + np.array([lim.v_max, 0, 0], dtype=np.float32), dtype=np.float32)
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(K, self.core.dim), dtype=np.float32)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        return self.core.reset(seed)

    def step(self, action):
        obs, reward, done, info = self.core.step(action)
        return obs, reward, False, done, info

    def render(self):
        """The recording is written as the episode runs (``render_mode="rerun"``); nothing to do."""
        return None

    def close(self) -> None:
        self.core.close()
