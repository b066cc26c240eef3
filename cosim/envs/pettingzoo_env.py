"""The multi-agent PettingZoo ``ParallelEnv``: one agent per UAV (``core`` has the rest).

    from cosim.envs import SurveillanceParallelEnv
    env = SurveillanceParallelEnv("networks/hills/scenario.toml", action="discrete")
    observations, infos = env.reset(seed=0)
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        observations, rewards, terminations, truncations, infos = env.step(actions)

Agents ``uav_0 .. uav_{K-1}``; each acts with (v, omega, u) (``Box``) or an index into set (8)
(``Discrete``) and observes its row of the team's observation.  Every agent receives the team's
reward (``core``: a shared reward); ``infos[agent]["changed"]``: the safety filter replaced its
action.  At the scenario's duration every agent is truncated and ``agents`` empties.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from .core import SurveillanceCore


class SurveillanceParallelEnv(ParallelEnv):
    metadata = {"render_modes": ["rerun"], "name": "cosim_surveillance_v0"}

    def __init__(self, scenario: str | Path | None = None, *, render_mode: str | None = None,
                 record: str | Path | None = None, out: str | Path | None = None, overrides: dict | None = None,
                 **settings: Any) -> None:
        self.render_mode = render_mode
        self.core = SurveillanceCore.rendered(scenario, render_mode, record, out, overrides, settings)
        self.possible_agents = [f"uav_{i}" for i in range(self.core.K)]
        self.agents: list[str] = []

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent: str):
        return spaces.Box(-np.inf, np.inf, shape=(self.core.dim,), dtype=np.float32)

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent: str):
        if self.core.settings.action == "discrete":
            return spaces.Discrete(len(self.core.inputs.v))
        lim = self.core.problem.limits
        return spaces.Box(np.array([0.0, -lim.omega_max, -lim.u_max], dtype=np.float32),
                          np.array([lim.v_max, lim.omega_max, lim.u_max], dtype=np.float32), dtype=np.float32)

    def reset(self, seed: int | None = None, options: dict | None = None):
        obs, info = self.core.reset(seed)
        self.agents = list(self.possible_agents)
        return ({a: obs[i] for i, a in enumerate(self.agents)},
                {a: {"time": info["time"]} for a in self.agents})

    def step(self, actions: dict):
        agents = self.agents
        if self.core.settings.action == "discrete":
            joint = np.array([int(actions[a]) for a in agents])
        else:
            joint = np.array([np.asarray(actions[a], dtype=float).reshape(3) for a in agents])
        obs, reward, done, info = self.core.step(joint)
        observations = {a: obs[i] for i, a in enumerate(agents)}
        rewards = {a: reward for a in agents}
        terminations = {a: False for a in agents}
        truncations = {a: done for a in agents}
        infos = {a: {"time": info["time"], "changed": bool(info["changed"][i]), "input": info["input"][i]}
                 for i, a in enumerate(agents)}
        if done:
            self.agents = []
        return observations, rewards, terminations, truncations, infos

    def render(self):
        return None

    def close(self) -> None:
        self.core.close()
