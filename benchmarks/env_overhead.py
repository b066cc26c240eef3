"""The learning environment's overhead over ``cosim run``'s loop, and its speed.

    python benchmarks/env_overhead.py [--episodes 3]

A 60 s ``hills`` episode with random actions (seeded), through ``SurveillanceEnv`` (continuous
actions) and ``SurveillanceParallelEnv`` (discrete), against the same scenario run by
``cosim run``'s function with the ``nearest`` planner (the same loop, the same safety filter, a
trivial policy): wall time per episode (best of ``--episodes``), times real time (target: at
least 10 for the environments), and the environment's extra wall time per step over the run's.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.app.run import run_scenario  # noqa: E402
from cosim.config.sweep import with_overrides  # noqa: E402
from cosim.envs import SurveillanceEnv, SurveillanceParallelEnv  # noqa: E402

HILLS = ROOT / "networks" / "hills" / "scenario.toml"
DURATION = 60.0


def gym_episode(env, seed):
    env.action_space.seed(seed)
    env.reset(seed=seed)
    done = False
    while not done:
        _, _, _, done, _ = env.step(env.action_space.sample())


def parallel_episode(env, seed):
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    while env.agents:
        env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})


def best(f, episodes):
    times = []
    for k in range(episodes):
        started = time.perf_counter()
        f(k)
        times.append(time.perf_counter() - started)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=3)
    args = parser.parse_args()
    scenario = with_overrides(HILLS, {"duration": DURATION, "planner": "nearest"})
    steps = int(DURATION / scenario.planner.h)
    run = best(lambda k: run_scenario(with_overrides(scenario, {"seed": k}), arrays=False), args.episodes)
    env = SurveillanceEnv(HILLS, overrides={"duration": DURATION})
    gym = best(lambda k: gym_episode(env, k), args.episodes)
    env.close()
    penv = SurveillanceParallelEnv(HILLS, action="discrete", overrides={"duration": DURATION})
    par = best(lambda k: parallel_episode(penv, k), args.episodes)
    penv.close()
    print(f"| hills, {DURATION:g} s, {steps} steps | wall [s] | x real time | extra per step over cosim run [ms] |")
    print("|---|---|---|---|")
    print(f"| cosim run, nearest | {run:.3f} | {DURATION / run:.0f} | - |")
    print(f"| SurveillanceEnv, random continuous | {gym:.3f} | {DURATION / gym:.0f} "
          f"| {1e3 * (gym - run) / steps:.2f} |")
    print(f"| SurveillanceParallelEnv, random discrete | {par:.3f} | {DURATION / par:.0f} "
          f"| {1e3 * (par - run) / steps:.2f} |")


if __name__ == "__main__":
    main()
