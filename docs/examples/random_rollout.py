"""A random-policy rollout of the multi-agent environment (one agent per UAV).

    python docs/examples/random_rollout.py [DURATION_S]        # from the repository's root
"""

import sys

import numpy as np

from cosim.envs import SurveillanceParallelEnv

duration = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
env = SurveillanceParallelEnv("networks/hills/scenario.toml", action="discrete", vehicles=4,
                              overrides={"duration": duration})
observations, infos = env.reset(seed=0)
rng = np.random.default_rng(0)
total, changed = 0.0, 0
while env.agents:
    actions = {agent: int(rng.integers(env.action_space(agent).n)) for agent in env.agents}
    observations, rewards, terminations, truncations, infos = env.step(actions)
    total += rewards["uav_0"]                                   # the team's reward, shared
    changed += sum(info["changed"] for info in infos.values())  # actions the safety filter replaced
env.close()
print(f"return {total:.4f} over {duration:g} s; the safety filter changed {changed} actions")
