"""The learning environments: Gymnasium's and PettingZoo's API checks, (2)-(4) under random
actions by the trace, determinism, the reward against the run's objective, bad settings."""

from __future__ import annotations

import json
import math
import warnings

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test

from cosim.envs import SurveillanceEnv, SurveillanceParallelEnv
from cosim.errors import InputError

from .conftest import HILLS, read_csv
from .helpers import variant


@pytest.mark.parametrize("action", ["continuous", "discrete"])
def test_the_gymnasium_env_passes_check_env(action):
    env = SurveillanceEnv(HILLS, action=action, overrides={"duration": 6.0})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the unbounded observation Box: positions have no bound
        check_env(env, skip_render_check=True)
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs) and info["time"] == 0.0
    steps, done = 0, False
    while not done:
        obs, reward, terminated, done, _ = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs) and np.isfinite(reward) and not terminated
        steps += 1
    assert steps == 6  # one step per planner period of the 6 s episode, then truncated
    env.close()


@pytest.mark.parametrize("action", ["continuous", "discrete"])
def test_the_parallel_env_passes_parallel_api_test(action):
    env = SurveillanceParallelEnv(HILLS, action=action, overrides={"duration": 6.0})
    parallel_api_test(env, num_cycles=20)  # raises on any breach of the ParallelEnv API
    observations, _ = env.reset(seed=1)
    assert sorted(observations) == env.possible_agents == ["uav_0", "uav_1"]
    steps = 0
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        observations, rewards, terminations, truncations, _ = env.step(actions)
        assert all(env.observation_space(a).contains(o) for a, o in observations.items())
        assert len(set(rewards.values())) == 1 and not any(terminations.values())  # one shared team reward
        steps += 1
    assert steps == 6 and all(truncations.values()) and env.agents == []
    env.close()


def test_a_random_rollout_of_60_s_keeps_the_constraints_by_the_trace(tmp_path):
    env = SurveillanceEnv(HILLS, out=tmp_path / "run", overrides={"duration": 60.0})
    env.action_space.seed(7)
    obs, _ = env.reset(seed=0)
    total, steps, changed, done = 0.0, 0, 0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert obs.shape == env.observation_space.shape and not terminated
        total, steps, changed, done = total + reward, steps + 1, changed + int(info["changed"].sum()), truncated
    assert steps == 60 and changed > 0  # random actions do get corrected
    sc = env.core.scenario
    rows = read_csv(tmp_path / "run" / "uavs.csv")
    assert len(rows) == 2 * 601
    by_t = {}
    for r in rows:
        assert sc.constraints.z_min - 1e-9 <= float(r["z"]) <= sc.constraints.z_max + 1e-9
        by_t.setdefault(r["t"], []).append((float(r["x"]), float(r["y"]), float(r["z"])))
    for pair in by_t.values():
        assert math.dist(*pair) >= sc.constraints.safe_distance - 1e-9
    xy = np.array([[float(r["x"]), float(r["y"])] for r in rows])
    ground = env.core.terrain.height(xy[:, 0], xy[:, 1])
    assert (np.array([float(r["z"]) for r in rows]) - ground > sc.constraints.terrain_margin).all()
    summary = env.core.metrics.summary
    assert total == pytest.approx(summary.objective, abs=1e-12)  # the rewards are the run's (7)
    info = json.loads((tmp_path / "run" / "run.json").read_text())
    assert info["status"] == "finished" and info["samples"] == 601


def test_the_same_seed_and_actions_give_the_same_trajectory():
    env = SurveillanceParallelEnv(HILLS, action="discrete", overrides={"duration": 8.0})
    runs = []
    for _ in range(2):
        obs, _ = env.reset(seed=3)
        rng = np.random.default_rng(11)
        trajectory = [np.stack(list(obs.values()))]
        while env.agents:
            actions = {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}
            obs, rewards, _, _, _ = env.step(actions)
            trajectory.append(np.stack(list(obs.values())))
            trajectory.append(np.array(list(rewards.values())))
        runs.append(trajectory)
    env.close()
    assert len(runs[0]) == len(runs[1]) and all(np.array_equal(a, b) for a, b in zip(*runs))


def test_observations_hold_the_nearest_known_vehicles_with_a_mask():
    env = SurveillanceEnv(HILLS, vehicles=3, overrides={"duration": 4.0})
    obs, _ = env.reset(seed=0)
    core = env.core
    K, M = core.K, 3
    assert obs.shape == (K, 5 + 3 * (K - 1) + 6 * M) and obs.dtype == np.float32
    s = core.observation.uavs
    assert obs[0, :3] == pytest.approx([s.x[0], s.y[0], s.z[0]], abs=1e-3)
    assert obs[0, 5:8] == pytest.approx([s.x[1] - s.x[0], s.y[1] - s.y[0], s.z[1] - s.z[0]], abs=1e-3)
    vehicles = obs[0, 5 + 3 * (K - 1):].reshape(M, 6)
    known = len(core.observation.predictions)
    assert (vehicles[:min(known, M), 5] == 1).all() and (vehicles[min(known, M):] == 0).all()
    d = np.hypot(vehicles[:, 0], vehicles[:, 1])[:min(known, M)]
    assert (np.diff(d) >= -1e-3).all()  # nearest first
    env.close()


def test_bad_env_settings_are_one_line_errors(tmp_path):
    with pytest.raises(InputError, match=r"env\.action: must be one of continuous, discrete"):
        SurveillanceEnv(HILLS, action="fast")
    with pytest.raises(InputError, match=r"env\.vehicles: must be an integer >= 0"):
        SurveillanceEnv(HILLS, vehicles=-1)
    path = variant(tmp_path, (r"^\[planner\]", "[env]\nspeed = 2\n\n[planner]"))
    with pytest.raises(InputError, match=r"scenario\.toml: env\.speed: unknown key") as err:
        SurveillanceEnv(path)
    assert "\n" not in str(err.value)
    with pytest.raises(InputError, match=r"duration: values must be numbers"):
        SurveillanceEnv(HILLS, overrides={"duration": "long"})


def test_the_random_rollout_example_runs():
    import subprocess
    import sys

    from .conftest import ROOT

    done = subprocess.run([sys.executable, str(ROOT / "docs" / "examples" / "random_rollout.py"), "10"], cwd=ROOT,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("return ") and "changed" in done.stdout


def test_render_mode_rerun_records_the_episode(tmp_path, monkeypatch, capsys):
    """Headless (no display): one warning line, and the episode in the recording file."""
    from rerun.chunk import RrdReader

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    rrd = tmp_path / "episode.rrd"
    env = SurveillanceEnv(HILLS, render_mode="rerun", record=rrd, overrides={"duration": 3.0})
    env.reset(seed=0)
    done = False
    while not done:
        _, _, _, done, _ = env.step(env.action_space.sample())
    assert env.render() is None
    env.close()
    assert "no Rerun viewer" in capsys.readouterr().err
    chunks = RrdReader(str(rrd)).stream().filter(content="/world/uavs").to_chunks()
    assert sum(c.num_rows for c in chunks) == 31  # every sample of the 3 s episode
