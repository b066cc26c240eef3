"""A short training run of Stable-Baselines3's PPO on the single-agent environment.

    pip install stable-baselines3        # not among cosim's extras: it brings PyTorch
    python benchmarks/train_ppo.py [--steps 4096]

``SurveillanceEnv`` on ``hills`` (30 s episodes, continuous actions, 4 vehicles observed),
flattened for SB3's MLP policy (``gymnasium.wrappers.FlattenObservation`` and a flat action
Box); PPO with its defaults for ``--steps`` environment steps; then the mean episode return
of the trained policy (deterministic) and of random actions over 3 seeds.  Shows that a
standard RL library trains on the environment; a few thousand steps train nothing useful.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import gymnasium
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.envs import SurveillanceEnv  # noqa: E402


class FlatActions(gymnasium.ActionWrapper):
    """The (K, 3) action Box as a flat one."""

    def __init__(self, env):
        super().__init__(env)
        box = env.action_space
        self.shape = box.shape
        self.action_space = gymnasium.spaces.Box(box.low.ravel(), box.high.ravel(), dtype=np.float32)

    def action(self, action):
        return np.asarray(action).reshape(self.shape)


def episode_return(env, policy, seed):
    obs, _ = env.reset(seed=seed)
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, _ = env.step(policy(obs))
        total, done = total + reward, terminated or truncated
    return total


def main() -> None:
    from stable_baselines3 import PPO

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=4096)
    args = parser.parse_args()
    env = FlatActions(gymnasium.wrappers.FlattenObservation(
        SurveillanceEnv(ROOT / "networks" / "hills" / "scenario.toml", vehicles=4)))
    model = PPO("MlpPolicy", env, seed=0, verbose=0, n_steps=512, batch_size=64)
    started = time.perf_counter()
    model.learn(total_timesteps=args.steps)
    wall = time.perf_counter() - started
    trained = [episode_return(env, lambda o: model.predict(o, deterministic=True)[0], s) for s in range(3)]
    env.action_space.seed(0)
    random = [episode_return(env, lambda o: env.action_space.sample(), s) for s in range(3)]
    env.close()
    print("| PPO steps | training wall [s] | steps/s | mean return, trained | mean return, random |")
    print("|---|---|---|---|---|")
    print(f"| {args.steps} | {wall:.1f} | {args.steps / wall:.0f} | {np.mean(trained):.4f} | {np.mean(random):.4f} |")


if __name__ == "__main__":
    main()
